"""Texture objects and images, parameters, the texture environment, texgen, pixel storage and
texture units (GL 1.5, 3.8 and 2.11.4), checked as the spec says.

Images go through GL 1.x pixel transfer (``pixels``) into the core-profile storage of ``textures``;
the data handed in is checked against the size its width, height, format and type need.
"""
import math

import numpy as np

from .. import constants as c
from .. import pixels as px
from .. import state as st
from ..errors import record
from ..textures import (CUBE_FACES, INTERNAL_FORMATS, MIPMAP_FILTERS, Level, TextureObject, available_memory,
                        store, stored_size, texel_chunks)
from .common import (NOTHING, changing, check_enum, checked, commit, enum_name, finite_numbers, integer_query, number_array,
                     texture_unit)

MAX_SIZES = {c.GL_TEXTURE_1D: 16384, c.GL_TEXTURE_2D: 16384, c.GL_TEXTURE_3D: 2048,
             c.GL_TEXTURE_CUBE_MAP: 16384}
_DIMS = {c.GL_TEXTURE_1D: 1, c.GL_TEXTURE_2D: 2, c.GL_TEXTURE_3D: 3, c.GL_TEXTURE_CUBE_MAP: 2}
_IMAGE_TARGETS = {1: (c.GL_TEXTURE_1D,), 2: (c.GL_TEXTURE_2D,) + CUBE_FACES, 3: (c.GL_TEXTURE_3D,)}


def _unit(ctx):
    return ctx.state.texture.units[ctx.state.texture.active]


def bound(ctx, target, unit=None):
    """The texture object bound to ``target`` on ``unit`` (default: the active unit)."""
    u = ctx.state.texture.units[ctx.state.texture.active if unit is None else unit]
    name = u.bindings[target]
    return ctx.textures.objects[name] if name else ctx.textures.default(target)


def _object_target(image_target):
    return c.GL_TEXTURE_CUBE_MAP if image_target in CUBE_FACES else image_target


# --- objects ---------------------------------------------------------------------------------------

def glGenTextures(n):
    """One name as an int, several as a uint32 array (PyOpenGL returns a numpy scalar for one)."""
    ctx = changing("glGenTextures", NOTHING)
    if not ctx:
        return None
    if int(n) < 0:
        return record(ctx, c.GL_INVALID_VALUE, "glGenTextures", f"n must be >= 0, got {n}")
    names = ctx.textures.gen(int(n))
    return names[0] if int(n) == 1 else np.array(names, dtype=np.uint32)


def _signature(ctx, tex):
    """What of a bound texture the shader key sees: switching between textures alike keeps the key.
    Kept with the renderer's keys: a change of a texture's images or parameters drops them all."""
    k = ("signature", id(tex))
    signature = ctx.renderer.keys.get(k)
    if signature is None:
        s = tex.sampler
        signature = ctx.renderer.keys[k] = (tex.target, tex.base_format(), tex.complete(),
                                            c.GL_CLAMP in (s.wrap_s, s.wrap_t, s.wrap_r))
    return signature


def glBindTexture(target, texture):
    ctx = checked("glBindTexture")
    if not ctx or not check_enum(ctx, "glBindTexture", target, st.TEXTURE_TARGET_CAPS, "target"):
        return
    if _unit(ctx).bindings[int(target)] == int(texture) and (int(texture) == 0 or int(texture) in ctx.textures.objects):
        return   # redundant: the batch goes on, as in Mesa
    old = bound(ctx, target)
    before = _signature(ctx, old)
    new = ctx.textures.objects.get(int(texture)) if int(target) == c.GL_TEXTURE_2D and int(texture) else None
    after = _signature(ctx, new) if new is not None and new.target == c.GL_TEXTURE_2D else None
    # the pending primitives may go on sampling the old texture in a draw with the new one's
    if not (after == before and not before[3] and ctx.renderer.carry_texture(old, new)):
        commit(ctx, NOTHING)
    _bind(ctx, target, texture)
    if after is None:
        after = _signature(ctx, bound(ctx, target))
    if after != before:
        ctx.renderer.keys.clear()
    else:  # the key stands; only which texture is sampled changes
        ctx.renderer.keys.pop(("tex", ctx.state.texture.active), None)
        ctx.renderer.keys.pop("bound", None)


