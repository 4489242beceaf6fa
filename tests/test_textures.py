"""Textures against Mesa: formats, pixel transfer, filters, wrap modes, mipmaps, the texture
environment, COMBINE, multitexture, texgen, cube maps; and the hard cases."""
import numpy as np
import pytest

import glcompat
from glcompat import constants as c
from glcompat import gl
from scenes import ortho, perspective, sphere


def texels(w, h, comps=4, seed=0):
    """A deterministic image with distinct texels."""
    rng = np.random.default_rng(seed)
    img = rng.integers(0, 256, size=(h, w, comps), dtype=np.uint8)
    img[..., 0] = np.linspace(0, 255, w, dtype=np.uint8)[None, :]
    return img


def textured_quad(g, x0=4.3, y0=4.2, x1=59.7, y1=59.6, s=(0.0, 1.0), t=(0.0, 1.0), color=(0.9, 0.6, 0.3, 0.7)):
    g.glColor4f(*color)
    g.glBegin(g.GL_QUADS)
    g.glTexCoord2f(s[0], t[0]); g.glVertex2f(x0, y0)
    g.glTexCoord2f(s[1], t[0]); g.glVertex2f(x1, y0)
    g.glTexCoord2f(s[1], t[1]); g.glVertex2f(x1, y1)
    g.glTexCoord2f(s[0], t[1]); g.glVertex2f(x0, y1)
    g.glEnd()


def make_texture(g, image, internal=None, fmt=None, gl_type=None, mag="GL_NEAREST", min_="GL_NEAREST"):
    tex = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, tex)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, getattr(g, mag))
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, getattr(g, min_))
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    h, w = image.shape[:2]
    comps = image.shape[2] if image.ndim == 3 else 1
    fmt = fmt if fmt is not None else {1: g.GL_LUMINANCE, 2: g.GL_LUMINANCE_ALPHA, 3: g.GL_RGB, 4: g.GL_RGBA}[comps]
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, internal if internal is not None else fmt, w, h, 0, fmt,
                   gl_type if gl_type is not None else g.GL_UNSIGNED_BYTE, image)
    return tex


BASES = ["GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY", "GL_RGB", "GL_RGBA"]
MODES = ["GL_MODULATE", "GL_REPLACE", "GL_DECAL", "GL_BLEND", "GL_ADD"]


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("internal", BASES)
def test_env_mode_per_base_format(differential, internal, mode):
    """GL 1.5 tables 3.22/3.23: each classic mode for each base format."""
    def scene(g, u):
        ortho(g)
        g.glClearColor(0.1, 0.2, 0.3, 0.4)
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        make_texture(g, texels(8, 8), internal=getattr(g, internal), fmt=g.GL_RGBA)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, getattr(g, mode))
        g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, (0.2, 0.9, 0.4, 0.6))
        textured_quad(g)
    differential(scene)


SIZED = ["GL_ALPHA4", "GL_ALPHA8", "GL_ALPHA16", "GL_LUMINANCE4", "GL_LUMINANCE8", "GL_LUMINANCE16",
         "GL_LUMINANCE4_ALPHA4", "GL_LUMINANCE6_ALPHA2", "GL_LUMINANCE8_ALPHA8", "GL_LUMINANCE12_ALPHA4",
         "GL_INTENSITY4", "GL_INTENSITY8", "GL_INTENSITY16", "GL_R3_G3_B2", "GL_RGB4", "GL_RGB5", "GL_RGB8",
         "GL_RGB10", "GL_RGB12", "GL_RGB16", "GL_RGBA2", "GL_RGBA4", "GL_RGB5_A1", "GL_RGBA8", "GL_RGB10_A2",
         "GL_RGBA12", "GL_RGBA16", 1, 2, 3, 4]


@pytest.mark.parametrize("internal", SIZED, ids=str)
def test_sized_internal_formats(differential, internal):
    def scene(g, u):
        ortho(g)
        fmt = internal if isinstance(internal, int) else getattr(g, internal)
        make_texture(g, texels(16, 16, seed=3), internal=fmt, fmt=g.GL_RGBA)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
        textured_quad(g)
    differential(scene)


CLIENT = [("GL_RGB", "GL_UNSIGNED_BYTE"), ("GL_RGBA", "GL_BYTE"), ("GL_RGBA", "GL_UNSIGNED_SHORT"),
          ("GL_RGB", "GL_SHORT"), ("GL_RGBA", "GL_UNSIGNED_INT"), ("GL_RGB", "GL_INT"), ("GL_RGBA", "GL_FLOAT"),
          ("GL_LUMINANCE", "GL_UNSIGNED_BYTE"), ("GL_ALPHA", "GL_FLOAT"), ("GL_LUMINANCE_ALPHA", "GL_UNSIGNED_SHORT"),
          ("GL_BGR", "GL_UNSIGNED_BYTE"), ("GL_BGRA", "GL_UNSIGNED_BYTE"), ("GL_RED", "GL_UNSIGNED_BYTE"),
          ("GL_GREEN", "GL_FLOAT"), ("GL_BLUE", "GL_SHORT")]


@pytest.mark.parametrize("fmt,gl_type", CLIENT)
def test_client_formats_and_types(differential, fmt, gl_type):
    comps = {"GL_RGB": 3, "GL_BGR": 3, "GL_RGBA": 4, "GL_BGRA": 4, "GL_LUMINANCE_ALPHA": 2}.get(fmt, 1)
    rng = np.random.default_rng(11)
    dtype = {"GL_UNSIGNED_BYTE": np.uint8, "GL_BYTE": np.int8, "GL_UNSIGNED_SHORT": np.uint16,
             "GL_SHORT": np.int16, "GL_UNSIGNED_INT": np.uint32, "GL_INT": np.int32, "GL_FLOAT": np.float32}[gl_type]
    if dtype == np.float32:
        data = rng.uniform(-0.2, 1.2, size=(8, 8, comps)).astype(np.float32)  # out of range: clamped
    else:
        info = np.iinfo(dtype)
        data = rng.integers(info.min, info.max, size=(8, 8, comps), dtype=np.int64, endpoint=True).astype(dtype)

    def scene(g, u):
        ortho(g)
        make_texture(g, data, internal=g.GL_RGBA8, fmt=getattr(g, fmt), gl_type=getattr(g, gl_type))
        g.glEnable(g.GL_TEXTURE_2D)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
        textured_quad(g)
    differential(scene)


