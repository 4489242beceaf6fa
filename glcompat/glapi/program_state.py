"""The fixed-function state a GLSL program reads through its built-in uniforms (GLSL 1.20, 7.4),
computed as Mesa's state tracker does (prog_statevars.c): the light products with the material's
alpha, the scene colour with the diffuse alpha, the half vector of an infinite viewer.
"""
import re

import numpy as np

from .. import constants as c
from ..renderpass import normal_matrix, normal_scale
from ..state import MAX_LIGHTS, MAX_TEXTURE_UNITS

_MEMBER = re.compile(r"glc_(\w+?)(?:\[(\d+)\])?(?:\.(\w+))?$")
_MATRIX = re.compile(r"(ModelView|Projection|ModelViewProjection|Texture)Matrix(Inverse|Transpose|InverseTranspose)?$")


def _matrix(ctx, which, unit=0):
    stacks = ctx.stacks
    if which == "ModelView":
        return stacks[c.GL_MODELVIEW].top
    if which == "Projection":
        return stacks[c.GL_PROJECTION].top
    if which == "Texture":
        return ctx.texture_stacks[unit].top
    return stacks[c.GL_PROJECTION].top @ stacks[c.GL_MODELVIEW].top


def _invert(m):
    try:
        return np.linalg.inv(m)
    except np.linalg.LinAlgError:
        return np.linalg.pinv(m)


def _glsl_matrix(m, modifier):
    """Column-major values of a matrix (math convention) with GLSL's Inverse/Transpose suffix."""
    if modifier in ("Inverse", "InverseTranspose"):
        m = _invert(m)
    if modifier in ("Transpose", "InverseTranspose"):
        m = m.T
    return np.asarray(m, np.float64).T.ravel()


def _light(lm, i, field):
    light = lm.lights[i]
    if field in ("ambient", "diffuse", "specular", "position"):
        return getattr(light, field)
    if field == "halfVector":   # normalize(normalize(position) + (0, 0, 1)), w 1
        p = np.asarray(light.position[:3], np.float64)
        n = np.linalg.norm(p)
        h = (p / n if n else p) + (0.0, 0.0, 1.0)
        n = np.linalg.norm(h)
        return tuple(h / n if n else h) + (1.0,)
    if field == "spotDirection":
        return light.spot_direction
    if field == "spotExponent":
        return light.spot_exponent
    if field == "spotCutoff":
        return light.spot_cutoff
    if field == "spotCosCutoff":
        return float(np.cos(np.radians(light.spot_cutoff)))
    k = ("constantAttenuation", "linearAttenuation", "quadraticAttenuation").index(field)
    return light.attenuation[k]


def _material(lm, back):
    return lm.back if back else lm.front


def _value(ctx, base, index, field):
    state = ctx.state
    lm = state.lighting
    m = _MATRIX.match(base)
    if m:
        which, modifier = m.group(1), m.group(2)
        if which == "Texture":
            return np.concatenate([_glsl_matrix(_matrix(ctx, which, u), modifier) for u in range(MAX_TEXTURE_UNITS)])
        return _glsl_matrix(_matrix(ctx, which), modifier)
    if base == "NormalMatrix":
        return normal_matrix(ctx.stacks[c.GL_MODELVIEW].top).T.ravel()
    if base == "NormalScale":
        return normal_scale(normal_matrix(ctx.stacks[c.GL_MODELVIEW].top))
    if base == "LightSource":
        return _light(lm, int(index), field)
    if base in ("FrontMaterial", "BackMaterial"):
        mat = _material(lm, base == "BackMaterial")
        return mat.shininess if field == "shininess" else getattr(mat, field)
    if base == "LightModel":
        return lm.model_ambient
    if base in ("FrontLightModelProduct", "BackLightModelProduct"):
        mat = _material(lm, base.startswith("Back"))
        rgb = np.asarray(mat.emission[:3]) + np.asarray(mat.ambient[:3]) * np.asarray(lm.model_ambient[:3])
        return tuple(rgb) + (mat.diffuse[3],)
    if base in ("FrontLightProduct", "BackLightProduct"):
        mat = _material(lm, base.startswith("Back"))
        light, material = getattr(lm.lights[int(index)], field), getattr(mat, field)
        return tuple(np.asarray(light[:3]) * np.asarray(material[:3])) + (material[3],)
    if base == "Fog":
        fog = state.fog
        if field == "color":
            return fog.color
        if field == "scale":
            return 1.0 / (fog.end - fog.start) if fog.end != fog.start else 3.0e38
        return getattr(fog, field)
    if base == "ClipPlane":
        return np.asarray(state.transform.clip_planes, np.float64).ravel()
    if base == "TextureEnvColor":
        return np.concatenate([state.texture.units[u].env.color for u in range(MAX_TEXTURE_UNITS)])
    plane = re.match(r"(Eye|Object)Plane([STRQ])$", base)
    if plane:
        k = "STRQ".index(plane.group(2))
        attr = "eye_plane" if plane.group(1) == "Eye" else "object_plane"
        return np.concatenate([getattr(state.texture.units[u], attr)[k] for u in range(MAX_TEXTURE_UNITS)])
    if base == "Point":
        return {"size": state.point.size, "sizeMin": 0.0, "sizeMax": 255.0, "fadeThresholdSize": 1.0,
                "distanceConstantAttenuation": 1.0, "distanceLinearAttenuation": 0.0,
                "distanceQuadraticAttenuation": 0.0}[field]
    return None


def builtin_uniforms(ctx, program):
    """(uniform name, values) for each built-in uniform ``program`` uses."""
    out = []
    for name in program:
        if not name.startswith("glc_"):
            continue
        m = _MEMBER.match(name)
        if m is None:
            continue
        base, index, field = m.groups()
        if base in ("LightSource", "FrontLightProduct", "BackLightProduct") and int(index or 0) >= MAX_LIGHTS:
            continue
        value = _value(ctx, base, index, field)
        if value is not None:
            out.append((name, value))
    return out
