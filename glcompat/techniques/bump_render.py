"""Rendering bumped surfaces (9.7): meshes with tangent frames, the per-fragment program at
glcompat's fragment_normal hook (lit by the GL lights and material of the context), per-vertex
bumped normals for fixed-function lighting, and the float64 ray-cast reference.

    mesh = tessellate(ParametricSurface.sphere(), 96, 48)      # or from_trimesh(mesh_with_uvs)
    height = HeightTexture(HeightMap(heights, scale=0.02))      # a GL_LUMINANCE16 texture
    draw_bumped(mesh, height)                                   # lit per fragment, bumped
    expected, hit = reference_image(surface, height.quantized, 128, 128)   # the same scene, float64

The per-fragment program is shaders/bump.glsl pasted at the fragment_normal hook: the fixed-function
lighting, texturing and fog of the context run on the perturbed normal.  (u, v) reach the
fragment on texture unit 0's coordinates, P_u and P_v on units 1 and 2 (each with a 1 x 1 white
texture in GL_MODULATE: no change to the colour); unit 0 carries the caller's colour texture, or
white.
"""
from dataclasses import dataclass
from importlib import resources

import numpy as np

from glcompat import gl
from glcompat.techniques.bump import HeightMap, ParametricSurface
from glcompat.techniques.lighting import GLScene, fogged, lit

UV_UNIT, PU_UNIT, PV_UNIT = 0, 1, 2


@dataclass
class SurfaceMesh:
    """Triangles with, per vertex, position, (u, v), partials P_u and P_v and the unit normal."""
    positions: np.ndarray   # (V, 3)
    uv: np.ndarray          # (V, 2)
    P_u: np.ndarray         # (V, 3)
    P_v: np.ndarray         # (V, 3)
    normals: np.ndarray     # (V, 3)
    faces: np.ndarray       # (F, 3) vertex indices, counter-clockwise seen from outside


def tessellate(surface, nu=64, nv=32):
    """A (nu + 1) x (nv + 1) vertex grid over the unit square (the seam's vertices doubled, so that
    (u, v) run on to 1), two triangles a cell; partials and normals from the surface (their limits
    at degenerate points such as a sphere's poles)."""
    if int(nu) < 1 or int(nv) < 1:
        raise ValueError(f"tessellate needs at least 1 x 1 cells, got nu={nu!r}, nv={nv!r}")
    u, v = np.meshgrid(np.linspace(0, 1, nu + 1), np.linspace(0, 1, nv + 1))
    u, v = u.ravel(), v.ravel()
    iu, iv = surface.interior(u, v)
    P_u, P_v = surface.partials(iu, iv)
    k = np.arange(nv)[:, None] * (nu + 1) + np.arange(nu)[None, :]
    a, b, c, d = k.ravel(), k.ravel() + 1, k.ravel() + nu + 2, k.ravel() + nu + 1
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    return SurfaceMesh(surface(u, v), np.stack([u, v], 1), P_u, P_v, surface.normal(u, v), faces)


def face_partials(positions, uv, faces):
    """Per face, the partials (P_u, P_v) of the linear map from (u, v) to the triangle: solving
    [e1 e2] = [P_u P_v] [du1 du2; dv1 dv2] (Lengyel 2001), and the sign of the UV determinant
    (negative: the layout is mirrored there).  Faces with a degenerate UV triangle get zeros."""
    p, t = positions[faces], uv[faces]
    e1, e2 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
    s1, s2 = t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]
    det = s1[:, 0] * s2[:, 1] - s2[:, 0] * s1[:, 1]
    ok = np.abs(det) > 1e-14
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)[:, None]
    P_u = (e1 * s2[:, 1:2] - e2 * s1[:, 1:2]) * inv
    P_v = (e2 * s1[:, 0:1] - e1 * s2[:, 0:1]) * inv
    return P_u, P_v, np.sign(det)


def mesh_tangents(positions, faces, uv, normals=None):
    """A SurfaceMesh for any triangle mesh with texture coordinates: per-vertex P_u and P_v as the
    area-weighted mean of the faces' own (face_partials).  A vertex shared by faces of opposite UV
    handedness (a mirrored layout meeting itself) is split in two, one per handedness, so that the
    means never cancel; each copy keeps the vertex's position, (u, v) and normal."""
    positions, uv = np.asarray(positions, np.float64), np.asarray(uv, np.float64)
    faces = np.asarray(faces, np.int64)
    if uv.shape != (len(positions), 2):
        raise ValueError(f"mesh_tangents needs (u, v) per vertex, ({len(positions)}, 2); got shape {uv.shape}")
    if normals is None:
        normals = _vertex_normals(positions, faces)
    P_u, P_v, hand = face_partials(positions, uv, faces)
    area = 0.5 * np.linalg.norm(np.cross(positions[faces[:, 1]] - positions[faces[:, 0]],
                                         positions[faces[:, 2]] - positions[faces[:, 0]]), axis=1)
    # one vertex per (vertex, handedness) actually used
    keys = faces * 2 + (hand < 0)[:, None]
    used, new_faces = np.unique(keys.ravel(), return_inverse=True)
    source = used // 2
    sums_u, sums_v, weight = (np.zeros((len(used), 3)) for _ in range(3))
    for corner in range(3):
        idx = new_faces.reshape(-1, 3)[:, corner]
        np.add.at(sums_u, idx, P_u * area[:, None])
        np.add.at(sums_v, idx, P_v * area[:, None])
        np.add.at(weight, idx, np.repeat(area[:, None], 3, 1))
    weight = np.where(weight > 0, weight, 1.0)
    return SurfaceMesh(positions[source], uv[source], sums_u / weight, sums_v / weight,
                       np.asarray(normals, np.float64)[source], new_faces.reshape(-1, 3))