@pytest.mark.parametrize("alignment", [1, 2, 4, 8])
def test_unpack_alignment_and_row_length(differential, alignment):
    """The chapter's 3-byte RGB rows: odd widths need GL_UNPACK_ALIGNMENT to read right."""
    width, height, row_length, skip_pixels, skip_rows = 5, 3, 7, 1, 1
    row = row_length * 3
    stride = row if alignment == 1 else -(-row // alignment) * alignment
    data = (np.arange(stride * (height + skip_rows)) * 37 % 251).astype(np.uint8)

    def scene(g, u):
        ortho(g)
        tex = g.glGenTextures(1)
        g.glBindTexture(g.GL_TEXTURE_2D, tex)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_NEAREST)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, alignment)
        g.glPixelStorei(g.GL_UNPACK_ROW_LENGTH, row_length)
        g.glPixelStorei(g.GL_UNPACK_SKIP_PIXELS, skip_pixels)
        g.glPixelStorei(g.GL_UNPACK_SKIP_ROWS, skip_rows)
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, width, height, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, data.tobytes())
        g.glPixelStorei(g.GL_UNPACK_ROW_LENGTH, 0)
        g.glPixelStorei(g.GL_UNPACK_SKIP_PIXELS, 0)
        g.glPixelStorei(g.GL_UNPACK_SKIP_ROWS, 0)
        g.glEnable(g.GL_TEXTURE_2D)
        textured_quad(g, color=(1, 1, 1, 1))
    differential(scene)


def _mip_texture(g, size=16, levels=None, colors=None):
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    tex = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, tex)
    colors = colors or [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (0, 255, 255), (255, 0, 255)]
    level, s = 0, size
    order = []
    while s >= 1:
        order.append((level, s))
        level, s = level + 1, s // 2
    for level, s in reversed(order):  # levels may be defined in any order
        if levels is not None and level not in levels:
            continue
        img = (np.array(colors[level % len(colors)], np.uint8)[None, None, :] * np.ones((s, s, 1), np.uint8))
        img[::2, ::2] //= 2
        g.glTexImage2D(g.GL_TEXTURE_2D, level, g.GL_RGB, s, s, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, img)
    return tex


def _minified(g, u):
    perspective(g, u, eye=(0.0, 1.2, 2.2))
    g.glColor3f(1, 1, 1)
    g.glBegin(g.GL_QUADS)
    g.glTexCoord2f(0, 0); g.glVertex3f(-1.5, 0, 1.5)
    g.glTexCoord2f(6, 0); g.glVertex3f(1.5, 0, 1.5)
    g.glTexCoord2f(6, 14); g.glVertex3f(1.5, 0, -14)
    g.glTexCoord2f(0, 14); g.glVertex3f(-1.5, 0, -14)
    g.glEnd()


@pytest.mark.parametrize("filt", ["GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_LINEAR", "GL_LINEAR"])
def test_clamp_takes_the_level_of_detail_before_clamping(differential, filt):
    """GL_CLAMP with coordinates -8..9 on a 16x16 mip chain: the clamped corners are minified as
    much as the rest (Mesa samples level 2 there, a level from the clamped, constant coordinate
    would be 0), and GL_LINEAR (no mipmaps) picks the minification filter the same way."""
    def scene(g, u):
        ortho(g)
        _mip_texture(g)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, getattr(g, filt))
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_NEAREST)
        for wrap in (g.GL_TEXTURE_WRAP_S, g.GL_TEXTURE_WRAP_T):
            g.glTexParameteri(g.GL_TEXTURE_2D, wrap, g.GL_CLAMP)
        g.glEnable(g.GL_TEXTURE_2D)
        textured_quad(g, x0=0.3, y0=0.2, x1=63.7, y1=63.6, s=(-8.0, 9.0), t=(-8.0, 9.0), color=(1, 1, 1, 1))
    differential(scene)


MIN_FILTERS = ["GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
               "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR"]


@pytest.mark.parametrize("min_filter", MIN_FILTERS)
def test_min_filters_with_mip_levels(differential, min_filter):
    def scene(g, u):
        _mip_texture(g)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, getattr(g, min_filter))
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glEnable(g.GL_TEXTURE_2D)
        _minified(g, u)
    differential(scene)


def test_incomplete_mipmaps_disable_the_unit(differential):
    def scene(g, u):
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        _mip_texture(g, levels={0, 1, 3, 4})       # level 2 missing
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR_MIPMAP_LINEAR)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glColor3f(0.3, 0.8, 0.5)
        _minified(g, u)
    *_, = differential(scene)


@pytest.mark.parametrize("params", [("GL_TEXTURE_BASE_LEVEL", 2), ("GL_TEXTURE_MAX_LEVEL", 1),
                                    ("GL_TEXTURE_MIN_LOD", 1.5), ("GL_TEXTURE_MAX_LOD", 0.5)])
def test_level_and_lod_ranges(differential, params):
    def scene(g, u):
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        _mip_texture(g)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR_MIPMAP_LINEAR)
        name, value = params
        (g.glTexParameterf if isinstance(value, float) else g.glTexParameteri)(g.GL_TEXTURE_2D, getattr(g, name), value)
        g.glEnable(g.GL_TEXTURE_2D)
        _minified(g, u)
    differential(scene)


@pytest.mark.parametrize("anisotropy", [2.0, 16.0])
def test_anisotropic_filtering(differential, anisotropy):
    """GL_TEXTURE_MAX_ANISOTROPY on the steeply receding, mipmapped plane: the same samples as
    Mesa's (both on llvmpipe's anisotropic sampler), and visibly different from isotropic."""
    def scene(g, u):
        _mip_texture(g)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR_MIPMAP_LINEAR)
        g.glTexParameterf(g.GL_TEXTURE_2D, c.GL_TEXTURE_MAX_ANISOTROPY, anisotropy)
        assert g.glGetTexParameterfv(g.GL_TEXTURE_2D, c.GL_TEXTURE_MAX_ANISOTROPY) == anisotropy
        g.glEnable(g.GL_TEXTURE_2D)
        _minified(g, u)
    ours, *_ = differential(scene)

    def isotropic(g, u):
        _mip_texture(g)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR_MIPMAP_LINEAR)
        g.glEnable(g.GL_TEXTURE_2D)
        _minified(g, u)
    plain, *_ = differential(isotropic)
    assert np.abs(ours.astype(int) - plain).max() > 16


def test_anisotropy_parameter_errors_and_limits(ctx):
    make_texture(gl, texels(4, 4, 3))
    limit = gl.glGetFloatv(c.GL_MAX_TEXTURE_MAX_ANISOTROPY)
    assert limit >= 2.0 and b"GL_EXT_texture_filter_anisotropic" in gl.glGetString(c.GL_EXTENSIONS)
    gl.glTexParameterf(c.GL_TEXTURE_2D, c.GL_TEXTURE_MAX_ANISOTROPY, limit * 4)
    assert gl.glGetTexParameterfv(c.GL_TEXTURE_2D, c.GL_TEXTURE_MAX_ANISOTROPY) == limit   # clamped
    with pytest.raises(glcompat.GLError, match="must be >= 1.0, got 0.5"):
        gl.glTexParameterf(c.GL_TEXTURE_2D, c.GL_TEXTURE_MAX_ANISOTROPY, 0.5)
    assert gl.glGetTexParameterfv(c.GL_TEXTURE_2D, c.GL_TEXTURE_MAX_ANISOTROPY) == limit


