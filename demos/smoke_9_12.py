"""9.12 smoke: puffs of a luminance-alpha image on quads that grow, drift upwards with the wind
and fade, from an active list of particles."""
import numpy as np

from glcompat.demos.framework import Demo, upload
from glcompat.demos.particles import Particle, draw_billboards, soft_blob, step
from glcompat import gl


def setup(st):
    st["texture"] = upload(soft_blob(), fmt=gl.GL_LUMINANCE_ALPHA)
    st["puffs"] = [[] for _ in range(2)]
    st["rng"] = np.random.default_rng(12)
    st["last"] = 0.0
    st["distance"] = 4.0


def _advance(st, option):
    dt = st["time"] - st["last"]
    if dt <= 0:
        return
    st["last"] = st["time"]
    rng = st["rng"]
    for k, puffs in enumerate(st["puffs"]):
        wind = (0.35, 0.0, 0.0) if k == 1 else (0.05, 0.0, 0.0)
        puffs.append(Particle((0.0, -1.2, 0.0), (wind[0] + rng.normal(0, 0.05), 0.6 + rng.normal(0, 0.05),
                                                  rng.normal(0, 0.05)), rng.uniform(0, 6.28), 0.15, 3.0))
        step(puffs, dt, grow=0.25)


def draw(option, st):
    if option == 0:
        _advance(st, option)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_2D, st["texture"])
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    draw_billboards(st["puffs"][option], (0.85, 0.85, 0.88), 0.8)


DEMO = Demo("9.12 smoke", ["still air", "wind"], draw, setup)


def warm(st, seconds=3.0):
    """Run the particle system for a while so that a single headless frame shows a plume."""
    steps = int(seconds * 30)
    for _ in range(steps):
        st["time"] += 1 / 30
        _advance(st, 0)


if __name__ == "__main__":
    DEMO.run()
