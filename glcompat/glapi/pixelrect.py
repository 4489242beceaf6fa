"""Pixel rectangles (GL 2.1, 3.6 and 4.3.3): glDrawPixels and glCopyPixels of colour, depth and
stencil, and glPixelZoom.

A pixel (i, j) of the rectangle covers the window region from (x_r + zoom_x i, y_r + zoom_y j) to
(x_r + zoom_x (i + 1), y_r + zoom_y (j + 1)) about the raster position (rounded to the nearest
pixel corner first, as Mesa does); each window pixel whose
centre lies in it gets a fragment of the pixel's colour at the raster depth, through the
per-fragment operations (bitmap.window_fragments).  The client's pixels are unpacked as a texture
image's are (every format and type of the texture path, glPixelStore's unpacking).  Depth pixels
become fragments of the raster colour at their own depths; stencil pixels are written as GL 4.3.1
says, through the scissor box and the stencil writemask alone; colour indices become colours
through the I_TO_RGBA maps; all of them through the pixel transfer (pixeltransfer), and textured
and fogged with the raster position's texture coordinates and distance (bitmap.window_fragments).
Bitmaps of indices are not emulated yet and say so.
"""
from contextlib import contextmanager

import numpy as np

from .. import constants as c
from .. import pixels as px
from ..errors import record
from . import pixeltransfer
from .bitmap import window_fragments
from .common import NOTHING, SHADER, changing, commit, enum_name, finite_numbers, negative_size

_NOT_COLOUR = {c.GL_DEPTH_STENCIL: "depth-stencil"}


def glPixelZoom(xfactor, yfactor):
    ctx = changing("glPixelZoom", NOTHING)
    if ctx:
        ctx.state.pixel_mode.zoom = tuple(float(v) for v in finite_numbers(ctx, "glPixelZoom", [xfactor, yfactor]))


def _rgba(ctx, components, fmt, gl_type):
    """Client components (height, width, n) as RGBA floats, GL's missing components 0 and alpha 1,
    through the pixel transfer (which sees float data unclamped), clamped."""
    return np.clip(pixeltransfer.rgba(ctx, px.rgba_floats(components, fmt, gl_type)), 0.0, 1.0)


def _zoomed(ctx, width, height):
    """(window xs, window ys, pixel columns, pixel rows) of the fragments of a width x height rectangle."""
    zx, zy = ctx.state.pixel_mode.zoom
    # Mesa rounds the raster position to the nearest pixel corner (halves up) before zooming
    x_r, y_r = (float(np.floor(v + 0.5)) for v in ctx.state.current.raster_position[:2])

    def axis(origin, zoom, count, limit):
        ends = sorted((origin, origin + zoom * count))
        window = np.arange(max(int(np.floor(ends[0])) - 1, 0), min(int(np.ceil(ends[1])) + 1, limit))
        if not zoom:
            return window[:0], window[:0]
        where = (window + 0.5 - origin) / zoom
        # a centre on a boundary goes to the pixel it starts (zoom > 0) or ends (zoom < 0), as Mesa
        index = (np.floor(where) if zoom > 0 else np.ceil(where) - 1).astype(int)
        keep = (index >= 0) & (index < count)
        return window[keep], index[keep]
    wx, cols = axis(x_r, zx, width, ctx.width)
    wy, rows = axis(y_r, zy, height, ctx.height)
    gx, gy = np.meshgrid(wx, wy)
    gc, gr = np.meshgrid(cols, rows)
    return gx.ravel(), gy.ravel(), gc.ravel(), gr.ravel()


def _draw_rectangle(ctx, name, rgba=None, depth=None, stencil=None):
    """The fragments of a colour (rgba), depth or stencil rectangle, (height, width[, 4]), rows bottom first."""
    if not ctx.state.current.raster_valid:
        return
    if ctx.state.pixel_mode.zoom == (0.0, 0.0):
        return
    image = rgba if rgba is not None else depth if depth is not None else stencil
    xs, ys, cols, rows = _zoomed(ctx, image.shape[1], image.shape[0])
    if rgba is not None:
        window_fragments(ctx, xs, ys, rgba[rows, cols], name)
    elif depth is not None:
        window_fragments(ctx, xs, ys, ctx.state.current.raster_color, name, depths=depth[rows, cols])
    else:
        values = stencil[rows, cols]
        for value in np.unique(values):
            keep = values == value
            with _stencil_writes(ctx, int(value)):
                window_fragments(ctx, xs[keep], ys[keep], (0.0, 0.0, 0.0, 0.0), name)


