"""Pixel transfer (glPixelTransfer's scales, biases and shifts, glPixelMap's maps) on every path GL
applies it to -- glDrawPixels, glCopyPixels, glReadPixels, glTexImage2D and glCopyTexImage2D -- against
Mesa: images at the project's bar, values read back equal.  Each drawing scene ends by putting the
transfer back to the identity: the oracle reads its image with glReadPixels, which the transfer
would change too."""
import numpy as np
import pytest

import glcompat
import glcompat.gl as gl
from oracle import glcompat_error, mesa_error


def _colour_transfer(g):
    g.glPixelTransferf(g.GL_RED_SCALE, 0.5)
    g.glPixelTransferf(g.GL_GREEN_SCALE, 1.5)
    g.glPixelTransferf(g.GL_BLUE_BIAS, 0.25)
    g.glPixelTransferf(g.GL_ALPHA_SCALE, -1.0)
    g.glPixelTransferf(g.GL_ALPHA_BIAS, 1.0)


def _maps(g):
    g.glPixelMapfv(g.GL_PIXEL_MAP_R_TO_R, 4, np.array([0.0, 0.9, 0.3, 1.0], np.float32))
    g.glPixelMapusv(g.GL_PIXEL_MAP_G_TO_G, 3, np.array([65535, 0, 32768], np.uint16))
    g.glPixelMapfv(g.GL_PIXEL_MAP_B_TO_B, 256, np.sqrt(np.linspace(0, 1, 256)).astype(np.float32))
    g.glPixelMapuiv(g.GL_PIXEL_MAP_A_TO_A, 2, np.array([0xFFFFFFFF, 0x40000000], np.uint32))
    g.glPixelTransferi(g.GL_MAP_COLOR, g.GL_TRUE)


def identity(g):
    for name in ("GL_RED_SCALE", "GL_GREEN_SCALE", "GL_BLUE_SCALE", "GL_ALPHA_SCALE"):
        g.glPixelTransferf(getattr(g, name), 1.0)
    for name in ("GL_RED_BIAS", "GL_GREEN_BIAS", "GL_BLUE_BIAS", "GL_ALPHA_BIAS"):
        g.glPixelTransferf(getattr(g, name), 0.0)
    g.glPixelTransferi(g.GL_MAP_COLOR, g.GL_FALSE)
    g.glPixelTransferi(g.GL_MAP_STENCIL, g.GL_FALSE)
    g.glPixelTransferi(g.GL_INDEX_SHIFT, 0)
    g.glPixelTransferi(g.GL_INDEX_OFFSET, 0)


def _image(n=16):
    y, x = np.mgrid[0:n, 0:n] / (n - 1.0)
    return np.stack([x, y, x * y, 1.0 - 0.5 * x], -1).astype(np.float32)


def test_draw_pixels_through_scale_and_bias(differential):
    data = _image() * 1.6 - 0.3   # float data beyond [0, 1]: the transfer sees it unclamped

    def scene(g, u):
        _colour_transfer(g)
        g.glRasterPos2f(-0.9, -0.9)
        g.glPixelZoom(3.0, 3.0)
        g.glDrawPixels(16, 16, g.GL_RGBA, g.GL_FLOAT, data)
        g.glRasterPos2f(0.5, 0.5)
        g.glPixelZoom(1.0, 1.0)
        g.glDrawPixels(16, 16, g.GL_LUMINANCE, g.GL_UNSIGNED_BYTE, (_image()[..., 0] * 255).astype(np.uint8))
        identity(g)
    differential(scene)


MAPS = ((0.0, 0.9, 0.3, 1.0), (1.0, 0.0, 32768 / 65535), tuple(np.sqrt(np.linspace(0, 1, 256)).astype(np.float32)),
        (1.0, 0x40000000 / 0xFFFFFFFF))


def _spec_transfer(rgba):
    """GL 2.1, 3.6.5 in float64: scale and bias, clamped, each component looked up in its map at
    the nearest index (ties to even, as Mesa's software path)."""
    out = np.clip(rgba * (0.5, 1.5, 1.0, -1.0) + (0.0, 0.0, 0.25, 1.0), 0.0, 1.0)
    for k, table in enumerate(MAPS):
        table = np.asarray(table, np.float32)
        out[..., k] = table[np.rint(np.float32(out[..., k]) * np.float32(len(table) - 1)).astype(int)]
    return out