WRAPS = ["GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER", "GL_MIRRORED_REPEAT"]


@pytest.mark.parametrize("filt", ["GL_NEAREST", "GL_LINEAR"])
@pytest.mark.parametrize("wrap", WRAPS)
def test_wrap_modes(differential, wrap, filt):
    def scene(g, u):
        ortho(g)
        make_texture(g, texels(4, 4, 3, seed=5), mag=filt, min_=filt)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_WRAP_S, getattr(g, wrap))
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_WRAP_T, getattr(g, wrap))
        g.glTexParameterfv(g.GL_TEXTURE_2D, g.GL_TEXTURE_BORDER_COLOR, (0.9, 0.1, 0.8, 1.0))
        g.glEnable(g.GL_TEXTURE_2D)
        textured_quad(g, s=(-1.3, 2.2), t=(-0.7, 1.9), color=(1, 1, 1, 1))
    differential(scene)


@pytest.mark.parametrize("internal", BASES)
def test_border_colour_per_base_format(differential, internal):
    """The border colour seen through each base format: an ALPHA texture's border is (0, 0, 0, A),
    a LUMINANCE_ALPHA one's (R, R, R, A), ..., alpha written to the framebuffer (GL_REPLACE)."""
    def scene(g, u):
        ortho(g)
        image = texels(4, 4, 4, seed=9)
        tex = g.glGenTextures(1)
        g.glBindTexture(g.GL_TEXTURE_2D, tex)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, getattr(g, internal), 4, 4, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, image)
        for wrap in (g.GL_TEXTURE_WRAP_S, g.GL_TEXTURE_WRAP_T):
            g.glTexParameteri(g.GL_TEXTURE_2D, wrap, g.GL_CLAMP_TO_BORDER)
        g.glTexParameterfv(g.GL_TEXTURE_2D, g.GL_TEXTURE_BORDER_COLOR, (0.2, 0.9, 0.5, 0.3))
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
        g.glEnable(g.GL_TEXTURE_2D)
        textured_quad(g, s=(-1.3, 2.2), t=(-0.7, 1.9), color=(0.6, 0.4, 0.8, 0.7))
    got, expected, *_ = differential(scene)
    assert (got[53, 10] == expected[53, 10]).all()     # s and t below 0: the border


@pytest.mark.parametrize("mag", ["GL_NEAREST", "GL_LINEAR"])
def test_magnification(differential, mag):
    def scene(g, u):
        ortho(g)
        make_texture(g, texels(5, 3, 3, seed=8), mag=mag)
        g.glEnable(g.GL_TEXTURE_2D)
        textured_quad(g, color=(1, 1, 1, 1))
    differential(scene)


@pytest.mark.parametrize("size", [(1, 1), (1, 7), (7, 1), (3, 5)])
@pytest.mark.parametrize("mipmapped", [False, True])
def test_odd_sizes(differential, size, mipmapped):
    def scene(g, u):
        ortho(g)
        w, h = size
        make_texture(g, texels(w, h, 3, seed=w * 10 + h), mag="GL_LINEAR",
                     min_="GL_LINEAR_MIPMAP_LINEAR" if mipmapped else "GL_LINEAR")
        if mipmapped:
            g.glGenerateMipmap(g.GL_TEXTURE_2D)
        g.glEnable(g.GL_TEXTURE_2D)
        textured_quad(g, color=(1, 1, 1, 1))
        textured_quad(g, 2.2, 2.3, 9.8, 7.1, color=(1, 1, 1, 1))   # minified
    differential(scene)


def test_deleted_texture_while_bound(differential):
    def scene(g, u):
        ortho(g)
        tex = make_texture(g, texels(4, 4, 3))
        g.glEnable(g.GL_TEXTURE_2D)
        textured_quad(g, 4, 4, 30, 30)
        g.glDeleteTextures([tex])              # the binding falls back to the default texture 0
        textured_quad(g, 34, 34, 60, 60, color=(0.2, 0.9, 0.5, 1))
    differential(scene)


def test_sub_image_and_copies(differential):
    def scene(g, u):
        ortho(g)
        g.glClearColor(0.2, 0.4, 0.8, 1)
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        g.glColor3f(1, 0.5, 0)
        g.glRectf(0, 0, 16, 8)
        tex = make_texture(g, texels(8, 8, 3, seed=2))
        g.glTexSubImage2D(g.GL_TEXTURE_2D, 0, 2, 3, 3, 2, g.GL_RGB, g.GL_UNSIGNED_BYTE, texels(3, 2, 3, seed=9))
        g.glCopyTexSubImage2D(g.GL_TEXTURE_2D, 0, 5, 0, 14, 6, 3, 4)   # from the framebuffer
        g.glEnable(g.GL_TEXTURE_2D)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
        textured_quad(g, 20, 4, 60, 30)
        tex2 = g.glGenTextures(1)
        g.glBindTexture(g.GL_TEXTURE_2D, tex2)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
        g.glCopyTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 0, 0, 32, 32, 0)
        textured_quad(g, 4, 34, 60, 60)
    differential(scene)


def test_get_tex_image_matches_mesa(mesa, ctx):
    def scene(g, u):
        out = {}
        for internal in ("GL_RGB", "GL_LUMINANCE", "GL_ALPHA", "GL_LUMINANCE_ALPHA", "GL_RGB5", "GL_INTENSITY"):
            tex = g.glGenTextures(1)
            g.glBindTexture(g.GL_TEXTURE_2D, tex)
            g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
            g.glTexImage2D(g.GL_TEXTURE_2D, 0, getattr(g, internal), 4, 2, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE,
                           texels(4, 2, 3, seed=4))
            for fmt in ("GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_ALPHA"):
                out[internal, fmt] = g.glGetTexImage(g.GL_TEXTURE_2D, 0, getattr(g, fmt), g.GL_UNSIGNED_BYTE)
            out[internal, "w"] = int(g.glGetTexLevelParameteriv(g.GL_TEXTURE_2D, 0, g.GL_TEXTURE_WIDTH))
        return out
    _, expected = mesa.render(scene, 16, 16)
    glcompat.make_current(ctx)
    got = scene(gl, None)
    for key, value in expected.items():
        assert got[key] == value, (key, got[key], value)


# --- GL 1.2 packed pixel types ------------------------------------------------------------------------

