"""The Mesa-compatibility passes: where GL leaves a choice to the implementation (how a quad is cut
into triangles, how unfilled polygons become lines and points, how the stipple counter runs, what
float32 keeps of a large texture coordinate), glcompat decides on the CPU as Mesa does, so that
images match Mesa's pixel for pixel.  The renderer asks these before it draws.
"""
from typing import NamedTuple, Optional

import numpy as np

from . import constants as c
from .assembly import LINE_CLASS, POINT_CLASS, TRIANGLE_CLASS, line_restarts, quad_ranges_indices, range_indices, \
    run_indices
from .glapi.vertex import BASE_FLOATS
from .matrix import is_identity
from .state import CLIP_CAPS
from .unfilled import unfilled


# Beyond this many ranges in a flush, quads are assembled with array operations over all of them.
_MANY = 8
# Up to this many vertices, a range's clip test is made in Python (MesaPasses._few_outside).
_FEW = 16


class Piece(NamedTuple):
    """One draw call's worth of a flush: primitives of one class in one state."""
    cls: int                    # TRIANGLE_CLASS, LINE_CLASS or POINT_CLASS
    indices: np.ndarray         # uint32 vertex indices, in draw order
    restart: Optional[np.ndarray]   # lines: where the stipple counter restarts, per segment
    cpu_culled: bool            # unfilled polygons: culled on the CPU, so GL must not cull again
    facing: Optional[bool]      # two-sided outlines: the face decided on the CPU (None: GL decides)
    shifted: bool               # its vertices carry a polygon-offset depth shift (a_depth_offset)


