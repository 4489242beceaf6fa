"""glReadPixels of every GL 1.x format and component type -- colour channels, BGR(A), luminance,
depth and stencil -- equal to Mesa's values for the same frame, in PyOpenGL's return types."""
import numpy as np
import pytest

import glcompat
import glcompat.gl as gl
from oracle import glcompat_error

FORMATS = ("GL_RGBA", "GL_RGB", "GL_BGRA", "GL_BGR", "GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA", "GL_LUMINANCE",
           "GL_LUMINANCE_ALPHA", "GL_DEPTH_COMPONENT", "GL_STENCIL_INDEX")
TYPES = ("GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT", "GL_FLOAT", "GL_UNSIGNED_INT", "GL_INT")


def frame(g):
    """Overlapping triangles of several colours and depths, each incrementing the stencil."""
    g.glClearColor(0.1, 0.2, 0.3, 0.4)
    g.glClearDepth(0.75)
    g.glClearStencil(3)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT | g.GL_STENCIL_BUFFER_BIT)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glEnable(g.GL_STENCIL_TEST)
    g.glStencilFunc(g.GL_ALWAYS, 0, 0xFF)
    g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_INCR)
    rng = np.random.default_rng(3)
    g.glBegin(g.GL_TRIANGLES)
    for _ in range(12):
        for _ in range(3):
            g.glColor4f(*rng.uniform(0, 1, 4))
            g.glVertex3f(*rng.uniform(-1, 1, 3))
    g.glEnd()


def read_all(g):
    out = {}
    for fmt in FORMATS:
        for typ in TYPES:
            if fmt in ("GL_LUMINANCE", "GL_LUMINANCE_ALPHA") and typ in ("GL_UNSIGNED_INT", "GL_INT"):
                continue   # Mesa converts an unclamped sum there (it overflows to 0 past 1); GL clamps
            out[fmt, typ] = g.glReadPixels(1, 2, 13, 9, getattr(g, fmt), getattr(g, typ))
    return out


def test_every_format_and_type_equals_mesas(mesa):
    def scene(g, u):
        frame(g)
        return read_all(g)
    expected = mesa.render(scene, 16, 16)[1]
    with glcompat.create_context(16, 16):
        got = scene(gl, None)
    assert set(got) == set(expected)
    for key, want in expected.items():
        have = got[key]
        assert type(have) is type(want), key
        if isinstance(want, bytes):
            assert have == want, key
        else:
            assert have.shape == want.shape and have.dtype == want.dtype, (key, have.shape, want.shape)
            np.testing.assert_array_equal(have, want, err_msg=str(key))


@pytest.mark.parametrize("call, expected", [
    (lambda g: g.glReadPixels(0, 0, 1, 1, g.GL_COLOR_INDEX + 0x1000, g.GL_FLOAT), gl.GL_INVALID_ENUM),
    (lambda g: g.glReadPixels(0, 0, 1, 1, g.GL_RGBA, g.GL_TEXTURE_2D), gl.GL_INVALID_ENUM),
    (lambda g: g.glReadPixels(0, 0, 1, 1, g.GL_RED, g.GL_UNSIGNED_SHORT_5_6_5), gl.GL_INVALID_OPERATION),
    (lambda g: g.glReadPixels(0, 0, -1, 1, g.GL_DEPTH_COMPONENT, g.GL_FLOAT), gl.GL_INVALID_VALUE),
])
def test_bad_reads_give_gls_errors(ctx, call, expected):
    """GL 1.5, 4.3.2 (PyOpenGL refuses these itself before Mesa sees them, so the codes are the
    specification's); nothing is read."""
    assert glcompat_error(call) == expected != 0


def test_reads_partly_outside_the_framebuffer_and_into_an_array(mesa):
    """Pixels outside the framebuffer read as 0 (GL leaves them undefined; Mesa gives 0), and an
    array passed to glReadPixels is filled and returned, as PyOpenGL does."""
    def scene(g, u):
        frame(g)
        outside = g.glReadPixels(10, 12, 10, 8, g.GL_RGBA, g.GL_FLOAT)
        depth = g.glReadPixels(-3, -2, 6, 5, g.GL_DEPTH_COMPONENT, g.GL_FLOAT)
        into = np.zeros((9, 13, 4), np.uint8)
        filled = g.glReadPixels(1, 2, 13, 9, g.GL_RGBA, g.GL_UNSIGNED_BYTE, into)
        return outside, depth, np.asarray(filled).copy(), into.copy()
    expected = mesa.render(scene, 16, 16)[1]
    with glcompat.create_context(16, 16):
        got = scene(gl, None)
    for have, want in zip(got, expected):
        assert have.shape == want.shape
        np.testing.assert_array_equal(have, want)
    assert got[0][..., :3].reshape(-1, 3)[-1].tolist() == [0, 0, 0] and got[3].any()


def test_a_read_into_an_array_follows_the_pack_state(mesa):
    def scene(g, u):
        frame(g)
        g.glPixelStorei(g.GL_PACK_ROW_LENGTH, 7)
        g.glPixelStorei(g.GL_PACK_SKIP_ROWS, 1)
        g.glPixelStorei(g.GL_PACK_SKIP_PIXELS, 2)
        g.glPixelStorei(g.GL_PACK_ALIGNMENT, 8)
        into = np.zeros(200, np.uint8)
        g.glReadPixels(3, 4, 4, 3, g.GL_RGB, g.GL_UNSIGNED_BYTE, into)
        for pname, value in ((g.GL_PACK_ROW_LENGTH, 0), (g.GL_PACK_SKIP_ROWS, 0), (g.GL_PACK_SKIP_PIXELS, 0),
                             (g.GL_PACK_ALIGNMENT, 4)):
            g.glPixelStorei(pname, value)
        return into
    expected = mesa.render(scene, 16, 16)[1]
    with glcompat.create_context(16, 16):
        got = scene(gl, None)
    assert expected.any()
    np.testing.assert_array_equal(got, expected)
