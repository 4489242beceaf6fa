"""glDrawPixels, glCopyPixels and glPixelZoom against Mesa: formats and types, zoom (enlarging,
shrinking, mirrored), the raster position's depth through the depth test, blending."""
import numpy as np
import pytest

import glcompat
from glcompat import gl

RNG = np.random.default_rng(12)
IMAGE = RNG.integers(0, 256, (7, 9, 4)).astype(np.uint8)   # height 7, width 9


def _ortho(g):
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0, 64, 0, 64, -1, 1)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()


@pytest.mark.parametrize("fmt,comps,type_", [("GL_RGBA", 4, "GL_UNSIGNED_BYTE"), ("GL_RGB", 3, "GL_UNSIGNED_BYTE"),
                                             ("GL_LUMINANCE", 1, "GL_UNSIGNED_BYTE"), ("GL_BGRA", 4, "GL_UNSIGNED_BYTE"),
                                             ("GL_RGB", 3, "GL_FLOAT"), ("GL_LUMINANCE_ALPHA", 2, "GL_UNSIGNED_SHORT")])
def test_draw_pixels_formats_and_types(differential, fmt, comps, type_):
    data = IMAGE[..., :comps]
    if type_ == "GL_FLOAT":
        data = (data / 255.0).astype(np.float32)
    elif type_ == "GL_UNSIGNED_SHORT":
        data = data.astype(np.uint16) * 257

    def scene(g, u):
        _ortho(g)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glRasterPos2f(10.3, 20.7)
        g.glDrawPixels(9, 7, getattr(g, fmt), getattr(g, type_), data)
    differential(scene)


@pytest.mark.parametrize("zoom", [(2.0, 3.0), (1.5, 0.5), (-2.0, 1.0), (1.0, -1.5)])
def test_pixel_zoom(differential, zoom):
    def scene(g, u):
        _ortho(g)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glPixelZoom(*zoom)
        g.glRasterPos2f(30.0, 30.0)
        g.glDrawPixels(9, 7, g.GL_RGBA, g.GL_UNSIGNED_BYTE, IMAGE)
    differential(scene)


def test_raster_depth_and_blending_apply(differential):
    """The rectangle is drawn at the raster position's depth, behind a quad in front of half of it,
    and blended with what is there."""
    def scene(g, u):
        _ortho(g)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glColor3f(0.2, 0.3, 0.9)
        g.glRectf(0, 0, 20, 64)                        # at depth 0.5
        g.glEnable(g.GL_BLEND)
        g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glPixelZoom(3.0, 3.0)
        g.glRasterPos3f(8.0, 10.0, -0.5)              # depth 0.75: behind the quad
        g.glDrawPixels(9, 7, g.GL_RGBA, g.GL_UNSIGNED_BYTE, IMAGE)
    differential(scene)


def test_copy_pixels_with_zoom(differential):
    def scene(g, u):
        _ortho(g)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glRasterPos2i(2, 3)
        g.glDrawPixels(9, 7, g.GL_RGBA, g.GL_UNSIGNED_BYTE, IMAGE)
        g.glRasterPos2i(30, 12)
        g.glPixelZoom(2.0, 2.0)
        g.glCopyPixels(2, 3, 9, 7, g.GL_COLOR)
    differential(scene)


def test_zoom_state_and_errors(mesa):
    import OpenGL.error

    def scene(g, u):
        g.glPixelZoom(2.5, -1.0)
        g.glPushAttrib(g.GL_PIXEL_MODE_BIT)
        g.glPixelZoom(1.0, 1.0)
        g.glPopAttrib()
        zoom = [float(g.glGetFloatv(g.GL_ZOOM_X)), float(g.glGetFloatv(g.GL_ZOOM_Y))]
        errors = []
        for call in (lambda: g.glDrawPixels(-1, 2, g.GL_RGB, g.GL_UNSIGNED_BYTE, b"\0" * 6),
                     lambda: g.glDrawPixels(1, 1, g.GL_RGB, g.GL_UNSIGNED_SHORT_4_4_4_4, b"\0" * 8),
                     lambda: g.glCopyPixels(0, 0, 2, 2, g.GL_RGB)):
            try:
                call()
                errors.append(g.glGetError())
            except (OpenGL.error.GLError, glcompat.GLError) as e:
                errors.append(e.err)
        return zoom, errors
    _, theirs = mesa.render(scene, 8, 8)
    with glcompat.create_context(8, 8):
        assert scene(gl, glcompat.glu) == theirs
    with glcompat.create_context(8, 8), pytest.raises(NotImplementedError, match="bitmaps of indices"):
        gl.glDrawPixels(8, 1, gl.GL_COLOR_INDEX, gl.GL_BITMAP, b"\xff")


@pytest.mark.parametrize("position,zoom", [((2.5, 3.7), (2.0, -3.0)), ((10.3, 20.5), (0.3, 0.2)),
                                           ((7.5, 8.5), (1.0, 1.0))])
def test_a_fractional_raster_position_is_rounded_first(differential, position, zoom):
    """Mesa rounds the raster position to the nearest pixel corner (halves up), then zooms.  (Where
    a zoomed pixel's edge falls exactly on a pixel centre, as with a zoom of 1.5, Mesa's texture
    coordinate there decides, and about 1% of such pixels go the other way: not compared.)"""
    def scene(g, u):
        _ortho(g)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glPixelZoom(*zoom)
        g.glRasterPos2f(*position)
        g.glDrawPixels(9, 7, g.GL_RGBA, g.GL_UNSIGNED_BYTE, IMAGE)
    differential(scene)


