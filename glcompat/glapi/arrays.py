"""Vertex arrays (GL 1.5, 2.8) and buffer objects (2.9): client state, pointers, the draw calls.

A draw gathers the enabled arrays (client memory or buffer objects) into glcompat's vertex layout
with numpy -- colour and normal integers normalized as GL says, the current values where an array
is off -- and hands vertices and ranges to the renderer, or to the display list being compiled.
"""
import ctypes
import itertools

import numpy as np

from .. import constants as c
from .. import context as _context
from ..assembly import INDEPENDENT_SIZE, POINT_CLASS, PRIMITIVE_CLASS, TRIANGLE_CLASS, indices as assembly_indices
from ..errors import record
from . import vertex
from .common import NOTHING, changing, enum_name
from .programs import MAX_VERTEX_ATTRIBS, attrib_index, generic_column

_TYPES = {c.GL_BYTE: np.int8, c.GL_UNSIGNED_BYTE: np.uint8, c.GL_SHORT: np.int16, c.GL_UNSIGNED_SHORT: np.uint16,
          c.GL_INT: np.int32, c.GL_UNSIGNED_INT: np.uint32, c.GL_FLOAT: np.float32, c.GL_DOUBLE: np.float64}
# array -> (allowed sizes, allowed types, normalized integers)
_KINDS = {
    "vertex": ((2, 3, 4), (c.GL_SHORT, c.GL_INT, c.GL_FLOAT, c.GL_DOUBLE), False),
    "color": ((3, 4), tuple(_TYPES), True),
    "normal": ((3,), (c.GL_BYTE, c.GL_SHORT, c.GL_INT, c.GL_FLOAT, c.GL_DOUBLE), True),
    "texcoord": ((1, 2, 3, 4), (c.GL_SHORT, c.GL_INT, c.GL_FLOAT, c.GL_DOUBLE), False),
    "fog": ((1,), (c.GL_FLOAT, c.GL_DOUBLE), False),
    "generic": ((1, 2, 3, 4), tuple(_TYPES), False),
}
_CAPS = {c.GL_VERTEX_ARRAY: "vertex", c.GL_COLOR_ARRAY: "color", c.GL_NORMAL_ARRAY: "normal",
         c.GL_TEXTURE_COORD_ARRAY: "texcoord", c.GL_FOG_COORD_ARRAY: "fog"}
_NOT_EMULATED_ARRAYS = {c.GL_EDGE_FLAG_ARRAY: "edge flags", c.GL_INDEX_ARRAY: "colour index",
                        c.GL_SECONDARY_COLOR_ARRAY: "secondary colours"}


class ArrayPointer:
    __slots__ = ("enabled", "size", "type", "stride", "data", "buffer", "offset", "normalized")

    def __init__(self, size=4):
        self.enabled, self.size, self.type, self.stride = False, size, c.GL_FLOAT, 0
        self.data, self.buffer, self.offset = None, None, 0
        self.normalized = False   # generic attributes: glVertexAttribPointer's flag


class ClientState:
    """The vertex-array state of a context and its buffer objects."""

    def __init__(self):
        self.arrays = {"vertex": ArrayPointer(4), "color": ArrayPointer(4), "normal": ArrayPointer(3),
                       "fog": ArrayPointer(1)}
        self.texcoords = [ArrayPointer(4) for _ in range(vertex.MAX_TEXTURE_UNITS)]
        self.generic = [ArrayPointer(4) for _ in range(MAX_VERTEX_ATTRIBS)]   # glVertexAttribPointer
        self.buffers = {}          # name -> bytearray
        # name -> a number that changes with every change of its data: the renderer keeps a copy
        # of each buffer on the GPU and uploads it again when the number moved (Renderer.gpu_buffer)
        self.versions = {}
        self.written = {}          # name -> the byte span (first, end) changed since the renderer last wrote its copy
        # (element buffer, its version, offset, count, type) -> (lowest, highest) element: a draw from
        # buffer objects checks its vertices fit the arrays without reading the indices every frame
        self.element_spans = {}
        self.next_buffer = 1
        self.array_buffer = 0      # GL_ARRAY_BUFFER binding
        self.element_buffer = 0    # GL_ELEMENT_ARRAY_BUFFER binding

    def pointers(self):
        """Every array pointer: the fixed-function arrays, the texture coordinates', the generic."""
        return (*self.arrays.values(), *self.texcoords, *self.generic)

    def pointer(self, kind, unit):
        if kind == "generic":
            return self.generic[unit]
        return self.texcoords[unit] if kind == "texcoord" else self.arrays[kind]


def _client(ctx):
    if not hasattr(ctx, "client"):
        ctx.client = ClientState()
    return ctx.client


# --- client state and pointers -----------------------------------------------------------------------

def _client_state(name, on):
    def call(array):
        ctx = changing(name, NOTHING)
        if not ctx:
            return
        if array in _NOT_EMULATED_ARRAYS:
            if on:
                raise NotImplementedError(f"{name}({enum_name(array)}): {_NOT_EMULATED_ARRAYS[array]} arrays are not emulated")
            return
        if array not in _CAPS:
            return record(ctx, c.GL_INVALID_ENUM, name, f"array {enum_name(array)} is not a vertex array")
        _client(ctx).pointer(_CAPS[array], ctx.state.texture.client_active).enabled = on
    call.__name__ = call.__qualname__ = name
    return call


