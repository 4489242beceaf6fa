"""9.7 bump mapping three ways on one sphere and light: per fragment (glcompat's fragment_normal
hook, full GL lighting), GL 1.3's DOT3 combiner (diffuse only: no highlight, no ambient), and
fixed-function per-vertex lighting of CPU-bumped normals (as coarse as the mesh)."""
import numpy as np

from glcompat.demos.bump_9_7 import SPHERE, light
from glcompat.demos.framework import Demo, z_up
from glcompat import gl, glu
from glcompat.techniques import bump_render as br
from glcompat.techniques.bump import HeightMap
from glcompat.techniques.bump_dot3 import dot3_scene, normal_map, object_direction

BUMP = HeightMap.from_function(lambda u, v: np.sin(16 * np.pi * u) * np.sin(8 * np.pi * v), 256).scaled(0.02)
DIFFUSE = (0.9, 0.55, 0.2, 1)
LIGHT = (-0.6, 0.7, 1.0)   # eye space, as bump_9_7.light puts it


def setup(st):
    st["mesh"] = br.tessellate(SPHERE, 96, 48)
    st["height"] = br.HeightTexture(BUMP)
    st["normal_map"] = normal_map(SPHERE, BUMP, 256)
    st["vertex_normals"] = SPHERE.bumped_normal(BUMP, *st["mesh"].uv.T)
    st["distance"] = 3.8


def draw(option, st):
    light(diffuse=DIFFUSE)
    z_up(st)
    gl.glRotatef(st["time"] * 15, 0, 0, 1)
    if option == 0:
        br.draw_bumped(st["mesh"], st["height"])
    elif option == 1:
        gl.glDisable(gl.GL_LIGHTING)
        dot3_scene(st["mesh"], st["normal_map"], object_direction(LIGHT), DIFFUSE)(gl, glu)
    else:
        br.draw_vertex_bumped(st["mesh"], st["vertex_normals"])


DEMO = Demo("9.7 per fragment vs DOT3 vs per vertex", ["per fragment (hook)", "DOT3 combiner", "per vertex"],
            draw, setup)

if __name__ == "__main__":
    DEMO.run()
