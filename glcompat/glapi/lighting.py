"""Lighting state: glLight, glLightModel, glMaterial, glColorMaterial and their queries.

Light positions and spot directions are transformed by the modelview matrix current at the call
(GL 1.5, 2.14.1) and kept in eye coordinates; everything is checked as the spec says.
"""
import numpy as np

from .. import constants as c
from .. import state as st
from ..errors import record
from . import vertex
from .common import NOTHING, SHADER, UNIFORMS, assign, assign_fields, changing, check_enum, checked, commit, completed, \
    enum_name, integer_query, number_array, real

_COLOR_PARAMS = (c.GL_AMBIENT, c.GL_DIFFUSE, c.GL_SPECULAR)
_LIGHT_SIZES = {c.GL_AMBIENT: 4, c.GL_DIFFUSE: 4, c.GL_SPECULAR: 4, c.GL_POSITION: 4, c.GL_SPOT_DIRECTION: 3,
                c.GL_SPOT_EXPONENT: 1, c.GL_SPOT_CUTOFF: 1, c.GL_CONSTANT_ATTENUATION: 1,
                c.GL_LINEAR_ATTENUATION: 1, c.GL_QUADRATIC_ATTENUATION: 1}
_MODEL_SIZES = {c.GL_LIGHT_MODEL_AMBIENT: 4, c.GL_LIGHT_MODEL_LOCAL_VIEWER: 1, c.GL_LIGHT_MODEL_TWO_SIDE: 1,
                c.GL_LIGHT_MODEL_COLOR_CONTROL: 1}
_MATERIAL_SIZES = {c.GL_AMBIENT: 4, c.GL_DIFFUSE: 4, c.GL_SPECULAR: 4, c.GL_EMISSION: 4, c.GL_SHININESS: 1,
                   c.GL_AMBIENT_AND_DIFFUSE: 4}
FACES = (c.GL_FRONT, c.GL_BACK, c.GL_FRONT_AND_BACK)
def _int_color(v):
    """Integer colour components map [-2^31, 2^31-1] to [-1, 1] (GL table 2.9)."""
    return (2.0 * v + 1.0) / 4294967295.0


def _params(name, pname, params, sizes, vector, integer, colors=()):
    """The ``params`` of a scalar or vector call as floats, or None after the GL error."""
    ctx = checked(name)
    if not ctx:
        return None, None
    if pname not in sizes or (not vector and sizes[pname] != 1):
        record(ctx, c.GL_INVALID_ENUM, name, f"pname {enum_name(pname)} is not accepted by {name}")
        return None, None
    values = [params] if not vector else list(number_array(name, params))
    values = completed(name, pname, values, sizes[pname], 1.0)
    try:
        values = [real(v) for v in values[:sizes[pname]]]
    except (TypeError, ValueError):
        raise TypeError(f"{name}: params must be numbers, got {params!r}") from None
    if integer and pname in colors:
        values = [_int_color(v) for v in values]
    return ctx, values


def _light(ctx, name, light):
    if light in st.LIGHT_CAPS:
        return ctx.state.lighting.lights[light - c.GL_LIGHT0]
    record(ctx, c.GL_INVALID_ENUM, name, f"light must be GL_LIGHT0..GL_LIGHT7, got {enum_name(light)}")
    return None


