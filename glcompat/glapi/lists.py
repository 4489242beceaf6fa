"""Display lists (GL 1.5, 5.4): glNewList ... glCallLists.

While a list is compiled, every GL call that GL puts into lists is recorded with its arguments (see
``compilable`` in ``glcompat.gl``); geometry from glBegin/glEnd and from vertex-array draws is kept
as vertices and ranges, uploaded to GPU buffers once and drawn again without Python per vertex.
Current values a primitive did not set inside the list (its colour, normal, texture or fog
coordinate) are the ones current when the list is called, as GL says: the list marks them NaN and
fills them in at the call.
"""
import builtins
import ctypes
import math

import numpy as np

from .. import constants as c
from .. import context as _context
from ..errors import record
from ..batch import Batch, Geometry, as_vertices
from ..listmerge import called_ranges
from . import vertex
from .common import NOTHING, changing, enum_name

MAX_LIST_NESTING = 64
_NAN = float("nan")
_MARKERS = ((_NAN,) * 4, (_NAN,) * 3, (_NAN,) * 4, _NAN, ((_NAN,) * 4,) * (vertex.MAX_COLUMNS - 1))


class DisplayList:
    def __init__(self, merges=True):
        self.ops = []
        # a list of the user's: glCallList draws its primitives as Mesa's compile merged them
        # (glcompat.listmerge); GLU's recorded quadrics replay what immediate mode drew
        self.merges = merges
        # Mesa's vertex lists (see vertex_format): the list's vertex format, the vertices of the
        # pending batch where one starts, whether a vertex call outside glBegin/glEnd came since the
        # last primitive, and whether an attribute first came inside a begun primitive -- Mesa then
        # merges nothing in the whole list
        self.fmt = [0] * len(vertex.FORMAT_ATTRIBUTES)
        self.cuts, self.cut_pending, self.loopback = set(), False, False
        self.merged = []   # (index in ops, the batch's cuts) of the geometry merged at glEndList
        self.batch = Batch()
        self.colour_per_vertex = False   # a primitive of the pending batch set its colour
        self.evaluated = None   # glEvalCoord/glEvalPoint in the open primitive: [(vertices before it, args)]
        self.attrib_current = []   # per glPushAttrib compiled: the current values it keeps, or None

    # compiling
    def begin_batch(self, units):
        if self.batch.units != units:
            self.close_batch()
            self.batch.units = units
        return self.batch

    def close_batch(self):
        """Keep the pending primitives as geometry.  A non-number among them raises TypeError and
        drops them, as a flush does in immediate mode."""
        b = self.batch
        try:
            if b.ranges:
                self.add_geometry(as_vertices(b.data, vertex.BASE_FLOATS + 4 * b.units), [list(r) for r in b.ranges],
                                  not self.colour_per_vertex, self.cuts)
        finally:
            b.clear()
            self.colour_per_vertex = False
            self.cuts, self.cut_pending = set(), False

    def add_geometry(self, vertices, ranges, constant_color, cuts=()):
        if self.merges and len(ranges) > 1:
            self.merged.append((len(self.ops), frozenset(cuts)))
        self.ops.append(("geometry", ListGeometry(vertices, ranges, constant_color)))

    def finish_merges(self):
        """At glEndList: the geometry glCallList draws as Mesa merged it (none where an attribute
        came first inside a begun primitive), the ranges as given kept for the compile's own
        execution (GL_COMPILE_AND_EXECUTE, immediate mode in Mesa)."""
        merged, self.merged = self.merged, []
        if self.loopback:
            return
        for index, cuts in merged:
            geometry = self.ops[index][1]
            called = called_ranges(geometry.ranges, cuts)
            if called is not geometry.ranges:
                self.ops[index] = ("geometry", ListGeometry(geometry.vertices, called, geometry.constant_color,
                                                            geometry.ranges))   # (nothing drawn yet: no buffers)

    # Mesa's compile keeps a vertex list of the primitives between two list commands, with a vertex
    # format: the attributes given, each with the most components.  Where the format grows after
    # vertices of the list (a colour first given, glVertex3f after glVertex2f) a new vertex list
    # starts -- and where that happens inside a primitive that has vertices already, Mesa replays the
    # whole list as immediate mode.  A vertex call outside glBegin/glEnd (glColor, glNormal ...) is a
    # list command of its own, so the next primitive starts a new vertex list too.
    def begin_format(self, ctx):
        """glBegin while compiling: the vertex format its calls check (vertex._grow)."""
        if self.cut_pending:
            self.cut_at(ctx.begin_start)
        self.cut_pending = False
        return self._primitive_format()

    def vertex_format(self, ctx, attr, size):
        """A vertex call whose attribute needs ``size`` components, more than the format it checked
        (vertex._grow): note what Mesa's compile does; returns the format the next calls check."""
        if not ctx.in_begin:
            self.cut_pending = True
            self.fmt[attr] = max(self.fmt[attr], size)
            return vertex._LIST_OUTSIDE
        self.colour_per_vertex |= attr == 1
        if self.fmt[attr] < size:
            if len(self.batch.data) > ctx.begin_start:
                self.loopback = True
            else:
                self.cut_at(ctx.begin_start)
            self.fmt[attr] = size
        return self._primitive_format()

    def cut_at(self, offset):
        """A new vertex list starts at float ``offset`` of the pending batch's data (none at 0)."""
        if offset:
            self.cuts.add(offset // (vertex.BASE_FLOATS + 4 * self.batch.units))

    def _primitive_format(self):
        """Inside a primitive: the list's format -- with no colour until one is given in this batch's
        primitives, so that the first is seen (colour_per_vertex)."""
        if self.colour_per_vertex:
            return self.fmt
        fmt = list(self.fmt)
        fmt[1] = 0
        return fmt

    def record(self, fn, args):
        self.close_batch()
        self.ops.append(("call", fn, args))
        name = getattr(fn, "__name__", "")
        if name in ("glPushAttrib", "glPopAttrib"):
            self._attrib_current(name, args)

    def _attrib_current(self, name, args):
        """glPushAttrib/glPopAttrib of GL_CURRENT_BIT while compiling: the list's current values go
        back at the pop to what they were at the push (values it had not set yet are unset again),
        as the call's pop will make them, so that what follows inherits what GL then has."""
        if name == "glPushAttrib":
            try:
                current = int(args[0]) & c.GL_CURRENT_BIT
            except (TypeError, ValueError):
                current = False   # (the call reports the bad mask)
            self.attrib_current.append(vertex.save_current() if current else None)
        elif self.attrib_current:
            saved = self.attrib_current.pop()
            if saved is not None:
                vertex.restore_current(saved)

    def defer_evaluation(self, ctx, emit, args):
        """glEvalCoord or glEvalPoint while compiling: GL evaluates it with the maps of the call, so
        the primitive it is in is kept as a replay of its vertices and evaluations (see glEnd);
        outside glBegin/glEnd, the evaluation is recorded alone."""
        if not ctx.in_begin:
            return self.record(emit, args)
        width = vertex.BASE_FLOATS + 4 * ctx.immediate.units
        before = (len(self.batch.data) - ctx.begin_start) // width
        self.evaluated = (self.evaluated or []) + [(before, emit, args)]

    def end_evaluated(self, ctx, mode):
        """glEnd of a primitive with evaluations in it: its vertices so far leave the geometry and
        the primitive becomes one recorded replay."""
        width = vertex.BASE_FLOATS + 4 * ctx.immediate.units
        rows = as_vertices(self.batch.data[ctx.begin_start:], width)
        del self.batch.data[ctx.begin_start:]
        steps, self.evaluated = self.evaluated, None
        self.close_batch()
        self.ops.append(("call", _replay_primitive, (mode, rows, tuple(steps))))

    def record_current(self):
        """Keep the current values the list has set so far: the next op must see them."""
        current = vertex.save_current()
        if any(not _unset(v) for v in current):   # with which of them the list set (for the call)
            set_units = tuple(not _unset(v) for v in current[4])
            self.ops.append(("current", current, tuple(not _unset(v) for v in current[:4]),
                             set_units if any(set_units) else None))

    def call_nested(self, name):
        """A glCallList inside the list: it sees the current values set before it, and what it
        leaves current is known only at the call, so later primitives inherit it there."""
        self.close_batch()
        self.record_current()
        self.ops.append(("list", name))
        vertex.restore_current(_MARKERS)

    def release(self, renderer):
        for op in self.ops:
            if op[0] == "geometry":
                op[1].release(renderer)
        self.ops.clear()

    def nbytes(self):
        """The bytes of the list's vertices (its GPU buffers hold as many again, or twice)."""
        return sum(op[1].vertices.nbytes for op in self.ops if op[0] == "geometry")


class ListGeometry:
    """A display list's vertices, with the columns it leaves to the current values at the call.
    ``constant_color``: no vertex has a colour of its own (Mesa's list keeps the colours set outside
    glBegin/glEnd, and a colour array left disabled, as current values), so each primitive has one."""

    def __init__(self, vertices, ranges, constant_color, immediate_ranges=None):
        self.vertices = vertices
        self.ranges = ranges
        self.constant_color = constant_color
        # the ranges as given, where glCallList draws merged ones: GL_COMPILE_AND_EXECUTE's own
        # execution draws these, as Mesa's immediate mode does (a ListGeometry of them, made then)
        self.immediate_ranges = immediate_ranges
        self._immediate = None
        nan = np.isnan(vertices)
        # column blocks: colour 4:8, normal 8:11, fog 11, then 4 per texture unit
        blocks = [(4, 8), (8, 11), (11, 12)] + [(12 + 4 * i, 16 + 4 * i) for i in range((vertices.shape[1] - 12) // 4)]
        self.inherited = [(a, b) for a, b in blocks if nan[:, a].any()]
        self.geometry = Geometry(vertices, ranges)
        # the rows of each inherited block that take the call's value; every row: a slice (cheaper)
        self._rows = {a: np.isnan(vertices[:, a]) for a, _ in self.inherited}
        self._rows = {a: slice(None) if rows.all() else rows for a, rows in self._rows.items()}
        self._filled = None  # (width, current values, geometry with them filled in)
        self._plan = False   # the columns for Renderer.draw_attributes, None where it cannot serve
        self._kept = {}      # their buffers

    def draw(self, renderer):
        if renderer.executing_compiled and self.immediate_ranges is not None:
            if self._immediate is None:
                self._immediate = ListGeometry(self.vertices, self.immediate_ranges, self.constant_color)
            return self._immediate.draw(renderer)
        if self._direct(renderer):
            return
        units = renderer.texture_units()
        width = vertex.BASE_FLOATS + 4 * units
        own = self.vertices.shape[1]
        if not self.inherited and own >= width:
            return renderer.draw(self.vertices, self.ranges, self.geometry, self.constant_color)
        color, normal, tex0, fog, others = vertex.save_current()
        key = (color, normal, fog, tex0, others[:(max(width, own) - 16) // 4])   # the columns drawn
        filled = self._filled
        if filled is None or filled[0] != width:
            if filled is not None:
                filled[2].release(renderer)
            v = self.vertices
            if own < width:  # the call enables more texture units than the compile did
                v = np.concatenate([v, np.empty((len(v), width - own), np.float32)], axis=1)
            filled = self._filled = [width, None, Geometry(v.copy(), self.ranges)]
        geometry = filled[2]
        if filled[1] != key:   # the new current values, written over the old ones in place
            current = np.array(tuple(color) + tuple(normal) + (fog,) + tuple(tex0) + sum(map(tuple, key[4]), ()),
                               dtype=np.float32)
            v = geometry.vertices
            for a, b in self.inherited:
                v[self._rows[a], a:b] = current[a - 4:b - 4]
            if own < width:
                v[:, own:width] = current[own - 4:width - 4]
            geometry.rewrite(v)
            filled[1] = key
        renderer.draw(geometry.vertices, self.ranges, geometry, self.constant_color)

    def _direct(self, renderer):
        """Draw from buffers of the columns that vary, the rest given as GL's current attribute
        values (the compile's where every vertex has the same, the call's where the list left them):
        what vertex arrays get (glapi.arrays.direct), for lists of triangles, strips, fans, lines or
        points drawn where no CPU pass needs glcompat's layout.  False where it cannot."""
        from .arrays import current_attributes, direct

        if self._plan is False:
            self._plan = _attribute_plan(self.vertices, self.ranges)
        plan = self._plan
        ctx = renderer.ctx
        if plan is None or not direct(ctx, self.ranges[0][0]):
            return False
        cls, columns, fixed, inherited, indices = plan
        if not len(indices):   # primitives too short to draw: nothing, as in GL
            return True
        units = renderer.texture_units()
        current = current_attributes(vertex.MAX_COLUMNS)   # every column a list may have left unset
        constants = dict(fixed)
        constants.update((name, current[name]) for name in inherited)
        constants.update((f"a_texcoord{i}", current[f"a_texcoord{i}"]) for i in range(units)
                         if f"a_texcoord{i}" not in columns and f"a_texcoord{i}" not in constants)
        renderer.draw_attributes(columns, constants, cls, indices, self.constant_color, kept=self._kept)
        return True

    def release(self, renderer):
        self.geometry.release(renderer)
        if self._immediate is not None:
            self._immediate.release(renderer)
        if self._filled is not None:
            self._filled[2].release(renderer)
        buffers = list(self._kept.values())
        renderer.forget(*buffers)
        for b in buffers:
            b.release()
        self._kept.clear()


RECORDED_SIZE = 64              # shapes kept per context (the least recently drawn goes first) ...
RECORDED_BYTES = 64 << 20       # ... and the bytes of their vertices


def replay_recorded(ctx, key, emit):
    """Run ``emit`` -- calls that a display list keeps (glBegin/glEnd and the vertex calls), making
    the same primitives for the same ``key`` -- as a list recorded at the second call with that key
    and replayed from then on, as glCallList of a list holding them would run (the current values
    it leaves unset are the call's, and what it sets stays current).  GLU's quadrics go so: their
    thousand vertex calls become one draw from kept buffers.  A key seen once is only remembered
    (arguments that change every frame are not worth recording); inside glNewList or
    glBegin/glEnd, ``emit`` runs as it is."""
    if ctx.compiling is not None or ctx.in_begin:
        return emit()
    cache, seen = ctx.recorded, ctx.recorded_seen
    dl = cache.pop(key, None)
    if dl is None:
        if key not in seen:
            if len(seen) >= 4 * RECORDED_SIZE:
                seen.clear()
            seen.add(key)
            return emit()
        seen.discard(key)
        dl = _record(ctx, emit)
        while len(cache) >= RECORDED_SIZE or cache and sum(d.nbytes() for d in cache.values()) + dl.nbytes() > RECORDED_BYTES:
            cache.pop(next(iter(cache))).release(ctx.renderer)   # (only a new recording grows the cache)
    cache[key] = dl   # the most recently drawn last
    _execute(ctx, dl)


def _record(ctx, emit):
    ctx.renderer.flush()
    saved = vertex.save_current()
    dl = ctx.compiling = DisplayList(merges=False)
    vertex.restore_current(_MARKERS)
    try:
        emit()
        dl.close_batch()
    finally:
        dl.record_current()
        ctx.compiling = None
        vertex.restore_current(saved)
        ctx.immediate.fmt = ctx.renderer.batch.fmt
    return dl


_DIRECT_MODES = (c.GL_TRIANGLES, c.GL_TRIANGLE_STRIP, c.GL_TRIANGLE_FAN, c.GL_LINES, c.GL_LINE_STRIP,
                 c.GL_LINE_LOOP, c.GL_POINTS)


def _attribute_plan(vertices, ranges):
    """(class, columns, compile-time constants, names left to the call, indices) of a list's
    geometry for Renderer.draw_attributes, or None: ranges of another kind or of two classes, or a
    block that some vertices set and others left to the call."""
    from ..assembly import PRIMITIVE_CLASS, indices as assembly_indices

    modes = {r[0] for r in ranges}
    if not len(vertices) or not modes <= set(_DIRECT_MODES) or len({PRIMITIVE_CLASS[m] for m in modes}) != 1:
        return None
    columns, fixed, inherited = {}, {}, []
    size = ((2 if (vertices[:, 2] == 0.0).all() else 3) if (vertices[:, 3] == 1.0).all() else 4)
    columns["a_position"] = np.ascontiguousarray(vertices[:, :size])   # GL fills in z 0 and w 1
    blocks = [("a_color", 4, 8), ("a_normal", 8, 11), ("a_fogcoord", 11, 12)] + \
        [(f"a_texcoord{i}", 12 + 4 * i, 16 + 4 * i) for i in range((vertices.shape[1] - 12) // 4)]
    for name, a, b in blocks:
        unset = np.isnan(vertices[:, a])
        if unset.all():
            inherited.append(name)
        elif unset.any():
            return None
        elif (vertices[:, a:b] == vertices[0, a:b]).all():
            fixed[name] = tuple(float(x) for x in vertices[0, a:b])
        else:
            columns[name] = np.ascontiguousarray(vertices[:, a:b])
    idx = [assembly_indices(r[0], r[1], r[2], False, r[3] if len(r) > 3 else None) for r in ranges]
    indices = np.concatenate(idx) if len(idx) > 1 else idx[0]
    return PRIMITIVE_CLASS[ranges[0][0]], columns, fixed, inherited, indices.astype(np.uint32)


def glGenLists(range):
    ctx = changing("glGenLists", NOTHING)
    if not ctx:
        return 0
    n = int(range)
    if n < 0:
        return record(ctx, c.GL_INVALID_VALUE, "glGenLists", f"range must be >= 0, got {n}") or 0
    if n == 0:
        return 0
    first = max(ctx.lists, default=0) + 1
    for name in builtins.range(first, first + n):
        ctx.lists[name] = DisplayList()  # an empty list: glIsList is 1 at once, as in Mesa
    return first


def glNewList(list, mode):
    ctx = _context.current()
    if ctx.in_begin or ctx.compiling is not None:
        return record(ctx, c.GL_INVALID_OPERATION, "glNewList",
                      "glNewList inside glBegin/glEnd or inside another glNewList")
    if int(list) == 0:
        return record(ctx, c.GL_INVALID_VALUE, "glNewList", "list must be a nonzero name")
    if mode not in (c.GL_COMPILE, c.GL_COMPILE_AND_EXECUTE):
        return record(ctx, c.GL_INVALID_ENUM, "glNewList", f"mode must be GL_COMPILE or GL_COMPILE_AND_EXECUTE, got {enum_name(mode)}")
    ctx.renderer.flush()
    ctx.compiling = DisplayList()
    ctx.compile_name, ctx.compile_mode = int(list), int(mode)
    ctx.compile_saved = vertex.save_current()
    vertex.restore_current(_MARKERS)


def _replay_primitive(mode, rows, steps):
    """A compiled primitive with evaluations in it, run at glCallList: its vertices as they were
    given (the values the list left unset are the call's current ones), the evaluations in between
    with the maps of now."""
    vertex.glBegin(mode)
    k = 0
    for n, row in enumerate(rows):
        while k < len(steps) and steps[k][0] == n:
            steps[k][1](*steps[k][2])
            k += 1
        _replay_vertex(row)
    for _, emit, args in steps[k:]:
        emit(*args)
    vertex.glEnd()


def _replay_vertex(row):
    r = [float(x) for x in row]
    if not _unset(tuple(r[4:8])):
        vertex.glColor4f(*r[4:8])
    if not _unset(tuple(r[8:11])):
        vertex.glNormal3f(*r[8:11])
    if not _unset(r[11]):
        vertex.glFogCoordf(r[11])
    for unit in range((len(r) - vertex.BASE_FLOATS) // 4):
        tex = tuple(r[12 + 4 * unit:16 + 4 * unit])
        if not _unset(tex):
            vertex.set_multi(unit, tex)
    vertex.glVertex4f(*r[0:4])


def glEndList():
    ctx = _context.current()
    if ctx.compiling is None or ctx.in_begin:
        return record(ctx, c.GL_INVALID_OPERATION, "glEndList", "glEndList without glNewList (or inside glBegin/glEnd)")
    dl = ctx.compiling
    try:   # a bad vertex raises here; the list is ended and defined all the same
        dl.close_batch()
        dl.finish_merges()
    finally:
        dl.record_current()
        _define(ctx, dl)
    if ctx.compile_mode == c.GL_COMPILE_AND_EXECUTE:
        ctx.renderer.executing_compiled = True
        try:
            _execute(ctx, dl)
        finally:
            ctx.renderer.executing_compiled = False


def _define(ctx, dl):
    """End the compile: the current values as before glNewList, ``dl`` under its name."""
    ctx.compiling = None
    vertex.restore_current(ctx.compile_saved)
    old = ctx.lists.get(ctx.compile_name)
    if old is not None:
        old.release(ctx.renderer)
    ctx.lists[ctx.compile_name] = dl


def _unset(value):
    """Is a current value still the compile-time NaN marker (the list did not set it)?  A value
    that is no float (a bad argument, kept for the flush to report) was set."""
    if isinstance(value, tuple):
        return all(_unset(v) for v in value)
    return isinstance(value, float) and math.isnan(value)


def _execute(ctx, dl):
    if ctx.list_depth >= MAX_LIST_NESTING:
        return  # GL: deeper calls are ignored
    ctx.list_depth += 1
    try:
        for op in dl.ops:
            kind = op[0]
            if kind == "geometry":
                op[1].draw(ctx.renderer)
            elif kind == "call":
                op[1](*op[2])
            elif kind == "list":
                call_list(ctx, op[1])
            else:  # the current values the list set, merged with the ones it left alone
                _, values, set_values, set_units = op   # (set_units None: the list set no other unit's)
                now = vertex.save_current()
                vertex.restore_current((*(new if s else old for new, old, s in zip(values, now, set_values)),
                                        now[4] if set_units is None else
                                        tuple(new if s else old for new, old, s in zip(values[4], now[4], set_units))))
    finally:
        ctx.list_depth -= 1


def call_list(ctx, name):
    dl = ctx.lists.get(int(name))
    if dl is not None:
        renderer = ctx.renderer
        saved, renderer.executing_compiled = renderer.executing_compiled, False   # a list called: a list's draws
        try:
            _execute(ctx, dl)
        finally:
            renderer.executing_compiled = saved


def glCallList(list):
    ctx = _context.current()
    if ctx.compiling is not None:
        return ctx.compiling.call_nested(int(list))   # GL_COMPILE_AND_EXECUTE runs it at glEndList
    if ctx.in_begin:
        return record(ctx, c.GL_INVALID_OPERATION, "glCallList", "glCallList between glBegin and glEnd")
    call_list(ctx, list)


_CALL_TYPES = {c.GL_BYTE: np.int8, c.GL_UNSIGNED_BYTE: np.uint8, c.GL_SHORT: np.int16, c.GL_UNSIGNED_SHORT: np.uint16,
               c.GL_INT: np.int32, c.GL_UNSIGNED_INT: np.uint32, c.GL_FLOAT: np.float32}
_MULTI_BYTE = {c.GL_2_BYTES: 2, c.GL_3_BYTES: 3, c.GL_4_BYTES: 4}


def _names(n, gl_type, lists):
    if isinstance(lists, str):
        lists = lists.encode("latin-1")
    if gl_type in _MULTI_BYTE:
        k = _MULTI_BYTE[gl_type]
        raw = np.frombuffer(bytes(lists), np.uint8)[: n * k].reshape(-1, k).astype(np.int64)
        return (raw * (256 ** np.arange(k - 1, -1, -1))).sum(axis=1)
    if isinstance(lists, (bytes, bytearray)):
        return np.frombuffer(bytes(lists), _CALL_TYPES[gl_type])[:n].astype(np.int64)
    return np.asarray(lists, dtype=_CALL_TYPES[gl_type]).ravel()[:n].astype(np.int64)


def glCallLists(*args):
    """glCallLists(n, type, lists) as in C, or glCallLists(lists) as PyOpenGL also takes (a string
    or bytes is GL_UNSIGNED_BYTE, an array its own type)."""
    ctx = _context.current()
    if len(args) == 1:
        lists = args[0]
        if isinstance(lists, (str, bytes, bytearray)):
            gl_type, n = c.GL_UNSIGNED_BYTE, len(lists)
        else:
            arr = np.asarray(lists)
            gl_type = {np.dtype(v): k for k, v in _CALL_TYPES.items()}.get(arr.dtype, c.GL_UNSIGNED_INT)
            n = arr.size
    elif len(args) == 3:
        n, gl_type, lists = int(args[0]), int(args[1]), args[2]
    else:
        raise TypeError(f"glCallLists takes (lists) or (n, type, lists), got {len(args)} arguments")
    if n < 0:
        return record(ctx, c.GL_INVALID_VALUE, "glCallLists", f"n must be >= 0, got {n}")
    if gl_type not in _CALL_TYPES and gl_type not in _MULTI_BYTE:
        return record(ctx, c.GL_INVALID_ENUM, "glCallLists", f"type {enum_name(gl_type)} is not a list-name type")
    names = _names(n, gl_type, lists) + ctx.list_base
    for name in names:
        glCallList(int(name))


def glListBase(base):
    ctx = changing("glListBase", NOTHING)
    if ctx:
        ctx.list_base = int(base)


def glDeleteLists(list, range):
    ctx = changing("glDeleteLists")
    if not ctx:
        return
    if int(range) < 0:
        return record(ctx, c.GL_INVALID_VALUE, "glDeleteLists", f"range must be >= 0, got {range}")
    for name in builtins.range(int(list), int(list) + int(range)):
        dl = ctx.lists.pop(name, None)
        if dl is not None:
            dl.release(ctx.renderer)


def glIsList(list):
    ctx = changing("glIsList", NOTHING)
    return int(bool(ctx) and ctx.lists.get(int(list)) is not None)


__all__ = [n for n in globals() if n.startswith("gl")]


def compilable(fn, unpacks=False):
    """``fn`` as it behaves with display lists: recorded (its arguments copied) while a list is
    compiled, executed otherwise.  ``unpacks``: it takes client pixel data, which GL unpacks with the
    pixel-store state of the compile (GL 1.5, 5.4), so the call runs with that state again."""
    def call(*args):
        ctx = _context.current_or_none()
        if ctx is not None and ctx.compiling is not None:
            frozen = tuple(_frozen(a) for a in args)
            if unpacks:
                ctx.compiling.record(_with_unpack(fn, ctx.unpack.copy()), frozen)
            else:
                ctx.compiling.record(fn, frozen)
            return None
        return fn(*args)
    call.__name__ = call.__qualname__ = fn.__name__
    call.__doc__ = fn.__doc__
    call.__wrapped__ = fn
    return call


def _with_unpack(fn, unpack):
    def replay(*args):
        ctx = _context.current()
        saved, ctx.unpack = ctx.unpack, unpack
        try:
            return fn(*args)
        finally:
            ctx.unpack = saved
    replay.__name__ = fn.__name__
    return replay


def _frozen(arg):
    """A copy of a recorded argument that later changes to the caller's object cannot reach: GL
    copies a list's data at compile time."""
    if isinstance(arg, np.ndarray):
        return arg.copy()
    if isinstance(arg, (list, tuple)):
        return np.array(arg) if arg and not isinstance(arg[0], (str, bytes)) else tuple(arg)
    if isinstance(arg, (bytearray, memoryview)):
        return bytes(arg)
    if isinstance(arg, ctypes.Array):   # PyOpenGL programs pass (GLfloat * 4)(...) and friends
        return np.ctypeslib.as_array(arg).copy()
    return arg
