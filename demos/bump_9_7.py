"""9.7 bump mapping, Exercise 9.2: the strawberry -- seed dimples on a sphere, lit per fragment by
the GL light and material (the fragment_normal hook), with and without its seed colours, and the
smooth sphere beside it."""
import numpy as np

from glcompat.demos.framework import Demo, upload, z_up
from glcompat import gl
from glcompat.techniques import bump_render as br
from glcompat.techniques.bump import HeightMap, ParametricSurface
from glcompat.techniques.strawberry import seed_directions, seed_texture, strawberry_bump

SPHERE = ParametricSurface.sphere(1.0)


def light(diffuse=(0.85, 0.1, 0.1, 1), specular=(0.7, 0.7, 0.7, 1), shininess=40):
    """GL_LIGHT0 from the upper left of the viewer, and a glossy material: the state every bump demo
    lights its surfaces with."""
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-0.6, 0.7, 1.0, 0.0))   # eye space
    gl.glPopMatrix()
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, diffuse)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, specular)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, shininess)


def setup(st):
    seeds = seed_directions(220)
    st["mesh"] = br.tessellate(SPHERE, 128, 64)
    st["height"] = br.HeightTexture(HeightMap.from_function(strawberry_bump(seeds), (512, 256)))
    st["flat"] = br.HeightTexture(HeightMap(np.zeros((2, 2))))
    st["seeds"] = upload(seed_texture(seeds))
    st["distance"] = 3.8


def draw(option, st):
    light(diffuse=(1, 1, 1, 1) if option == 0 else (0.85, 0.1, 0.1, 1))
    z_up(st)   # the calyx on top
    gl.glRotatef(st["time"] * 15, 0, 0, 1)
    if option == 0:
        br.draw_bumped(st["mesh"], st["height"], color_texture=st["seeds"])
    else:
        br.draw_bumped(st["mesh"], st["height"] if option == 1 else st["flat"])


DEMO = Demo("9.7 bump mapping: the strawberry (Exercise 9.2)",
            ["seeds and dimples", "dimples only", "smooth sphere"], draw, setup)

if __name__ == "__main__":
    DEMO.run()