def _set_light(name, vector, integer):
    def call(light, pname, params):
        ctx, v = _params(name, pname, params, _LIGHT_SIZES, vector, integer, _COLOR_PARAMS)
        if ctx is None:
            return
        lt = _light(ctx, name, light)
        if lt is None:
            return
        mv = ctx.stacks[c.GL_MODELVIEW].top
        if pname in _COLOR_PARAMS:
            field = {c.GL_AMBIENT: "ambient", c.GL_DIFFUSE: "diffuse", c.GL_SPECULAR: "specular"}[pname]
            assign(ctx, lt, field, tuple(v), UNIFORMS)
        elif pname == c.GL_POSITION:   # w = 0 or not is part of the shader key
            assign(ctx, lt, "position", tuple(float(x) for x in mv @ np.array(v)))
        elif pname == c.GL_SPOT_DIRECTION:
            assign(ctx, lt, "spot_direction", tuple(float(x) for x in mv[:3, :3] @ np.array(v)), UNIFORMS)
        # The range checks are Mesa's comparisons, which NaN passes: Mesa takes NaN parameters.
        elif pname == c.GL_SPOT_EXPONENT:
            if v[0] < 0.0 or v[0] > 128.0:
                return record(ctx, c.GL_INVALID_VALUE, name, f"GL_SPOT_EXPONENT must be in [0, 128], got {v[0]}")
            assign(ctx, lt, "spot_exponent", v[0], UNIFORMS)
        elif pname == c.GL_SPOT_CUTOFF:
            if v[0] < 0.0 or (v[0] > 90.0 and v[0] != 180.0):
                return record(ctx, c.GL_INVALID_VALUE, name, f"GL_SPOT_CUTOFF must be in [0, 90] or 180, got {v[0]}")
            assign(ctx, lt, "spot_cutoff", v[0])   # 180 or not is part of the key
        else:
            if v[0] < 0.0:
                return record(ctx, c.GL_INVALID_VALUE, name, f"{enum_name(pname)} must be >= 0, got {v[0]}")
            k = [c.GL_CONSTANT_ATTENUATION, c.GL_LINEAR_ATTENUATION, c.GL_QUADRATIC_ATTENUATION].index(pname)
            att = list(lt.attenuation)
            att[k] = v[0]
            assign(ctx, lt, "attenuation", tuple(att))   # attenuated or not is part of the key
    call.__name__ = call.__qualname__ = name
    return call


glLightf, glLighti = _set_light("glLightf", False, False), _set_light("glLighti", False, True)
glLightfv, glLightiv = _set_light("glLightfv", True, False), _set_light("glLightiv", True, True)


def _set_model(name, vector, integer):
    def call(pname, params):
        ctx, v = _params(name, pname, params, _MODEL_SIZES, vector, integer, (c.GL_LIGHT_MODEL_AMBIENT,))
        if ctx is None:
            return
        lm = ctx.state.lighting
        if pname == c.GL_LIGHT_MODEL_AMBIENT:
            assign(ctx, lm, "model_ambient", tuple(v), UNIFORMS)
        elif pname == c.GL_LIGHT_MODEL_LOCAL_VIEWER:
            assign(ctx, lm, "local_viewer", v[0] != 0.0)
        elif pname == c.GL_LIGHT_MODEL_TWO_SIDE:
            assign(ctx, lm, "two_side", v[0] != 0.0)
        elif check_enum(ctx, name, int(v[0]), (c.GL_SINGLE_COLOR, c.GL_SEPARATE_SPECULAR_COLOR),
                        "GL_LIGHT_MODEL_COLOR_CONTROL"):
            assign(ctx, lm, "color_control", int(v[0]))
    call.__name__ = call.__qualname__ = name
    return call


glLightModelf, glLightModeli = _set_model("glLightModelf", False, False), _set_model("glLightModeli", False, True)
glLightModelfv, glLightModeliv = _set_model("glLightModelfv", True, False), _set_model("glLightModeliv", True, True)

_MATERIAL_FIELDS = {c.GL_AMBIENT: ("ambient",), c.GL_DIFFUSE: ("diffuse",), c.GL_SPECULAR: ("specular",),
                    c.GL_EMISSION: ("emission",), c.GL_AMBIENT_AND_DIFFUSE: ("ambient", "diffuse")}


def materials(lighting, face):
    return {c.GL_FRONT: [lighting.front], c.GL_BACK: [lighting.back],
            c.GL_FRONT_AND_BACK: [lighting.front, lighting.back]}[face]


def _set_material(name, vector, integer):
    def call(face, pname, params):
        import glcompat.context as _context

        if _context.current().in_begin:
            raise NotImplementedError(f"{name} between glBegin and glEnd is not emulated; "
                                      "use glColorMaterial for per-vertex materials")
        ctx, v = _params(name, pname, params, _MATERIAL_SIZES, vector, integer, tuple(_MATERIAL_FIELDS))
        if ctx is None or not check_enum(ctx, name, face, FACES, "face"):
            return
        if pname == c.GL_SHININESS and (v[0] < 0.0 or v[0] > 128.0):   # NaN passes, as in Mesa
            return record(ctx, c.GL_INVALID_VALUE, name, f"GL_SHININESS must be in [0, 128], got {v[0]}")
        for mat in materials(ctx.state.lighting, face):
            if pname == c.GL_SHININESS:   # lit, to or from 0: a key field (ShaderKey.shininess_zero)
                keyed = ctx.state.enable.caps[c.GL_LIGHTING] and (mat.shininess == 0.0) != (v[0] == 0.0)
                assign(ctx, mat, "shininess", v[0], SHADER if keyed else UNIFORMS)
            else:
                assign_fields(ctx, mat, UNIFORMS, **{f: tuple(v) for f in _MATERIAL_FIELDS[pname]})
    call.__name__ = call.__qualname__ = name
    return call


