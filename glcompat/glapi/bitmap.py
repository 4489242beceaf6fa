"""The raster position and bitmaps (GL 2.1, 2.13 and 3.7): glRasterPos*, glWindowPos*, glBitmap.

glRasterPos transforms its point as Mesa's _mesa_RasterPos does, in float: eye = MV * v, clip =
P * eye, the view-volume and user clip-plane tests, the divide and the viewport; the raster colour
is the current colour, or with GL_LIGHTING on the lit colour (rasterlight).  glBitmap puts a
fragment at (floor(x_r + 0.0001 - x_orig) + i, floor(y_r + 0.0001 - y_orig) + j) for each set bit,
as Mesa rounds (its "matches SGI's OpenGL" epsilon), in the
raster colour at the raster depth, through the per-fragment operations (scissor, alpha, stencil and
depth tests, blending, logic op, masks): glcompat draws them as points at the pixel centres with
identity matrices and a viewport over the whole framebuffer.

Not emulated yet (NotImplementedError names it): bitmaps drawn with texturing or fog enabled (GL
textures and fogs bitmap fragments with the raster position's values).
"""
from contextlib import contextmanager

import numpy as np

from .. import constants as c
from .. import state as st
from ..matrix import MatrixStack
from .common import SHADER, changing, commit, negative_size
from .rasterlight import lit_color
from .selection import raster_hit
from .vertex import BASE_FLOATS, save_current

F32 = np.float32
_EPSILON = F32(0.0001)


# --- the raster position -------------------------------------------------------------------------------

def _transform(matrix, v):
    """Mesa's TRANSFORM_POINT in float: each row's four products summed left to right."""
    m = np.asarray(matrix, np.float64).astype(F32)
    return [F32(F32(F32(m[i, 0] * v[0]) + F32(m[i, 1] * v[1])) + F32(m[i, 2] * v[2])) + F32(m[i, 3] * v[3])
            for i in range(4)]


def _inside(ctx, eye, clip):
    if any(clip[i] > clip[3] or clip[i] < -clip[3] for i in range(3)):
        return False
    planes = ctx.state.transform.clip_planes
    return all(np.dot(np.asarray(planes[i], np.float64), np.asarray(eye, np.float64)) >= 0
               for i, cap in enumerate(st.CLIP_CAPS) if ctx.state.enable.caps[cap])


def _set_raster(ctx, position, valid, distance=0.0, color=None, texcoords=None):
    cur = ctx.state.current
    cur.raster_valid = valid
    if valid:
        raster_hit(ctx, float(position[2]))
        cur.raster_position = tuple(float(v) for v in position)
        cur.raster_color = tuple(float(v) for v in (save_current()[0] if color is None else color))
        cur.raster_distance = float(distance)
        cur.raster_texcoords = _current_texcoords() if texcoords is None else texcoords


def _current_texcoords():
    _, _, tex0, _, others = save_current()
    return tuple(tuple(float(v) for v in t) for t in ([tex0] + list(others))[:st.MAX_TEXTURE_UNITS])


def _raster_texcoords(ctx, v, eye):
    """Each unit's raster texture coordinates: the current ones, generated where texgen is on,
    through the unit's texture matrix (float32, as Mesa's).  Mesa's _mesa_RasterPos generates
    sphere, reflection and normal maps from the current normal as given (object space, not
    normalized) and the eye position: so here."""
    from .rasterlight import generated_texcoords

    normal = np.asarray(save_current()[1], np.float64)
    obj, eye = np.asarray([v], np.float64), np.asarray([eye], np.float64)
    out = []
    for unit, tex in enumerate(_current_texcoords()):
        tex = generated_texcoords(ctx, unit, obj, eye, normal[None, :], [tex])[0]
        out.append(tuple(float(x) for x in _transform(ctx.texture_stacks[unit].top, [F32(x) for x in tex])))
    return tuple(out)


def _lit(ctx, vertex):
    """The raster colour with GL_LIGHTING on, as Mesa's _mesa_RasterPos lights it: the current normal
    in eye space (the modelview's inverse transpose, not normalized whatever GL_NORMALIZE says) and,
    for the vertex, the object coordinates glRasterPos was given (Mesa's shade_rastpos takes them;
    they are the eye coordinates under the usual identity or rigid modelview of a label)."""
    from .lighting import sync_color_material

    sync_color_material(ctx)
    normal = np.linalg.inv(ctx.stacks[c.GL_MODELVIEW].top[:3, :3]).T @ np.asarray(save_current()[1], np.float64)
    return lit_color(ctx, np.asarray(vertex, np.float64), normal)


