"""Texture objects: GL 1.x internal formats stored in core-profile formats with swizzles, mip levels
defined in any order, completeness, and the sampler state applied to the GL texture.

Each legacy base format lives in the smallest core format that holds its components, and a swizzle
makes sampling return what GL 1.x returns (GL 1.5, table 3.15):

    ALPHA            R    -> (0, 0, 0, R)        LUMINANCE   R -> (R, R, R, 1)
    LUMINANCE_ALPHA  RG   -> (R, R, R, G)        INTENSITY   R -> (R, R, R, R)
    RGB              RGBA -> (R, G, B, 1)        RGBA        identity

Sized formats keep the precision Mesa gives them (GL_RGB5 is 5 bits a channel, GL_R3_G3_B2 3-3-2 ...):
values are rounded to that many bits, then stored at 8 or 16 bits.
"""
import ctypes
import os
from dataclasses import dataclass, field

import numpy as np

from . import constants as c
from .pixels import FORMAT_LAYOUT, components, replicate_bits, to_float

_ZERO, _ONE = c.GL_ZERO, c.GL_ONE
_R, _G, _B, _A = c.GL_RED, c.GL_GREEN, c.GL_BLUE, c.GL_ALPHA

# base format -> (components stored, swizzle, which RGBA channels it keeps)
BASE_FORMATS = {
    c.GL_ALPHA: (1, (_ZERO, _ZERO, _ZERO, _R), (3,)),
    c.GL_LUMINANCE: (1, (_R, _R, _R, _ONE), (0,)),
    c.GL_LUMINANCE_ALPHA: (2, (_R, _R, _R, _G), (0, 3)),
    c.GL_INTENSITY: (1, (_R, _R, _R, _R), (0,)),
    c.GL_RGB: (4, (_R, _G, _B, _ONE), (0, 1, 2, 3)),
    c.GL_RGBA: (4, (_R, _G, _B, _A), (0, 1, 2, 3)),
}


def stored_border_color(rgba, keep):
    """The border colour for the core texture: GL 1.x takes from it the components the base format
    keeps (an ALPHA texture's border is its alpha), which are stored in R (and G), and the swizzle
    then applies to the border as to any texel."""
    stored = [rgba[k] for k in keep]
    return tuple(stored + [0.0] * (4 - len(stored)))


def _sized(base, *bits):
    return base, bits


# internal format -> (base format, bits of each kept component as Mesa stores them)
INTERNAL_FORMATS = {
    1: _sized(c.GL_LUMINANCE, 8), 2: _sized(c.GL_LUMINANCE_ALPHA, 8, 8), 3: _sized(c.GL_RGB, 8, 8, 8, 8),
    4: _sized(c.GL_RGBA, 8, 8, 8, 8),
    c.GL_ALPHA: _sized(c.GL_ALPHA, 8), c.GL_LUMINANCE: _sized(c.GL_LUMINANCE, 8),
    c.GL_LUMINANCE_ALPHA: _sized(c.GL_LUMINANCE_ALPHA, 8, 8), c.GL_INTENSITY: _sized(c.GL_INTENSITY, 8),
    c.GL_RGB: _sized(c.GL_RGB, 8, 8, 8, 8), c.GL_RGBA: _sized(c.GL_RGBA, 8, 8, 8, 8),
    c.GL_ALPHA4: _sized(c.GL_ALPHA, 8), c.GL_ALPHA8: _sized(c.GL_ALPHA, 8), c.GL_ALPHA12: _sized(c.GL_ALPHA, 16),
    c.GL_ALPHA16: _sized(c.GL_ALPHA, 16),
    c.GL_LUMINANCE4: _sized(c.GL_LUMINANCE, 8), c.GL_LUMINANCE8: _sized(c.GL_LUMINANCE, 8),
    c.GL_LUMINANCE12: _sized(c.GL_LUMINANCE, 16), c.GL_LUMINANCE16: _sized(c.GL_LUMINANCE, 16),
    c.GL_LUMINANCE4_ALPHA4: _sized(c.GL_LUMINANCE_ALPHA, 4, 4),
    c.GL_LUMINANCE6_ALPHA2: _sized(c.GL_LUMINANCE_ALPHA, 8, 8),
    c.GL_LUMINANCE8_ALPHA8: _sized(c.GL_LUMINANCE_ALPHA, 8, 8),
    c.GL_LUMINANCE12_ALPHA4: _sized(c.GL_LUMINANCE_ALPHA, 16, 16),
    c.GL_LUMINANCE12_ALPHA12: _sized(c.GL_LUMINANCE_ALPHA, 16, 16),
    c.GL_LUMINANCE16_ALPHA16: _sized(c.GL_LUMINANCE_ALPHA, 16, 16),
    c.GL_INTENSITY4: _sized(c.GL_INTENSITY, 8), c.GL_INTENSITY8: _sized(c.GL_INTENSITY, 8),
    c.GL_INTENSITY12: _sized(c.GL_INTENSITY, 16), c.GL_INTENSITY16: _sized(c.GL_INTENSITY, 16),
    c.GL_R3_G3_B2: _sized(c.GL_RGB, 3, 3, 2, 8), c.GL_RGB4: _sized(c.GL_RGB, 4, 4, 4, 8),
    c.GL_RGB5: _sized(c.GL_RGB, 5, 5, 5, 8), c.GL_RGB8: _sized(c.GL_RGB, 8, 8, 8, 8),
    c.GL_RGB10: _sized(c.GL_RGB, 10, 10, 10, 16), c.GL_RGB12: _sized(c.GL_RGB, 16, 16, 16, 16),
    c.GL_RGB16: _sized(c.GL_RGB, 16, 16, 16, 16),
    c.GL_RGBA2: _sized(c.GL_RGBA, 4, 4, 4, 4), c.GL_RGBA4: _sized(c.GL_RGBA, 4, 4, 4, 4),
    c.GL_RGB5_A1: _sized(c.GL_RGBA, 5, 5, 5, 1), c.GL_RGBA8: _sized(c.GL_RGBA, 8, 8, 8, 8),
    c.GL_RGB10_A2: _sized(c.GL_RGBA, 10, 10, 10, 2), c.GL_RGBA12: _sized(c.GL_RGBA, 16, 16, 16, 16),
    c.GL_RGBA16: _sized(c.GL_RGBA, 16, 16, 16, 16),
}