def _bind(ctx, target, texture):
    name = int(texture)
    if name:
        tex = ctx.textures.objects.get(name)
        if tex is None:  # GL 1.x: binding an unused name creates the object
            tex = ctx.textures.objects[name] = TextureObject(name)
        if tex.target and tex.target != target:
            return record(ctx, c.GL_INVALID_OPERATION, "glBindTexture",
                          f"texture {name} is a {enum_name(tex.target)}, it cannot be bound to {enum_name(target)}")
        tex.target = int(target)
    _unit(ctx).bindings[int(target)] = name


def glDeleteTextures(textures):
    """Deleting a bound texture binds 0 (the default texture) in its place, on every unit."""
    ctx = changing("glDeleteTextures")
    if not ctx:
        return
    names = np.atleast_1d(np.asarray(textures, dtype=np.int64)).ravel()
    for name in (int(n) for n in names):
        tex = ctx.textures.objects.pop(name, None) if name else None
        if tex is None:
            continue
        for unit in ctx.state.texture.units:
            for target, bound_name in unit.bindings.items():
                if bound_name == name:
                    unit.bindings[target] = 0
        ctx.textures.delete(tex)


def glIsTexture(texture):
    ctx = changing("glIsTexture", NOTHING)
    if not ctx:
        return 0
    tex = ctx.textures.objects.get(int(texture))
    return int(tex is not None and tex.target != 0)


def glAreTexturesResident(textures):
    ctx = changing("glAreTexturesResident", NOTHING)
    return ctx is not None  # every texture is resident


def glPrioritizeTextures(textures, priorities):
    """Texture priorities are hints GL lets an implementation ignore; glcompat ignores them."""
    changing("glPrioritizeTextures", NOTHING)


# --- pixel storage ---------------------------------------------------------------------------------

_STORE = {c.GL_UNPACK_ALIGNMENT: ("unpack", "alignment"), c.GL_UNPACK_ROW_LENGTH: ("unpack", "row_length"),
          c.GL_UNPACK_SKIP_PIXELS: ("unpack", "skip_pixels"), c.GL_UNPACK_SKIP_ROWS: ("unpack", "skip_rows"),
          c.GL_UNPACK_IMAGE_HEIGHT: ("unpack", "image_height"), c.GL_UNPACK_SKIP_IMAGES: ("unpack", "skip_images"),
          c.GL_UNPACK_SWAP_BYTES: ("unpack", "swap_bytes"), c.GL_UNPACK_LSB_FIRST: ("unpack", "lsb_first"),
          c.GL_PACK_ALIGNMENT: ("pack", "alignment"), c.GL_PACK_ROW_LENGTH: ("pack", "row_length"),
          c.GL_PACK_SKIP_PIXELS: ("pack", "skip_pixels"), c.GL_PACK_SKIP_ROWS: ("pack", "skip_rows"),
          c.GL_PACK_IMAGE_HEIGHT: ("pack", "image_height"), c.GL_PACK_SKIP_IMAGES: ("pack", "skip_images"),
          c.GL_PACK_SWAP_BYTES: ("pack", "swap_bytes"), c.GL_PACK_LSB_FIRST: ("pack", "lsb_first")}


def glPixelStorei(pname, param):
    ctx = checked("glPixelStorei")   # no draw depends on it: no flush
    if not ctx:
        return
    if pname not in _STORE:
        return record(ctx, c.GL_INVALID_ENUM, "glPixelStorei", f"pname {enum_name(pname)} is not a pixel-store parameter")
    which, field = _STORE[pname]
    value = int(param)
    if field == "alignment" and value not in (1, 2, 4, 8):
        return record(ctx, c.GL_INVALID_VALUE, "glPixelStorei", f"alignment must be 1, 2, 4 or 8, got {value}")
    if field not in ("swap_bytes", "lsb_first") and value < 0:
        return record(ctx, c.GL_INVALID_VALUE, "glPixelStorei", f"{enum_name(pname)} must be >= 0, got {value}")
    setattr(getattr(ctx, which), field, bool(value) if field in ("swap_bytes", "lsb_first") else value)


def glPixelStoref(pname, param):
    glPixelStorei(pname, int(round(float(param))))


# --- images ----------------------------------------------------------------------------------------

