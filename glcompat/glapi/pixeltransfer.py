"""Pixel transfer (GL 2.1, 3.6.5 and 4.3.2): glPixelTransfer's scales, biases and index shifts, the
pixel maps of glPixelMap, applied as GL says to the pixels of glDrawPixels, glCopyPixels,
glReadPixels, glTexImage/glTexSubImage and glCopyTexImage -- colour components scaled, biased,
clamped and, with GL_MAP_COLOR, looked up in the component's map (Mesa's rounding of the index);
depths scaled and biased; stencil indices shifted, offset and, with GL_MAP_STENCIL, mapped.
The colour-index maps are kept for glGetPixelMap; colour-index mode itself is not emulated.
"""
import numpy as np

from .. import constants as c
from ..errors import record
from .common import NOTHING, changing, enum_name

MAX_PIXEL_MAP_TABLE = 256   # Mesa's
COLOR_MAPS = (c.GL_PIXEL_MAP_R_TO_R, c.GL_PIXEL_MAP_G_TO_G, c.GL_PIXEL_MAP_B_TO_B, c.GL_PIXEL_MAP_A_TO_A)
INDEX_MAPS = (c.GL_PIXEL_MAP_I_TO_I, c.GL_PIXEL_MAP_S_TO_S, c.GL_PIXEL_MAP_I_TO_R, c.GL_PIXEL_MAP_I_TO_G,
              c.GL_PIXEL_MAP_I_TO_B, c.GL_PIXEL_MAP_I_TO_A)   # sizes must be powers of two
MAPS = COLOR_MAPS + INDEX_MAPS
_INTEGER_MAPS = (c.GL_PIXEL_MAP_I_TO_I, c.GL_PIXEL_MAP_S_TO_S)   # indices, not colours

_SCALES = {c.GL_RED_SCALE: 0, c.GL_GREEN_SCALE: 1, c.GL_BLUE_SCALE: 2, c.GL_ALPHA_SCALE: 3}
_BIASES = {c.GL_RED_BIAS: 0, c.GL_GREEN_BIAS: 1, c.GL_BLUE_BIAS: 2, c.GL_ALPHA_BIAS: 3}
PNAMES = (tuple(_SCALES) + tuple(_BIASES) + (c.GL_DEPTH_SCALE, c.GL_DEPTH_BIAS, c.GL_MAP_COLOR, c.GL_MAP_STENCIL,
                                            c.GL_INDEX_SHIFT, c.GL_INDEX_OFFSET))


def value(mode, pname):
    """glGet of a transfer parameter from the state's PixelModeState ``mode``."""
    if pname in _SCALES:
        return mode.scale[_SCALES[pname]]
    if pname in _BIASES:
        return mode.bias[_BIASES[pname]]
    return {c.GL_DEPTH_SCALE: mode.depth_scale, c.GL_DEPTH_BIAS: mode.depth_bias, c.GL_MAP_COLOR: int(mode.map_color),
            c.GL_MAP_STENCIL: int(mode.map_stencil), c.GL_INDEX_SHIFT: mode.index_shift,
            c.GL_INDEX_OFFSET: mode.index_offset}[pname]


def _transfer(name, cast):
    def call(pname, param):
        ctx = changing(name, NOTHING)
        if not ctx:
            return
        mode = ctx.state.pixel_mode
        if pname not in PNAMES:
            return record(ctx, c.GL_INVALID_ENUM, name, f"pname {enum_name(pname)} is no pixel transfer parameter")
        if not np.isfinite(float(param)):
            return record(ctx, c.GL_INVALID_VALUE, name, f"the value must be a finite number, got {param!r}")
        v = cast(param)
        if pname in _SCALES:
            mode.scale = tuple(v if k == _SCALES[pname] else s for k, s in enumerate(mode.scale))
        elif pname in _BIASES:
            mode.bias = tuple(v if k == _BIASES[pname] else s for k, s in enumerate(mode.bias))
        elif pname in (c.GL_MAP_COLOR, c.GL_MAP_STENCIL):
            setattr(mode, "map_color" if pname == c.GL_MAP_COLOR else "map_stencil", bool(v))
        elif pname in (c.GL_INDEX_SHIFT, c.GL_INDEX_OFFSET):
            setattr(mode, "index_shift" if pname == c.GL_INDEX_SHIFT else "index_offset", int(v))
        else:
            setattr(mode, "depth_scale" if pname == c.GL_DEPTH_SCALE else "depth_bias", float(v))
    call.__name__ = call.__qualname__ = name
    return call


glPixelTransferf = _transfer("glPixelTransferf", float)
glPixelTransferi = _transfer("glPixelTransferi", int)


