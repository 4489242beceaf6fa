"""Bump mapping the fixed-function way (GL 1.3): a tangent-space normal map, the light vector in
tangent space passed per vertex as the primary colour, and GL_COMBINE with GL_DOT3_RGB on texture
unit 0 computing N' . L per fragment; unit 1 modulates by the diffuse colour (GL_CONSTANT).  No
specular, no ambient and no distance or spot falloff: those are what DOT3 costs against the
per-fragment program (bump_render).

    texels = normal_map(surface, bump, 256)                 # (256, 256, 3) uint8, tangent space
    scene = dot3_scene(mesh, texels, light_object, diffuse)  # calls through any GL namespace
    scene(glcompat.gl, glcompat.glu)                         # or PyOpenGL's GL, GLU: Mesa draws the same

The calls are GL 1.3's own, so Mesa's compatibility profile draws them too (tests/oracle.py).
"""
import numpy as np


def tangent_frames(P_u, P_v, n):
    """Orthonormal (T, B, N) per point: T is P_u made perpendicular to the unit normal n, and
    B = s (n x T) with s the UV handedness (the side P_v is on), so that a mirrored layout reads its
    normal map the same way round."""
    t = P_u - np.einsum("ij,ij->i", P_u, n)[:, None] * n
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    b = np.cross(n, t)
    s = np.where(np.einsum("ij,ij->i", b, P_v) < 0, -1.0, 1.0)[:, None]
    return t, s * b, n


def to_tangent(vectors, frames):
    t, b, n = frames
    return np.stack([np.einsum("ij,ij->i", vectors, e) for e in (t, b, n)], axis=1)


def encode(unit_vectors):
    """[-1, 1] components as 8-bit colours, (c + 1) / 2, rounded as GL stores them."""
    return np.round((np.clip(unit_vectors, -1, 1) + 1) * 127.5).astype(np.uint8)


def normal_map(surface, bump, size):
    """The tangent-space normal map of ``bump`` on the parametric ``surface``: Blinn's normal at each
    texel centre's (u, v), in that point's (T, B, N) frame, encoded (size x size x 3, uint8, row 0
    at v near 0 as glTexImage2D takes it)."""
    s = (np.arange(size) + 0.5) / size
    u, v = (g.ravel() for g in np.meshgrid(s, s))
    iu, iv = surface.interior(u, v)
    P_u, P_v = surface.partials(iu, iv)
    frames = tangent_frames(P_u, P_v, surface.normal(u, v))
    bumped = surface.bumped_normal(bump, u, v)
    return encode(to_tangent(bumped, frames)).reshape(size, size, 3)


def object_direction(eye_direction, g=None):
    """A direction given in eye space (a directional light's, say) taken back through the current
    modelview's rotation of GL namespace ``g`` (default glcompat.gl): (x, y, z, 0), unit length."""
    if g is None:
        from glcompat import gl as g
    m = np.asarray(g.glGetDoublev(g.GL_MODELVIEW_MATRIX), np.float64).reshape(4, 4).T[:3, :3]
    d = np.linalg.solve(m, np.asarray(eye_direction, np.float64)[:3])
    return tuple(d / np.linalg.norm(d)) + (0.0,)


def light_colors(mesh, light_object):
    """Per vertex of a SurfaceMesh, the unit vector to the light in its tangent frame, encoded as
    the primary colour: ``light_object`` is (x, y, z, w) in object space (w = 0: a direction)."""
    p = np.asarray(light_object, np.float64)
    to_light = np.broadcast_to(p[:3], mesh.positions.shape) if p[3] == 0 else p[:3] / p[3] - mesh.positions
    to_light = to_light / np.linalg.norm(to_light, axis=1, keepdims=True)
    return encode(to_tangent(to_light, tangent_frames(mesh.P_u, mesh.P_v, mesh.normals)))


def dot3_scene(mesh, texels, light_object, diffuse):
    """A function ``scene(g, glu)`` that draws the mesh DOT3-bumped with GL namespace ``g`` (glcompat.gl
    or PyOpenGL's GL), the current matrices and depth state as they are: unit 0 GL_COMBINE GL_DOT3_RGB of the
    normal map (GL_TEXTURE) and the light vector (GL_PRIMARY_COLOR), unit 1 GL_MODULATE of that and
    ``diffuse`` (light diffuse times material diffuse, as GL_CONSTANT).  Vertex arrays (the same
    numpy arrays on both sides) and glDrawElements."""
    colors = np.ascontiguousarray(light_colors(mesh, light_object))
    positions = np.ascontiguousarray(mesh.positions, np.float32)
    uv = np.ascontiguousarray(mesh.uv, np.float32)
    indices = np.ascontiguousarray(mesh.faces.ravel(), np.uint32)
    data = np.ascontiguousarray(texels, np.uint8)

    def scene(g, glu):
        name = g.glGenTextures(1)
        for unit in (0, 1):
            g.glActiveTexture(g.GL_TEXTURE0 + unit)
            g.glEnable(g.GL_TEXTURE_2D)
            g.glBindTexture(g.GL_TEXTURE_2D, name)
            g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_COMBINE)
            g.glClientActiveTexture(g.GL_TEXTURE0 + unit)
            g.glEnableClientState(g.GL_TEXTURE_COORD_ARRAY)
            g.glTexCoordPointer(2, g.GL_FLOAT, 0, uv)
        g.glActiveTexture(g.GL_TEXTURE0)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, data.shape[1], data.shape[0], 0, g.GL_RGB,
                       g.GL_UNSIGNED_BYTE, data)
        for pname in (g.GL_TEXTURE_MIN_FILTER, g.GL_TEXTURE_MAG_FILTER):
            g.glTexParameteri(g.GL_TEXTURE_2D, pname, g.GL_LINEAR)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_RGB, g.GL_DOT3_RGB)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE0_RGB, g.GL_TEXTURE)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE1_RGB, g.GL_PRIMARY_COLOR)
        g.glActiveTexture(g.GL_TEXTURE1)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_RGB, g.GL_MODULATE)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE0_RGB, g.GL_PREVIOUS)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE1_RGB, g.GL_CONSTANT)
        g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, tuple(diffuse[:3]) + (1.0,))
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glVertexPointer(3, g.GL_FLOAT, 0, positions)
        g.glEnableClientState(g.GL_COLOR_ARRAY)
        g.glColorPointer(3, g.GL_UNSIGNED_BYTE, 0, colors)
        g.glDrawElements(g.GL_TRIANGLES, indices.size, g.GL_UNSIGNED_INT, indices)
        for unit in (1, 0):
            g.glActiveTexture(g.GL_TEXTURE0 + unit)
            g.glDisable(g.GL_TEXTURE_2D)
            g.glClientActiveTexture(g.GL_TEXTURE0 + unit)
            g.glDisableClientState(g.GL_TEXTURE_COORD_ARRAY)
        g.glDisableClientState(g.GL_VERTEX_ARRAY)
        g.glDisableClientState(g.GL_COLOR_ARRAY)
        g.glDeleteTextures([name])

    return scene
