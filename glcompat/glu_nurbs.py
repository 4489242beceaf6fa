"""GLU's NURBS renderer (GLU 1.3, chapter 7) for untrimmed curves and surfaces, drawn as SGI's libGLU's
OpenGL back end draws them: the NURBS is cut into Bezier pieces at its knots (Boehm's knot
insertion, float64), and each piece goes to GL's evaluators -- glMap1/glMap2 of every map the
program gave (vertex, normal, texture coordinates, colour), glMapGrid and glEvalMesh in the
GLU_DISPLAY_MODE (GL_FILL, outlines of the polygons, or of the patches) -- with the current
GL_AUTO_NORMAL.  The grid of a piece follows GLU_SAMPLING_METHOD: GLU_PATH_LENGTH (the default) and
GLU_PARAMETRIC_ERROR give it steps so that its control polygon's projected edges are at most
GLU_SAMPLING_TOLERANCE pixels; GLU_DOMAIN_DISTANCE takes GLU_U_STEP and GLU_V_STEP steps per unit of
the parameter.  libGLU estimates its steps in its own way, so grids and images can differ from
libGLU's by a step along a piece's edge.

Trimming (gluBeginTrim, gluPwlCurve and GLU_MAP1_TRIM_2/3 curves, gluEndTrim) keeps the part of the
parameter domain to the left of the trim loops (GLU 1.3, 7.4: outer loops counter-clockwise,
holes clockwise).  Each grid cell of a piece wholly inside is drawn as two triangles, each one the
loops cross is clipped to them (the loops cut to the cell, then glcompat's tessellator with the
positive winding rule); every vertex goes through glEvalCoord2, so the evaluators (and
GL_AUTO_NORMAL) shade the trimmed surface as the untrimmed one.  libGLU triangulates the cut cells
its own way, so trimmed edges can differ from its images by a pixel.
"""
import math

import numpy as np

from . import constants as c
from . import glu_constants as g

_PROPERTIES = {g.GLU_SAMPLING_TOLERANCE: 50.0, g.GLU_DISPLAY_MODE: g.GLU_FILL, g.GLU_CULLING: 0.0,
               g.GLU_SAMPLING_METHOD: g.GLU_PATH_LENGTH, g.GLU_U_STEP: 100.0, g.GLU_V_STEP: 100.0,
               g.GLU_AUTO_LOAD_MATRIX: 1.0, g.GLU_PARAMETRIC_TOLERANCE: 0.5}
_SURFACE_MAPS = {c.GL_MAP2_VERTEX_3: 3, c.GL_MAP2_VERTEX_4: 4, c.GL_MAP2_NORMAL: 3, c.GL_MAP2_COLOR_4: 4,
                 c.GL_MAP2_INDEX: 1, c.GL_MAP2_TEXTURE_COORD_1: 1, c.GL_MAP2_TEXTURE_COORD_2: 2,
                 c.GL_MAP2_TEXTURE_COORD_3: 3, c.GL_MAP2_TEXTURE_COORD_4: 4}
_CURVE_MAPS = {c.GL_MAP1_VERTEX_3: 3, c.GL_MAP1_VERTEX_4: 4, c.GL_MAP1_NORMAL: 3, c.GL_MAP1_COLOR_4: 4,
               c.GL_MAP1_INDEX: 1, c.GL_MAP1_TEXTURE_COORD_1: 1, c.GL_MAP1_TEXTURE_COORD_2: 2,
               c.GL_MAP1_TEXTURE_COORD_3: 3, c.GL_MAP1_TEXTURE_COORD_4: 4}


class NurbsRenderer:
    def __init__(self):
        self.properties = dict(_PROPERTIES)
        self.callbacks = {}
        self.pieces, self.kind = [], None
        self.loops, self.trim = [], None   # the surface's trim loops, the loop being given

    def error(self, code):
        fn = self.callbacks.get(g.GLU_NURBS_ERROR)
        if fn is not None:
            fn(code)


def gluNewNurbsRenderer():
    return NurbsRenderer()


