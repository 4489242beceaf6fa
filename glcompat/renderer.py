"""Turns batches of immediate-mode vertices into draw calls on the core profile.

A batch is every glBegin/glEnd range drawn since the last state change: any call that changes state
flushes first, so one batch is one state, and consecutive ranges of one primitive class become one
indexed draw call.  The raw fixed-function state (viewport, depth, culling, masks, ...) is applied
with the GL calls themselves, diffed against what was last applied.
"""
import array
import math

import numpy as np

from . import constants as c
from .assembly import LINE_CLASS, POINT_CLASS, TRIANGLE_CLASS, line_restarts, range_indices, run_indices, runs
from .glapi.vertex import BASE_FLOATS
from .shadergen import ProgramCache, key_for, needs_eye, needs_normal
from .state import CLIP_CAPS, TEXTURE_TARGET_CAPS
from .texunits import unit_texture
from .unfilled import unfilled

_MODES = {TRIANGLE_CLASS: 0x0004, LINE_CLASS: 0x0001, POINT_CLASS: 0x0000}
_ATTRS = ("a_position", "a_color", "a_normal", "a_fogcoord")
_PROGRAM_POINT_SIZE = 0x8642


class Batch:
    __slots__ = ("data", "ranges", "units", "fmt", "barrier")

    def __init__(self):
        self.data = []     # flat floats, BASE_FLOATS + 4 * units per vertex
        self.ranges = []   # [mode, first vertex, vertex count] per glBegin/glEnd
        self.units = 1     # texture coordinate sets per vertex
        # Mesa's vertex format since its last flush: the size of each attribute (see
        # glapi.vertex.FORMAT_ATTRIBUTES); where one grows, Mesa ends its draw, and ``barrier`` (an
        # offset into data) keeps glcompat from merging ranges across that point.
        self.fmt = [0] * 6
        self.barrier = 0

    def clear(self):
        self.data.clear()
        self.ranges.clear()
        self.fmt[:] = [0] * 6
        self.barrier = 0


class Geometry:
    """Vertices and ranges kept in GPU buffers, drawn again and again (a display list's geometry)."""

    def __init__(self, vertices, ranges):
        self.vertices = vertices
        self.ranges = ranges
        self._vbo = None
        self._ibos = {}
        self.pieces = {}   # quad layout (flat, clipped) -> what Renderer._pieces made of the ranges

    def buffers(self, mgl, vertices, indices, layout):
        """The vertex buffer, and the index buffer for filled polygons in ``layout`` (how quads are
        split: it depends on flat shading and on clipping)."""
        if self._vbo is None:
            self._vbo = mgl.buffer(np.ascontiguousarray(vertices).tobytes())
        ibo = self._ibos.get(layout)
        if ibo is None:
            ibo = self._ibos[layout] = mgl.buffer(np.ascontiguousarray(indices).tobytes())
        return self._vbo, ibo

    def release(self, renderer):
        buffers = [b for b in [self._vbo, *self._ibos.values()] if b is not None]
        renderer.forget(*buffers)
        for b in buffers:
            b.release()
        self._vbo, self._ibos = None, {}


