"""Texture uploads: the direct path (client bytes are the stored texels) against GL's pixel transfer,
uploads in chunks against Mesa, NULL data, and GL_OUT_OF_MEMORY."""
import tracemalloc

import numpy as np
import pytest

import glcompat
from glcompat import constants as c
from glcompat import gl
from glcompat import pixels as px
from glcompat import textures
from scenes import ortho
from test_textures import textured_quad

EIGHT_BIT = [c.GL_ALPHA, c.GL_LUMINANCE, c.GL_LUMINANCE_ALPHA, c.GL_INTENSITY, c.GL_RGB, c.GL_RGBA,
             c.GL_ALPHA8, c.GL_LUMINANCE8, c.GL_LUMINANCE8_ALPHA8, c.GL_INTENSITY8, c.GL_RGB8, c.GL_RGBA8, 3, 4]


def _every_byte(shape, seed):
    """Bytes of ``shape`` (of at least 256 elements) in random order that hold each of the 256 values."""
    rng = np.random.default_rng(seed)
    return rng.permutation(np.resize(np.arange(256, dtype=np.uint8), shape).reshape(-1)).reshape(shape)


@pytest.mark.parametrize("internal", EIGHT_BIT)
@pytest.mark.parametrize("fmt", list(px.FORMAT_LAYOUT))
def test_direct_path_is_the_pixel_transfer_bit_for_bit(internal, fmt):
    """For GL_UNSIGNED_BYTE data and 8-bit internal formats the stored texels are taken from the
    client's bytes without floats; they must be exactly what GL's conversion (c / 255, rounded back
    to 8 bits) stores, for every byte value and every client format."""
    comps = px.FORMAT_LAYOUT[fmt][0]
    padded = np.zeros((4, 8, 12, comps), np.uint8)
    elements = padded[:, :, 1:10]     # strided, as rows padded by GL_UNPACK_ROW_LENGTH are
    elements[...] = _every_byte(elements.shape, seed=internal + fmt)
    sources = textures.direct_sources(fmt, c.GL_UNSIGNED_BYTE, internal)
    assert sources is not None
    direct = textures.pick(elements, sources, 255)
    converted = textures.converted_texels(elements, fmt, c.GL_UNSIGNED_BYTE, internal)
    assert direct.dtype == converted.dtype == np.uint8
    np.testing.assert_array_equal(direct, converted)


def test_direct_path_of_the_stored_layout_copies_nothing():
    image = _every_byte((1, 16, 16, 4), seed=1)
    chunks = list(textures.texel_chunks(image, c.GL_RGBA, c.GL_UNSIGNED_BYTE, c.GL_RGBA))
    assert len(chunks) == 1 and np.shares_memory(chunks[0][1], image)


@pytest.mark.parametrize("internal", [c.GL_RGB5, c.GL_RGBA12, c.GL_LUMINANCE4_ALPHA4, c.GL_ALPHA16])
def test_wider_or_narrower_formats_are_converted(internal):
    assert textures.direct_sources(c.GL_RGBA, c.GL_UNSIGNED_BYTE, internal) is None
    assert textures.direct_sources(c.GL_RGBA, c.GL_FLOAT, c.GL_RGBA8) is None


@pytest.mark.parametrize("depth,height,width,budget", [(5, 7, 3, 21), (5, 7, 3, 50), (2, 9, 4, 8), (1, 3, 10, 4)])
def test_row_boxes_cover_the_image_once(depth, height, width, budget):
    covered = np.zeros((depth, height), int)
    for z0, z1, y0, y1 in textures.row_boxes(depth, height, width, budget):
        assert (z1 - z0) * (y1 - y0) * width <= max(budget, width)
        covered[z0:z1, y0:y1] += 1
    assert (covered == 1).all()


