"""The texture environment (glTexEnv, GL 1.5 3.13) and texture coordinate generation (glTexGen,
2.11.4) of the active texture unit."""
import numpy as np

from .. import constants as c
from .. import state as st
from ..errors import record
from .common import NOTHING, SHADER, UNIFORMS, changing, check_enum, checked, commit, completed, enum_name, \
    finite_numbers, integer_query, number_array

ENV_MODES = (c.GL_MODULATE, c.GL_REPLACE, c.GL_DECAL, c.GL_BLEND, c.GL_ADD, c.GL_COMBINE)
COMBINE_RGB = (c.GL_REPLACE, c.GL_MODULATE, c.GL_ADD, c.GL_ADD_SIGNED, c.GL_INTERPOLATE, c.GL_SUBTRACT,
               c.GL_DOT3_RGB, c.GL_DOT3_RGBA)
COMBINE_ALPHA = COMBINE_RGB[:6]
SOURCES = (c.GL_TEXTURE, c.GL_CONSTANT, c.GL_PRIMARY_COLOR, c.GL_PREVIOUS) + tuple(
    c.GL_TEXTURE0 + i for i in range(st.MAX_TEXTURE_UNITS))
OPERANDS_RGB = (c.GL_SRC_COLOR, c.GL_ONE_MINUS_SRC_COLOR, c.GL_SRC_ALPHA, c.GL_ONE_MINUS_SRC_ALPHA)
OPERANDS_ALPHA = (c.GL_SRC_ALPHA, c.GL_ONE_MINUS_SRC_ALPHA)
_SOURCE_PNAMES = {c.GL_SOURCE0_RGB: ("source_rgb", 0), c.GL_SOURCE1_RGB: ("source_rgb", 1),
                  c.GL_SOURCE2_RGB: ("source_rgb", 2), c.GL_SOURCE0_ALPHA: ("source_alpha", 0),
                  c.GL_SOURCE1_ALPHA: ("source_alpha", 1), c.GL_SOURCE2_ALPHA: ("source_alpha", 2),
                  c.GL_OPERAND0_RGB: ("operand_rgb", 0), c.GL_OPERAND1_RGB: ("operand_rgb", 1),
                  c.GL_OPERAND2_RGB: ("operand_rgb", 2), c.GL_OPERAND0_ALPHA: ("operand_alpha", 0),
                  c.GL_OPERAND1_ALPHA: ("operand_alpha", 1), c.GL_OPERAND2_ALPHA: ("operand_alpha", 2)}


_PNAME_WORDS = {pname: enum_name(pname).split(" ")[0] for pname in _SOURCE_PNAMES}   # for messages


def _env(ctx):
    return ctx.state.texture.units[ctx.state.texture.active].env


def _set_env(ctx, name, vector, env, pname, values):
    if pname == c.GL_TEXTURE_ENV_COLOR:
        if not vector:
            return record(ctx, c.GL_INVALID_ENUM, name, "GL_TEXTURE_ENV_COLOR takes 4 values (the v form)")
        values = completed(name, pname, list(values), 4, 1.0)
        if name.endswith("iv"):
            values = [(2.0 * v + 1.0) / 4294967295.0 for v in values]
        env.color = tuple(min(max(v, 0.0), 1.0) for v in values[:4])
        return
    v = values[0]
    if pname == c.GL_TEXTURE_ENV_MODE:
        if check_enum(ctx, name, int(v), ENV_MODES, "GL_TEXTURE_ENV_MODE"):
            env.mode = int(v)
    elif pname == c.GL_COMBINE_RGB:
        if check_enum(ctx, name, int(v), COMBINE_RGB, "GL_COMBINE_RGB"):
            env.combine_rgb = int(v)
    elif pname == c.GL_COMBINE_ALPHA:
        if check_enum(ctx, name, int(v), COMBINE_ALPHA, "GL_COMBINE_ALPHA"):
            env.combine_alpha = int(v)
    elif pname in (c.GL_RGB_SCALE, c.GL_ALPHA_SCALE):
        if v not in (1.0, 2.0, 4.0):
            return record(ctx, c.GL_INVALID_VALUE, name, f"{enum_name(pname)} must be 1, 2 or 4, got {v}")
        setattr(env, "rgb_scale" if pname == c.GL_RGB_SCALE else "alpha_scale", v)
    elif pname in _SOURCE_PNAMES:
        field, i = _SOURCE_PNAMES[pname]
        allowed = SOURCES if field.startswith("source") else (
            OPERANDS_RGB if field == "operand_rgb" else OPERANDS_ALPHA)
        if check_enum(ctx, name, int(v), allowed, _PNAME_WORDS[pname]):
            values3 = list(getattr(env, field))
            values3[i] = int(v)
            setattr(env, field, tuple(values3))
    else:
        record(ctx, c.GL_INVALID_ENUM, name, f"pname {enum_name(pname)} is not a texture environment parameter")