def _check_image(ctx, name, dims, target, level, internal, width, height, depth, border, fmt, gl_type):
    """The GL errors of a glTexImage call; True when it may go on."""
    if target not in _IMAGE_TARGETS[dims]:
        record(ctx, c.GL_INVALID_ENUM, name, f"target {enum_name(target)} is not a {dims}D image target")
        return False
    if internal not in INTERNAL_FORMATS:
        record(ctx, c.GL_INVALID_VALUE, name, f"internalformat {enum_name(internal)} is not a GL 1.x texture format"
               " (1-4, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA or a sized form)")
        return False
    if fmt not in px.FORMAT_LAYOUT:
        record(ctx, c.GL_INVALID_ENUM, name, f"format {enum_name(fmt)} is not a pixel format glcompat reads")
        return False
    if not _pixel_type_fits(ctx, name, fmt, gl_type):
        return False
    limit = MAX_SIZES[_object_target(target)]
    if border not in (0, 1):
        record(ctx, c.GL_INVALID_VALUE, name, f"border must be 0 or 1, got {border}")
        return False
    sizes = (width, height, depth)[:dims]
    if any(v < 0 or v > limit + 2 * border for v in sizes) or (border and any(v < 2 for v in sizes)):
        record(ctx, c.GL_INVALID_VALUE, name, f"sizes must be in 0..{limit} (+2 x border {border}), got {sizes}")
        return False
    if level < 0 or level > int(math.log2(limit)):
        record(ctx, c.GL_INVALID_VALUE, name, f"level must be in 0..{int(math.log2(limit))}, got {level}")
        return False
    if target in CUBE_FACES and width != height:
        record(ctx, c.GL_INVALID_VALUE, name, f"a cube map face must be square, got {width} x {height}")
        return False
    return True


def _pixel_type_fits(ctx, name, fmt, gl_type):
    """Is ``gl_type`` a pixel type (else GL_INVALID_ENUM) that goes with ``fmt`` (else, for a packed
    type, GL_INVALID_OPERATION)?"""
    if gl_type not in px.PIXEL_TYPES:
        record(ctx, c.GL_INVALID_ENUM, name, f"type {enum_name(gl_type)} is not one of GL_UNSIGNED_BYTE, GL_BYTE, "
               "GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT or a GL 1.2 packed type")
        return False
    mismatch = px.packed_format_mismatch(fmt, gl_type)
    if mismatch:
        record(ctx, c.GL_INVALID_OPERATION, name, mismatch)
        return False
    return True


def _size_hint(unpack, size, width, height, depth, fmt, gl_type):
    """What to change when ``size`` bytes are too few: the unpack alignment, where the data would
    fit tightly packed rows (a numpy array of the image's shape does), else the data's shape."""
    tight = unpack.copy()
    tight.alignment = 1
    row, *_ = px.layout(unpack, width, height, depth, fmt, gl_type)
    tight_row, *_, tight_needed = px.layout(tight, width, height, depth, fmt, gl_type)
    if row != tight_row and size >= tight_needed:
        return (f"rows are padded to GL_UNPACK_ALIGNMENT {unpack.alignment} ({tight_row} bytes of pixels, "
                f"{row} a row), and the data holds tightly packed rows: call "
                f"glPixelStorei(GL_UNPACK_ALIGNMENT, 1) before the upload")
    comps = () if gl_type in px.PACKED_TYPES else (px.FORMAT_LAYOUT[fmt][0],)
    shape = ((height, width) if depth == 1 else (depth, height, width)) + comps
    if row != tight_row:
        return (f"an array of shape {shape} holds it once glPixelStorei(GL_UNPACK_ALIGNMENT, 1) stops "
                f"the padding of rows to {unpack.alignment} bytes")
    return f"an array of shape {shape} holds it"


def _client_elements(ctx, name, data, width, height, depth, fmt, gl_type):
    """The client's image as a view of its elements (depth, height, width, n), or None after an
    error.  ``data`` is not None (NULL data has no elements)."""
    raw = px.as_buffer(data, gl_type)
    *_, needed = px.layout(ctx.unpack, width, height, depth, fmt, gl_type)
    if len(raw) < needed:
        record(ctx, c.GL_INVALID_VALUE, name,
               f"the data holds {len(raw)} bytes, but a {width} x {height}"
               f"{f' x {depth}' if depth > 1 else ''} {enum_name(fmt).split(' ')[0]} image of "
               f"{enum_name(gl_type).split(' ')[0]} needs {needed} bytes; "
               + _size_hint(ctx.unpack, len(raw), width, height, depth, fmt, gl_type))
        return None
    return px.client_elements(raw, ctx.unpack, width, height, depth, fmt, gl_type)