class Renderer:
    def __init__(self, ctx):
        self.ctx = ctx
        self.batch = Batch()
        self.stats = {"programs_compiled": 0, "cache_hits": 0, "draw_calls": 0, "flushes": 0, "vertices": 0}
        self.programs = ProgramCache(ctx.mgl, self.stats)
        self._vbo = self._ibo = self._sbo = self._svbo = self._sibo = self._dbo = self._sdbo = None
        self._vaos = {}
        self._applied = {}
        self._mvp_serials = None
        self._stipple_carry = 0.0
        self.keys = {}   # what key_for and texture_units gave since the last key-relevant change
        self._mvp = None

    def begin_batch(self, units):
        """The batch to add a primitive with ``units`` texture coordinate sets to."""
        if self.batch.units != units:
            self.flush()
            self.batch.units = units
        return self.batch

    def texture_units(self):
        """Texture coordinate sets the vertices of a new primitive carry: up to the last unit with a
        texture target enabled (the state cannot change inside glBegin/glEnd)."""
        units = self.keys.get("units")
        if units is None:
            units = self.keys["units"] = self._texture_units()
        return units

    def key(self, cls, facing):
        k = (cls, facing)
        key = self.keys.get(k)
        if key is None:
            key = self.keys[k] = key_for(self.ctx, cls, facing)
        return key

    def unit_texture(self, i):
        k = ("tex", i)
        if k not in self.keys:
            self.keys[k] = unit_texture(self.ctx, i)
        return self.keys[k]

    def _texture_units(self):
        enables = self.ctx.state.texture_enables.units
        for i in range(len(enables) - 1, 0, -1):
            if any(enables[i][t] for t in TEXTURE_TARGET_CAPS):
                return i + 1
        return 1

    def core_wraps(self, tex):
        """The wrap modes GL gets: GL_CLAMP is GL_CLAMP_TO_BORDER plus a coordinate clamp in the shader."""
        s = tex.sampler
        return tuple(c.GL_CLAMP_TO_BORDER if w == c.GL_CLAMP else w for w in (s.wrap_s, s.wrap_t, s.wrap_r))

    def rebind(self):
        """After a context switch or framebuffer change: bind ours, forget what was applied."""
        self.ctx.bind_framebuffer()
        self._applied.clear()
        self.keys.clear()
        self.ctx.raw.glEnable(_PROGRAM_POINT_SIZE)
        # moderngl turns seamless cube-map filtering on; GL 1.x filters each face on its own
        self.ctx.raw.glDisable(c.GL_TEXTURE_CUBE_MAP_SEAMLESS)

    # --- drawing -------------------------------------------------------------------------------

    def flush(self):
        batch = self.batch
        if not batch.ranges:
            if batch.data and not self.ctx.in_begin:
                batch.data.clear()
            return
        if self.ctx.in_begin:  # never split a primitive: glEnd will flush on the next state change
            return
        self.ctx.activate()
        try:
            vertices = _as_vertices(batch.data, BASE_FLOATS + 4 * batch.units)
            vertices = self._reduce_texcoords(batch, vertices)
            self._draw(vertices, runs(batch.ranges))
        finally:
            batch.clear()

    def draw(self, vertices, ranges, geometry=None):
        """Draw ``vertices`` (float32, one row per vertex in the batch layout) as ``ranges`` now:
        vertex arrays and display lists come here.  ``geometry`` keeps the buffers on the GPU."""
        self.flush()
        self.ctx.activate()
        self._draw(vertices, runs(ranges), geometry)

    def _draw(self, vertices, groups, geometry=None):
        state = self.ctx.state
        self.stats["flushes"] += 1
        self.stats["vertices"] += len(vertices)
        p = state.polygon
        filled = (p.mode_front, p.mode_back) == (c.GL_FILL, c.GL_FILL)
        flat = state.lighting.shade_model == c.GL_FLAT
        with np.errstate(invalid="ignore", over="ignore"):   # non-finite vertices: Mesa drops them
            clipped = [[self._quads_clipped(vertices, r) for r in rs] for _, rs in groups]
        layout = (flat, b"".join(np.asarray(flags).tobytes() for group in clipped for flags in group))
        cached = geometry.pieces.get(layout) if geometry is not None and filled else None
        depth_shift = None
        if cached is None:
            drawn, pieces, depth_shift = self._pieces(vertices, groups, clipped)
            if not pieces:
                return
            all_idx = np.concatenate([p[1] for p in pieces]) if len(pieces) > 1 else pieces[0][1]
            if geometry is not None and filled:   # filled: the pieces depend on shading and clipping alone
                geometry.pieces[layout] = (drawn, pieces, all_idx)
        else:
            drawn, pieces, all_idx = cached
        if geometry is not None and filled:
            vbo, ibo = geometry.buffers(self.ctx.mgl, vertices, all_idx, layout)
        else:
            vbo = self._vbo = self._upload(self._vbo, drawn)
            ibo = self._ibo = self._upload(self._ibo, all_idx)
        units = drawn.shape[1] // 4 - 3
        offsets = np.cumsum([0] + [len(p[1]) for p in pieces])
        self._stipple_carry = 0.0  # the stipple counter runs on across the pieces of one flush
        dbo = self._dbo = self._upload(self._dbo, depth_shift) if depth_shift is not None else None
        for (cls, idx, restart, cpu_culled, facing, shifted), offset in zip(pieces, offsets):
            key = self.key(cls, facing)
            piece_vbo, piece_ibo, sbo, piece_dbo = vbo, ibo, None, dbo if shifted else None
            if key.line_stipple:  # its own vertices and indices
                segment_vertices, counters = self._stipple_counters(drawn, idx.reshape(-1, 2), restart)
                piece_vbo = self._svbo = self._upload(self._svbo, segment_vertices)
                sbo = self._sbo = self._upload(self._sbo, counters)
                piece_ibo = self._sibo = self._upload(self._sibo, np.arange(len(idx), dtype=np.uint32))
                if shifted:
                    piece_dbo = self._sdbo = self._upload(self._sdbo, depth_shift[idx])
                offset = 0
            program = self.programs.get(key)
            self._set_uniforms(program, cls, key)
            # Raster state changes drop the keys; within a flush, culling and polygon offset differ
            # between filled triangles and lines or points, so a change of class applies again.
            if self.keys.get("raster") != (cls, cpu_culled):
                self._apply_raster(cls, cpu_culled)
                self.keys["raster"] = (cls, cpu_culled)
            if self.keys.get("bound") != key.units:   # glBindTexture drops it
                self._bind_textures(key)
                self.keys["bound"] = key.units
            self._vao(program, piece_vbo, piece_ibo, sbo, piece_dbo, units).render(
                _MODES[cls], vertices=len(idx), first=int(offset))
            self.stats["draw_calls"] += 1

    def _pieces(self, vertices, groups, clipped):
        """(vertices, [(class, indices, stipple restart flags of line segments, culled on the CPU,
        facing, depth-shifted)], NDC depth shift of each vertex or None) in draw order; ``clipped``
        holds _quads_clipped of each range, group by group.  Unfilled polygons are culled on the CPU,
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
                split = state.enable.caps[c.GL_LIGHTING] and state.lighting.two_side
                position = vertices[:, :4].astype(np.float64)
                parts = unfilled(ranges, self._window(position), state, split, self._clip_distances(position))
                for mode, facing, idx, provoking, restart, shift, blend in parts:
                    sub = {c.GL_FILL: TRIANGLE_CLASS, c.GL_LINE: LINE_CLASS, c.GL_POINT: POINT_CLASS}[mode]
                    if (flat or shift is not None or blend is not None) and sub != TRIANGLE_CLASS:
                        copies = vertices[idx].copy() if blend is None else \
                            (vertices[blend[0]] * blend[1][:, :, None]).sum(axis=1).astype(np.float32)
                        if flat:
                            copies[:, 4:8] = vertices[provoking, 4:8]
                        extra.append(copies)
                        shifts.append((base, shift))
                        idx = np.arange(base, base + len(idx), dtype=np.uint32)
                        base += len(idx)
                    pieces.append((sub, idx, restart, True, facing, shift is not None))
            else:
                # Mesa decides how to split quads per draw, that is per glBegin/glEnd range
                idx = np.concatenate([range_indices(r, flat, f) for r, f in zip(ranges, group_clipped)]) \
                    if cls == TRIANGLE_CLASS else run_indices(ranges, flat)
                restart = line_restarts(ranges) if cls == LINE_CLASS else None
                pieces.append((cls, idx, restart, False, None, False))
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

    def _reduce_texcoords(self, batch, vertices):
        """Large coordinates on repeating axes lose their fraction in float32.  Where a unit repeats
        an axis, takes the coordinate as given (no texgen) and has an identity texture matrix, each
        glBegin/glEnd range is shifted by a whole number of periods (an even one for mirrored
        repeat) computed in float64 from the Python floats, so that only the fraction reaches GL."""
        if np.abs(vertices[:, BASE_FLOATS:]).max(initial=0.0) <= self._REDUCE_ABOVE:
            return vertices
        axes = []
        for i in range(batch.units):
            tex = self.unit_texture(i)
            if tex is None or not np.array_equal(self.ctx.texture_stacks[i].top, np.eye(4)):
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

    def _upload(self, buf, array):
        data = np.ascontiguousarray(array)
        if buf is None or buf.size < data.nbytes:
            if buf is not None:
                buf.release()
                self._vaos.clear()
            buf = self.ctx.mgl.buffer(reserve=max(1 << 16, 1 << (data.nbytes - 1).bit_length()), dynamic=True)
        buf.write(data)  # no orphaning: on llvmpipe a new store costs more than waiting for the old
        return buf

    def _vao(self, program, vbo, ibo, sbo, dbo, units):
        key = (id(program), id(vbo), id(ibo), id(sbo), id(dbo), units)
        vao = self._vaos.get(key)
        if vao is None:
            content = [(vbo, "4f 4f 3f 1f" + " 4f" * units, *_ATTRS, *(f"a_texcoord{i}" for i in range(units)))]
            if sbo is not None:
                content.append((sbo, "4f 4f", "a_stipple", "a_stipple_end"))
            if dbo is not None:   # unbound, a_depth_offset reads GL's default 0
                content.append((dbo, "1f", "a_depth_offset"))
            vao = self.ctx.mgl.vertex_array(program, content, index_buffer=ibo, index_element_size=4,
                                            skip_errors=True)
            self._vaos[key] = vao
        return vao

    def forget(self, *buffers):
        """Drop the vertex arrays that use ``buffers`` (before those are released)."""
        ids = {id(b) for b in buffers}
        for key in [k for k in self._vaos if ids & set(k[1:5])]:
            self._vaos.pop(key).release()

    def _mvp_matrix(self):
        stacks = self.ctx.stacks
        serials = (stacks[c.GL_PROJECTION].serial, stacks[c.GL_MODELVIEW].serial,
                   id(stacks[c.GL_PROJECTION].top), id(stacks[c.GL_MODELVIEW].top))
        if serials != self._mvp_serials:
            mvp = stacks[c.GL_PROJECTION].top @ stacks[c.GL_MODELVIEW].top
            self._mvp = mvp.T.astype(np.float32).tobytes()  # column-major for GLSL
            self._mvp_serials = serials
        return self._mvp

    def _set_uniforms(self, program, cls, key):
        """The matrix uniforms every draw (matrix calls keep the keys); the rest once a program
        until the next change that drops the cached keys."""
        state = self.ctx.state
        program["u_mvp"].write(self._mvp_matrix())
        if needs_eye(key):
            _write(program, "u_modelview", self.ctx.stacks[c.GL_MODELVIEW].top.T)
        if needs_normal(key):
            self._set_normal_matrix(program)
        for i, unit in enumerate(key.units):
            if unit is not None:
                _write(program, f"u_texmat{i}", self.ctx.texture_stacks[i].top.T)
        done = ("uniforms", id(program))
        if done in self.keys:
            return
        self.keys[done] = True
        if cls == POINT_CLASS:
            program["u_point_size"].value = rasterized_point_size(state.point.size)
            _write(program, "u_viewport_size", state.viewport.viewport[2:])
            _write(program, "u_viewport_margin", point_viewport_margin(state.viewport.viewport))
        if key.line_stipple:
            program["u_stipple_factor"].value = state.line.stipple_factor
            program["u_stipple_pattern"].value = state.line.stipple_pattern
            _write(program, "u_line_width", rasterized_width(state.line.width))
        if key.lighting:
            self._set_lighting(program, key)
        for i, unit in enumerate(key.units):
            if unit is not None:
                self._set_unit(program, i)
        if key.fog_mode:
            fog = state.fog
            scale = 1.0 / (fog.end - fog.start) if fog.end != fog.start else -1.0  # as Mesa: f = z - end
            _write(program, "u_fog_color", fog.color)
            _write(program, "u_fog_params", (fog.density, fog.end, scale))
        if key.alpha_func:
            _write(program, "u_alpha_ref", np.floor(state.blend.alpha_ref * 255.0 + 0.5))
        if key.clip_planes:
            _write(program, "u_clip_plane", state.transform.clip_planes)

    def _set_normal_matrix(self, program):
        mv3 = self.ctx.stacks[c.GL_MODELVIEW].top[:3, :3]
        try:
            inv = np.linalg.inv(mv3)
        except np.linalg.LinAlgError:
            inv = np.linalg.pinv(mv3)  # GL leaves a singular modelview's normals undefined
        _write(program, "u_normal_matrix", inv)  # column-major bytes of inv.T
        norm = float(np.linalg.norm(inv[2]))
        _write(program, "u_rescale", 1.0 / norm if norm else 1.0)

    def _set_unit(self, program, i):
        unit = self.ctx.state.texture.units[i]
        _write(program, f"u_object_plane{i}", unit.object_plane)
        _write(program, f"u_eye_plane{i}", unit.eye_plane)
        _write(program, f"u_env_color{i}", unit.env.color)
        sampler = program.get(f"u_sampler{i}", None)
        if sampler is not None:
            sampler.value = i

    def _bind_textures(self, key):
        raw, store = self.ctx.raw, self.ctx.textures
        for i, unit in enumerate(key.units):
            if unit is None:
                continue
            tex = self.unit_texture(i)
            raw.glActiveTexture(c.GL_TEXTURE0 + i)
            raw.glBindTexture(tex.target, store.gl_texture(tex))
            store.apply_sampler(tex, self.core_wraps(tex))
        raw.glActiveTexture(c.GL_TEXTURE0)

    def _set_lighting(self, program, key):
        lm, caps = self.ctx.state.lighting, self.ctx.state.enable.caps
        _write(program, "u_model_ambient", lm.model_ambient)
        lights = [lm.lights[i] for i in range(len(lm.lights)) if caps[c.GL_LIGHT0 + i]]
        if lights:
            positions, spots, params = [], [], []
            for lt in lights:
                p = np.array(lt.position)
                positions.append(tuple(p[:3] / p[3]) + (1.0,) if p[3] != 0.0 else tuple(p[:3]) + (0.0,))
                d = np.array(lt.spot_direction)
                n = np.linalg.norm(d)
                spots.append(tuple(d / n if n else d) + (np.cos(np.radians(lt.spot_cutoff)),))
                params.append(tuple(lt.attenuation) + (lt.spot_exponent,))
            for name, values in (("u_light_ambient", [lt.ambient for lt in lights]),
                                 ("u_light_diffuse", [lt.diffuse for lt in lights]),
                                 ("u_light_specular", [lt.specular for lt in lights]),
                                 ("u_light_position", positions), ("u_light_spot", spots),
                                 ("u_light_params", params)):
                _write(program, name, values)
        for prefix, mat in (("u_front", lm.front), ("u_back", lm.back)):
            for f in ("ambient", "diffuse", "specular", "emission"):
                _write(program, f"{prefix}.{f}", getattr(mat, f))
            # Mesa's LIT clamps the exponent to [-128, 128] by min and max, which drop a NaN: 128
            _write(program, f"{prefix}.shininess", mat.shininess if mat.shininess == mat.shininess else 128.0)

    def _quads_clipped(self, vertices, rng):
        """Does Mesa draw the quads of a GL_QUADS or GL_QUAD_STRIP range through its clipping
        pipeline?  It does for a whole draw -- one glBegin/glEnd, or consecutive ones of GL_QUADS,
        which it merges as glcompat does, cut where its vertex format grows (glapi.vertex._grow
        ends glcompat's ranges there too) -- when one of its vertices lies outside the view volume or
        outside an enabled user clip plane.  It then splits quads (0,1,3)(1,2,3), otherwise
        (0,1,2)(0,2,3) (quad strips likewise change their triangles' order), which shows in smooth
        shading and where quads are not convex; see assembly.  False for other ranges."""
        mode, first, count = rng[0], rng[1], rng[2]
        if mode not in (c.GL_QUADS, c.GL_QUAD_STRIP):
            return False
        quads = count // 4 if mode == c.GL_QUADS else max((count - 2) // 2, 0)
        used = quads * 4 if mode == c.GL_QUADS else quads * 2 + 2
        rows = (np.arange(first, first + count) if len(rng) < 4 else rng[3])[:used]
        stacks = self.ctx.stacks
        position = vertices[rows, :4].astype(np.float64)   # the caller silences non-finite warnings
        clip = position @ (stacks[c.GL_PROJECTION].top @ stacks[c.GL_MODELVIEW].top).T
        outside = (np.abs(clip[:, :3]) > clip[:, 3:4]).any(axis=1)
        planes = [self.ctx.state.transform.clip_planes[i] for i, cap in enumerate(CLIP_CAPS)
                  if self.ctx.state.enable.caps[cap]]
        if planes:   # eye-space planes: a vertex with a negative distance is outside
            eye = position @ stacks[c.GL_MODELVIEW].top.T
            outside |= (eye @ np.array(planes, np.float64).T < 0.0).any(axis=1)
        return np.full(quads, bool(outside.any()))

    def _stipple_counters(self, vertices, segments, restart):
        """Stippled lines as independent segments, each with its own two vertices carrying the
        counter at the segment's start and its window-space start and end for the fragment stage.

        As Mesa's draw module does it, the counter restarts where ``restart`` says (every segment of
        GL_LINES, the first of a strip or loop) and otherwise runs on by one per pixel visited.  Mesa
        stipples after clipping: a segment counts from where it enters the view, by the pixels of
        its visible part, and one wholly outside counts for nothing (its restart is lost too)."""
        win, visible = self._clipped_window_segments(vertices[segments.ravel(), :4].astype(np.float64))
        steps = np.ceil(np.abs(win[:, 1] - win[:, 0]).max(axis=1))
        counter = np.zeros(len(segments))
        run = self._stipple_carry
        for k in np.flatnonzero(visible):  # a running sum that restarts: short, and only for stippled lines
            if restart[k]:
                run = 0.0
            counter[k] = run
            run += steps[k]
        self._stipple_carry = run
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

    # --- raw fixed-function state --------------------------------------------------------------

    def _set(self, name, value, apply):
        if self._applied.get(name) != value:
            apply(value)
            self._applied[name] = value

    def _enable(self, cap, on):
        raw = self.ctx.raw
        self._set(cap, on, lambda v: (raw.glEnable if v else raw.glDisable)(cap))

    def apply_clear_state(self):
        """What glClear obeys: scissor box and masks."""
        s, raw = self.ctx.state, self.ctx.raw
        self._enable(c.GL_SCISSOR_TEST, s.enable.caps[c.GL_SCISSOR_TEST])
        self._set("scissor", s.scissor.box, lambda v: raw.glScissor(*v))
        self._set("color_mask", s.color.mask, lambda v: raw.glColorMask(*map(int, v)))
        self._set("depth_mask", s.depth.mask, lambda v: raw.glDepthMask(int(v)))
        self._set("stencil_mask", s.stencil.writemask, lambda v: raw.glStencilMask(v))

    def _apply_raster(self, cls, cpu_culled=False):
        s, raw, caps = self.ctx.state, self.ctx.raw, self.ctx.state.enable.caps
        self.apply_clear_state()
        b, st = s.blend, s.stencil
        self._enable(c.GL_BLEND, caps[c.GL_BLEND])
        if caps[c.GL_BLEND]:
            self._set("blend_func", (b.src_rgb, b.dst_rgb, b.src_alpha, b.dst_alpha),
                      lambda v: raw.glBlendFuncSeparate(*v))
            self._set("blend_eq", (b.eq_rgb, b.eq_alpha), lambda v: raw.glBlendEquationSeparate(*v))
            self._set("blend_color", b.color, lambda v: raw.glBlendColor(*v))
        self._enable(c.GL_COLOR_LOGIC_OP, caps[c.GL_COLOR_LOGIC_OP])
        if caps[c.GL_COLOR_LOGIC_OP]:
            self._set("logic_op", b.logic_op, raw.glLogicOp)
        self._enable(c.GL_STENCIL_TEST, caps[c.GL_STENCIL_TEST])
        if caps[c.GL_STENCIL_TEST]:
            self._set("stencil_func", (st.func, st.ref, st.value_mask), lambda v: raw.glStencilFunc(*v))
            self._set("stencil_op", (st.fail, st.zfail, st.zpass), lambda v: raw.glStencilOp(*v))
        for cap in CLIP_CAPS:  # GL_CLIP_DISTANCEi has GL_CLIP_PLANEi's value
            self._enable(cap, caps[cap])
        x, y, w, h = s.viewport.viewport
        if cls == POINT_CLASS:   # points are clipped in the vertex stage (see ffp.vert)
            m = point_viewport_margin(s.viewport.viewport)
            x, y, w, h = x - m, y - m, w + 2 * m, h + 2 * m
        self._set("viewport", (x, y, w, h), lambda v: raw.glViewport(*v))
        self._set("depth_range", s.viewport.depth_range, lambda v: raw.glDepthRange(*v))
        self._enable(c.GL_DEPTH_TEST, caps[c.GL_DEPTH_TEST])
        self._set("depth_func", s.depth.func, raw.glDepthFunc)
        p = s.polygon
        fill = cls == TRIANGLE_CLASS
        self._enable(c.GL_CULL_FACE, caps[c.GL_CULL_FACE] and fill and not cpu_culled)
        self._set("cull_face", p.cull_face, raw.glCullFace)
        self._set("front_face", p.front_face, raw.glFrontFace)
        # Unfilled polygons arrive here as lines and points (see unfilled.py), so the core profile
        # always fills; their GL_POLYGON_OFFSET_LINE / _POINT shift travels with their vertices.
        self._enable(c.GL_POLYGON_OFFSET_FILL, fill and caps[c.GL_POLYGON_OFFSET_FILL])
        self._set("polygon_offset", (p.offset_factor, p.offset_units), lambda v: raw.glPolygonOffset(*v))
        if cls == LINE_CLASS:
            self._set("line_width", rasterized_width(s.line.width), raw.glLineWidth)

    def release(self):
        for vao in self._vaos.values():
            vao.release()
        self._vaos.clear()
        for buf in (self._vbo, self._ibo, self._sbo, self._svbo, self._sibo, self._dbo, self._sdbo):
            if buf is not None:
                buf.release()
        self.programs.release()


def _write(program, name, value):
    """Set a uniform the program uses (the compiler drops unused ones) from floats, in GLSL layout."""
    uniform = program.get(name, None)
    if uniform is not None:  # arrays may have lost unused trailing elements
        data = np.asarray(value, dtype=np.float32).ravel()
        uniform.write(data[: uniform.array_length * uniform.dimension].tobytes())


def rasterized_point_size(size):
    """Aliased points: GL rounds the size to an integer; Mesa rounds halves down (2.5 draws 2), and
    draws a NaN size as 1."""
    return float(max(1, math.ceil(size - 0.5))) if size == size else 1.0


def point_viewport_margin(viewport):
    """How much wider GL's viewport is on each side for points: half the largest point, as far as
    GL's 16384-pixel viewport limit allows."""
    return max(0, min(128, (16384 - max(viewport[2], viewport[3])) // 2))


def rasterized_width(size):
    """Aliased points and lines: the size rounded to the nearest integer, at least 1 (GL 1.5, 3.3/3.4);
    a NaN width is 1, as in Mesa."""
    return float(max(1, int(size + 0.5))) if size == size else 1.0


def _as_vertices(data, width):
    try:  # array.array: as fast as np.fromiter, and no strings or None slip through as numbers
        return np.frombuffer(array.array("f", data), np.float32).reshape(-1, width)
    except (TypeError, ValueError):
        bad = next((v for v in data if not isinstance(v, (int, float, np.number))), None)
        raise TypeError(f"glVertex/glColor/glNormal/glTexCoord need numbers, got {bad!r} "
                        f"({type(bad).__name__}); the primitives since the last flush were dropped") from None