def _volume_upload(g, data, fmt, gl_type, internal, size=(6, 5, 4)):
    """A 3-D image uploaded from the middle of a larger client array (row length, skips), then read
    back whole."""
    w, h, d = size
    g.glBindTexture(g.GL_TEXTURE_3D, g.glGenTextures(1))
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glPixelStorei(g.GL_UNPACK_ROW_LENGTH, data.shape[2])
    g.glPixelStorei(g.GL_UNPACK_IMAGE_HEIGHT, data.shape[1])
    g.glPixelStorei(g.GL_UNPACK_SKIP_PIXELS, 1)
    g.glPixelStorei(g.GL_UNPACK_SKIP_ROWS, 2)
    g.glPixelStorei(g.GL_UNPACK_SKIP_IMAGES, 1)
    g.glTexImage3D(g.GL_TEXTURE_3D, 0, internal, w, h, d, 0, fmt, gl_type, data)
    for pname in ("GL_UNPACK_ROW_LENGTH", "GL_UNPACK_IMAGE_HEIGHT", "GL_UNPACK_SKIP_PIXELS", "GL_UNPACK_SKIP_ROWS",
                  "GL_UNPACK_SKIP_IMAGES"):
        g.glPixelStorei(getattr(g, pname), 0)
    g.glPixelStorei(g.GL_PACK_ALIGNMENT, 1)
    return np.frombuffer(g.glGetTexImage(g.GL_TEXTURE_3D, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE), np.uint8).copy()


CHUNKED_CASES = [  # client format, type, internal format, client array
    (c.GL_RGB, c.GL_UNSIGNED_BYTE, c.GL_RGBA8, lambda rng: rng.integers(0, 256, (6, 9, 8, 3), dtype=np.uint8)),
    (c.GL_LUMINANCE, c.GL_UNSIGNED_BYTE, c.GL_LUMINANCE,
     lambda rng: rng.integers(0, 256, (6, 9, 8, 1), dtype=np.uint8)),
    (c.GL_RGBA, c.GL_FLOAT, c.GL_RGB5_A1, lambda rng: (rng.random((6, 9, 8, 4)) * 1.2 - 0.1).astype(np.float32)),
    (c.GL_LUMINANCE_ALPHA, c.GL_UNSIGNED_SHORT, c.GL_LUMINANCE12_ALPHA12,
     lambda rng: rng.integers(0, 65536, (6, 9, 8, 2), dtype=np.uint16)),
]


@pytest.mark.parametrize("fmt,gl_type,internal,make", CHUNKED_CASES)
def test_uploads_in_small_chunks_store_what_mesa_stores(mesa, ctx, monkeypatch, fmt, gl_type, internal, make):
    """Chunks of a few texels (boxes of rows inside slices, and of whole slices) against Mesa's texels."""
    data = make(np.random.default_rng(fmt + gl_type))
    _, expected = mesa.render(lambda g, u: _volume_upload(g, data, fmt, gl_type, internal), 8, 8)
    for budget in (7, 60):   # part of a slice, several slices
        monkeypatch.setattr(textures, "CONVERTED_CHUNK", budget)
        monkeypatch.setattr(textures, "DIRECT_CHUNK", budget * 4)
        glcompat.make_current(ctx)
        np.testing.assert_array_equal(_volume_upload(gl, data, fmt, gl_type, internal), expected)


def test_null_data_builds_no_client_array(ctx):
    gl.glBindTexture(c.GL_TEXTURE_2D, gl.glGenTextures(1))
    tracemalloc.start()
    gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGBA, 2048, 2048, 0, c.GL_RGBA, c.GL_FLOAT, None)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 1 << 20, f"{peak} bytes allocated for a 64 MiB image of NULL data"
    assert gl.glGetTexLevelParameteriv(c.GL_TEXTURE_2D, 0, c.GL_TEXTURE_WIDTH) == 2048


def _nearest_texture(g, target):
    """A new texture bound to ``target``, filtered GL_NEAREST, with rows unpacked unpadded."""
    g.glBindTexture(target, g.glGenTextures(1))
    for pname in (g.GL_TEXTURE_MIN_FILTER, g.GL_TEXTURE_MAG_FILTER):
        g.glTexParameteri(target, pname, g.GL_NEAREST)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)


# --- GL_OUT_OF_MEMORY ---------------------------------------------------------------------------------

