"""State queries and reads: glGetError, glGetString, glGet{Boolean,Integer,Float,Double}v, glReadPixels.

Return types follow PyOpenGL: one value comes back as a numpy scalar, several as a 1-D array,
matrices as (4, 4) arrays whose rows are GL's columns.  Integer queries of normalized values (colours,
depth range) map [0, 1] to [0, 2^31 - 1] as GL's state-conversion rules say.
"""
import numpy as np

from .. import constants as c
from .. import context as _context
from .. import matrix as m
from .. import pixels as px
from ..errors import record
from ..state import CAPS, MAX_TEXTURE_UNITS, TEXGEN_CAPS, TEXTURE_TARGET_CAPS
from .common import NOTHING, changing, enum_name, integer_query, negative_size
from .programs import MAX_VERTEX_ATTRIBS
from .raster import MAX_ATTRIB_STACK_DEPTH, sync_current

_NORMALIZED = "normalized"


def _table():
    """pname -> (function of the context returning the values, kind)."""
    s = lambda f: (lambda ctx: f(ctx.state))  # noqa: E731 (a table of one-liners)
    stack = lambda mode: (lambda ctx: ctx.stacks[mode])  # noqa: E731
    t = {
        c.GL_MATRIX_MODE: (s(lambda st: [st.transform.matrix_mode]), None),
        c.GL_VIEWPORT: (s(lambda st: st.viewport.viewport), None),
        c.GL_DEPTH_RANGE: (s(lambda st: st.viewport.depth_range), _NORMALIZED),
        c.GL_MAX_VIEWPORT_DIMS: (lambda ctx: [16384, 16384], None),
        c.GL_CURRENT_COLOR: (s(lambda st: st.current.color), _NORMALIZED),
        c.GL_CURRENT_NORMAL: (s(lambda st: st.current.normal), _NORMALIZED),
        c.GL_CURRENT_TEXTURE_COORDS: (s(lambda st: st.current.texcoord), None),
        c.GL_CURRENT_RASTER_POSITION: (s(lambda st: st.current.raster_position), None),
        c.GL_CURRENT_RASTER_POSITION_VALID: (s(lambda st: [int(st.current.raster_valid)]), None),
        c.GL_CURRENT_RASTER_COLOR: (s(lambda st: st.current.raster_color), _NORMALIZED),
        c.GL_CURRENT_RASTER_DISTANCE: (s(lambda st: [st.current.raster_distance]), None),
        c.GL_COLOR_CLEAR_VALUE: (s(lambda st: st.color.clear), _NORMALIZED),
        c.GL_DEPTH_CLEAR_VALUE: (s(lambda st: [st.depth.clear]), _NORMALIZED),
        c.GL_STENCIL_CLEAR_VALUE: (s(lambda st: [st.stencil.clear]), None),
        c.GL_STENCIL_WRITEMASK: (s(lambda st: [st.stencil.writemask]), None),
        c.GL_DEPTH_FUNC: (s(lambda st: [st.depth.func]), None),
        c.GL_DEPTH_WRITEMASK: (s(lambda st: [int(st.depth.mask)]), None),
        c.GL_COLOR_WRITEMASK: (s(lambda st: [int(v) for v in st.color.mask]), None),
        c.GL_CULL_FACE_MODE: (s(lambda st: [st.polygon.cull_face]), None),
        c.GL_FRONT_FACE: (s(lambda st: [st.polygon.front_face]), None),
        c.GL_SHADE_MODEL: (s(lambda st: [st.lighting.shade_model]), None),
        c.GL_POLYGON_MODE: (s(lambda st: [st.polygon.mode_front, st.polygon.mode_back]), None),
        c.GL_POLYGON_OFFSET_FACTOR: (s(lambda st: [st.polygon.offset_factor]), None),
        c.GL_POLYGON_OFFSET_UNITS: (s(lambda st: [st.polygon.offset_units]), None),
        c.GL_POINT_SIZE: (s(lambda st: [st.point.size]), None),
        c.GL_LINE_WIDTH: (s(lambda st: [st.line.width]), None),
        c.GL_LINE_STIPPLE_PATTERN: (s(lambda st: [st.line.stipple_pattern]), None),
        c.GL_LINE_STIPPLE_REPEAT: (s(lambda st: [st.line.stipple_factor]), None),
        c.GL_SCISSOR_BOX: (s(lambda st: st.scissor.box), None),
        c.GL_POINT_SIZE_RANGE: (lambda ctx: [1.0, 255.0], None),
        c.GL_POINT_SIZE_GRANULARITY: (lambda ctx: [1.0], None),
        c.GL_LINE_WIDTH_RANGE: (lambda ctx: [1.0, 255.0], None),
        c.GL_LINE_WIDTH_GRANULARITY: (lambda ctx: [1.0], None),
        c.GL_ALIASED_POINT_SIZE_RANGE: (lambda ctx: [1.0, 255.0], None),
        c.GL_ALIASED_LINE_WIDTH_RANGE: (lambda ctx: [1.0, 255.0], None),
        c.GL_ATTRIB_STACK_DEPTH: (lambda ctx: [len(ctx.attrib_stack)], None),
        c.GL_MAX_ATTRIB_STACK_DEPTH: (lambda ctx: [MAX_ATTRIB_STACK_DEPTH], None),
        c.GL_RED_BITS: (lambda ctx: [8], None), c.GL_GREEN_BITS: (lambda ctx: [8], None),
        c.GL_BLUE_BITS: (lambda ctx: [8], None), c.GL_ALPHA_BITS: (lambda ctx: [8], None),
        c.GL_DEPTH_BITS: (lambda ctx: [24], None), c.GL_STENCIL_BITS: (lambda ctx: [8], None),
        c.GL_DOUBLEBUFFER: (lambda ctx: [0], None),
        c.GL_MAX_TEXTURE_SIZE: (lambda ctx: [16384], None),
        c.GL_MAX_TEXTURE_MAX_ANISOTROPY: (lambda ctx: [float(ctx.mgl.max_anisotropy)], None),
        # the framebuffer: RGBA, single, no auxiliary or multisample buffers, not stereo
        c.GL_RGBA_MODE: (lambda ctx: [1], None), c.GL_INDEX_MODE: (lambda ctx: [0], None),
        c.GL_STEREO: (lambda ctx: [0], None), c.GL_AUX_BUFFERS: (lambda ctx: [0], None),
        c.GL_SAMPLE_BUFFERS: (lambda ctx: [0], None), c.GL_SAMPLES: (lambda ctx: [0], None),
        # a window's accumulation buffer as Mesa keeps it: 16 bits a component
        c.GL_ACCUM_RED_BITS: (lambda ctx: [16], None), c.GL_ACCUM_GREEN_BITS: (lambda ctx: [16], None),
        c.GL_ACCUM_BLUE_BITS: (lambda ctx: [16], None), c.GL_ACCUM_ALPHA_BITS: (lambda ctx: [16], None),
        c.GL_ACCUM_CLEAR_VALUE: (s(lambda st: list(st.accum.clear)), None),
        c.GL_RENDER_MODE: (lambda ctx: [ctx.render_mode], None),
        c.GL_NAME_STACK_DEPTH: (lambda ctx: [len(ctx.select.names) if hasattr(ctx, "select") else 0], None),
        c.GL_MAX_NAME_STACK_DEPTH: (lambda ctx: [64], None),
        c.GL_FEEDBACK_BUFFER_SIZE: (lambda ctx: [len(ctx.feedback.buffer) if getattr(ctx, "feedback", None) is not None
                                                 and ctx.feedback.buffer is not None else 0], None),
        c.GL_FEEDBACK_BUFFER_TYPE: (lambda ctx: [ctx.feedback.type if hasattr(ctx, "feedback") else c.GL_3D], None),
        c.GL_SELECTION_BUFFER_SIZE: (lambda ctx: [len(ctx.select.buffer) if getattr(ctx, "select", None) is not None
                                                  and ctx.select.buffer is not None else 0], None),
        c.GL_MAX_EVAL_ORDER: (lambda ctx: [30], None),
        c.GL_CLIENT_ATTRIB_STACK_DEPTH: (lambda ctx: [len(ctx.__dict__.get("client_attrib_stack", ()))], None),
        c.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: (lambda ctx: [16], None),
        c.GL_ZOOM_X: (s(lambda st: [st.pixel_mode.zoom[0]]), None),
        c.GL_ZOOM_Y: (s(lambda st: [st.pixel_mode.zoom[1]]), None),
        c.GL_MAP1_GRID_SEGMENTS: (s(lambda st: [st.eval.grid1[0][0]]), None),
        c.GL_MAP1_GRID_DOMAIN: (s(lambda st: list(st.eval.grid1[0][1:])), None),
        c.GL_MAP2_GRID_SEGMENTS: (s(lambda st: [g[0] for g in st.eval.grid2]), None),
        c.GL_MAP2_GRID_DOMAIN: (s(lambda st: [x for g in st.eval.grid2 for x in g[1:]]), None),
        c.GL_LIST_MODE: (lambda ctx: [ctx.compile_mode if ctx.compiling is not None else 0], None),
        c.GL_LIST_INDEX: (lambda ctx: [ctx.compile_name if ctx.compiling is not None else 0], None),
    }
    for mode, pname, depth, max_depth in (
            (c.GL_MODELVIEW, c.GL_MODELVIEW_MATRIX, c.GL_MODELVIEW_STACK_DEPTH, c.GL_MAX_MODELVIEW_STACK_DEPTH),
            (c.GL_PROJECTION, c.GL_PROJECTION_MATRIX, c.GL_PROJECTION_STACK_DEPTH, c.GL_MAX_PROJECTION_STACK_DEPTH),
            (c.GL_TEXTURE, c.GL_TEXTURE_MATRIX, c.GL_TEXTURE_STACK_DEPTH, c.GL_MAX_TEXTURE_STACK_DEPTH)):
        get = stack(mode)
        t[pname] = ((lambda g: lambda ctx: m.to_gl(g(ctx).top))(get), "matrix")
        t[depth] = ((lambda g: lambda ctx: [g(ctx).depth])(get), None)
        t[max_depth] = ((lambda g: lambda ctx: [g(ctx).max_depth])(get), None)
    for target in (c.GL_PERSPECTIVE_CORRECTION_HINT, c.GL_POINT_SMOOTH_HINT, c.GL_LINE_SMOOTH_HINT,
                   c.GL_POLYGON_SMOOTH_HINT, c.GL_FOG_HINT, c.GL_GENERATE_MIPMAP_HINT, c.GL_TEXTURE_COMPRESSION_HINT,
                   c.GL_FRAGMENT_SHADER_DERIVATIVE_HINT):
        t[target] = ((lambda k: s(lambda st: [st.hint.hints[k]]))(target), None)
    for cap in CAPS:
        t.setdefault(cap, ((lambda k: s(lambda st: [int(st.enable.caps[k])]))(cap), None))
    active = lambda st: st.texture.units[st.texture.active]  # noqa: E731
    for cap in TEXTURE_TARGET_CAPS + TEXGEN_CAPS:
        t[cap] = ((lambda k: s(lambda st: [int(st.texture_enables.units[st.texture.active][k])]))(cap), None)
    for target, pname in ((c.GL_TEXTURE_1D, c.GL_TEXTURE_BINDING_1D), (c.GL_TEXTURE_2D, c.GL_TEXTURE_BINDING_2D),
                          (c.GL_TEXTURE_3D, c.GL_TEXTURE_BINDING_3D),
                          (c.GL_TEXTURE_CUBE_MAP, c.GL_TEXTURE_BINDING_CUBE_MAP)):
        t[pname] = ((lambda k: s(lambda st: [active(st).bindings[k]]))(target), None)
    t[c.GL_ACTIVE_TEXTURE] = (s(lambda st: [c.GL_TEXTURE0 + st.texture.active]), None)
    t[c.GL_CLIENT_ACTIVE_TEXTURE] = (s(lambda st: [c.GL_TEXTURE0 + st.texture.client_active]), None)
    for pname, value in ((c.GL_MAX_TEXTURE_UNITS, MAX_TEXTURE_UNITS), (c.GL_MAX_TEXTURE_COORDS, MAX_TEXTURE_UNITS),
                         (c.GL_MAX_TEXTURE_IMAGE_UNITS, MAX_TEXTURE_UNITS), (c.GL_MAX_3D_TEXTURE_SIZE, 2048),
                         (c.GL_MAX_CUBE_MAP_TEXTURE_SIZE, 16384), (c.GL_MAX_LIGHTS, 8), (c.GL_MAX_CLIP_PLANES, 6),
                         (c.GL_MAX_VERTEX_ATTRIBS, MAX_VERTEX_ATTRIBS), (c.GL_MAX_VERTEX_UNIFORM_COMPONENTS, 4096),
                         (c.GL_MAX_FRAGMENT_UNIFORM_COMPONENTS, 4096), (c.GL_MAX_VARYING_FLOATS, 60),
                         (c.GL_MAX_DRAW_BUFFERS, 1), (c.GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS, MAX_TEXTURE_UNITS),
                         (c.GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, MAX_TEXTURE_UNITS)):
        t[pname] = ((lambda v: lambda ctx: [v])(value), None)
    from . import pixeltransfer as pt
    for pname in pt.PNAMES:
        t[pname] = ((lambda k: s(lambda st: [pt.value(st.pixel_mode, k)]))(pname), None)
    for pixel_map in pt.MAPS:   # GL_PIXEL_MAP_*_SIZE
        t[pixel_map + 0x40] = ((lambda k: s(lambda st: [len(st.pixel_maps[k])]))(pixel_map), None)
    t[c.GL_MAX_PIXEL_MAP_TABLE] = (lambda ctx: [pt.MAX_PIXEL_MAP_TABLE], None)
    t[c.GL_CURRENT_RASTER_TEXTURE_COORDS] = (s(lambda st: st.current.raster_texcoords[st.texture.active]), None)
    t[c.GL_CURRENT_PROGRAM] = (lambda ctx: [ctx.program.name if ctx.program is not None else 0], None)
    t[c.GL_TEXTURE_ENV_COLOR] = (s(lambda st: active(st).env.color), _NORMALIZED)
    t[c.GL_CURRENT_TEXTURE_COORDS] = (lambda ctx: ([ctx.state.current.texcoord] + list(
        ctx.state.current.multi_texcoords))[ctx.state.texture.active], None)
    t.update(_fragment_and_lighting_table(s))
    t[c.GL_LIST_BASE] = (lambda ctx: [ctx.list_base], None)
    t[c.GL_CURRENT_FOG_COORD] = (s(lambda st: [st.current.fog_coord]), None)
    t[c.GL_ARRAY_BUFFER_BINDING] = (lambda ctx: [_client(ctx).array_buffer], None)
    t[c.GL_ELEMENT_ARRAY_BUFFER_BINDING] = (lambda ctx: [_client(ctx).element_buffer], None)
    for pname in ("ALIGNMENT", "ROW_LENGTH", "SKIP_PIXELS", "SKIP_ROWS", "IMAGE_HEIGHT", "SKIP_IMAGES"):
        for which in ("unpack", "pack"):
            field = pname.lower()
            t[getattr(c, f"GL_{which.upper()}_{pname}")] = (
                (lambda w, f: lambda ctx: [getattr(getattr(ctx, w), f)])(which, field), None)
    return t


