"""Property-based: random GL call sequences -- valid and invalid enums and values, calls between
glBegin and glEnd, stack over- and underflow, bad sizes -- run on Mesa's compatibility profile and
on glcompat must leave the same sequence of GL errors and draw the same image.

CI runs GLCOMPAT_FUZZ_EXAMPLES sequences (default 1500); a longer run is
``GLCOMPAT_FUZZ_EXAMPLES=20000 python -m pytest tests/test_fuzz.py``.
"""
import os
from collections import Counter

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import glcompat
from glcompat import constants as c
from glcompat import gl, glu
from conftest import BAR
from oracle import agreement
from error_sequences import run_sequence

EXAMPLES = int(os.environ.get("GLCOMPAT_FUZZ_EXAMPLES", "1500"))

# Coordinates from a set chosen so that, untransformed, no vertex lands on a pixel centre of the
# 24x24 image (ties there are the rasterizer's, not glcompat's) and none is 0 (hypothesis's favourite).
coord = st.sampled_from([-1.3, -0.9, -0.55, -0.2, 0.05, 0.15, 0.45, 0.8, 1.2])
unit = st.floats(0.0, 1.0, allow_nan=False, width=32)
# GL 1.x has modes 0-9; Mesa's compatibility profile also takes 10-14 (GL 3.2 adjacency, patches),
# where glcompat gives GL 1.x's GL_INVALID_ENUM, so those are left out of the comparison.
mode = st.sampled_from([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 15, 0x1234])
caps = st.sampled_from([c.GL_DEPTH_TEST, c.GL_CULL_FACE, c.GL_BLEND, c.GL_SCISSOR_TEST, c.GL_ALPHA_TEST,
                        c.GL_FOG, c.GL_LINE_STIPPLE, c.GL_STENCIL_TEST, c.GL_LIGHTING, c.GL_LIGHT0,
                        c.GL_NORMALIZE, c.GL_COLOR_MATERIAL, c.GL_TEXTURE_2D, 0x1234])
compare = st.sampled_from([c.GL_NEVER, c.GL_LESS, c.GL_EQUAL, c.GL_LEQUAL, c.GL_GREATER, c.GL_NOTEQUAL,
                           c.GL_GEQUAL, c.GL_ALWAYS, c.GL_ADD])
faces = st.sampled_from([c.GL_FRONT, c.GL_BACK, c.GL_FRONT_AND_BACK, c.GL_LEFT])
blend = st.sampled_from([c.GL_ZERO, c.GL_ONE, c.GL_SRC_ALPHA, c.GL_ONE_MINUS_SRC_ALPHA, c.GL_DST_COLOR,
                         c.GL_CONSTANT_COLOR, c.GL_SRC_ALPHA_SATURATE, c.GL_REPEAT])
small = st.integers(-3, 80)


def call(name, *args):
    return st.tuples(st.just(name), st.tuples(*args).map(list))


