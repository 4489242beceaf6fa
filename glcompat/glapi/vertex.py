"""Immediate mode: glBegin/glEnd, glVertex, glColor, glNormal, glTexCoord, glRect.

The hot path is deliberately plain.  Each context owns an ``Immediate``: its current colour, normal,
fog and texture coordinates, and where its vertices go.  glVertex only extends that list with 16
floats: position (4), colour (4), normal (3) with the fog coordinate (1), texture coordinate (4) --
and 4 more for each further texture unit that the primitive's state uses (the layout is fixed at
glBegin, when the state cannot change: ``tex`` then holds every unit's coordinates, and glTexCoord
and glMultiTexCoord keep it so).  glEnd records the range; the renderer turns whole batches into
vertex buffers at the next flush.  Outside glBegin/glEnd the vertex calls extend a scratch list that
is thrown away, which is what GL's "undefined" amounts to in Mesa (nothing is drawn).

Which Immediate a call uses: the calling thread's current context's (GL's rule: a context is current
per thread).  While only one thread has ever made a context current, that is the module's ``_im``,
swapped by make_current; once a second thread makes a context current or makes any other GL call,
every call looks in a thread-local instead (``_threaded``), which costs a few tens of nanoseconds a
call.  (So a thread whose very first GL calls are glColor/glVertex with no context of its own
made current would reach the first thread's context: any other call first says there is none.)
"""
import threading

import numpy as np

from .. import constants as c
from .. import context as _context
from ..assembly import INDEPENDENT_SIZE, MIN_VERTICES
from ..errors import ContextError, NoContext, raise_pending, record
from ..state import MAX_TEXTURE_UNITS
from .common import real, texture_unit

BASE_FLOATS = 12          # position, colour, normal and fog coordinate
# Texture-coordinate columns a vertex can carry: the units', then generic attributes 1..15 of GLSL
# programs (see glapi.programs.generic_column).
MAX_COLUMNS = MAX_TEXTURE_UNITS + 15
_DEFAULT_TEX = (0.0, 0.0, 0.0, 1.0)
FORMAT_ATTRIBUTES = ("position", "colour", "normal", "texcoord 0", "fog coordinate", "texcoord 1..")
# While a display list is compiled, outside glBegin/glEnd: every vertex call reaches _grow (Mesa's
# compile records it, which ends its vertex list: DisplayList.vertex_format).
_LIST_OUTSIDE = (0,) * len(FORMAT_ATTRIBUTES)


class Immediate:
    """One context's current vertex values and the sink its vertices go to."""
    __slots__ = ("color", "fog", "normal", "tex", "tex_rest", "units", "multi", "ext", "fmt", "scratch", "ctx")

    def __init__(self, ctx=None):
        self.ctx = ctx
        self.color = (1.0, 1.0, 1.0, 1.0)
        self.fog = 0.0
        self.normal = (0.0, 0.0, 1.0, 0.0)   # the normal and the fog coordinate travel together
        self.tex = _DEFAULT_TEX              # unit 0's coordinates, then those of units 1..units-1
        self.tex_rest = ()                   # the part of tex after unit 0
        self.units = 1                       # texture coordinate sets in the vertex layout
        self.multi = [_DEFAULT_TEX] * MAX_COLUMNS  # current values of columns 1.. (unit 0's are in tex)
        self.scratch = []
        self.ext = self.scratch.extend
        # Mesa's vertex format (see _grow): the current batch's Batch.fmt once a call binds it; a
        # fresh list of zeros makes the first call of each attribute bind it.
        self.fmt = [0] * len(FORMAT_ATTRIBUTES)

    def values(self):
        """(colour, normal, unit 0's texture coordinate, fog coordinate, the other units' texture
        coordinates)."""
        return self.color, self.normal[:3], self.tex[:4], self.fog, tuple(self.multi[1:])

    def set_values(self, values):
        color, normal, tex0, self.fog, others = values
        self.color = color
        self.normal = tuple(normal) + (self.fog,)
        self.multi[1:] = list(others)
        self.set_layout(self.units, tex0)

    def set_layout(self, units, tex0=None):
        """Vertices carry ``units`` texture coordinate sets from now on (glBegin decides)."""
        if tex0 is None and units == 1 and self.units == 1:
            return   # (tex is unit 0's four floats already)
        tex0 = self.tex[:4] if tex0 is None else tuple(tex0)
        self.units = units
        self.tex_rest = tuple(x for k in range(1, units) for x in self.multi[k])
        self.tex = tex0 + self.tex_rest

    def set_multi(self, unit, stqr):
        """glMultiTexCoord: the current coordinates of ``unit``."""
        if unit == 0:
            self.tex = stqr + self.tex_rest
        else:
            self.multi[unit] = stqr
            if unit < self.units:   # its four floats in the layout replaced (tex holds every unit's)
                tex = self.tex
                self.tex = tex = tex[:4 * unit] + tuple(stqr) + tex[4 * unit + 4:]
                self.tex_rest = tex[4:]