_CORE_FORMATS = {  # (components, 16-bit?) -> (internal format, format, type)
    (1, False): (c.GL_R8, c.GL_RED, c.GL_UNSIGNED_BYTE), (2, False): (c.GL_RG8, c.GL_RG, c.GL_UNSIGNED_BYTE),
    (4, False): (c.GL_RGBA8, c.GL_RGBA, c.GL_UNSIGNED_BYTE),
    (1, True): (c.GL_R16, c.GL_RED, c.GL_UNSIGNED_SHORT), (2, True): (c.GL_RG16, c.GL_RG, c.GL_UNSIGNED_SHORT),
    (4, True): (c.GL_RGBA16, c.GL_RGBA, c.GL_UNSIGNED_SHORT),
}

_MAX_PENDING_ERRORS = 16   # GL keeps one flag per error kind: a few reads clear them all
CUBE_FACES = tuple(c.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i for i in range(6))
MIPMAP_FILTERS = (c.GL_NEAREST_MIPMAP_NEAREST, c.GL_LINEAR_MIPMAP_NEAREST, c.GL_NEAREST_MIPMAP_LINEAR,
                  c.GL_LINEAR_MIPMAP_LINEAR)


def core_format(internal):
    """The core (internal format, format, type) that holds the texels of ``internal``."""
    base, bits = INTERNAL_FORMATS[internal]
    return _CORE_FORMATS[BASE_FORMATS[base][0], max(bits) > 8]


def stored_size(internal, width, height, depth):
    """Bytes of the stored texels of a width x height x depth image of ``internal``."""
    base, bits = INTERNAL_FORMATS[internal]
    return width * height * depth * BASE_FORMATS[base][0] * (2 if max(bits) > 8 else 1)