PACKED = {  # type -> (element dtype, the formats it goes with)
    "GL_UNSIGNED_BYTE_3_3_2": (np.uint8, ("GL_RGB",)), "GL_UNSIGNED_BYTE_2_3_3_REV": (np.uint8, ("GL_RGB",)),
    "GL_UNSIGNED_SHORT_5_6_5": (np.uint16, ("GL_RGB",)), "GL_UNSIGNED_SHORT_5_6_5_REV": (np.uint16, ("GL_RGB",)),
    "GL_UNSIGNED_SHORT_4_4_4_4": (np.uint16, ("GL_RGBA", "GL_BGRA")),
    "GL_UNSIGNED_SHORT_4_4_4_4_REV": (np.uint16, ("GL_RGBA", "GL_BGRA")),
    "GL_UNSIGNED_SHORT_5_5_5_1": (np.uint16, ("GL_RGBA", "GL_BGRA")),
    "GL_UNSIGNED_SHORT_1_5_5_5_REV": (np.uint16, ("GL_RGBA", "GL_BGRA")),
    "GL_UNSIGNED_INT_8_8_8_8": (np.uint32, ("GL_RGBA", "GL_BGRA")),
    "GL_UNSIGNED_INT_8_8_8_8_REV": (np.uint32, ("GL_RGBA", "GL_BGRA")),
    "GL_UNSIGNED_INT_10_10_10_2": (np.uint32, ("GL_RGBA", "GL_BGRA")),
    "GL_UNSIGNED_INT_2_10_10_10_REV": (np.uint32, ("GL_RGBA", "GL_BGRA")),
}


def _packed_pixels(dtype, w, h, seed):
    rng = np.random.default_rng(seed)
    return rng.integers(0, np.iinfo(dtype).max, size=(h, w), dtype=dtype, endpoint=True)


@pytest.mark.parametrize("gl_type", sorted(PACKED))
def test_packed_type_texture_upload(differential, gl_type):
    """Each packed type in each format it goes with, as a whole image and as a sub-image."""
    dtype, formats = PACKED[gl_type]

    def scene(g, u):
        ortho(g)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
        for i, fmt in enumerate(formats):
            make_texture(g, _packed_pixels(dtype, 4, 4, seed=i), internal=g.GL_RGBA, fmt=getattr(g, fmt),
                         gl_type=getattr(g, gl_type))
            g.glTexSubImage2D(g.GL_TEXTURE_2D, 0, 1, 2, 3, 2, getattr(g, fmt), getattr(g, gl_type),
                              _packed_pixels(dtype, 3, 2, seed=10 + i))
            textured_quad(g, x0=2.3 + 31 * i, x1=29.7 + 31 * i)
    differential(scene, tol=0)   # exact: both widen 5 bits to 8 by repeating them (11100 -> 11100111)


def _read_back_packed(g, u):
    """An 8-bit texture and framebuffer read back in every packed type and format."""
    tex = make_texture(g, texels(3, 2, 4, seed=31))
    g.glClearColor(0.2, 0.5, 0.75, 0.3)
    g.glClear(g.GL_COLOR_BUFFER_BIT)
    g.glColor4f(0.9, 0.1, 0.35, 0.6)
    g.glRectf(-1, -1, 0, 0)
    out = {}
    for gl_type, (_, formats) in PACKED.items():
        for fmt in formats:
            g.glBindTexture(g.GL_TEXTURE_2D, tex)
            out["tex", gl_type, fmt] = g.glGetTexImage(g.GL_TEXTURE_2D, 0, getattr(g, fmt), getattr(g, gl_type))
            if fmt != "GL_BGRA":   # glcompat reads GL_RGB and GL_RGBA back from the framebuffer
                out["read", gl_type, fmt] = g.glReadPixels(30, 30, 3, 2, getattr(g, fmt), getattr(g, gl_type))
    return out


def test_packed_types_read_back_as_mesa(mesa, ctx):
    _, expected = mesa.render(_read_back_packed, 64, 64)
    glcompat.make_current(ctx)
    got = _read_back_packed(gl, None)
    for key, value in expected.items():
        assert got[key].dtype == value.dtype and got[key].shape == value.shape, key
        np.testing.assert_array_equal(got[key], value, err_msg=str(key))


def _packed_errors(g, u):
    """The error of each packed type with each format (0: accepted)."""
    tex = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, tex)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    out = {}
    for gl_type in PACKED:
        for fmt in ("GL_RGB", "GL_BGR", "GL_RGBA", "GL_BGRA", "GL_LUMINANCE", "GL_ALPHA", "GL_LUMINANCE_ALPHA"):
            try:
                g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA, 2, 2, 0, getattr(g, fmt), getattr(g, gl_type), bytes(16))
                out[gl_type, fmt] = 0
            except Exception as error:   # PyOpenGL's GLError or glcompat's
                out[gl_type, fmt] = error.err
    return out


def test_packed_type_format_errors_match_mesa(mesa, ctx):
    _, expected = mesa.render(_packed_errors, 8, 8)
    glcompat.make_current(ctx)
    assert _packed_errors(gl, None) == expected
    assert set(expected.values()) == {0, c.GL_INVALID_OPERATION}


# --- multitexture and COMBINE -------------------------------------------------------------------------

def _two_units(g, env1):
    ortho(g)
    g.glActiveTexture(g.GL_TEXTURE0)
    make_texture(g, texels(8, 8, 4, seed=1), mag="GL_LINEAR")
    g.glEnable(g.GL_TEXTURE_2D)
    g.glActiveTexture(g.GL_TEXTURE1)
    make_texture(g, texels(4, 4, 4, seed=2), mag="GL_NEAREST")
    g.glEnable(g.GL_TEXTURE_2D)
    env1(g)
    g.glColor4f(0.8, 0.7, 0.3, 0.6)
    g.glBegin(g.GL_QUADS)
    for (s, t), (x, y) in zip(((0, 0), (1, 0), (1, 1), (0, 1)), ((4.2, 4.3), (59.8, 4.1), (59.6, 59.7), (4.4, 59.9))):
        g.glMultiTexCoord2f(g.GL_TEXTURE0, s, t)
        g.glMultiTexCoord2f(g.GL_TEXTURE1, 2 * s + 0.1, 1.5 * t)
        g.glVertex2f(x, y)
    g.glEnd()


def _combine(rgb, alpha="GL_MODULATE", sources=("GL_TEXTURE", "GL_PREVIOUS", "GL_CONSTANT"),
             operands=("GL_SRC_COLOR", "GL_SRC_COLOR", "GL_SRC_ALPHA"), scale=1.0, ascale=1.0):
    def env(g):
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_COMBINE)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_RGB, getattr(g, rgb))
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_ALPHA, getattr(g, alpha))
        for i, (src, op) in enumerate(zip(sources, operands)):
            g.glTexEnvi(g.GL_TEXTURE_ENV, getattr(g, f"GL_SOURCE{i}_RGB"), getattr(g, src))
            g.glTexEnvi(g.GL_TEXTURE_ENV, getattr(g, f"GL_SOURCE{i}_ALPHA"), getattr(g, src))
            g.glTexEnvi(g.GL_TEXTURE_ENV, getattr(g, f"GL_OPERAND{i}_RGB"), getattr(g, op))
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_OPERAND2_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
        g.glTexEnvf(g.GL_TEXTURE_ENV, g.GL_RGB_SCALE, scale)
        g.glTexEnvf(g.GL_TEXTURE_ENV, g.GL_ALPHA_SCALE, ascale)
        g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, (0.3, 0.6, 0.9, 0.5))
    return env


