"""GLU's NURBS renderer (GLU 1.3, chapter 7) for untrimmed curves and surfaces, drawn as SGI's libGLU's
OpenGL back end draws them: the NURBS is cut into Bezier pieces at its knots (Boehm's knot
insertion, float64), and each piece goes to GL's evaluators -- glMap1/glMap2 of every map the
program gave (vertex, normal, texture coordinates, colour), glMapGrid and glEvalMesh in the
GLU_DISPLAY_MODE (GL_FILL, outlines of the polygons, or of the patches) -- with the current
GL_AUTO_NORMAL.  The grid of a piece follows GLU_SAMPLING_METHOD: GLU_PATH_LENGTH (the default) and
GLU_PARAMETRIC_ERROR give it steps so that its control polygon's projected edges are at most
GLU_SAMPLING_TOLERANCE pixels; GLU_DOMAIN_DISTANCE takes GLU_U_STEP and GLU_V_STEP steps per unit of
the parameter.  libGLU estimates its steps in its own way, so grids and images can differ from
libGLU's by a step along a piece's edge; trimming (gluBeginTrim, gluPwlCurve) is not emulated yet.
"""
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
    nurb.kind, nurb.pieces = "surface", []


def gluBeginCurve(nurb):
    nurb.kind, nurb.pieces = "curve", []


def gluBeginTrim(nurb):
    raise NotImplementedError("gluBeginTrim: trimming NURBS surfaces is not emulated yet by glcompat")


def gluPwlCurve(*args):
    raise NotImplementedError("gluPwlCurve: trimming NURBS surfaces is not emulated yet by glcompat")


gluEndTrim = gluPwlCurve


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
    if len(knots) != count + order or any(b < a for a, b in zip(knots, knots[1:])):
        nurb.error(g.GLU_NURBS_ERROR4 if len(knots) != count + order else g.GLU_NURBS_ERROR5)
        return False
    return True


def gluNurbsCurve(nurb, knots, control, kind):
    """As PyOpenGL: control points of shape (count, values); the order is len(knots) - count."""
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
        if mode == g.GLU_OUTLINE_PATCH:
            gl.glEvalMesh2(gl.GL_LINE, 0, us, 0, 0)
            gl.glEvalMesh2(gl.GL_LINE, 0, us, vs, vs)
            gl.glEvalMesh2(gl.GL_LINE, 0, 0, 0, vs)
            gl.glEvalMesh2(gl.GL_LINE, us, us, 0, vs)
        else:
            gl.glEvalMesh2(gl.GL_FILL if mode == g.GLU_FILL else gl.GL_LINE, 0, us, 0, vs)
    gl.glPopAttrib()
    nurb.pieces, nurb.kind = [], None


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
