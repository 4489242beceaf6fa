"""Fog, blending, the alpha and stencil tests, clip planes and logic ops (GL 1.5, 3.10 and 4.1)."""
import numpy as np

from .. import constants as c
from .. import state as st
from ..errors import record
from .common import NOTHING, RASTER, UNIFORMS, assign, assign_fields, changing, check_enum, checked, enum_name, \
    finite_numbers, number_array
from .raster import COMPARE_FUNCS

# --- fog -------------------------------------------------------------------------------------------

_FOG_SIZES = {c.GL_FOG_MODE: 1, c.GL_FOG_DENSITY: 1, c.GL_FOG_START: 1, c.GL_FOG_END: 1, c.GL_FOG_INDEX: 1,
              c.GL_FOG_COLOR: 4, c.GL_FOG_COORD_SRC: 1}
FOG_MODES = (c.GL_LINEAR, c.GL_EXP, c.GL_EXP2)


def _fog(name, vector, integer):
    def call(pname, param):
        ctx = checked(name)
        if not ctx:
            return
        if pname not in _FOG_SIZES or (not vector and _FOG_SIZES[pname] != 1):
            return record(ctx, c.GL_INVALID_ENUM, name, f"pname {enum_name(pname)} is not accepted by {name}")
        values = list(number_array(name, param)) if vector else [param]
        values = finite_numbers(ctx, name, values[:_FOG_SIZES[pname]])
        fog = ctx.state.fog
        if pname == c.GL_FOG_MODE:
            # The chapter writes glFogf(GL_FOG_MODE, GL_EXP): an enum passed as a float is legal GL.
            if check_enum(ctx, name, int(values[0]), FOG_MODES, "GL_FOG_MODE"):
                assign(ctx, fog, "mode", int(values[0]))
        elif pname == c.GL_FOG_DENSITY:
            if values[0] < 0.0:   # NaN passes, as in Mesa
                return record(ctx, c.GL_INVALID_VALUE, name, f"GL_FOG_DENSITY must be >= 0, got {values[0]}")
            assign(ctx, fog, "density", values[0], UNIFORMS)
        elif pname == c.GL_FOG_START:
            assign(ctx, fog, "start", values[0], UNIFORMS)
        elif pname == c.GL_FOG_END:
            assign(ctx, fog, "end", values[0], UNIFORMS)
        elif pname == c.GL_FOG_COLOR:
            if integer:
                values = [(2.0 * v + 1.0) / 4294967295.0 for v in values]
            assign(ctx, fog, "color", tuple(min(max(v, 0.0), 1.0) for v in values), UNIFORMS)
        elif pname == c.GL_FOG_COORD_SRC:
            if check_enum(ctx, name, int(values[0]), (c.GL_FOG_COORD, c.GL_FRAGMENT_DEPTH), "GL_FOG_COORD_SRC"):
                assign(ctx, fog, "coord_src", int(values[0]))
        else:
            raise NotImplementedError(f"{name}(GL_FOG_INDEX): colour-index mode is not emulated")
    call.__name__ = call.__qualname__ = name
    return call


glFogf, glFogi = _fog("glFogf", False, False), _fog("glFogi", False, True)
glFogfv, glFogiv = _fog("glFogfv", True, False), _fog("glFogiv", True, True)

# --- blending ---------------------------------------------------------------------------------------

BLEND_FACTORS = (c.GL_ZERO, c.GL_ONE, c.GL_SRC_COLOR, c.GL_ONE_MINUS_SRC_COLOR, c.GL_DST_COLOR,
                 c.GL_ONE_MINUS_DST_COLOR, c.GL_SRC_ALPHA, c.GL_ONE_MINUS_SRC_ALPHA, c.GL_DST_ALPHA,
                 c.GL_ONE_MINUS_DST_ALPHA, c.GL_CONSTANT_COLOR, c.GL_ONE_MINUS_CONSTANT_COLOR,
                 c.GL_CONSTANT_ALPHA, c.GL_ONE_MINUS_CONSTANT_ALPHA, c.GL_SRC_ALPHA_SATURATE)
BLEND_EQUATIONS = (c.GL_FUNC_ADD, c.GL_FUNC_SUBTRACT, c.GL_FUNC_REVERSE_SUBTRACT, c.GL_MIN, c.GL_MAX)


def glBlendFuncSeparate(srcRGB, dstRGB, srcAlpha, dstAlpha):
    ctx = checked("glBlendFuncSeparate")
    if not ctx:
        return
    for what, f in (("sfactorRGB", srcRGB), ("dfactorRGB", dstRGB), ("sfactorAlpha", srcAlpha),
                    ("dfactorAlpha", dstAlpha)):
        if not check_enum(ctx, "glBlendFuncSeparate", f, BLEND_FACTORS, what):
            return
    assign_fields(ctx, ctx.state.blend, RASTER, src_rgb=int(srcRGB), dst_rgb=int(dstRGB), src_alpha=int(srcAlpha),
                  dst_alpha=int(dstAlpha))


