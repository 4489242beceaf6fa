"""glRasterPos, glWindowPos and glBitmap against Mesa: where the raster position lands (Mesa's float
transform and its 0.0001 rounding epsilon), the bitmap's unpacking, and its fragments through the
depth test and blending."""
import numpy as np
import pytest

import glcompat
from glcompat import gl
from scenes import ortho

# The Red Book's letter F (bitmap.c): 10 x 12 bits, two bytes a row, bottom row first.
LETTER_F = bytes([0xC0, 0x00, 0xC0, 0x00, 0xC0, 0x00, 0xC0, 0x00, 0xC0, 0x00, 0xFF, 0x00, 0xFF, 0x00,
                  0xC0, 0x00, 0xC0, 0x00, 0xC0, 0x00, 0xFF, 0xC0, 0xFF, 0xC0])


def _ortho(g):
    ortho(g)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)


def letters(g, glu):
    """The Red Book's bitmap.c: letters advancing the raster position, in a viewport smaller than
    the window (bitmaps are not clipped to it), at positions that are not whole pixels."""
    _ortho(g)
    g.glViewport(8, 8, 40, 40)
    g.glColor3f(1.0, 0.8, 0.2)
    g.glRasterPos2f(3.3, 7.7)
    for _ in range(5):
        g.glBitmap(10, 12, 0.0, 0.0, 11.0, 1.5, LETTER_F)
    g.glColor3f(0.2, 0.6, 1.0)
    g.glRasterPos2i(1, 40)
    g.glBitmap(10, 12, -2.0, 3.0, 12.0, 0.0, LETTER_F)
    g.glBitmap(10, 12, 0.0, 0.0, 0.0, 0.0, LETTER_F)


def depth_and_blend(g, glu):
    """A bitmap behind and in front of a quad (the raster depth and the depth test), blended."""
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    glu.gluPerspective(50.0, 1.0, 1.0, 10.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glTranslatef(0.0, 0.0, -4.0)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glColor3f(0.3, 0.3, 0.3)
    g.glBegin(g.GL_QUADS)
    for x, y in ((-1, -1), (0.2, -1), (0.2, 1), (-1, 1)):
        g.glVertex3f(x, y, 0.0)
    g.glEnd()
    g.glEnable(g.GL_BLEND)
    g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    for z, color in ((-0.5, (1.0, 0.2, 0.2, 0.6)), (0.5, (0.2, 1.0, 0.2, 0.8))):
        g.glColor4f(*color)
        g.glRasterPos3f(-0.9, -0.3 + z, z)
        for _ in range(4):
            g.glBitmap(10, 12, 0.0, 0.0, 10.0, 0.0, LETTER_F)


def unpacking(g, glu):
    """GL_UNPACK_LSB_FIRST, _ROW_LENGTH, _SKIP_ROWS, _SKIP_PIXELS and a 4-byte alignment, and
    glWindowPos, at a position that Mesa's rounding epsilon moves to the next pixel."""
    _ortho(g)
    rng = np.random.default_rng(3)
    data = rng.integers(0, 256, 4 * 20, dtype=np.uint8).tobytes()
    g.glColor3f(0.9, 0.9, 0.9)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 4)
    g.glWindowPos2i(2, 2)
    g.glBitmap(27, 20, 0, 0, 0, 0, data)
    g.glPixelStorei(g.GL_UNPACK_LSB_FIRST, 1)
    g.glPixelStorei(g.GL_UNPACK_ROW_LENGTH, 30)
    g.glPixelStorei(g.GL_UNPACK_SKIP_ROWS, 2)
    g.glPixelStorei(g.GL_UNPACK_SKIP_PIXELS, 5)
    g.glWindowPos2f(33.6, 30.2)
    g.glBitmap(19, 15, 0.5, -0.5, 0, 0, data)
    g.glWindowPos2f(3.99995, 45.99995)     # a hair below whole pixels: Mesa's 0.0001 rounds them up
    g.glBitmap(19, 15, 0.0, 0.0, 0, 0, data)


