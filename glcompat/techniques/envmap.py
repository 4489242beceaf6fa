"""Exercise 9.4: environment mapping against ray tracing.  A mirror sphere near other objects, drawn
by GL with a sphere map (GL_SPHERE_MAP texgen) and a cube map (GL_REFLECTION_MAP texgen), each map
made by tracing the environment in float64 from the sphere's centre, and ray traced per pixel.

An environment map stores what is seen in each direction from one point (the centre): it assumes
the environment is infinitely far.  A reflected ray really starts on the sphere's surface, up to a
radius away from the centre, so objects near the sphere appear displaced in the map's reflection
(parallax); that is where the difference image is large.  A convex mirror never reflects itself,
so the sphere shows no self-reflection either way; what a map can never show is a concave or a
second mirror's reflections of the first (reflections of reflections): the traced image here
stops at one bounce too, so that the difference is the parallax alone.

    env = Environment.default()
    texels = sphere_map(env, centre, modelview, 256)   # GL's sphere map for this view
    faces = cube_map(env, centre, 128)                   # six faces, GL's orientation
    image, hit = ray_traced(env, mirror, scene, w, h)    # the truth; lookup_reference: the map's assumption
"""
from dataclasses import dataclass, field

import numpy as np

from glcompat.techniques.bump_render import pixel_rays
from glcompat.techniques.twopart import Sphere

SUN = np.array([0.4, -0.5, 0.77]) / np.linalg.norm([0.4, -0.5, 0.77])


@dataclass
class Environment:
    """Matte spheres (centre, radius, rgb), a checkered floor z = floor_z out to floor_extent, and a
    sky; lit by a fixed sun, so that what a point sees in a direction does not depend on the viewer."""
    spheres: list = field(default_factory=list)
    floor_z: float = -1.2
    floor_extent: float = 8.0
    checker: float = 0.6

    @classmethod
    def default(cls):
        return cls([((1.9, 0.4, -0.4), 0.6, (0.9, 0.25, 0.2)), ((-1.2, 1.5, 0.2), 0.5, (0.2, 0.75, 0.3)),
                    ((0.2, 3.5, 0.8), 0.9, (0.25, 0.35, 0.9))])

    def _sky(self, d):
        z = np.clip(d[:, 2], 0, 1)[:, None]
        sky = (1 - z) * np.array([0.85, 0.88, 0.95]) + z * np.array([0.25, 0.45, 0.85])
        return np.where(d[:, 2:3] < 0, np.array([0.3, 0.3, 0.32]), sky)

    def trace(self, o, d):
        """The colour seen from each origin along each unit direction (N, 3)."""
        best = np.full(len(o), np.inf)
        colour = self._sky(d)
        for centre, radius, rgb in self.spheres:
            s = Sphere(centre, radius)
            t = s.ray(o, d)
            nearer = t < best
            p = o[nearer] + t[nearer, None] * d[nearer]
            n = (p - np.asarray(centre)) / radius
            colour[nearer] = np.asarray(rgb) * (0.35 + 0.65 * np.maximum(n @ SUN, 0))[:, None]
            best = np.where(nearer, t, best)
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (self.floor_z - o[:, 2]) / d[:, 2]
        p = o + np.nan_to_num(t, posinf=0, neginf=0)[:, None] * d
        nearer = (t > 1e-9) & (t < best) & (np.abs(p[:, :2]) < self.floor_extent).all(axis=1)
        cell = (np.floor(p[:, 0] / self.checker) + np.floor(p[:, 1] / self.checker)) % 2
        floor = np.where(cell[:, None] == 0, np.array([0.9, 0.9, 0.85]), np.array([0.15, 0.15, 0.2])) * SUN[2]
        colour[nearer] = floor[nearer]
        return colour


def _texels(rgb):
    return np.round(np.clip(rgb, 0, 1) * 255).astype(np.uint8)


def sphere_map_directions(size):
    """GL's sphere map inverted: for each texel centre (s, t), the unit eye-space reflection vector r
    with s = r_x / m + 1/2, t = r_y / m + 1/2, m = 2 sqrt(r_x^2 + r_y^2 + (r_z + 1)^2); texels outside
    the disc take the rim's direction, -z."""
    c = (np.arange(size) + 0.5) / size * 2 - 1
    a, b = (g.ravel() for g in np.meshgrid(c, c))
    q = a * a + b * b
    root = np.sqrt(np.clip(1 - q, 0, None))
    return np.stack([2 * a * root, 2 * b * root, 1 - 2 * np.minimum(q, 1)], axis=1)


def sphere_map(env, centre, modelview, size):
    """The (size, size, 3) uint8 sphere map of the environment seen from ``centre`` for a view with
    ``modelview`` (math convention): eye-space directions rotated back into the environment's space."""
    r_eye = sphere_map_directions(size)
    r = r_eye @ np.asarray(modelview, np.float64)[:3, :3]     # R^T r for each row
    r /= np.linalg.norm(r, axis=1, keepdims=True)
    o = np.broadcast_to(np.asarray(centre, np.float64), r.shape)
    return _texels(env.trace(o, r)).reshape(size, size, 3)