def gluDeleteNurbsRenderer(nurb):
    nurb.pieces.clear()


def gluNurbsProperty(nurb, prop, value):
    if prop not in _PROPERTIES:
        return nurb.error(g.GLU_INVALID_ENUM)
    nurb.properties[prop] = float(value)


def gluGetNurbsProperty(nurb, prop):
    return nurb.properties.get(prop, 0.0)


def gluNurbsCallback(nurb, which, fn):
    nurb.callbacks[which] = fn


def gluBeginSurface(nurb):
    nurb.kind, nurb.pieces, nurb.loops, nurb.trim = "surface", [], [], None


def gluBeginCurve(nurb):
    nurb.kind, nurb.pieces = "curve", []


def gluBeginTrim(nurb):
    if nurb.kind != "surface":
        return nurb.error(g.GLU_NURBS_ERROR15)   # gluBeginSurface() must precede gluBeginTrim()
    if nurb.trim is not None:
        return nurb.error(g.GLU_NURBS_ERROR16)   # gluEndTrim() must follow gluBeginTrim()
    nurb.trim = []


def gluPwlCurve(nurb, *args):
    """A piecewise-linear trim curve: (nurb, data, type) as PyOpenGL takes it, or C's (nurb, count,
    data, stride, type) -- points of (u, v) or, for GLU_MAP1_TRIM_3, (u, v, w)."""
    if len(args) == 2:
        data, kind = args
        points = np.asarray(data, np.float64)
    else:
        count, data, stride, kind = args
        flat = np.asarray(data, np.float64).ravel()
        points = np.stack([flat[k * int(stride):k * int(stride) + 3] for k in range(int(count))]) \
            if kind == g.GLU_MAP1_TRIM_3 else np.stack([flat[k * int(stride):k * int(stride) + 2]
                                                         for k in range(int(count))])
    if nurb.trim is None:
        return nurb.error(g.GLU_NURBS_ERROR19)   # gluBeginTrim() must precede gluPwlCurve()
    dims = 3 if kind == g.GLU_MAP1_TRIM_3 else 2
    if points.size < 2 * dims:
        raise ValueError(f"gluPwlCurve: a trim curve needs at least two points of {dims} values, got {points.size} "
                         "values")
    points = points.reshape(len(points), -1)[:, :dims]
    nurb.trim.append(points[:, :2] / points[:, 2:3] if dims == 3 else points)


def gluEndTrim(nurb):
    if nurb.trim is None:
        return nurb.error(g.GLU_NURBS_ERROR17)
    if nurb.trim:
        loop = np.concatenate(nurb.trim)
        nurb.loops.append(loop[:-1] if np.allclose(loop[0], loop[-1]) else loop)
    nurb.trim = None


def _trim_curve(nurb, knots, control, kind):
    """A NURBS trim curve, sampled along its Bezier pieces into the loop being given."""
    dims = 3 if kind == g.GLU_MAP1_TRIM_3 else 2
    control = np.asarray(control, np.float64).reshape(len(control), -1)[:, :dims]
    order = len(knots) - len(control)
    if not _check(nurb, "gluNurbsCurve", list(knots), len(control), order):
        return
    samples = []
    for u0, u1, points in _bezier_pieces(knots, control, order, 0):
        t = np.linspace(0.0, 1.0, 33)[:, None]
        n = len(points) - 1
        basis = np.stack([math.comb(n, i) * t[:, 0] ** i * (1 - t[:, 0]) ** (n - i) for i in range(n + 1)], 1)
        samples.append(basis @ points)
    curve = np.concatenate(samples)
    nurb.trim.append(curve[:, :2] / curve[:, 2:3] if dims == 3 else curve)


