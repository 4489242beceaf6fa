"""glPolygonMode GL_LINE and GL_POINT, done as Mesa's draw module does them.

A core profile can only outline the triangles it is given, diagonals included, and has one mode for
both faces.  GL 1.x outlines *polygons*: a quad's diagonal is no edge.  So, like Mesa, each polygon is
cut into triangles with an edge flag per triangle edge (set where the edge is the polygon's own),
each triangle is classified front or back by its window-space area, culled, and emitted as the flagged
edges (GL_LINE), the vertices that start a flagged edge (GL_POINT), or itself (GL_FILL).

Polygon offset (GL_POLYGON_OFFSET_LINE / _POINT) is Mesa's too: a depth shift per triangle from its
window-space slope, added to each of its vertices and clamped to [0, 1]; the core profile only offsets
filled triangles, so the outlines and vertices carry the shift themselves.
"""
from typing import NamedTuple, Optional

import numpy as np

from . import constants as c
from .assembly import indices


class UnfilledRun(NamedTuple):
    """Consecutive triangles of one polygon mode (and, split by face, one face), as GL draws them."""
    mode: int                      # GL_FILL (triangles), GL_LINE (segment ends) or GL_POINT (points)
    front: Optional[bool]          # the face, when runs are split by face; else None
    indices: np.ndarray            # vertex indices (for clipped points: their first source vertex)
    provoking: np.ndarray          # the provoking vertex of each index's polygon (flat shading)
    restart: Optional[np.ndarray]  # GL_LINE: where the stipple counter restarts, per segment
    shift: Optional[np.ndarray]    # GL_POLYGON_OFFSET_LINE / _POINT: window depth shift per index
    blend: Optional[tuple]         # clipped GL_POINT: (source vertices (m, 3), weights (m, 3))

# Edge flags (edge k runs from triangle vertex k to vertex k+1) of each triangle of a decomposition.
_QUAD_FLAGS = np.array([[1, 0, 1], [1, 1, 0]], bool)        # (0,1,3) (1,2,3)
_QUAD_STRIP_FLAGS = np.array([[1, 0, 1], [1, 1, 0]], bool)  # (2,0,3) (0,1,3)
_EDGE_ORDER = [2, 0, 1]


