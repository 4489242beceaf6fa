"""Evaluators (GL 1.5, section 5.1): glMap1/glMap2, glMapGrid, glEvalCoord, glEvalPoint, glEvalMesh and
glGetMap.

The maps are Bezier curves and patches: a point is the sum of the control points weighted by the
Bernstein polynomials of its domain coordinate, evaluated here in float64 (vectorized).  Each
glEvalCoord emits what GL says it does -- the enabled maps' colour, normal (or with GL_AUTO_NORMAL
the patch's normal, from its derivatives) and texture coordinate, then a vertex from the vertex map
-- through the immediate-mode path, and leaves the current values as they were.  glEvalMesh issues
the primitives and the grid coordinates Mesa does (triangle strips a row of the grid; the coordinates
stepped in float32 as Mesa steps them), so that images match.

Control points belong to the context, not to an attribute group; the map enables, GL_AUTO_NORMAL and
the grids are GL_EVAL_BIT's (state.EvalState).
"""
from dataclasses import dataclass
from math import comb

import numpy as np

from .. import constants as c
from .. import context as _context
from ..errors import record
from . import vertex
from .common import NOTHING, changing, check_enum, checked, enum_name, number_array

MAX_EVAL_ORDER = 30   # Mesa's
_KINDS = {"VERTEX_3": (3, (0, 0, 0)), "VERTEX_4": (4, (0, 0, 0, 1)), "INDEX": (1, (1,)),
          "COLOR_4": (4, (1, 1, 1, 1)), "NORMAL": (3, (0, 0, 1)), "TEXTURE_COORD_1": (1, (0,)),
          "TEXTURE_COORD_2": (2, (0, 0)), "TEXTURE_COORD_3": (3, (0, 0, 0)), "TEXTURE_COORD_4": (4, (0, 0, 0, 1))}
# target -> (dimensions, components, default point)
TARGETS = {getattr(c, f"GL_MAP{d}_{kind}"): (d, k, default) for d in (1, 2) for kind, (k, default) in _KINDS.items()}
MAP_CAPS = tuple(TARGETS) + (c.GL_AUTO_NORMAL,)
# the texture coordinate maps in the order GL prefers them (the one of most components)
_TEXCOORDS = ("TEXTURE_COORD_4", "TEXTURE_COORD_3", "TEXTURE_COORD_2", "TEXTURE_COORD_1")


@dataclass
class EvalMap:
    orders: tuple       # (uorder,) or (uorder, vorder)
    domain: tuple       # (u1, u2) or (u1, u2, v1, v2)
    points: np.ndarray  # (uorder, k) or (uorder, vorder, k), float32 as GL stores them


def _maps(ctx):
    if not hasattr(ctx, "eval_maps"):
        ctx.eval_maps = {t: EvalMap((1,) * d, (0.0, 1.0) * d, np.array(default, np.float32).reshape((1,) * d + (k,)))
                         for t, (d, k, default) in TARGETS.items()}
    return ctx.eval_maps


# --- defining maps --------------------------------------------------------------------------------

def _check_map(ctx, name, target, dims):
    if target not in TARGETS or TARGETS[target][0] != dims:
        record(ctx, c.GL_INVALID_ENUM, name, f"target must be a GL_MAP{dims}_* map, got {enum_name(target)}")
        return None
    return TARGETS[target][1]


def _control_points(name, points, orders, strides, k):
    """The (orders..., k) control points from a flat array with GL's strides (in values)."""
    flat = number_array(name, points)
    index = sum(np.arange(o).reshape((-1,) + (1,) * (len(orders) - 1 - axis)) * s
                for axis, (o, s) in enumerate(zip(orders, strides)))
    index = np.asarray(index)[..., None] + np.arange(k)
    if index.max() >= flat.size:
        raise ValueError(f"{name}: {orders} control points of stride {strides} need {index.max() + 1} values, "
                         f"got {flat.size}")
    return flat[index].astype(np.float32)


def _define(name, target, domain, orders, strides, points):
    ctx = checked(name)
    if not ctx:
        return
    k = _check_map(ctx, name, target, len(orders))
    if k is None:
        return
    for lo, hi in zip(domain[::2], domain[1::2]):
        if lo == hi:
            return record(ctx, c.GL_INVALID_VALUE, name, f"the domain's ends must differ, got {lo} and {hi}")
    if any(not 1 <= o <= MAX_EVAL_ORDER for o in orders):
        return record(ctx, c.GL_INVALID_VALUE, name, f"orders must be in 1..{MAX_EVAL_ORDER}, got {orders}")
    if any(s < k for s in strides):
        return record(ctx, c.GL_INVALID_VALUE, name, f"strides {strides} are less than the {k} values of a point")
    _maps(ctx)[target] = EvalMap(tuple(int(o) for o in orders), tuple(float(np.float32(d)) for d in domain),
                                 _control_points(name, points, orders, strides, k))