def test_draw_and_copy_pixels_through_the_maps_as_gl_says(ctx):
    """With GL_MAP_COLOR, each component is looked up in its own map.  Here against the
    specification's formula, not Mesa: Mesa's llvmpipe draws and copies pixel rectangles on the GPU
    with a lookup texture that maps red and green only, and at the nearest texel (floor(c * size))
    instead of the nearest index; its software paths (glReadPixels, glTexImage, glCopyTexImage)
    follow the specification and are compared with below."""
    data = _image() * 1.6 - 0.3
    _colour_transfer(gl)
    _maps(gl)
    gl.glRasterPos2f(-1, -1)
    gl.glDrawPixels(16, 16, gl.GL_RGBA, gl.GL_FLOAT, data)
    identity(gl)
    expected = np.rint(np.float32(_spec_transfer(data.astype(np.float64))) * np.float32(255)).astype(np.uint8)
    drawn = ctx.read_pixels()[::-1][:16, :16]
    np.testing.assert_array_equal(drawn, expected)
    _colour_transfer(gl)
    _maps(gl)
    gl.glRasterPos2f(0, 0)
    gl.glCopyPixels(0, 0, 16, 16, gl.GL_COLOR)   # the drawn bytes through the transfer once more
    identity(gl)
    again = np.rint(np.float32(_spec_transfer(drawn / 255.0)) * np.float32(255)).astype(np.uint8)
    np.testing.assert_array_equal(ctx.read_pixels()[::-1][32:48, 32:48], again)


def test_copy_pixels_and_copy_tex_image_through_the_transfer(differential):
    def scene(g, u):
        g.glRasterPos2f(-1, -1)
        g.glDrawPixels(16, 16, g.GL_RGBA, g.GL_FLOAT, _image())
        _colour_transfer(g)
        g.glRasterPos2f(-0.4, -1)
        g.glCopyPixels(0, 0, 16, 16, g.GL_COLOR)
        _maps(g)
        g.glBindTexture(g.GL_TEXTURE_2D, g.glGenTextures(1))
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_NEAREST)
        g.glCopyTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA, 0, 0, 16, 16, 0)
        identity(g)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
        g.glBegin(g.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            g.glTexCoord2f(s, t)
            g.glVertex2f(0.2 + 0.7 * s, 0.2 + 0.7 * t)
        g.glEnd()
    differential(scene)


@pytest.mark.parametrize("internal", ["GL_RGBA", "GL_LUMINANCE_ALPHA", "GL_RGB5_A1"])
def test_tex_image_through_the_transfer(differential, internal):
    def scene(g, u):
        _colour_transfer(g)
        _maps(g)
        g.glBindTexture(g.GL_TEXTURE_2D, g.glGenTextures(1))
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_NEAREST)
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, getattr(g, internal), 16, 16, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE,
                       (_image() * 255).astype(np.uint8))
        g.glPixelTransferf(g.GL_RED_BIAS, 0.5)
        g.glTexSubImage2D(g.GL_TEXTURE_2D, 0, 4, 4, 8, 8, g.GL_RGB, g.GL_FLOAT, _image(8)[..., :3])
        g.glEnable(g.GL_TEXTURE_2D)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
        g.glRectf(-0.9, -0.9, 0.9, 0.9)
        identity(g)
    differential(scene)


def _read_back(g):
    out = {}
    for fmt, typ in (("GL_RGBA", "GL_FLOAT"), ("GL_RGBA", "GL_UNSIGNED_BYTE"), ("GL_LUMINANCE", "GL_FLOAT"),
                     ("GL_BGR", "GL_UNSIGNED_SHORT"), ("GL_RGB", "GL_UNSIGNED_SHORT_5_6_5"), ("GL_ALPHA", "GL_BYTE")):
        out[fmt, typ] = g.glReadPixels(2, 3, 11, 7, getattr(g, fmt), getattr(g, typ))
    return out


def test_read_pixels_through_the_transfer(mesa):
    def scene(g, u):
        g.glRasterPos2f(-1, -1)
        g.glDrawPixels(16, 16, g.GL_RGBA, g.GL_FLOAT, _image())
        _colour_transfer(g)
        _maps(g)
        return _read_back(g)
    expected = mesa.render(scene, 16, 16)[1]
    with glcompat.create_context(16, 16):
        got = scene(gl, None)
    for key, want in expected.items():
        have = got[key]
        if isinstance(want, bytes):
            assert have == want, key
        elif want.dtype == np.float32:
            np.testing.assert_allclose(have, want, atol=1e-6, err_msg=str(key))
        else:
            assert have.dtype == want.dtype and have.shape == want.shape, key
            np.testing.assert_array_equal(have, want, err_msg=str(key))