class _ThreadCurrent(threading.local):
    im = None   # per thread: the Immediate its vertex calls use (the class default is set below)


_NONE = Immediate()              # no context current: every attribute's format is 0, so _grow runs
_NONE.fmt = (0,) * len(FORMAT_ATTRIBUTES)
_im = _NONE
_threaded = False
_tls = _ThreadCurrent()
_ThreadCurrent.im = _NONE
_first_thread = None


def note_thread():
    """A GL call from the calling thread: from the second thread on, calls look in the thread-local."""
    global _threaded, _first_thread
    me = threading.get_ident()
    if _first_thread is None:
        _first_thread = me
    elif me != _first_thread:
        _threaded = True


def bind(im):
    """make_current: the calling thread's vertex calls use ``im`` (None: no context)."""
    global _im
    note_thread()
    im = _NONE if im is None else im
    _tls.im = im
    if threading.get_ident() == _first_thread:   # the fast path is the first thread's alone
        _im = im


def _cur():
    return _tls.im if _threaded else _im


def save_current():
    """The calling thread's current vertex values (see Immediate.values)."""
    return _cur().values()


def restore_current(values):
    _cur().set_values(values)


def set_multi(unit, stqr):
    _cur().set_multi(unit, stqr)


# --- glBegin / glEnd ---------------------------------------------------------------------------

def glBegin(mode):
    ctx = _context.current()
    if ctx.in_begin:
        return record(ctx, c.GL_INVALID_OPERATION, "glBegin", "glBegin called again before glEnd")
    if ctx.in_pass:
        raise ContextError("glBegin: glcompat's GL calls are not allowed inside a custom pass")
    if mode not in MIN_VERTICES:
        return record(ctx, c.GL_INVALID_ENUM, "glBegin",
                      f"mode must be one of GL_POINTS..GL_POLYGON (0-9), got {mode!r}")
    owner = ctx.compiling or ctx.renderer   # a display list being compiled takes the geometry
    batch = ctx.begin_batch = owner.begin_batch(ctx.renderer.texture_units())
    im = ctx.immediate
    im.set_layout(batch.units)
    ctx.in_begin = True
    ctx.begin_mode = mode
    ctx.begin_start = len(batch.data)
    im.ext = batch.data.extend
    im.fmt = ctx.compiling.begin_format(ctx) if ctx.compiling else batch.fmt


def glEnd():
    ctx = _context.current()
    if not ctx.in_begin:
        return record(ctx, c.GL_INVALID_OPERATION, "glEnd", "glEnd called without a matching glBegin")
    ctx.in_begin = False
    im = ctx.immediate
    im.ext = im.scratch.extend
    im.scratch.clear()
    if ctx.compiling is not None and ctx.compiling.evaluated:
        ctx.compiling.end_evaluated(ctx, ctx.begin_mode)
    else:
        _end_range(ctx)
    if ctx.compiling is not None:
        im.fmt = _LIST_OUTSIDE
    raise_pending(ctx, "glEnd")


