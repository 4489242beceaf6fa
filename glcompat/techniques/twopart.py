"""Two-part texture mapping (section 9.4, Figure 9.4): the texture goes onto an intermediate surface
(a sphere, a cylinder or a box, each with its own (s, t)), and from there onto the object, by one
of the chapter's three strategies:

    "surface normal"  (a) from the intermediate surface along its normal to the object
    "object normal"   (b) from the object along the object's normal to the intermediate surface
    "centroid"        (c) along the line from the object's centre through the point

``two_part_uv(mesh, surface, strategy)`` gives a trimesh mesh texture coordinates per vertex.
Triangles that straddle the wrap of s are split (their vertices duplicated with s + 1), so that no
triangle interpolates across the seam, and a sphere's pole vertices take the s of their triangle.
Vertices the strategy cannot reach are reported (``TwoPartUV.missed``), never silently zero.
"""
from dataclasses import dataclass, field

import numpy as np

from .mapping import quadratic_roots

STRATEGIES = ("surface normal", "object normal", "centroid")


def _azimuth(d):
    """The angle about the z axis as s in [0, 1) (atan2)."""
    return (np.arctan2(d[:, 1], d[:, 0]) / (2 * np.pi)) % 1.0


def _first_root(roots):
    """The smallest root t >= 0 of each row (inf if none); a point already on the surface (t = 0 up
    to rounding) is there."""
    roots = np.where(roots > -1e-9, roots, np.inf)
    return np.maximum(roots.min(axis=1), 0.0)


class Sphere:
    """s = longitude / 2 pi (atan2 about the z axis, in [0, 1)), t = latitude from the south pole."""
    wraps = True

    def __init__(self, centre=(0, 0, 0), radius=1.0):
        self.centre, self.radius = np.asarray(centre, float), float(radius)

    def st(self, p):
        d = p - self.centre
        s = _azimuth(d)
        t = np.arccos(np.clip(d[:, 2] / np.linalg.norm(d, axis=1), -1, 1)) / np.pi
        return np.stack([s, 1.0 - t], axis=1)

    def foot(self, p):
        """The surface point whose normal line passes through p (the radial one)."""
        d = p - self.centre
        return self.centre + self.radius * d / np.linalg.norm(d, axis=1, keepdims=True)

    def ray(self, o, d):
        """First t >= 0 (the exit, from inside) where o + t d meets the sphere; inf for a miss."""
        oc = o - self.centre
        return _first_root(quadratic_roots((d * d).sum(1), 2 * (oc * d).sum(1), (oc * oc).sum(1) - self.radius ** 2))

    def poles(self, p):
        d = p - self.centre
        return np.hypot(d[:, 0], d[:, 1]) <= 1e-9 * np.linalg.norm(d, axis=1)


class Cylinder:
    """About the z axis: s = angle / 2 pi, t = (z - z0) / height."""
    wraps = True

    def __init__(self, centre=(0, 0, 0), radius=1.0, height=2.0):
        self.centre, self.radius, self.height = np.asarray(centre, float), float(radius), float(height)

    def st(self, p):
        d = p - self.centre
        return np.stack([_azimuth(d), d[:, 2] / self.height + 0.5], axis=1)

    def foot(self, p):
        d = p - self.centre
        r = np.hypot(d[:, 0], d[:, 1])[:, None]
        return self.centre + np.concatenate([d[:, :2] * self.radius / r, d[:, 2:3]], axis=1)

    def ray(self, o, d):
        """First t >= 0 where o + t d meets the (infinite) cylinder; inf for a miss."""
        oc = o - self.centre
        return _first_root(quadratic_roots(d[:, 0] ** 2 + d[:, 1] ** 2, 2 * (oc[:, 0] * d[:, 0] + oc[:, 1] * d[:, 1]),
                                           oc[:, 0] ** 2 + oc[:, 1] ** 2 - self.radius ** 2))

    def poles(self, p):
        d = p - self.centre
        return np.hypot(d[:, 0], d[:, 1]) <= 1e-9 * (1 + np.abs(d[:, 2]))


