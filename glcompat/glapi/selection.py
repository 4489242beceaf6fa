"""Selection (GL 1.5, section 5.2): glSelectBuffer, glRenderMode (feedback's records: feedback.py), the
name stack and gluPickMatrix's use of them.

In GL_SELECT mode nothing is drawn: each primitive the renderer would draw is transformed, clipped
against the view volume and the enabled clip planes, and culled as Mesa's draw module does it
(quads and polygons as its pipeline splits them), and every one that survives marks a hit and
widens the hit's depth range.  A hit record -- the name stack's depth, the least and greatest window
depth times 2^32 - 1 (in float32, as Mesa scales them), the names -- is written when the name stack
changes or the mode is left.  Window depths are computed in float32 in Mesa's order of operations,
so that records of unclipped primitives equal Mesa's to the last bit.

glRenderMode(GL_RENDER) returns the hit records as PyOpenGL does: a list of records with ``near``,
``far`` (floats in [0, 1]) and ``names``, each also a (near, far, names) tuple.
"""
from dataclasses import dataclass, field

import numpy as np

from .. import constants as c
from ..assembly import PRIMITIVE_CLASS, TRIANGLE_CLASS, LINE_CLASS, range_indices
from ..errors import record
from .common import NOTHING, changing, checked, enum_name

MAX_NAME_STACK_DEPTH = 64   # Mesa's
_DEPTH_SCALE = np.float32(4294967295.0)   # 2^32 - 1, which float32 rounds to 2^32 as Mesa's does


@dataclass
class SelectState:
    buffer: np.ndarray = None
    names: list = field(default_factory=list)
    hit: bool = False
    zmin: float = 1.0
    zmax: float = -1.0
    count: int = 0            # values written, or that would have been (> size: overflow)
    hits: int = 0
    records: list = field(default_factory=list)


class SelectRecord:
    """A hit as PyOpenGL's GLSelectRecord: near and far depths in [0, 1], the names."""
    __slots__ = ("near", "far", "names")

    def __init__(self, near, far, names):
        self.near, self.far, self.names = near / 4294967295.0, far / 4294967295.0, list(names)

    def __getitem__(self, key):
        return (self.near, self.far, self.names)[key]

    def __iter__(self):
        return iter((self.near, self.far, self.names))

    def __len__(self):
        return 3

    def __repr__(self):
        return f"SelectRecord(near={self.near!r}, far={self.far!r}, names={self.names!r})"


def _select(ctx):
    if not hasattr(ctx, "select"):
        ctx.select = SelectState()
    return ctx.select


def glSelectBuffer(size, buffer=None):
    """As PyOpenGL: the buffer (a uint32 array of ``size``, made when not given) is returned."""
    ctx = checked("glSelectBuffer")
    if not ctx:
        return None
    sel = _select(ctx)
    if ctx.render_mode == c.GL_SELECT:
        return record(ctx, c.GL_INVALID_OPERATION, "glSelectBuffer", "glSelectBuffer while in GL_SELECT mode")
    if int(size) < 0:
        return record(ctx, c.GL_INVALID_VALUE, "glSelectBuffer", f"size must be >= 0, got {size}")
    sel.buffer = np.zeros(int(size), np.uint32) if buffer is None else buffer
    return sel.buffer


def _write(sel, value):
    if sel.count < len(sel.buffer):
        sel.buffer[sel.count] = value
    sel.count += 1


def _scaled(z):
    """A depth as the hit record holds it: clamped to [0, 1] (a clipped vertex can come out a float32
    step outside), times 2^32 - 1 in float32, as Mesa scales it -- and as Mesa's conversion to a
    32-bit integer wraps it, a depth of exactly 1 (2^32 in float32) is 0."""
    return int(np.float32(_DEPTH_SCALE * np.float32(min(max(z, 0.0), 1.0)))) % 2 ** 32


def _write_hit(sel):
    """The pending hit's record, as Mesa writes it; the hit flag and depths reset."""
    zmin, zmax = _scaled(sel.zmin), _scaled(sel.zmax)
    for value in (len(sel.names), zmin, zmax, *sel.names):
        _write(sel, value)
    if sel.count <= len(sel.buffer):
        sel.records.append((zmin, zmax, list(sel.names)))
    sel.hits += 1
    sel.hit, sel.zmin, sel.zmax = False, 1.0, -1.0