def from_trimesh(mesh, uv=None):
    """mesh_tangents for a trimesh.Trimesh, with its own texture coordinates (mesh.visual.uv) unless
    ``uv`` is given."""
    uv = getattr(mesh.visual, "uv", None) if uv is None else uv
    if uv is None:
        raise ValueError("from_trimesh: the mesh has no texture coordinates (mesh.visual.uv); pass uv=")
    return mesh_tangents(mesh.vertices, mesh.faces, uv, mesh.vertex_normals)


def _vertex_normals(positions, faces):
    n = np.zeros_like(positions)
    fn = np.cross(positions[faces[:, 1]] - positions[faces[:, 0]], positions[faces[:, 2]] - positions[faces[:, 0]])
    for corner in range(3):
        np.add.at(n, faces[:, corner], fn)
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)


# --- the GPU paths -----------------------------------------------------------------------------------

class HeightTexture:
    """A HeightMap uploaded as a GL_LUMINANCE16 texture (heights offset and scaled to [0, 1], 16 bits:
    Mesa keeps GL_LUMINANCE16 as R16).  ``quantized`` is the HeightMap the texture holds, for the
    float64 reference."""

    def __init__(self, height_map):
        h = height_map.heights
        lo, span = float(h.min()), float(np.ptp(h)) or 1.0
        stored = np.round((h - lo) / span * 65535.0).astype(np.uint16)
        self.scale = span * height_map.scale   # height per stored unit (the texel's [0, 1])
        self.wrap = height_map.wrap
        self.quantized = HeightMap(lo + stored / 65535.0 * span, height_map.scale, height_map.wrap)
        self.name = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, self.name)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE16, h.shape[1], h.shape[0], 0, gl.GL_LUMINANCE,
                        gl.GL_UNSIGNED_SHORT, np.ascontiguousarray(stored))
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
        for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_NEAREST)   # texelFetch reads it
        gl.glBindTexture(gl.GL_TEXTURE_2D, 0)

    def delete(self):
        gl.glDeleteTextures([self.name])


def bump_snippet():
    """The Snippet the per-fragment program puts at the fragment_normal hook."""
    from glcompat.shadergen import Snippet

    source = resources.files("glcompat.shaders").joinpath("bump.glsl").read_text()
    return Snippet(f"n = bump_normal(n, v_tex{UV_UNIT}.xy, v_tex{PU_UNIT}.xyz, v_tex{PV_UNIT}.xyz);", source,
                   "bump mapping")


def _white_texture():
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    np.full((1, 1, 4), 255, np.uint8))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    return name


def _texcoords(unit, values, textures, texture):
    """Unit ``unit`` enabled with ``texture`` (MODULATE, identity texture matrix) and ``values`` as
    its coordinate array."""
    gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_2D, texture)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.glClientActiveTexture(gl.GL_TEXTURE0 + unit)
    gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glTexCoordPointer(values.shape[1], gl.GL_FLOAT, 0, np.ascontiguousarray(values, np.float32))
    textures.append(unit)


def _draw_arrays(mesh, normals, units, hook=None):
    """glDrawElements of the mesh with its positions, ``normals`` and the given texture units
    (unit -> (coordinates, texture)), with ``hook`` ((snippet, uniforms, textures) for the
    fragment_normal point) set once the units are (its GLSL reads their coordinates); the client,
    texture and hook state is put back afterwards."""
    import glcompat

    ctx = glcompat.current_context()
    gl.glPushAttrib(gl.GL_ENABLE_BIT | gl.GL_TEXTURE_BIT)
    mode = gl.glGetIntegerv(gl.GL_MATRIX_MODE)
    pushed = []
    try:
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.ascontiguousarray(mesh.positions, np.float32))
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glNormalPointer(gl.GL_FLOAT, 0, np.ascontiguousarray(normals, np.float32))
        for unit, (values, texture) in units.items():
            _texcoords(unit, values, pushed, texture)
        if hook:
            ctx.set_shader_hook("fragment_normal", *hook)
        gl.glDrawElements(gl.GL_TRIANGLES, mesh.faces.size, gl.GL_UNSIGNED_INT,
                          np.ascontiguousarray(mesh.faces, np.uint32))
    finally:
        if hook:
            ctx.set_shader_hook("fragment_normal", None)
        for unit in pushed:
            gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
            gl.glMatrixMode(gl.GL_TEXTURE)
            gl.glPopMatrix()
            gl.glClientActiveTexture(gl.GL_TEXTURE0 + unit)
            gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)   # (glPushClientAttrib: not emulated)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glClientActiveTexture(gl.GL_TEXTURE0)
        gl.glMatrixMode(int(np.ravel(mode)[0]))
        gl.glPopAttrib()


