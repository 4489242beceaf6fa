"""Enables, clearing and the raster / per-fragment state of the core issue:
glEnable ... glClear, depth, culling, shading, polygon mode, points, lines, scissor, masks, hints,
glPushAttrib / glPopAttrib."""

from .. import constants as c
from .. import state as st
from ..errors import record
from . import vertex
from .arrays import client_array_enabled
from .common import NOTHING, RASTER, SHADER, UNIFORMS, assign, assign_fields, changing, check_enum, checked, commit, enum_name, \
    finite_numbers, negative_size, no_string

# Capabilities whose feature is not emulated yet: enabling one must not silently draw something else.
NOT_EMULATED_CAPS = {
    c.GL_POLYGON_STIPPLE: "polygon stipple", c.GL_POINT_SMOOTH: "antialiased points",
    c.GL_LINE_SMOOTH: "antialiased lines", c.GL_POLYGON_SMOOTH: "antialiased polygons",
}
# GL 1.x-2.1 capabilities of features glcompat keeps no state for: glEnable raises
# NotImplementedError naming the feature (never an invalid enum: they are GL's), glDisable leaves
# them as they are (off) and glIsEnabled says they are off.
_UNKEPT_FEATURES = {
    "colour-index mode": "GL_INDEX_LOGIC_OP",
    "point sprites": "GL_POINT_SPRITE",
    "secondary colours": "GL_COLOR_SUM",
}
UNKEPT_CAPS = {getattr(c, cap): feature for feature, caps in _UNKEPT_FEATURES.items() for cap in caps.split()}


UNIT_CAPS = st.TEXTURE_TARGET_CAPS + st.TEXGEN_CAPS  # per texture unit: the active one's


def _cap(ctx, name, cap):
    if no_string(name, cap, "cap") in st.CAPS or cap in UNIT_CAPS:
        return True
    if cap in UNKEPT_CAPS:
        if name == "glEnable":
            raise NotImplementedError(f"glEnable({enum_name(cap)}): {UNKEPT_CAPS[cap]} are not emulated yet by glcompat")
        return False   # glDisable: already off; glIsEnabled: off
    record(ctx, c.GL_INVALID_ENUM, name, f"cap {enum_name(cap)} is not a capability glcompat knows")
    return False


def glEnable(cap):
    ctx = checked("glEnable")
    if ctx and _cap(ctx, "glEnable", cap):
        if cap in NOT_EMULATED_CAPS:
            raise NotImplementedError(f"glEnable({enum_name(cap)}): {NOT_EMULATED_CAPS[cap]} is not emulated yet")
        _set_cap(ctx, cap, True)


def glDisable(cap):
    ctx = checked("glDisable")
    if ctx and _cap(ctx, "glDisable", cap):
        _set_cap(ctx, cap, False)


# Caps applied with glEnable itself, which no shader key or uniform depends on.
RASTER_CAPS = frozenset((c.GL_BLEND, c.GL_DEPTH_TEST, c.GL_STENCIL_TEST, c.GL_SCISSOR_TEST, c.GL_CULL_FACE,
                         c.GL_POLYGON_OFFSET_FILL, c.GL_POLYGON_OFFSET_LINE, c.GL_POLYGON_OFFSET_POINT,
                         c.GL_COLOR_LOGIC_OP, c.GL_DITHER) + st.MULTISAMPLE_CAPS + st.EVAL_CAPS)


def _set_cap(ctx, cap, on):
    if is_enabled(ctx, cap) == on:
        return   # redundant: no flush, the batch goes on
    commit(ctx, RASTER if cap in RASTER_CAPS else SHADER)
    if cap == c.GL_COLOR_MATERIAL:
        from .lighting import sync_color_material

        sync_color_material(ctx)  # the material keeps the colour it tracked
    if cap in UNIT_CAPS:
        ctx.state.texture_enables.units[ctx.state.texture.active][cap] = on
    else:
        ctx.state.enable.caps[cap] = on


def glIsEnabled(cap):
    ctx = changing("glIsEnabled", NOTHING)
    if not ctx:
        return 0
    array = client_array_enabled(ctx, cap)
    if array is not None:
        return int(array)
    if _cap(ctx, "glIsEnabled", cap):
        return int(is_enabled(ctx, cap))
    return 0


def is_enabled(ctx, cap):
    if cap in UNIT_CAPS:
        return ctx.state.texture_enables.units[ctx.state.texture.active][cap]
    return ctx.state.enable.caps[cap]


