"""Immediate mode: glBegin/glEnd, glVertex, glColor, glNormal, glTexCoord, glRect.

The hot path is deliberately plain.  The current colour, normal and texture coordinate are module
globals (swapped on make_current), and glVertex only extends the current context's pending vertex
list with 16 floats: position (4), colour (4), normal (3) with the fog coordinate (1), texture
coordinate (4) -- and 4 more for each further texture unit that the primitive's state uses (the
layout is fixed at glBegin, when the state cannot change: ``_tex`` then holds every unit's
coordinates, and glTexCoord and glMultiTexCoord keep it so).  glEnd records the
range; the renderer turns whole batches into vertex buffers at the next flush.  Outside glBegin/glEnd
the vertex calls extend a scratch list that is thrown away, which is what GL's "undefined" amounts to
in Mesa (nothing is drawn).
"""
from .. import constants as c
from .. import context as _context
from ..assembly import INDEPENDENT_SIZE, MIN_VERTICES
from ..errors import raise_pending, record
from ..state import MAX_TEXTURE_UNITS
from .common import real, texture_unit

BASE_FLOATS = 12          # position, colour, normal and fog coordinate
_DEFAULT_TEX = (0.0, 0.0, 0.0, 1.0)

_color = (1.0, 1.0, 1.0, 1.0)
_fog = 0.0
_normal = (0.0, 0.0, 1.0, _fog)  # the normal and the fog coordinate travel together
_tex = _DEFAULT_TEX              # unit 0's coordinates, then those of units 1.._units-1
_tex_rest = ()                   # the part of _tex after unit 0
_units = 1                       # texture coordinate sets in the vertex layout
_multi = [_DEFAULT_TEX] * MAX_TEXTURE_UNITS   # current coordinates of units 1.. (unit 0 lives in _tex)
_scratch = []
_ext = _scratch.extend


def save_current():
    """The current vertex values (colour, normal, unit 0's texture coordinate, fog coordinate,
    the other units' texture coordinates)."""
    return _color, _normal[:3], _tex[:4], _fog, tuple(_multi[1:])


def restore_current(values):
    global _color, _normal, _fog
    _color, normal, tex0, _fog, others = values
    _normal = tuple(normal) + (_fog,)
    _multi[1:] = list(others)
    set_layout(_units, tex0)


def set_layout(units, tex0=None):
    """Vertices carry ``units`` texture coordinate sets from now on (glBegin decides)."""
    global _units, _tex, _tex_rest
    tex0 = _tex[:4] if tex0 is None else tuple(tex0)
    _units = units
    _tex_rest = tuple(x for k in range(1, units) for x in _multi[k])
    _tex = tex0 + _tex_rest


def vertex_floats():
    return BASE_FLOATS + 4 * _units


def set_multi(unit, stqr):
    """glMultiTexCoord: the current coordinates of ``unit``."""
    global _tex
    if unit == 0:
        _tex = stqr + _tex_rest
    else:
        _multi[unit] = stqr
        if unit < _units:
            set_layout(_units)


def _bind_sink(extend):
    global _ext
    _ext = extend


# --- glBegin / glEnd ---------------------------------------------------------------------------

def glBegin(mode):
    ctx = _context.current()
    if ctx.in_begin:
        return record(ctx, c.GL_INVALID_OPERATION, "glBegin", "glBegin called again before glEnd")
    if mode not in MIN_VERTICES:
        return record(ctx, c.GL_INVALID_ENUM, "glBegin",
                      f"mode must be one of GL_POINTS..GL_POLYGON (0-9), got {mode!r}")
    owner = ctx.compiling or ctx.renderer   # a display list being compiled takes the geometry
    batch = ctx.begin_batch = owner.begin_batch(ctx.renderer.texture_units())
    set_layout(batch.units)
    ctx.in_begin = True
    ctx.begin_mode = mode
    ctx.begin_start = len(batch.data)
    _bind_sink(batch.data.extend)
    _bind_format(_NO_FORMAT if ctx.compiling else batch.fmt)