CALLS = st.one_of(
    call("glBegin", mode), call("glEnd"),
    call("glVertex2f", coord, coord), call("glVertex3f", coord, coord, coord),
    call("glColor4f", unit, unit, unit, unit), call("glNormal3f", coord, coord, coord),
    call("glTexCoord2f", coord, coord),
    call("glMatrixMode", st.sampled_from([c.GL_MODELVIEW, c.GL_PROJECTION, c.GL_TEXTURE, c.GL_COLOR, 0x1234])),
    call("glPushMatrix"), call("glPopMatrix"), call("glLoadIdentity"),
    call("glTranslatef", coord, coord, coord), call("glRotatef", st.floats(-360, 360, width=32), coord, coord, coord),
    call("glScalef", coord, coord, coord),
    call("glOrtho", coord, coord, coord, coord, coord, coord),
    call("glFrustum", coord, coord, coord, coord, st.floats(-1, 2, width=32), st.floats(-1, 5, width=32)),
    call("glEnable", caps), call("glDisable", caps),
    call("glDepthFunc", compare), call("glAlphaFunc", compare, unit), call("glCullFace", faces),
    call("glFrontFace", st.sampled_from([c.GL_CW, c.GL_CCW, c.GL_FRONT])),
    call("glShadeModel", st.sampled_from([c.GL_FLAT, c.GL_SMOOTH, c.GL_LINE])),
    call("glPolygonMode", faces, st.sampled_from([c.GL_POINT, c.GL_LINE, c.GL_FILL, c.GL_FRONT])),
    call("glBlendFunc", blend, blend),
    call("glStencilFunc", compare, st.integers(-1, 300), st.integers(0, 255)),
    call("glStencilOp", *[st.sampled_from([c.GL_KEEP, c.GL_ZERO, c.GL_INCR, c.GL_INVERT, c.GL_ADD])] * 3),
    call("glFogi", st.just(c.GL_FOG_MODE), st.sampled_from([c.GL_LINEAR, c.GL_EXP, c.GL_EXP2, c.GL_LINE])),
    call("glFogf", st.sampled_from([c.GL_FOG_DENSITY, c.GL_FOG_START, c.GL_FOG_END]), st.floats(-1, 5, width=32)),
    call("glLightf", st.sampled_from([c.GL_LIGHT0, c.GL_LIGHT1, c.GL_LIGHT0 + 8]),
         st.sampled_from([c.GL_SPOT_CUTOFF, c.GL_SPOT_EXPONENT, c.GL_LINEAR_ATTENUATION]), st.floats(-10, 200, width=32)),
    call("glMaterialf", faces, st.just(c.GL_SHININESS), st.floats(-10, 200, width=32)),
    call("glPointSize", st.floats(-1, 6, width=32)), call("glLineWidth", st.floats(-1, 4, width=32)),
    call("glViewport", small, small, small, small), call("glScissor", small, small, small, small),
    call("glClearColor", unit, unit, unit, unit),
    call("glClear", st.sampled_from([c.GL_COLOR_BUFFER_BIT, c.GL_DEPTH_BUFFER_BIT | c.GL_COLOR_BUFFER_BIT, 0x1, 0])),
    call("glPushAttrib", st.sampled_from([c.GL_ALL_ATTRIB_BITS, c.GL_ENABLE_BIT, c.GL_CURRENT_BIT])),
    call("glPopAttrib"),
    call("glHint", st.sampled_from([c.GL_FOG_HINT, c.GL_FOG]), st.sampled_from([c.GL_NICEST, c.GL_FASTEST, c.GL_FOG])),
    call("glTexEnvi", st.just(c.GL_TEXTURE_ENV), st.just(c.GL_TEXTURE_ENV_MODE),
         st.sampled_from([c.GL_MODULATE, c.GL_DECAL, c.GL_ADD, c.GL_LINEAR])),
    call("glLineStipple", st.integers(0, 300), st.integers(0, 0xFFFF)),
    call("glGetError"),
    call("gluOrtho2D", coord, coord, coord, coord),
)


VERTEX_CALLS = st.one_of(call("glVertex2f", coord, coord), call("glVertex3f", coord, coord, coord),
                         call("glColor4f", unit, unit, unit, unit), call("glNormal3f", coord, coord, coord),
                         call("glTexCoord2f", coord, coord))


def _primitive(mode, seed, count, intruders):
    """glBegin, ``count`` coloured vertices spread over the image (from ``seed``, so that hypothesis
    cannot shrink them all onto one point), some calls that are illegal there, glEnd."""
    import numpy as np

    rng = np.random.default_rng(seed)
    calls = []
    for _ in range(count):
        calls.append(("glColor4f", [float(v) for v in rng.uniform(0, 1, 4).round(3)]))
        calls.append(("glVertex3f", [float(v) for v in rng.uniform(-0.95, 0.95, 3).round(3)]))
    for k, intruder in enumerate(intruders):
        calls.insert(1 + (k * 7) % len(calls), intruder)
    return [("glBegin", [mode])] + calls + [("glEnd", [])]


# glMaterial between glBegin and glEnd is documented as not emulated (NotImplementedError): no intruder.
NOT_EMULATED_IN_BEGIN = {"glMaterialf"}
INTRUDERS = st.one_of(VERTEX_CALLS, CALLS).filter(lambda call_: call_[0] not in NOT_EMULATED_IN_BEGIN)
PRIMITIVE = st.builds(_primitive, st.integers(0, 9), st.integers(0, 2 ** 20), st.integers(1, 9),
                      st.lists(INTRUDERS, max_size=3))
# Each part: a few state calls, then a primitive.
SEQUENCES = st.lists(st.tuples(st.lists(CALLS, max_size=5), PRIMITIVE), min_size=1, max_size=4).map(
    lambda parts: [x for calls, prim in parts for x in calls + prim])


