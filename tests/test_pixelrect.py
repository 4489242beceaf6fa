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
    with glcompat.create_context(8, 8), pytest.raises(NotImplementedError, match="depth rectangles"):
        gl.glDrawPixels(1, 1, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, np.zeros(1, np.float32))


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