class Box:
    """An axis-aligned box: each face projects its two other axes.  ``scale="face"``: (s, t) spans
    [0, 1] on every face; ``scale="world"``: (s, t) are world lengths divided by ``texel`` (Exercise
    9.11: the same pattern size on every face of boxes of any size), measured from the box's corner
    (``anchor="box"``) or from the world's origin (``anchor="world"``: neighbouring boxes continue
    one pattern; far from the origin the coordinates are large, which ``draw`` handles)."""
    wraps = False

    def __init__(self, centre=(0, 0, 0), half=(1, 1, 1), scale="face", texel=1.0, anchor="box"):
        if scale not in ("face", "world"):
            raise ValueError(f"scale must be 'face' or 'world', got {scale!r}")
        if anchor not in ("box", "world"):
            raise ValueError(f"anchor must be 'box' or 'world', got {anchor!r}")
        self.centre, self.half = np.asarray(centre, float), np.asarray(half, float)
        self.scale, self.texel, self.anchor = scale, float(texel), anchor

    per_face = True   # a vertex on an edge or corner belongs to several faces: coordinates per triangle

    def _axis(self, d):
        return np.argmax(np.abs(d) / self.half, axis=1)

    def st(self, p, axis=None):
        """(s, t) of points on the box, projected along ``axis`` (per point; default: the face each
        point lies on)."""
        d = p - self.centre
        k = self._axis(d) if axis is None else np.asarray(axis)
        a, b = (k + 1) % 3, (k + 2) % 3
        rows = np.arange(len(d))
        u, v = d[rows, a], d[rows, b]
        if self.scale == "world":
            if self.anchor == "world":
                u, v = p[rows, a], p[rows, b]
            else:
                u, v = u + self.half[a], v + self.half[b]
            return np.stack([u / self.texel, v / self.texel], axis=1)
        return np.stack([(u / self.half[a] + 1) / 2, (v / self.half[b] + 1) / 2], axis=1)

    def foot(self, p):
        d = p - self.centre
        k = self._axis(d)
        q = np.clip(d, -self.half, self.half)
        rows = np.arange(len(d))
        q[rows, k] = np.sign(d[rows, k]) * self.half[k]
        return self.centre + q

    def ray(self, o, d):
        oc = o - self.centre
        best = np.full(len(o), np.inf)
        with np.errstate(invalid="ignore", divide="ignore"):
            for k in range(3):
                for side in (-1.0, 1.0):
                    t = (side * self.half[k] - oc[:, k]) / d[:, k]
                    q = oc + t[:, None] * d
                    inside = (np.abs(q) <= self.half * (1 + 1e-9)).all(axis=1)
                    best = np.where((t > -1e-9) & inside & (t < best), t, best)
        return np.maximum(best, 0.0)

    def poles(self, p):
        return np.zeros(len(p), bool)


def _reach(surface, mesh, strategy):
    """(points on the intermediate surface for each vertex, reached) by the strategy."""
    v = np.asarray(mesh.vertices, float)
    if strategy == "surface normal":
        foot = surface.foot(v)
        # the normal line from the foot must meet the object at this vertex first: otherwise the
        # texture there lands on another part of the object, and this vertex is not reached
        direction = v - foot
        length = np.linalg.norm(direction, axis=1)
        reached = np.isfinite(foot).all(axis=1)
        moving = reached & (length > 1e-9)
        if moving.any():
            origins, dirs = foot[moving], direction[moving] / length[moving, None]
            first = np.full(len(origins), np.inf)
            hits, rays = mesh.ray.intersects_location(origins, dirs, multiple_hits=True)[:2]
            np.minimum.at(first, rays, np.linalg.norm(hits - origins[rays], axis=1))
            reached[np.flatnonzero(moving)] = first >= length[moving] - 1e-6 * (1 + length[moving])
        return foot, reached
    if strategy == "object normal":
        o, d = v, np.asarray(mesh.vertex_normals, float)
    else:
        centre = np.asarray(mesh.centroid, float)
        o, d = np.broadcast_to(centre, v.shape), v - centre
    t = surface.ray(o, d)
    reached = np.isfinite(t)
    points = o + np.where(reached, t, 0.0)[:, None] * d
    return points, reached


@dataclass
class TwoPartUV:
    mesh: object                 # a trimesh.Trimesh with duplicated seam vertices and uv in visual
    uv: np.ndarray               # (V', 2) texture coordinates of mesh's vertices
    missed: np.ndarray           # indices (into the input mesh) of the vertices the strategy did not reach
    seams: int = 0               # triangles split at the wrap of s
    poles: int = 0               # pole vertices given their triangle's s
    notes: list = field(default_factory=list)


