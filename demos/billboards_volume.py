"""9.10 against 9.12: one gas (a SphericalGas drifting through its sphere) ray marched, and drawn
as a cloud of billboard puffs on an 8^3 and a 16^3 grid -- the chapter's trade-off between the
volume integral and textured quads (python -m glcompat.bench billboards measures it)."""
import numpy as np

from glcompat.demos.framework import Demo
from glcompat import gl
from glcompat.techniques.billboards import current_modelview
from glcompat.techniques.gas import SphericalGas
from glcompat.techniques.puffcloud import BOUNDS, draw_puff_cloud, puff_cloud, volume_opacity
from glcompat.techniques.puffs import puff_texture, tent_puff

OPTIONS = ["ray-marched volume", "billboards, 8 per side", "billboards, 16 per side"]
CELLS = {1: 8, 2: 16}
TAU, STEP = 4.0, 0.05
GAS = SphericalGas(velocity=(0.0, 0.4, 0.0))


def setup(st):
    st["tent"] = puff_texture(tent_puff())
    st["image"] = gl.glGenTextures(1)
    st["distance"] = 4.2


def _gas(st):
    return GAS.at(st["time"])


def _draw_volume(st):
    """The marcher's opacity for this panel's pixels, as white with that alpha over the panel."""
    x, y, w, h = (int(v) for v in np.ravel(gl.glGetIntegerv(gl.GL_VIEWPORT)))
    projection = np.array(gl.glGetDoublev(gl.GL_PROJECTION_MATRIX), np.float64).reshape(4, 4).T
    opacity = volume_opacity(_gas(st), BOUNDS, TAU, STEP, current_modelview(), projection, (w, h))
    rgba = np.full((h, w, 4), 255, np.uint8)
    rgba[..., 3] = np.round(opacity[::-1] * 255)           # rows bottom first, as glTexImage2D takes them
    gl.glBindTexture(gl.GL_TEXTURE_2D, st["image"])
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, w, h, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, rgba)
    for mode in (gl.GL_PROJECTION, gl.GL_MODELVIEW):        # the image covers the panel
        gl.glMatrixMode(mode)
        gl.glLoadIdentity()
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glBegin(gl.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(2 * s - 1, 2 * t - 1)
    gl.glEnd()


def draw(option, st):
    gl.glClearColor(0.2, 0.2, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    if option == 0:
        _draw_volume(st)
    else:
        draw_puff_cloud(puff_cloud(_gas(st), BOUNDS, CELLS[option], TAU), st["tent"])


DEMO = Demo("9.10 / 9.12 billboards against volume rendering", OPTIONS, draw, setup)

if __name__ == "__main__":
    DEMO.run()