@contextmanager
def _stencil_writes(ctx, value):
    """The state that writes ``value`` into the stencil buffer through the scissor box and the
    stencil writemask alone (GL 2.1, 4.3.1): no colour, depth or test but the stencil's, which
    always passes and replaces."""
    s = ctx.state
    commit(ctx, SHADER)
    saved = (s.stencil.func, s.stencil.ref, s.stencil.value_mask, s.stencil.fail, s.stencil.zfail, s.stencil.zpass,
             s.color.mask, s.depth.mask, dict(s.enable.caps))
    s.stencil.func, s.stencil.ref, s.stencil.value_mask = c.GL_ALWAYS, value, 0xFF
    s.stencil.fail = s.stencil.zfail = s.stencil.zpass = c.GL_REPLACE
    s.color.mask, s.depth.mask = (False, False, False, False), False
    s.enable.caps.update({c.GL_STENCIL_TEST: True, c.GL_DEPTH_TEST: False, c.GL_ALPHA_TEST: False, c.GL_BLEND: False,
                          c.GL_COLOR_LOGIC_OP: False, c.GL_FOG: False, c.GL_LIGHTING: False})
    try:
        yield
    finally:
        ctx.renderer.flush()
        (s.stencil.func, s.stencil.ref, s.stencil.value_mask, s.stencil.fail, s.stencil.zfail, s.stencil.zpass,
         s.color.mask, s.depth.mask, caps) = saved
        s.enable.caps.update(caps)
        ctx.renderer.dirty(SHADER)
        ctx.renderer.applier.forget()


def _depth_floats(values, gl_type):
    """Client depth components as floats: signed integers by GL 2.1's table 2.9, (2c + 1) / (2^b - 1),
    as Mesa converts depths (colours take the SNORM rule of px.to_float)."""
    if gl_type in (c.GL_BYTE, c.GL_SHORT, c.GL_INT):
        bits = np.dtype(px.TYPE_DTYPES[gl_type]).itemsize * 8
        return ((2.0 * values.astype(np.float64) + 1.0) / (2.0 ** bits - 1.0)).astype(np.float32)
    return px.to_float(values, gl_type)


def _depth_values(ctx, depths):
    """Depths through the transfer's scale and bias, as window depths in [0, 1]."""
    return np.clip(pixeltransfer.depth(ctx, depths), 0.0, 1.0)


def _stencil_values(ctx, indices):
    """Stencil indices through the transfer's shift, offset and map, as the 8-bit values the
    stencil buffer keeps (GL masks to its bits)."""
    return (pixeltransfer.stencil(ctx, indices) & 0xFF).astype(np.uint8)


def glDrawPixels(width, height, format, type, pixels):
    from .texture import _client_elements

    ctx = changing("glDrawPixels", None)
    if not ctx:
        return
    width, height = int(width), int(height)
    if negative_size(ctx, "glDrawPixels", width, height):
        return
    if format in _NOT_COLOUR:
        raise NotImplementedError(f"glDrawPixels({enum_name(format)}): {_NOT_COLOUR[format]} rectangles are not "
                                  f"emulated yet")
    if format in (c.GL_DEPTH_COMPONENT, c.GL_STENCIL_INDEX, c.GL_COLOR_INDEX):
        return _draw_indices_or_depths(ctx, width, height, format, type, pixels)
    if format not in px.FORMAT_LAYOUT:
        return record(ctx, c.GL_INVALID_ENUM, "glDrawPixels", f"format {enum_name(format)} is not a pixel format")
    if type not in px.TYPE_DTYPES and type not in px.PACKED_TYPES:
        return record(ctx, c.GL_INVALID_ENUM, "glDrawPixels", f"type {enum_name(type)} is not a pixel type")
    mismatch = px.packed_format_mismatch(format, type)
    if mismatch:
        return record(ctx, c.GL_INVALID_OPERATION, "glDrawPixels", mismatch)
    if width == 0 or height == 0 or pixels is None:
        return
    elements = _client_elements(ctx, "glDrawPixels", pixels, width, height, 1, format, type)
    if elements is None:
        return
    _draw_rectangle(ctx, "glDrawPixels", _rgba(ctx, px.components(np.ascontiguousarray(elements[0]), type), format, type))