def available_memory():
    """Bytes of memory the system can still give (Linux's MemAvailable, else the free pages)."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return float("inf")


def stored_sources(fmt, internal):
    """Where each stored component of ``internal`` comes from in client data of format ``fmt``: the
    index of a client component, or "0" / "1" for a constant of GL's format expansion (GL 1.5,
    3.6.5; the alpha of an RGB base format is 1)."""
    base = INTERNAL_FORMATS[internal][0]
    mapping = FORMAT_LAYOUT[fmt][1]
    sources = [mapping[k] for k in BASE_FORMATS[base][2]]
    if base == c.GL_RGB:
        sources[3] = "1"
    return tuple(sources)


class ChunkBuffers:
    """Arrays that the chunks of one upload reuse: numpy's fresh arrays of a few MiB are mapped anew
    and faulted in page by page for every chunk (measured: five times the arithmetic's own cost)."""

    def __init__(self):
        self.arrays = {}

    def get(self, name, shape, dtype):
        size = int(np.prod(shape))
        array = self.arrays.get(name)
        if array is None or array.size < size or array.dtype != dtype:
            array = self.arrays[name] = np.empty(size, dtype)
        return array[:size].reshape(shape)


def pick(values, sources, one, buffers=None):
    """The components ``sources`` names of ``values`` (..., n), constants "1" as ``one``: ``values``
    itself (no copy) where the sources are its components in order, else one array of ``buffers``."""
    if sources == tuple(range(values.shape[-1])):
        return values
    out = (buffers or ChunkBuffers()).get("picked", values.shape[:-1] + (len(sources),), values.dtype)
    for i, source in enumerate(sources):
        out[..., i] = values[..., source] if isinstance(source, int) else (one if source == "1" else 0)
    return out


def quantize(values, internal, buffers=None):
    """Float32 components (..., stored components), clamped to [0, 1], as the stored texels of
    ``internal`` (an array of ``buffers``): rounded to the bits Mesa keeps, as float_to_unorm rounds,
    then widened to the 8 or 16 bits stored by repeating them."""
    buffers = buffers or ChunkBuffers()
    bits = INTERNAL_FORMATS[internal][1]
    full = 16 if max(bits) > 8 else 8
    bits = bits[: values.shape[-1]]
    scales = {(1 << b) - 1 for b in bits}
    scale = np.float32(scales.pop()) if len(scales) == 1 else np.array([(1 << b) - 1 for b in bits], np.float32)
    floats = buffers.get("floats", values.shape, np.float32)
    np.clip(values, 0.0, 1.0, out=floats)
    np.multiply(floats, scale, out=floats)
    np.rint(floats, out=floats)
    unorm = buffers.get("unorm", values.shape, np.uint32)
    np.copyto(unorm, floats, casting="unsafe")
    for i, b in enumerate(bits):
        if b != full:
            unorm[..., i] = replicate_bits(unorm[..., i], b, full)
    texels = buffers.get("texels", values.shape, np.uint16 if full == 16 else np.uint8)
    np.copyto(texels, unorm, casting="unsafe")
    return texels


def store(rgba, internal):
    """RGBA floats (..., 4) as the stored texels of ``internal``."""
    buffers = ChunkBuffers()
    return quantize(pick(rgba, stored_sources(c.GL_RGBA, internal), 1.0, buffers), internal, buffers)


def direct_sources(fmt, gl_type, internal):
    """``stored_sources`` where the client's bytes are the stored texels unchanged (GL_UNSIGNED_BYTE
    data, 8 bits a component stored: c / 255 rounds back to c), else None (the data is converted)."""
    if gl_type != c.GL_UNSIGNED_BYTE or any(b != 8 for b in INTERNAL_FORMATS[internal][1]):
        return None
    return stored_sources(fmt, internal)


def converted_texels(elements, fmt, gl_type, internal, buffers=None):
    """Client elements (..., n) through GL's pixel transfer (floats) as stored texels."""
    buffers = buffers or ChunkBuffers()
    floats = to_float(components(elements, gl_type), gl_type)
    return quantize(pick(floats, stored_sources(fmt, internal), 1.0, buffers), internal, buffers)


# texels converted at a time: their float32 and uint32 buffers stay 2 MiB each, whatever the image's size
CONVERTED_CHUNK = 1 << 17
# bytes copied at a time where the client layout differs from the stored one
DIRECT_CHUNK = 1 << 22


def texel_chunks(elements, fmt, gl_type, internal):
    """The stored texels of client elements (depth, height, width, n), as ((z, y), texels) boxes of
    whole rows, each bounded in size so that no conversion holds the whole image twice over.  A box's
    texels are valid until the next box is made (they share buffers): give them to GL in between."""
    sources = direct_sources(fmt, gl_type, internal)
    if sources == tuple(range(elements.shape[-1])) and elements.flags.c_contiguous:
        yield (0, 0), elements    # the client's array is the image as GL stores it: no copy at all
        return
    depth, height, width = elements.shape[:3]
    budget = DIRECT_CHUNK // max(len(sources), 1) if sources is not None else CONVERTED_CHUNK
    buffers = ChunkBuffers()
    for z0, z1, y0, y1 in row_boxes(depth, height, width, budget):
        part = elements[z0:z1, y0:y1]
        yield (z0, y0), (pick(part, sources, 255, buffers) if sources is not None
                         else converted_texels(part, fmt, gl_type, internal, buffers))


def row_boxes(depth, height, width, budget):
    """(z0, z1, y0, y1) boxes of whole rows covering the image, each of at most ``budget`` texels
    (or one row, where a row is longer): whole slices together where a slice fits."""
    slice_texels = max(height * width, 1)
    if slice_texels <= budget:
        step = budget // slice_texels
        for z in range(0, depth, step):
            yield z, min(z + step, depth), 0, height
        return
    rows = max(budget // max(width, 1), 1)
    for z in range(depth):
        for y in range(0, height, rows):
            yield z, z + 1, y, min(y + rows, height)


@dataclass
class Level:
    internal: int
    width: int
    height: int
    depth: int


@dataclass
class SamplerState:
    min_filter: int = c.GL_NEAREST_MIPMAP_LINEAR
    mag_filter: int = c.GL_LINEAR
    wrap_s: int = c.GL_REPEAT
    wrap_t: int = c.GL_REPEAT
    wrap_r: int = c.GL_REPEAT
    border_color: tuple = (0.0, 0.0, 0.0, 0.0)
    base_level: int = 0
    max_level: int = 1000
    min_lod: float = -1000.0
    max_lod: float = 1000.0
    generate_mipmap: bool = False
    max_anisotropy: float = 1.0      # EXT/ARB_texture_filter_anisotropic, where the context has it


@dataclass
class TextureObject:
    name: int
    target: int = 0                                   # fixed by the first glBindTexture
    levels: dict = field(default_factory=dict)       # (face target, level) -> Level
    sampler: SamplerState = field(default_factory=SamplerState)
    gl_name: int = 0
    applied: dict = field(default_factory=dict)      # sampler values last given to GL

    @property
    def faces(self):
        return CUBE_FACES if self.target == c.GL_TEXTURE_CUBE_MAP else (self.target,)

    def base(self):
        face = CUBE_FACES[0] if self.target == c.GL_TEXTURE_CUBE_MAP else self.target
        return self.levels.get((face, self.sampler.base_level))

    def base_format(self):
        level = self.base()
        return INTERNAL_FORMATS[level.internal][0] if level else None

    def complete(self):
        """GL 1.5, 3.8.10: is the texture usable with its current filters?"""
        s = self.sampler
        first = self.base()
        if first is None or 0 in (first.width, first.height, first.depth) or s.base_level > s.max_level:
            return False
        for face in self.faces:
            level = self.levels.get((face, s.base_level))
            if level is not first and level != first:
                return False
        if self.target == c.GL_TEXTURE_CUBE_MAP and first.width != first.height:
            return False
        if s.min_filter not in MIPMAP_FILTERS:
            return True
        w, h, d = first.width, first.height, first.depth
        lvl = s.base_level
        while (w, h, d) != (1, 1, 1) and lvl < s.max_level:
            w, h, d = max(w // 2, 1), max(h // 2, 1), max(d // 2, 1)
            lvl += 1
            for face in self.faces:
                if self.levels.get((face, lvl)) != Level(first.internal, w, h, d):
                    return False
        return True


class TextureStore:
    """The texture objects of a context, and their GL textures."""

    def __init__(self, raw):
        self.raw = raw
        self.objects = {}       # name -> TextureObject (0 holds one default object per target)
        self.defaults = {}
        self.next_name = 1

    def default(self, target):
        tex = self.defaults.get(target)
        if tex is None:
            tex = self.defaults[target] = TextureObject(0, target)
        return tex

    def gen(self, n):
        names = list(range(self.next_name, self.next_name + n))
        self.next_name += n
        for name in names:
            self.objects[name] = TextureObject(name)
        return names

    def gl_texture(self, tex):
        if not tex.gl_name:
            name = ctypes.c_uint()
            self.raw.glGenTextures(1, ctypes.byref(name))
            tex.gl_name = name.value
            tex.applied.clear()
        return tex.gl_name

    def delete(self, tex):
        if tex.gl_name:
            self.raw.glDeleteTextures(1, ctypes.byref(ctypes.c_uint(tex.gl_name)))
            tex.gl_name = 0

    def define(self, tex, face, level, internal, width, height, depth):
        """Give GL the storage of one image, its texels undefined until written (GL's NULL data);
        False when GL is out of memory for it, which leaves GL's texture as it was."""
        raw = self.raw
        core_internal, fmt, gl_type = core_format(internal)
        target = tex.target
        raw.glBindTexture(target, self.gl_texture(tex))
        for _ in range(_MAX_PENDING_ERRORS):   # errors left by earlier calls are not this one's
            if raw.glGetError() == c.GL_NO_ERROR:
                break
        if target == c.GL_TEXTURE_1D:
            raw.glTexImage1D(target, level, core_internal, width, 0, fmt, gl_type, None)
        elif target == c.GL_TEXTURE_3D:
            raw.glTexImage3D(target, level, core_internal, width, height, depth, 0, fmt, gl_type, None)
        else:
            raw.glTexImage2D(face, level, core_internal, width, height, 0, fmt, gl_type, None)
        tex.applied.pop("swizzle", None)
        return raw.glGetError() != c.GL_OUT_OF_MEMORY

    def write(self, tex, face, level, internal, texels, offset=(0, 0, 0)):
        """Give GL stored texels (depth, height, width, components) at ``offset`` (x, y, z)."""
        raw = self.raw
        _, fmt, gl_type = core_format(internal)
        target = tex.target
        raw.glBindTexture(target, self.gl_texture(tex))
        raw.glPixelStorei(c.GL_UNPACK_ALIGNMENT, 1)
        d, h, w = texels.shape[:3]
        ptr = np.ascontiguousarray(texels).ctypes.data
        x, y, z = offset
        if target == c.GL_TEXTURE_1D:
            raw.glTexSubImage1D(target, level, x, w, fmt, gl_type, ptr)
        elif target == c.GL_TEXTURE_3D:
            raw.glTexSubImage3D(target, level, x, y, z, w, h, d, fmt, gl_type, ptr)
        else:
            raw.glTexSubImage2D(face, level, x, y, w, h, fmt, gl_type, ptr)

    def stored_bits(self, info):
        """Bits per stored component of an image: 16 for formats wider than 8 bits, else 8."""
        return 16 if max(INTERNAL_FORMATS[info.internal][1]) > 8 else 8

    def read(self, tex, face, level):
        """The stored texels of one image as RGBA floats (depth, height, width, 4), as glGetTexImage
        sees them: luminance and intensity in R with G = B = 0, a missing alpha 1."""
        info = tex.levels[face, level]
        base, bits = INTERNAL_FORMATS[info.internal]
        comps = BASE_FORMATS[base][0]
        wide = max(bits) > 8
        _, fmt, gl_type = _CORE_FORMATS[comps, wide]
        out = np.empty((info.depth, info.height, info.width, comps), np.uint16 if wide else np.uint8)
        self.raw.glBindTexture(tex.target, self.gl_texture(tex))
        self.raw.glPixelStorei(c.GL_PACK_ALIGNMENT, 1)
        self.raw.glGetTexImage(face, level, fmt, gl_type, out.ctypes.data)
        values = out.astype(np.float32) / (65535.0 if wide else 255.0)
        rgba = np.zeros(values.shape[:3] + (4,), np.float32)
        rgba[..., 3] = 1.0
        for channel, i in zip(BASE_FORMATS[base][2], range(comps)):
            rgba[..., channel] = values[..., i]
        if base == c.GL_RGB:
            rgba[..., 3] = 1.0
        return rgba

    def apply_sampler(self, tex, wraps):
        """Bring GL's copy of the sampler state (and the base format's swizzle) up to date.
        ``wraps`` are the core-profile wrap modes (GL_CLAMP is emulated, see the shader)."""
        raw, s = self.raw, tex.sampler
        target = tex.target
        wanted = {
            c.GL_TEXTURE_MIN_FILTER: s.min_filter, c.GL_TEXTURE_MAG_FILTER: s.mag_filter,
            c.GL_TEXTURE_WRAP_S: wraps[0], c.GL_TEXTURE_WRAP_T: wraps[1], c.GL_TEXTURE_WRAP_R: wraps[2],
            c.GL_TEXTURE_BASE_LEVEL: s.base_level, c.GL_TEXTURE_MAX_LEVEL: s.max_level,
        }
        for pname, value in wanted.items():
            if tex.applied.get(pname) != value:
                raw.glTexParameteri(target, pname, value)
                tex.applied[pname] = value
        for pname, value in ((c.GL_TEXTURE_MIN_LOD, s.min_lod), (c.GL_TEXTURE_MAX_LOD, s.max_lod),
                             (c.GL_TEXTURE_MAX_ANISOTROPY, s.max_anisotropy)):
            if tex.applied.get(pname, 1.0 if pname == c.GL_TEXTURE_MAX_ANISOTROPY else None) != value:
                raw.glTexParameterf(target, pname, value)
                tex.applied[pname] = value
        _comps, swizzle, keep = BASE_FORMATS[tex.base_format()]
        border = stored_border_color(s.border_color, keep)
        if tex.applied.get("border") != border:
            raw.glTexParameterfv(target, c.GL_TEXTURE_BORDER_COLOR, (ctypes.c_float * 4)(*border))
            tex.applied["border"] = border
        if tex.applied.get("swizzle") != swizzle:
            raw.glTexParameteriv(target, c.GL_TEXTURE_SWIZZLE_RGBA, (ctypes.c_int * 4)(*swizzle))
            tex.applied["swizzle"] = swizzle