def triangles_with_edge_flags(mode, first, count, elements=None):
    """(triangles (n, 3) of vertex indices, edge flags (n, 3), stipple resets (n,)) for one
    fill-class range.  Mesa's decomposition resets the line stipple counter at every triangle of
    GL_TRIANGLES, strips and fans, at the first triangle of every quad, and at a polygon's first."""
    tris = indices(mode, first, count, True, elements, clipped=True).reshape(-1, 3)  # the pipeline's split
    n = len(tris)
    resets = np.ones(n, bool)
    if mode == c.GL_QUADS:
        flags = np.tile(_QUAD_FLAGS, (n // 2, 1))
        resets[1::2] = False
    elif mode == c.GL_QUAD_STRIP:
        flags = np.tile(_QUAD_STRIP_FLAGS, (n // 2, 1))
        resets[1::2] = False
    elif mode == c.GL_POLYGON:  # fan (i+1, i+2, 0): the outer edge, plus the closing edges at the ends
        flags = np.zeros((n, 3), bool)
        flags[:, 0] = True
        flags[-1, 1] = True
        flags[0, 2] = True
        resets[1:] = False
    else:
        flags = np.ones((n, 3), bool)
    return tris, flags, resets


def split_by_face(tris, window, state):
    """Which triangles survive culling, and whether each is front-facing (from window x and y)."""
    p = window[tris]
    area = ((p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1])
            - (p[:, 2, 0] - p[:, 0, 0]) * (p[:, 1, 1] - p[:, 0, 1]))
    # A zero-area triangle counts as clockwise, as in Mesa's draw module.
    front = (area > 0) if state.polygon.front_face == c.GL_CCW else (area <= 0)
    keep = np.ones(len(tris), bool)
    if state.enable.caps[c.GL_CULL_FACE]:
        cull = state.polygon.cull_face
        if cull == c.GL_FRONT_AND_BACK:
            keep[:] = False
        else:
            keep &= ~front if cull == c.GL_FRONT else front
    return keep, front


# Mesa's unit of glPolygonOffset's ``units`` on a 24-bit depth buffer, measured: 2^-23, twice the
# 2^-24 that GL's "minimum resolvable difference" would suggest.
OFFSET_UNIT = 2.0 ** -23
_OFFSET_CAPS = {c.GL_LINE: c.GL_POLYGON_OFFSET_LINE, c.GL_POINT: c.GL_POLYGON_OFFSET_POINT}


def unfilled(ranges, window, state, split_faces, clip=None):
    """The fill-class ranges in the polygon mode of each triangle's face, as UnfilledRuns in Mesa's
    order.  A run is a
    stretch of consecutive triangles drawn alike: triangles for GL_FILL, segment ends for GL_LINE,
    points for GL_POINT.  With ``split_faces`` (two-sided lighting colours an outline by its face) a
    run also keeps to one face.  ``window`` holds each vertex's window x, y and depth.

    ``clip`` ((distances of each vertex to the clip planes (n, planes), which planes are the user's))
    makes GL_POINT runs Mesa's points of the *clipped* polygons: their runs then carry, instead of
    indices, (source vertices (m, 3), weights (m, 3)) of each point (see ``clipped_points``).

    Flat shading colours a polygon's outline with its provoking vertex; the stipple counter runs on
    in Mesa's emission order, across runs, and restarts as ``stipple_resets`` says."""
    parts = [triangles_with_edge_flags(*r) for r in ranges]
    tris, flags, resets = (np.concatenate([p[k] for p in parts]) for k in range(3))
    keep, front = split_by_face(tris, window, state)
    mode = np.where(front, state.polygon.mode_front, state.polygon.mode_back)
    tris, flags, resets, mode, front = tris[keep], flags[keep], resets[keep], mode[keep], front[keep]
    if not len(tris):   # all culled
        return []
    resets_so_far = np.cumsum(stipple_resets(resets, mode, flags))
    label = mode * 2 + (front if split_faces else 0)
    bounds = np.flatnonzero(np.diff(label)) + 1
    runs = []
    seen = [0]   # the resets before the last outline edge emitted
    for lo, hi in zip(np.r_[0, bounds], np.r_[bounds, len(tris)]):
        m = int(mode[lo])
        idx, prov, owner = _emit(m, tris[lo:hi], flags[lo:hi])
        blend = None
        if m == c.GL_POINT and clip is not None and (clip[0][tris[lo:hi]] < 0).any():
            blend, owner = clipped_points(tris[lo:hi], flags[lo:hi], *clip)
            idx, prov = blend[0][:, 0].astype(np.uint32), tris[lo:hi][owner, 2]
        restart = _restarts(resets_so_far[lo + owner[::2]], seen) if m == c.GL_LINE else None
        if len(idx):
            shift = None
            if m in _OFFSET_CAPS and state.enable.caps[_OFFSET_CAPS[m]]:
                offset = triangle_depth_offsets(tris[lo:hi], window, state.polygon)[owner]
                z = window[idx, 2] if blend is None else (window[blend[0], 2] * blend[1]).sum(axis=1)
                shift = np.clip(z + offset, 0.0, 1.0) - z
            runs.append(UnfilledRun(m, bool(front[lo]) if split_faces else None, idx, prov, restart, shift, blend))
    return runs


def clipped_points(tris, flags, distances, user):
    """((source vertices (m, 3), weights (m, 3)), triangle of each point) of GL_POINT triangles as
    Mesa draws them: clipped first (Sutherland-Hodgman, plane by plane), then a point at each
    vertex of the clipped polygon that starts a flagged edge.  Where an edge comes back into the
    view the new vertex keeps the edge's flag (a point there); where it leaves, the new vertex draws
    none -- unless the plane is a user clip plane, whose new edges are drawn."""
    sources, weights, owners = [], [], []
    for t, tri in enumerate(tris):
        for w in _clip_polygon(distances[tri], flags[t], user):
            sources.append(tri)
            weights.append(w)
            owners.append(t)
    shape = (len(sources), 3)
    return ((np.array(sources, np.int64).reshape(shape), np.array(weights, np.float64).reshape(shape)),
            np.array(owners, np.int64))


def _clip_polygon(d, flags, user):
    """The weights (over the triangle's vertices) of the clipped polygon's pointed vertices; ``d``
    holds the three vertices' plane distances, inside where >= 0.  A polygon vertex is (weights,
    flag of the edge it starts, its own edge flag), as in Mesa's clipper."""
    polygon = [(np.eye(3)[k], bool(flags[k]), True) for k in range(3)]
    for p in range(d.shape[1]):
        out = []
        for i, prev in enumerate(polygon):
            cur = polygon[(i + 1) % len(polygon)]
            dp, dc = prev[0] @ d[:, p], cur[0] @ d[:, p]
            if dp >= 0:
                out.append(prev)
            if (dc < 0) != (dp < 0):
                if dc < 0:   # going out
                    w = cur[0] + dc / (dc - dp) * (prev[0] - cur[0])
                    out.append((w, True, True) if user[p] else (w, prev[1], False))
                else:        # coming back in
                    out.append((prev[0] + dp / (dp - dc) * (cur[0] - prev[0]), prev[1], prev[2]))
        polygon = out
        if len(polygon) < 3:
            return []
    return [w for w, edge, vertex_flag in polygon if edge and vertex_flag]


def stipple_resets(resets, mode, flags):
    """Where the stipple counter restarts, per triangle (before its edges): at the resets of Mesa's
    decomposition that survived culling, and at every filled triangle or emitted point, which reset
    it in Mesa's stipple stage on their way past."""
    return resets | (mode == c.GL_FILL) | ((mode == c.GL_POINT) & flags.any(axis=1))


def _restarts(resets_before, seen):
    """Per outline edge: has the counter restarted since the previous edge?  ``resets_before`` holds
    the running count of restarts at each edge's triangle; ``seen`` the count at the last edge."""
    previous = np.r_[seen[0], resets_before[:-1]]
    if len(resets_before):
        seen[0] = int(resets_before[-1])
    return resets_before > previous


def triangle_depth_offsets(tris, window, polygon):
    """glPolygonOffset's shift of each triangle, as Mesa's draw module computes it: factor times the
    larger of |dz/dx| and |dz/dy| of the triangle's plane, plus units times OFFSET_UNIT."""
    with np.errstate(divide="ignore", invalid="ignore"):
        p = window[tris]
        e, f = p[:, 0] - p[:, 2], p[:, 1] - p[:, 2]
        det = e[:, 0] * f[:, 1] - e[:, 1] * f[:, 0]
        dzdx = np.abs((e[:, 1] * f[:, 2] - e[:, 2] * f[:, 1]) / det)
        dzdy = np.abs((e[:, 2] * f[:, 0] - e[:, 0] * f[:, 2]) / det)
        slope = np.nan_to_num(np.maximum(dzdx, dzdy), nan=0.0, posinf=0.0)   # zero area: no slope
    return polygon.offset_factor * slope + polygon.offset_units * OFFSET_UNIT


def _emit(mode, tris, flags):
    """(indices, provoking vertex per index, triangle of each index) of the triangles drawn in
    ``mode``."""
    provoking = np.repeat(tris[:, 2:3], 3, axis=1)  # last in every triangle of the decomposition
    owner = np.repeat(np.arange(len(tris)), 3).reshape(-1, 3)
    if mode == c.GL_FILL:
        idx, prov, owner = tris.ravel(), provoking.ravel(), owner.ravel()
    elif mode == c.GL_LINE:
        # Mesa emits a triangle's edges as 2, 0, 1 (v2->v0, v0->v1, v1->v2); the order shows in line
        # stipple, whose counter runs on through all of a primitive's outline.
        edges = np.stack([tris, np.roll(tris, -1, axis=1)], axis=2)[:, _EDGE_ORDER]   # (n, 3, 2)
        flags = flags[:, _EDGE_ORDER]
        idx, prov, owner = edges[flags].ravel(), np.repeat(provoking[flags], 2), np.repeat(owner[flags], 2)
    else:
        idx, prov, owner = tris[flags].ravel(), provoking[flags].ravel(), owner[flags]
    return idx.astype(np.uint32), prov, owner