def glRenderMode(mode):
    ctx = checked("glRenderMode")
    if not ctx:
        return 0
    sel = _select(ctx)
    if mode not in (c.GL_RENDER, c.GL_SELECT, c.GL_FEEDBACK):
        return record(ctx, c.GL_INVALID_ENUM, "glRenderMode", f"mode must be GL_RENDER, GL_SELECT or GL_FEEDBACK, "
                                                              f"got {enum_name(mode)}")
    from . import feedback

    ctx.renderer.flush()
    result = 0
    if ctx.render_mode == c.GL_FEEDBACK:
        result = feedback.finish(ctx)
    if ctx.render_mode == c.GL_SELECT:
        if sel.hit:
            _write_hit(sel)
        overflow = sel.count > len(sel.buffer)
        result = [SelectRecord(*r) for r in sel.records]
        if overflow:
            record(ctx, c.GL_STACK_OVERFLOW, "glRenderMode",
                   f"the selection buffer of {len(sel.buffer)} values is too small for the hit records")
    if mode == c.GL_SELECT:
        if sel.buffer is None:
            return record(ctx, c.GL_INVALID_OPERATION, "glRenderMode", "GL_SELECT needs glSelectBuffer first")
        sel.names, sel.hit, sel.zmin, sel.zmax, sel.count, sel.hits, sel.records = [], False, 1.0, -1.0, 0, 0, []
    if mode == c.GL_FEEDBACK and not feedback.start(ctx):
        return result
    ctx.render_mode = int(mode)
    return result


def _name_call(name):
    """The name-stack calls do nothing outside GL_SELECT; in it, a pending hit is written first."""
    ctx = changing(name, NOTHING)
    if not ctx or ctx.render_mode != c.GL_SELECT:
        return None, None
    ctx.renderer.flush()
    sel = ctx.select
    if sel.hit:
        _write_hit(sel)
    return ctx, sel


def glInitNames():
    ctx, sel = _name_call("glInitNames")
    if sel is not None:
        sel.names.clear()


def glPushName(name):
    ctx, sel = _name_call("glPushName")
    if sel is None:
        return
    if len(sel.names) >= MAX_NAME_STACK_DEPTH:
        return record(ctx, c.GL_STACK_OVERFLOW, "glPushName", f"the name stack holds {MAX_NAME_STACK_DEPTH} names")
    sel.names.append(int(name) & 0xFFFFFFFF)


def glPopName():
    ctx, sel = _name_call("glPopName")
    if sel is None:
        return
    if not sel.names:
        return record(ctx, c.GL_STACK_UNDERFLOW, "glPopName", "the name stack is empty")
    sel.names.pop()


def glLoadName(name):
    ctx, sel = _name_call("glLoadName")
    if sel is None:
        return
    if not sel.names:
        return record(ctx, c.GL_INVALID_OPERATION, "glLoadName", "the name stack is empty (glPushName first)")
    sel.names[-1] = int(name) & 0xFFFFFFFF


# --- the primitives, in select mode ------------------------------------------------------------------

def _clip_space(ctx, positions):
    """Clip coordinates (float32, MVP = P MV computed in float32 as Mesa does) and eye coordinates."""
    mv = ctx.stacks[c.GL_MODELVIEW].top.astype(np.float32)
    p = ctx.stacks[c.GL_PROJECTION].top.astype(np.float32)
    mvp = np.zeros((4, 4), np.float32)
    for k in range(4):
        mvp += np.outer(p[:, k], mv[k, :]).astype(np.float32)
    v = positions.astype(np.float32)
    clip = np.zeros((len(v), 4), np.float32)
    for k in range(4):
        clip += (v[:, k:k + 1] * mvp[:, k][None, :]).astype(np.float32)
    eye = positions.astype(np.float64) @ ctx.stacks[c.GL_MODELVIEW].top.T
    return clip, eye


def _planes(ctx, clip, eye):
    """(N, P) signed distances of the vertices to every clipping plane (inside >= 0)."""
    w = clip[:, 3:4]
    columns = [w + clip[:, 0:1], w - clip[:, 0:1], w + clip[:, 1:2], w - clip[:, 1:2], w + clip[:, 2:3],
               w - clip[:, 2:3]]
    for i, plane in enumerate(ctx.state.transform.clip_planes):
        if ctx.state.enable.caps[c.GL_CLIP_PLANE0 + i]:
            columns.append((eye @ np.asarray(plane, np.float64))[:, None])
    return np.concatenate(columns, axis=1).astype(np.float64)


