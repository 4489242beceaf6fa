"""Billboards of 9.12 (smoke) and 9.13 (vapor trails): a particle system's active list drawn as
camera-facing textured quads, all of a system in one vertex-array draw through the public GL
namespace, so that fog, the texture environment, blending and the depth test apply to them as to
any geometry.

    puff = puff_texture(radial_puff(64))                # or load_puff("puff.png"), gas_puff(...)
    style = smoke(puff, color=(0.75, 0.75, 0.78))       # GL_MODULATE, blended, no depth writes
    style.draw(system)                                  # with the current modelview and projection

The quads are built in float64 from the current modelview: ``"spherical"`` billboards face the eye
point; ``"cylindrical"`` ones turn about an axis (upright, like a column of smoke seen from a
plane) to face it as nearly as that allows.  Sorted back to front when blending is on.
"""
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .particles import ParticleSystem, Particles, finite, vector3

MODES = ("spherical", "cylindrical")
CORNERS = np.array([(-1, -1), (1, -1), (1, 1), (-1, 1)], np.float64)   # in (right, up), counter-clockwise
TRIANGLES = np.array([0, 1, 2, 0, 2, 3], np.uint32)                      # two triangles per quad
TEXCOORDS = (CORNERS + 1) / 2


def _gl(gl):
    if gl is None:
        from glcompat import gl
    return gl


def _unit(v, what):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    if np.any(n == 0):
        raise ValueError(f"{what} has no direction (a zero vector)")
    return v / n


def camera(modelview):
    """(eye position, right, up, back) in the modelview's object space (the world): the inverse
    modelview's translation and its unit x, y and z axes."""
    inverse = np.linalg.inv(finite(modelview, "the modelview"))
    axes = _unit(inverse[:3, :3].T, "the modelview's inverse")
    return inverse[:3, 3], axes[0], axes[1], axes[2]


def _dot(a, b):
    return np.einsum("ij,ij->i", a, np.broadcast_to(b, a.shape))


def _cross(a, b):
    """Row-wise a x b of (N, 3) arrays (or a 3-vector against rows): np.cross without its overhead."""
    a, b = np.broadcast_arrays(a, b)
    out = np.empty(a.shape)
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


def _project_out(v, axis):
    return v - _dot(v, axis)[:, None] * axis


def _normalize_or(v, fallback, scale=1.0):
    """Rows of ``v`` made unit; rows too short to have a direction -- 1e-9 of ``scale`` (a number,
    or one per row: the size of the coordinates they came from) -- become those of ``fallback`` (a
    vector, rows, or a callable giving them, called only when some row needs it)."""
    n = np.sqrt(_dot(v, v))
    short = n <= 1e-9 * np.asarray(scale)
    out = v / np.where(short, 1.0, n)[:, None]
    if short.any():
        fallback = fallback() if callable(fallback) else fallback
        out[short] = fallback[short] if np.ndim(fallback) == 2 else fallback
    return out


def billboard_axes(positions, modelview, mode="spherical", axis=(0, 1, 0)):
    """Unit (right, up) vectors (N, 3) each of the billboards at ``positions`` (N, 3).

    spherical: the quad's normal points at the eye; up is the camera's up made perpendicular to it.
    A billboard at the eye (no direction to it) is parallel to the screen; one straight above or
    below the eye takes the camera's right.  cylindrical: up is ``axis``; the quad turns about it
    towards the eye; with the eye on the axis's line it takes the camera's right."""
    eye, right_cam, up_cam, back_cam = camera(modelview)
    positions = finite(positions, "billboard positions").reshape(-1, 3)
    to_eye = eye - positions
    scale = np.maximum(max(1.0, float(np.linalg.norm(eye))), np.sqrt(_dot(positions, positions)))
    if mode == "spherical":
        normal = _normalize_or(to_eye, back_cam, scale)
        right = _normalize_or(_cross(up_cam, normal),      # straight above or below the eye: the camera's right
                              lambda: _normalize_or(_project_out(np.broadcast_to(right_cam, normal.shape), normal),
                                                    up_cam))
        return right, _cross(normal, right)
    if mode == "cylindrical":
        up = _unit(vector3(axis, "axis"), "the cylindrical billboards' axis")
        facing = _project_out(to_eye, up)
        sideways = _normalize_or(_project_out(right_cam[None], up), _cross(up[None], back_cam))[0]
        right = _normalize_or(_cross(up, facing), sideways, scale)
        return right, np.broadcast_to(up, right.shape)
    raise ValueError(f"billboard mode must be one of {', '.join(MODES)}, got {mode!r}")