def _end_range(ctx):
    batch = ctx.begin_batch
    start, mode = ctx.begin_start, ctx.begin_mode
    width = BASE_FLOATS + 4 * ctx.immediate.units
    count = (len(batch.data) - start) // width
    if count < MIN_VERTICES[mode]:
        ranges = batch.ranges   # keep vertices a range already holds (carried over by _grow)
        del batch.data[max(start, (ranges[-1][1] + ranges[-1][2]) * width if ranges else 0):]
        if count and ctx.compiling is not None:   # (Mesa keeps it, padded, between its neighbours:
            ctx.compiling.cut_at(len(batch.data))   # they are not merged across it here)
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

def _grow(im, attr, size):
    """Attribute ``attr`` needs ``size`` components, more than the vertex format ``im.fmt`` has."""
    if im is _NONE:
        raise NoContext(_context.no_context_message())
    ctx = im.ctx
    if ctx.compiling:   # the list's own vertex format (and Mesa's list keeps a colour set outside
        im.fmt = ctx.compiling.vertex_format(ctx, attr, size)   # glBegin/glEnd as a current value)
        return
    batch = ctx.renderer.batch
    fmt = im.fmt = batch.fmt
    if fmt[attr] >= size:
        return
    if not ctx.in_begin and len(batch.data) == batch.drawn_at:
        return   # with no vertices pending (since a carried change, where Mesa drew), it only sets the current value
    if attr == 1 and not fmt[1] and batch.ranges:
        # the colour joins the format: Mesa draws what is pending with the constant colour it had
        # (the current primitive's vertices go on), which one draw of both could not reproduce; its
        # format keeps the colour, so what follows has colours of its own until its next draw
        if ctx.in_begin:
            if ctx.begin_start > batch.drawn_at:   # primitives since Mesa last drew (a carried change)
                ctx.renderer.flush_before_primitive()
        else:
            kept = list(fmt)
            ctx.renderer.flush()
            fmt[:] = kept
    fmt[attr] = size
    if not batch.data:
        return
    if not ctx.in_begin:
        batch.barrier = len(batch.data)
        return
    width = BASE_FLOATS + 4 * im.units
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


def primitives(mode, positions, normals=None, texcoords=None, normals_from=0):
    """Primitives of ``mode``, one per row of ``positions`` (count, n, 3): for each, glBegin(mode),
    then per vertex k glNormal3f(normals[.., k]) (for k >= ``normals_from``), glTexCoord2f and
    glVertex3f, then glEnd -- the vertices those calls make, in bulk (GLU's quadrics are drawn so).
    Each primitive's first vertices (through its first normal) go through the calls themselves, for
    Mesa's vertex-format bookkeeping (_grow); the rest are rows made once for all of them."""
    count, n = positions.shape[:2]
    head = min(n, (normals_from if normals is not None else 0) + 1)
    rows = None
    for j in range(count):
        glBegin(mode)
        for k in range(head):
            if normals is not None and k >= normals_from:
                glNormal3f(*(float(x) for x in normals[j, k]))
            if texcoords is not None:
                glTexCoord2f(*(float(x) for x in texcoords[j, k]))
            glVertex3f(*(float(x) for x in positions[j, k]))
        if n > head:
            im = _cur()
            if rows is None:   # what the calls leave unset is the same for every primitive
                rows = _rows(im, positions[:, head:], None if normals is None else normals[:, head:],
                             None if texcoords is None else texcoords[:, head:])
            im.ext(rows[j].ravel().tolist())
            if normals is not None:   # the current values are the last vertex's, as after the calls
                im.normal = tuple(float(x) for x in rows[j, -1, 8:11]) + (im.fog,)
            if texcoords is not None:
                im.tex = tuple(float(x) for x in rows[j, -1, 12:16]) + im.tex_rest
        glEnd()


def _rows(im, positions, normals, texcoords):
    rows = np.empty(positions.shape[:2] + (BASE_FLOATS + 4 * im.units,), np.float64)
    rows[..., 0:3] = positions
    rows[..., 3] = 1.0
    rows[..., 4:8] = im.color
    rows[..., 8:12] = im.normal
    if normals is not None:
        rows[..., 8:11] = normals
    rows[..., 12:] = im.tex
    if texcoords is not None:
        rows[..., 12:14] = texcoords
        rows[..., 14:16] = (0.0, 1.0)
    return rows