COMBINES = {
    "replace": _combine("GL_REPLACE", "GL_REPLACE"),
    "modulate_x2": _combine("GL_MODULATE", scale=2.0),
    "add": _combine("GL_ADD", "GL_ADD"),
    "add_signed_x4": _combine("GL_ADD_SIGNED", "GL_ADD_SIGNED", scale=4.0, ascale=2.0),
    "interpolate": _combine("GL_INTERPOLATE", "GL_INTERPOLATE"),
    "subtract": _combine("GL_SUBTRACT", "GL_SUBTRACT"),
    "dot3_rgb": _combine("GL_DOT3_RGB"),
    "dot3_rgba": _combine("GL_DOT3_RGBA"),
    "dot3_rgba_scaled": _combine("GL_DOT3_RGBA", scale=2.0, ascale=1.0),   # alpha takes ALPHA_SCALE
    "dot3_rgba_alpha_scaled": _combine("GL_DOT3_RGBA", scale=1.0, ascale=4.0),
    "operands": _combine("GL_INTERPOLATE", operands=("GL_ONE_MINUS_SRC_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA")),
    "primary_and_constant": _combine("GL_MODULATE", sources=("GL_PRIMARY_COLOR", "GL_CONSTANT", "GL_TEXTURE")),
    "crossbar": _combine("GL_MODULATE", sources=("GL_TEXTURE0", "GL_TEXTURE1", "GL_PREVIOUS")),
    "classic_add": lambda g: g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_ADD),
    "classic_decal": lambda g: g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_DECAL),
}


@pytest.mark.parametrize("name", sorted(COMBINES))
def test_combine_on_second_unit(differential, name):
    differential(lambda g, u: _two_units(g, COMBINES[name]))


def test_four_units_and_texture_matrices(differential):
    def scene(g, u):
        ortho(g)
        for i in range(4):
            g.glActiveTexture(g.GL_TEXTURE0 + i)
            make_texture(g, texels(4, 4, 4, seed=20 + i), mag="GL_LINEAR")
            g.glEnable(g.GL_TEXTURE_2D)
            g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, (g.GL_MODULATE, g.GL_ADD, g.GL_MODULATE, g.GL_BLEND)[i])
            g.glMatrixMode(g.GL_TEXTURE)
            g.glLoadIdentity()
            g.glRotatef(20 * i, 0, 0, 1)
            g.glScalef(1 + 0.3 * i, 1, 1)
            g.glMatrixMode(g.GL_MODELVIEW)
        g.glColor4f(0.9, 0.9, 0.9, 1)
        g.glBegin(g.GL_TRIANGLES)
        for (s, t), (x, y) in zip(((0, 0), (1, 0), (0.5, 1)), ((4.2, 4.3), (59.8, 8.1), (30.6, 59.7))):
            for i in range(4):
                g.glMultiTexCoord2f(g.GL_TEXTURE0 + i, s + 0.1 * i, t)
            g.glVertex2f(x, y)
        g.glEnd()
    differential(scene)


def test_texture_3d_and_1d(differential):
    def scene(g, u):
        ortho(g)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        t3 = g.glGenTextures(1)
        g.glBindTexture(g.GL_TEXTURE_3D, t3)
        g.glTexParameteri(g.GL_TEXTURE_3D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR)
        vol = texels(4, 4 * 4, 3, seed=6).reshape(4, 4, 4, 3)
        g.glTexImage3D(g.GL_TEXTURE_3D, 0, g.GL_RGB, 4, 4, 4, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, vol)
        g.glEnable(g.GL_TEXTURE_3D)
        g.glBegin(g.GL_QUADS)
        for (s, t), (x, y) in zip(((0, 0), (1, 0), (1, 1), (0, 1)), ((4, 4), (30, 4), (30, 30), (4, 30))):
            g.glTexCoord3f(s, t, 0.3 + 0.4 * s)
            g.glVertex2f(x + 0.3, y + 0.2)
        g.glEnd()
        g.glDisable(g.GL_TEXTURE_3D)
        t1 = g.glGenTextures(1)
        g.glBindTexture(g.GL_TEXTURE_1D, t1)
        g.glTexParameteri(g.GL_TEXTURE_1D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR)
        g.glTexImage1D(g.GL_TEXTURE_1D, 0, g.GL_RGB, 8, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, texels(8, 1, 3, seed=7))
        g.glEnable(g.GL_TEXTURE_1D)
        g.glBegin(g.GL_QUADS)
        for s, (x, y) in zip((0, 1, 1, 0), ((34, 34), (60, 34), (60, 60), (34, 60))):
            g.glTexCoord1f(s)
            g.glVertex2f(x + 0.3, y + 0.2)
        g.glEnd()
    differential(scene)


def test_projective_texture_coordinates(differential):
    def scene(g, u):
        ortho(g)
        make_texture(g, texels(8, 8, 3, seed=12), mag="GL_LINEAR")
        g.glEnable(g.GL_TEXTURE_2D)
        g.glColor3f(1, 1, 1)
        g.glBegin(g.GL_QUADS)
        for (s, t, q), (x, y) in zip(((0, 0, 1), (2, 0, 2), (2, 2, 2), (0, 1, 1)),
                                     ((4.2, 4.3), (59.8, 4.1), (59.6, 59.7), (4.4, 59.9))):
            g.glTexCoord4f(s, t, 0, q)
            g.glVertex2f(x, y)
        g.glEnd()
    differential(scene)


# --- texgen and cube maps (9.6) ------------------------------------------------------------------------

def _texgen_sphere(mode, coords="ST", extra=None):
    def scene(g, u):
        perspective(g, u)
        g.glEnable(g.GL_DEPTH_TEST)
        make_texture(g, texels(16, 16, 3, seed=14), mag="GL_LINEAR", min_="GL_LINEAR")
        g.glEnable(g.GL_TEXTURE_2D)
        for coord in coords:
            g.glTexGeni(getattr(g, f"GL_{coord}"), g.GL_TEXTURE_GEN_MODE, getattr(g, mode))
            g.glEnable(getattr(g, f"GL_TEXTURE_GEN_{coord}"))
        if extra:
            extra(g)
        g.glRotatef(30, 1, 0.3, 0)
        sphere(g)
    return scene