def _fragment_and_lighting_table(s):
    """Blending, the alpha and stencil tests, the logic op, fog, the light model and colour material."""
    one = lambda f: s(lambda st: [f(st)])  # noqa: E731
    return {
        c.GL_BLEND_SRC: (one(lambda st: st.blend.src_rgb), None), c.GL_BLEND_DST: (one(lambda st: st.blend.dst_rgb), None),
        c.GL_BLEND_SRC_RGB: (one(lambda st: st.blend.src_rgb), None),
        c.GL_BLEND_DST_RGB: (one(lambda st: st.blend.dst_rgb), None),
        c.GL_BLEND_SRC_ALPHA: (one(lambda st: st.blend.src_alpha), None),
        c.GL_BLEND_DST_ALPHA: (one(lambda st: st.blend.dst_alpha), None),
        c.GL_BLEND_EQUATION_RGB: (one(lambda st: st.blend.eq_rgb), None),
        c.GL_BLEND_EQUATION_ALPHA: (one(lambda st: st.blend.eq_alpha), None),
        c.GL_BLEND_COLOR: (s(lambda st: st.blend.color), _NORMALIZED),
        c.GL_ALPHA_TEST_FUNC: (one(lambda st: st.blend.alpha_func), None),
        c.GL_ALPHA_TEST_REF: (one(lambda st: st.blend.alpha_ref), _NORMALIZED),
        c.GL_LOGIC_OP_MODE: (one(lambda st: st.blend.logic_op), None),
        c.GL_STENCIL_FUNC: (one(lambda st: st.stencil.func), None),
        c.GL_STENCIL_REF: (one(lambda st: st.stencil.ref), None),
        c.GL_STENCIL_VALUE_MASK: (one(lambda st: st.stencil.value_mask), None),
        c.GL_STENCIL_FAIL: (one(lambda st: st.stencil.fail), None),
        c.GL_STENCIL_PASS_DEPTH_FAIL: (one(lambda st: st.stencil.zfail), None),
        c.GL_STENCIL_PASS_DEPTH_PASS: (one(lambda st: st.stencil.zpass), None),
        c.GL_FOG_MODE: (one(lambda st: st.fog.mode), None), c.GL_FOG_DENSITY: (one(lambda st: st.fog.density), None),
        c.GL_FOG_START: (one(lambda st: st.fog.start), None), c.GL_FOG_END: (one(lambda st: st.fog.end), None),
        c.GL_FOG_COLOR: (s(lambda st: st.fog.color), _NORMALIZED),
        c.GL_FOG_COORD_SRC: (one(lambda st: st.fog.coord_src), None),
        c.GL_LIGHT_MODEL_AMBIENT: (s(lambda st: st.lighting.model_ambient), _NORMALIZED),
        c.GL_LIGHT_MODEL_LOCAL_VIEWER: (one(lambda st: int(st.lighting.local_viewer)), None),
        c.GL_LIGHT_MODEL_TWO_SIDE: (one(lambda st: int(st.lighting.two_side)), None),
        c.GL_LIGHT_MODEL_COLOR_CONTROL: (one(lambda st: st.lighting.color_control), None),
        c.GL_COLOR_MATERIAL_FACE: (one(lambda st: st.lighting.color_material_face), None),
        c.GL_COLOR_MATERIAL_PARAMETER: (one(lambda st: st.lighting.color_material_mode), None),
    }