def billboard_corners(particles, modelview, mode="spherical", axis=(0, 1, 0)):
    """The (N, 4, 3) float64 corners of each particle's quad: the centre +- size / 2 along its
    right and up turned by its angle, counter-clockwise as seen from the eye (texture coordinates
    (0, 0), (1, 0), (1, 1), (0, 1))."""
    return _quad_points(particles, modelview, mode, axis, CORNERS, np.float64)


def _quad_points(particles, modelview, mode, axis, pattern, dtype):
    """centre + pattern[k, 0] * half right + pattern[k, 1] * half up for each quad and each row k."""
    right, up = billboard_axes(particles.position, modelview, mode, axis)
    half = 0.5 * particles.size[:, None]
    c, s = np.cos(particles.angle)[:, None] * half, np.sin(particles.angle)[:, None] * half
    right, up = c * right + s * up, c * up - s * right
    out = np.empty((len(right), len(pattern), 3), dtype)
    position = particles.position
    if pattern is CORNERS:   # (-1, -1), (1, -1), (1, 1), (-1, 1): two sums, four rows written in place
        diagonal, other = right + up, right - up
        np.subtract(position, diagonal, out=out[:, 0])
        np.add(position, other, out=out[:, 1])
        np.add(position, diagonal, out=out[:, 2])
        np.subtract(position, other, out=out[:, 3])
        return out
    for k, (a, b) in enumerate(pattern):
        out[:, k] = position + a * right + b * up
    return out


def back_to_front(positions, modelview):
    """The order that draws the farthest first: increasing eye-space z (stable for equal depths)."""
    depth = positions @ np.asarray(modelview, np.float64)[2, :3]
    order = np.argsort(depth)          # the faster unstable sort; a stable one where depths tie
    ordered = depth[order]
    if len(ordered) > 1 and (np.any(ordered[1:] == ordered[:-1]) or np.isnan(ordered[-1])):
        order = np.argsort(depth, kind="stable")   # (NaN depths, sorted last, tie too)
    return order


def vertex_arrays(particles, modelview, color=(1, 1, 1, 1), mode="spherical", axis=(0, 1, 0), sort=False):
    """float32 (vertices (4N, 3), texture coordinates (4N, 2), colours (4N, 4)) of the particles'
    quads, corners counter-clockwise, and the uint32 indices (6N,) of their triangles; each colour
    is ``color`` with its alpha times the particle's opacity."""
    rgba = finite(color, "color").ravel()
    if rgba.shape not in ((3,), (4,)):
        raise ValueError(f"color must be RGB or RGBA, got {rgba.tolist()}")
    rgba = np.append(rgba, 1.0)[:4]
    if sort and len(particles):
        particles = particles.take(back_to_front(particles.position, modelview))
    n = len(particles)
    vertices = _quad_points(particles, modelview, mode, axis, CORNERS, np.float32).reshape(-1, 3)
    colors = np.empty((n, 4, 4), np.float32)
    colors[:, :, :3] = rgba[:3]
    colors[:, :, 3] = (rgba[3] * particles.opacity)[:, None]
    return vertices, quad_texcoords(n), colors.reshape(-1, 4), quad_indices(n)


@lru_cache(maxsize=8)
def quad_texcoords(n):
    """(0, 0), (1, 0), (1, 1), (0, 1) for each of n quads, float32 (4n, 2), read-only (kept)."""
    texcoords = np.tile(TEXCOORDS.astype(np.float32), (n, 1))
    texcoords.flags.writeable = False
    return texcoords


@lru_cache(maxsize=8)
def quad_indices(n):
    """The triangles (0, 1, 2) (0, 2, 3) of each of n quads of 4 vertices, uint32 (6n,), read-only
    (kept: a system draws the same count frame after frame)."""
    indices = (np.arange(n, dtype=np.uint32)[:, None] * 4 + TRIANGLES).ravel()
    indices.flags.writeable = False
    return indices


def _active(system):
    if isinstance(system, ParticleSystem):
        return system.particles()
    if isinstance(system, Particles):
        return system
    raise TypeError(f"billboards draw a ParticleSystem or its Particles, got {type(system).__name__}")


def current_modelview(gl=None):
    """The current modelview as a float64 (4, 4) matrix (GL returns it column by column)."""
    g = _gl(gl)
    return np.array(g.glGetFloatv(g.GL_MODELVIEW_MATRIX), np.float64).reshape(4, 4).T


_ARRAYS = ("GL_VERTEX_ARRAY", "GL_TEXTURE_COORD_ARRAY", "GL_COLOR_ARRAY")