def _out_of_memory(ctx, name, internal, sizes, why):
    size = stored_size(internal, *sizes)
    record(ctx, c.GL_OUT_OF_MEMORY, name, f"a {' x '.join(map(str, sizes))} {enum_name(internal).split(' ')[0]} "
           f"image needs {size} bytes, {why}")


def _define(ctx, name, tex, target, level, internal, sizes):
    """Storage for an image in GL, or GL_OUT_OF_MEMORY (False) where it cannot be had.  The rule:
    an image larger than the memory the system has available now is refused before anything is
    allocated (the driver would need that much, and trying could swap the machine to a halt); for
    the rest the driver decides (llvmpipe refuses images over its own limit)."""
    available = available_memory()
    if stored_size(internal, *sizes) > available:
        _out_of_memory(ctx, name, internal, sizes,
                       f"more than the {available} bytes of memory available; the texture is left as it was")
        return False
    if not ctx.textures.define(tex, target, level, internal, *sizes):
        _out_of_memory(ctx, name, internal, sizes,
                       "more than the GL driver could allocate; the texture is left as it was")
        return False
    return True


def _write(ctx, name, tex, target, level, internal, elements, fmt, gl_type, offset=(0, 0, 0)):
    """Convert and give GL the client's elements, a bounded box of rows at a time; colours through
    the pixel transfer where it is not the identity (GL 2.1, 3.8.1)."""
    from . import pixeltransfer

    if pixeltransfer.colour_active(ctx) and fmt in px.FORMAT_LAYOUT:
        floats = px.rgba_floats(px.components(np.ascontiguousarray(elements), gl_type), fmt, gl_type)
        elements, fmt, gl_type = np.clip(pixeltransfer.rgba(ctx, floats), 0.0, 1.0), c.GL_RGBA, c.GL_FLOAT
    x, y, z = offset
    try:
        for (dz, dy), texels in texel_chunks(elements, fmt, gl_type, internal):
            ctx.textures.write(tex, target, level, internal, texels, (x, y + dy, z + dz))
    except MemoryError:
        _out_of_memory(ctx, name, internal, elements.shape[2::-1],
                       "more than could be allocated to convert it; its texels are left undefined, as GL's are")


def tex_image(name, dims, target, level, internal, width, height, depth, border, fmt, gl_type, data):
    ctx = changing(name)
    if not ctx:
        return
    internal, level, border = int(internal), int(level), int(border)
    width, height, depth = int(width), int(height), int(depth)
    if not _check_image(ctx, name, dims, target, level, internal, width, height, depth, border, fmt, gl_type):
        return
    elements = None
    if data is not None:
        elements = _client_elements(ctx, name, data, width, height, depth, fmt, gl_type)
        if elements is None:
            return
    if border:  # like Mesa: the border texels are dropped, the border colour is the sampler's
        inner = tuple(slice(1, -1) if dims > axis else slice(None) for axis in (2, 1, 0))
        elements = None if elements is None else elements[inner]
        width, height, depth = (max(v - 2, 0) if i < dims else v for i, v in enumerate((width, height, depth)))
    tex = bound(ctx, _object_target(target))
    if tex.name == 0 and tex.target == 0:
        tex.target = _object_target(target)
    if width and height and depth:
        if not _define(ctx, name, tex, target, level, internal, (width, height, depth)):
            return
    tex.levels[target, level] = Level(internal, width, height, depth)
    if width and height and depth and elements is not None:
        _write(ctx, name, tex, target, level, internal, elements, fmt, gl_type)
    if tex.sampler.generate_mipmap and level == tex.sampler.base_level:
        generate_mipmaps(ctx, tex)


def glTexImage1D(target, level, internalformat, width, border, format, type, pixels):
    tex_image("glTexImage1D", 1, target, level, internalformat, width, 1, 1, border, format, type, pixels)