TEXGENS = {
    "sphere_map": _texgen_sphere("GL_SPHERE_MAP"),
    "object_linear": _texgen_sphere("GL_OBJECT_LINEAR", extra=lambda g: (
        g.glTexGenfv(g.GL_S, g.GL_OBJECT_PLANE, (0.5, 0.2, 0, 0.5)), g.glTexGenfv(g.GL_T, g.GL_OBJECT_PLANE, (0, 0.7, 0.3, 0.1)))),
    "eye_linear": _texgen_sphere("GL_EYE_LINEAR", extra=lambda g: (
        g.glTexGenfv(g.GL_S, g.GL_EYE_PLANE, (0.5, 0.2, 0, 0.5)), g.glTexGenfv(g.GL_T, g.GL_EYE_PLANE, (0, 0.7, 0.3, 0.1)))),
    "eye_linear_default_planes": _texgen_sphere("GL_EYE_LINEAR"),
    "sphere_map_normalized": _texgen_sphere("GL_SPHERE_MAP", extra=lambda g: (g.glEnable(g.GL_NORMALIZE), g.glScalef(1.2, 0.9, 1))),
}


@pytest.mark.parametrize("name", sorted(TEXGENS))
def test_texgen(differential, name):
    differential(TEXGENS[name])


def test_chapter_sphere_map_calls(differential):
    """9.6 as the chapter means it: glTexGeni(GL_S/GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)."""
    def scene(g, u):
        perspective(g, u)
        make_texture(g, texels(32, 32, 3, seed=15), mag="GL_LINEAR", min_="GL_LINEAR")
        g.glTexGeni(g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP)
        g.glTexGeni(g.GL_T, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP)
        g.glEnable(g.GL_TEXTURE_GEN_S)
        g.glEnable(g.GL_TEXTURE_GEN_T)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glBegin(g.GL_QUADS)                   # a flat mirror facing the eye: normal (0, 0, 1)
        g.glNormal3f(0, 0, 1)
        g.glVertex3f(-1, -1, 0); g.glVertex3f(1, -1, 0); g.glVertex3f(1, 1, 0); g.glVertex3f(-1, 1, 0)
        g.glEnd()
    differential(scene)


def _cube_map(g):
    tex = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_CUBE_MAP, tex)
    g.glTexParameteri(g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR)
    g.glTexParameteri(g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_MAG_FILTER, g.GL_LINEAR)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    for i in range(6):
        img = texels(8, 8, 3, seed=30 + i)
        img[..., i % 3] = 255
        g.glTexImage2D(g.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, 0, g.GL_RGB, 8, 8, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, img)
    g.glEnable(g.GL_TEXTURE_CUBE_MAP)


@pytest.mark.parametrize("mode", ["GL_REFLECTION_MAP", "GL_NORMAL_MAP"])
def test_cube_map_environment(differential, mode):
    """9.6's box environment as a cube map, looked up with REFLECTION_MAP (or NORMAL_MAP) texgen."""
    def scene(g, u):
        perspective(g, u)
        g.glEnable(g.GL_DEPTH_TEST)
        _cube_map(g)
        for coord in "STR":
            g.glTexGeni(getattr(g, f"GL_{coord}"), g.GL_TEXTURE_GEN_MODE, getattr(g, mode))
            g.glEnable(getattr(g, f"GL_TEXTURE_GEN_{coord}"))
        sphere(g)
    differential(scene)


# --- hard cases ------------------------------------------------------------------------------------------

def test_sphere_map_with_m_zero_is_finite(ctx):
    """The reflection vector (0, 0, -1) makes m = 0: a finite colour, never NaN."""
    ctx.resize(8, 8)
    gl.glMatrixMode(c.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, 0.5, 10)
    make_texture(gl, texels(4, 4, 3))
    gl.glTexGeni(c.GL_S, c.GL_TEXTURE_GEN_MODE, c.GL_SPHERE_MAP)
    gl.glTexGeni(c.GL_T, c.GL_TEXTURE_GEN_MODE, c.GL_SPHERE_MAP)
    gl.glEnable(c.GL_TEXTURE_GEN_S)
    gl.glEnable(c.GL_TEXTURE_GEN_T)
    gl.glEnable(c.GL_TEXTURE_2D)
    gl.glBegin(c.GL_QUADS)
    gl.glNormal3f(0, 0, -1)       # facing away from the eye along the view axis: r = (0, 0, -1) at the centre
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        gl.glVertex3f(x * 1e-3, y * 1e-3, -2)   # all four vertices on the view axis
    gl.glEnd()
    gl.glBegin(c.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        gl.glVertex3f(x, y, -2)
    gl.glEnd()
    img = ctx.read_pixels()
    assert img[..., 3].min() == 255  # everything drawn, with a real texel


def test_large_repeat_coordinates_keep_their_fraction(mesa, ctx):
    """Coordinates near 1e5 + 0.5 with GL_REPEAT: float32 keeps 1/128 of a period there, coarser
    than the 1/256 of a texel of this texture.  glcompat reduces each primitive's coordinates by a
    whole number of periods in float64 first, so it draws what coordinates near 0.5 draw; Mesa,
    which rounds them to float32, draws a coarser pattern."""
    def draw(g, offset):
        ortho(g)
        make_texture(g, texels(256, 1, 3, seed=40), mag="GL_NEAREST")
        g.glEnable(g.GL_TEXTURE_2D)
        textured_quad(g, s=(offset + 0.013, offset + 0.987), t=(0.0, 1.0), color=(1, 1, 1, 1))
    reference, _ = mesa.render(lambda g, u: draw(g, 0.0), 64, 64)
    far_mesa, _ = mesa.render(lambda g, u: draw(g, 1e5), 64, 64)
    glcompat.make_current(ctx)
    draw(gl, 1e5)
    far_ours = ctx.read_pixels()
    ours_err = np.abs(far_ours.astype(int) - reference).max(axis=2)
    mesa_err = np.abs(far_mesa.astype(int) - reference).max(axis=2)
    print(f"pixels off the near-origin image: glcompat {(ours_err > 1).mean():.4f}, Mesa {(mesa_err > 1).mean():.4f}")
    assert (ours_err > 1).mean() < 0.001
    assert (mesa_err > 1).mean() > 0.1   # so the case is hard: float32 alone loses it


def test_unpadded_rows_get_the_unpack_alignment_advice(differential):
    """A (2, 2, 3) uint8 array has 6-byte rows; at the default GL_UNPACK_ALIGNMENT of 4 GL reads
    8-byte rows, 14 bytes in all (Mesa reads past the array's end without a word).  glcompat says
    so, and what to set; with it set, the image draws as on Mesa."""
    image = texels(2, 2, 3, seed=41)
    with glcompat.create_context(8, 8):
        gl.glBindTexture(c.GL_TEXTURE_2D, gl.glGenTextures(1))
        with pytest.raises(glcompat.GLError, match=r"rows are padded to GL_UNPACK_ALIGNMENT 4 .*"
                                                   r"glPixelStorei\(GL_UNPACK_ALIGNMENT, 1\)") as info:
            gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGB, 2, 2, 0, c.GL_RGB, c.GL_UNSIGNED_BYTE, image)
        assert info.value.err == c.GL_INVALID_VALUE and "(2, 2, 3)" not in info.value.message

    def scene(g, u):
        ortho(g)
        make_texture(g, image)   # sets GL_UNPACK_ALIGNMENT 1
        g.glEnable(g.GL_TEXTURE_2D)
        textured_quad(g, color=(1, 1, 1, 1))
    differential(scene)


