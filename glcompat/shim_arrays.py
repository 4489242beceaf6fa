"""``OpenGL.arrays`` of the PyOpenGL shim: ArrayDatatype and the typed array classes (GLfloatArray
...) over numpy, and ``OpenGL.arrays.vbo.VBO``, a buffer object that a pointer call takes as its
offset once bound (``glVertexPointer(3, GL_FLOAT, 24, vbo)``, ``vbo + 12``)."""
import ctypes

import numpy as np

from . import constants as c

DTYPES = {c.GL_BYTE: np.int8, c.GL_UNSIGNED_BYTE: np.uint8, c.GL_SHORT: np.int16, c.GL_UNSIGNED_SHORT: np.uint16,
          c.GL_INT: np.int32, c.GL_UNSIGNED_INT: np.uint32, c.GL_FLOAT: np.float32, c.GL_DOUBLE: np.float64}


class ArrayDatatype:
    """PyOpenGL's array helpers on numpy arrays; the subclasses fix the element type."""
    typeConstant = None

    @classmethod
    def _dtype(cls, typeCode=None):
        code = typeCode if typeCode is not None else cls.typeConstant
        return DTYPES.get(code)

    @classmethod
    def asArray(cls, value, typeCode=None):
        return np.ascontiguousarray(value, dtype=cls._dtype(typeCode))

    @classmethod
    def zeros(cls, dims, typeCode=None):
        return np.zeros(dims, dtype=cls._dtype(typeCode) or np.float64)

    @classmethod
    def arraySize(cls, value, typeCode=None):
        return int(np.asarray(value).size)

    @classmethod
    def arrayByteCount(cls, value):
        return int(cls.asArray(value).nbytes)

    @classmethod
    def dimensions(cls, value):
        return tuple(np.asarray(value).shape)

    @classmethod
    def unitSize(cls, value, typeCode=None):
        shape = np.asarray(value).shape
        return shape[-1] if shape else 1

    @classmethod
    def dataPointer(cls, value):
        return int(cls.asArray(value).ctypes.data)

    @classmethod
    def voidDataPointer(cls, value):
        return ctypes.c_void_p(cls.dataPointer(value))


def _typed(name, constant):
    return type(name, (ArrayDatatype,), {"typeConstant": constant})


ARRAY_TYPES = {f"GL{kind}Array": _typed(f"GL{kind}Array", constant) for kind, constant in (
    ("byte", c.GL_BYTE), ("ubyte", c.GL_UNSIGNED_BYTE), ("short", c.GL_SHORT), ("ushort", c.GL_UNSIGNED_SHORT),
    ("int", c.GL_INT), ("uint", c.GL_UNSIGNED_INT), ("float", c.GL_FLOAT), ("double", c.GL_DOUBLE),
    ("enum", c.GL_UNSIGNED_INT), ("sizei", c.GL_INT), ("boolean", c.GL_UNSIGNED_BYTE))}


class VBOOffset:
    """An offset into a bound VBO, as ``vbo + 12`` makes it: a pointer call takes it as the offset."""

    def __init__(self, vbo, offset):
        self.vbo, self.offset = vbo, int(offset)

    @property
    def __glcompat_buffer_offset__(self):
        return self.offset

    def __add__(self, other):
        return VBOOffset(self.vbo, self.offset + int(other))


class VBO:
    """PyOpenGL's ``OpenGL.arrays.vbo.VBO``: ``data`` uploaded to a buffer object on the first
    ``bind()`` (and again after ``set_array``), bound to ``target``; passed to a pointer call while
    bound, it is offset 0, and ``vbo + n`` offset n."""

    def __init__(self, data, usage="GL_DYNAMIC_DRAW", target="GL_ARRAY_BUFFER", size=None):
        from . import gl

        self.usage = getattr(gl, usage) if isinstance(usage, str) else int(usage)
        self.target = getattr(gl, target) if isinstance(target, str) else int(target)
        self.buffer, self.size = None, size
        self.set_array(data, size)

    def set_array(self, data, size=None):
        self.data = np.ascontiguousarray(data)
        self.size = size if size is not None else self.data.nbytes
        self.dirty = True

    def __len__(self):
        return len(self.data)

    def __int__(self):
        """The buffer object's name (made on first use), as PyOpenGL's VBO gives it."""
        return self.create_buffers()

    def __setitem__(self, index, value):
        """Change part of the data; the buffer takes it at the next bind()."""
        self.data[index] = value
        self.dirty = True

    def create_buffers(self):
        from . import gl

        if self.buffer is None:
            self.buffer = int(gl.glGenBuffers(1))
        return self.buffer

    def copy_data(self):
        from . import gl

        gl.glBufferData(self.target, self.size, self.data, self.usage)
        self.dirty = False

    def bind(self):
        from . import gl

        self.create_buffers()
        gl.glBindBuffer(self.target, self.buffer)
        if self.dirty:
            self.copy_data()

    def unbind(self):
        from . import gl

        gl.glBindBuffer(self.target, 0)

    def delete(self):
        from . import gl

        if self.buffer is not None:
            gl.glDeleteBuffers(1, [self.buffer])
            self.buffer = None

    __enter__ = bind

    def __exit__(self, *exc):
        self.unbind()

    @property
    def __glcompat_buffer_offset__(self):
        return 0

    def __add__(self, other):
        return VBOOffset(self, int(other))