class MesaPasses:
    def __init__(self, renderer):
        self.renderer = renderer
        self.ctx = renderer.ctx
        self.stipple_carry = 0.0   # the stipple counter runs on across the pieces of one flush

    def pieces(self, vertices, groups, clipped):
        """(vertices, [Piece], NDC depth shift of each vertex or None), the pieces in draw order;
        ``clipped`` holds quads_clipped of each range, group by group.  Unfilled polygons are culled on the CPU,
        split by face where two-sided lighting needs it (``facing``), and when flat-shaded or offset
        (GL_POLYGON_OFFSET_LINE / _POINT) add vertices of their own: recoloured by their provoking
        one, shifted in depth by their triangle's offset."""
        state = self.ctx.state
        flat = state.lighting.shade_model == c.GL_FLAT
        unfilled_mode = (state.polygon.mode_front, state.polygon.mode_back) != (c.GL_FILL, c.GL_FILL)
        pieces, extra, shifts = [], [], []
        base = len(vertices)
        for (cls, ranges), group_clipped in zip(groups, clipped):
            if cls == TRIANGLE_CLASS and unfilled_mode:
                # by face where the colour depends on it: two-sided lighting, or a GLSL program (it may
                # read gl_FrontFacing or, with GL_VERTEX_PROGRAM_TWO_SIDE, gl_BackColor)
                split = self.ctx.program is not None or (state.enable.caps[c.GL_LIGHTING] and state.lighting.two_side)
                position = vertices[:, :4].astype(np.float64)
                parts = unfilled(ranges, self._window(position), state, split, self._clip_distances(position))
                for mode, facing, idx, provoking, restart, shift, blend in parts:
                    sub = {c.GL_FILL: TRIANGLE_CLASS, c.GL_LINE: LINE_CLASS, c.GL_POINT: POINT_CLASS}[mode]
                    if (flat or shift is not None or blend is not None) and sub != TRIANGLE_CLASS:
                        copies = vertices[idx].copy() if blend is None else \
                            (vertices[blend[0]] * blend[1][:, :, None]).sum(axis=1).astype(np.float32)
                        if flat:   # the provoking vertex's colour, and its normal for lighting
                            copies[:, 4:11] = vertices[provoking, 4:11]
                        extra.append(copies)
                        shifts.append((base, shift))
                        idx = np.arange(base, base + len(idx), dtype=np.uint32)
                        base += len(idx)
                    pieces.append(Piece(sub, idx, restart, True, facing, shift is not None))
            else:
                # Mesa decides how to split quads per draw, that is per glBegin/glEnd range
                if cls == TRIANGLE_CLASS and len(ranges) > _MANY and all(r[0] == c.GL_QUADS and len(r) == 3 for r in ranges):
                    idx = quad_ranges_indices(ranges, group_clipped, flat)
                elif cls == TRIANGLE_CLASS and len(ranges) == 1:
                    idx = range_indices(ranges[0], flat, group_clipped[0])
                elif cls == TRIANGLE_CLASS:
                    idx = np.concatenate([range_indices(r, flat, f) for r, f in zip(ranges, group_clipped)])
                else:
                    idx = run_indices(ranges, flat)
                restart = line_restarts(ranges) if cls == LINE_CLASS else None
                pieces.append(Piece(cls, idx, restart, False, None, False))
        if extra:
            vertices = np.concatenate([vertices, *extra])
        return vertices, pieces, self._depth_shift(len(vertices), shifts)

    def _depth_shift(self, count, shifts):
        """The a_depth_offset of ``count`` vertices: the window-space ``shifts`` ((first vertex,
        shifts) pairs) in NDC, zero elsewhere; None when nothing is shifted."""
        shifts = [(first, shift) for first, shift in shifts if shift is not None]
        near, far = self.ctx.state.viewport.depth_range
        if not shifts or near == far:
            return None
        out = np.zeros(count, np.float32)
        for first, shift in shifts:
            out[first:first + len(shift)] = shift * (2.0 / (far - near))
        return out

    # Beyond this magnitude float32 keeps less than 1/4096 of a repeat period.
    _REDUCE_ABOVE = 4096.0

    def reduce_texcoords(self, batch, vertices):
        """Large coordinates on repeating axes lose their fraction in float32.  Where a unit repeats
        an axis, takes the coordinate as given (no texgen) and has an identity texture matrix, each
        glBegin/glEnd range is shifted by a whole number of periods (an even one for mirrored
        repeat) computed in float64 from the Python floats, so that only the fraction reaches GL."""
        if self.ctx.program is not None or all(self.renderer.unit_texture(i) is None for i in range(batch.units)):
            return vertices   # (a GLSL program's coordinates are its own to interpret)
        limit, width, data = self._REDUCE_ABOVE, vertices.shape[1], batch.data
        if 0 < len(vertices) <= 256:   # a small batch: its Python floats column by column, no array calls
            columns = (data[k::width] for k in range(BASE_FLOATS, width))
            if all(max(col) <= limit and min(col) >= -limit for col in columns):
                return vertices   # (a NaN passes either way: it is never shifted)
        elif np.abs(vertices[:, BASE_FLOATS:]).max(initial=0.0) <= limit:
            return vertices
        axes = []
        for i in range(batch.units):
            tex = self.renderer.unit_texture(i)
            if tex is None or not self.ctx.texture_stacks[i].derived("identity", is_identity):
                continue
            enables = self.ctx.state.texture_enables.units[i]
            s = tex.sampler
            for k, (wrap, gen) in enumerate(((s.wrap_s, c.GL_TEXTURE_GEN_S), (s.wrap_t, c.GL_TEXTURE_GEN_T),
                                             (s.wrap_r, c.GL_TEXTURE_GEN_R))):
                if wrap in (c.GL_REPEAT, c.GL_MIRRORED_REPEAT) and not enables[gen]:
                    axes.append((BASE_FLOATS + 4 * i + k, 2.0 if wrap == c.GL_MIRRORED_REPEAT else 1.0))
        columns = [col for col, _ in axes]
        if not columns or np.abs(vertices[:, columns]).max(initial=0.0) <= self._REDUCE_ABOVE:
            return vertices
        exact = np.array(batch.data, dtype=np.float64).reshape(vertices.shape)
        for _mode, first, count, *_ in batch.ranges:
            rows = exact[first:first + count]
            for col, period in axes:
                q = rows[:, col - col % 4 + 3]   # the unit's q: GL divides by it, so shift by k * q
                with np.errstate(divide="ignore", invalid="ignore"):
                    k = np.floor(np.min(rows[:, col] / q) / period) * period
                if np.isfinite(k):
                    rows[:, col] -= k * q
        return exact.astype(np.float32)

    def clipped(self, vertices, groups, in_list=False):
        """quads_clipped of each range of ``groups`` ([(class, ranges)]), group by group.  Where
        several ranges ask, every vertex is tested once (one matrix product for the flush, not one
        per glBegin/glEnd), and a range of consecutive vertices reads its flag from running sums."""
        quad_ranges = [r for _, rs in groups for r in rs if r[0] in (c.GL_QUADS, c.GL_QUAD_STRIP)
                       and not (in_list and r[0] == c.GL_QUADS)]
        if not (len(quad_ranges) > 1 and 2 * sum(r[2] for r in quad_ranges) >= len(vertices)):
            return [[self.quads_clipped(vertices, r, in_list) for r in rs] for _, rs in groups]
        outside = self._outside(vertices[:, :4])
        sums = np.concatenate(([0], np.cumsum(outside))).tolist()
        out = []
        for _, rs in groups:
            flags = []
            for r in rs:
                mode = r[0]
                if len(r) == 3 and (mode == c.GL_QUAD_STRIP or mode == c.GL_QUADS and not in_list):
                    first, count = r[1], r[2]
                    used = count - count % 4 if mode == c.GL_QUADS else max((count - 2) // 2, 0) * 2 + 2
                    flags.append(np.True_ if sums[min(first + used, len(vertices))] > sums[first] else np.False_)
                else:
                    flags.append(self.quads_clipped(vertices, r, in_list, outside))
            out.append(flags)
        return out

    def clip_key(self):
        """What clipped() depends on besides the vertices: the matrices and the enabled user clip
        planes (bytes, for a cache of a display list's flags)."""
        planes = self._planes()
        key = self.renderer.applier.mvp64().tobytes()
        if planes:
            key += np.array(planes, np.float64).tobytes() + self.ctx.stacks[c.GL_MODELVIEW].top.tobytes()
        return key

    def quads_clipped(self, vertices, rng, in_list=False, outside=None):
        """Does Mesa split the quads of a GL_QUADS or GL_QUAD_STRIP range as its clipping pipeline
        does?  Always for GL_QUADS compiled into a display list (``in_list``): Mesa's lists store
        quads as the triangles (0,1,3)(1,2,3), which keep the last vertex provoking (measured against
        Mesa with non-planar smooth-shaded quads).  Otherwise it does for a whole draw -- one glBegin/glEnd, or consecutive ones of GL_QUADS,
        which it merges as glcompat does, cut where its vertex format grows (glapi.vertex._grow
        ends glcompat's ranges there too) -- when one of its vertices lies outside the view volume or
        outside an enabled user clip plane.  It then splits quads (0,1,3)(1,2,3), otherwise
        (0,1,2)(0,2,3) (quad strips likewise change their triangles' order), which shows in smooth
        shading and where quads are not convex; see assembly.  False for other ranges; a numpy bool
        for the range, or (in a list) one per quad.  ``outside``: _outside of every vertex, when the
        caller has it."""
        mode, first, count = rng[0], rng[1], rng[2]
        if mode not in (c.GL_QUADS, c.GL_QUAD_STRIP):
            return False
        quads = count // 4 if mode == c.GL_QUADS else max((count - 2) // 2, 0)
        if in_list and mode == c.GL_QUADS:
            return np.ones(quads, bool)
        used = quads * 4 if mode == c.GL_QUADS else quads * 2 + 2
        if len(rng) < 4 and outside is None and used <= _FEW and not self._planes():
            return np.True_ if self._few_outside(vertices[first:first + used, :4].tolist()) else np.False_
        if len(rng) < 4:          # consecutive vertices: a slice, no gather
            outside = self._outside(vertices[first:first + used, :4]) if outside is None else \
                outside[first:first + used]
        elif outside is not None or used >= len(vertices) // 2:   # most of the array: test every vertex once
            outside = (self._outside(vertices[:, :4]) if outside is None else outside)[np.asarray(rng[3])[:used]]
        else:
            outside = self._outside(vertices[np.asarray(rng[3])[:used], :4])
        return np.bool_(outside.any())   # one flag for all its quads

    def _planes(self):
        """The enabled user clip planes (eye space)."""
        caps = self.ctx.state.enable.caps
        return [self.ctx.state.transform.clip_planes[i] for i, cap in enumerate(CLIP_CAPS) if caps[cap]]

    def _few_outside(self, positions):
        """Is one of a few vertices' ``positions`` (lists of 4 floats, float32 values) outside the
        view volume?  _outside's test in float64, in Python: for a handful of vertices the array
        calls cost several times more.  (A NaN compares false: inside, as in _outside.)"""
        (a0, a1, a2, a3), (b0, b1, b2, b3), (c0, c1, c2, c3), (d0, d1, d2, d3) = self.renderer.applier.mvp64_rows()
        for x, y, z, w in positions:
            cw = d0 * x + d1 * y + d2 * z + d3 * w
            cx = a0 * x + a1 * y + a2 * z + a3 * w
            cy = b0 * x + b1 * y + b2 * z + b3 * w
            cz = c0 * x + c1 * y + c2 * z + c3 * w
            if abs(cx) > cw or abs(cy) > cw or abs(cz) > cw:
                return True
        return False

    def _outside(self, position):
        """Per vertex: outside the view volume or an enabled user clip plane (float64; the caller
        silences non-finite warnings)."""
        stacks = self.ctx.stacks
        position = position.astype(np.float64, copy=False)
        clip = position @ self.renderer.applier.mvp64().T
        outside = (np.abs(clip[:, :3]) > clip[:, 3:4]).any(axis=1)
        planes = self._planes()
        if planes:   # eye-space planes: a vertex with a negative distance is outside
            eye = position @ stacks[c.GL_MODELVIEW].top.T
            outside |= (eye @ np.array(planes, np.float64).T < 0.0).any(axis=1)
        return outside

    def stipple_counters(self, vertices, segments, restart):
        """Stippled lines as independent segments, each with its own two vertices carrying the
        counter at the segment's start and its window-space start and end for the fragment stage.

        As Mesa's draw module does it, the counter restarts where ``restart`` says (every segment of
        GL_LINES, the first of a strip or loop) and otherwise runs on by one per pixel visited.  Mesa
        stipples after clipping: a segment counts from where it enters the view, by the pixels of
        its visible part, and one wholly outside counts for nothing (its restart is lost too)."""
        win, visible = self._clipped_window_segments(vertices[segments.ravel(), :4].astype(np.float64))
        steps = np.ceil(np.abs(win[:, 1] - win[:, 0]).max(axis=1))
        counter = np.zeros(len(segments))
        run = self.stipple_carry
        for k in np.flatnonzero(visible):  # a running sum that restarts: short, and only for stippled lines
            if restart[k]:
                run = 0.0
            counter[k] = run
            run += steps[k]
        self.stipple_carry = run
        zeros = np.zeros(len(segments))
        per_segment = np.stack([counter, win[:, 0, 0], win[:, 0, 1], zeros, win[:, 1, 0], win[:, 1, 1], zeros, zeros],
                               axis=1)
        return vertices[segments.ravel()], np.repeat(per_segment, 2, axis=0).astype(np.float32)

    def _clip_distances(self, position):
        """(distance of each object-space vertex to each clip plane, which planes are user clip
        planes): the view volume's six in Mesa's order (right, left, top, bottom, near, far), then
        the enabled user planes; inside where >= 0."""
        stacks, state = self.ctx.stacks, self.ctx.state
        eye = position @ stacks[c.GL_MODELVIEW].top.T
        clip = eye @ stacks[c.GL_PROJECTION].top.T
        w = clip[:, 3:4]
        frustum = np.concatenate([w - clip[:, 0:1], w + clip[:, 0:1], w - clip[:, 1:2], w + clip[:, 1:2],
                                  w + clip[:, 2:3], w - clip[:, 2:3]], axis=1)
        planes = [state.transform.clip_planes[i] for i, cap in enumerate(CLIP_CAPS) if state.enable.caps[cap]]
        distances = np.concatenate([frustum, eye @ np.array(planes, np.float64).reshape(-1, 4).T], axis=1)
        return distances, np.arange(distances.shape[1]) >= 6

    def _clipped_window_segments(self, ends):
        """(window x, y of each segment's ends clipped to the view volume and the enabled clip
        planes (n, 2, 2), whether anything of it is left) for object-space segment ends (2n, 4)."""
        stacks, state = self.ctx.stacks, self.ctx.state
        eye = ends @ stacks[c.GL_MODELVIEW].top.T
        clip = eye @ stacks[c.GL_PROJECTION].top.T
        w = clip[:, 3:4]
        distances = [w + clip[:, :3], w - clip[:, :3]]   # inside where >= 0
        planes = [state.transform.clip_planes[i] for i, cap in enumerate(CLIP_CAPS) if state.enable.caps[cap]]
        if planes:
            distances.append(eye @ np.array(planes, np.float64).T)
        d = np.concatenate(distances, axis=1)
        d = d.reshape(-1, 2, d.shape[1])
        d0, d1 = d[:, 0], d[:, 1]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = d0 / (d0 - d1)
        enter = np.where((d0 < 0) & (d1 >= 0), t, 0.0).max(axis=1, initial=0.0)
        leave = np.where((d0 >= 0) & (d1 < 0), t, 1.0).min(axis=1, initial=1.0)
        visible = (enter <= leave) & ~((d0 < 0) & (d1 < 0)).any(axis=1)
        clip = clip.reshape(-1, 2, 4)
        delta = clip[:, 1] - clip[:, 0]
        clipped = np.stack([clip[:, 0] + enter[:, None] * delta, clip[:, 0] + leave[:, None] * delta], axis=1)
        return self._clip_to_window(clipped.reshape(-1, 4))[:, :2].reshape(-1, 2, 2), visible

    def _window(self, pos):
        """Window x, y and depth of object-space positions."""
        return self._clip_to_window(pos @ (self.ctx.stacks[c.GL_PROJECTION].top @ self.ctx.stacks[c.GL_MODELVIEW].top).T)

    def _clip_to_window(self, clip):
        """Window x, y and depth of clip-space positions."""
        with np.errstate(divide="ignore", invalid="ignore"):
            ndc = clip[:, :3] / clip[:, 3:4]
        x, y, w, h = self.ctx.state.viewport.viewport
        near, far = self.ctx.state.viewport.depth_range
        return np.stack([(ndc[:, 0] + 1) * 0.5 * w + x, (ndc[:, 1] + 1) * 0.5 * h + y,
                         near + (ndc[:, 2] + 1) * 0.5 * (far - near)], axis=1)