def _tex_env(name, vector):
    def call(target, pname, param):
        ctx = checked(name)
        if not ctx:
            return
        if target in (c.GL_TEXTURE_FILTER_CONTROL, c.GL_POINT_SPRITE):
            raise NotImplementedError(f"{name}({enum_name(target)}) is not emulated")
        if not check_enum(ctx, name, target, (c.GL_TEXTURE_ENV,), "target"):
            return
        values = finite_numbers(ctx, name, number_array(name, param)
                                if vector else [param])
        # a copy changed (its fields hold immutable values: a shallow copy), committed if it differs;
        # a bad argument raises with the environment as it was
        env = _env(ctx)
        new = object.__new__(type(env))
        new.__dict__.update(env.__dict__)
        _set_env(ctx, name, vector, new, pname, values)
        if new.__dict__ != env.__dict__:
            commit(ctx, UNIFORMS if pname == c.GL_TEXTURE_ENV_COLOR else SHADER)
            env.__dict__.update(new.__dict__)
    call.__name__ = call.__qualname__ = name
    return call


glTexEnvf, glTexEnvi = _tex_env("glTexEnvf", False), _tex_env("glTexEnvi", False)
glTexEnvfv, glTexEnviv = _tex_env("glTexEnvfv", True), _tex_env("glTexEnviv", True)


def glGetTexEnvfv(target, pname):
    ctx = changing("glGetTexEnvfv", NOTHING)
    if not ctx or not check_enum(ctx, "glGetTexEnvfv", target, (c.GL_TEXTURE_ENV,), "target"):
        return None
    env = _env(ctx)
    if pname == c.GL_TEXTURE_ENV_COLOR:
        return np.array(env.color, np.float32)
    simple = {c.GL_TEXTURE_ENV_MODE: env.mode, c.GL_COMBINE_RGB: env.combine_rgb, c.GL_COMBINE_ALPHA: env.combine_alpha,
              c.GL_RGB_SCALE: env.rgb_scale, c.GL_ALPHA_SCALE: env.alpha_scale}
    if pname in simple:
        return np.float32(simple[pname])
    if pname in _SOURCE_PNAMES:
        field, i = _SOURCE_PNAMES[pname]
        return np.float32(getattr(env, field)[i])
    return record(ctx, c.GL_INVALID_ENUM, "glGetTexEnvfv", f"pname {enum_name(pname)}")


def glGetTexEnviv(target, pname):
    value = glGetTexEnvfv(target, pname)
    if value is None:
        return None
    return integer_query(value, pname == c.GL_TEXTURE_ENV_COLOR)


# --- texgen ----------------------------------------------------------------------------------------------

TEXGEN_MODES = (c.GL_OBJECT_LINEAR, c.GL_EYE_LINEAR, c.GL_SPHERE_MAP, c.GL_REFLECTION_MAP, c.GL_NORMAL_MAP)


