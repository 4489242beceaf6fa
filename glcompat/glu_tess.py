"""GLU's polygon tessellator (GLU 1.3, chapter 5): gluNewTess ... gluTessEndPolygon, the winding rules,
the callbacks (with their _DATA forms, as PyOpenGL takes them) and GLU 1.0's gluBeginPolygon.

The contours are projected onto their plane (the given normal, or Newell's), edges are split where
they cross (a new vertex from the combine callback, with the crossing's weights), and every piece of
edge is kept where the winding rule puts the interior on one side of it and not on the other.  The
pieces are traced into boundary loops, holes are bridged to the loop around them, and each is cut
into triangles by ear clipping, counter-clockwise about the normal.  The triangles go out as one
GL_TRIANGLES primitive (with edge flags when that callback is set: true on the region's boundary),
or, with GLU_TESS_BOUNDARY_ONLY, the loops as GL_LINE_LOOPs.

libGLU's sweep produces other triangles (fans and strips, other diagonals): the region drawn is the
same, so filled polygons of one colour come out pixel for pixel as libGLU's; where vertex colours
differ, the shading inside follows the diagonals chosen.  The algorithm is quadratic in the vertices
(cubic at worst in the ear clipping), in Python: a few hundred vertices take a fraction of a second.
"""
import math

import numpy as np

from . import constants as c
from . import glu_constants as g

MAX_COORD = 1e150   # libGLU's GLU_TESS_MAX_COORD
RULES = {g.GLU_TESS_WINDING_ODD: lambda w: w % 2 == 1, g.GLU_TESS_WINDING_NONZERO: lambda w: w != 0,
         g.GLU_TESS_WINDING_POSITIVE: lambda w: w > 0, g.GLU_TESS_WINDING_NEGATIVE: lambda w: w < 0,
         g.GLU_TESS_WINDING_ABS_GEQ_TWO: lambda w: abs(w) >= 2}
# callback -> (its kind, whether it takes the polygon data too)
CALLBACKS = {g.GLU_TESS_BEGIN: ("begin", False), g.GLU_TESS_BEGIN_DATA: ("begin", True),
             g.GLU_TESS_VERTEX: ("vertex", False), g.GLU_TESS_VERTEX_DATA: ("vertex", True),
             g.GLU_TESS_END: ("end", False), g.GLU_TESS_END_DATA: ("end", True),
             g.GLU_TESS_ERROR: ("error", False), g.GLU_TESS_ERROR_DATA: ("error", True),
             g.GLU_TESS_EDGE_FLAG: ("edge_flag", False), g.GLU_TESS_EDGE_FLAG_DATA: ("edge_flag", True),
             g.GLU_TESS_COMBINE: ("combine", False), g.GLU_TESS_COMBINE_DATA: ("combine", True)}


class Tessellator:
    def __init__(self):
        self.callbacks = {}
        self.rule, self.boundary_only, self.tolerance = g.GLU_TESS_WINDING_ODD, False, 0.0
        self.normal = (0.0, 0.0, 0.0)
        self.contours, self.contour, self.polygon_data, self.in_polygon = [], None, None, False

    def call(self, kind, *args):
        found = self.callbacks.get(kind)
        if found is None:
            return None
        fn, with_data = found
        return fn(*args, self.polygon_data) if with_data else fn(*args)

    def error(self, code):
        self.call("error", code)


def gluNewTess():
    return Tessellator()


def gluDeleteTess(tess):
    tess.contours.clear()


def gluTessCallback(tess, which, fn):
    if which not in CALLBACKS:
        return tess.error(g.GLU_INVALID_ENUM)
    kind, with_data = CALLBACKS[which]
    if fn is None:
        tess.callbacks.pop(kind, None)
    else:
        tess.callbacks[kind] = (fn, with_data)


def gluTessProperty(tess, which, value):
    if which == g.GLU_TESS_WINDING_RULE:
        if int(value) not in RULES:
            return tess.error(g.GLU_INVALID_VALUE)
        tess.rule = int(value)
    elif which == g.GLU_TESS_BOUNDARY_ONLY:
        tess.boundary_only = bool(value)
    elif which == g.GLU_TESS_TOLERANCE:
        if not 0.0 <= float(value) <= 1.0:
            return tess.error(g.GLU_INVALID_VALUE)
        tess.tolerance = float(value)
    else:
        tess.error(g.GLU_INVALID_ENUM)