# Images that miss the project's bar, reported and held to this share of the sequences.  Known: in a
# run of this file alone, one of the 1500, where a vertex outside glBegin/glEnd (undefined in GL)
# follows an empty GL_POINTS primitive: Mesa then draws nothing of a later GL_POINTS primitive,
# glcompat draws it (the whole suite's run draws other sequences, none of them off).  Seen in other
# draws: GL_QUADS whose vertex format grows in the second quad under a mirroring modelview (2
# pixels), glFrustum with a near plane of 1e-31 or 1e-10 (Mesa draws float32 noise), GL_LINES lit
# with a shininess of 135 (above GL's 128: Mesa clamps it where glcompat's GL error leaves it; 6/255).
# Hypothesis also tries near-copies of an example it found interesting, so one divergent sequence can
# count several times; the runs here have 2 to 8 of 1500, all of the kinds above: degenerate
# frusta (near planes of 1e-10 and 2e-16) and calls GL leaves undefined between or after glBegin.
DIVERGENT_SHARE = 0.006


# Sequences that reach a call glcompat does not emulate cannot be compared: counted, reported and
# held to this share.  The generator puts no glMaterial between glBegin and glEnd of a primitive,
# but a run of state calls can still open one with glBegin.
NOT_EMULATED_SHARE = 0.01


def test_random_call_sequences_in_a_process_of_their_own():
    """The sequence test below, run alone in a fresh interpreter: hypothesis draws other sequences
    when the same test runs among the whole suite's (its state is the process's), and the suite's
    composition must not decide which sequences are tried."""
    import subprocess
    import sys

    if os.environ.get("GLCOMPAT_FUZZ_CHILD"):
        pytest.skip("this is the child run")
    env = dict(os.environ, GLCOMPAT_FUZZ_CHILD="1")
    proc = subprocess.run([sys.executable, "-m", "pytest", "-q", "-s", "-p", "no:cacheprovider",
                           f"{__file__}::test_random_call_sequences_agree_with_mesa"],
                          capture_output=True, text=True, env=env, cwd=os.path.dirname(__file__), timeout=1800)
    print(proc.stdout[-4000:])
    assert proc.returncode == 0, proc.stdout[-6000:] + proc.stderr[-2000:]


def test_random_call_sequences_agree_with_mesa(mesa):
    """Every sequence leaves Mesa's GL errors; every image agrees with Mesa's at the project's bar
    but for DIVERGENT_SHARE of them; sequences that reach a call glcompat does not emulate are left
    out, but for NOT_EMULATED_SHARE of them.  Both kinds are reported.  In a whole-suite run it is
    skipped for the run in a process of its own above."""
    if not os.environ.get("GLCOMPAT_FUZZ_CHILD"):
        pytest.skip("runs in a process of its own (test_random_call_sequences_in_a_process_of_their_own)")
    tried, not_emulated, divergent = [0], Counter(), {}   # divergent: sequence -> report (hypothesis may repeat one)

    # derandomized and without the example database: a run of the same tests tries the same sequences
    @settings(max_examples=EXAMPLES, deadline=None, derandomize=True, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much])
    @given(SEQUENCES)
    def agree(seq):
        tried[0] += 1
        expected_image, expected_codes = mesa.render(lambda g, u: run_sequence(g, u, seq), 24, 24)
        with glcompat.create_context(24, 24) as ctx:
            try:
                codes = run_sequence(gl, glu, seq)
            except NotImplementedError as exc:
                not_emulated[str(exc).split(" ")[0]] += 1
                assume(False)
            image = ctx.read_pixels()
        assert codes == expected_codes, f"errors {codes} != Mesa's {expected_codes} for {seq!r}"
        share, worst = agreement(image, expected_image)
        if share < BAR:
            divergent[repr(seq)] = f"{share:.4f} of pixels agree (max diff {worst}) for {seq!r}"

    agree()
    dropped = sum(not_emulated.values())
    print(f"{dropped} of {tried[0]} sequences reached a call glcompat does not emulate: {dict(not_emulated)}")
    print(f"{len(divergent)} of {tried[0]} images miss the bar of {BAR}:", *divergent.values(), sep="\n")
    assert len(divergent) <= DIVERGENT_SHARE * tried[0], "\n".join(divergent.values())
    assert dropped <= NOT_EMULATED_SHARE * tried[0], f"{dropped} of {tried[0]} not compared: {dict(not_emulated)}"