def _tex_gen(name, vector):
    def call(coord, pname, param):
        ctx = changing(name, UNIFORMS if pname in (c.GL_OBJECT_PLANE, c.GL_EYE_PLANE) else SHADER)
        if not ctx or not check_enum(ctx, name, coord, st.TEXGEN_COORDS, "coord"):
            return
        if pname in TEXGEN_MODES:   # the chapter's glTexGenfv(GL_S, GL_SPHERE_MAP, 0)
            return _mode_as_pname(ctx, name, coord, pname)
        i = st.TEXGEN_COORDS.index(coord)
        unit = ctx.state.texture.units[ctx.state.texture.active]
        if pname == c.GL_TEXTURE_GEN_MODE:
            mode = int(np.atleast_1d(param)[0]) if vector else int(param)
            if not check_enum(ctx, name, mode, TEXGEN_MODES, "GL_TEXTURE_GEN_MODE"):
                return
            if (mode == c.GL_SPHERE_MAP and coord in (c.GL_R, c.GL_Q)) or (mode in (
                    c.GL_REFLECTION_MAP, c.GL_NORMAL_MAP) and coord == c.GL_Q):
                return record(ctx, c.GL_INVALID_ENUM, name, f"{enum_name(mode)} cannot generate {enum_name(coord)}")
            unit.texgen_mode[i] = mode
        elif pname in (c.GL_OBJECT_PLANE, c.GL_EYE_PLANE):
            if not vector:
                return record(ctx, c.GL_INVALID_ENUM, name, f"{enum_name(pname)} takes 4 values (the v form)")
            plane = completed(name, pname, list(number_array(name, param)), 4, 0.0)[:4]
            if pname == c.GL_OBJECT_PLANE:
                unit.object_plane[i] = tuple(float(x) for x in plane)
            else:  # transformed by the inverse of the modelview at the call (GL 1.5, 2.11.4)
                mv = ctx.stacks[c.GL_MODELVIEW].top
                try:
                    inv = np.linalg.inv(mv)
                except np.linalg.LinAlgError:
                    inv = np.zeros((4, 4))
                unit.eye_plane[i] = tuple(float(x) for x in plane @ inv)
        else:
            record(ctx, c.GL_INVALID_ENUM, name, f"pname {enum_name(pname)} is not a texgen parameter")
    call.__name__ = call.__qualname__ = name
    return call


def _mode_as_pname(ctx, name, coord, mode):
    from .. import errata

    printed = f"{name}({enum_name(coord).split(' ')[0]}, {enum_name(mode).split(' ')[0]}, 0)"
    correct = f"glTexGeni({enum_name(coord).split(' ')[0]}, GL_TEXTURE_GEN_MODE, {enum_name(mode).split(' ')[0]})"
    if not errata.enabled():
        return record(ctx, c.GL_INVALID_ENUM, name, f"pname {enum_name(mode)} is a mode, not a parameter: "
                      f"{printed} is {correct} in GL (or call glcompat.book_mode())")
    errata.warn_once(printed, correct)
    glTexGeni(coord, c.GL_TEXTURE_GEN_MODE, mode)


glTexGenf, glTexGeni, glTexGend = (_tex_gen(n, False) for n in ("glTexGenf", "glTexGeni", "glTexGend"))
glTexGenfv, glTexGeniv, glTexGendv = (_tex_gen(n, True) for n in ("glTexGenfv", "glTexGeniv", "glTexGendv"))


def glGetTexGenfv(coord, pname):
    ctx = changing("glGetTexGenfv", NOTHING)
    if not ctx or not check_enum(ctx, "glGetTexGenfv", coord, st.TEXGEN_COORDS, "coord"):
        return None
    i = st.TEXGEN_COORDS.index(coord)
    unit = ctx.state.texture.units[ctx.state.texture.active]
    if pname == c.GL_TEXTURE_GEN_MODE:
        return np.float32(unit.texgen_mode[i])
    if pname == c.GL_OBJECT_PLANE:
        return np.array(unit.object_plane[i], np.float32)
    if pname == c.GL_EYE_PLANE:
        return np.array(unit.eye_plane[i], np.float32)
    return record(ctx, c.GL_INVALID_ENUM, "glGetTexGenfv", f"pname {enum_name(pname)}")


__all__ = [n for n in globals() if n.startswith("gl")]