def _bezier_pieces(knots, points, order, axis):
    """The control points of each Bezier piece along ``axis``: every interior knot raised to
    multiplicity order - 1 by Boehm's insertion, then the pieces of ``order`` points each."""
    knots = list(np.asarray(knots, np.float64))
    pts = np.moveaxis(np.asarray(points, np.float64), axis, 0)
    lo, hi = knots[order - 1], knots[len(knots) - order]
    for u in sorted(set(k for k in knots if lo < k < hi)):
        while knots.count(u) < order - 1:
            knots, pts = _insert(knots, pts, order, u)
    starts = [i for i in range(order - 1, len(knots) - order) if knots[i] < knots[i + 1]]
    pieces = [(knots[s], knots[s + 1], np.moveaxis(pts[s - order + 1:s + 1], 0, axis)) for s in starts]
    return pieces


def _insert(knots, pts, order, u):
    """Boehm's insertion of knot u: the new knot vector and control points (first axis)."""
    k = max(i for i in range(len(knots) - 1) if knots[i] <= u < knots[i + 1])
    new = [pts[i] for i in range(k - order + 2)]
    for i in range(k - order + 2, k + 1):
        a = (u - knots[i]) / (knots[i + order - 1] - knots[i])
        new.append((1 - a) * pts[i - 1] + a * pts[i])
    new += [pts[i] for i in range(k, len(pts))]
    return knots[:k + 1] + [u] + knots[k + 1:], np.array(new)


def _check(nurb, name, knots, count, order):
    if order < 1 or order > 8:
        nurb.error(g.GLU_NURBS_ERROR1)   # spline order un-supported
        return False
    if len(knots) != count + order:
        nurb.error(g.GLU_NURBS_ERROR2)   # too few knots
        return False
    if any(b < a for a, b in zip(knots, knots[1:])):
        nurb.error(g.GLU_NURBS_ERROR4)   # decreasing knot sequence
        return False
    return True


def gluNurbsCurve(nurb, knots, control, kind):
    """As PyOpenGL: control points of shape (count, values); the order is len(knots) - count."""
    if kind in (g.GLU_MAP1_TRIM_2, g.GLU_MAP1_TRIM_3):
        if nurb.trim is None:
            return nurb.error(g.GLU_NURBS_ERROR19)
        return _trim_curve(nurb, knots, control, kind)
    control = np.asarray(control, np.float64)
    if kind not in _CURVE_MAPS:
        return nurb.error(g.GLU_INVALID_ENUM)
    control = control.reshape(len(control), -1)[:, :_CURVE_MAPS[kind]]
    order = len(knots) - len(control)
    if _check(nurb, "gluNurbsCurve", list(knots), len(control), order):
        nurb.pieces.append((kind, _bezier_pieces(knots, control, order, 0)))


def gluNurbsSurface(nurb, sknots, tknots, control, kind):
    """As PyOpenGL: control points of shape (s count, t count, values); the orders follow the knots."""
    control = np.asarray(control, np.float64)
    if kind not in _SURFACE_MAPS:
        return nurb.error(g.GLU_INVALID_ENUM)
    control = control.reshape(control.shape[0], control.shape[1], -1)[..., :_SURFACE_MAPS[kind]]
    sorder, torder = len(sknots) - control.shape[0], len(tknots) - control.shape[1]
    if not (_check(nurb, "gluNurbsSurface", list(sknots), control.shape[0], sorder)
            and _check(nurb, "gluNurbsSurface", list(tknots), control.shape[1], torder)):
        return
    pieces = []
    for s0, s1, row in _bezier_pieces(sknots, control, sorder, 0):
        for t0, t1, patch in _bezier_pieces(tknots, row, torder, 1):
            pieces.append((s0, s1, t0, t1, patch))
    nurb.pieces.append((kind, pieces))