def draw_bumped(mesh, height, color_texture=None):
    """Draw ``mesh`` (a SurfaceMesh) bumped by ``height`` (a HeightTexture), lit per fragment by the
    context's GL lighting state (which must be on: GL_LIGHTING and a light), with its fog and the
    texture environment of unit 0 (``color_texture``, a 2-D texture name, or white)."""
    if not gl.glIsEnabled(gl.GL_LIGHTING):
        raise ValueError("draw_bumped lights per fragment with the GL lights: enable GL_LIGHTING and a light first")
    white = _white_texture()
    modelview = np.asarray(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), np.float64)   # column-major: M^T
    hook = (bump_snippet(), {"u_bump_scale": height.scale, "u_bump_repeat": int(height.wrap == "repeat"),
                             "u_bump_modelview": modelview[:3, :3]}, {"u_bump_height": height.name})
    try:
        _draw_arrays(mesh, mesh.normals, {UV_UNIT: (mesh.uv, color_texture or white),
                                          PU_UNIT: (mesh.P_u, white), PV_UNIT: (mesh.P_v, white)}, hook)
    finally:
        gl.glDeleteTextures([white])


def draw_vertex_bumped(mesh, surface_normals, color_texture=None):
    """Fixed-function per-vertex lighting of the mesh with bumped normals computed on the CPU (e.g.
    ``surface.bumped_normal(bump, *mesh.uv.T)``): GL's own way, the bump only as fine as the mesh."""
    white = None if color_texture else _white_texture()
    try:
        _draw_arrays(mesh, surface_normals, {UV_UNIT: (mesh.uv, color_texture or white)})
    finally:
        if white:
            gl.glDeleteTextures([white])


# --- the float64 reference ---------------------------------------------------------------------------

def pixel_rays(scene, width, height):
    """Object-space rays (origins, unit directions) through the centres of the width x height pixels
    from the viewport's lower left corner, top row first, by inverting the projection and modelview
    GL draws with."""
    x0, y0, w, h = scene.viewport
    px, py = np.meshgrid(x0 + np.arange(width) + 0.5, y0 + np.arange(height)[::-1] + 0.5)
    ndc = np.stack([(px.ravel() - x0) / w * 2 - 1, (py.ravel() - y0) / h * 2 - 1], axis=1)
    inv = np.linalg.inv(scene.projection @ scene.modelview)
    ends = []
    for z in (-1.0, 1.0):
        clip = np.concatenate([ndc, np.full((len(ndc), 1), z), np.ones((len(ndc), 1))], axis=1) @ inv.T
        ends.append(clip[:, :3] / clip[:, 3:4])
    d = ends[1] - ends[0]
    return ends[0], d / np.linalg.norm(d, axis=1, keepdims=True)


def reference_image(surface, bump, width, height, scene=None, exact=False, specular=True):
    """The scene GL would draw, per pixel in float64: rays cast against the exact parametric surface
    (which needs its ``ray``), Blinn's normal at the hit's (u, v) (``exact``: the displaced
    surface's), lit by GL's lighting equation with the context's lights, material, light model and
    fog (``scene``: a GLScene, default the current context's).  Returns the (H, W, 4) RGBA in [0, 1],
    top row first, and the (H, W) mask of pixels that hit the surface."""
    if not isinstance(surface, ParametricSurface) or surface.ray is None:
        raise ValueError(f"reference_image ray-casts the surface: {surface!r} has no ray intersection")
    scene = scene or GLScene.current()
    origins, dirs = pixel_rays(scene, width, height)
    t = surface.ray.ray(origins, dirs)
    hit = np.isfinite(t)
    out = np.zeros((width * height, 4))
    if hit.any():
        points = origins[hit] + t[hit, None] * dirs[hit]
        u, v = surface.ray.st(points).T
        n = surface.bumped_normal(bump, u, v, exact=exact)
        mv = scene.modelview
        eye = points @ mv[:3, :3].T + mv[:3, 3]
        n_eye = n @ np.linalg.inv(mv[:3, :3])    # the normal matrix: inverse transpose, on rows
        n_eye /= np.linalg.norm(n_eye, axis=1, keepdims=True)
        out[hit] = fogged(lit(eye, n_eye, scene, specular), eye, scene.fog)
    return out.reshape(height, width, 4), hit.reshape(height, width)