def _pixel_map(name, kind):
    def call(map, mapsize, values=None):
        ctx = changing(name, NOTHING)
        if not ctx:
            return
        if values is None:   # PyOpenGL's two-argument form: the values, their count implied
            mapsize, values = len(mapsize), mapsize
        if map not in MAPS:
            return record(ctx, c.GL_INVALID_ENUM, name, f"map {enum_name(map)} is no pixel map")
        size = int(mapsize)
        if not 1 <= size <= MAX_PIXEL_MAP_TABLE:
            return record(ctx, c.GL_INVALID_VALUE, name, f"mapsize must be in [1, {MAX_PIXEL_MAP_TABLE}], got {size}")
        if map in INDEX_MAPS and size & (size - 1):
            return record(ctx, c.GL_INVALID_VALUE, name, f"the size of {enum_name(map)} must be a power of two, "
                                                         f"got {size}")
        data = np.asarray(values, np.float64).ravel()
        if len(data) < size:
            raise ValueError(f"{name}: {size} values asked for, {len(data)} given")
        data = data[:size]
        if not np.isfinite(data).all():
            return record(ctx, c.GL_INVALID_VALUE, name, "the map's values must be finite numbers")
        if kind != "f" and map not in _INTEGER_MAPS:   # integers map to [0, 1] for colours
            data = data / (0xFFFFFFFF if kind == "ui" else 0xFFFF)
        # as Mesa stores them: indices rounded to integers, colours clamped to [0, 1]
        data = np.round(data) if map in _INTEGER_MAPS else np.clip(data, 0.0, 1.0)
        ctx.state.pixel_maps = {**ctx.state.pixel_maps, map: tuple(float(v) for v in data)}
    call.__name__ = call.__qualname__ = name
    return call


glPixelMapfv, glPixelMapuiv, glPixelMapusv = (_pixel_map("glPixelMapfv", "f"), _pixel_map("glPixelMapuiv", "ui"),
                                              _pixel_map("glPixelMapusv", "us"))


def _get_pixel_map(name, dtype, kind):
    def call(map, values=None):
        ctx = changing(name, NOTHING)
        if not ctx:
            return None
        if map not in MAPS:
            return record(ctx, c.GL_INVALID_ENUM, name, f"map {enum_name(map)} is no pixel map")
        data = np.asarray(ctx.state.pixel_maps[map], np.float64)
        if kind != "f" and map not in _INTEGER_MAPS:
            data = np.round(np.clip(data, 0.0, 1.0) * (0xFFFFFFFF if kind == "ui" else 0xFFFF))
        elif kind != "f":   # indices saturate at the type's largest value, as Mesa's
            data = np.clip(data, 0, np.iinfo(dtype).max)
        out = data.astype(dtype)
        if values is not None:
            np.asarray(values).reshape(-1)[:len(out)] = out
        return out
    call.__name__ = call.__qualname__ = name
    return call


glGetPixelMapfv = _get_pixel_map("glGetPixelMapfv", np.float32, "f")
glGetPixelMapuiv = _get_pixel_map("glGetPixelMapuiv", np.uint32, "ui")
glGetPixelMapusv = _get_pixel_map("glGetPixelMapusv", np.uint16, "us")


# --- applying it -------------------------------------------------------------------------------------

def colour_active(ctx):
    mode = ctx.state.pixel_mode
    return mode.map_color or mode.scale != (1.0, 1.0, 1.0, 1.0) or mode.bias != (0.0, 0.0, 0.0, 0.0)


def rgba(ctx, values):
    """Float RGBA (..., 4) through the colour transfer: scale and bias, clamped, mapped."""
    if not colour_active(ctx):
        return values
    mode, maps = ctx.state.pixel_mode, ctx.state.pixel_maps
    out = np.clip(values.astype(np.float32) * np.float32(mode.scale) + np.float32(mode.bias), 0.0, 1.0)
    if mode.map_color:
        for k, m in enumerate(COLOR_MAPS):
            table = np.asarray(maps[m], np.float32)
            index = np.clip(np.rint(out[..., k] * np.float32(len(table) - 1)), 0, len(table) - 1)   # Mesa: to even
            out[..., k] = table[index.astype(np.int64)]
    return out


def depth(ctx, values):
    mode = ctx.state.pixel_mode
    if (mode.depth_scale, mode.depth_bias) == (1.0, 0.0):
        return values
    return np.clip(values * np.float32(mode.depth_scale) + np.float32(mode.depth_bias), 0.0, 1.0)


def index_to_rgba(ctx, indices):
    """Colour indices of glDrawPixels(GL_COLOR_INDEX) in RGBA mode (GL 2.1, 3.6.5): shifted, offset
    and looked up in the GL_PIXEL_MAP_I_TO_R/G/B/A maps (masked to their sizes).  The RGBA scale,
    bias and maps come before the index lookup in GL's order, for RGBA groups only: not here."""
    v = shifted(ctx.state.pixel_mode, indices)
    out = np.empty(v.shape + (4,), np.float32)
    for k, m in enumerate((c.GL_PIXEL_MAP_I_TO_R, c.GL_PIXEL_MAP_I_TO_G, c.GL_PIXEL_MAP_I_TO_B,
                           c.GL_PIXEL_MAP_I_TO_A)):
        table = np.asarray(ctx.state.pixel_maps[m], np.float32)
        out[..., k] = table[v & (len(table) - 1)]
    return np.clip(out, 0.0, 1.0)


def shifted(mode, indices):
    v = indices.astype(np.int64)
    if mode.index_shift > 0:
        v = v << mode.index_shift
    elif mode.index_shift < 0:
        v = v >> -mode.index_shift
    return v + mode.index_offset


def stencil(ctx, values):
    """Stencil indices (integers) shifted, offset and, with GL_MAP_STENCIL, mapped."""
    mode = ctx.state.pixel_mode
    v = shifted(mode, values)
    if mode.map_stencil:
        table = np.asarray(ctx.state.pixel_maps[c.GL_PIXEL_MAP_S_TO_S], np.int64)
        v = table[v & (len(table) - 1)]
    return v


__all__ = [n for n in globals() if n.startswith("gl")]