def _steps(nurb, points, axis, extent):
    """Grid steps along ``axis`` of a piece, by the sampling method (see the module)."""
    prop = nurb.properties
    if prop[g.GLU_SAMPLING_METHOD] == g.GLU_DOMAIN_DISTANCE:
        step = prop[g.GLU_U_STEP if axis == 0 else g.GLU_V_STEP]
        return max(int(np.ceil(step * extent)), 1)
    # libGLU's Mapdesc::calcPartialVelocity: the projected patch's greatest speed along the axis,
    # (order - 1) times its longest control-polygon edge over the range; a step of tolerance / speed
    window = _project(points)
    order = points.shape[axis]
    longest = float(np.linalg.norm(np.diff(window, axis=axis), axis=-1).max(initial=0.0))
    speed = (order - 1) * longest / extent if extent else 0.0
    if speed == 0.0:
        return 1
    return int(min(max(np.ceil(extent / (prop[g.GLU_SAMPLING_TOLERANCE] / speed)), 1), 1000))


def _project(points):
    """Window x, y of control points (homogeneous ones divided) under the current matrices."""
    from .glapi.query import glGetDoublev, glGetIntegerv

    mv = np.asarray(glGetDoublev(c.GL_MODELVIEW_MATRIX)).reshape(4, 4).T
    p = np.asarray(glGetDoublev(c.GL_PROJECTION_MATRIX)).reshape(4, 4).T
    vx, vy, vw, vh = glGetIntegerv(c.GL_VIEWPORT)
    pts = points[..., :4] if points.shape[-1] == 4 else np.concatenate([points[..., :3], np.ones(points.shape[:-1] + (1,))], -1)
    clip = pts @ (p @ mv).T
    w = np.where(np.abs(clip[..., 3:4]) > 1e-300, clip[..., 3:4], 1e-300)
    ndc = clip[..., :2] / w
    return np.stack([(ndc[..., 0] + 1) * vw / 2, (ndc[..., 1] + 1) * vh / 2], -1)


def _vertex_kind(pieces, maps):
    return next((kind for kind, _ in pieces if kind in maps and kind in (c.GL_MAP2_VERTEX_3, c.GL_MAP2_VERTEX_4,
                                                                         c.GL_MAP1_VERTEX_3, c.GL_MAP1_VERTEX_4)), None)


def gluEndSurface(nurb):
    from glcompat import gl

    vertex = _vertex_kind(nurb.pieces, _SURFACE_MAPS)
    if vertex is None:
        return
    mode = nurb.properties[g.GLU_DISPLAY_MODE]
    gl.glPushAttrib(gl.GL_EVAL_BIT)
    for k, (s0, s1, t0, t1, patch) in enumerate(dict(nurb.pieces)[vertex]):
        for kind, pieces in nurb.pieces:
            p = pieces[k] if len(pieces) > k else pieces[-1]
            gl.glMap2f(kind, p[0], p[1], p[2], p[3], p[4])
            gl.glEnable(kind)
        us, vs = _steps(nurb, patch, 0, s1 - s0), _steps(nurb, patch, 1, t1 - t0)
        gl.glMapGrid2f(us, s0, s1, vs, t0, t1)
        if nurb.loops:
            _draw_trimmed(nurb.loops, mode, np.linspace(s0, s1, us + 1), np.linspace(t0, t1, vs + 1))
        elif mode == g.GLU_OUTLINE_PATCH:
            gl.glEvalMesh2(gl.GL_LINE, 0, us, 0, 0)
            gl.glEvalMesh2(gl.GL_LINE, 0, us, vs, vs)
            gl.glEvalMesh2(gl.GL_LINE, 0, 0, 0, vs)
            gl.glEvalMesh2(gl.GL_LINE, us, us, 0, vs)
        else:
            gl.glEvalMesh2(gl.GL_FILL if mode == g.GLU_FILL else gl.GL_LINE, 0, us, 0, vs)
    gl.glPopAttrib()
    nurb.pieces, nurb.kind, nurb.loops = [], None, []


def _segments_cross_box(loop, lo, hi):
    """Could a segment of the loop pass through the box?  (Their bounding boxes overlap.)"""
    a, b = loop, np.roll(loop, -1, axis=0)
    seg_lo, seg_hi = np.minimum(a, b), np.maximum(a, b)
    return bool(((seg_lo <= hi) & (seg_hi >= lo)).all(axis=1).any())


def _area(points):
    p = np.asarray(points, np.float64)
    return 0.5 * float(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))


