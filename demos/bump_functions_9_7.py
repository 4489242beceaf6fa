"""9.7 bump mapping, Exercise 9.3: one routine for any bump function -- ripples with analytic
derivatives, an egg crate with numeric ones, and a height map from a solid space -- each baked into a
height texture and lit per fragment on a sphere (whose poles take the limit normal)."""
import numpy as np

from glcompat.demos.bump_9_7 import SPHERE, light
from glcompat.demos.framework import Demo, z_up
from glcompat.techniques import bump_render as br
from glcompat.techniques.bump import BumpFunction, HeightMap
from glcompat.techniques.solid import SolidSpace

RIPPLES = BumpFunction(lambda u, v: 0.015 * np.sin(40 * np.pi * v),
                       lambda u, v: 0 * u, lambda u, v: 0.015 * 40 * np.pi * np.cos(40 * np.pi * v), name="ripples")
EGG_CRATE = BumpFunction(lambda u, v: 0.02 * np.sin(24 * np.pi * u) * np.sin(12 * np.pi * v), name="egg crate")


def rough_space(seed=4, n=96):
    """A smooth random field: random texels blurred by box passes, wrapping in u."""
    a = np.random.default_rng(seed).random((n, 2 * n))
    for _ in range(8):
        a = (a + np.roll(a, 1, 0) + np.roll(a, 1, 1) + np.roll(a, (1, 1), (0, 1))) / 4
    return SolidSpace.from_array((a - a.mean()) / np.ptp(a))


def setup(st):
    st["mesh"] = br.tessellate(SPHERE, 128, 64)
    st["heights"] = [br.HeightTexture(HeightMap.from_function(b, (512, 256))) for b in (RIPPLES, EGG_CRATE)]
    st["heights"].append(br.HeightTexture(HeightMap.from_space(rough_space(), scale=0.04)))
    st["distance"] = 3.8


def draw(option, st):
    light(diffuse=[(0.3, 0.6, 0.9, 1), (0.9, 0.7, 0.3, 1), (0.6, 0.8, 0.5, 1)][option])
    z_up(st)
    br.draw_bumped(st["mesh"], st["heights"][option])


DEMO = Demo("9.7 bump functions (Exercise 9.3)", ["ripples (analytic)", "egg crate (numeric)",
                                                  "height map (solid space)"], draw, setup)

if __name__ == "__main__":
    DEMO.run()