def _map1(name):
    def call(target, u1, u2, *rest):
        """glMap1f(target, u1, u2, points) as PyOpenGL takes it (points of shape (order, stride)), or
        C's glMap1f(target, u1, u2, stride, order, points)."""
        if len(rest) == 1:
            points = np.asarray(rest[0], np.float64)
            if points.ndim != 2:
                raise ValueError(f"{name}(target, u1, u2, points): points must be (order, values), got shape "
                                 f"{points.shape}")
            stride, order = points.shape[1], points.shape[0]
        elif len(rest) == 3:
            stride, order, points = rest
        else:
            raise TypeError(f"{name} takes (target, u1, u2, points) or (target, u1, u2, stride, order, points)")
        _define(name, target, (u1, u2), (int(order),), (int(stride),), points)
    call.__name__ = call.__qualname__ = name
    return call


def _map2(name):
    def call(target, u1, u2, *rest):
        """glMap2f(target, u1, u2, v1, v2, points) as PyOpenGL takes it (points of shape (uorder,
        vorder, values)), or C's glMap2f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points)."""
        if len(rest) == 3:
            v1, v2, points = rest
            points = np.asarray(points, np.float64)
            if points.ndim != 3:
                raise ValueError(f"{name}(target, u1, u2, v1, v2, points): points must be (uorder, vorder, "
                                 f"values), got shape {points.shape}")
            orders, strides = points.shape[:2], (points.shape[1] * points.shape[2], points.shape[2])
        elif len(rest) == 7:
            ustride, uorder, v1, v2, vstride, vorder, points = rest
            orders, strides = (int(uorder), int(vorder)), (int(ustride), int(vstride))
        else:
            raise TypeError(f"{name} takes (target, u1, u2, v1, v2, points) or "
                            f"(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points)")
        _define(name, target, (u1, u2, v1, v2), orders, strides, points)
    call.__name__ = call.__qualname__ = name
    return call


glMap1f, glMap1d = _map1("glMap1f"), _map1("glMap1d")
glMap2f, glMap2d = _map2("glMap2f"), _map2("glMap2d")


def _grid(name, field, axes):
    def call(*args):
        ctx = checked(name)
        if not ctx:
            return
        if len(args) != 3 * axes:
            raise TypeError(f"{name} takes {3 * axes} arguments (n, u1, u2 per axis), got {len(args)}")
        values = [(int(args[3 * i]), np.float32(args[3 * i + 1]), np.float32(args[3 * i + 2])) for i in range(axes)]
        if any(n < 1 for n, _, _ in values):
            return record(ctx, c.GL_INVALID_VALUE, name, f"the grid's partitions must be >= 1, got "
                                                         f"{[n for n, _, _ in values]}")
        setattr(ctx.state.eval, field, tuple(values))
    call.__name__ = call.__qualname__ = name
    return call


glMapGrid1f, glMapGrid1d = _grid("glMapGrid1f", "grid1", 1), _grid("glMapGrid1d", "grid1", 1)
glMapGrid2f, glMapGrid2d = _grid("glMapGrid2f", "grid2", 2), _grid("glMapGrid2d", "grid2", 2)


# --- evaluating -----------------------------------------------------------------------------------

def _basis(t, degree):
    """(N, degree + 1) Bernstein polynomials of the degree at t (an (N, 1) column)."""
    i = np.arange(degree + 1)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.array([comb(degree, j) for j in i], np.float64) * t ** i * (1 - t) ** (degree - i)


def _bernstein(t, order):
    """(N, order) Bernstein basis of degree order - 1 at t, and its derivative."""
    n = order - 1
    t = np.asarray(t, np.float64)[:, None]
    basis = _basis(t, n)
    if n == 0:
        return basis, np.zeros_like(basis)
    padded = np.concatenate([np.zeros_like(t), _basis(t, n - 1), np.zeros_like(t)], axis=1)
    return basis, n * (padded[:, :-1] - padded[:, 1:])


def _normalized(u, lo, hi):
    """The domain coordinate as Mesa takes it, (u - u1) / (u2 - u1), in float32."""
    return (np.float32(u) - np.float32(lo)) * np.float32(1.0 / np.float32(hi - lo))


def evaluate(m, u, v=None, derivatives=False):
    """The map at parameters u (and v): (N, k) points, and with ``derivatives`` their d/du, d/dv in
    the normalized domain."""
    bu, du = _bernstein(_normalized(np.atleast_1d(u), *m.domain[:2]), m.orders[0])
    points = m.points.astype(np.float64)
    if v is None:
        return bu @ points
    bv, dv = _bernstein(_normalized(np.atleast_1d(v), *m.domain[2:]), m.orders[1])
    value = np.einsum("ni,nj,ijk->nk", bu, bv, points)
    if not derivatives:
        return value
    return value, np.einsum("ni,nj,ijk->nk", du, bv, points), np.einsum("ni,nj,ijk->nk", bu, dv, points)