def test_depth_scale_and_bias(mesa):
    """Depth pixels scaled and biased on the way in and on the way out; the depths read back agree
    to 2^-22 (glcompat passes each depth through a float32 vertex)."""
    def scene(g, u):
        g.glClearDepth(1.0)
        g.glClear(g.GL_DEPTH_BUFFER_BIT)
        g.glPixelTransferf(g.GL_DEPTH_SCALE, 0.5)
        g.glPixelTransferf(g.GL_DEPTH_BIAS, 0.2)
        g.glRasterPos2f(-1, -1)
        g.glDrawPixels(16, 16, g.GL_DEPTH_COMPONENT, g.GL_FLOAT, _image()[..., 0] * 1.4 - 0.2)
        g.glPixelTransferf(g.GL_DEPTH_SCALE, 2.0)
        g.glPixelTransferf(g.GL_DEPTH_BIAS, -0.3)
        return g.glReadPixels(0, 0, 16, 16, g.GL_DEPTH_COMPONENT, g.GL_FLOAT)
    expected = mesa.render(scene, 16, 16)[1]
    with glcompat.create_context(16, 16):
        got = scene(gl, None)
    np.testing.assert_allclose(got, expected, atol=2.0 ** -22)


def test_stencil_shift_offset_and_map(ctx, mesa):
    """Stencil indices are shifted, offset and mapped on the way in (against the specification:
    Mesa's llvmpipe writes glDrawPixels' stencil indices untransferred) and on the way out
    (glReadPixels, against Mesa)."""
    pattern = (np.arange(16 * 16).reshape(16, 16) % 5).astype(np.uint8)
    gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 2)
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 1)
    gl.glPixelMapuiv(gl.GL_PIXEL_MAP_S_TO_S, 32, np.arange(32, dtype=np.uint32)[::-1].copy())
    gl.glPixelTransferi(gl.GL_MAP_STENCIL, gl.GL_TRUE)
    gl.glRasterPos2f(-1, -1)
    gl.glDrawPixels(16, 16, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, pattern)
    identity(gl)
    written = np.frombuffer(gl.glReadPixels(0, 0, 16, 16, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE), np.uint8)
    np.testing.assert_array_equal(written.reshape(16, 16), 31 - ((pattern.astype(int) << 2) + 1))

    def read(g, u):
        g.glClearStencil(0)
        g.glClear(g.GL_STENCIL_BUFFER_BIT)
        g.glEnable(g.GL_STENCIL_TEST)
        g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_INCR)
        for k in range(5):
            g.glRectf(-1 + 0.3 * k, -1, 1, 1 - 0.3 * k)
        g.glPixelTransferi(g.GL_INDEX_SHIFT, 1)
        g.glPixelTransferi(g.GL_INDEX_OFFSET, 3)
        out = g.glReadPixels(0, 0, 16, 16, g.GL_STENCIL_INDEX, g.GL_UNSIGNED_BYTE)
        identity(g)
        return out
    expected = mesa.render(read, 16, 16)[1]
    with glcompat.create_context(16, 16):
        assert read(gl, None) == expected


def test_the_state_reads_back_as_mesas(mesa):
    def scene(g, u):
        _colour_transfer(g)
        _maps(g)
        g.glPixelTransferi(g.GL_INDEX_SHIFT, -3)
        values = {name: float(g.glGetFloatv(getattr(g, name))) for name in (
            "GL_RED_SCALE", "GL_GREEN_SCALE", "GL_BLUE_BIAS", "GL_ALPHA_SCALE", "GL_ALPHA_BIAS", "GL_DEPTH_SCALE",
            "GL_MAP_COLOR", "GL_INDEX_SHIFT", "GL_PIXEL_MAP_R_TO_R_SIZE", "GL_PIXEL_MAP_B_TO_B_SIZE",
            "GL_PIXEL_MAP_S_TO_S_SIZE", "GL_MAX_PIXEL_MAP_TABLE")}
        values["r"] = tuple(g.glGetPixelMapfv(g.GL_PIXEL_MAP_R_TO_R))
        values["g"] = tuple(g.glGetPixelMapusv(g.GL_PIXEL_MAP_G_TO_G))
        return values
    expected = mesa.render(scene, 8, 8)[1]
    with glcompat.create_context(8, 8):
        got = scene(gl, None)
    assert got.keys() == expected.keys()
    for key in expected:
        np.testing.assert_allclose(got[key], expected[key], rtol=1e-6, err_msg=key)


@pytest.mark.parametrize("call, err", [
    (lambda g: g.glPixelTransferf(g.GL_TEXTURE_2D, 1.0), gl.GL_INVALID_ENUM),
    (lambda g: g.glPixelMapfv(g.GL_PIXEL_MAP_S_TO_S, 3, np.zeros(3, np.float32)), gl.GL_INVALID_VALUE),
    (lambda g: g.glPixelMapfv(g.GL_PIXEL_MAP_R_TO_R, 0, np.zeros(1, np.float32)), gl.GL_INVALID_VALUE),
    (lambda g: g.glPixelMapfv(g.GL_TEXTURE_2D, 1, np.zeros(1, np.float32)), gl.GL_INVALID_ENUM),
])
def test_errors(ctx, mesa, call, err):
    assert mesa_error(mesa, call) == err
    assert glcompat_error(call) == err