def _clip_to_cell(loop, lo, hi):
    """Sutherland-Hodgman: the loop cut to the box [lo, hi] (its orientation kept)."""
    points = [tuple(p) for p in loop]
    for axis, bound, keep_above in ((0, lo[0], True), (0, hi[0], False), (1, lo[1], True), (1, hi[1], False)):
        if not points:
            break
        out = []
        for k, p in enumerate(points):
            q = points[k - 1]
            p_in = p[axis] >= bound if keep_above else p[axis] <= bound
            q_in = q[axis] >= bound if keep_above else q[axis] <= bound
            if p_in != q_in:
                t = (bound - q[axis]) / (p[axis] - q[axis])
                out.append(tuple(q[i] + t * (p[i] - q[i]) for i in range(2)))
            if p_in:
                out.append(p)
        points = out
    return points


def _cut_cell(loops, lo, hi):
    """Triangles (u, v) of the part of the cell [lo, hi] the trim loops keep: each loop cut to the
    cell keeps its winding inside it, so the positive winding rule on the cut loops is the region."""
    from . import glu_tess as tess

    lo, hi = np.asarray(lo, np.float64), np.asarray(hi, np.float64)
    square = [(lo[0], lo[1]), (hi[0], lo[1]), (hi[0], hi[1]), (lo[0], hi[1])]
    contours, whole = [], 0
    for loop in loops:
        if _segments_cross_box(loop, lo, hi):
            cut = _clip_to_cell(loop, lo, hi)
            if len(cut) >= 3:
                contours.append(cut)
        else:   # it does not reach the cell: the whole cell is inside it or outside it
            whole += int(_windings([loop], ((lo + hi) / 2)[None, :])[0])
    if whole:
        contours += [square if whole > 0 else square[::-1]] * abs(whole)
    if not contours:
        return []
    if len(contours) == 1 and len(contours[0]) == 4 and _area(contours[0]) > 0 and \
            np.allclose(sorted(contours[0]), sorted(square)):
        a, b, c_, d = square
        return [a, b, d, d, b, c_]   # the whole cell, as the inner ones
    triangles, current = [], []
    t = tess.gluNewTess()
    tess.gluTessProperty(t, g.GLU_TESS_WINDING_RULE, g.GLU_TESS_WINDING_POSITIVE)
    tess.gluTessNormal(t, 0.0, 0.0, 1.0)
    tess.gluTessCallback(t, g.GLU_TESS_BEGIN, lambda mode: current.clear())
    tess.gluTessCallback(t, g.GLU_TESS_VERTEX, current.append)
    tess.gluTessCallback(t, g.GLU_TESS_END, lambda: triangles.extend(current))
    tess.gluTessCallback(t, g.GLU_TESS_COMBINE, lambda coords, data, weights: (coords[0], coords[1]))
    tess.gluTessBeginPolygon(t)
    for contour in contours:
        tess.gluTessBeginContour(t)
        for u, v in contour:
            tess.gluTessVertex(t, (u, v, 0.0), (u, v))
        tess.gluTessEndContour(t)
    tess.gluTessEndPolygon(t)
    return triangles


def _boundary_cells(loops, us, vs):
    """(nu, nv) booleans: the cells a loop segment's bounding box touches -- the ones to cut (a cell
    marked wrongly is cut to what it is whole)."""
    marked = np.zeros((len(us) - 1, len(vs) - 1), bool)
    for loop in loops:
        a, b = loop, np.roll(loop, -1, axis=0)
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        i0 = np.clip(np.searchsorted(us, lo[:, 0], "right") - 1, 0, len(us) - 2)
        i1 = np.clip(np.searchsorted(us, hi[:, 0], "left"), 1, len(us) - 1)
        j0 = np.clip(np.searchsorted(vs, lo[:, 1], "right") - 1, 0, len(vs) - 2)
        j1 = np.clip(np.searchsorted(vs, hi[:, 1], "left"), 1, len(vs) - 1)
        for ia, ib, ja, jb, keep in zip(i0, i1, j0, j1, (hi >= (us[0], vs[0])).all(1) & (lo <= (us[-1], vs[-1])).all(1)):
            if keep:
                marked[ia:ib, ja:jb] = True
    return marked