def _enabled(ctx, dims, kind):
    target = getattr(c, f"GL_MAP{dims}_{kind}")
    return target if ctx.state.enable.caps[target] else None


def _attributes(ctx, dims, u, v):
    """The evaluated (colour, normal, texcoord, vertex) arrays at the parameters (None for a map that
    is off): what glEvalCoord emits, per point."""
    maps = _maps(ctx)

    def value(kind):
        target = _enabled(ctx, dims, kind)
        return None if target is None else evaluate(maps[target], u, v)
    vertex_target = _enabled(ctx, dims, "VERTEX_4") or _enabled(ctx, dims, "VERTEX_3")
    if vertex_target is None:
        return None
    texcoord = next((value(kind) for kind in _TEXCOORDS if _enabled(ctx, dims, kind)), None)
    color, normal = value("COLOR_4"), value("NORMAL")
    if dims == 2 and ctx.state.enable.caps[c.GL_AUTO_NORMAL]:
        position, du, dv = evaluate(maps[vertex_target], u, v, derivatives=True)
        normal = _auto_normal(position, du, dv)
    else:
        position = evaluate(maps[vertex_target], u, v)
    return color, normal, texcoord, position


def _auto_normal(p, du, dv):
    """GL_AUTO_NORMAL: the unit normal du x dv, of the projected point for a rational (w) patch; a
    zero cross product stays zero (Mesa's NORMALIZE_3FV)."""
    if p.shape[1] == 4:
        du = du[:, :3] * p[:, 3:4] - du[:, 3:4] * p[:, :3]
        dv = dv[:, :3] * p[:, 3:4] - dv[:, 3:4] * p[:, :3]
    n = np.cross(du[:, :3], dv[:, :3])
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return np.where(length > 0, n / np.where(length > 0, length, 1.0), 0.0)


def _emit(ctx, dims, u, v=None):
    """Emit the vertices at the parameters through the immediate-mode path; the current values are
    left as they were."""
    from glcompat import gl

    if ctx.compiling is not None:   # evaluated when the list is called, with the maps of then
        return ctx.compiling.defer_evaluation(ctx, _evaluate_now, (dims, u, v))
    found = _attributes(ctx, dims, u, v)
    if found is None:
        return
    color, normal, texcoord, position = found
    saved = vertex.save_current()
    tex_call = None if texcoord is None else getattr(gl, f"glTexCoord{texcoord.shape[1]}f")
    vertex_call = gl.glVertex4f if position.shape[1] == 4 else gl.glVertex3f
    for n in range(len(position)):
        if color is not None:
            gl.glColor4f(*color[n])
        if normal is not None:
            gl.glNormal3f(*normal[n])
        if tex_call is not None:
            tex_call(*texcoord[n])
        vertex_call(*position[n])
    vertex.restore_current(saved)


def evaluate_at(u, v):
    """glEvalCoord2f at each of the (float32) parameter pairs, in one evaluation: the vertices go
    into the open primitive (GLU's NURBS renderer draws trimmed surfaces so)."""
    _emit(_context.current(), 2, np.asarray(u, np.float32), np.asarray(v, np.float32))


def _evaluate_now(dims, u, v):
    _emit(_context.current(), dims, u, v)


def _coord(name, dims, vector):
    def call(*args):
        ctx = _context.current()     # a vertex command: between glBegin and glEnd as glVertex is
        values = list(number_array(name, args[0])) if vector else [float(a) for a in args]
        if len(values) < dims:
            raise ValueError(f"{name} needs {dims} coordinates, got {len(values)}")
        _emit(ctx, dims, np.float32(values[0]), np.float32(values[1]) if dims == 2 else None)
    call.__name__ = call.__qualname__ = name
    return call


glEvalCoord1f, glEvalCoord1d = _coord("glEvalCoord1f", 1, False), _coord("glEvalCoord1d", 1, False)
glEvalCoord1fv, glEvalCoord1dv = _coord("glEvalCoord1fv", 1, True), _coord("glEvalCoord1dv", 1, True)
glEvalCoord2f, glEvalCoord2d = _coord("glEvalCoord2f", 2, False), _coord("glEvalCoord2d", 2, False)
glEvalCoord2fv, glEvalCoord2dv = _coord("glEvalCoord2fv", 2, True), _coord("glEvalCoord2dv", 2, True)


def _step(grid):
    n, lo, hi = grid
    return np.float32((hi - lo) / np.float32(n))


def glEvalPoint1(i):
    ctx = _context.current()
    if ctx.compiling is not None:   # the grid of the call, too
        return ctx.compiling.defer_evaluation(ctx, glEvalPoint1, (int(i),))
    grid = ctx.state.eval.grid1[0]
    _emit(ctx, 1, np.float32(int(i)) * _step(grid) + grid[1])


