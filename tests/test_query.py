"""glGet*, glIsEnabled, glGetString, glReadPixels: the values and the Python types PyOpenGL gives
for the same calls on Mesa."""
import numpy as np
import pytest

import glcompat
from glcompat import constants as c
from glcompat import gl

PNAMES = ["GL_MATRIX_MODE", "GL_VIEWPORT", "GL_DEPTH_RANGE", "GL_CURRENT_COLOR", "GL_CURRENT_NORMAL",
          "GL_CURRENT_TEXTURE_COORDS", "GL_COLOR_CLEAR_VALUE", "GL_DEPTH_CLEAR_VALUE", "GL_STENCIL_CLEAR_VALUE",
          "GL_DEPTH_FUNC", "GL_DEPTH_WRITEMASK", "GL_COLOR_WRITEMASK", "GL_CULL_FACE_MODE", "GL_FRONT_FACE",
          "GL_SHADE_MODEL", "GL_POLYGON_MODE", "GL_POLYGON_OFFSET_FACTOR", "GL_POLYGON_OFFSET_UNITS",
          "GL_POINT_SIZE", "GL_LINE_WIDTH", "GL_LINE_STIPPLE_PATTERN", "GL_LINE_STIPPLE_REPEAT",
          "GL_SCISSOR_BOX", "GL_DEPTH_TEST", "GL_CULL_FACE", "GL_SCISSOR_TEST", "GL_LINE_STIPPLE",
          "GL_DITHER", "GL_PERSPECTIVE_CORRECTION_HINT", "GL_ATTRIB_STACK_DEPTH", "GL_MAX_ATTRIB_STACK_DEPTH",
          "GL_MODELVIEW_STACK_DEPTH", "GL_MAX_MODELVIEW_STACK_DEPTH", "GL_STENCIL_WRITEMASK",
          "GL_MAX_VIEWPORT_DIMS", "GL_RED_BITS", "GL_ALPHA_BITS"]
GETTERS = ["glGetBooleanv", "glGetIntegerv", "glGetFloatv", "glGetDoublev"]


def _state(g, u):
    g.glColor4f(0.25, 0.5, 0.75, 1.0)
    g.glNormal3f(0.1, -0.5, 0.9)
    g.glTexCoord3f(0.5, 0.25, 2.0)
    g.glClearColor(0.1, 0.2, 0.3, 0.4)
    g.glClearDepth(0.6)
    g.glClearStencil(7)
    g.glDepthFunc(g.GL_GEQUAL)
    g.glDepthMask(g.GL_FALSE)
    g.glColorMask(1, 0, 1, 0)
    g.glCullFace(g.GL_FRONT)
    g.glFrontFace(g.GL_CW)
    g.glShadeModel(g.GL_FLAT)
    g.glPolygonMode(g.GL_FRONT_AND_BACK, g.GL_LINE)
    g.glPolygonOffset(1.5, 2.0)
    g.glPointSize(4.0)
    g.glLineWidth(3.0)
    g.glLineStipple(3, 0xF0F0)
    g.glScissor(1, 2, 30, 40)
    g.glViewport(2, 3, 50, 60)
    g.glDepthRange(0.2, 0.9)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glEnable(g.GL_SCISSOR_TEST)
    g.glEnable(g.GL_LINE_STIPPLE)
    g.glDisable(g.GL_DITHER)
    g.glHint(g.GL_PERSPECTIVE_CORRECTION_HINT, g.GL_NICEST)
    g.glStencilMask(0x3C)
    g.glPushAttrib(g.GL_ENABLE_BIT)
    g.glPushMatrix()
    out = {}
    for getter in GETTERS:
        for name in PNAMES:
            out[getter, name] = getattr(g, getter)(getattr(g, name))
    out["enabled"] = [g.glIsEnabled(getattr(g, n)) for n in ("GL_DEPTH_TEST", "GL_CULL_FACE", "GL_DITHER")]
    return out


