"""Random fixed-function states against Mesa: seeded states (lighting, fog, 1-D/2-D/3-D/cube
textures with every environment mode and combine, texgen including reflection and normal maps,
blending, alpha and stencil tests, clip planes, polygon modes and offset, stipple, flat shading) drawn
over quadrics, strips, fans, quads, lines and points, directly or through a display list.  Each must
agree with Mesa at the project's bar (99.9% of pixels within 1/255).

CI runs GLCOMPAT_RANDOM_STATES seeds (default 120); a longer run is
``GLCOMPAT_RANDOM_STATES=2000 python -m pytest tests/test_random_states.py``.  The seeds that still
differ are listed below with what their smallest reproduction showed; they are strict xfails, so a
fix that makes one agree makes the test say so.
"""
import os

import pytest

import glcompat
from oracle import agreement
from random_states import random_state, run

BAR = 0.999
COUNT = int(os.environ.get("GLCOMPAT_RANDOM_STATES", "120"))

# seed -> (the share of pixels within 1/255 it reached when recorded, what its smallest reproduction
# showed; see the issue notes).  A seed that gets worse than its share fails, one that reaches the
# bar fails too, until it is taken out.
KNOWN = {
    5: (0.9887, "GL_POINT/GL_LINE polygon modes with flat shading: outline pixels"),
    37: (0.9952, "GL_POINT polygons with 2-pixel points and a user clip plane: points at the plane"),
    42: (0.9974, "flat-shaded lit GL_POINT quads with a positional light: a copy is lit at its own position"),
    46: (0.9852, "a flat-shaded GL_LINE triangle strip followed by GL_POINTS: a few outline pixels"),
    59: (0.9887, "GL_POINT polygons of quadrics in a display list: a few points Mesa draws and glcompat does not"),
    71: (0.9882, "line stipple over a 3-D-textured GL_COMBINE scene: a few pixels"),
    79: (0.9830, "unfilled polygons in a display list: outline pixels"),
    112: (0.9956, "a few pixels, up to 2/255"),
}
MARGIN = 0.002      # what a known seed may lose before the test calls it worse
# Seeds whose Mesa image has fewer drawn pixels than this pass without testing much: counted below.
DRAWN = 10
CLEAR = (26, 38, 51, 255)   # glClearColor(0.1, 0.15, 0.2, 1) in 8 bits


@pytest.mark.parametrize("seed", range(COUNT))
def test_random_state_matches_mesa(mesa, seed):
    steps, features = random_state(seed)
    expected, _ = mesa.render(lambda g, glu: run(steps, g, glu), 48, 48)
    with glcompat.create_context(48, 48) as ctx:
        run(steps, glcompat.gl, glcompat.glu)
        got = ctx.read_pixels()
    share, worst = agreement(got, expected, 1)
    print(f"seed {seed} {sorted(features)}: {share:.5f} of pixels within 1/255, max diff {worst}")
    if seed in KNOWN:
        recorded, what = KNOWN[seed]
        if share >= BAR:
            pytest.fail(f"seed {seed} agrees with Mesa now: take it out of KNOWN ({what})")
        if share < recorded - MARGIN:
            pytest.fail(f"seed {seed} got worse: {share:.4%} within 1/255, {recorded:.2%} when recorded ({what})")
        pytest.xfail(f"{what}: {share:.4%} within 1/255")
    assert share >= BAR, f"seed {seed} ({sorted(features)}): only {share:.4%} within 1/255 (max diff {worst})"


def test_the_random_states_cover_the_features():
    """The generator reaches every feature it is meant to test (over the first 120 seeds)."""
    seen = set()
    for seed in range(max(COUNT, 120)):
        seen |= random_state(seed)[1]
    wanted = {"lighting", "fog", "GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP",
              "combine", "texgen", "blend", "stencil", "clip planes", "polygon mode", "display list",
              "quadric", "strip", "quads", "lines", "points", "fan"}
    assert wanted <= seen, wanted - seen


def test_most_random_states_draw_something(mesa):
    """A state whose Mesa image is the clear colour tests little: at most 1 in 8 may be like that
    (alpha and stencil tests, culling and clip planes can remove everything)."""
    import numpy as np

    blank = 0
    seeds = range(min(COUNT, 120))
    for seed in seeds:
        steps, _ = random_state(seed)
        image, _ = mesa.render(lambda g, glu: run(steps, g, glu), 48, 48)
        drawn = (np.abs(image.astype(int) - CLEAR).max(axis=2) > 1).sum()
        blank += drawn < DRAWN
    print(f"{blank} of {len(seeds)} random states draw fewer than {DRAWN} pixels")
    assert blank <= len(seeds) / 8