def _client(ctx):
    from .arrays import _client as client

    return client(ctx)


_GETTERS = _table()

# GL 1.x-2.1 state of features glcompat does not emulate yet, by name prefix: a query of one says so.
_UNKEPT_PNAMES = {
    "colour-index mode": "GL_INDEX_CLEAR_VALUE GL_INDEX_WRITEMASK GL_INDEX_LOGIC_OP GL_CURRENT_INDEX GL_INDEX_ARRAY",
    "edge flags": "GL_EDGE_FLAG",
    "secondary colours": "GL_CURRENT_SECONDARY_COLOR GL_COLOR_SUM GL_SECONDARY_COLOR_ARRAY",
    "multisampling": "GL_SAMPLE_COVERAGE_",
    "multiple draw buffers": "GL_DRAW_BUFFER1 GL_DRAW_BUFFER2 GL_DRAW_BUFFER3",
}
_UNKEPT_PREFIXES = [(prefix, feature) for feature, words in _UNKEPT_PNAMES.items() for prefix in words.split()]


def unkept_feature(pname):
    """The feature of a GL 1.x-2.1 state enum glcompat keeps no state for, or ""."""
    names = [n for n, v in vars(c).items() if v == pname and n.startswith("GL_")]
    return next((feature for prefix, feature in _UNKEPT_PREFIXES for n in names if n.startswith(prefix)), "")