def _index_maps(g):
    ramp = np.linspace(0.0, 1.0, 16, dtype=np.float32)
    g.glPixelMapfv(g.GL_PIXEL_MAP_I_TO_R, 16, ramp)
    g.glPixelMapfv(g.GL_PIXEL_MAP_I_TO_G, 16, ramp[::-1].copy())
    g.glPixelMapfv(g.GL_PIXEL_MAP_I_TO_B, 8, (ramp[:8] * 2) % 1.0)
    g.glPixelMapfv(g.GL_PIXEL_MAP_I_TO_A, 1, np.ones(1, np.float32))
    return ramp


@pytest.mark.parametrize("type_", ["GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_FLOAT"])
def test_colour_index_pixels_in_rgba_mode(differential, type_):
    """GL_COLOR_INDEX pixels become colours through the I_TO_R/G/B/A maps, each index masked to
    the map's size."""
    indices = (np.arange(16 * 12).reshape(12, 16) % 23).astype(
        {"GL_UNSIGNED_BYTE": np.uint8, "GL_UNSIGNED_SHORT": np.uint16, "GL_FLOAT": np.float32}[type_])

    def scene(g, u):
        _index_maps(g)
        g.glRasterPos2f(-0.9, -0.9)
        g.glPixelZoom(3.0, 4.0)
        g.glDrawPixels(16, 12, g.GL_COLOR_INDEX, getattr(g, type_), indices)
    differential(scene)


def test_colour_index_pixels_are_shifted_and_offset_as_gl_says(ctx):
    """The index shift and offset come before the maps (GL 2.1, 3.6.5), and the RGBA scale and bias
    do not apply: they are arithmetic on RGBA groups, which comes before the index lookup (Mesa's
    software path, glTexImage of indices, agrees) -- against the specification: Mesa's llvmpipe
    draws index rectangles on the GPU with the maps alone."""
    ramp = _index_maps(gl)
    gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 1)
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 3)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.8)
    gl.glPixelTransferf(gl.GL_BLUE_BIAS, 0.1)
    gl.glRasterPos2f(-1, -1)
    gl.glDrawPixels(8, 1, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE, np.arange(8, dtype=np.uint8))
    identity(gl)
    index = np.arange(8) * 2 + 3
    expected = np.stack([ramp[index & 15], ramp[::-1][index & 15], ((ramp[:8] * 2) % 1.0)[index & 7], np.ones(8)], -1)
    drawn = ctx.read_pixels()[::-1][0, :8]
    np.testing.assert_array_equal(drawn, np.rint(np.float32(np.clip(expected, 0, 1)) * np.float32(255)))


def test_pixel_maps_are_in_no_attribute_group_and_are_stored_as_mesa_stores_them(mesa):
    """glPopAttrib(GL_PIXEL_MODE_BIT) restores the transfer's scalars but not the maps; a map's
    indices are rounded and its colours clamped when given."""
    def scene(g, u):
        g.glPushAttrib(g.GL_PIXEL_MODE_BIT)
        g.glPixelTransferf(g.GL_RED_SCALE, 0.5)
        g.glPixelMapfv(g.GL_PIXEL_MAP_R_TO_R, 4, np.array([0.1, -0.5, 1.5, 0.7], np.float32))
        g.glPixelMapfv(g.GL_PIXEL_MAP_S_TO_S, 2, np.array([0.0, 3.7], np.float32))
        g.glPopAttrib()
        return (float(g.glGetFloatv(g.GL_RED_SCALE)), int(g.glGetIntegerv(g.GL_PIXEL_MAP_R_TO_R_SIZE)),
                tuple(np.round(g.glGetPixelMapfv(g.GL_PIXEL_MAP_R_TO_R), 6)),
                tuple(g.glGetPixelMapfv(g.GL_PIXEL_MAP_S_TO_S)))   # (Mesa's uiv form of it gives float bits)
    expected = mesa.render(scene, 8, 8)[1]
    with glcompat.create_context(8, 8):
        assert scene(gl, None) == expected


@pytest.mark.parametrize("type_", ["GL_BYTE", "GL_SHORT"])
def test_signed_depth_pixels_convert_as_table_2_9(mesa, type_):
    values = np.array([[-128, -1, 0, 3, 64, 127]], np.int8) if type_ == "GL_BYTE" else \
        np.array([[-32768, -1, 0, 3, 9000, 32767]], np.int16)

    def scene(g, u):
        g.glRasterPos2f(-1, -1)
        g.glDrawPixels(6, 1, g.GL_DEPTH_COMPONENT, getattr(g, type_), values)
        return g.glReadPixels(0, 0, 6, 1, g.GL_DEPTH_COMPONENT, g.GL_FLOAT)
    expected = mesa.render(scene, 6, 1)[1]
    with glcompat.create_context(6, 1):
        np.testing.assert_allclose(scene(gl, None), expected, atol=2.0 ** -22)
