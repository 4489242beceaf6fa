"""9.10 against 9.12: one gas (a SphericalGas drifting through its sphere) ray marched, and drawn
as a cloud of billboard puffs on an 8^3 and a 16^3 grid -- the chapter's trade-off between the
volume integral and textured quads (python -m glcompat.bench billboards measures it)."""
from glcompat.demos.framework import Demo
from glcompat import gl
from glcompat.techniques.gas import SphericalGas
from glcompat.techniques.puffcloud import BOUNDS, draw_puff_cloud, puff_cloud
from glcompat.techniques.puffs import puff_texture, tent_puff
from glcompat.techniques.volume import draw_volume

OPTIONS = ["ray-marched volume", "billboards, 8 per side", "billboards, 16 per side"]
CELLS = {1: 8, 2: 16}
TAU, STEP = 4.0, 0.05
GAS = SphericalGas(velocity=(0.0, 0.4, 0.0))


def setup(st):
    st["tent"] = puff_texture(tent_puff())
    st["distance"] = 4.2


def _gas(st):
    return GAS.at(st["time"])


def _draw_volume(st):
    """The marcher over this panel: white gas (tau B is 1 - T with the exact quadrature)."""
    draw_volume(_gas(st), bounds=BOUNDS, tau=TAU, step=STEP, quadrature="exact", early_stop=1e-3, color=(TAU,) * 3)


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