def _get(name, pname, dtype):
    ctx = changing(name, NOTHING)
    if not ctx:
        return None
    entry = _GETTERS.get(pname)
    if entry is None:
        feature = unkept_feature(pname)
        if feature:
            raise NotImplementedError(f"{name}({enum_name(pname)}): {feature} are not emulated yet by glcompat")
        return record(ctx, c.GL_INVALID_ENUM, name, f"pname {enum_name(pname)} is not a state glcompat keeps")
    sync_current(ctx)
    getter, kind = entry
    values = getter(ctx)
    if kind == "matrix":
        return np.asarray(values, dtype=dtype)
    values = np.asarray(values, dtype=np.float64)
    if dtype == np.uint8:
        out = (values != 0).astype(np.uint8)
    elif dtype == np.int32:
        out = integer_query(values, kind == _NORMALIZED)
    else:
        out = values.astype(dtype)
    return out[0] if out.size == 1 else out


def glGetBooleanv(pname):
    return _get("glGetBooleanv", pname, np.uint8)


def glGetIntegerv(pname):
    return _get("glGetIntegerv", pname, np.int32)


def glGetFloatv(pname):
    return _get("glGetFloatv", pname, np.float32)


def glGetDoublev(pname):
    return _get("glGetDoublev", pname, np.float64)