_CLEAR_BITS = c.GL_COLOR_BUFFER_BIT | c.GL_DEPTH_BUFFER_BIT | c.GL_STENCIL_BUFFER_BIT | c.GL_ACCUM_BUFFER_BIT


def glClear(mask):
    ctx = changing("glClear", NOTHING)
    if not ctx:
        return
    mask = int(mask)
    if mask & ~_CLEAR_BITS:
        return record(ctx, c.GL_INVALID_VALUE, "glClear",
                      f"mask may hold only COLOR, DEPTH, STENCIL and ACCUM buffer bits; got 0x{mask:X}")
    if ctx.render_mode != c.GL_RENDER:
        return   # selection draws nothing, and clears nothing (as Mesa)
    if mask & c.GL_ACCUM_BUFFER_BIT:
        from .accum import clear_accum

        clear_accum(ctx)
        mask &= ~c.GL_ACCUM_BUFFER_BIT
        if not mask:
            return
    s, raw = ctx.state, ctx.raw
    ctx.activate()
    ctx.renderer.applier.apply_clear_state()
    raw.glClearColor(*s.color.clear)
    raw.glClearDepth(s.depth.clear)
    raw.glClearStencil(s.stencil.clear)
    raw.glClear(mask)


def _clamp01(v):
    return min(max(v, 0.0), 1.0)


def glClearColor(red, green, blue, alpha):
    ctx = checked("glClearColor")   # applied by glClear itself
    if ctx:
        ctx.state.color.clear = tuple(_clamp01(v) for v in finite_numbers(ctx, "glClearColor", (red, green, blue, alpha)))


def glClearDepth(depth):
    ctx = checked("glClearDepth")   # applied by glClear itself
    if ctx:
        ctx.state.depth.clear = _clamp01(finite_numbers(ctx, "glClearDepth", (depth,))[0])


glClearDepthf = glClearDepth


def glClearStencil(s):
    ctx = checked("glClearStencil")   # applied by glClear itself
    if ctx:
        ctx.state.stencil.clear = int(s) & 0xFF


def glStencilMask(mask):
    ctx = checked("glStencilMask")
    if ctx:
        assign(ctx, ctx.state.stencil, "writemask", int(mask) & 0xFF, RASTER)


COMPARE_FUNCS = (c.GL_NEVER, c.GL_LESS, c.GL_EQUAL, c.GL_LEQUAL, c.GL_GREATER, c.GL_NOTEQUAL,
                 c.GL_GEQUAL, c.GL_ALWAYS)


def glDepthFunc(func):
    ctx = checked("glDepthFunc")
    if ctx and check_enum(ctx, "glDepthFunc", func, COMPARE_FUNCS, "func"):
        assign(ctx, ctx.state.depth, "func", int(func), RASTER)


def glDepthMask(flag):
    ctx = checked("glDepthMask")
    if ctx:
        assign(ctx, ctx.state.depth, "mask", bool(flag), RASTER)


def glColorMask(red, green, blue, alpha):
    ctx = checked("glColorMask")
    if ctx:
        assign(ctx, ctx.state.color, "mask", (bool(red), bool(green), bool(blue), bool(alpha)), RASTER)


FACES = (c.GL_FRONT, c.GL_BACK, c.GL_FRONT_AND_BACK)


def glCullFace(mode):
    ctx = checked("glCullFace")
    if ctx and check_enum(ctx, "glCullFace", mode, FACES, "mode"):
        assign(ctx, ctx.state.polygon, "cull_face", int(mode), RASTER)


def glFrontFace(mode):
    ctx = checked("glFrontFace")
    if ctx and check_enum(ctx, "glFrontFace", mode, (c.GL_CW, c.GL_CCW), "mode"):
        assign(ctx, ctx.state.polygon, "front_face", int(mode), RASTER)


def glShadeModel(mode):
    ctx = checked("glShadeModel")
    if ctx and check_enum(ctx, "glShadeModel", mode, (c.GL_FLAT, c.GL_SMOOTH), "mode"):
        assign(ctx, ctx.state.lighting, "shade_model", int(mode))


def glPolygonMode(face, mode):
    ctx = checked("glPolygonMode")
    if not ctx or not check_enum(ctx, "glPolygonMode", face, FACES, "face"):
        return
    if not check_enum(ctx, "glPolygonMode", mode, (c.GL_POINT, c.GL_LINE, c.GL_FILL), "mode"):
        return
    p = ctx.state.polygon
    if face in (c.GL_FRONT, c.GL_FRONT_AND_BACK):
        assign(ctx, p, "mode_front", int(mode))
    if face in (c.GL_BACK, c.GL_FRONT_AND_BACK):
        assign(ctx, p, "mode_back", int(mode))