def test_get_values_and_types_match_pyopengl(mesa, ctx):
    _, expected = mesa.render(_state, 64, 64)
    got = _state(gl, None)
    for key in [k for k in expected if k != "enabled"]:
        e, g_ = expected[key], got[key]
        assert type(g_) is type(e), (key, type(g_), type(e))
        assert np.asarray(g_).dtype == np.asarray(e).dtype and np.shape(g_) == np.shape(e), (key, g_, e)
        if key[0] == "glGetIntegerv":
            # colour-like values map [0, 1] to [0, 2^31-1]; float32 rounding can move the last units
            np.testing.assert_allclose(np.asarray(g_, np.float64), np.asarray(e, np.float64), rtol=1e-6, atol=128,
                                       err_msg=str(key))
        else:
            np.testing.assert_allclose(np.asarray(g_, np.float64), np.asarray(e, np.float64), rtol=1e-6,
                                       err_msg=str(key))
    assert got["enabled"] == expected["enabled"] and all(type(v) is int for v in got["enabled"])


def test_get_unknown_pname_is_invalid_enum(ctx):
    with pytest.raises(glcompat.GLError, match="GL_TEXTURE_ENV_MODE") as info:
        gl.glGetIntegerv(c.GL_TEXTURE_ENV_MODE)
    assert info.value.err == c.GL_INVALID_ENUM


def _read(g, u):
    g.glClearColor(1.0, 0.5, 0.25, 1.0)
    g.glClear(g.GL_COLOR_BUFFER_BIT)
    g.glColor3f(0, 0, 1)
    g.glRectf(-1, -1, 0, 0)
    return {(f, t): g.glReadPixels(1, 2, 5, 3, getattr(g, f), getattr(g, t)) for f in ("GL_RGB", "GL_RGBA")
            for t in ("GL_UNSIGNED_BYTE", "GL_FLOAT")}


def test_read_pixels_matches_pyopengl(mesa, ctx):
    _, expected = mesa.render(_read, 64, 64)
    got = _read(gl, None)
    for key, e in expected.items():
        g_ = got[key]
        assert type(g_) is type(e), key
        if isinstance(e, bytes):
            assert g_ == e, key
        else:
            assert g_.shape == e.shape and g_.dtype == e.dtype, (key, g_.shape, e.shape)
            np.testing.assert_array_equal(g_, e)


def test_get_string(ctx):
    assert gl.glGetString(c.GL_VERSION).startswith(b"2.0")   # GL 1.x with GLSL 1.20 programs
    assert gl.glGetString(c.GL_SHADING_LANGUAGE_VERSION).startswith(b"1.20")
    assert gl.glGetString(c.GL_VENDOR) == b"glcompat"
    core = ctx.mgl.info["GL_RENDERER"].encode()   # the core context's renderer: llvmpipe here, a GPU elsewhere
    assert core and gl.glGetString(c.GL_RENDERER) == b"glcompat on " + core
    with pytest.raises(glcompat.GLError):
        gl.glGetString(0x1234)


def test_constants_have_khronos_values():
    assert (c.GL_QUADS, c.GL_FOG, c.GL_POLYGON, c.GL_TEXTURE_2D, c.GL_RGBA) == (7, 0x0B60, 9, 0x0DE1, 0x1908)
    from OpenGL import GL as real
    names = [n for n in dir(real) if n.startswith("GL_") and isinstance(getattr(real, n), int)]
    ours = vars(glcompat.gl)
    missing = [n for n in names if n not in ours]
    # GL_TIMEOUT_IGNORED is 0xFFFFFFFFFFFFFFFF in glext.h; PyOpenGL stores it as a signed -1.
    wrong = [n for n in names if n in ours and int(ours[n]) != int(getattr(real, n)) and n != "GL_TIMEOUT_IGNORED"]
    assert not wrong, wrong[:10]
    assert len(missing) < 0.05 * len(names), missing[:20]