def _draw_indices_or_depths(ctx, width, height, format, type, pixels):
    """Depth, stencil and (in RGBA mode, through the I_TO_RGBA maps) colour-index pixels."""
    from .texture import _client_elements

    if type == c.GL_BITMAP:
        raise NotImplementedError(f"glDrawPixels({enum_name(format)}, GL_BITMAP): bitmaps of indices are not "
                                  "emulated yet")
    if type not in px.TYPE_DTYPES:
        return record(ctx, c.GL_INVALID_ENUM, "glDrawPixels", f"type {enum_name(type)} is not a component type "
                                                              f"of {enum_name(format)} pixels")
    if width == 0 or height == 0 or pixels is None:
        return
    # one component a pixel: unpacked as a one-channel image is
    elements = _client_elements(ctx, "glDrawPixels", pixels, width, height, 1, c.GL_RED, type)
    if elements is None:
        return
    values = np.ascontiguousarray(elements[0])[..., 0]
    if format == c.GL_DEPTH_COMPONENT:
        _draw_rectangle(ctx, "glDrawPixels", depth=_depth_values(ctx, _depth_floats(values, type)))
    elif format == c.GL_COLOR_INDEX:
        indices = np.trunc(values) if type == c.GL_FLOAT else values
        _draw_rectangle(ctx, "glDrawPixels", rgba=pixeltransfer.index_to_rgba(ctx, indices))
    else:
        _draw_rectangle(ctx, "glDrawPixels", stencil=_stencil_values(ctx, np.trunc(values) if type == c.GL_FLOAT
                                                                     else values))


def glCopyPixels(x, y, width, height, type):
    ctx = changing("glCopyPixels", None)
    if not ctx:
        return
    width, height = int(width), int(height)
    if negative_size(ctx, "glCopyPixels", width, height):
        return
    if type not in (c.GL_COLOR, c.GL_DEPTH, c.GL_STENCIL):
        return record(ctx, c.GL_INVALID_ENUM, "glCopyPixels", f"type must be GL_COLOR, GL_DEPTH or GL_STENCIL, "
                                                              f"got {enum_name(type)}")
    if width == 0 or height == 0:
        return
    ctx.renderer.flush()
    if type == c.GL_COLOR:
        rgba = _read_clipped(ctx, int(x), int(y), width, height, c.GL_RGBA).astype(np.float32) / 255.0
        _draw_rectangle(ctx, "glCopyPixels", rgba=np.clip(pixeltransfer.rgba(ctx, rgba), 0.0, 1.0))
    elif type == c.GL_DEPTH:
        depths = _read_clipped(ctx, int(x), int(y), width, height, c.GL_DEPTH_COMPONENT)[..., 0]
        _draw_rectangle(ctx, "glCopyPixels", depth=_depth_values(ctx, depths))
    else:
        indices = _read_clipped(ctx, int(x), int(y), width, height, c.GL_STENCIL_INDEX)[..., 0]
        _draw_rectangle(ctx, "glCopyPixels", stencil=_stencil_values(ctx, indices))


_READ_AS = {c.GL_RGBA: (4, np.uint8, c.GL_UNSIGNED_BYTE), c.GL_DEPTH_COMPONENT: (1, np.float32, c.GL_FLOAT),
            c.GL_STENCIL_INDEX: (1, np.uint8, c.GL_UNSIGNED_BYTE)}


def _read_clipped(ctx, x, y, width, height, fmt):
    """The framebuffer's colour (8-bit), depth (float) or stencil in the rectangle, (height, width, n);
    outside the framebuffer undefined (0, as Context.read_raw gives)."""
    comps, dtype, gl_type = _READ_AS[fmt]
    return ctx.read_raw(x, y, width, height, fmt, dtype, comps, gl_type)


__all__ = [n for n in globals() if n.startswith("gl")]