glGetBoolean, glGetInteger, glGetFloat, glGetDouble = glGetBooleanv, glGetIntegerv, glGetFloatv, glGetDoublev


def glGetError():
    ctx = _context.current()
    if ctx.in_begin:  # GL: glGetError between glBegin and glEnd is itself an invalid operation
        if ctx.error == c.GL_NO_ERROR:
            ctx.error = c.GL_INVALID_OPERATION
        return c.GL_NO_ERROR
    err, ctx.error = ctx.error, c.GL_NO_ERROR
    return err


# The extensions whose functionality glcompat emulates (their entry points and enumerants are GL
# 1.x-2.1's), listed in GL_EXTENSIONS for the programs that test for them.  GL_ARB_vertex_buffer_object
# lacks buffer mapping (glMapBufferARB raises NotImplementedError naming it).
EMULATED_EXTENSIONS = tuple("""
    GL_ARB_multitexture GL_ARB_transpose_matrix GL_ARB_vertex_buffer_object GL_ARB_texture_env_add
    GL_ARB_texture_env_combine GL_ARB_texture_env_crossbar GL_ARB_texture_env_dot3 GL_ARB_texture_cube_map
    GL_ARB_texture_border_clamp GL_ARB_texture_mirrored_repeat GL_ARB_texture_non_power_of_two
    GL_EXT_blend_color GL_EXT_blend_equation_separate GL_EXT_blend_func_separate GL_EXT_blend_minmax
    GL_EXT_blend_subtract GL_EXT_draw_range_elements GL_EXT_fog_coord GL_EXT_polygon_offset GL_EXT_texture_object
    GL_EXT_texture_env_add GL_EXT_texture_env_combine GL_EXT_texture_env_dot3 GL_EXT_texture_cube_map GL_EXT_bgra
    GL_EXT_packed_pixels GL_EXT_rescale_normal GL_EXT_separate_specular_color GL_EXT_stencil_wrap
    GL_IBM_texture_mirrored_repeat GL_NV_texgen_reflection GL_SGIS_generate_mipmap GL_SGIS_texture_border_clamp
    GL_SGIS_texture_edge_clamp GL_SGIS_texture_lod""".split())
