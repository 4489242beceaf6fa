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
from dataclasses import dataclass, field

import numpy as np

from . import constants as c
from .pixels import float_to_unorm, replicate_bits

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

CUBE_FACES = tuple(c.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i for i in range(6))
MIPMAP_FILTERS = (c.GL_NEAREST_MIPMAP_NEAREST, c.GL_LINEAR_MIPMAP_NEAREST, c.GL_NEAREST_MIPMAP_LINEAR,
                  c.GL_LINEAR_MIPMAP_LINEAR)


def store(rgba, internal):
    """RGBA floats (..., 4) as the stored texels of ``internal``: (array, core format triple)."""
    base, bits = INTERNAL_FORMATS[internal]
    comps, _swizzle, keep = BASE_FORMATS[base]
    wide = max(bits) > 8
    values = rgba[..., list(keep)]
    if base == c.GL_RGB:
        values = values.copy()
        values[..., 3] = 1.0
    full = 16 if wide else 8
    out = np.empty(values.shape, np.uint32)
    for i, b in enumerate(bits[: values.shape[-1]]):
        out[..., i] = replicate_bits(float_to_unorm(values[..., i], b).astype(np.uint32), b, full)
    return out.astype(np.uint16 if wide else np.uint8), _CORE_FORMATS[comps, wide]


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
        return self.levels.get((self.faces[0], self.sampler.base_level))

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
            if level != first:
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

    def upload(self, tex, face, level, rgba, internal, sub=None):
        """Give GL the texels of one image (``sub`` = (x, y, z) offset for a sub-image)."""
        raw = self.raw
        texels, (core_internal, fmt, gl_type) = store(rgba, internal)
        target = tex.target
        raw.glBindTexture(target, self.gl_texture(tex))
        raw.glPixelStorei(c.GL_UNPACK_ALIGNMENT, 1)
        d, h, w = texels.shape[:3]
        ptr = np.ascontiguousarray(texels).ctypes.data
        if sub is None:
            if target == c.GL_TEXTURE_1D:
                raw.glTexImage1D(target, level, core_internal, w, 0, fmt, gl_type, ptr)
            elif target == c.GL_TEXTURE_3D:
                raw.glTexImage3D(target, level, core_internal, w, h, d, 0, fmt, gl_type, ptr)
            else:
                raw.glTexImage2D(face, level, core_internal, w, h, 0, fmt, gl_type, ptr)
        else:
            x, y, z = sub
            if target == c.GL_TEXTURE_1D:
                raw.glTexSubImage1D(target, level, x, w, fmt, gl_type, ptr)
            elif target == c.GL_TEXTURE_3D:
                raw.glTexSubImage3D(target, level, x, y, z, w, h, d, fmt, gl_type, ptr)
            else:
                raw.glTexSubImage2D(face, level, x, y, w, h, fmt, gl_type, ptr)
        tex.applied.pop("swizzle", None)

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
        for pname, value in ((c.GL_TEXTURE_MIN_LOD, s.min_lod), (c.GL_TEXTURE_MAX_LOD, s.max_lod)):
            if tex.applied.get(pname) != value:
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