def glEnd():
    ctx = _context.current()
    if not ctx.in_begin:
        return record(ctx, c.GL_INVALID_OPERATION, "glEnd", "glEnd called without a matching glBegin")
    ctx.in_begin = False
    _bind_sink(_scratch.extend)
    _scratch.clear()
    _end_range(ctx)
    raise_pending(ctx, "glEnd")


def _end_range(ctx):
    batch = ctx.begin_batch
    start, mode = ctx.begin_start, ctx.begin_mode
    width = vertex_floats()
    count = (len(batch.data) - start) // width
    if count < MIN_VERTICES[mode]:
        ranges = batch.ranges   # keep vertices a range already holds (carried over by _grow)
        del batch.data[max(start, (ranges[-1][1] + ranges[-1][2]) * width if ranges else 0):]
        return
    first = start // width
    _add_range(batch, mode, first, count, width)


def _add_range(batch, mode, first, count, width):
    ranges = batch.ranges
    size = INDEPENDENT_SIZE.get(mode)
    if size and ranges and ranges[-1][0] == mode and ranges[-1][2] % size == 0 \
            and ranges[-1][1] + ranges[-1][2] == first and batch.barrier <= ranges[-1][1] * width:
        ranges[-1][2] += count  # consecutive independent primitives: one range, one draw in Mesa
    else:
        ranges.append([mode, first, count])


# --- Mesa's vertex format ---------------------------------------------------------------------
# Mesa's immediate mode keeps a vertex format: the attributes used since its last flush, each with
# the most components given.  When a call needs more (the first glTexCoord, glVertex3f after
# glVertex2f, glColor4f after glColor3f), Mesa draws the vertices it has and goes on in a new draw,
# carrying an unfinished primitive's vertices over.  That matters where a draw decides something
# for all its primitives: how Mesa splits quads (see Renderer._quads_clipped).  glcompat ends its
# range there too, for GL_QUADS and GL_QUAD_STRIP, and merges no ranges across the point.

FORMAT_ATTRIBUTES = ("position", "colour", "normal", "texcoord 0", "fog coordinate", "texcoord 1..")
_NO_FORMAT = [4] * len(FORMAT_ATTRIBUTES)   # while a display list is compiled: nothing to track
_fmt = [0] * len(FORMAT_ATTRIBUTES)          # the current batch's Batch.fmt, once a call binds it


def _bind_format(fmt):
    global _fmt
    _fmt = fmt