def _windings(loops, points):
    """The winding number of the loops about each of ``points`` (n, 2), vectorized over the points."""
    w = np.zeros(len(points), np.int64)
    x, y = points[:, 0][:, None], points[:, 1][:, None]
    for loop in loops:
        a, b = loop[None, :, :], np.roll(loop, -1, axis=0)[None, :, :]
        up = (a[..., 1] <= y) & (b[..., 1] > y)
        down = (a[..., 1] > y) & (b[..., 1] <= y)
        side = (b[..., 0] - a[..., 0]) * (y - a[..., 1]) - (x - a[..., 0]) * (b[..., 1] - a[..., 1])
        w += (up & (side > 0)).sum(axis=1) - (down & (side < 0)).sum(axis=1)
    return w


def _draw_trimmed(loops, mode, us, vs):
    """One piece of a trimmed surface through the evaluators (see the module): the cells wholly
    inside as two triangles each, the ones the loops cross cut."""
    from glcompat import gl

    from .glapi.evaluators import evaluate_at

    marked = _boundary_cells(loops, us, vs)
    ui, vi = np.nonzero(~marked)
    centres = np.stack([(us[ui] + us[ui + 1]) / 2, (vs[vi] + vs[vi + 1]) / 2], 1)
    inside = np.zeros(len(centres), bool)
    for k in range(0, len(centres), 2048):   # bounded memory: points x segments at a time
        inside[k:k + 2048] = _windings(loops, centres[k:k + 2048]) > 0
    ui, vi = ui[inside], vi[inside]
    # a, b, d, d, b, c of each cell: the diagonal of glEvalMesh2's strips
    cu = np.stack([ui, ui + 1, ui, ui, ui + 1, ui + 1], 1).ravel()
    cv = np.stack([vi, vi, vi + 1, vi + 1, vi, vi + 1], 1).ravel()
    tri_u, tri_v = list(us[cu]), list(vs[cv])
    for i, j in zip(*np.nonzero(marked)):
        for u, v in _cut_cell(loops, (us[i], vs[j]), (us[i + 1], vs[j + 1])):
            tri_u.append(u)
            tri_v.append(v)
    tri_u, tri_v = np.asarray(tri_u, np.float32), np.asarray(tri_v, np.float32)
    if mode == g.GLU_OUTLINE_PATCH:
        for loop in loops:
            gl.glBegin(gl.GL_LINE_LOOP)
            evaluate_at(loop[:, 0].astype(np.float32), loop[:, 1].astype(np.float32))
            gl.glEnd()
        return
    if mode == g.GLU_OUTLINE_POLYGON:
        for k in range(0, len(tri_u), 3):
            gl.glBegin(gl.GL_LINE_LOOP)
            evaluate_at(tri_u[k:k + 3], tri_v[k:k + 3])
            gl.glEnd()
        return
    gl.glBegin(gl.GL_TRIANGLES)
    evaluate_at(tri_u, tri_v)
    gl.glEnd()


def gluEndCurve(nurb):
    from glcompat import gl

    vertex = _vertex_kind(nurb.pieces, _CURVE_MAPS)
    if vertex is None:
        return
    gl.glPushAttrib(gl.GL_EVAL_BIT)
    for k, (u0, u1, points) in enumerate(dict(nurb.pieces)[vertex]):
        for kind, pieces in nurb.pieces:
            p = pieces[k] if len(pieces) > k else pieces[-1]
            gl.glMap1f(kind, p[0], p[1], p[2])
            gl.glEnable(kind)
        steps = _steps(nurb, points, 0, u1 - u0)
        gl.glMapGrid1f(steps, u0, u1)
        gl.glEvalMesh1(gl.GL_LINE, 0, steps)
    gl.glPopAttrib()
    nurb.pieces, nurb.kind = [], None