def gluGetTessProperty(tess, which):
    values = {g.GLU_TESS_WINDING_RULE: tess.rule, g.GLU_TESS_BOUNDARY_ONLY: float(tess.boundary_only),
              g.GLU_TESS_TOLERANCE: tess.tolerance}
    if which not in values:
        tess.error(g.GLU_INVALID_ENUM)
        return 0.0
    return float(values[which])


def gluTessNormal(tess, x, y, z):
    tess.normal = (float(x), float(y), float(z))


def gluTessBeginPolygon(tess, data=None):
    if tess.in_polygon:
        tess.error(g.GLU_TESS_MISSING_END_POLYGON)
    tess.in_polygon, tess.polygon_data, tess.contours, tess.contour = True, data, [], None


def gluTessBeginContour(tess):
    if not tess.in_polygon:
        return tess.error(g.GLU_TESS_MISSING_BEGIN_POLYGON)
    if tess.contour is not None:
        tess.error(g.GLU_TESS_MISSING_END_CONTOUR)
        gluTessEndContour(tess)
    tess.contour = []


def gluTessVertex(tess, location, data=None):
    """As PyOpenGL: the vertex's data defaults to its location."""
    if tess.contour is None:
        return tess.error(g.GLU_TESS_MISSING_BEGIN_CONTOUR)
    coords = np.asarray(location, np.float64).ravel()[:3]
    if coords.size < 3 or np.isnan(coords).any():
        raise ValueError(f"gluTessVertex: the location must be 3 numbers, got {location!r}")
    if np.abs(coords).max() > MAX_COORD:      # libGLU clamps it, says so, and goes on
        tess.error(g.GLU_TESS_COORD_TOO_LARGE)
        coords = np.clip(coords, -MAX_COORD, MAX_COORD)
    tess.contour.append((coords.copy(), location if data is None else data))


def gluTessEndContour(tess):
    if tess.contour is None:
        return tess.error(g.GLU_TESS_MISSING_BEGIN_CONTOUR)
    if tess.contour:
        tess.contours.append(tess.contour)
    tess.contour = None


def gluTessEndPolygon(tess):
    if not tess.in_polygon:
        return tess.error(g.GLU_TESS_MISSING_BEGIN_POLYGON)
    if tess.contour is not None:
        tess.error(g.GLU_TESS_MISSING_END_CONTOUR)
        gluTessEndContour(tess)
    tess.in_polygon = False
    _tessellate(tess)
    tess.contours = []


# GLU 1.0's interface on the same machinery
def gluBeginPolygon(tess):
    gluTessBeginPolygon(tess)
    gluTessBeginContour(tess)


def gluNextContour(tess, kind):
    gluTessEndContour(tess)
    gluTessBeginContour(tess)


def gluEndPolygon(tess):
    gluTessEndContour(tess)
    gluTessEndPolygon(tess)


# --- the algorithm --------------------------------------------------------------------------------

def _frame(tess, points):
    """A right-handed (s, t) basis of the contours' plane about the normal (given, or Newell's)."""
    n = np.array(tess.normal, np.float64)
    scale = max(float(np.abs(points).max(initial=0.0)), 1e-300)   # Newell's sums of squares overflow at 1e154
    if not n.any():
        n = np.zeros(3)
        for contour in tess.contours:
            p = np.array([c for c, _ in contour]) / scale
            n += np.cross(p, np.roll(p, -1, axis=0)).sum(axis=0)
    if np.linalg.norm(n) <= 1e-12:
        n = _plane_normal(np.array([c for contour in tess.contours for c, _ in contour]) / scale)
    length = np.linalg.norm(n)
    if length == 0:
        return None
    n = n / length
    axis = np.eye(3)[(int(np.argmax(np.abs(n))) + 1) % 3]
    s = axis - axis.dot(n) * n
    s /= np.linalg.norm(s)
    return np.stack([s, np.cross(n, s)])


def _plane_normal(p):
    """A normal of the plane the points span when their signed areas cancel (a bow tie): the
    longest cross product of two edges from the first point, as libGLU's ComputeNormal looks for."""
    d = p - p[0]
    if len(p) < 3:
        return np.zeros(3)
    crosses = np.cross(d[1:, None, :], d[None, 1:, :]).reshape(-1, 3)
    return crosses[int(np.argmax(np.linalg.norm(crosses, axis=1)))]