def _grow(attr, size):
    """Attribute ``attr`` needs ``size`` components, more than the vertex format has."""
    global _fmt
    ctx = _context._current
    if ctx is None:           # current values set before a context exists: nothing drawn yet
        return
    if ctx.compiling:
        _fmt = _NO_FORMAT
        return
    batch = ctx.renderer.batch
    _fmt = batch.fmt
    if _fmt[attr] >= size:
        return
    _fmt[attr] = size
    if not batch.data:
        return
    if not ctx.in_begin:
        batch.barrier = len(batch.data)
        return
    width = vertex_floats()
    start, mode = ctx.begin_start, ctx.begin_mode
    count = (len(batch.data) - start) // width
    done = 0
    if mode == c.GL_QUADS:
        done = count - count % 4
        keep = done              # no vertex carried over
    elif mode == c.GL_QUAD_STRIP and count >= 4:
        done = count - count % 2
        keep = done - 2          # the last edge starts the next draw's strip
    if done:
        _add_range(batch, mode, start // width, done, width)
        ctx.begin_start = start = start + keep * width
    batch.barrier = start


# --- glVertex ----------------------------------------------------------------------------------

def glVertex2f(x, y, *extra):
    if extra:  # the chapter's glVertex2f(x1, y1, z1)
        return _vertex2f_with_z(x, y, extra)
    if _fmt[0] < 2:
        _grow(0, 2)
    _ext((x, y, 0.0, 1.0)); _ext(_color); _ext(_normal); _ext(_tex)


def _vertex2f_with_z(x, y, extra):
    from .. import errata

    if not errata.enabled() or len(extra) != 1:
        raise TypeError(f"glVertex2f takes 2 coordinates, got {2 + len(extra)}: "
                        f"{errata.CALLS['glVertex2f'] if len(extra) == 1 else 'use glVertex3f or glVertex4f'}")
    errata.warn_once("glVertex2f(x1, y1, z1)", "glVertex3f(x1, y1, z1)")
    glVertex3f(x, y, extra[0])


def glVertex3f(x, y, z):
    if _fmt[0] < 3:
        _grow(0, 3)
    _ext((x, y, z, 1.0)); _ext(_color); _ext(_normal); _ext(_tex)


def glVertex4f(x, y, z, w):
    if _fmt[0] < 4:
        _grow(0, 4)
    _ext((x, y, z, w)); _ext(_color); _ext(_normal); _ext(_tex)


def glVertex2fv(v):
    if _fmt[0] < 2:
        _grow(0, 2)
    x, y = v
    _ext((x, y, 0.0, 1.0)); _ext(_color); _ext(_normal); _ext(_tex)


def glVertex3fv(v):
    if _fmt[0] < 3:
        _grow(0, 3)
    x, y, z = v
    _ext((x, y, z, 1.0)); _ext(_color); _ext(_normal); _ext(_tex)


def glVertex4fv(v):
    if _fmt[0] < 4:
        _grow(0, 4)
    x, y, z, w = v
    _ext((x, y, z, w)); _ext(_color); _ext(_normal); _ext(_tex)


# --- current values ----------------------------------------------------------------------------

def glColor3f(r, g, b):
    global _color
    if _fmt[1] < 3:
        _grow(1, 3)
    _color = (r, g, b, 1.0)


def glColor4f(r, g, b, a):
    global _color
    if _fmt[1] < 4:
        _grow(1, 4)
    _color = (r, g, b, a)


def glColor3fv(v):
    global _color
    if _fmt[1] < 3:
        _grow(1, 3)
    r, g, b = v
    _color = (r, g, b, 1.0)


def glColor4fv(v):
    global _color
    if _fmt[1] < 4:
        _grow(1, 4)
    r, g, b, a = v
    _color = (r, g, b, a)


def glNormal3f(x, y, z):
    global _normal
    if _fmt[2] < 3:
        _grow(2, 3)
    _normal = (x, y, z, _fog)


def glNormal3fv(v):
    global _normal
    if _fmt[2] < 3:
        _grow(2, 3)
    x, y, z = v
    _normal = (x, y, z, _fog)


def glTexCoord2f(s, t):
    global _tex
    if _fmt[3] < 2:
        _grow(3, 2)
    _tex = (s, t, 0.0, 1.0) + _tex_rest


def glTexCoord2fv(v):
    global _tex
    if _fmt[3] < 2:
        _grow(3, 2)
    s, t = v
    _tex = (s, t, 0.0, 1.0) + _tex_rest


# Conversions of integer components to floats (GL 2.1 spec, table 2.9).
def _unsigned(bits):
    scale = 1.0 / ((1 << bits) - 1)
    return lambda v: v * scale


def _signed(bits):
    scale = 1.0 / ((1 << bits) - 1)
    return lambda v: (2.0 * v + 1.0) * scale


COLOR_CONVERSIONS = {"b": _signed(8), "s": _signed(16), "i": _signed(32), "ub": _unsigned(8),
                     "us": _unsigned(16), "ui": _unsigned(32), "f": real, "d": real}
COORD_CONVERSIONS = {"s": real, "i": real, "f": real, "d": real}   # real: no numeric strings
NORMAL_CONVERSIONS = {"b": _signed(8), "s": _signed(16), "i": _signed(32), "f": real, "d": real}


def _set_color(rgba):
    global _color
    _color = rgba


def _set_normal(xyz):
    global _normal
    _normal = xyz + (_fog,)


def _set_fog(f):
    global _normal, _fog
    _fog = f[0]
    _normal = _normal[:3] + f


def _set_tex(stqr):
    global _tex
    _tex = stqr + _tex_rest


def _vertex(xyzw):
    _ext(xyzw); _ext(_color); _ext(_normal); _ext(_tex)


def _make(name, n, conv, pad, sink, vector, attr=None):
    """One entry point of a family: ``n`` components converted by ``conv`` and padded with ``pad``,
    of the vertex-format attribute ``attr`` (an index into FORMAT_ATTRIBUTES)."""
    defaults = pad[n:]
    if vector:
        def call(v):
            if len(v) != n:
                raise ValueError(f"{name} needs {n} values, got {len(v)}")
            if attr is not None and _fmt[attr] < n:
                _grow(attr, n)
            return sink(tuple(conv(x) for x in v) + defaults)
    else:
        def call(*args):
            if len(args) != n:
                raise TypeError(f"{name} takes {n} arguments, got {len(args)}")
            if attr is not None and _fmt[attr] < n:
                _grow(attr, n)
            return sink(tuple(conv(x) for x in args) + defaults)
    call.__name__ = call.__qualname__ = name
    return call


def _multi_tex(name, n, conv, vector):
    coord = _make(name, n, conv, _DEFAULT_TEX, lambda stqr: stqr, vector)

    def call(target, *args):
        unit = texture_unit(_context.current(), name, target, "target")
        if unit is None:
            return
        attr = 5 if unit else 3
        if _fmt[attr] < n:
            _grow(attr, n)
        set_multi(unit, coord(*args))
    call.__name__ = call.__qualname__ = name
    return call


def _families():
    made = {}
    for suffix, conv in COORD_CONVERSIONS.items():
        for n in (2, 3, 4):
            for vector in (False, True):
                made[f"glVertex{n}{suffix}{'v' if vector else ''}"] = _make(
                    f"glVertex{n}{suffix}", n, conv, (0.0, 0.0, 0.0, 1.0), _vertex, vector, 0)
        for n in (1, 2, 3, 4):
            for vector in (False, True):
                made[f"glTexCoord{n}{suffix}{'v' if vector else ''}"] = _make(
                    f"glTexCoord{n}{suffix}", n, conv, (0.0, 0.0, 0.0, 1.0), _set_tex, vector, 3)
        for n in (1, 2, 3, 4):
            for vector in (False, True):
                made[f"glMultiTexCoord{n}{suffix}{'v' if vector else ''}"] = _multi_tex(
                    f"glMultiTexCoord{n}{suffix}", n, conv, vector)
    for suffix, conv in COLOR_CONVERSIONS.items():
        for n in (3, 4):
            for vector in (False, True):
                made[f"glColor{n}{suffix}{'v' if vector else ''}"] = _make(
                    f"glColor{n}{suffix}", n, conv, (0.0, 0.0, 0.0, 1.0), _set_color, vector, 1)
    for suffix in ("f", "d"):
        for vector in (False, True):
            made[f"glFogCoord{suffix}{'v' if vector else ''}"] = _make(
                f"glFogCoord{suffix}", 1, float, (), _set_fog, vector, 4)
    for suffix, conv in NORMAL_CONVERSIONS.items():
        for vector in (False, True):
            made[f"glNormal3{suffix}{'v' if vector else ''}"] = _make(
                f"glNormal3{suffix}", 3, conv, (), _set_normal, vector, 2)
    return made


_generated = {k: v for k, v in _families().items() if k not in globals()}
globals().update(_generated)


# --- glRect ------------------------------------------------------------------------------------

def _rect(name, conv):
    def call(x1, y1, x2=None, y2=None):
        if x2 is None:  # the vector form: two corner points
            (x1, y1), (x2, y2) = x1, y1
        ctx = _context.current()
        if ctx.in_begin:
            return record(ctx, c.GL_INVALID_OPERATION, name, "glRect is not allowed between glBegin and glEnd")
        x1, y1, x2, y2 = conv(x1), conv(y1), conv(x2), conv(y2)
        glBegin(c.GL_QUADS)  # as Mesa does it
        glVertex2f(x1, y1); glVertex2f(x2, y1); glVertex2f(x2, y2); glVertex2f(x1, y2)
        glEnd()
    call.__name__ = call.__qualname__ = name
    return call


for _suffix in COORD_CONVERSIONS:
    globals()[f"glRect{_suffix}"] = _rect(f"glRect{_suffix}", real)
    globals()[f"glRect{_suffix}v"] = _rect(f"glRect{_suffix}v", real)

__all__ = [name for name in globals() if name.startswith("gl")]