def _not_numbers(name, args):
    """The TypeError of a vertex call given something other than numbers (as PyOpenGL raises an
    ArgumentError): raised before anything is stored, so the state and the batch stay as they were."""
    for i, a in enumerate(args):
        try:
            float(a + 0.0)
        except (TypeError, ValueError):
            return TypeError(f"{name}: argument {i + 1} must be a number, got {a!r} ({type(a).__name__})")
    return TypeError(f"{name}: arguments must be numbers, got {args!r}")


# --- the hot entry points ----------------------------------------------------------------------
# Written out rather than generated: each is a few bytecodes.  The current-value calls take
# numbers only, ``float(x + 0.0)``: the addition refuses None, strings and sequences, float() arrays
# of more than one value, so a bad value never becomes current and poisons later frames.  glVertex
# checks with the addition alone (a tenth of its cost saved): an array there fails at the next flush.

def glVertex2f(x, y, *extra):
    if extra:  # the chapter's glVertex2f(x1, y1, z1)
        return _vertex2f_with_z(x, y, extra)
    im = _tls.im if _threaded else _im
    if im.fmt[0] < 2:
        _grow(im, 0, 2)
    try:
        v = (x + 0.0, y + 0.0, 0.0, 1.0)
    except TypeError:
        raise _not_numbers("glVertex2f", (x, y)) from None
    ext = im.ext
    ext(v); ext(im.color); ext(im.normal); ext(im.tex)


def _vertex2f_with_z(x, y, extra):
    from .. import errata

    if not errata.enabled() or len(extra) != 1:
        raise TypeError(f"glVertex2f takes 2 coordinates, got {2 + len(extra)}: "
                        f"{errata.CALLS['glVertex2f'] if len(extra) == 1 else 'use glVertex3f or glVertex4f'}")
    errata.warn_once("glVertex2f(x1, y1, z1)", "glVertex3f(x1, y1, z1)")
    glVertex3f(x, y, extra[0])


def glVertex3f(x, y, z):
    im = _tls.im if _threaded else _im
    if im.fmt[0] < 3:
        _grow(im, 0, 3)
    try:
        v = (x + 0.0, y + 0.0, z + 0.0, 1.0)
    except TypeError:
        raise _not_numbers("glVertex3f", (x, y, z)) from None
    ext = im.ext
    ext(v); ext(im.color); ext(im.normal); ext(im.tex)


def glVertex4f(x, y, z, w):
    im = _tls.im if _threaded else _im
    if im.fmt[0] < 4:
        _grow(im, 0, 4)
    try:
        v = (x + 0.0, y + 0.0, z + 0.0, w + 0.0)
    except TypeError:
        raise _not_numbers("glVertex4f", (x, y, z, w)) from None
    ext = im.ext
    ext(v); ext(im.color); ext(im.normal); ext(im.tex)


def _wrong_count(name, count, v):
    return ValueError(f"{name} needs a sequence of {count} numbers, got {v!r}")


def glVertex2fv(v):
    try:
        x, y = v
    except (TypeError, ValueError):
        raise _wrong_count("glVertex2fv", 2, v) from None
    glVertex2f(x, y)


def glVertex3fv(v):
    try:
        x, y, z = v
    except (TypeError, ValueError):
        raise _wrong_count("glVertex3fv", 3, v) from None
    glVertex3f(x, y, z)


def glVertex4fv(v):
    try:
        x, y, z, w = v
    except (TypeError, ValueError):
        raise _wrong_count("glVertex4fv", 4, v) from None
    glVertex4f(x, y, z, w)


# --- current values ----------------------------------------------------------------------------

def glColor3f(r, g, b):
    im = _tls.im if _threaded else _im
    if im.fmt[1] < 3:
        _grow(im, 1, 3)
    try:
        im.color = (float(r + 0.0), float(g + 0.0), float(b + 0.0), 1.0)
    except TypeError:
        raise _not_numbers("glColor3f", (r, g, b)) from None