def glTexImage2D(target, level, internalformat, width, height, border, format, type, pixels):
    tex_image("glTexImage2D", 2, target, level, internalformat, width, height, 1, border, format, type, pixels)


def glTexImage3D(target, level, internalformat, width, height, depth, border, format, type, pixels):
    tex_image("glTexImage3D", 3, target, level, internalformat, width, height, depth, border, format, type, pixels)


def tex_sub_image(name, dims, target, level, offset, size, fmt, gl_type, data):
    ctx = changing(name)
    if not ctx:
        return
    if target not in _IMAGE_TARGETS[dims]:
        return record(ctx, c.GL_INVALID_ENUM, name, f"target {enum_name(target)} is not a {dims}D image target")
    if fmt not in px.FORMAT_LAYOUT:
        return record(ctx, c.GL_INVALID_ENUM, name, f"format {enum_name(fmt)} is not a pixel format glcompat reads")
    if not _pixel_type_fits(ctx, name, fmt, gl_type):
        return
    tex = bound(ctx, _object_target(target))
    info = tex.levels.get((target, int(level)))
    if info is None:
        return record(ctx, c.GL_INVALID_OPERATION, name, f"level {level} of the bound texture has no image")
    offset = [int(v) for v in offset] + [0] * (3 - len(offset))
    size = [int(v) for v in size] + [1] * (3 - len(size))
    extent = (info.width, info.height, info.depth)
    if any(o < 0 or s < 0 or o + s > e for o, s, e in zip(offset, size, extent)):
        return record(ctx, c.GL_INVALID_VALUE, name,
                      f"the region at {tuple(offset[:dims])} of size {tuple(size[:dims])} leaves the "
                      f"{'x'.join(map(str, extent[:dims]))} image")
    if data is not None:   # NULL data writes nothing, as in Mesa
        elements = _client_elements(ctx, name, data, size[0], size[1], size[2], fmt, gl_type)
        if elements is None or not all(size):
            return
        _write(ctx, name, tex, target, int(level), info.internal, elements, fmt, gl_type, tuple(offset))
    if tex.sampler.generate_mipmap and int(level) == tex.sampler.base_level:
        generate_mipmaps(ctx, tex)


def glTexSubImage1D(target, level, xoffset, width, format, type, pixels):
    tex_sub_image("glTexSubImage1D", 1, target, level, (xoffset,), (width,), format, type, pixels)


def glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, pixels):
    tex_sub_image("glTexSubImage2D", 2, target, level, (xoffset, yoffset), (width, height), format, type, pixels)


def glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels):
    tex_sub_image("glTexSubImage3D", 3, target, level, (xoffset, yoffset, zoffset), (width, height, depth),
                  format, type, pixels)


def _copy_image(ctx, name, target, level, internal, x, y, width, height):
    """An image of ``internal`` defined from the framebuffer's pixels (glCopyTexImage1D/2D)."""
    tex = bound(ctx, _object_target(target))
    if width and height and not _define(ctx, name, tex, target, level, internal, (width, height, 1)):
        return
    tex.levels[target, level] = Level(internal, width, height, 1)
    if width and height:
        ctx.textures.write(tex, target, level, internal, store(_framebuffer_rgba(ctx, x, y, width, height), internal))


def _framebuffer_rgba(ctx, x, y, width, height):
    from . import pixeltransfer

    data = ctx.read_raw(int(x), int(y), int(width), int(height), c.GL_RGBA, np.float32)
    return np.clip(pixeltransfer.rgba(ctx, data), 0.0, 1.0)[None]


def glCopyTexImage2D(target, level, internalformat, x, y, width, height, border):
    ctx = changing("glCopyTexImage2D")
    if not ctx:
        return
    if not _check_image(ctx, "glCopyTexImage2D", 2, target, int(level), int(internalformat), int(width),
                        int(height), 1, int(border), c.GL_RGBA, c.GL_FLOAT):
        return
    _copy_image(ctx, "glCopyTexImage2D", target, int(level), int(internalformat), x, y, int(width), int(height))


def glCopyTexImage1D(target, level, internalformat, x, y, width, border):
    ctx = changing("glCopyTexImage1D")
    if ctx and target != c.GL_TEXTURE_1D:
        return record(ctx, c.GL_INVALID_ENUM, "glCopyTexImage1D", f"target must be GL_TEXTURE_1D, got {enum_name(target)}")
    if ctx and _check_image(ctx, "glCopyTexImage1D", 1, target, int(level), int(internalformat), int(width), 1, 1,
                            int(border), c.GL_RGBA, c.GL_FLOAT):
        _copy_image(ctx, "glCopyTexImage1D", target, int(level), int(internalformat), x, y, int(width), 1)


def glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height):
    ctx = changing("glCopyTexSubImage2D")
    if not ctx:
        return
    tex = bound(ctx, _object_target(target))
    info = tex.levels.get((target, int(level)))
    if info is None:
        return record(ctx, c.GL_INVALID_OPERATION, "glCopyTexSubImage2D", f"level {level} has no image")
    xoffset, yoffset, width, height = (int(v) for v in (xoffset, yoffset, width, height))
    if width < 0 or height < 0:
        return record(ctx, c.GL_INVALID_VALUE, "glCopyTexSubImage2D", f"width and height must be >= 0, got {width} x {height}")
    if xoffset < 0 or yoffset < 0 or xoffset + width > info.width or yoffset + height > info.height:
        return record(ctx, c.GL_INVALID_VALUE, "glCopyTexSubImage2D", "the region leaves the texture image")
    if width and height:
        ctx.textures.write(tex, target, int(level), info.internal,
                           store(_framebuffer_rgba(ctx, x, y, width, height), info.internal), (xoffset, yoffset, 0))


def glGetTexImage(target, level, format, type, outputType=None):
    """The image as PyOpenGL returns it: bytes for GL_UNSIGNED_BYTE, else an array."""
    ctx = changing("glGetTexImage", NOTHING)
    if not ctx:
        return None
    tex = bound(ctx, _object_target(target))
    info = tex.levels.get((target, int(level)))
    if format not in px.FORMAT_LAYOUT:
        return record(ctx, c.GL_INVALID_ENUM, "glGetTexImage", f"format {enum_name(format)} is not a pixel format")
    if not _pixel_type_fits(ctx, "glGetTexImage", format, type):
        return None
    if info is None:
        return b"" if type == c.GL_UNSIGNED_BYTE else np.zeros(0, px.element_dtype(type))
    rgba = ctx.textures.read(tex, target, int(level))
    out = px.from_rgba(rgba, format, type, ctx.textures.stored_bits(info))
    if type == c.GL_UNSIGNED_BYTE:
        return out.tobytes()
    # PyOpenGL's shape: width, height, depth as far as the target has them, then the components
    # where there are several (none for a packed type)
    dims = next(d for d, targets in _IMAGE_TARGETS.items() if target in targets)
    sizes = (info.width, info.height, info.depth)[:dims]
    comps = 1 if type in px.PACKED_TYPES else len(px.READ_CHANNELS[format])
    return out.reshape(sizes + ((comps,) if comps > 1 else ()))


# --- parameters and mipmaps ---------------------------------------------------------------------------

WRAPS = (c.GL_REPEAT, c.GL_CLAMP, c.GL_CLAMP_TO_EDGE, c.GL_CLAMP_TO_BORDER, c.GL_MIRRORED_REPEAT)
MIN_FILTERS = (c.GL_NEAREST, c.GL_LINEAR) + MIPMAP_FILTERS
_PARAMS = {
    c.GL_TEXTURE_MIN_FILTER: ("min_filter", MIN_FILTERS), c.GL_TEXTURE_MAG_FILTER: ("mag_filter", (c.GL_NEAREST, c.GL_LINEAR)),
    c.GL_TEXTURE_WRAP_S: ("wrap_s", WRAPS), c.GL_TEXTURE_WRAP_T: ("wrap_t", WRAPS), c.GL_TEXTURE_WRAP_R: ("wrap_r", WRAPS),
    c.GL_TEXTURE_BASE_LEVEL: ("base_level", None), c.GL_TEXTURE_MAX_LEVEL: ("max_level", None),
    c.GL_TEXTURE_MIN_LOD: ("min_lod", None), c.GL_TEXTURE_MAX_LOD: ("max_lod", None),
    c.GL_GENERATE_MIPMAP: ("generate_mipmap", None), c.GL_TEXTURE_BORDER_COLOR: ("border_color", None),
    c.GL_TEXTURE_PRIORITY: ("priority", None),
    c.GL_TEXTURE_MAX_ANISOTROPY: ("max_anisotropy", None),   # only where the context has it, see _known
}