def draw_billboards(system, color=(1, 1, 1, 1), mode="spherical", axis=(0, 1, 0), sort=None, gl=None):
    """Draw a ParticleSystem's live particles (or a Particles) with the current GL state and
    modelview: glVertexPointer, glTexCoordPointer, glColorPointer and one glDrawElements(GL_TRIANGLES)
    (4 vertices a quad: GL gathers a third fewer than with glDrawArrays' 6).
    ``sort``: back to front; None sorts when GL_BLEND is enabled.  ``gl``: the GL namespace
    (glcompat.gl by default; any with the GL 1.1 calls, PyOpenGL's included).  The vertex, texture
    coordinate and colour arrays are left disabled.  Returns how many billboards were drawn."""
    g = _gl(gl)
    particles = _active(system)
    if len(particles) == 0:
        return 0
    if sort is None:
        sort = bool(g.glIsEnabled(g.GL_BLEND))
    vertices, texcoords, colors, indices = vertex_arrays(particles, current_modelview(g), color, mode, axis, sort)
    for name in _ARRAYS:
        g.glEnableClientState(getattr(g, name))
    g.glVertexPointer(3, g.GL_FLOAT, 0, vertices)
    g.glTexCoordPointer(2, g.GL_FLOAT, 0, texcoords)
    g.glColorPointer(4, g.GL_FLOAT, 0, colors)
    g.glDrawElements(g.GL_TRIANGLES, len(indices), g.GL_UNSIGNED_INT, indices)
    for name in _ARRAYS:   # glcompat answers glIsEnabled for capabilities, not for client arrays
        g.glDisableClientState(getattr(g, name))
    return len(particles)


# --- styles: the GL state of smoke and of vapor trails ---------------------------------------------------

@dataclass
class BillboardStyle:
    """How a system's billboards are drawn: ``texture`` (a glcompat texture name, or None) under
    GL_MODULATE, ``color`` (RGBA: the smoke's colour, and its alpha the overall transparency),
    blending ``blend`` (GL names of the source and destination factors), depth writes off unless
    ``depth_write``.  ``draw`` sets that state inside glPushAttrib / glPopAttrib, so that what the
    scene set (fog, the depth test, lighting ...) applies and nothing leaks out."""
    texture: int = None
    color: tuple = (1.0, 1.0, 1.0, 1.0)
    mode: str = "spherical"
    axis: tuple = (0.0, 1.0, 0.0)
    blend: tuple = ("GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA")
    depth_write: bool = False
    soft: float = None

    def draw(self, system, gl=None):
        """Draw ``system`` (a ParticleSystem or Particles); returns how many billboards."""
        g = _gl(gl)
        if self.soft is None:
            return self._draw(system, g)
        import glcompat.gl
        from .softparticles import soft_particles

        if g is not glcompat.gl:
            raise ValueError("soft particles read the depth through glcompat's render pass: draw them with glcompat.gl")
        with soft_particles(self.soft):
            return self._draw(system, g)

    def _draw(self, system, g):
        # GL_TEXTURE_BIT would save every unit's whole state (most of a push's cost): the binding
        # and the environment mode this changes are put back by hand instead
        g.glPushAttrib(g.GL_ENABLE_BIT | g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        texture = _TextureState(g) if self.texture is not None else None
        try:
            if texture:
                g.glEnable(g.GL_TEXTURE_2D)
                g.glBindTexture(g.GL_TEXTURE_2D, int(self.texture))
                g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_MODULATE)
            g.glEnable(g.GL_BLEND)
            g.glBlendFunc(getattr(g, self.blend[0]), getattr(g, self.blend[1]))
            g.glDepthMask(g.GL_TRUE if self.depth_write else g.GL_FALSE)
            return draw_billboards(system, self.color, self.mode, self.axis, sort=True, gl=g)
        finally:
            if texture:
                texture.restore()
            g.glPopAttrib()


class _TextureState:
    """The 2-D texture binding and the texture environment mode of the active unit, to put back."""

    def __init__(self, g):
        self.g = g
        self.binding = int(np.ravel(g.glGetIntegerv(g.GL_TEXTURE_BINDING_2D))[0])
        self.mode = int(np.ravel(g.glGetTexEnviv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE))[0])

    def restore(self):
        self.g.glBindTexture(self.g.GL_TEXTURE_2D, self.binding)
        self.g.glTexEnvi(self.g.GL_TEXTURE_ENV, self.g.GL_TEXTURE_ENV_MODE, self.mode)


def smoke(texture, color=(0.8, 0.8, 0.82), opacity=0.8, mode="spherical", axis=(0, 1, 0), soft=None):
    """9.12: a luminance-alpha puff modulated by the quad's colour and alpha."""
    return BillboardStyle(texture, tuple(color[:3]) + (float(opacity),), mode, tuple(axis), soft=soft)


def vapor_trail(texture, opacity=0.9, mode="spherical", soft=None):
    """9.13: an alpha-only texture modulating white billboards."""
    return BillboardStyle(texture, (1.0, 1.0, 1.0, float(opacity)), mode, soft=soft)
