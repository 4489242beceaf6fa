"""Client pixel data as GL 1.x reads it: unpacking (alignment, row length, skips) as views into the
client's bytes, the size check, and the conversion of every type to floats, with Mesa's rounding.

GL's pixel transfer (GL 1.5, 3.6) turns client components into floats (unsigned types c / max,
signed types max(c / max, -1) as Mesa does), expands the client format to RGBA (LUMINANCE to
L, L, L, 1 ...: FORMAT_LAYOUT), clamps to [0, 1], and keeps the components of the internal base
format (``textures.stored_sources`` does the expansion and the keeping in one step).
"""
import numpy as np

from . import constants as c

TYPE_DTYPES = {c.GL_UNSIGNED_BYTE: np.uint8, c.GL_BYTE: np.int8, c.GL_UNSIGNED_SHORT: np.uint16,
               c.GL_SHORT: np.int16, c.GL_UNSIGNED_INT: np.uint32, c.GL_INT: np.int32, c.GL_FLOAT: np.float32}

# GL 1.2's packed types (GL 1.5, 3.6.4 and table 3.8): one element of the type per pixel holds all
# its components, in the client format's order, with these sizes in bits; the first component is
# in the most significant bits, for the _REV types in the least significant ones.
PACKED_TYPES = {
    c.GL_UNSIGNED_BYTE_3_3_2: (np.uint8, (3, 3, 2), False),
    c.GL_UNSIGNED_BYTE_2_3_3_REV: (np.uint8, (3, 3, 2), True),
    c.GL_UNSIGNED_SHORT_5_6_5: (np.uint16, (5, 6, 5), False),
    c.GL_UNSIGNED_SHORT_5_6_5_REV: (np.uint16, (5, 6, 5), True),
    c.GL_UNSIGNED_SHORT_4_4_4_4: (np.uint16, (4, 4, 4, 4), False),
    c.GL_UNSIGNED_SHORT_4_4_4_4_REV: (np.uint16, (4, 4, 4, 4), True),
    c.GL_UNSIGNED_SHORT_5_5_5_1: (np.uint16, (5, 5, 5, 1), False),
    c.GL_UNSIGNED_SHORT_1_5_5_5_REV: (np.uint16, (5, 5, 5, 1), True),
    c.GL_UNSIGNED_INT_8_8_8_8: (np.uint32, (8, 8, 8, 8), False),
    c.GL_UNSIGNED_INT_8_8_8_8_REV: (np.uint32, (8, 8, 8, 8), True),
    c.GL_UNSIGNED_INT_10_10_10_2: (np.uint32, (10, 10, 10, 2), False),
    c.GL_UNSIGNED_INT_2_10_10_10_REV: (np.uint32, (10, 10, 10, 2), True),
}
# the client formats a packed type of 3 or 4 components goes with (Mesa: no GL_BGR for 3)
PACKED_FORMATS = {3: (c.GL_RGB,), 4: (c.GL_RGBA, c.GL_BGRA)}
PIXEL_TYPES = tuple(TYPE_DTYPES) + tuple(PACKED_TYPES)


def element_dtype(gl_type):
    """The array type of one element of ``gl_type`` (a component, or a packed pixel)."""
    return np.dtype(PACKED_TYPES[gl_type][0] if gl_type in PACKED_TYPES else TYPE_DTYPES[gl_type])


def packed_format_mismatch(fmt, gl_type):
    """Why ``fmt`` cannot go with the packed ``gl_type`` (GL_INVALID_OPERATION), or None."""
    if gl_type not in PACKED_TYPES:
        return None
    allowed = PACKED_FORMATS[len(PACKED_TYPES[gl_type][1])]
    if fmt in allowed:
        return None
    from .gl_names import name_of

    names = " or ".join(name_of(f).split(" ")[0] for f in allowed)
    return f"{name_of(gl_type).split(' ')[0]} packs a {names} pixel, not {name_of(fmt).split(' ')[0]}"


def _shifts(bits, reverse):
    total = sum(bits)
    return [sum(bits[:k]) if reverse else total - sum(bits[:k + 1]) for k in range(len(bits))]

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
    size = element_dtype(gl_type).itemsize
    group = size if gl_type in PACKED_TYPES else FORMAT_LAYOUT[fmt][0] * size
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


def as_buffer(data, gl_type):
    """The client's data as a flat uint8 array, as PyOpenGL hands it to GL: bytes-likes as they are, a
    str as its UTF-8 bytes (PyOpenGL's as_8_bit), arrays and sequences in the array type of
    ``gl_type``; no copy where the data already is that."""
    if isinstance(data, str):
        data = data.encode("utf-8")
    if isinstance(data, memoryview) and not data.c_contiguous:
        data = bytes(data)
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(memoryview(data).cast("B"), np.uint8)
    array = np.asarray(data)
    if array.dtype == object:
        raise TypeError(f"pixel data must be numbers, bytes or an array, got {type(data).__name__}")
    return np.ascontiguousarray(array.astype(element_dtype(gl_type), copy=False)).reshape(-1).view(np.uint8)