def glBlendFunc(sfactor, dfactor):
    ctx = checked("glBlendFunc")
    if ctx and check_enum(ctx, "glBlendFunc", sfactor, BLEND_FACTORS, "sfactor") and check_enum(
            ctx, "glBlendFunc", dfactor, BLEND_FACTORS, "dfactor"):
        s, d = int(sfactor), int(dfactor)
        assign_fields(ctx, ctx.state.blend, RASTER, src_rgb=s, src_alpha=s, dst_rgb=d, dst_alpha=d)


def glBlendEquationSeparate(modeRGB, modeAlpha):
    ctx = checked("glBlendEquationSeparate")
    if ctx and check_enum(ctx, "glBlendEquationSeparate", modeRGB, BLEND_EQUATIONS, "modeRGB") and check_enum(
            ctx, "glBlendEquationSeparate", modeAlpha, BLEND_EQUATIONS, "modeAlpha"):
        assign_fields(ctx, ctx.state.blend, RASTER, eq_rgb=int(modeRGB), eq_alpha=int(modeAlpha))


def glBlendEquation(mode):
    ctx = checked("glBlendEquation")
    if ctx and check_enum(ctx, "glBlendEquation", mode, BLEND_EQUATIONS, "mode"):
        assign_fields(ctx, ctx.state.blend, RASTER, eq_rgb=int(mode), eq_alpha=int(mode))


def glBlendColor(red, green, blue, alpha):
    ctx = checked("glBlendColor")
    if ctx:
        color = tuple(min(max(v, 0.0), 1.0) for v in finite_numbers(ctx, "glBlendColor", (red, green, blue, alpha)))
        assign(ctx, ctx.state.blend, "color", color, RASTER)


# --- alpha test, stencil, logic op -------------------------------------------------------------------

def glAlphaFunc(func, ref):
    ctx = checked("glAlphaFunc")
    if ctx and check_enum(ctx, "glAlphaFunc", func, COMPARE_FUNCS, "func"):
        ref = min(max(finite_numbers(ctx, "glAlphaFunc", (ref,))[0], 0.0), 1.0)
        assign_fields(ctx, ctx.state.blend, alpha_func=int(func), alpha_ref=ref)


def glStencilFunc(func, ref, mask):
    ctx = checked("glStencilFunc")
    if ctx and check_enum(ctx, "glStencilFunc", func, COMPARE_FUNCS, "func"):
        assign_fields(ctx, ctx.state.stencil, RASTER, func=int(func), ref=int(ref), value_mask=int(mask) & 0xFF)


STENCIL_OPS = (c.GL_KEEP, c.GL_ZERO, c.GL_REPLACE, c.GL_INCR, c.GL_DECR, c.GL_INVERT, c.GL_INCR_WRAP,
               c.GL_DECR_WRAP)


def glStencilOp(fail, zfail, zpass):
    ctx = checked("glStencilOp")
    if ctx and all(check_enum(ctx, "glStencilOp", op, STENCIL_OPS, what)
                   for what, op in (("fail", fail), ("zfail", zfail), ("zpass", zpass))):
        assign_fields(ctx, ctx.state.stencil, RASTER, fail=int(fail), zfail=int(zfail), zpass=int(zpass))


LOGIC_OPS = tuple(range(c.GL_CLEAR, c.GL_SET + 1))


def glLogicOp(opcode):
    ctx = checked("glLogicOp")
    if ctx and check_enum(ctx, "glLogicOp", opcode, LOGIC_OPS, "opcode"):
        assign(ctx, ctx.state.blend, "logic_op", int(opcode), RASTER)


# --- clip planes ---------------------------------------------------------------------------------------

def _plane_index(ctx, name, plane):
    if plane in st.CLIP_CAPS:
        return plane - c.GL_CLIP_PLANE0
    record(ctx, c.GL_INVALID_ENUM, name, f"plane must be GL_CLIP_PLANE0..GL_CLIP_PLANE5, got {enum_name(plane)}")
    return None


def glClipPlane(plane, equation):
    """The plane is kept in eye coordinates: (a b c d) times the inverse of the modelview now."""
    ctx = changing("glClipPlane", UNIFORMS)
    if not ctx:
        return
    eq = number_array("glClipPlane", equation)
    if eq.size != 4:
        raise ValueError(f"glClipPlane needs 4 coefficients, got {eq.size}")
    i = _plane_index(ctx, "glClipPlane", plane)
    if i is None:
        return
    mv = ctx.stacks[c.GL_MODELVIEW].top
    try:
        inv = np.linalg.inv(mv)
    except np.linalg.LinAlgError:
        inv = np.zeros((4, 4))  # a singular modelview: GL leaves the result undefined
    ctx.state.transform.clip_planes[i] = tuple(float(x) for x in eq @ inv)


def glGetClipPlane(plane):
    ctx = changing("glGetClipPlane", NOTHING)
    if not ctx:
        return None
    i = _plane_index(ctx, "glGetClipPlane", plane)
    return None if i is None else np.array(ctx.state.transform.clip_planes[i], dtype=np.float64)


__all__ = [n for n in globals() if n.startswith("gl")]