def glPolygonOffset(factor, units):
    ctx = checked("glPolygonOffset")
    if ctx:
        factor, units = finite_numbers(ctx, "glPolygonOffset", (factor, units))
        assign_fields(ctx, ctx.state.polygon, RASTER, offset_factor=factor, offset_units=units)


def _positive(name, value):
    ctx = checked(name)
    if not ctx:
        return None, None
    v = finite_numbers(ctx, name, (value,))[0]
    if v <= 0:   # NaN passes, as in Mesa (it then draws one pixel wide)
        record(ctx, c.GL_INVALID_VALUE, name, f"size must be > 0, got {value!r}")
        return None, None
    return ctx, v


def glPointSize(size):
    ctx, v = _positive("glPointSize", size)
    if ctx:
        assign(ctx, ctx.state.point, "size", min(v, 255.0), UNIFORMS)


def glLineWidth(width):
    ctx, v = _positive("glLineWidth", width)
    if ctx:
        assign(ctx, ctx.state.line, "width", min(v, 255.0), (RASTER, UNIFORMS))   # stipple takes it too


def glLineStipple(factor, pattern):
    ctx = checked("glLineStipple")
    if ctx:
        assign_fields(ctx, ctx.state.line, UNIFORMS, stipple_factor=min(max(int(factor), 1), 256),
                      stipple_pattern=int(pattern) & 0xFFFF)


def glScissor(x, y, width, height):
    ctx = checked("glScissor")
    if not ctx:
        return
    x, y, width, height = (int(v) for v in (x, y, width, height))
    if negative_size(ctx, "glScissor", width, height):
        return
    assign(ctx, ctx.state.scissor, "box", (x, y, width, height), RASTER)


def glHint(target, mode):
    ctx = checked("glHint")
    if not ctx or not check_enum(ctx, "glHint", target, tuple(ctx.state.hint.hints), "target"):
        return
    hints = ctx.state.hint.hints
    if check_enum(ctx, "glHint", mode, (c.GL_FASTEST, c.GL_NICEST, c.GL_DONT_CARE), "mode") \
            and hints[int(target)] != int(mode):
        commit(ctx)
        hints[int(target)] = int(mode)


def glFlush():
    ctx = changing("glFlush", NOTHING)
    if ctx:
        ctx.raw.glFlush()


def glFinish():
    ctx = changing("glFinish", NOTHING)
    if ctx:
        ctx.raw.glFinish()


MAX_ATTRIB_STACK_DEPTH = 16


def glPushAttrib(mask):
    ctx = changing("glPushAttrib", NOTHING)
    if not ctx:
        return
    if len(ctx.attrib_stack) >= MAX_ATTRIB_STACK_DEPTH:
        return record(ctx, c.GL_STACK_OVERFLOW, "glPushAttrib", f"the attribute stack is full ({MAX_ATTRIB_STACK_DEPTH})")
    mask = int(mask)
    if mask & c.GL_CURRENT_BIT:
        sync_current(ctx)
    ctx.attrib_stack.append(st.push_groups(ctx.state, mask))


def glPopAttrib():
    ctx = changing("glPopAttrib")
    if not ctx:
        return
    if not ctx.attrib_stack:
        return record(ctx, c.GL_STACK_UNDERFLOW, "glPopAttrib", "the attribute stack is empty")
    saved = ctx.attrib_stack.pop()
    st.pop_groups(ctx.state, saved)
    if saved[0] & c.GL_CURRENT_BIT:
        cur = ctx.state.current
        vertex.restore_current((cur.color, cur.normal, cur.texcoord, cur.fog_coord, cur.multi_texcoords))


def sync_current(ctx):
    """Copy the immediate-mode current values into the state (for glGet and glPushAttrib)."""
    cur = ctx.state.current
    color, normal, tex, fog, others = vertex.save_current()
    # the immediate-mode values were checked as numbers when they were given: float() only unboxes
    cur.color, cur.normal, cur.texcoord = tuple(map(float, color)), tuple(map(float, normal)), tuple(map(float, tex))
    cur.fog_coord = float(fog)
    cur.multi_texcoords = tuple(tuple(map(float, v)) for v in others)


__all__ = [n for n in globals() if n.startswith("gl")]