# GL's cube-map faces, +X -X +Y -Y +Z -Z: the direction of a face's (sc, tc) (GL 1.5, table 3.21)
_FACES = (lambda s, t: (np.ones_like(s), -t, -s), lambda s, t: (-np.ones_like(s), -t, s),
          lambda s, t: (s, np.ones_like(s), t), lambda s, t: (s, -np.ones_like(s), -t),
          lambda s, t: (s, -t, np.ones_like(s)), lambda s, t: (-s, -t, -np.ones_like(s)))


def cube_map(env, centre, size):
    """Six (size, size, 3) uint8 faces in GL's order, each texel the environment seen from ``centre``
    in its direction (rows from t = 0, as glTexImage2D takes them)."""
    c = (np.arange(size) + 0.5) / size * 2 - 1
    s, t = (g.ravel() for g in np.meshgrid(c, c))
    faces = []
    for face in _FACES:
        d = np.stack(face(s, t), axis=1)
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        faces.append(_texels(env.trace(np.broadcast_to(np.asarray(centre, float), d.shape), d)).reshape(size, size, 3))
    return faces


def _mirror_hits(mirror, scene, width, height):
    o, d = pixel_rays(scene, width, height)
    centre, radius = mirror
    t = Sphere(centre, radius).ray(o, d)
    hit = np.isfinite(t)
    p = o[hit] + t[hit, None] * d[hit]
    n = (p - np.asarray(centre)) / radius
    r = d[hit] - 2 * np.einsum("ij,ij->i", d[hit], n)[:, None] * n
    return o, d, hit, p, r


def ray_traced(env, mirror, scene, width, height, from_centre=False):
    """The picture per pixel in float64 (H, W, 3), top row first, and the mirror's pixel mask: a
    primary ray that meets the mirror sphere ``mirror`` = (centre, radius) is reflected and traced
    from where it hit (``from_centre``: from the sphere's centre, the environment map's assumption);
    the others see the environment."""
    o, d, hit, p, r = _mirror_hits(mirror, scene, width, height)
    image = env.trace(o, d)
    start = np.broadcast_to(np.asarray(mirror[0], float), p.shape) if from_centre else p
    image[hit] = env.trace(start, r)
    return image.reshape(height, width, 3), hit.reshape(height, width)


def lookup_reference(env, mirror, scene, width, height):
    """What an exact environment map gives: the reflected ray traced from the centre."""
    return ray_traced(env, mirror, scene, width, height, from_centre=True)


# --- the GL side: the mirror drawn through the public GL namespace ----------------------------------

def upload_sphere_map(texels):
    """A GL_TEXTURE_2D from sphere_map's texels (linear filtering); returns its name."""
    from glcompat import gl

    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, texels.shape[1], texels.shape[0], 0, gl.GL_RGB,
                    gl.GL_UNSIGNED_BYTE, texels)
    for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_LINEAR)
    return name


def upload_cube_map(faces):
    """A GL_TEXTURE_CUBE_MAP from cube_map's six faces (linear, clamped to the edges)."""
    from glcompat import gl

    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for i, face in enumerate(faces):
        gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, 0, gl.GL_RGB, face.shape[1], face.shape[0], 0,
                        gl.GL_RGB, gl.GL_UNSIGNED_BYTE, face)
    for pname, value in ((gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR), (gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR),
                         (gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE), (gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP_TO_EDGE)):
        gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, pname, value)
    return name


def draw_mirror(mirror, texture, cube=False, slices=64, stacks=32):
    """The mirror sphere through GL: gluSphere with GL_SPHERE_MAP texgen on ``texture`` (2-D), or
    with GL_REFLECTION_MAP texgen on a cube map, the texture matrix taking eye-space reflection
    vectors back to the environment's axes (the inverse of the modelview's rotation); GL_REPLACE."""
    from glcompat import gl, glu

    gl.glPushAttrib(gl.GL_ENABLE_BIT | gl.GL_TEXTURE_BIT)
    target = gl.GL_TEXTURE_CUBE_MAP if cube else gl.GL_TEXTURE_2D
    rotation = np.asarray(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), np.float64).T[:3, :3]
    gl.glEnable(target)
    gl.glBindTexture(target, texture)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    coords = ((gl.GL_S, gl.GL_TEXTURE_GEN_S), (gl.GL_T, gl.GL_TEXTURE_GEN_T)) + (((gl.GL_R, gl.GL_TEXTURE_GEN_R),) if cube else ())
    for coord, cap in coords:
        gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_REFLECTION_MAP if cube else gl.GL_SPHERE_MAP)
        gl.glEnable(cap)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glPushMatrix()
    if cube:
        back = np.eye(4)
        back[:3, :3] = rotation.T
        gl.glLoadMatrixd(back.T.ravel())   # column-major
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPushMatrix()
    gl.glTranslated(*mirror[0])
    quadric = glu.gluNewQuadric()
    glu.gluSphere(quadric, mirror[1], slices, stacks)
    glu.gluDeleteQuadric(quadric)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPopAttrib()