glEnableClientState = _client_state("glEnableClientState", True)
glDisableClientState = _client_state("glDisableClientState", False)


def client_array_enabled(ctx, array):
    """glIsEnabled of a vertex array (GL 1.1 takes them): the enable of the client-active unit's,
    False for the kinds glcompat does not emulate; None for an enum that is no vertex array."""
    if array in _NOT_EMULATED_ARRAYS:
        return False
    if array not in _CAPS:
        return None
    return _client(ctx).pointer(_CAPS[array], ctx.state.texture.client_active).enabled


def _set_pointer(ctx, name, kind, size, gl_type, stride, pointer, unit=None):
    sizes, types, _ = _KINDS[kind]
    if size not in sizes:
        return record(ctx, c.GL_INVALID_VALUE, name, f"size must be one of {sizes}, got {size}")
    if gl_type not in types:
        return record(ctx, c.GL_INVALID_ENUM, name, f"type {enum_name(gl_type)} is not accepted by {name}")
    if stride < 0:
        return record(ctx, c.GL_INVALID_VALUE, name, f"stride must be >= 0, got {stride}")
    client = _client(ctx)
    p = client.pointer(kind, ctx.state.texture.client_active if unit is None else unit)
    p.size, p.type, p.stride = int(size), int(gl_type), int(stride)
    if client.array_buffer and _offset(pointer) is not None:
        p.buffer, p.offset, p.data = client.array_buffer, _offset(pointer), None
    else:
        p.buffer, p.offset = None, 0
        p.data = client_memory(pointer, _TYPES[gl_type])


def client_memory(pointer, dtype):
    """The bytes a client-memory pointer stands for, as PyOpenGL passes them: a contiguous array of
    the declared type, a bytearray or a memoryview is the user's own memory (read at the draw, as GL
    reads a pointer: later changes to it are drawn), other arrays and sequences a copy converted to
    that type, bytes as they are.  A byte memoryview (its len() is its size in bytes)."""
    if isinstance(pointer, bytes):
        return memoryview(pointer)
    if isinstance(pointer, (bytearray, memoryview)):   # writable memory of the user's: read at the draw too
        view = memoryview(pointer)
        return view.cast("B") if view.c_contiguous else memoryview(view.tobytes())
    array = np.ascontiguousarray(np.asarray(pointer).astype(dtype, copy=False))
    return memoryview(array.reshape(-1)).cast("B")


def glVertexPointer(size, type, stride, pointer):
    ctx = changing("glVertexPointer", NOTHING)
    if ctx:
        _set_pointer(ctx, "glVertexPointer", "vertex", int(size), type, int(stride), pointer)


def glColorPointer(size, type, stride, pointer):
    ctx = changing("glColorPointer", NOTHING)
    if ctx:
        _set_pointer(ctx, "glColorPointer", "color", int(size), type, int(stride), pointer)


def glNormalPointer(type, stride, pointer):
    ctx = changing("glNormalPointer", NOTHING)
    if ctx:
        _set_pointer(ctx, "glNormalPointer", "normal", 3, type, int(stride), pointer)


def glTexCoordPointer(size, type, stride, pointer):
    ctx = changing("glTexCoordPointer", NOTHING)
    if ctx:
        _set_pointer(ctx, "glTexCoordPointer", "texcoord", int(size), type, int(stride), pointer)


def glFogCoordPointer(type, stride, pointer):
    ctx = changing("glFogCoordPointer", NOTHING)
    if ctx:
        _set_pointer(ctx, "glFogCoordPointer", "fog", 1, type, int(stride), pointer)


# PyOpenGL's typed shorthands: glVertexPointerf(array) converts the array to the suffix's type (as
# PyOpenGL does: glVertexPointerb's bytes go to GL as GL_INT, the smallest type GL takes for
# vertices) and takes the size from the array's last axis.
_SUFFIXES = {"b": (np.int8, c.GL_BYTE), "d": (np.float64, c.GL_DOUBLE), "f": (np.float32, c.GL_FLOAT),
             "i": (np.int32, c.GL_INT), "s": (np.int16, c.GL_SHORT), "ub": (np.uint8, c.GL_UNSIGNED_BYTE),
             "ui": (np.uint32, c.GL_UNSIGNED_INT), "us": (np.uint16, c.GL_UNSIGNED_SHORT)}


def _typed(setter, suffix, fixed_size=None):
    dtype, gl_type = _SUFFIXES["i" if setter is glVertexPointer and suffix == "b" else suffix]

    def call(array):
        a = np.ascontiguousarray(array, dtype=dtype)
        size = fixed_size or (a.shape[-1] if a.ndim > 1 else 1)
        if fixed_size is None:
            return setter(size, gl_type, 0, a)
        return setter(gl_type, 0, a)
    call.__name__ = call.__qualname__ = setter.__name__ + suffix
    return call