def lit_labels(g, glu):
    """Labels drawn with lighting on: the raster colour is the lit colour of the current normal and
    material -- a directional light, a positional spot with attenuation, colour material, a local
    viewer, a scaled modelview with GL_NORMALIZE, a normal facing away."""
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    glu.gluPerspective(50.0, 1.0, 1.0, 10.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glEnable(g.GL_LIGHTING)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    g.glLightfv(g.GL_LIGHT1, g.GL_POSITION, (0.0, 0.5, -2.0, 1.0))
    g.glLightfv(g.GL_LIGHT1, g.GL_DIFFUSE, (0.2, 0.9, 0.4, 1.0))
    g.glLightfv(g.GL_LIGHT1, g.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    g.glLightfv(g.GL_LIGHT1, g.GL_SPOT_DIRECTION, (0.0, -0.3, -1.0))
    g.glLightf(g.GL_LIGHT1, g.GL_SPOT_CUTOFF, 60.0)
    g.glLightf(g.GL_LIGHT1, g.GL_SPOT_EXPONENT, 4.0)
    g.glLightf(g.GL_LIGHT1, g.GL_LINEAR_ATTENUATION, 0.3)
    g.glEnable(g.GL_LIGHT0)
    g.glEnable(g.GL_LIGHT1)
    g.glMaterialfv(g.GL_FRONT, g.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 20.0)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    settings = ((g.GL_COLOR_MATERIAL, (0.9, 0.3, 0.2), (0.0, 0.0, 1.0)), (g.GL_NORMALIZE, (1, 1, 1), (0.3, 0.8, 0.6)),
                (None, (1, 1, 1), (0.0, -0.2, -1.0)), (g.GL_LIGHT_MODEL_LOCAL_VIEWER, (1, 1, 1), (0.5, 0.0, 1.0)))
    for row, (setting, color, normal) in enumerate(settings):
        if setting == g.GL_LIGHT_MODEL_LOCAL_VIEWER:
            g.glLightModeli(setting, 1)
        elif setting is not None:
            g.glEnable(setting)
        g.glColor3f(*color)
        g.glNormal3f(*normal)
        g.glPushMatrix()
        g.glScalef(1.5, 1.5, 1.5) if setting == g.GL_NORMALIZE else None
        g.glRasterPos3f(-1.0, 0.9 - 0.55 * row, -3.0)
        g.glPopMatrix()
        for _ in range(5):
            g.glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, LETTER_F)


@pytest.mark.parametrize("scene", [letters, depth_and_blend, unpacking, lit_labels])
def test_bitmaps_match_mesa(differential, scene):
    got, expected, share, worst, _ = differential(scene)
    assert (got[..., :3] != got[0, 0, :3]).any(axis=2).sum() > 100, "the scene draws too few bitmap pixels"


def test_raster_position_matches_mesa(mesa):
    """Position, validity and colour as Mesa computes them, a point clipped away included."""
    def scene(g, glu):
        _ortho(g)
        g.glRotatef(20.0, 0, 0, 1)
        out = []
        for x, y in ((10.5, 20.25), (63.0, 1.0), (100.0, 5.0)):
            g.glColor4f(0.25, 0.5, 0.75, 1.0)
            g.glRasterPos2f(x, y)
            out.append((list(g.glGetFloatv(g.GL_CURRENT_RASTER_POSITION)),
                        bool(g.glGetBooleanv(g.GL_CURRENT_RASTER_POSITION_VALID)),
                        list(g.glGetFloatv(g.GL_CURRENT_RASTER_COLOR))))
        return out
    _, expected = mesa.render(scene, 64, 64)
    with glcompat.create_context(64, 64):
        got = scene(gl, None)
    for (pos, valid, color), (mpos, mvalid, mcolor) in zip(got, expected):
        assert valid == mvalid
        if valid:
            assert np.allclose(pos, mpos, atol=1e-5) and np.allclose(color, mcolor)
    assert [v for _, v, _ in got] == [True, True, False]


def test_an_invalid_raster_position_draws_and_moves_nothing(ctx):
    _ortho(gl)
    gl.glRasterPos2f(-5.0, 10.0)
    gl.glBitmap(10, 12, 0, 0, 20.0, 0.0, LETTER_F)
    assert not ctx.read_pixels()[..., :3].any()
    assert not gl.glGetBooleanv(gl.GL_CURRENT_RASTER_POSITION_VALID)


def test_bitmaps_in_a_display_list_and_errors(ctx):
    _ortho(gl)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glBitmap(10, 12, 0, 0, 11, 0, LETTER_F)
    gl.glEndList()
    assert not ctx.read_pixels()[..., :3].any()
    gl.glRasterPos2i(2, 2)
    gl.glCallList(1)
    gl.glCallList(1)
    assert ctx.read_pixels()[..., :3].any(axis=2).sum() == 2 * 52   # the F has 52 set bits
    assert list(gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION))[:2] == [24.0, 2.0]
    with pytest.raises(glcompat.GLError, match="width and height must be >= 0"):
        gl.glBitmap(-1, 2, 0, 0, 0, 0, b"")
    with pytest.raises(ValueError, match="needs 24 bytes"):
        gl.glBitmap(10, 12, 0, 0, 0, 0, LETTER_F[:20])


def _texture(g):
    texels = np.zeros((4, 4, 3), np.uint8)
    texels[..., 0] = np.arange(4)[None, :] * 80
    texels[..., 1] = np.arange(4)[:, None] * 80
    texels[..., 2] = 200
    g.glBindTexture(g.GL_TEXTURE_2D, g.glGenTextures(1))
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_NEAREST)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 4, 4, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, texels)
    g.glEnable(g.GL_TEXTURE_2D)
    return texels