# passed through from the context's own GL where it has them
_PASSED_THROUGH = ("GL_EXT_texture_filter_anisotropic", "GL_ARB_texture_filter_anisotropic")


def extensions(ctx):
    """The extension names glcompat offers on ``ctx``."""
    return EMULATED_EXTENSIONS + (_PASSED_THROUGH if ctx.mgl.max_anisotropy >= 1.0 else ())


def glGetString(name):
    ctx = changing("glGetString", NOTHING)
    if not ctx:
        return None
    info = ctx.mgl.info
    strings = {
        c.GL_VENDOR: b"glcompat",
        c.GL_RENDERER: f"glcompat on {info['GL_RENDERER']}".encode(),
        c.GL_VERSION: f"2.0 glcompat (on {info['GL_VERSION']})".encode(),
        c.GL_SHADING_LANGUAGE_VERSION: b"1.20 glcompat",
        c.GL_EXTENSIONS: " ".join(extensions(ctx)).encode(),
    }
    if name not in strings:
        return record(ctx, c.GL_INVALID_ENUM, "glGetString",
                      f"name must be GL_VENDOR, GL_RENDERER, GL_VERSION, GL_SHADING_LANGUAGE_VERSION or "
                      f"GL_EXTENSIONS; got {enum_name(name)}")
    return strings[name]