def glColor4f(r, g, b, a):
    im = _tls.im if _threaded else _im
    if im.fmt[1] < 4:
        _grow(im, 1, 4)
    try:
        im.color = (float(r + 0.0), float(g + 0.0), float(b + 0.0), float(a + 0.0))
    except TypeError:
        raise _not_numbers("glColor4f", (r, g, b, a)) from None


def glColor3fv(v):
    try:
        r, g, b = v
    except (TypeError, ValueError):
        raise _wrong_count("glColor3fv", 3, v) from None
    glColor3f(r, g, b)


def glColor4fv(v):
    try:
        r, g, b, a = v
    except (TypeError, ValueError):
        raise _wrong_count("glColor4fv", 4, v) from None
    glColor4f(r, g, b, a)


def glNormal3f(x, y, z):
    im = _tls.im if _threaded else _im
    if im.fmt[2] < 3:
        _grow(im, 2, 3)
    try:
        im.normal = (float(x + 0.0), float(y + 0.0), float(z + 0.0), im.fog)
    except TypeError:
        raise _not_numbers("glNormal3f", (x, y, z)) from None


def glNormal3fv(v):
    try:
        x, y, z = v
    except (TypeError, ValueError):
        raise _wrong_count("glNormal3fv", 3, v) from None
    glNormal3f(x, y, z)


def glTexCoord2f(s, t):
    im = _tls.im if _threaded else _im
    if im.fmt[3] < 2:
        _grow(im, 3, 2)
    try:
        im.tex = (float(s + 0.0), float(t + 0.0), 0.0, 1.0) + im.tex_rest
    except TypeError:
        raise _not_numbers("glTexCoord2f", (s, t)) from None


def glTexCoord2fv(v):
    try:
        s, t = v
    except (TypeError, ValueError):
        raise _wrong_count("glTexCoord2fv", 2, v) from None
    glTexCoord2f(s, t)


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


def _set_color(im, rgba):
    im.color = rgba


def _set_normal(im, xyz):
    im.normal = xyz + (im.fog,)


def _set_fog(im, f):
    im.fog = f[0]
    im.normal = im.normal[:3] + f


def _set_tex(im, stqr):
    im.tex = stqr + im.tex_rest


def _vertex(im, xyzw):
    ext = im.ext
    ext(xyzw); ext(im.color); ext(im.normal); ext(im.tex)


def _converted(name, n, conv, values, defaults):
    if len(values) != n:
        raise TypeError(f"{name} takes {n} values, got {len(values)}")
    try:
        return tuple(conv(x) for x in values) + defaults
    except (TypeError, ValueError):
        raise _not_numbers(name, tuple(values)) from None


def _make(name, n, conv, pad, sink, vector, attr=None):
    """One entry point of a family: ``n`` components converted by ``conv`` and padded with ``pad``,
    of the vertex-format attribute ``attr`` (an index into FORMAT_ATTRIBUTES)."""
    defaults = pad[n:]
    if vector:
        def call(v):
            values = _converted(name, n, conv, v, defaults)   # before anything changes
            im = _cur()
            if attr is not None and im.fmt[attr] < n:
                _grow(im, attr, n)
            return sink(im, values)
    else:
        def call(*args):
            values = _converted(name, n, conv, args, defaults)
            im = _cur()
            if attr is not None and im.fmt[attr] < n:
                _grow(im, attr, n)
            return sink(im, values)
    call.__name__ = call.__qualname__ = name
    return call


def _multi_tex(name, n, conv, vector):
    coord = _make(name, n, conv, _DEFAULT_TEX, lambda im, stqr: stqr, vector)

    def call(target, *args):
        unit = texture_unit(_context.current(), name, target, "target")
        if unit is None:
            return
        stqr = coord(*args)
        im = _cur()
        attr = 5 if unit else 3
        if im.fmt[attr] < n:
            _grow(im, attr, n)
        im.set_multi(unit, stqr)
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
                f"glFogCoord{suffix}", 1, real, (), _set_fog, vector, 4)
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
