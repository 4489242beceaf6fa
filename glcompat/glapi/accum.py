"""The accumulation buffer (GL 1.5, section 4.2.4): glClearAccum, glClear(GL_ACCUM_BUFFER_BIT) and glAccum.

As Mesa keeps it for a window: 16-bit signed normalized RGBA (values in [-1, 1], steps of 1/32767),
with Mesa's integer arithmetic -- a cleared value ((65535 v) - 1) / 2, products truncated toward
zero, sums wrapping as 16-bit integers do -- and, since Mesa's window colour buffers are sRGB, the
colour buffer read as linear values by GL_ACCUM and GL_LOAD and written back sRGB-encoded by
GL_RETURN (which the colour mask and the scissor box restrict, and nothing else).  Every operation
covers the scissor box when the scissor test is on, else the whole framebuffer.
"""
import numpy as np

from .. import constants as c
from ..errors import record
from .common import checked, enum_name, finite_numbers

OPS = (c.GL_ACCUM, c.GL_LOAD, c.GL_RETURN, c.GL_MULT, c.GL_ADD)


def _buffer(ctx):
    """The context's accumulation buffer, (height, width, 4) int16, made (cleared to 0) on first use."""
    acc = getattr(ctx, "accum_buffer", None)
    if acc is None or acc.shape[:2] != (ctx.height, ctx.width):
        acc = ctx.accum_buffer = np.zeros((ctx.height, ctx.width, 4), np.int16)
    return acc


def _region(ctx):
    """(x, y, width, height) the operations cover: the scissor box within the framebuffer, or all."""
    if not ctx.state.enable.caps[c.GL_SCISSOR_TEST]:
        return 0, 0, ctx.width, ctx.height
    x, y, w, h = ctx.state.scissor.box
    x0, y0 = max(int(x), 0), max(int(y), 0)
    x1, y1 = min(int(x) + int(w), ctx.width), min(int(y) + int(h), ctx.height)
    return x0, y0, max(x1 - x0, 0), max(y1 - y0, 0)


def _wrap16(values):
    """Integers as C stores them in a GLshort: modulo 2^16, two's complement."""
    return ((np.asarray(values, np.int64) + 32768) % 65536 - 32768).astype(np.int16)


def _srgb_to_linear(u8):
    f = u8.astype(np.float32) / np.float32(255.0)
    return np.where(f <= 0.04045, f / np.float32(12.92), ((f + np.float32(0.055)) / np.float32(1.055)) ** np.float32(2.4))


def _linear_to_srgb8(x):
    x = np.clip(np.nan_to_num(x, nan=0.0), 0.0, 1.0)
    s = np.where(x <= 0.0031308, x * 12.92, 1.055 * x ** (1 / 2.4) - 0.055)
    return np.round(s * 255.0).astype(np.uint8)


def _colour(ctx, region):
    """The colour buffer's region as linear floats (RGB from sRGB, alpha as it is), rows bottom first."""
    x, y, w, h = region
    rgba = ctx.read_raw(x, y, w, h)
    out = np.empty(rgba.shape, np.float32)
    out[..., :3] = _srgb_to_linear(rgba[..., :3])
    out[..., 3] = rgba[..., 3].astype(np.float32) / np.float32(255.0)
    return out


def glClearAccum(red, green, blue, alpha):
    ctx = checked("glClearAccum")
    if ctx:
        values = finite_numbers(ctx, "glClearAccum", [red, green, blue, alpha])
        ctx.state.accum.clear = tuple(min(max(float(v), -1.0), 1.0) for v in values)


def clear_accum(ctx):
    """glClear(GL_ACCUM_BUFFER_BIT): the region to the clear value, as Mesa's FLOAT_TO_SHORT makes it."""
    clear = ctx.state.accum.clear
    x, y, w, h = _region(ctx)
    value = [int((int(np.float32(65535.0) * np.float32(v)) - 1) / 2) for v in clear]   # C: truncates to zero
    _buffer(ctx)[y:y + h, x:x + w] = np.array(value, np.int16)


def glAccum(op, value):
    ctx = checked("glAccum")
    if not ctx:
        return
    if op not in OPS:
        return record(ctx, c.GL_INVALID_ENUM, "glAccum", f"op must be GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT or GL_ADD, "
                                                         f"got {enum_name(op)}")
    value = np.float32(finite_numbers(ctx, "glAccum", [value])[0])
    if not np.isfinite(value):
        raise ValueError(f"glAccum: value must be a finite number, got {value}")
    ctx.renderer.flush()
    region = _region(ctx)
    x, y, w, h = region
    if w == 0 or h == 0:
        return
    acc = _buffer(ctx)
    view = acc[y:y + h, x:x + w]
    if op in (c.GL_ACCUM, c.GL_LOAD):
        # (GLshort) (rgba * value * 32767): truncated toward zero
        incoming = np.trunc(_colour(ctx, region) * (value * np.float32(32767.0))).astype(np.int64)
        view[...] = _wrap16(incoming if op == c.GL_LOAD else view.astype(np.int64) + _wrap16(incoming))
    elif op == c.GL_ADD:
        view[...] = _wrap16(view.astype(np.int64) + int(np.trunc(value * np.float32(32767.0))))
    elif op == c.GL_MULT:
        view[...] = _wrap16(np.trunc(view.astype(np.float32) * value))
    else:
        _return(ctx, region, view.astype(np.float32) * (value / np.float32(32767.0)))


def _return(ctx, region, rgba):
    """GL_RETURN: the scaled values written to the colour buffer through the colour mask only."""
    out = np.empty(rgba.shape, np.uint8)
    out[..., :3] = _linear_to_srgb8(rgba[..., :3])
    out[..., 3] = np.round(np.clip(np.nan_to_num(rgba[..., 3]), 0.0, 1.0) * 255.0).astype(np.uint8)
    mask = np.asarray(ctx.state.color.mask, bool)
    if not mask.all():
        x, y, w, h = region
        out = np.where(mask, out, ctx.read_raw(x, y, w, h))
    ctx.write_raw(region, out)


__all__ = [n for n in globals() if n.startswith("gl")]