for _setter, _suffixes, _size in ((glVertexPointer, "b d f i s", None), (glColorPointer, "b d f i s ub ui us", None),
                                  (glNormalPointer, "b d f i s", 3), (glTexCoordPointer, "b d f i s", None)):
    for _suffix in _suffixes.split():
        globals()[_setter.__name__ + _suffix] = _typed(_setter, _suffix, _size)
del _setter, _suffixes, _size, _suffix

# glInterleavedArrays formats: (texcoord size, colour (size, type), normal?, vertex size), GL 1.5 table 2.5
_INTERLEAVED = {
    c.GL_V2F: (0, None, False, 2), c.GL_V3F: (0, None, False, 3),
    c.GL_C4UB_V2F: (0, (4, c.GL_UNSIGNED_BYTE), False, 2), c.GL_C4UB_V3F: (0, (4, c.GL_UNSIGNED_BYTE), False, 3),
    c.GL_C3F_V3F: (0, (3, c.GL_FLOAT), False, 3), c.GL_N3F_V3F: (0, None, True, 3),
    c.GL_C4F_N3F_V3F: (0, (4, c.GL_FLOAT), True, 3), c.GL_T2F_V3F: (2, None, False, 3),
    c.GL_T4F_V4F: (4, None, False, 4), c.GL_T2F_C4UB_V3F: (2, (4, c.GL_UNSIGNED_BYTE), False, 3),
    c.GL_T2F_C3F_V3F: (2, (3, c.GL_FLOAT), False, 3), c.GL_T2F_N3F_V3F: (2, None, True, 3),
    c.GL_T2F_C4F_N3F_V3F: (2, (4, c.GL_FLOAT), True, 3), c.GL_T4F_C4F_N3F_V4F: (4, (4, c.GL_FLOAT), True, 4),
}


def glInterleavedArrays(format, stride, pointer):
    ctx = changing("glInterleavedArrays", NOTHING)
    if not ctx:
        return
    if format not in _INTERLEAVED:
        return record(ctx, c.GL_INVALID_ENUM, "glInterleavedArrays", f"format {enum_name(format)}")
    if stride < 0:
        return record(ctx, c.GL_INVALID_VALUE, "glInterleavedArrays", f"stride must be >= 0, got {stride}")
    tsize, color, normal, vsize = _INTERLEAVED[format]
    csize = 0 if color is None else (4 if color[1] == c.GL_UNSIGNED_BYTE else 4 * color[0])
    total = 4 * tsize + csize + 12 * normal + 4 * vsize
    stride = int(stride) or total
    client = _client(ctx)
    in_buffer = bool(client.array_buffer) and _offset(pointer) is not None
    base = _offset(pointer) if in_buffer else 0
    raw = None if in_buffer else client_memory(pointer, np.float32)
    offset = 0
    unit = ctx.state.texture.client_active

    def set_array(kind, size, gl_type, on):   # at the interleaved offset reached so far
        p = client.pointer(kind, unit)
        p.enabled = on
        if on:
            p.size, p.type, p.stride = size, gl_type, stride
            p.buffer, p.offset, p.data = (client.array_buffer, base + offset, None) if in_buffer else (None, offset, raw)
    set_array("texcoord", tsize, c.GL_FLOAT, tsize > 0)
    offset += 4 * tsize
    set_array("color", color[0] if color else 4, color[1] if color else c.GL_FLOAT, color is not None)
    offset += csize
    set_array("normal", 3, c.GL_FLOAT, normal)
    offset += 12 * normal
    set_array("vertex", vsize, c.GL_FLOAT, True)
    client.arrays["fog"].enabled = False


def generic_pointer(ctx, index):
    return _client(ctx).generic[index]


def glVertexAttribPointer(index, size, type, normalized, stride, pointer):
    ctx = changing("glVertexAttribPointer", NOTHING)
    if not ctx:
        return
    index = attrib_index(ctx, "glVertexAttribPointer", index)
    if index is None:
        return
    _set_pointer(ctx, "glVertexAttribPointer", "generic", size, type, stride, pointer, unit=index)
    _client(ctx).generic[index].normalized = bool(normalized)


def _attrib_array(name, on):
    def call(index):
        ctx = changing(name, NOTHING)
        if not ctx:
            return
        index = attrib_index(ctx, name, index)
        if index is not None:
            _client(ctx).generic[index].enabled = on
    call.__name__ = call.__qualname__ = name
    return call


glEnableVertexAttribArray = _attrib_array("glEnableVertexAttribArray", True)
glDisableVertexAttribArray = _attrib_array("glDisableVertexAttribArray", False)


# --- gathering -----------------------------------------------------------------------------------------