class _Vertices:
    """The 2-D points, 3-D coordinates and data of the original vertices and of the crossings."""

    def __init__(self):
        self.uv, self.xyz, self.data, self.index = [], [], [], {}

    def add(self, uv, xyz, data):
        key = (float(uv[0]), float(uv[1]))
        if key in self.index:               # coincident vertices are one
            return self.index[key]
        self.index[key] = len(self.uv)
        self.uv.append(np.asarray(uv, np.float64))
        self.xyz.append(np.asarray(xyz, np.float64))
        self.data.append(data)
        return self.index[key]


def _crossing(p, q, r, s):
    """Parameters (t, u) where p + t (q - p) meets r + u (s - r) inside both, else None."""
    d1, d2 = q - p, s - r
    denom = d1[0] * d2[1] - d1[1] * d2[0]
    if denom == 0:
        return None
    w = r - p
    t = (w[0] * d2[1] - w[1] * d2[0]) / denom
    u = (w[0] * d1[1] - w[1] * d1[0]) / denom
    eps = 1e-12
    return (t, u) if eps < t < 1 - eps and eps < u < 1 - eps else None


def _split_edges(tess, contours, verts):
    """Every contour edge as directed pieces (vertex index, vertex index), split at the crossings;
    False when a crossing needs the combine callback and there is none."""
    edges = [(ci, k) for ci, c in enumerate(contours) for k in range(len(c))]
    cuts = {e: [] for e in edges}
    for a in range(len(edges)):
        ca, ka = edges[a]
        p, q = contours[ca][ka][0], contours[ca][(ka + 1) % len(contours[ca])][0]
        for b in range(a + 1, len(edges)):
            cb, kb = edges[b]
            r, s = contours[cb][kb][0], contours[cb][(kb + 1) % len(contours[cb])][0]
            hit = _crossing(p, q, r, s)
            if hit is None:
                continue
            index = _combine(tess, contours, verts, (ca, ka), (cb, kb), hit)
            if index is None:
                return None
            cuts[edges[a]].append((hit[0], index))
            cuts[edges[b]].append((hit[1], index))
    _touching(contours, edges, cuts)
    pieces = []
    for ci, k in edges:
        c = contours[ci]
        chain = [c[k][2]] + [i for _, i in sorted(cuts[(ci, k)])] + [c[(k + 1) % len(c)][2]]
        pieces += [(u, v) for u, v in zip(chain, chain[1:]) if u != v]
    return pieces


def _touching(contours, edges, cuts):
    """Vertices that lie on another edge (a T-junction) cut it there too, as libGLU merges them."""
    points = [(v[0], v[2]) for c in contours for v in c]
    for ci, k in edges:
        c = contours[ci]
        p, q = c[k][0], c[(k + 1) % len(c)][0]
        d = q - p
        length2 = float(d @ d)
        if length2 == 0:
            continue
        for point, index in points:
            t = float((point - p) @ d) / length2
            offset = point - p - t * d
            if 1e-12 < t < 1 - 1e-12 and float(offset @ offset) <= 1e-24 * length2:
                cuts[(ci, k)].append((t, index))


def _combine(tess, contours, verts, edge_a, edge_b, hit):
    """The crossing of two edges as a new vertex: its data from the combine callback, given the
    edges' four vertices and their weights."""
    four, weights = [], []
    for (ci, k), t in ((edge_a, hit[0]), (edge_b, hit[1])):
        c = contours[ci]
        four += [c[k], c[(k + 1) % len(c)]]
        weights += [0.5 * (1 - t), 0.5 * t]
    xyz = sum(w * v[1] for w, v in zip(weights, four)) / sum(weights)
    uv = four[0][0] + hit[0] * (four[1][0] - four[0][0])
    if "combine" not in tess.callbacks:
        tess.error(g.GLU_TESS_NEED_COMBINE_CALLBACK)
        return None
    data = tess.call("combine", tuple(xyz), [v[3] for v in four], [w / sum(weights) for w in weights])
    return verts.add(uv, xyz, data)