def _raster_pos(x, y, z, w):
    ctx = changing("glRasterPos", None)
    if not ctx:
        return
    v = [F32(x), F32(y), F32(z), F32(w)]
    eye = _transform(ctx.stacks[c.GL_MODELVIEW].top, v)
    clip = _transform(ctx.stacks[c.GL_PROJECTION].top, eye)
    if not _inside(ctx, eye, clip):
        return _set_raster(ctx, None, False)
    d = F32(1) if clip[3] == 0 else F32(1) / clip[3]
    (vx, vy, vw, vh), (near, far) = ctx.state.viewport.viewport, ctx.state.viewport.depth_range
    scale = (F32(vw / 2.0), F32(vh / 2.0), F32(0.5 * (far - near)))
    translate = (F32(vw / 2.0 + vx), F32(vh / 2.0 + vy), F32(0.5 * (far + near)))
    window = [F32(F32(clip[i] * d) * scale[i]) + translate[i] for i in range(3)] + [clip[3]]
    if ctx.state.fog.coord_src == c.GL_FOG_COORD:   # Mesa: the current fog coordinate, else the eye distance
        distance = save_current()[3]
    else:
        distance = np.sqrt(F32(F32(eye[0] * eye[0]) + F32(eye[1] * eye[1])) + F32(eye[2] * eye[2]))
    _set_raster(ctx, window, True, distance, _lit(ctx, v) if ctx.state.enable.caps[c.GL_LIGHTING] else None,
                _raster_texcoords(ctx, v, eye))


def _window_pos(x, y, z):
    ctx = changing("glWindowPos", None)
    if ctx:
        near, far = ctx.state.viewport.depth_range
        depth = F32(min(max(float(z), 0.0), 1.0)) * F32(far - near) + F32(near)
        distance = save_current()[3] if ctx.state.fog.coord_src == c.GL_FOG_COORD else 0.0
        _set_raster(ctx, (F32(x), F32(y), depth, F32(1)), True, distance)


def _variants(prefix, fn, sizes, defaults):
    """glRasterPos2s ... glRasterPos4dv (or glWindowPos2s ... 3dv): every size and type, vector forms."""
    made = {}
    for n in sizes:
        for t in "sifd":
            def call(*args, n=n, name=f"{prefix}{n}{t}"):
                if len(args) != n:
                    raise TypeError(f"{name} takes {n} coordinates, got {len(args)}")
                fn(*(tuple(args) + defaults[n:]))

            def vector(v, n=n, name=f"{prefix}{n}{t}v"):
                values = tuple(np.asarray(v, np.float64).ravel())
                if len(values) < n:
                    raise ValueError(f"{name}: expected {n} values, got {len(values)}")
                fn(*(values[:n] + defaults[n:]))
            for f, name in ((call, f"{prefix}{n}{t}"), (vector, f"{prefix}{n}{t}v")):
                f.__name__ = f.__qualname__ = name
                made[name] = f
    return made


globals().update(_variants("glRasterPos", _raster_pos, (2, 3, 4), (0.0, 0.0, 0.0, 1.0)))
globals().update(_variants("glWindowPos", _window_pos, (2, 3), (0.0, 0.0, 0.0)))


# --- bitmaps -------------------------------------------------------------------------------------------