def _scene_with_depth_and_stencil(g):
    g.glClearDepth(0.6)
    g.glClearStencil(1)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT | g.GL_STENCIL_BUFFER_BIT)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glBegin(g.GL_TRIANGLES)
    g.glColor3f(0.2, 0.6, 0.9)
    g.glVertex3f(-0.9, -0.9, -0.5); g.glVertex3f(0.9, -0.7, 0.5); g.glVertex3f(-0.2, 0.9, 0.0)
    g.glEnd()


def _depth_buffer(g, size):
    return np.asarray(g.glReadPixels(0, 0, size, size, g.GL_DEPTH_COMPONENT, g.GL_UNSIGNED_INT), np.int64)


@pytest.mark.parametrize("type_", ["GL_FLOAT", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_BYTE"])
def test_draw_pixels_of_depth(differential, mesa, type_):
    """Depth pixels are fragments of the raster colour at their own depths, through the depth test
    (here GL_LESS against a triangle and the cleared depth), zoomed; the depth buffer they leave
    equals Mesa's to 4 steps in 2^24 (glcompat passes each depth through a float32 vertex)."""
    ramp = np.linspace(0.0, 1.0, 20 * 12).reshape(12, 20)
    dtype = {"GL_FLOAT": np.float32, "GL_UNSIGNED_SHORT": np.uint16, "GL_UNSIGNED_BYTE": np.uint8}[type_]
    data = (ramp * (np.iinfo(dtype).max if dtype != np.float32 else 1.0)).astype(dtype)

    def scene(g, u):
        _scene_with_depth_and_stencil(g)
        g.glColor3f(1.0, 0.3, 0.1)   # the raster colour the depth pixels get
        g.glRasterPos2f(-0.8, -0.6)
        g.glPixelZoom(2.0, 3.0)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glDrawPixels(20, 12, g.GL_DEPTH_COMPONENT, getattr(g, type_), data)
        return _depth_buffer(g, 48)
    got, expected, *_ = differential(scene, 48, 48)
    _, theirs = mesa.render(scene, 48, 48)
    with glcompat.create_context(48, 48):
        ours = scene(gl, glcompat.glu)
    assert np.abs(ours - theirs).max() <= 4 * 256   # 24-bit depth read as 32-bit: a step is 256


@pytest.mark.parametrize("mask", [0xFF, 0x0C])
def test_draw_pixels_of_stencil_then_a_stencil_test(differential, mask):
    """Stencil pixels go through the scissor box and the writemask alone; a quad drawn with the
    stencil test afterwards shows what they wrote."""
    pattern = (np.arange(16 * 10).reshape(10, 16) % 7).astype(np.uint8) * 5

    def scene(g, u):
        _scene_with_depth_and_stencil(g)
        g.glEnable(g.GL_SCISSOR_TEST)
        g.glScissor(4, 4, 36, 30)
        g.glStencilMask(mask)
        g.glRasterPos2f(-0.9, -0.9)
        g.glPixelZoom(2.0, 2.0)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glDrawPixels(16, 10, g.GL_STENCIL_INDEX, g.GL_UNSIGNED_BYTE, pattern)
        g.glDisable(g.GL_SCISSOR_TEST)
        g.glDisable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_STENCIL_TEST)
        for k, colour in ((1, (1, 0, 0)), (5, (0, 1, 0)), (10, (0, 0, 1)), (13, (1, 1, 0))):
            g.glStencilFunc(g.GL_EQUAL, k, 0xFF)
            g.glColor3f(*colour)
            g.glRectf(-1, -1, 1, 1)
        return np.asarray(g.glReadPixels(0, 0, 48, 48, g.GL_STENCIL_INDEX, g.GL_UNSIGNED_BYTE))
    differential(scene, 48, 48)


def test_copy_pixels_of_depth_and_stencil(differential):
    def scene(g, u):
        _scene_with_depth_and_stencil(g)
        g.glEnable(g.GL_STENCIL_TEST)
        g.glStencilFunc(g.GL_ALWAYS, 9, 0xFF)
        g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_REPLACE)
        g.glRectf(-0.3, -0.3, 0.2, 0.4)
        g.glDisable(g.GL_STENCIL_TEST)
        g.glColor3f(0.9, 0.9, 0.2)
        g.glRasterPos2f(0.0, 0.0)
        g.glPixelZoom(1.0, -1.0)
        g.glCopyPixels(4, 4, 20, 18, g.GL_DEPTH)       # the copied depths, tested against what is there
        g.glRasterPos2f(-1.0, 0.2)
        g.glPixelZoom(2.0, 1.0)
        g.glCopyPixels(14, 14, 10, 10, g.GL_STENCIL)
        g.glEnable(g.GL_STENCIL_TEST)
        g.glDisable(g.GL_DEPTH_TEST)
        g.glStencilFunc(g.GL_EQUAL, 9, 0xFF)
        g.glColor3f(1, 0, 1)
        g.glRectf(-1, -1, 1, 1)
    differential(scene, 48, 48)