def _read(ctx, name, p, rows, normalized):
    """Array ``p``'s components at element indices ``rows`` (n, size) -- integers mapped to [0, 1]
    or [-1, 1] as float32 where ``normalized`` (colours, normals), other values in the array's own
    type -- or None after an error.  The result may be a view of the array's memory (the caller
    copies it into the vertex layout or a buffer)."""
    dtype = np.dtype(_TYPES[p.type])
    element = dtype.itemsize * p.size
    stride = p.stride or element
    raw = ctx.client.buffers.get(p.buffer) if p.buffer else p.data
    if raw is None:
        record(ctx, c.GL_INVALID_OPERATION, name, "an enabled array has no data (buffer deleted?)")
        return None
    base = p.offset
    count = int(rows[-1]) + 1 if len(rows) and _consecutive(rows) else int(rows.max()) + 1 if len(rows) else 0
    needed = base + (count - 1) * stride + element if count else 0
    if needed > len(raw):
        record(ctx, c.GL_INVALID_OPERATION, name,
               f"the arrays hold {len(raw)} bytes but element {count - 1} needs {needed}")
        return None
    buf = np.frombuffer(raw, dtype=np.uint8)
    if _consecutive(rows) and stride % dtype.itemsize == 0 and (base + int(buf.ctypes.data)) % dtype.itemsize == 0:
        # elements first..last in place: a strided view of the components, no gather
        first = int(rows[0]) if len(rows) else 0
        typed = np.frombuffer(raw, dtype, count=(needed - base) // dtype.itemsize if count else 0, offset=base)
        values = np.lib.stride_tricks.as_strided(typed, shape=(count, p.size), strides=(stride, dtype.itemsize))[first:]
    else:
        view = np.lib.stride_tricks.as_strided(buf[base:], shape=(count, element), strides=(stride, 1))
        values = view[rows].copy().view(dtype).reshape(len(rows), p.size)
    if not (normalized and np.issubdtype(dtype, np.integer)):
        return values
    info = np.iinfo(dtype)
    v = values.astype(np.float64)
    return (v / info.max if info.min == 0 else (2.0 * v + 1.0) / (2.0 ** (8 * dtype.itemsize) - 1)).astype(np.float32)


def _consecutive(rows):
    """Are element indices ``rows`` first, first + 1, ... (glDrawArrays, and glDrawElements' span)?
    (They are sorted where they come from: an arange, or np.unique.)"""
    return len(rows) == 0 or int(rows[-1]) - int(rows[0]) == len(rows) - 1


def gather(ctx, name, rows):
    """The vertices (len(rows), BASE_FLOATS + 4 * units) the arrays give at element indices ``rows``."""
    client = _client(ctx)
    p_vertex = client.arrays["vertex"]
    units = ctx.renderer.texture_units()
    color, normal, tex0, fog, others = vertex.save_current()
    current_tex = [tex0] + list(others)
    blocks = [(p_vertex, 0, False), (client.arrays["color"], 4, True), (client.arrays["normal"], 8, True),
              (client.arrays["fog"], 11, False)] + [(client.texcoords[i], 12 + 4 * i, False)
                                                    for i in range(min(units, vertex.MAX_TEXTURE_UNITS))]
    if ctx.program is not None:   # a GLSL program's generic attributes: 0 is the position
        blocks += [(p, 0 if i == 0 else 12 + 4 * generic_column(i), p.normalized) for i, p in enumerate(client.generic)
                   if i == 0 or generic_column(i) < units]
    blocks = [b for b in blocks if b[0].enabled]
    out = np.empty((len(rows), vertex.BASE_FLOATS + 4 * units), np.float32)
    written = {col for p, col, _ in blocks if p.size == (3 if col == 8 else 1 if col == 11 else 4)}
    defaults = [(0, (0.0, 0.0, 0.0, 1.0)), (4, color), (8, normal), (11, (fog,))] + \
        [(12 + 4 * i, current_tex[i]) for i in range(units)]
    for col, value in defaults:   # the current values where no array gives all of a block
        if col not in written:
            out[:, col:col + len(value)] = value
    for p, col, normalized in blocks:
        values = _read(ctx, name, p, rows, normalized)
        if values is None:
            return None
        if (col in (0, 4) or col >= 12) and p.size < 4:   # short: GL fills in 0, 0, (0,) 1
            out[:, col:col + 4] = (0.0, 0.0, 0.0, 1.0)
        out[:, col:col + p.size] = values
    return out


def has_position(ctx):
    """GL draws nothing without a vertex array (or, with a GLSL program, generic array 0)."""
    client = _client(ctx)
    return client.arrays["vertex"].enabled or (ctx.program is not None and client.generic[0].enabled)


def direct(ctx, mode):
    """Can a draw of ``mode`` go from the arrays to GL as they are (Renderer.draw_attributes), with
    no CPU pass that needs glcompat's vertex layout?  Not in a display list, selection or feedback,
    with a GLSL program, for unfilled polygons, stippled lines, quads and polygons (whose split
    Mesa decides from the clipped vertices)."""
    if ctx.compiling is not None or ctx.render_mode != c.GL_RENDER or ctx.program is not None:
        return False
    cls = PRIMITIVE_CLASS[mode]
    state = ctx.state
    if cls == TRIANGLE_CLASS:
        return mode in (c.GL_TRIANGLES, c.GL_TRIANGLE_STRIP, c.GL_TRIANGLE_FAN) and \
            (state.polygon.mode_front, state.polygon.mode_back) == (c.GL_FILL, c.GL_FILL)
    return cls == POINT_CLASS or not state.enable.caps[c.GL_LINE_STIPPLE]


def current_attributes(units):
    """The current values by the name of the shader input they stand for (a_color, a_normal,
    a_fogcoord, a_texcoord0 .. a_texcoord<units - 1>): what Renderer.draw_attributes gives where
    no array or list column does."""
    color, normal, tex0, fog, others = vertex.save_current()
    current = {"a_color": color, "a_normal": normal, "a_fogcoord": (fog,)}
    current.update((f"a_texcoord{i}", t) for i, t in enumerate([tex0, *others][:units]))
    return current


def _shader_arrays(client, units):
    """(shader input, array pointer, normalized) of each array a fixed-function draw of ``units``
    texture coordinate sets reads (integer colours and normals map to [0, 1] / [-1, 1])."""
    arrays = [("a_position", client.arrays["vertex"], False), ("a_color", client.arrays["color"], True),
              ("a_normal", client.arrays["normal"], True), ("a_fogcoord", client.arrays["fog"], False)]
    return arrays + [(f"a_texcoord{i}", client.texcoords[i], False) for i in range(units)]


def _draw_direct(ctx, name, mode, rows, ranges):
    client = _client(ctx)
    units = ctx.renderer.texture_units()
    current = current_attributes(units)
    arrays = _shader_arrays(client, units)
    columns, constants = {}, {}
    for attribute, p, normalized in arrays:
        if p.enabled:
            values = _read(ctx, name, p, rows, normalized)
            if values is None:
                return None
            columns[attribute] = np.ascontiguousarray(values, np.float32)
        else:
            constants[attribute] = current[attribute]
    _mode, first, count, *elements = ranges[0]
    flat = ctx.state.lighting.shade_model == c.GL_FLAT
    indices = assembly_indices(mode, first, count, flat, elements[0] if elements else None)
    if len(indices):
        ctx.renderer.draw_attributes(columns, constants, PRIMITIVE_CLASS[mode], indices,
                                     not client.arrays["color"].enabled)


def _draw(ctx, name, mode, rows, ranges):
    if not has_position(ctx):
        return None
    if len(ranges) == 1 and direct(ctx, mode):
        return _draw_direct(ctx, name, mode, rows, ranges)
    vertices = gather(ctx, name, rows)
    if vertices is None:
        return None
    constant_color = not _client(ctx).arrays["color"].enabled
    if ctx.compiling is not None:  # a vertex-array draw in a display list: the list keeps the data
        ctx.compiling.close_batch()   # (the indices copied: the caller may reuse its array, GL copied it)
        ranges = [r[:3] + [np.array(r[3], np.uint32)] if len(r) > 3 else r for r in ranges]
        ctx.compiling.add_geometry(vertices, ranges, constant_color)
        return None
    ctx.renderer.draw(vertices, ranges, constant_color=constant_color)


_MODES = tuple(range(10))


def _offset(pointer):
    """A buffer offset as PyOpenGL passes it (None, an int, ctypes.c_void_p, a VBO), else None."""
    if pointer is None:
        return 0
    if isinstance(pointer, (int, np.integer)):
        return int(pointer)
    if isinstance(pointer, ctypes.c_void_p):
        return pointer.value or 0
    return getattr(pointer, "__glcompat_buffer_offset__", None)   # the shim's VBO and its offsets


def _check_draw(ctx, name, mode, count):
    if ctx.in_begin:
        record(ctx, c.GL_INVALID_OPERATION, name, f"{name} between glBegin and glEnd")
        return False
    if mode not in _MODES:
        record(ctx, c.GL_INVALID_ENUM, name, f"mode must be GL_POINTS..GL_POLYGON, got {enum_name(mode)}")
        return False
    if count < 0:
        record(ctx, c.GL_INVALID_VALUE, name, f"count must be >= 0, got {count}")
        return False
    return True


def glDrawArrays(mode, first, count):
    ctx = _context.current()
    first, count = int(first), int(count)
    if not _check_draw(ctx, "glDrawArrays", mode, count) or count == 0:
        return
    if first < 0:
        return record(ctx, c.GL_INVALID_VALUE, "glDrawArrays", f"first must be >= 0, got {first}")
    if _draw_bound(ctx, "glDrawArrays", mode, first, count):
        return
    _draw(ctx, "glDrawArrays", mode, np.arange(first, first + count), [[int(mode), 0, count]])


def glMultiDrawArrays(mode, first, count, drawcount=None):
    ctx = _context.current()
    firsts = np.atleast_1d(np.asarray(first, dtype=np.int64))
    counts = np.atleast_1d(np.asarray(count, dtype=np.int64))
    n = len(counts) if drawcount is None else int(drawcount)
    if n < 0:
        return record(ctx, c.GL_INVALID_VALUE, "glMultiDrawArrays", f"drawcount must be >= 0, got {n}")
    for f, k in zip(firsts[:n], counts[:n]):
        glDrawArrays(mode, int(f), int(k))


_INDEX_TYPES = {c.GL_UNSIGNED_BYTE: np.uint8, c.GL_UNSIGNED_SHORT: np.uint16, c.GL_UNSIGNED_INT: np.uint32}


def _element_indices(ctx, name, count, gl_type, indices):
    if gl_type not in _INDEX_TYPES:
        record(ctx, c.GL_INVALID_ENUM, name, f"type must be GL_UNSIGNED_BYTE, _SHORT or _INT, got {enum_name(gl_type)}")
        return None
    client = _client(ctx)
    dtype = np.dtype(_INDEX_TYPES[gl_type])
    if client.element_buffer and _offset(indices) is not None:
        raw = client.buffers.get(client.element_buffer, b"")
        start = _offset(indices)
        if start + count * dtype.itemsize > len(raw):
            record(ctx, c.GL_INVALID_OPERATION, name, "the element buffer is too short for count indices")
            return None
        return np.frombuffer(bytes(raw[start:start + count * dtype.itemsize]), dtype)
    if isinstance(indices, (bytes, bytearray, memoryview)):
        values = np.frombuffer(bytes(indices), dtype)
    else:
        values = np.asarray(indices).astype(dtype, copy=False).ravel()
    if len(values) < count:
        record(ctx, c.GL_INVALID_VALUE, name, f"indices holds {len(values)} values, count is {count}")
        return None
    return values[:count]   # unsigned, as given: element arithmetic below stays >= 0


def glDrawElements(mode, count, type, indices):
    ctx = _context.current()
    count = int(count)
    if not _check_draw(ctx, "glDrawElements", mode, count) or count == 0:
        return
    if _draw_bound(ctx, "glDrawElements", mode, 0, count, type, indices):
        return
    elements = _element_indices(ctx, "glDrawElements", count, type, indices)
    if elements is None:
        return
    lo, hi = int(elements.min()), int(elements.max())
    if hi - lo < 4 * count:   # the usual mesh: gather the span, no sort
        rows, local = np.arange(lo, hi + 1), elements - lo if lo else elements
    else:
        rows, local = np.unique(elements, return_inverse=True)
    _draw(ctx, "glDrawElements", mode, rows, [[int(mode), 0, count, np.asarray(local, np.uint32)]])


_BOUND_MODES = (c.GL_TRIANGLES, c.GL_LINES, c.GL_POINTS)   # independent primitives: the elements as given


def _draw_bound(ctx, name, mode, first, count, gl_type=None, indices=None):
    """A draw of GL_TRIANGLES, GL_LINES or GL_POINTS whose enabled arrays all come from buffer
    objects as floats -- and, for glDrawElements (``gl_type`` given), whose indices come from the
    element buffer: drawn from the renderer's GPU copies of the buffers, each array bound with its
    own offset and stride, the element buffer as the index buffer (Renderer.draw_bound): nothing
    read or uploaded per draw once the copies are made.  The vertices must fit the arrays, as
    _read checks them (the elements' span is found once per element buffer version).  True when
    the draw was made here (or refused with a GL error); False: the general path draws it."""
    client = _client(ctx)
    position = client.arrays["vertex"]
    if not (position.enabled and position.buffer) or mode not in _BOUND_MODES or not direct(ctx, mode):
        return False   # (client arrays leave at the first test)
    units = ctx.renderer.texture_units()
    arrays = _shader_arrays(client, units)
    enabled = [(attribute, p) for attribute, p, _ in arrays if p.enabled]
    if any(not p.buffer or p.type != c.GL_FLOAT or p.buffer not in client.buffers for _, p in enabled):
        return False
    size = INDEPENDENT_SIZE[mode]
    if gl_type is None:
        lo, hi, ebo = first, first + count - 1, None
    else:
        offset = _offset(indices)
        if gl_type not in _INDEX_TYPES or not client.element_buffer or offset is None:
            return False
        itemsize = np.dtype(_INDEX_TYPES[gl_type]).itemsize
        raw = client.buffers.get(client.element_buffer, b"")
        if offset % itemsize or offset + count * itemsize > len(raw):
            return False   # (the general path says what is wrong)
        key = (client.element_buffer, client.versions.get(client.element_buffer), offset, count, gl_type)
        span = client.element_spans.get(key)
        if span is None:
            elements = np.frombuffer(raw, _INDEX_TYPES[gl_type], count, offset)
            if len(client.element_spans) >= 64:
                client.element_spans.clear()
            span = client.element_spans[key] = (int(elements.min()), int(elements.max()))
        lo, hi = span
        ebo = (ctx.renderer.gpu_buffer(client, client.element_buffer), itemsize, offset // itemsize)
        if ebo[0] is None:
            return False
    columns = {}
    for attribute, p in enabled:
        element = 4 * p.size
        stride = p.stride or element
        needed = p.offset + hi * stride + element
        if needed > len(client.buffers[p.buffer]):
            record(ctx, c.GL_INVALID_OPERATION, name,
                   f"the arrays hold {len(client.buffers[p.buffer])} bytes but element {hi} needs {needed}")
            return True
        buf = ctx.renderer.gpu_buffer(client, p.buffer)
        if buf is None:
            return False
        columns[attribute] = (buf, f"{p.size}f", p.offset, stride)
    used = count - count % size
    if used:
        current = current_attributes(units)
        constants = {attribute: current[attribute] for attribute, p, _ in arrays if not p.enabled}
        ctx.renderer.draw_bound(columns, constants, PRIMITIVE_CLASS[mode], ebo, first, used,
                                not client.arrays["color"].enabled)
    return True


def glDrawRangeElements(mode, start, end, count, type, indices):
    ctx = _context.current()
    if int(end) < int(start):
        return record(ctx, c.GL_INVALID_VALUE, "glDrawRangeElements", f"end {end} is less than start {start}")
    glDrawElements(mode, count, type, indices)


def glArrayElement(i):
    """One vertex from the enabled arrays, as if by glColor/glNormal/glTexCoord/glVertex calls."""
    ctx = _context.current()
    client = _client(ctx)
    if not has_position(ctx) and not ctx.in_begin:
        return
    row = gather(ctx, "glArrayElement", np.array([int(i)]))
    if row is None:
        return
    r = [float(x) for x in row[0]]
    if client.arrays["color"].enabled:
        vertex.glColor4f(*r[4:8])
    if client.arrays["normal"].enabled:
        vertex.glNormal3f(*r[8:11])
    for unit in range((len(r) - vertex.BASE_FLOATS) // 4):
        on = client.texcoords[unit].enabled if unit < vertex.MAX_TEXTURE_UNITS else \
            client.generic[unit - generic_column(0)].enabled
        if on:
            vertex.set_multi(unit, tuple(r[12 + 4 * unit:16 + 4 * unit]))
    if has_position(ctx):
        vertex.glVertex4f(*r[0:4])


# --- buffer objects (GL 1.5) ------------------------------------------------------------------------------

_BUFFER_TARGETS = (c.GL_ARRAY_BUFFER, c.GL_ELEMENT_ARRAY_BUFFER)
_VERSIONS = itertools.count(1)
_USAGES = (c.GL_STREAM_DRAW, c.GL_STREAM_READ, c.GL_STREAM_COPY, c.GL_STATIC_DRAW, c.GL_STATIC_READ,
           c.GL_STATIC_COPY, c.GL_DYNAMIC_DRAW, c.GL_DYNAMIC_READ, c.GL_DYNAMIC_COPY)


def glGenBuffers(n):
    ctx = changing("glGenBuffers", NOTHING)
    if not ctx:
        return None
    if int(n) < 0:
        return record(ctx, c.GL_INVALID_VALUE, "glGenBuffers", f"n must be >= 0, got {n}")
    client = _client(ctx)
    names = list(range(client.next_buffer, client.next_buffer + int(n)))
    client.next_buffer += int(n)
    return names[0] if int(n) == 1 else np.array(names, dtype=np.uint32)


def _target_field(ctx, name, target):
    if target == c.GL_ARRAY_BUFFER:
        return "array_buffer"
    if target == c.GL_ELEMENT_ARRAY_BUFFER:
        return "element_buffer"
    record(ctx, c.GL_INVALID_ENUM, name, f"target must be GL_ARRAY_BUFFER or GL_ELEMENT_ARRAY_BUFFER, got {enum_name(target)}")
    return None


def glBindBuffer(target, buffer):
    ctx = changing("glBindBuffer")
    field = ctx and _target_field(ctx, "glBindBuffer", target)
    if field:
        client = _client(ctx)
        name = int(buffer)
        if name and name not in client.buffers:
            client.buffers[name] = bytearray()
            client.versions[name] = next(_VERSIONS)
            client.next_buffer = max(client.next_buffer, name + 1)
        setattr(client, field, name)


def _bound(ctx, name, target):
    field = _target_field(ctx, name, target)
    if field is None:
        return None
    bound = getattr(_client(ctx), field)
    if not bound:
        record(ctx, c.GL_INVALID_OPERATION, name, f"no buffer is bound to {enum_name(target)}")
        return None
    return bound


def glBufferData(target, size, data=None, usage=c.GL_STATIC_DRAW):
    """As PyOpenGL: glBufferData(target, size, data, usage), or glBufferData(target, data, usage)."""
    ctx = changing("glBufferData")
    if not ctx:
        return
    if not isinstance(size, (int, np.integer)):   # PyOpenGL's (target, data, usage) form
        size, data, usage = None, size, data if data is not None else usage
    if usage not in _USAGES:
        return record(ctx, c.GL_INVALID_ENUM, "glBufferData", f"usage {enum_name(usage)}")
    name = _bound(ctx, "glBufferData", target)
    if name is None:
        return
    raw = b"" if data is None else (bytes(data) if isinstance(data, (bytes, bytearray, memoryview))
                                    else np.ascontiguousarray(np.asarray(data)).tobytes())
    size = len(raw) if size is None else int(size)
    if size < 0:
        return record(ctx, c.GL_INVALID_VALUE, "glBufferData", f"size must be >= 0, got {size}")
    if data is not None and len(raw) < size:
        return record(ctx, c.GL_INVALID_VALUE, "glBufferData", f"data holds {len(raw)} bytes, size is {size}")
    client = _client(ctx)
    client.buffers[name] = bytearray(raw[:size]) if data is not None else bytearray(size)
    client.versions[name] = next(_VERSIONS)
    client.written[name] = (0, size)   # all of it (a GPU copy of another size is made anew)


def glBufferSubData(target, offset, size, data=None):
    ctx = changing("glBufferSubData")
    if not ctx:
        return
    if data is None:  # PyOpenGL's (target, offset, data) form
        size, data = None, size
    name = _bound(ctx, "glBufferSubData", target)
    if name is None:
        return
    raw = bytes(data) if isinstance(data, (bytes, bytearray, memoryview)) else np.ascontiguousarray(np.asarray(data)).tobytes()
    size = len(raw) if size is None else int(size)
    buf = _client(ctx).buffers[name]
    if offset < 0 or size < 0 or offset + size > len(buf) or len(raw) < size:
        return record(ctx, c.GL_INVALID_VALUE, "glBufferSubData",
                      f"bytes {offset}..{offset + size} do not fit the buffer's {len(buf)} (or the data's {len(raw)})")
    buf[offset:offset + size] = raw[:size]
    client = _client(ctx)
    client.versions[name] = next(_VERSIONS)
    first, end = client.written.get(name, (offset, offset + size))
    client.written[name] = (min(first, offset), max(end, offset + size))


def glDeleteBuffers(n, buffers=None):
    ctx = changing("glDeleteBuffers")
    if not ctx:
        return
    names = np.atleast_1d(np.asarray(n if buffers is None else buffers)).ravel()
    client = _client(ctx)
    for name in (int(x) for x in names):
        if name and client.buffers.pop(name, None) is not None:
            client.versions.pop(name, None)
            client.written.pop(name, None)
            ctx.renderer.drop_gpu_buffer(name)
            if client.array_buffer == name:
                client.array_buffer = 0
            if client.element_buffer == name:
                client.element_buffer = 0
            for p in client.pointers():
                if p.buffer == name:   # the arrays' bindings to it go to 0 too (GL 2.1, 2.9)
                    p.buffer = 0


def glIsBuffer(buffer):
    ctx = changing("glIsBuffer", NOTHING)
    return int(bool(ctx) and int(buffer) in _client(ctx).buffers)


# --- the client attribute stack ---------------------------------------------------------------------

MAX_CLIENT_ATTRIB_STACK_DEPTH = 16   # Mesa's


def _copy_pointer(p):
    q = ArrayPointer(p.size)
    for name in ArrayPointer.__slots__:
        setattr(q, name, getattr(p, name))
    return q


def glPushClientAttrib(mask):
    """Save the pixel-store state (GL_CLIENT_PIXEL_STORE_BIT) and the vertex arrays
    (GL_CLIENT_VERTEX_ARRAY_BIT: pointers, enables, the client-active unit, the array and element
    buffer bindings)."""
    import copy

    ctx = changing("glPushClientAttrib", NOTHING)
    if not ctx:
        return
    stack = ctx.__dict__.setdefault("client_attrib_stack", [])
    if len(stack) >= MAX_CLIENT_ATTRIB_STACK_DEPTH:
        return record(ctx, c.GL_STACK_OVERFLOW, "glPushClientAttrib",
                      f"the client attribute stack holds {MAX_CLIENT_ATTRIB_STACK_DEPTH} entries")
    mask, saved = int(mask), {}
    if mask & c.GL_CLIENT_PIXEL_STORE_BIT:
        saved["pixel"] = (copy.copy(ctx.unpack), copy.copy(ctx.pack))
    if mask & c.GL_CLIENT_VERTEX_ARRAY_BIT:
        client = _client(ctx)
        saved["arrays"] = ({k: _copy_pointer(p) for k, p in client.arrays.items()},
                           [_copy_pointer(p) for p in client.texcoords], ctx.state.texture.client_active,
                           client.array_buffer, [_copy_pointer(p) for p in client.generic], client.element_buffer)
    stack.append(saved)


def glPopClientAttrib():
    ctx = changing("glPopClientAttrib", NOTHING)
    if not ctx:
        return
    stack = ctx.__dict__.setdefault("client_attrib_stack", [])
    if not stack:
        return record(ctx, c.GL_STACK_UNDERFLOW, "glPopClientAttrib", "the client attribute stack is empty")
    saved = stack.pop()
    if "pixel" in saved:
        ctx.unpack, ctx.pack = saved["pixel"]
    if "arrays" in saved:
        client = _client(ctx)
        (client.arrays, client.texcoords, ctx.state.texture.client_active, client.array_buffer,
         client.generic, client.element_buffer) = saved["arrays"]
        for p in client.pointers():
            if p.buffer and p.buffer not in client.buffers:   # deleted since the push: the arrays'
                p.buffer = 0                                  # bindings to it went with it
        for field in ("array_buffer", "element_buffer"):   # ... and a target's binding to it is bound
            name = getattr(client, field)                   # again, as glBindBuffer makes a new one (Mesa)
            if name and name not in client.buffers:
                client.buffers[name] = bytearray()
                client.versions[name] = next(_VERSIONS)


__all__ = [n for n in globals() if n.startswith("gl")]