def _volume_after_a_failed_image(errors, size):
    """A small 3-D texture drawn after a glTexImage3D of size**3 RGBA8 texels with NULL data; records
    the error the big image raised and the width of the level it left."""
    def scene(g, u):
        ortho(g)
        _nearest_texture(g, g.GL_TEXTURE_3D)
        g.glTexImage3D(g.GL_TEXTURE_3D, 0, g.GL_RGBA8, 4, 4, 4, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE,
                       np.random.default_rng(3).integers(0, 256, (4, 4, 4, 4), dtype=np.uint8))
        try:
            g.glTexImage3D(g.GL_TEXTURE_3D, 0, g.GL_RGBA8, size, size, size, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, None)
            errors.append(g.GL_NO_ERROR)
        except Exception as exc:   # PyOpenGL's GLError or glcompat's
            errors.append(exc.err)
        errors.append(int(g.glGetTexLevelParameteriv(g.GL_TEXTURE_3D, 0, g.GL_TEXTURE_WIDTH)))
        g.glEnable(g.GL_TEXTURE_3D)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
        g.glColor3f(1, 1, 1)
        g.glBegin(g.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            g.glTexCoord3f(s, t, 0.4)
            g.glVertex2f(4 + 56 * s, 4 + 56 * t)
        g.glEnd()
    return scene


def test_a_2048_cubed_volume_is_out_of_memory_and_the_context_goes_on(differential):
    """2048^3 RGBA8 is 32 GiB: within GL_MAX_3D_TEXTURE_SIZE, beyond what Mesa (and this machine)
    can allocate.  Both refuse at once with GL_OUT_OF_MEMORY, keep the level they had, and draw."""
    mesa_errors, ours = [], []
    mesa_side, our_side = _volume_after_a_failed_image(mesa_errors, 2048), _volume_after_a_failed_image(ours, 2048)
    differential(lambda g, u: (mesa_side if g is not gl else our_side)(g, u))
    assert mesa_errors == ours == [c.GL_OUT_OF_MEMORY, 4]


def test_out_of_memory_names_the_size_in_bytes(ctx):
    gl.glBindTexture(c.GL_TEXTURE_3D, gl.glGenTextures(1))
    with pytest.raises(glcompat.GLError) as raised:
        gl.glTexImage3D(c.GL_TEXTURE_3D, 0, c.GL_RGBA8, 2048, 2048, 2048, 0, c.GL_RGBA, c.GL_UNSIGNED_BYTE, None)
    assert raised.value.err == c.GL_OUT_OF_MEMORY
    assert f"{2048 ** 3 * 4} bytes" in raised.value.message
    assert gl.glGetTexLevelParameteriv(c.GL_TEXTURE_3D, 0, c.GL_TEXTURE_WIDTH) == 0


def test_out_of_memory_is_recorded_when_checking_is_off(ctx, monkeypatch):
    monkeypatch.setattr(glcompat, "ERROR_CHECKING", False)
    gl.glBindTexture(c.GL_TEXTURE_3D, gl.glGenTextures(1))
    gl.glTexImage3D(c.GL_TEXTURE_3D, 0, c.GL_RGBA8, 2048, 2048, 2048, 0, c.GL_RGBA, c.GL_UNSIGNED_BYTE, None)
    assert gl.glGetError() == c.GL_OUT_OF_MEMORY
    assert gl.glGetError() == c.GL_NO_ERROR


def test_the_drivers_own_refusal_is_mesas(differential):
    """1024^3 RGBA8 (4 GiB) fits this machine's memory check, so the GL driver decides; glcompat's
    llvmpipe answers as Mesa's (which refuses images over its own limit)."""
    mesa_errors, ours = [], []
    mesa_side, our_side = _volume_after_a_failed_image(mesa_errors, 1024), _volume_after_a_failed_image(ours, 1024)
    differential(lambda g, u: (mesa_side if g is not gl else our_side)(g, u))
    assert ours == mesa_errors


def test_memory_running_out_while_converting_is_out_of_memory(ctx, monkeypatch):
    def no_memory(*args, **kwargs):
        raise MemoryError
    monkeypatch.setattr(textures, "quantize", no_memory)
    gl.glBindTexture(c.GL_TEXTURE_2D, gl.glGenTextures(1))
    with pytest.raises(glcompat.GLError) as raised:
        gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGBA, 4, 4, 0, c.GL_RGBA, c.GL_FLOAT, np.zeros((4, 4, 4), np.float32))
    assert raised.value.err == c.GL_OUT_OF_MEMORY and "bytes" in raised.value.message
    monkeypatch.undo()
    gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGBA, 4, 4, 0, c.GL_RGBA, c.GL_FLOAT, np.ones((4, 4, 4), np.float32))
    assert gl.glGetError() == c.GL_NO_ERROR


def test_null_sub_image_writes_nothing(differential):
    def scene(g, u):
        ortho(g)
        _nearest_texture(g, g.GL_TEXTURE_2D)
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 4, 4, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE,
                       np.random.default_rng(5).integers(0, 256, (4, 4, 3), dtype=np.uint8))
        g.glTexSubImage2D(g.GL_TEXTURE_2D, 0, 1, 1, 2, 2, g.GL_RGB, g.GL_UNSIGNED_BYTE, None)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
        textured_quad(g)
    differential(scene)
