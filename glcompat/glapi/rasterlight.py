"""What GL computes per vertex, on the CPU, for the vertices glcompat does not draw: the texture
coordinates texgen generates (generated_texcoords: raster positions and feedback), and the colour of
a lit raster position -- GL's lighting equation for the one vertex glRasterPos
makes, as Mesa's shade_rastpos evaluates it on the CPU (front material only; with
GL_SEPARATE_SPECULAR_COLOR the specular part would be the raster's secondary colour, which glcompat
does not keep, so it is left out -- not compared with Mesa).  Computed in float64: Mesa's float32
agrees to about 1e-7, far below 1/255."""
import numpy as np

from .. import constants as c
from .. import state as st


def generated_texcoords(ctx, unit, obj, eye, n, tex):
    """Texture coordinates (N, 4) of ``unit`` with its texgen applied (GL 2.1, 2.12.4) to object
    positions ``obj``, eye positions ``eye`` (N, 4) and eye normals ``n`` (N, 3); ``tex`` as given."""
    state, enables = ctx.state.texture.units[unit], ctx.state.texture_enables.units[unit]
    out = np.array(tex, np.float64)
    u = eye[:, :3] / np.linalg.norm(eye[:, :3], axis=1, keepdims=True).clip(1e-30)
    r = u - 2.0 * np.einsum("ij,ij->i", n, u)[:, None] * n
    m = 2.0 * np.sqrt(r[:, 0] ** 2 + r[:, 1] ** 2 + (r[:, 2] + 1.0) ** 2)
    for k, cap in enumerate(st.TEXGEN_CAPS):
        if not enables[cap]:
            continue
        mode = state.texgen_mode[k]
        if mode == c.GL_OBJECT_LINEAR:
            out[:, k] = obj @ np.asarray(state.object_plane[k], np.float64)
        elif mode == c.GL_EYE_LINEAR:
            out[:, k] = eye @ np.asarray(state.eye_plane[k], np.float64)
        elif mode == c.GL_SPHERE_MAP and k < 2:
            out[:, k] = r[:, k] / np.where(m > 0, m, 1.0) + 0.5
        elif mode == c.GL_REFLECTION_MAP and k < 3:
            out[:, k] = r[:, k]
        elif mode == c.GL_NORMAL_MAP and k < 3:
            out[:, k] = n[:, k]
    return out


def _unit(v):
    length = np.linalg.norm(v)
    return v / length if length > 1e-6 else v


def _spot(light, vp):
    """The spotlight factor of a light seen along -vp (1 without a spot cutoff, 0 outside the cone)."""
    if light.spot_cutoff == 180.0:
        return 1.0
    cos_angle = float(np.dot(-vp, _unit(np.asarray(light.spot_direction, np.float64))))
    if cos_angle < np.cos(np.radians(light.spot_cutoff)):
        return 0.0
    return cos_angle ** light.spot_exponent


def _toward(light, vertex):
    """(unit vector from the vertex to the light, attenuation, positional)."""
    position = np.asarray(light.position, np.float64)
    if position[3] == 0.0:
        vp = _unit(position[:3])
        return vp, _spot(light, vp), False
    vp = position[:3] - vertex[:3]
    d = float(np.linalg.norm(vp))
    vp = vp / d if d > 1e-6 else vp
    k0, k1, k2 = light.attenuation
    return vp, _spot(light, vp) / (k0 + d * (k1 + d * k2)), True


def _specular(lm, light, material, normal, vp, vertex, positional):
    if lm.local_viewer:
        h = vp - _unit(vertex[:3])
    else:
        h = vp + np.array([0.0, 0.0, 1.0]) if positional else _unit(vp + np.array([0.0, 0.0, 1.0]))
    n_dot_h = float(np.dot(normal, h))
    if n_dot_h <= 0.0:
        return np.zeros(3)
    n_dot_h /= np.linalg.norm(h)
    coef = n_dot_h ** material.shininess
    return coef * np.asarray(light.specular[:3]) * np.asarray(material.specular[:3]) if coef > 1e-10 else np.zeros(3)


def lit_color(ctx, vertex, normal, material=None, dim=True):
    """The raster colour (r, g, b, a) at ``vertex`` (the coordinates Mesa lights: see bitmap._lit)
    with the eye-space ``normal``; ``material`` instead of the front one (a back face, or colour
    material); ``dim=False`` keeps the lights Mesa's raster position skips (attenuated below 1e-3),
    as its vertex program does not skip them."""
    lm = ctx.state.lighting
    m = lm.front if material is None else material
    color = np.asarray(m.emission[:3], np.float64) + np.asarray(m.ambient[:3]) * np.asarray(lm.model_ambient[:3])
    separate = lm.color_control == c.GL_SEPARATE_SPECULAR_COLOR
    for i, light in enumerate(lm.lights):
        if not ctx.state.enable.caps[st.LIGHT_CAPS[i]]:
            continue
        vp, attenuation, positional = _toward(light, vertex)
        if dim and attenuation < 1e-3:
            continue
        ambient = np.asarray(light.ambient[:3]) * np.asarray(m.ambient[:3])
        n_dot_vp = float(np.dot(normal, vp))
        if n_dot_vp < 0.0:
            color += attenuation * ambient
            continue
        contrib = ambient + n_dot_vp * np.asarray(light.diffuse[:3]) * np.asarray(m.diffuse[:3])
        if not separate:
            contrib = contrib + _specular(lm, light, m, normal, vp, vertex, positional)
        color += attenuation * contrib
    return tuple(np.clip(np.append(color, m.diffuse[3]), 0.0, 1.0))