def max_anisotropy(ctx):
    """GL_MAX_TEXTURE_MAX_ANISOTROPY of the context's GL (0 where it lacks the extension)."""
    return float(ctx.mgl.max_anisotropy)


def _known(ctx, pname):
    return pname in _PARAMS and (pname != c.GL_TEXTURE_MAX_ANISOTROPY or max_anisotropy(ctx) >= 1.0)


def _tex_parameter(name, vector):
    def call(target, pname, param):
        ctx = changing(name)
        if not ctx or not check_enum(ctx, name, target, st.TEXTURE_TARGET_CAPS, "target"):
            return
        if not _known(ctx, pname) or (pname == c.GL_TEXTURE_BORDER_COLOR and not vector):
            if pname in (c.GL_TEXTURE_COMPARE_MODE, c.GL_TEXTURE_COMPARE_FUNC, c.GL_DEPTH_TEXTURE_MODE):
                raise NotImplementedError(f"{name}({enum_name(pname)}): depth textures are not emulated")
            return record(ctx, c.GL_INVALID_ENUM, name, f"pname {enum_name(pname)} is not a texture parameter")
        tex = bound(ctx, target)
        field, allowed = _PARAMS[pname]
        values = finite_numbers(ctx, name, number_array(name, param)
                                if vector else [param])
        if field == "border_color":
            if len(values) < 4:
                raise ValueError(f"{name}(GL_TEXTURE_BORDER_COLOR) needs 4 values, got {len(values)}")
            tex.sampler.border_color = tuple(min(max(v, 0.0), 1.0) for v in values[:4])
            return
        v = values[0]
        if allowed is not None:
            if check_enum(ctx, name, int(v), allowed, enum_name(pname).split(" ")[0]):
                setattr(tex.sampler, field, int(v))
        elif field in ("base_level", "max_level"):
            if v < 0:
                return record(ctx, c.GL_INVALID_VALUE, name, f"{enum_name(pname)} must be >= 0, got {v}")
            setattr(tex.sampler, field, int(v))
        elif field == "generate_mipmap":
            tex.sampler.generate_mipmap = bool(v)
        elif field == "max_anisotropy":
            if not v >= 1.0:
                return record(ctx, c.GL_INVALID_VALUE, name, f"GL_TEXTURE_MAX_ANISOTROPY must be >= 1.0, got {v}")
            tex.sampler.max_anisotropy = min(float(v), max_anisotropy(ctx))   # clamped when set, as Mesa does
        elif field != "priority":  # priorities are hints glcompat ignores
            setattr(tex.sampler, field, float(v))
    call.__name__ = call.__qualname__ = name
    return call


glTexParameterf, glTexParameteri = _tex_parameter("glTexParameterf", False), _tex_parameter("glTexParameteri", False)
glTexParameterfv, glTexParameteriv = _tex_parameter("glTexParameterfv", True), _tex_parameter("glTexParameteriv", True)