def _winding(point, contours):
    """The winding number of the contours about a 2-D point."""
    w = 0
    for contour in contours:
        pts = [v[0] for v in contour]
        for p, q in zip(pts, pts[1:] + pts[:1]):
            if p[1] <= point[1] < q[1] or q[1] <= point[1] < p[1]:
                x = p[0] + (point[1] - p[1]) * (q[0] - p[0]) / (q[1] - p[1])
                if x > point[0]:
                    w += 1 if q[1] > p[1] else -1
    return w


def _boundary(pieces, uv, contours, inside):
    """The pieces with the interior on exactly one side, directed to have it on their left."""
    scale = max(float(np.ptp(np.array(uv), axis=0).max()), 1e-300)
    out = set()
    for a, b in set(pieces):
        p, q = uv[a], uv[b]
        d = q - p
        length = math.hypot(d[0], d[1])
        if length == 0:
            continue
        left = np.array([-d[1], d[0]]) / length * scale * 1e-7
        mid = (p + q) / 2
        in_left, in_right = inside(_winding(mid + left, contours)), inside(_winding(mid - left, contours))
        if in_left != in_right:
            out.add((a, b) if in_left else (b, a))
    return out


def _loops(edges, uv):
    """Trace the directed boundary edges into closed loops (the interior on their left)."""
    outgoing = {}
    for a, b in edges:
        outgoing.setdefault(a, []).append(b)
    unused, loops = set(edges), []
    while unused:
        start = min(unused)
        loop, (a, b) = [start[0]], start
        unused.discard(start)
        while b != loop[0]:
            loop.append(b)
            back = math.atan2(*(uv[a] - uv[b])[::-1])
            choices = [n for n in outgoing.get(b, []) if (b, n) in unused]
            if not choices:
                break
            n = min(choices, key=lambda n: (back - math.atan2(*(uv[n] - uv[b])[::-1])) % (2 * math.pi) or 2 * math.pi)
            unused.discard((b, n))
            a, b = b, n
        if len(loop) >= 3:
            loops.append(loop)
    return loops


def _area(loop, uv):
    p = np.array([uv[i] for i in loop])
    return 0.5 * float(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))


def _inside_polygon(point, loop, uv):
    return _winding(point, [[(uv[i],) for i in loop]]) != 0


def _segments_cross(p, q, r, s):
    return _crossing(p, q, r, s) is not None


def _bridge(outer, hole, uv, blockers):
    """The outer loop (holes already bridged in, so vertices can repeat) with the hole spliced in
    through a bridge from one of the hole's vertices to a position of the loop that crosses no edge."""
    edges = [(a, b) for loop in blockers for a, b in zip(loop, loop[1:] + loop[:1])]
    vertices = {v for loop in blockers for v in loop}
    for j in sorted(range(len(hole)), key=lambda j: -uv[hole[j]][0]):
        m = hole[j]
        for i in sorted(range(len(outer)), key=lambda i: float(np.sum((uv[outer[i]] - uv[m]) ** 2))):
            p = outer[i]
            if _in_wedge(uv, outer, i, m) and _clear(uv, m, p, edges, vertices, outer, blockers[1:]):
                return outer[:i + 1] + hole[j:] + hole[:j + 1] + outer[i:]
    return outer


def _in_wedge(uv, loop, i, m):
    """Whether the direction from loop[i] to m lies inside the loop's interior angle at position i
    (a vertex a bridge already touches appears several times, with one wedge each)."""
    p = uv[loop[i]]

    def angle(q):
        return math.atan2(q[1] - p[1], q[0] - p[0])
    out, back = angle(uv[loop[(i + 1) % len(loop)]]), angle(uv[loop[i - 1]])
    turn = (back - out) % (2 * math.pi) or 2 * math.pi
    return 0 < (angle(uv[m]) - out) % (2 * math.pi) < turn


def _clear(uv, m, p, edges, vertices, outer, holes):
    """Whether the bridge m-p runs inside the region: it crosses no edge, passes through no other
    vertex (a bridge along an edge is no bridge), and its middle is inside the loop and no hole."""
    a, b = uv[m], uv[p]
    d = b - a
    length2 = float(d @ d)
    if length2 == 0:
        return False
    if any(_segments_cross(a, b, uv[u], uv[v]) for u, v in edges if m not in (u, v) and p not in (u, v)):
        return False
    for v in vertices - {m, p}:
        t = float((uv[v] - a) @ d) / length2
        offset = uv[v] - a - t * d
        if 0 < t < 1 and float(offset @ offset) <= 1e-18 * length2:
            return False
    mid = (a + b) / 2
    return _inside_polygon(mid, outer, uv) and not any(_inside_polygon(mid, h, uv) for h in holes)