def _draw(g, kind):
    if kind == "bitmap":
        g.glBitmap(10, 12, 0, 0, 0, 0, LETTER_F)
    else:
        g.glPixelZoom(2.0, 2.0)
        g.glDrawPixels(6, 5, g.GL_RGBA, g.GL_FLOAT, np.full((5, 6, 4), (0.9, 0.7, 0.5, 1.0), np.float32))


@pytest.mark.parametrize("kind", ["bitmap", "pixels"])
def test_texturing_applies_to_bitmaps_and_pixel_rectangles(differential, kind):
    """Their fragments get the raster position's texture coordinates (each raster position its own;
    glFlush after each, as Mesa batches bitmaps and draws a batch with the last raster position's
    texture coordinates)."""
    def scene(g, u):
        g.glMatrixMode(g.GL_PROJECTION)
        g.glFrustum(-1, 1, -1, 1, 1, 10)
        g.glMatrixMode(g.GL_MODELVIEW)
        _texture(g)
        for k, (s, t, z) in enumerate(((0.3, 0.6, -2.0), (0.8, 0.1, -4.0), (0.55, 0.9, -3.0))):
            g.glTexCoord2f(s, t)
            g.glColor3f(1.0, 0.8 - 0.2 * k, 0.6)
            g.glRasterPos3f(-0.8 + 0.5 * k * -z / 3, -0.5 + 0.3 * k, z)
            _draw(g, kind)
            g.glFlush()
    differential(scene)


@pytest.mark.parametrize("kind", ["bitmap", "pixels"])
@pytest.mark.parametrize("fog_mode", ["GL_LINEAR", "GL_EXP"])
def test_fog_and_the_raster_texture_matrix_apply_as_gl_says(ctx, kind, fog_mode):
    """GL 2.1, 3.10: a bitmap's or pixel rectangle's fragments are fogged with the raster distance
    as the fog coordinate, and (2.13) the raster texture coordinates went through the texture
    matrix at glRasterPos.  Against the specification's formulas: Mesa's llvmpipe draws these
    fragments on the GPU without fog and without the texture matrix."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-1, 1, -1, 1, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    texels = _texture(gl)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.5, 0.25, 0.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, getattr(gl, fog_mode))
    gl.glFogf(gl.GL_FOG_START, 1.0)
    gl.glFogf(gl.GL_FOG_END, 6.0)
    gl.glFogf(gl.GL_FOG_DENSITY, 0.3)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.1, 0.3, 0.2, 1.0))
    gl.glTexCoord2f(0.3, 0.6)
    gl.glRasterPos3f(-0.5, -0.5, -2.0)
    distance = float(gl.glGetFloatv(gl.GL_CURRENT_RASTER_DISTANCE))
    assert abs(distance - np.sqrt(0.5 ** 2 * 2 + 4)) < 1e-6
    _draw(gl, kind)
    f = (6.0 - distance) / 5.0 if fog_mode == "GL_LINEAR" else np.exp(-0.3 * distance)
    texel = texels[int((0.6 + 0.25) * 4), int((0.3 + 0.5) * 4)] / 255.0
    expected = np.rint((f * texel + (1 - f) * np.array([0.1, 0.3, 0.2])) * 255)
    image = ctx.read_pixels()
    drawn = image[..., :3][image[..., :3].any(axis=2)]
    assert len(drawn) > 20
    assert np.abs(drawn - expected).max() <= 1, (drawn[0], expected)


def test_raster_texture_coordinates_read_back_with_every_texgen_mode(mesa):
    """GL_CURRENT_RASTER_TEXTURE_COORDS: the current coordinates through texgen (here each mode in
    turn, sphere maps too) and the texture matrix at glRasterPos, as Mesa computes them."""
    def scene(g, u):
        g.glMatrixMode(g.GL_TEXTURE)
        g.glScalef(0.5, 2.0, 1.0)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glRotatef(30, 1, 1, 0)
        g.glNormal3f(0.3, 0.4, 0.8)
        g.glTexCoord4f(0.2, 0.3, 0.4, 1.0)
        out = []
        for mode in ("GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP", "GL_REFLECTION_MAP", "GL_NORMAL_MAP"):
            for coord, cap in ((g.GL_S, g.GL_TEXTURE_GEN_S), (g.GL_T, g.GL_TEXTURE_GEN_T)):
                g.glTexGeni(coord, g.GL_TEXTURE_GEN_MODE, getattr(g, mode))
                g.glEnable(cap)
            g.glRasterPos3f(0.2, -0.1, -0.5)
            out.append(np.asarray(g.glGetFloatv(g.GL_CURRENT_RASTER_TEXTURE_COORDS), np.float64))
        return out
    expected = mesa.render(scene, 8, 8)[1]
    with glcompat.create_context(8, 8):
        got = scene(gl, None)
    np.testing.assert_allclose(np.array(got), np.array(expected), atol=2e-6)