def test_image_data_size_is_checked(ctx):
    """PyOpenGL hands 12 bytes for an 8x8 RGB image to GL without a word; glcompat says what is wrong."""
    tex = gl.glGenTextures(1)
    gl.glBindTexture(c.GL_TEXTURE_2D, tex)
    with pytest.raises(glcompat.GLError, match=r"holds 12 bytes.*needs 192 bytes.*shape \(8, 8, 3\)") as info:
        gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGB, 8, 8, 0, c.GL_RGB, c.GL_UNSIGNED_BYTE, b"\0" * 12)
    assert info.value.err == c.GL_INVALID_VALUE
    gl.glPixelStorei(c.GL_UNPACK_ALIGNMENT, 4)   # 5 RGB pixels = 15 bytes, padded to 16 a row
    with pytest.raises(glcompat.GLError, match="needs 63 bytes"):
        gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGB, 5, 4, 0, c.GL_RGB, c.GL_UNSIGNED_BYTE, b"\0" * 60)
    gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGB, 5, 4, 0, c.GL_RGB, c.GL_UNSIGNED_BYTE, b"\0" * 63)


TEX_ERRORS = [
    (lambda: gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGB, -1, 4, 0, c.GL_RGB, c.GL_UNSIGNED_BYTE, None), c.GL_INVALID_VALUE),
    (lambda: gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGB, 16385, 1, 0, c.GL_RGB, c.GL_UNSIGNED_BYTE, None), c.GL_INVALID_VALUE),
    (lambda: gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGB, 4, 4, 2, c.GL_RGB, c.GL_UNSIGNED_BYTE, None), c.GL_INVALID_VALUE),
    (lambda: gl.glTexImage2D(c.GL_TEXTURE_2D, -1, c.GL_RGB, 4, 4, 0, c.GL_RGB, c.GL_UNSIGNED_BYTE, None), c.GL_INVALID_VALUE),
    (lambda: gl.glTexImage2D(c.GL_TEXTURE_2D, 0, 5, 4, 4, 0, c.GL_RGB, c.GL_UNSIGNED_BYTE, None), c.GL_INVALID_VALUE),
    (lambda: gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGB, 4, 4, 0, c.GL_RGB, c.GL_DOUBLE, None), c.GL_INVALID_ENUM),
    (lambda: gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGB, 4, 4, 0, c.GL_INTENSITY, c.GL_UNSIGNED_BYTE, None), c.GL_INVALID_ENUM),
    (lambda: gl.glTexImage2D(c.GL_TEXTURE_1D, 0, c.GL_RGB, 4, 4, 0, c.GL_RGB, c.GL_UNSIGNED_BYTE, None), c.GL_INVALID_ENUM),
    (lambda: gl.glTexImage2D(c.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, c.GL_RGB, 4, 2, 0, c.GL_RGB, c.GL_UNSIGNED_BYTE, None), c.GL_INVALID_VALUE),
    (lambda: gl.glTexParameteri(c.GL_TEXTURE_2D, c.GL_TEXTURE_MIN_FILTER, c.GL_REPEAT), c.GL_INVALID_ENUM),
    (lambda: gl.glTexParameteri(c.GL_TEXTURE_2D, c.GL_TEXTURE_WRAP_S, c.GL_LINEAR), c.GL_INVALID_ENUM),
    (lambda: gl.glTexParameteri(c.GL_TEXTURE_2D, c.GL_TEXTURE_BASE_LEVEL, -1), c.GL_INVALID_VALUE),
    (lambda: gl.glTexParameteri(c.GL_TEXTURE_2D, 0x1234, 1), c.GL_INVALID_ENUM),
    (lambda: gl.glTexEnvi(c.GL_TEXTURE_ENV, c.GL_TEXTURE_ENV_MODE, c.GL_LINEAR), c.GL_INVALID_ENUM),
    (lambda: gl.glTexEnvf(c.GL_TEXTURE_ENV, c.GL_RGB_SCALE, 3.0), c.GL_INVALID_VALUE),
    (lambda: gl.glTexGeni(c.GL_R, c.GL_TEXTURE_GEN_MODE, c.GL_SPHERE_MAP), c.GL_INVALID_ENUM),
    (lambda: gl.glTexGeni(c.GL_Q, c.GL_TEXTURE_GEN_MODE, c.GL_REFLECTION_MAP), c.GL_INVALID_ENUM),
    (lambda: gl.glActiveTexture(c.GL_TEXTURE0 + 8), c.GL_INVALID_ENUM),
    (lambda: gl.glPixelStorei(c.GL_UNPACK_ALIGNMENT, 3), c.GL_INVALID_VALUE),
    (lambda: gl.glTexSubImage2D(c.GL_TEXTURE_2D, 3, 0, 0, 1, 1, c.GL_RGB, c.GL_UNSIGNED_BYTE, b"abc"), c.GL_INVALID_OPERATION),
]


@pytest.mark.parametrize("call,err", TEX_ERRORS)
def test_texture_errors(ctx, call, err):
    tex = gl.glGenTextures(1)
    gl.glBindTexture(c.GL_TEXTURE_2D, tex)
    with pytest.raises(glcompat.GLError) as info:
        call()
    assert info.value.err == err


def test_bind_wrong_target_and_names(ctx):
    tex = gl.glGenTextures(1)
    assert isinstance(tex, int) and gl.glIsTexture(tex) == 0   # a name, not yet an object
    gl.glBindTexture(c.GL_TEXTURE_2D, tex)
    assert gl.glIsTexture(tex) == 1
    with pytest.raises(glcompat.GLError) as info:
        gl.glBindTexture(c.GL_TEXTURE_1D, tex)
    assert info.value.err == c.GL_INVALID_OPERATION
    names = gl.glGenTextures(3)
    assert names.dtype == np.uint32 and len(set(names.tolist()) | {tex}) == 4
    assert gl.glGetIntegerv(c.GL_TEXTURE_BINDING_2D) == tex
    gl.glDeleteTextures([tex])
    assert gl.glGetIntegerv(c.GL_TEXTURE_BINDING_2D) == 0 and gl.glIsTexture(tex) == 0