def client_elements(buf, unpack, width, height, depth, fmt, gl_type):
    """The client's elements as a view into the uint8 array ``buf`` (no copy), of shape
    (depth, height, width, n): n components a pixel, or for a packed type one element.  ``buf``
    must hold the bytes ``layout`` says the image needs."""
    row, image, offset, _ = layout(unpack, width, height, depth, fmt, gl_type)
    comps = 1 if gl_type in PACKED_TYPES else FORMAT_LAYOUT[fmt][0]
    dtype = element_dtype(gl_type)
    if unpack.swap_bytes:
        dtype = dtype.newbyteorder()
    if not (width and height and depth):
        return np.zeros((depth, height, width, comps), dtype)
    size = dtype.itemsize
    byte_view = np.lib.stride_tricks.as_strided(buf[offset:], shape=(depth, height, width, comps, size),
                                                strides=(image, row, comps * size, size, 1), writeable=False)
    return byte_view.view(dtype)[..., 0]


def components(elements, gl_type):
    """Client elements (..., n) as their components: packed pixels split, others as they are."""
    return _unpacked(elements[..., 0], gl_type) if gl_type in PACKED_TYPES else elements


def unpack_image(raw, unpack, width, height, depth, fmt, gl_type):
    """The client components as an array of shape (depth, height, width, components)."""
    elements = client_elements(np.frombuffer(raw, np.uint8), unpack, width, height, depth, fmt, gl_type)
    return components(np.ascontiguousarray(elements), gl_type)


def _unpacked(elements, gl_type):
    """Packed pixels split into their components, (..., components)."""
    _dtype, bits, reverse = PACKED_TYPES[gl_type]
    values = elements.astype(np.uint32)
    return np.stack([(values >> shift) & ((1 << b) - 1) for b, shift in zip(bits, _shifts(bits, reverse))], axis=-1)


def rgba_floats(components, fmt, gl_type):
    """Client components (..., n) of colour format ``fmt`` as RGBA floats, unclamped: GL's missing
    components 0 and alpha 1 (a luminance is copied to R, G and B)."""
    values = to_float(components, gl_type)
    _, layout = FORMAT_LAYOUT[fmt]
    out = np.empty(values.shape[:-1] + (4,), np.float32)
    for k, source in enumerate(layout):
        out[..., k] = float(source) if isinstance(source, str) else values[..., source]
    return out


def to_float(components, gl_type):
    """GL's conversion of client components to floats (Mesa: signed types as SNORM)."""
    if gl_type == c.GL_FLOAT:
        return components.astype(np.float32, copy=False)
    if gl_type in PACKED_TYPES:   # Mesa widens components of up to 8 bits to 8 by repeating their bits
        bits = PACKED_TYPES[gl_type][1]
        full = [8 if b <= 8 else b for b in bits]
        widened = np.stack([replicate_bits(components[..., k], b, f) for k, (b, f) in enumerate(zip(bits, full))],
                           axis=-1)
        return (widened / np.array([(1 << f) - 1 for f in full], np.float64)).astype(np.float32)
    info = np.iinfo(TYPE_DTYPES[gl_type])
    values = components.astype(np.float64)
    if info.min < 0:
        return np.maximum(values / info.max, -1.0).astype(np.float32)
    return (values / info.max).astype(np.float32)


def replicate_bits(q, bits, full):
    """A ``bits``-bit value widened to ``full`` bits by repeating its bits, as Mesa's format
    conversions do (5 bits 11100 -> 8 bits 11100111)."""
    q = np.asarray(q, np.uint32)
    out = np.zeros_like(q)
    shift = full - bits
    while shift > -bits:
        out |= (q << shift) if shift >= 0 else (q >> -shift)
        shift -= bits
    return out


def float_to_unorm(values, bits):
    """Mesa's float -> unorm conversion: clamp, scale in float32, round half to even."""
    scale = np.float32((1 << bits) - 1)
    return np.rint(np.clip(values, 0.0, 1.0).astype(np.float32) * scale)


# RGBA channel behind each component of a client format, for reading images back (GL 1.5, 4.3.2:
# LUMINANCE reads R, LUMINANCE_ALPHA reads R and A)
READ_CHANNELS = {c.GL_RED: (0,), c.GL_GREEN: (1,), c.GL_BLUE: (2,), c.GL_ALPHA: (3,), c.GL_LUMINANCE: (0,),
                  c.GL_LUMINANCE_ALPHA: (0, 3), c.GL_RGB: (0, 1, 2), c.GL_BGR: (2, 1, 0), c.GL_RGBA: (0, 1, 2, 3),
                  c.GL_BGRA: (2, 1, 0, 3)}


def from_rgba(rgba, fmt, gl_type, stored_bits=8):
    """RGBA floats (..., 4) of ``stored_bits``-bit storage as client components of ``fmt`` and
    ``gl_type`` (flat, tightly packed; one element per pixel for a packed type)."""
    values = rgba[..., list(READ_CHANNELS[fmt])]
    if gl_type in PACKED_TYPES:
        dtype, bits, reverse = PACKED_TYPES[gl_type]
        stored = float_to_unorm(values, stored_bits).astype(np.uint32)
        element = np.zeros(values.shape[:-1], np.uint32)
        for k, (b, shift) in enumerate(zip(bits, _shifts(bits, reverse))):
            # wider than stored: Mesa repeats the bits; narrower: it rounds
            part = replicate_bits(stored[..., k], stored_bits, b) if b > stored_bits \
                else float_to_unorm(values[..., k], b).astype(np.uint32)
            element |= part << np.uint32(shift)
        return element.astype(dtype).ravel()
    if gl_type == c.GL_FLOAT:
        return values.astype(np.float32).ravel()
    info = np.iinfo(TYPE_DTYPES[gl_type])
    scaled = np.rint(np.clip(values, -1.0 if info.min < 0 else 0.0, 1.0).astype(np.float64) * info.max)
    return scaled.astype(TYPE_DTYPES[gl_type]).ravel()