def two_part_uv(mesh, surface, strategy="centroid"):
    """Texture coordinates of ``mesh``'s vertices by two-part mapping through ``surface`` (Sphere,
    Cylinder or Box) with one of STRATEGIES; see the module."""
    import trimesh

    if strategy not in STRATEGIES:
        raise ValueError(f"strategy must be one of {STRATEGIES}, got {strategy!r}")
    if len(mesh.faces) == 0:
        raise ValueError("two_part_uv: the mesh has no faces")
    if not np.isfinite(mesh.vertices).all():
        raise ValueError("two_part_uv: the mesh has non-finite vertices")
    with np.errstate(invalid="ignore", divide="ignore"):
        points, reached = _reach(surface, mesh, strategy)
        if getattr(surface, "per_face", False):
            return _per_face_uv(mesh, surface, points, reached)
        st = surface.st(points)
    st[~reached] = np.nan
    vertices = np.asarray(mesh.vertices, float)
    faces = np.array(mesh.faces)
    new_vertices, new_st = list(vertices), list(st)
    seams = poles = 0
    pole = surface.poles(points) & reached
    for f, tri in enumerate(np.array(mesh.faces)):   # the input's indices (faces gets the copies)
        s = st[tri, 0]
        if np.isnan(s).any():
            continue
        ordinary = s[~pole[tri]]                          # a pole's own s means nothing
        if surface.wraps and len(ordinary) and ordinary.max() - ordinary.min() > 0.5:
            seams += 1                                    # straddles the wrap: lift the small ones
            for k in range(3):
                if s[k] < 0.5 and not pole[tri[k]]:
                    faces[f, k] = _copy(new_vertices, new_st, tri[k], (st[tri[k], 0] + 1.0, st[tri[k], 1]))
            s = np.where((s < 0.5) & ~pole[tri], s + 1.0, s)
        for k in range(3):
            if pole[tri[k]]:                              # a pole's s: its triangle's other two
                poles += 1
                others = [s[j] for j in range(3) if j != k and not pole[tri[j]]]
                if others:
                    faces[f, k] = _copy(new_vertices, new_st, tri[k], (float(np.mean(others)), st[tri[k], 1]))
    uv = np.array(new_st)
    out = trimesh.Trimesh(np.array(new_vertices), faces, process=False)
    out.visual = trimesh.visual.TextureVisuals(uv=np.nan_to_num(uv))
    return TwoPartUV(out, uv, np.flatnonzero(~reached), seams, poles)


def _per_face_uv(mesh, surface, points, reached):
    """A box's coordinates: each triangle projected along the face its reached points lie on most
    (the mean of their face directions), its corners duplicated so that faces do not share them."""
    import trimesh

    faces = np.asarray(mesh.faces)
    d = points[faces] - surface.centre                      # (F, 3, 3)
    axis = np.argmax(np.abs(d.mean(axis=1)) / surface.half, axis=1)
    corners = points[faces].reshape(-1, 3)
    uv = surface.st(corners, np.repeat(axis, 3))
    uv[~reached[faces].ravel()] = np.nan
    out = trimesh.Trimesh(np.asarray(mesh.vertices)[faces].reshape(-1, 3), np.arange(3 * len(faces)).reshape(-1, 3),
                          process=False)
    out.visual = trimesh.visual.TextureVisuals(uv=np.nan_to_num(uv))
    return TwoPartUV(out, uv, np.flatnonzero(~reached), 0, 0)


def _copy(vertices, st, index, value):
    vertices.append(vertices[index])
    st.append(np.asarray(value, float))
    return len(vertices) - 1


def seam_artefacts(result):
    """Triangles that still interpolate across the wrap of s (|s range| > 0.5): 0 after the split."""
    s = result.uv[result.mesh.faces, 0]
    return int(((s.max(axis=1) - s.min(axis=1)) > 0.5).sum())


def draw(result):
    """Draw a TwoPartUV's mesh through glcompat's GL layer with the bound texture (the caller sets
    texturing, lighting and the rest of the state): one glDrawArrays of its reached triangles from
    client arrays of vertices, normals and texture coordinates.  Each triangle's coordinates are
    reduced by whole periods (its minimum's floor) in float64 before they become float32: under
    GL_REPEAT that changes nothing, and coordinates of 1e6 keep their fractions (float32 steps by
    1/16 there).  Returns the number of triangles left out because a vertex was not reached."""
    from glcompat import gl

    faces = np.asarray(result.mesh.faces)
    corners = result.uv[faces]                                   # (F, 3, 2)
    reached = np.isfinite(corners).all(axis=(1, 2))
    corners = corners[reached]
    uv = (corners - np.floor(corners.min(axis=1, keepdims=True))).reshape(-1, 2)
    kept = faces[reached].ravel()
    vertices = np.asarray(result.mesh.vertices, np.float32)[kept]
    normals = np.asarray(result.mesh.vertex_normals, np.float32)[kept]
    client = (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_TEXTURE_COORD_ARRAY)
    for cap in client:
        gl.glEnableClientState(cap)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
    gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
    gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, uv.astype(np.float32))
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(vertices))
    for cap in client:
        gl.glDisableClientState(cap)
    return int((~reached).sum())