def _ears(polygon, uv):
    """Ear clipping of a simple counter-clockwise polygon (bridged holes allowed): triangles of
    its vertex indices."""
    poly, triangles = list(polygon), []
    guard = 0
    while len(poly) > 3 and guard < 4 * len(polygon) ** 2:
        guard += 1
        n = len(poly)
        for k in range(n):
            a, b, c = poly[k - 1], poly[k], poly[(k + 1) % n]
            pa, pb, pc = uv[a], uv[b], uv[c]
            cross = (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pb[1] - pa[1]) * (pc[0] - pa[0])
            if cross == 0 and (pb - pa) @ (pc - pb) <= 0:
                del poly[k]      # a spike (a bridge's doubling back) or a repeated point: no area, no triangle
                break
            if cross <= 0:
                continue
            if any(_in_triangle(uv[v], pa, pb, pc) for v in poly
                   if v not in (a, b, c) and not any((uv[v] == q).all() for q in (pa, pb, pc))):
                continue
            triangles.append((a, b, c))
            del poly[k]
            break
        else:
            triangles.append((poly[-1], poly[0], poly[1]))   # only degenerate ears are left
            del poly[0]
    if len(poly) == 3:
        triangles.append(tuple(poly))
    return triangles


def _in_triangle(p, a, b, c):
    """Inside the triangle or on its boundary (a vertex on the diagonal a-c, where a bridge doubles
    back, makes the ear no ear)."""
    def side(u, v, w):
        return (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0])
    return side(a, b, p) >= 0 and side(b, c, p) >= 0 and side(c, a, p) >= 0


def _tessellate(tess):
    contours = [c for c in tess.contours if len(c) >= 1]
    frame = _frame(tess, np.array([xyz for contour in contours for xyz, _ in contour])) if contours else None
    if frame is None:
        return
    verts = _Vertices()
    planar = []
    for contour in contours:
        planar.append([(frame @ xyz, xyz, verts.add(frame @ xyz, xyz, data), data) for xyz, data in contour])
    pieces = _split_edges(tess, planar, verts)
    if pieces is None:
        return
    uv = verts.uv
    loops = _loops(_boundary(pieces, uv, planar, RULES[tess.rule]), uv)
    if tess.boundary_only:
        return _emit_loops(tess, loops, verts)
    outers = [l for l in loops if _area(l, uv) > 0]
    holes = [l for l in loops if _area(l, uv) <= 0]
    triangles = []
    for outer in sorted(outers, key=lambda l: _area(l, uv)):
        mine = [h for h in holes if _inside_polygon(uv[h[0]] * (1 - 1e-9) + uv[h[1]] * 1e-9, outer, uv)]
        holes = [h for h in holes if h not in mine]
        polygon = outer
        for k, hole in enumerate(mine):   # a bridge crosses neither the holes nor the bridges made before it
            polygon = _bridge(polygon, hole, uv, [polygon] + mine[k:])
        triangles += _ears(polygon, uv)
    boundary = {frozenset(e) for l in loops for e in zip(l, l[1:] + l[:1])}
    _emit_triangles(tess, triangles, verts, boundary)


def _emit_triangles(tess, triangles, verts, boundary):
    if not triangles:
        return
    flags = "edge_flag" in tess.callbacks
    tess.call("begin", c.GL_TRIANGLES)
    flag = None
    for tri in triangles:
        for k, v in enumerate(tri):
            if flags:
                edge = frozenset((v, tri[(k + 1) % 3])) in boundary
                if edge != flag:
                    flag = edge
                    tess.call("edge_flag", int(edge))
            tess.call("vertex", verts.data[v])
    tess.call("end")


def _emit_loops(tess, loops, verts):
    for loop in loops:
        tess.call("begin", c.GL_LINE_LOOP)
        for v in loop:
            tess.call("vertex", verts.data[v])
        tess.call("end")