def generate_mipmaps(ctx, tex):
    """Levels base+1.. from the base level, by GL's own filter (as Mesa's GL_GENERATE_MIPMAP does)."""
    base = tex.base()
    if base is None:
        return
    ctx.raw.glBindTexture(tex.target, ctx.textures.gl_texture(tex))
    ctx.textures.apply_sampler(tex, ctx.renderer.core_wraps(tex))
    ctx.raw.glGenerateMipmap(tex.target)
    w, h, d = base.width, base.height, base.depth
    level = tex.sampler.base_level
    while (w, h, d) != (1, 1, 1) and level < tex.sampler.max_level:
        w, h, d = max(w // 2, 1), max(h // 2, 1), max(d // 2, 1) if tex.target == c.GL_TEXTURE_3D else 1
        level += 1
        for face in tex.faces:
            tex.levels[face, level] = Level(base.internal, w, h, d)


def glGenerateMipmap(target):
    ctx = changing("glGenerateMipmap")
    if ctx and check_enum(ctx, "glGenerateMipmap", target, st.TEXTURE_TARGET_CAPS, "target"):
        tex = bound(ctx, target)
        if tex.base() is None:
            return record(ctx, c.GL_INVALID_OPERATION, "glGenerateMipmap", "the base level has no image")
        generate_mipmaps(ctx, tex)


# --- texture units ---------------------------------------------------------------------------------

def glActiveTexture(texture):
    ctx = checked("glActiveTexture")   # no draw depends on it: no flush
    if not ctx:
        return
    unit = texture_unit(ctx, "glActiveTexture", texture)
    if unit is None:
        return
    ctx.state.texture.active = unit
    ctx.stacks[c.GL_TEXTURE] = ctx.texture_stacks[unit]


def glClientActiveTexture(texture):
    ctx = checked("glClientActiveTexture")   # no draw depends on it: no flush
    if not ctx:
        return
    unit = texture_unit(ctx, "glClientActiveTexture", texture)
    if unit is None:
        return
    ctx.state.texture.client_active = unit



__all__ = [n for n in globals() if n.startswith("gl")]


# --- queries ---------------------------------------------------------------------------------------------

def _level_values(tex, target, level):
    info = tex.levels.get((target, int(level)))
    if info is None:
        return {c.GL_TEXTURE_WIDTH: 0, c.GL_TEXTURE_HEIGHT: 0, c.GL_TEXTURE_DEPTH: 0,
                c.GL_TEXTURE_INTERNAL_FORMAT: 1, c.GL_TEXTURE_BORDER: 0}
    base, bits = INTERNAL_FORMATS[info.internal]
    sizes = dict(zip(BASE_CHANNELS[base], bits))
    return {c.GL_TEXTURE_WIDTH: info.width, c.GL_TEXTURE_HEIGHT: info.height, c.GL_TEXTURE_DEPTH: info.depth,
            c.GL_TEXTURE_INTERNAL_FORMAT: info.internal, c.GL_TEXTURE_BORDER: 0,
            **{pname: sizes.get(ch, 0) for ch, pname in _SIZE_PNAMES.items()}}


BASE_CHANNELS = {c.GL_ALPHA: "A", c.GL_LUMINANCE: "L", c.GL_LUMINANCE_ALPHA: "LA", c.GL_INTENSITY: "I",
                 c.GL_RGB: "RGB", c.GL_RGBA: "RGBA"}
_SIZE_PNAMES = {"R": c.GL_TEXTURE_RED_SIZE, "G": c.GL_TEXTURE_GREEN_SIZE, "B": c.GL_TEXTURE_BLUE_SIZE,
                "A": c.GL_TEXTURE_ALPHA_SIZE, "L": c.GL_TEXTURE_LUMINANCE_SIZE, "I": c.GL_TEXTURE_INTENSITY_SIZE}


def glGetTexLevelParameteriv(target, level, pname):
    ctx = changing("glGetTexLevelParameteriv", NOTHING)
    if not ctx:
        return None
    if target not in _IMAGE_TARGETS[1] + _IMAGE_TARGETS[2] + _IMAGE_TARGETS[3]:
        return record(ctx, c.GL_INVALID_ENUM, "glGetTexLevelParameteriv", f"target {enum_name(target)}")
    values = _level_values(bound(ctx, _object_target(target)), target, level)
    if pname not in values:
        return record(ctx, c.GL_INVALID_ENUM, "glGetTexLevelParameteriv", f"pname {enum_name(pname)}")
    return np.int32(values[pname])


def glGetTexLevelParameterfv(target, level, pname):
    value = glGetTexLevelParameteriv(target, level, pname)
    return None if value is None else np.float32(value)


def glGetTexParameterfv(target, pname):
    ctx = changing("glGetTexParameterfv", NOTHING)
    if not ctx or not check_enum(ctx, "glGetTexParameterfv", target, st.TEXTURE_TARGET_CAPS, "target"):
        return None
    if not _known(ctx, pname):
        return record(ctx, c.GL_INVALID_ENUM, "glGetTexParameterfv", f"pname {enum_name(pname)}")
    field = _PARAMS[pname][0]
    value = getattr(bound(ctx, target).sampler, field, 1.0)
    return np.array(value, np.float32) if field == "border_color" else np.float32(value)


def glGetTexParameteriv(target, pname):
    value = glGetTexParameterfv(target, pname)
    if value is None:
        return None
    return integer_query(value, pname == c.GL_TEXTURE_BORDER_COLOR)


__all__ = [n for n in globals() if n.startswith("gl")]