def _window_z(ctx, clip):
    """Window depths as Mesa's draw module computes them: z / w by the reciprocal, then the depth
    range's scale and offset, in float32."""
    near, far = (np.float32(v) for v in ctx.state.viewport.depth_range)
    ndc = clip[:, 2] * (np.float32(1.0) / clip[:, 3])
    return ndc * np.float32((far - near) * np.float32(0.5)) + np.float32((far + near) * np.float32(0.5))


def _clip_polygon(points, distances):
    """Sutherland-Hodgman in homogeneous coordinates: the clipped polygon's points."""
    poly = list(zip(points, distances))
    for plane in range(distances.shape[1]):
        out = []
        for (p, d), (q, e) in zip(poly, poly[1:] + poly[:1]):
            if d[plane] >= 0:
                out.append((p, d))
            if (d[plane] >= 0) != (e[plane] >= 0):
                t = d[plane] / (d[plane] - e[plane])
                out.append((p + t * (q - p), d + t * (e - d)))
        poly = out
        if not poly:
            break
    return np.array([p for p, _ in poly]) if poly else np.zeros((0, 4))


def _culled(ctx, clip_triangle):
    """Whether culling discards a triangle (given by its clip coordinates, all w > 0)."""
    if not ctx.state.enable.caps[c.GL_CULL_FACE]:
        return False
    xy = clip_triangle[:, :2] / clip_triangle[:, 3:4]
    (ax, ay), (bx, by) = xy[1] - xy[0], xy[2] - xy[0]
    area = ax * by - ay * bx
    front = (area > 0) == (ctx.state.polygon.front_face == c.GL_CCW)
    mode = ctx.state.polygon.cull_face
    return mode == c.GL_FRONT_AND_BACK or (mode == c.GL_FRONT) == front


def _hit(ctx, zs):
    sel = ctx.select
    sel.hit = True
    sel.zmin, sel.zmax = min(sel.zmin, float(np.min(zs))), max(sel.zmax, float(np.max(zs)))


def select_primitives(ctx, vertices, groups):
    """The renderer's draw in GL_SELECT mode: hits instead of pixels (in GL_FEEDBACK, records)."""
    if ctx.render_mode == c.GL_FEEDBACK:
        from .feedback import feedback_primitives

        return feedback_primitives(ctx, vertices, groups)
    for _, points, _ in surviving_primitives(ctx, vertices, groups):
        _hit(ctx, _window_z(ctx, points[:, :4].astype(np.float32)))


def raster_hit(ctx, z):
    """A valid raster position in GL_SELECT mode is a hit at its depth (GL 1.5, 5.2)."""
    if ctx.render_mode == c.GL_SELECT:
        _hit(ctx, np.array([z]))


def surviving_primitives(ctx, vertices, groups, attributes=None):
    """Each primitive the renderer would draw that is left after clipping and culling, as Mesa's
    draw module decomposes, clips and culls it: (its vertex count, its points -- clip coordinates,
    then the ``attributes`` columns, interpolated where clipped -- and whether it was clipped).  A
    primitive with a non-finite vertex is none (Mesa draws nothing of it)."""
    clip, eye = _clip_space(ctx, np.asarray(vertices)[:, :4])
    dist = _planes(ctx, clip, eye)
    columns = clip.astype(np.float64)
    if attributes is not None:
        columns = np.concatenate([columns, attributes], axis=1)
    for _, ranges in groups:
        for rng in ranges:
            size = {TRIANGLE_CLASS: 3, LINE_CLASS: 2}.get(PRIMITIVE_CLASS[rng[0]], 1)
            for prim in range_indices(rng, flat=True, clipped=True).reshape(-1, size):
                d = dist[prim]
                if not np.isfinite(clip[prim]).all() or (d < 0).all(axis=0).any():
                    continue                    # non-finite, or outside one plane: nothing of it is left
                clipped = not (d >= 0).all()
                points = _clip_polygon(columns[prim], d) if clipped else columns[prim]
                if len(points) < size or (size == 3 and _culled(ctx, points[:3, :4] if clipped else clip[prim])):
                    continue
                yield size, points, clipped


__all__ = [n for n in globals() if n.startswith("gl")]