@pytest.mark.parametrize("slices,stacks", [(16, 8), (32, 16)])
def test_per_fragment_sphere_map_removes_most_error(ctx, slices, stacks):
    """Sphere-map texgen on a coarse sphere, per vertex (GL's and Mesa's way) and per fragment
    (glcompat's texgen hint), against the float64 sphere-map formula on the exact sphere.  A
    gradient texture turns (s, t) into (R, G), so the error is read in texels of a 256-texel map."""
    size, centre, radius = 64, np.array([32.0, 32.0, -60.0]), 26.0
    ramp = np.arange(256, dtype=np.uint8)
    gradient = np.stack([np.tile(ramp, (256, 1)), np.tile(ramp[:, None], (1, 256)), np.zeros((256, 256), np.uint8)], -1)
    yy, xx = np.mgrid[0:size, 0:size] + 0.5
    dx, dy = xx - centre[0], yy - centre[1]
    r2 = radius ** 2 - dx ** 2 - dy ** 2
    mask = r2 > (0.5 * radius) ** 2   # away from the rim, where grazing reflections magnify any error
    dz = np.sqrt(np.where(mask, r2, 0))
    n = np.stack([dx, dy, dz], -1) / radius
    p = np.stack([xx, yy, centre[2] + dz], -1)
    u = p / np.linalg.norm(p, axis=-1, keepdims=True)
    r = u - 2 * (n * u).sum(-1, keepdims=True) * n
    m = 2 * np.sqrt(r[..., 0] ** 2 + r[..., 1] ** 2 + (r[..., 2] + 1) ** 2)
    expected = np.stack([r[..., 0] / m + 0.5, r[..., 1] / m + 0.5], -1) * 256 - 0.5   # in texels
    errors = {}
    for hint in (c.GL_DONT_CARE, c.GL_NICEST):
        gl.glHint(glcompat.TEXGEN_HINT, hint)
        gl.glMatrixMode(c.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, size, 0, size, 1, 200)
        gl.glMatrixMode(c.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glClear(c.GL_COLOR_BUFFER_BIT | c.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(c.GL_DEPTH_TEST)
        make_texture(gl, gradient, mag="GL_LINEAR", min_="GL_LINEAR")
        gl.glTexParameteri(c.GL_TEXTURE_2D, c.GL_TEXTURE_WRAP_S, c.GL_CLAMP_TO_EDGE)
        gl.glTexParameteri(c.GL_TEXTURE_2D, c.GL_TEXTURE_WRAP_T, c.GL_CLAMP_TO_EDGE)
        gl.glTexEnvi(c.GL_TEXTURE_ENV, c.GL_TEXTURE_ENV_MODE, c.GL_REPLACE)
        gl.glEnable(c.GL_TEXTURE_2D)
        for coord in (c.GL_S, c.GL_T):
            gl.glTexGeni(coord, c.GL_TEXTURE_GEN_MODE, c.GL_SPHERE_MAP)
        gl.glEnable(c.GL_TEXTURE_GEN_S)
        gl.glEnable(c.GL_TEXTURE_GEN_T)
        gl.glTranslatef(*centre)
        sphere(gl, radius=radius, slices=slices, stacks=stacks)
        img = ctx.read_pixels()[::-1].astype(float)
        err = np.abs(img[..., :2] - expected)[mask]
        errors[hint] = (float(err.mean()), float(np.percentile(err, 99)))
    per_vertex, per_fragment = errors[c.GL_DONT_CARE], errors[c.GL_NICEST]
    print(f"sphere map, {slices}x{stacks} sphere, error in texels of a 256-texel map: per-vertex mean {per_vertex[0]:.2f} "
          f"p99 {per_vertex[1]:.1f}; per-fragment mean {per_fragment[0]:.2f} p99 {per_fragment[1]:.1f}")
    assert per_fragment[0] < per_vertex[0] / 2.5
    assert per_fragment[1] < per_vertex[1] / 4


def test_generate_mipmap_parameter(differential):
    def scene(g, u):
        _mip_texture(g, levels={0})
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_GENERATE_MIPMAP, g.GL_TRUE)
        img = texels(16, 16, 3, seed=50)
        g.glTexSubImage2D(g.GL_TEXTURE_2D, 0, 0, 0, 16, 16, g.GL_RGB, g.GL_UNSIGNED_BYTE, img)  # regenerates
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR_MIPMAP_LINEAR)
        g.glEnable(g.GL_TEXTURE_2D)
        _minified(g, u)
    differential(scene)


def test_texture_attributes_push_and_pop(differential):
    def scene(g, u):
        ortho(g)
        a = make_texture(g, texels(4, 4, 3, seed=60))
        g.glEnable(g.GL_TEXTURE_2D)
        g.glPushAttrib(g.GL_TEXTURE_BIT)
        b = make_texture(g, texels(4, 4, 3, seed=61))
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_ADD)
        g.glDisable(g.GL_TEXTURE_2D)
        textured_quad(g, 4, 4, 30, 30)
        g.glPopAttrib()      # texture a, MODULATE and GL_TEXTURE_2D on again
        textured_quad(g, 34, 34, 60, 60)
        assert g.glGetIntegerv(g.GL_TEXTURE_BINDING_2D) == a and b
    differential(scene)


def test_texture_parameter_queries(ctx):
    make_texture(gl, texels(4, 2, 3))
    gl.glTexParameteri(c.GL_TEXTURE_2D, c.GL_TEXTURE_WRAP_S, c.GL_MIRRORED_REPEAT)
    gl.glTexParameterfv(c.GL_TEXTURE_2D, c.GL_TEXTURE_BORDER_COLOR, (0.25, 0.5, 1.5, -1))
    assert gl.glGetTexParameteriv(c.GL_TEXTURE_2D, c.GL_TEXTURE_WRAP_S) == c.GL_MIRRORED_REPEAT
    assert gl.glGetTexParameterfv(c.GL_TEXTURE_2D, c.GL_TEXTURE_BORDER_COLOR).tolist() == [0.25, 0.5, 1.0, 0.0]
    assert gl.glGetTexLevelParameteriv(c.GL_TEXTURE_2D, 0, c.GL_TEXTURE_WIDTH) == 4
    assert gl.glGetTexLevelParameteriv(c.GL_TEXTURE_2D, 0, c.GL_TEXTURE_HEIGHT) == 2
    assert gl.glGetTexLevelParameteriv(c.GL_TEXTURE_2D, 1, c.GL_TEXTURE_WIDTH) == 0
    assert gl.glGetIntegerv(c.GL_MAX_TEXTURE_UNITS) == 8


def test_many_textures_alike_one_after_another(differential):
    """Objects that differ only in which (same-format) texture they bind and where they are: the
    cached shader key stays, the bindings must not."""
    def scene(g, u):
        ortho(g)
        names = [make_texture(g, texels(4, 4, 3, seed=90 + i)) for i in range(4)]
        g.glEnable(g.GL_TEXTURE_2D)
        for i in range(12):
            g.glBindTexture(g.GL_TEXTURE_2D, names[i % 4])
            g.glPushMatrix()
            g.glTranslatef(2.31 + 15 * (i % 4), 2.23 + 20 * (i // 4), 0)   # no texel edge on a pixel centre
            textured_quad(g, 0, 0, 12.37, 16.29)
            g.glPopMatrix()
    differential(scene)