# format -> components; the driver reads all of these from glcompat's framebuffer but the luminance
# ones, which GL 1.x defines as R + G + B (clamped) and the core profile lacks
_READ_FORMATS = {c.GL_RGBA: 4, c.GL_RGB: 3, c.GL_BGRA: 4, c.GL_BGR: 3, c.GL_RED: 1, c.GL_GREEN: 1, c.GL_BLUE: 1,
                 c.GL_ALPHA: 1, c.GL_DEPTH_COMPONENT: 1, c.GL_STENCIL_INDEX: 1, c.GL_LUMINANCE: 1,
                 c.GL_LUMINANCE_ALPHA: 2}
_READ_TYPES = {c.GL_UNSIGNED_BYTE: np.uint8, c.GL_BYTE: np.int8, c.GL_UNSIGNED_SHORT: np.uint16, c.GL_SHORT: np.int16,
               c.GL_UNSIGNED_INT: np.uint32, c.GL_INT: np.int32, c.GL_FLOAT: np.float32}


# the texture path's channels, but glReadPixels' luminance is R + G + B (GL 1.5, 4.3.2), "L" here
_CHANNELS = {**px.READ_CHANNELS, c.GL_LUMINANCE: ("L",), c.GL_LUMINANCE_ALPHA: ("L", 3)}


def _to_type(values, dtype):
    """Floats in GL's range as components of ``dtype``: unsigned 8 and 16 bits as Mesa's
    _mesa_float_to_unorm (pixels.float_to_unorm), other integers rounded in float64."""
    if dtype == np.float32:
        return values.astype(np.float32)
    info = np.iinfo(dtype)
    if info.min == 0 and info.bits <= 16:
        return px.float_to_unorm(values, info.bits).astype(dtype)
    work = np.float32 if info.bits <= 16 else np.float64
    clipped = np.clip(values.astype(work), work(-1.0 if info.min < 0 else 0.0), work(1.0))
    return np.rint(clipped * work(info.max)).astype(dtype)


def _colour_read(ctx, x, y, width, height, format, dtype):
    """What the driver cannot read for GL 1.x: colours through the pixel transfer, and luminance
    (R + G + B, clamped) -- from the framebuffer's floats."""
    from . import pixeltransfer

    rgba = np.clip(pixeltransfer.rgba(ctx, ctx.read_raw(x, y, width, height, c.GL_RGBA, np.float32)), 0.0, 1.0)
    lum = np.minimum(rgba[..., 0] + rgba[..., 1] + rgba[..., 2], np.float32(1.0))
    values = np.stack([lum if k == "L" else rgba[..., k] for k in _CHANNELS[format]], -1)
    return _to_type(values, dtype)


def _depth_or_stencil_read(ctx, x, y, width, height, format, type, dtype):
    """Depths through the transfer's scale and bias, stencil indices through its shift, offset and
    map, where those are not the identity; else the driver's values."""
    from . import pixeltransfer

    mode = ctx.state.pixel_mode
    if format == c.GL_DEPTH_COMPONENT and (mode.depth_scale, mode.depth_bias) != (1.0, 0.0):
        depths = ctx.read_raw(x, y, width, height, format, np.float32, 1, c.GL_FLOAT)
        return _to_type(np.clip(pixeltransfer.depth(ctx, depths), 0.0, 1.0), dtype)
    if format == c.GL_STENCIL_INDEX and (mode.index_shift, mode.index_offset, mode.map_stencil) != (0, 0, False):
        indices = pixeltransfer.stencil(ctx, ctx.read_raw(x, y, width, height, format, np.uint32, 1, c.GL_UNSIGNED_INT))
        if dtype == np.float32:
            return indices.astype(np.float32)
        return (indices & np.int64(np.iinfo(dtype).max if np.iinfo(dtype).min == 0 else -1)).astype(dtype)
    return ctx.read_raw(x, y, width, height, format, dtype, 1, type)