glMaterialf, glMateriali = _set_material("glMaterialf", False, False), _set_material("glMateriali", False, True)
glMaterialfv, glMaterialiv = _set_material("glMaterialfv", True, False), _set_material("glMaterialiv", True, True)


def glColorMaterial(face, mode):
    ctx = checked("glColorMaterial")
    if ctx and check_enum(ctx, "glColorMaterial", face, FACES, "face") and check_enum(
            ctx, "glColorMaterial", mode, tuple(_MATERIAL_FIELDS), "mode"):
        lm = ctx.state.lighting
        if (lm.color_material_face, lm.color_material_mode) == (int(face), int(mode)):
            return   # redundant: the batch goes on, as in Mesa
        commit(ctx)
        sync_color_material(ctx)
        lm.color_material_face, lm.color_material_mode = int(face), int(mode)


def sync_color_material(ctx):
    """With GL_COLOR_MATERIAL on, the tracked material properties follow the current colour; GL
    keeps them, so they are written back before the tracking changes and before a query."""
    lm = ctx.state.lighting
    if ctx.state.enable.caps[c.GL_COLOR_MATERIAL]:
        color = tuple(float(x) for x in vertex.save_current()[0])
        for mat in materials(lm, lm.color_material_face):
            for f in _MATERIAL_FIELDS[lm.color_material_mode]:
                setattr(mat, f, color)


def _get(name, getter, sizes, integer):
    def call(which, pname):
        ctx = changing(name, NOTHING)
        if not ctx:
            return None
        if pname not in sizes or pname == c.GL_AMBIENT_AND_DIFFUSE:
            return record(ctx, c.GL_INVALID_ENUM, name, f"pname {enum_name(pname)} is not accepted by {name}")
        values = getter(ctx, which, pname)
        if values is None:
            return None
        out = np.asarray(values, dtype=np.float64)
        if integer:
            colors = pname in _COLOR_PARAMS or pname == c.GL_EMISSION
            out = integer_query(out, colors)
        else:
            out = out.astype(np.float32)
        return out if out.size > 1 else out[0]
    call.__name__ = call.__qualname__ = name
    return call


def _light_values(ctx, light, pname):
    lt = _light(ctx, "glGetLight", light)
    if lt is None:
        return None
    return {c.GL_AMBIENT: lt.ambient, c.GL_DIFFUSE: lt.diffuse, c.GL_SPECULAR: lt.specular,
            c.GL_POSITION: lt.position, c.GL_SPOT_DIRECTION: lt.spot_direction,
            c.GL_SPOT_EXPONENT: [lt.spot_exponent], c.GL_SPOT_CUTOFF: [lt.spot_cutoff],
            c.GL_CONSTANT_ATTENUATION: [lt.attenuation[0]], c.GL_LINEAR_ATTENUATION: [lt.attenuation[1]],
            c.GL_QUADRATIC_ATTENUATION: [lt.attenuation[2]]}[pname]


def _material_values(ctx, face, pname):
    if not check_enum(ctx, "glGetMaterial", face, (c.GL_FRONT, c.GL_BACK), "face"):
        return None
    sync_color_material(ctx)
    mat = materials(ctx.state.lighting, face)[0]
    return [mat.shininess] if pname == c.GL_SHININESS else getattr(mat, _MATERIAL_FIELDS[pname][0])


glGetLightfv = _get("glGetLightfv", _light_values, _LIGHT_SIZES, False)
glGetLightiv = _get("glGetLightiv", _light_values, _LIGHT_SIZES, True)
glGetMaterialfv = _get("glGetMaterialfv", _material_values, _MATERIAL_SIZES, False)
glGetMaterialiv = _get("glGetMaterialiv", _material_values, _MATERIAL_SIZES, True)

__all__ = [n for n in globals() if n.startswith("gl")]