def glEvalPoint2(i, j):
    ctx = _context.current()
    if ctx.compiling is not None:
        return ctx.compiling.defer_evaluation(ctx, glEvalPoint2, (int(i), int(j)))
    gu, gv = ctx.state.eval.grid2
    _emit(ctx, 2, np.float32(int(i)) * _step(gu) + gu[1], np.float32(int(j)) * _step(gv) + gv[1])


def _stepped(grid, first, last):
    """Mesa's grid coordinates from index ``first`` to ``last``: u1 + first du, then += du in float32."""
    du = _step(grid)
    start = np.float32(grid[1] + np.float32(first) * du)
    count = max(int(last) - int(first) + 1, 0)
    return np.cumsum(np.concatenate([[start], np.full(max(count - 1, 0), du, np.float32)]), dtype=np.float32)[:count]


def glEvalMesh1(mode, i1, i2):
    from glcompat import gl

    ctx = checked("glEvalMesh1")
    if not ctx or not check_enum(ctx, "glEvalMesh1", mode, (c.GL_POINT, c.GL_LINE), "mode"):
        return
    if _attributes(ctx, 1, np.zeros(1), None) is None:
        return   # no vertex map enabled: no effect
    gl.glBegin(gl.GL_POINTS if mode == c.GL_POINT else gl.GL_LINE_STRIP)
    _emit(ctx, 1, _stepped(ctx.state.eval.grid1[0], i1, i2))
    gl.glEnd()


def glEvalMesh2(mode, i1, i2, j1, j2):
    from glcompat import gl

    ctx = checked("glEvalMesh2")
    if not ctx or not check_enum(ctx, "glEvalMesh2", mode, (c.GL_POINT, c.GL_LINE, c.GL_FILL), "mode"):
        return
    if _attributes(ctx, 2, np.zeros(1), np.zeros(1)) is None:
        return
    gu, gv = ctx.state.eval.grid2
    us, vs = _stepped(gu, i1, i2), _stepped(gv, j1, j2)
    if mode == c.GL_POINT:
        gl.glBegin(gl.GL_POINTS)
        _emit(ctx, 2, np.tile(us, len(vs)), np.repeat(vs, len(us)))
        gl.glEnd()
    elif mode == c.GL_LINE:
        for v in vs:
            _strip(ctx, gl.GL_LINE_STRIP, us, np.full(len(us), v, np.float32))
        for u in us:
            _strip(ctx, gl.GL_LINE_STRIP, np.full(len(vs), u, np.float32), vs)
    else:
        dv = _step(gv)
        for v in vs[:-1] if len(vs) else ():
            pair = np.stack([np.full(len(us), v, np.float32), np.full(len(us), np.float32(v + dv), np.float32)], 1)
            _strip(ctx, gl.GL_TRIANGLE_STRIP, np.repeat(us, 2), pair.ravel())


def _strip(ctx, mode, us, vs):
    from glcompat import gl

    gl.glBegin(mode)
    _emit(ctx, 2, us, vs)
    gl.glEnd()


# --- queries ----------------------------------------------------------------------------------------

def _get_map(name, dtype):
    def call(target, query, v=None):
        """The answer; with ``v`` (an array, as PyOpenGL's glGetMapfv takes one), written into it too."""
        ctx = changing(name, NOTHING)
        if not ctx:
            return None
        if target not in TARGETS:
            return record(ctx, c.GL_INVALID_ENUM, name, f"target must be a GL_MAP1_* or GL_MAP2_* map, got "
                                                        f"{enum_name(target)}")
        m = _maps(ctx)[target]
        answers = {c.GL_COEFF: m.points.ravel(), c.GL_ORDER: np.array(m.orders), c.GL_DOMAIN: np.array(m.domain)}
        if query not in answers:
            return record(ctx, c.GL_INVALID_ENUM, name, f"query must be GL_COEFF, GL_ORDER or GL_DOMAIN, got "
                                                        f"{enum_name(query)}")
        value = np.asarray(answers[query])
        value = np.round(value).astype(dtype) if np.issubdtype(dtype, np.integer) else value.astype(dtype)
        if v is not None:
            out = np.asarray(v).reshape(-1)
            if out.size < value.size:
                raise ValueError(f"{name}: the array holds {out.size} values, the answer has {value.size}")
            out[:value.size] = value
            return v
        return value[0] if value.size == 1 else value
    call.__name__ = call.__qualname__ = name
    return call


glGetMapfv, glGetMapdv, glGetMapiv = (_get_map("glGetMapfv", np.float32), _get_map("glGetMapdv", np.float64),
                                      _get_map("glGetMapiv", np.int32))

__all__ = [n for n in globals() if n.startswith("gl")]
