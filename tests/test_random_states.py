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

# With shininess 0 and an attenuated or spot light, Mesa's specular term is smaller than GL's
# formula (att * spot * specular; probed: 124/255 where it gives 128, less at grazing normals), as if
# its fixed-function vertex program ran LIT with a non-zero exponent on that path (not yet confirmed
# in Mesa's source: with shininess > 0 or no attenuation both agree exactly).
SHININESS_0 = "shininess 0: Mesa's specular is below GL's formula"

# seed -> what its smallest reproduction showed (see the issue notes)
KNOWN = {
    1: "GL_COLOR_MATERIAL(GL_SPECULAR), " + SHININESS_0,
    18: "a spot light, " + SHININESS_0,
    34: "flat-shaded lit GL_POINT polygons with a positional spot light: a copy is lit at its own position",
    37: "GL_POINT polygons with 2-pixel points and a user clip plane: points at the plane",
    42: "flat-shaded lit GL_POINT quads with a positional light: a copy is lit at its own position",
    44: "an attenuated light, " + SHININESS_0,
    46: "a flat-shaded GL_LINE triangle strip followed by GL_POINTS: a few outline pixels",
    51: "a 1-D texture with GL_COMBINE over quads and lines: up to 7/255",
    56: "a 3-D texture, blending, an attenuated light on points, " + SHININESS_0,
    59: "GL_POINT polygons of quadrics in a display list: a few points Mesa draws and glcompat does not",
    71: "line stipple over a 3-D-textured GL_COMBINE scene: a few pixels",
    102: "a 3-D texture, fog and a quadric in a display list: 0.6% of pixels, up to 29/255",
    103: "lit, fogged, blended GL_POINT/GL_LINE quadrics in a display list: up to 3/255",
}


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
        if share >= BAR:
            pytest.fail(f"seed {seed} agrees with Mesa now: take it out of KNOWN ({KNOWN[seed]})")
        pytest.xfail(f"{KNOWN[seed]}: {share:.4%} within 1/255")
    assert share >= BAR, f"seed {seed} ({sorted(features)}): only {share:.4%} within 1/255 (max diff {worst})"


def test_the_random_states_cover_the_features():
    """The generator reaches every feature it is meant to test (over the CI seeds)."""
    seen = set()
    for seed in range(COUNT):
        seen |= random_state(seed)[1]
    wanted = {"lighting", "fog", "GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP",
              "combine", "texgen", "blend", "stencil", "clip planes", "polygon mode", "display list",
              "quadric", "strip", "quads", "lines", "points", "fan"}
    assert wanted <= seen, wanted - seen
