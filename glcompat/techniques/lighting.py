"""GL's lighting equation (GL 1.5, 2.14.1) and fog (3.10) in float64, vectorized over points: the
float64 references of techniques that light with glcompat's own GL state.

``GLScene.current()`` takes that state as the render-pass seam hands it out (lights in eye space,
the front material, the light model, fog), so a reference is lit by the lights glLight set.
"""
from dataclasses import dataclass

import numpy as np

from glcompat import constants as c


@dataclass
class GLScene:
    """The lighting and fog state of a context, as uniform-ready values (see glcompat.renderpass)."""
    lights: list
    material: dict
    model_ambient: tuple
    local_viewer: bool
    separate_specular: bool
    fog: dict
    modelview: np.ndarray
    projection: np.ndarray
    viewport: tuple

    @classmethod
    def current(cls):
        """The current context's state (read through ``ctx.custom_pass()``)."""
        import glcompat

        with glcompat.current_context().custom_pass() as p:
            return cls(p.lights, p.material["front"], p.lighting["model_ambient"], p.lighting["local_viewer"],
                       p.lighting["separate_specular"], p.fog, p.modelview, p.projection, p.viewport)


def camera(g, glu, eye, fovy=32.0, near=1.0, far=10.0, lights=()):
    """A perspective view of the origin from ``eye`` with z up, through GL namespace ``g`` (glcompat's
    or PyOpenGL's) and its GLU: the projection, then ``lights`` ((GL_LIGHTi, position) pairs) placed in
    eye space before the look-at, and the depth test on."""
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    glu.gluPerspective(fovy, 1, near, far)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    for light, position in lights:
        g.glLightfv(light, g.GL_POSITION, tuple(position))
    glu.gluLookAt(*eye, 0, 0, 0, 0, 0, 1)
    g.glEnable(g.GL_DEPTH_TEST)


def _spot(light, vp):
    if light["spot_cutoff"] == 180.0:
        return 1.0
    s = -vp @ np.asarray(light["spot_direction"], np.float64)
    with np.errstate(invalid="ignore"):
        return np.where(s >= light["spot_cos_cutoff"], np.abs(s) ** light["spot_exponent"], 0.0)


def _toward_light(light, eye):
    """(unit vector to the light, attenuation) per point."""
    p = np.asarray(light["position"], np.float64)
    if p[3] == 0.0:
        return np.broadcast_to(p[:3] / np.linalg.norm(p[:3]), eye.shape), np.ones(len(eye))
    d = p[:3] - eye
    dist = np.linalg.norm(d, axis=1)
    k0, k1, k2 = light["attenuation"]
    return d / dist[:, None], 1.0 / (k0 + k1 * dist + k2 * dist * dist)


def lit(eye, n, scene, specular=True):
    """RGBA per point for eye-space positions ``eye`` and unit normals ``n`` (N, 3), clamped as GL
    clamps; ``specular=False`` leaves the specular term out (what DOT3 computes lacks it)."""
    m = {k: np.asarray(v, np.float64) for k, v in scene.material.items()}
    primary = np.broadcast_to(m["emission"][:3] + m["ambient"][:3] * np.asarray(scene.model_ambient[:3]),
                              eye.shape).copy()
    secondary = np.zeros_like(primary)
    view = -eye / np.linalg.norm(eye, axis=1, keepdims=True) if scene.local_viewer else np.array([0, 0, 1.0])
    for light in scene.lights:
        vp, att = _toward_light(light, eye)
        att = att * _spot(light, vp)
        primary += att[:, None] * m["ambient"][:3] * np.asarray(light["ambient"][:3])
        ndotl = np.einsum("ij,ij->i", n, vp)
        front = ndotl > 0
        primary += (att * np.maximum(ndotl, 0))[:, None] * m["diffuse"][:3] * np.asarray(light["diffuse"][:3])
        if specular:
            h = vp + view
            h = h / np.linalg.norm(h, axis=1, keepdims=True)
            ndoth = np.maximum(np.einsum("ij,ij->i", n, h), 0.0)
            f = ndoth ** m["shininess"] if m["shininess"] != 0 else np.ones(len(n))
            secondary += (att * f * front)[:, None] * m["specular"][:3] * np.asarray(light["specular"][:3])
    if scene.separate_specular:
        rgb = np.clip(primary, 0, 1) + np.clip(secondary, 0, 1)
    else:
        rgb = np.clip(primary + secondary, 0, 1)
    return np.concatenate([rgb, np.full((len(n), 1), np.clip(m["diffuse"][3], 0, 1))], axis=1)


def fogged(rgba, eye, fog):
    """GL's fog on colours at eye-space positions (the eye-plane distance |z|, as Mesa)."""
    if not fog["enabled"]:
        return rgba
    z = np.abs(eye[:, 2])
    if fog["mode"] == c.GL_LINEAR:
        f = (fog["end"] - z) * fog["scale"]   # scale -1 where end == start: z - end, as Mesa
    elif fog["mode"] == c.GL_EXP:
        f = np.exp(-fog["density"] * z)
    else:
        f = np.exp(-(fog["density"] * z) ** 2)
    f = np.clip(f, 0, 1)[:, None]
    out = rgba.copy()
    out[:, :3] = f * rgba[:, :3] + (1 - f) * np.asarray(fog["color"][:3])
    return out
