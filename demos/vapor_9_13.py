"""9.13 vapor trail: an alpha-only texture on white billboards left behind a moving object; each
puff enlarges and fades with its age, from an active list of position, orientation and age."""
import numpy as np

from glcompat.demos.framework import Demo, upload
from glcompat.demos.particles import Particle, draw_billboards, soft_blob, step
from glcompat import gl, glu


def setup(st):
    st["texture"] = upload(soft_blob(alpha_only=True), fmt=gl.GL_ALPHA)
    st["trail"] = []
    st["last"] = 0.0
    st["rng"] = np.random.default_rng(13)
    st["quadric"] = glu.gluNewQuadric()
    st["distance"] = 5.0


def _plane_position(t):
    return np.array([2.2 * np.cos(0.6 * t), 0.6 * np.sin(1.2 * t), 2.2 * np.sin(0.6 * t)])


def _advance(st):
    dt = st["time"] - st["last"]
    if dt <= 0:
        return
    st["last"] = st["time"]
    pos = _plane_position(st["time"])
    st["trail"].append(Particle(pos, st["rng"].normal(0, 0.02, 3), st["rng"].uniform(0, 6.28), 0.06, 2.5))
    step(st["trail"], dt, grow=0.18, drag=0.5)


def draw(option, st):
    _advance(st)
    gl.glEnable(gl.GL_DEPTH_TEST)
    pos = _plane_position(st["time"])
    gl.glPushMatrix()                        # the moving object
    gl.glTranslatef(*pos)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.8, 0.2, 0.2)
    glu.gluSphere(st["quadric"], 0.12, 16, 12)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glPopMatrix()
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_2D, st["texture"])
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    draw_billboards(st["trail"], (1.0, 1.0, 1.0), 0.9)


DEMO = Demo("9.13 vapor trail", ["trail"], draw, setup)

if __name__ == "__main__":
    DEMO.run()
