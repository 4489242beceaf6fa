"""Client pixel data as GL 1.x reads it: unpacking (alignment, row length, skips), the size check,
and the conversion of every format and type to RGBA floats, with Mesa's rounding.

GL's pixel transfer (GL 1.5, 3.6) turns client components into floats (unsigned types c / max,
signed types max(c / max, -1) as Mesa does), expands the client format to RGBA (LUMINANCE to
L, L, L, 1 ...), clamps to [0, 1], and keeps the components of the internal base format.
"""
import numpy as np

from . import constants as c

TYPE_DTYPES = {c.GL_UNSIGNED_BYTE: np.uint8, c.GL_BYTE: np.int8, c.GL_UNSIGNED_SHORT: np.uint16,
               c.GL_SHORT: np.int16, c.GL_UNSIGNED_INT: np.uint32, c.GL_INT: np.int32, c.GL_FLOAT: np.float32}

# client format -> number of components, and how each lands in RGBA (index into the components or
# a constant)
FORMAT_LAYOUT = {
    c.GL_RED: (1, (0, "0", "0", "1")), c.GL_GREEN: (1, ("0", 0, "0", "1")), c.GL_BLUE: (1, ("0", "0", 0, "1")),
    c.GL_ALPHA: (1, ("0", "0", "0", 0)), c.GL_LUMINANCE: (1, (0, 0, 0, "1")),
    c.GL_LUMINANCE_ALPHA: (2, (0, 0, 0, 1)), c.GL_RGB: (3, (0, 1, 2, "1")), c.GL_BGR: (3, (2, 1, 0, "1")),
    c.GL_RGBA: (4, (0, 1, 2, 3)), c.GL_BGRA: (4, (2, 1, 0, 3)),
}


class UnpackState:
    """glPixelStore's GL_UNPACK_* (and GL_PACK_*) values."""

    def __init__(self):
        self.alignment = 4
        self.row_length = 0
        self.skip_pixels = 0
        self.skip_rows = 0
        self.image_height = 0
        self.skip_images = 0
        self.swap_bytes = False
        self.lsb_first = False

    def copy(self):
        new = UnpackState()
        new.__dict__.update(self.__dict__)
        return new


def layout(unpack, width, height, depth, fmt, gl_type):
    """(bytes per row, bytes per image, offset of the first pixel, bytes needed) of an image."""
    comps = FORMAT_LAYOUT[fmt][0]
    size = np.dtype(TYPE_DTYPES[gl_type]).itemsize
    group = comps * size
    row_pixels = unpack.row_length or width
    a = unpack.alignment
    row = row_pixels * group if size >= a else a * -(-(row_pixels * group) // a)
    rows_per_image = unpack.image_height or height
    image = row * rows_per_image
    offset = unpack.skip_images * image + unpack.skip_rows * row + unpack.skip_pixels * group
    needed = 0
    if width and height and depth:
        needed = offset + (depth - 1) * image + (height - 1) * row + width * group
    return row, image, offset, needed


def as_bytes(data, gl_type):
    """The client's data as bytes, as PyOpenGL hands it to GL: bytes-likes as they are, arrays and
    sequences converted to the array type of ``gl_type``."""
    if isinstance(data, (bytes, bytearray, memoryview)):
        return bytes(data)
    array = np.asarray(data)
    if array.dtype == object:
        raise TypeError(f"pixel data must be numbers, bytes or an array, got {type(data).__name__}")
    return np.ascontiguousarray(array.astype(TYPE_DTYPES[gl_type], copy=False)).tobytes()


def unpack_image(raw, unpack, width, height, depth, fmt, gl_type):
    """The client components as an array of shape (depth, height, width, components)."""
    row, image, offset, _ = layout(unpack, width, height, depth, fmt, gl_type)
    comps = FORMAT_LAYOUT[fmt][0]
    dtype = np.dtype(TYPE_DTYPES[gl_type])
    if unpack.swap_bytes:
        dtype = dtype.newbyteorder()
    buf = np.frombuffer(raw, dtype=np.uint8)
    out = np.empty((depth, height, width * comps * dtype.itemsize), np.uint8)
    for z in range(depth):
        for y in range(height):
            start = offset + z * image + y * row
            out[z, y] = buf[start:start + width * comps * dtype.itemsize]
    return out.view(dtype).reshape(depth, height, width, comps)


def to_float(components, gl_type):
    """GL's conversion of client components to floats (Mesa: signed types as SNORM)."""
    if gl_type == c.GL_FLOAT:
        return components.astype(np.float32)
    info = np.iinfo(TYPE_DTYPES[gl_type])
    values = components.astype(np.float64)
    if info.min < 0:
        return np.maximum(values / info.max, -1.0).astype(np.float32)
    return (values / info.max).astype(np.float32)


def to_rgba(components, fmt):
    """Client components (..., n) as RGBA floats (..., 4), as GL's format expansion says."""
    mapping = FORMAT_LAYOUT[fmt][1]
    out = np.empty(components.shape[:-1] + (4,), np.float32)
    for i, src in enumerate(mapping):
        out[..., i] = components[..., src] if isinstance(src, int) else float(src)
    return out


def float_to_unorm(values, bits):
    """Mesa's float -> unorm conversion: clamp, scale in float32, round half to even."""
    scale = np.float32((1 << bits) - 1)
    return np.rint(np.clip(values, 0.0, 1.0).astype(np.float32) * scale)


# RGBA channel behind each component of a client format, for reading images back (GL 1.5, 4.3.2:
# LUMINANCE reads R, LUMINANCE_ALPHA reads R and A)
_READ_CHANNELS = {c.GL_RED: (0,), c.GL_GREEN: (1,), c.GL_BLUE: (2,), c.GL_ALPHA: (3,), c.GL_LUMINANCE: (0,),
                  c.GL_LUMINANCE_ALPHA: (0, 3), c.GL_RGB: (0, 1, 2), c.GL_BGR: (2, 1, 0), c.GL_RGBA: (0, 1, 2, 3),
                  c.GL_BGRA: (2, 1, 0, 3)}


def from_rgba(rgba, fmt, gl_type):
    """RGBA floats (..., 4) as client components of ``fmt`` and ``gl_type`` (flat, tightly packed)."""
    values = rgba[..., list(_READ_CHANNELS[fmt])]
    if gl_type == c.GL_FLOAT:
        return values.astype(np.float32).ravel()
    info = np.iinfo(TYPE_DTYPES[gl_type])
    scaled = np.rint(np.clip(values, -1.0 if info.min < 0 else 0.0, 1.0).astype(np.float64) * info.max)
    return scaled.astype(TYPE_DTYPES[gl_type]).ravel()
