"""Exercise 9.9, texture mapping for voxel data: the same gas drawn by the ray marcher and as
view-aligned slices of a 3-D texture, blended back to front through glcompat's own fixed-function
blending (glcompat.techniques.slices).  Few slices show their layers; many approach the marcher.
Keys: t / T optical depth, s / S the marcher's step, h shadows (slices: none or table)."""
from glcompat import gl
from glcompat.demos.framework import Demo
from glcompat.demos.gases import KEYS, LIGHT, defaults, draw_gas
from glcompat.techniques.gas import SphericalGas
from glcompat.techniques.slices import draw_slices

BOX = ((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0))
GAS = SphericalGas(max_density=1.0, exponent=1.5)
SLICES = (None, 64, 16)


def setup(st):
    defaults(st)
    st["distance"] = 4.5


def draw(option, st):
    gl.glEnable(gl.GL_DEPTH_TEST)
    if SLICES[option] is None:
        draw_gas(st, GAS, BOX)
        return
    shadows = "none" if st["shadows"] == "none" else "table"
    name = draw_slices(GAS, bounds=BOX, tau=st["tau"], count=SLICES[option], size=48, lights=[LIGHT],
                       phase=("hg", 0.3), ambient=1.2, shadows=shadows, color=(0.95, 0.95, 1.0))
    gl.glDeleteTextures([name])


DEMO = Demo("9.9 slices vs ray marching", ["ray marching", "64 slices", "16 slices"], draw, setup, keys=KEYS)

if __name__ == "__main__":
    DEMO.run()