def _pack_into(ctx, array, data, width, height, format, type):
    """Write the pixels (height, width, n) into ``array`` as GL packs them: rows GL_PACK_ROW_LENGTH
    pixels apart, padded to GL_PACK_ALIGNMENT, after GL_PACK_SKIP_ROWS rows and _SKIP_PIXELS pixels."""
    pixel = data.dtype.itemsize * data.shape[2] if data.ndim == 3 else data.dtype.itemsize
    pack = ctx.pack
    row_pixels = pack.row_length or width
    size = data.dtype.itemsize
    row = row_pixels * pixel if size >= pack.alignment else pack.alignment * -(-(row_pixels * pixel) // pack.alignment)
    offset = pack.skip_rows * row + pack.skip_pixels * pixel
    needed = offset + (height - 1) * row + width * pixel if width and height else 0
    out = np.asarray(array)
    if not out.flags.c_contiguous or out.nbytes < needed:
        raise ValueError(f"glReadPixels: the array must be contiguous and hold {needed} bytes with this pack "
                         f"state, it holds {out.nbytes}")
    target = out.reshape(-1).view(np.uint8)
    rows = data.reshape(height, width * pixel // size).view(np.uint8).reshape(height, width * pixel)
    for r in range(height):
        target[offset + r * row:offset + r * row + width * pixel] = rows[r]
    return array


def glReadPixels(x, y, width, height, format, type, array=None):
    """Bytes for GL_UNSIGNED_BYTE (rows bottom first, tightly packed), an array of shape
    (width, height[, components]) of the type otherwise, as PyOpenGL returns them."""
    ctx = changing("glReadPixels")
    if not ctx:
        return None
    if format not in _READ_FORMATS:
        if format == c.GL_COLOR_INDEX:
            raise NotImplementedError("glReadPixels(GL_COLOR_INDEX): colour-index mode is not emulated")
        return record(ctx, c.GL_INVALID_ENUM, "glReadPixels", f"format must be a colour, depth or stencil format "
                                                             f"of GL 1.x, got {enum_name(format)}")
    if type not in _READ_TYPES and type not in px.PACKED_TYPES:
        if type == c.GL_BITMAP:
            return record(ctx, c.GL_INVALID_ENUM if format != c.GL_STENCIL_INDEX else c.GL_INVALID_OPERATION,
                          "glReadPixels", "GL_BITMAP reads need colour-index or stencil bitmaps, not emulated")
        return record(ctx, c.GL_INVALID_ENUM, "glReadPixels",
                      f"type must be a GL 1.x component type or a GL 1.2 packed type, got {enum_name(type)}")
    mismatch = px.packed_format_mismatch(format, type)
    if mismatch:
        return record(ctx, c.GL_INVALID_OPERATION, "glReadPixels", mismatch)
    x, y, width, height = (int(v) for v in (x, y, width, height))
    if negative_size(ctx, "glReadPixels", width, height):
        return
    from .pixeltransfer import colour_active, rgba as transferred

    if type in px.PACKED_TYPES:   # one element per pixel, in PyOpenGL's (width, height) shape
        rgba = np.clip(transferred(ctx, ctx.read_raw(x, y, width, height, c.GL_RGBA, np.float32)), 0.0, 1.0)
        return px.from_rgba(rgba, format, type).reshape(width, height)
    comps, dtype = _READ_FORMATS[format], _READ_TYPES[type]
    if format in (c.GL_DEPTH_COMPONENT, c.GL_STENCIL_INDEX):
        data = _depth_or_stencil_read(ctx, x, y, width, height, format, type, dtype)
    elif format in (c.GL_LUMINANCE, c.GL_LUMINANCE_ALPHA) or colour_active(ctx):
        data = _colour_read(ctx, x, y, width, height, format, dtype)
    else:
        data = ctx.read_raw(x, y, width, height, format, dtype, comps, type)
    if array is not None:   # PyOpenGL fills a caller's array, laid out by glPixelStore's GL_PACK_*
        return _pack_into(ctx, array, np.ascontiguousarray(data), width, height, format, type)
    if type == c.GL_UNSIGNED_BYTE:
        return data.tobytes()
    return data.reshape((width, height) if comps == 1 else (width, height, comps))


__all__ = [n for n in globals() if n.startswith("gl")]