def _bits(ctx, width, height, bitmap):
    """The bitmap's bits, (height, width) booleans bottom row first, unpacked as GL 3.7 says: rows of
    GL_UNPACK_ROW_LENGTH (else width) bits in whole bytes padded to the alignment, GL_UNPACK_SKIP_ROWS
    and _SKIP_PIXELS skipped, the most significant bit first unless GL_UNPACK_LSB_FIRST."""
    u = ctx.unpack
    row_bytes = -(-(u.row_length or width) // 8)
    row_bytes = u.alignment * -(-row_bytes // u.alignment)
    used = -(-(u.skip_pixels + width) // 8)
    raw = np.frombuffer(bytes(bitmap), np.uint8) if isinstance(bitmap, (bytes, bytearray, memoryview)) else \
        np.asarray(bitmap).astype(np.uint8, copy=False).ravel()
    need = (u.skip_rows + height - 1) * row_bytes + used
    if len(raw) < need:
        raise ValueError(f"glBitmap: a {width}x{height} bitmap needs {need} bytes with this unpack state, "
                         f"got {len(raw)}")
    starts = (u.skip_rows + np.arange(height)) * row_bytes
    rows = raw[starts[:, None] + np.arange(used)]
    bits = np.unpackbits(rows, axis=1, bitorder="little" if u.lsb_first else "big")
    return bits[:, u.skip_pixels:u.skip_pixels + width].astype(bool)


@contextmanager
def _window_space(ctx):
    """Identity matrices (the texture matrices too), a viewport over the framebuffer with depth range
    [0, 1], no lighting, texgen, clip planes or point offset, points of size 1, the fog coordinate
    taken from the vertices: the points land on the pixel centres with the raster depth, texture
    coordinates and distance; the rest of the state (texturing, fog, the per-fragment operations)
    is the program's."""
    commit(ctx, SHADER)
    s = ctx.state
    saved = (dict(ctx.stacks), list(ctx.texture_stacks), s.viewport, s.point, dict(s.enable.caps),
             [dict(u) for u in s.texture_enables.units], s.fog.coord_src)
    ctx.stacks[c.GL_MODELVIEW], ctx.stacks[c.GL_PROJECTION] = MatrixStack(1), MatrixStack(1)
    ctx.texture_stacks[:] = [MatrixStack(1) for _ in ctx.texture_stacks]
    ctx.stacks[c.GL_TEXTURE] = ctx.texture_stacks[s.texture.active]
    s.viewport = st.ViewportState((0, 0, ctx.width, ctx.height), (0.0, 1.0))
    s.point = st.PointState()
    s.enable.caps.update({cap: False for cap in (c.GL_LIGHTING, c.GL_POLYGON_OFFSET_POINT) + st.CLIP_CAPS})
    for unit in s.texture_enables.units:
        unit.update({cap: False for cap in st.TEXGEN_CAPS})
    s.fog.coord_src = c.GL_FOG_COORD
    try:
        yield
    finally:
        ctx.renderer.flush()
        stacks, textures, s.viewport, s.point, caps, enables, s.fog.coord_src = saved
        ctx.stacks.update(stacks)
        ctx.texture_stacks[:] = textures
        s.enable.caps.update(caps)
        for unit, old in zip(s.texture_enables.units, enables):
            unit.update(old)
        ctx.renderer.dirty(SHADER)


def window_fragments(ctx, xs, ys, colors, name, depths=None):
    """Fragments at window pixels (xs, ys) in ``colors`` (one per fragment, or one for all) at the
    raster depth (or at window depths ``depths``), through the per-fragment operations: points at
    the pixel centres."""
    if not len(xs):
        return
    cur = ctx.state.current
    units = ctx.renderer.texture_units()
    vertices = np.zeros((len(xs), BASE_FLOATS + 4 * units), F32)
    vertices[:, 0] = (np.asarray(xs) + 0.5) * 2.0 / ctx.width - 1.0
    vertices[:, 1] = (np.asarray(ys) + 0.5) * 2.0 / ctx.height - 1.0
    vertices[:, 2] = 2.0 * (cur.raster_position[2] if depths is None else np.asarray(depths, np.float64)) - 1.0
    vertices[:, 3] = 1.0
    vertices[:, 4:8] = colors
    vertices[:, 10] = 1.0                              # the normal (0, 0, 1), unused
    vertices[:, 11] = cur.raster_distance              # the fog coordinate: the raster distance
    for unit in range(units):
        vertices[:, BASE_FLOATS + 4 * unit:BASE_FLOATS + 4 * unit + 4] = cur.raster_texcoords[unit]
    with _window_space(ctx):
        ctx.renderer.draw(vertices, [[c.GL_POINTS, 0, len(vertices)]])


def _draw_bits(ctx, bits, x0, y0):
    rows, cols = np.nonzero(bits)
    window_fragments(ctx, x0 + cols, y0 + rows, ctx.state.current.raster_color, "glBitmap")


def glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap):
    ctx = changing("glBitmap", None)
    if not ctx:
        return
    width, height = int(width), int(height)
    if negative_size(ctx, "glBitmap", width, height):
        return
    cur = ctx.state.current
    if not cur.raster_valid:
        return
    x, y = F32(cur.raster_position[0]), F32(cur.raster_position[1])
    if width and height:
        x0 = int(np.floor(F32(x + _EPSILON) - F32(xorig)))
        y0 = int(np.floor(F32(y + _EPSILON) - F32(yorig)))
        _draw_bits(ctx, _bits(ctx, width, height, bitmap), x0, y0)
    cur.raster_position = (float(F32(x + F32(xmove))), float(F32(y + F32(ymove)))) + tuple(cur.raster_position[2:])


__all__ = [n for n in globals() if n.startswith("gl")]
