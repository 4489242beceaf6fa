"""Turns batches of immediate-mode vertices into draw calls on the core profile.

A batch is every glBegin/glEnd range drawn since the last state change: a call that changes state
flushes first, so one batch is one state, and consecutive ranges of one primitive class become one
indexed draw call.  The renderer orchestrates three helpers: the Mesa-compatibility passes decide
how the ranges become pieces (mesacompat), the state applier gives GL the uniforms, textures and raw
state a piece needs (applier), and the batch types hold the vertices (batch).  ``keys`` caches what
was derived from the state until a change of the group it depends on (see ``dirty``).
"""
import dataclasses

import numpy as np

from . import constants as c
from .applier import HOOK_TEXTURE_UNIT, StateApplier
from .assembly import LINE_CLASS, POINT_CLASS, TRIANGLE_CLASS, runs
from .batch import Batch, as_vertices
from .glapi.vertex import BASE_FLOATS
from .mesacompat import MesaPasses
from .shadergen import ProgramCache, key_for, needs_eye, needs_normal
from .state import TEXTURE_TARGET_CAPS
from .texunits import unit_texture

_MODES = {TRIANGLE_CLASS: 0x0004, LINE_CLASS: 0x0001, POINT_CLASS: 0x0000}
_ATTRS = ("a_position", "a_color", "a_normal", "a_fogcoord")
_PROGRAM_POINT_SIZE = 0x8642


_IDENTITY = np.eye(4)
_IDENTITY.flags.writeable = False


def _lod_free(tex):
    """Is every texel this texture gives a fragment independent of the level of detail?"""
    s = tex.sampler
    return s.min_filter == s.mag_filter and s.min_filter in (c.GL_NEAREST, c.GL_LINEAR) and s.max_anisotropy <= 1.0


def _wraps(tex):
    s = tex.sampler
    return s.wrap_s, s.wrap_t, s.wrap_r


class Renderer:
    def __init__(self, ctx):
        self.ctx = ctx
        self.batch = Batch()
        self.stats = {"programs_compiled": 0, "cache_hits": 0, "draw_calls": 0, "flushes": 0, "vertices": 0,
                      "keys_computed": 0}
        self.programs = ProgramCache(ctx.mgl, self.stats, ctx.flip_y)
        self._vbo = self._ibo = self._sbo = self._svbo = self._sibo = self._dbo = self._sdbo = None
        self._ibo_content = None   # the read-only index array _ibo holds, if it holds one
        # While glEndList runs a GL_COMPILE_AND_EXECUTE list: Mesa executed its calls as they came, so
        # its quads split as immediate mode's do (see MesaPasses.quads_clipped), not as a list's.
        self.executing_compiled = False
        self._vaos = {}
        self._attribute_buffers, self._attribute_ibo = [], None   # draw_attributes' buffers, one per column
        self._program_vaos = {}   # those of GLSL programs' variants (see forget_programs)
        self.applier = StateApplier(self)
        self.passes = MesaPasses(self)
        self.keys = {}   # what key_for and texture_units gave since the last key-relevant change
        # While a flush draws primitives that sample several 2-D textures (carry_texture): (texture
        # objects other than unit 0's, the per-vertex selector buffer); None otherwise.
        self._selection = None
        self._selbo = None
        # While a flush draws runs of vertices given under several modelviews, or with colours of
        # their own and constant ones: (Batch.draw_runs, the vertices as given); None otherwise.
        self._matrix_runs = None
        limit = int(ctx.mgl.info.get("GL_MAX_TEXTURE_IMAGE_UNITS", 0) or 0)
        first = max(limit - self.MAX_SELECTED, HOOK_TEXTURE_UNIT + 8)
        self._select_units = tuple(range(first, limit))[:self.MAX_SELECTED]   # GL units of the selected textures
        # Such a flush's runs drawn in one call (ShaderKey.matrix_runs): each vertex's run (a
        # float buffer), the runs' u_mvp (a float texture, 4 texels a row), on a unit of its own
        # below the selected textures' -- where the vertex stage can sample it.
        vertex_units = int(ctx.mgl.info.get("GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS", 0) or 0)
        self._runs_unit = first - 1 if HOOK_TEXTURE_UNIT + 8 <= first - 1 < min(limit, vertex_units) else None
        self._runbo = self._runs_texture = None
        self._max_runs = int(ctx.mgl.info.get("GL_MAX_TEXTURE_SIZE", 0) or 0)   # the texture's rows
        self._gpu_buffers = {}   # buffer object name -> (its version, the GPU copy): see gpu_buffer
        self._merge_runs = False   # while drawing a flush whose runs may be drawn in one call
        self._runs_written = False   # ... and once its first such draw wrote them (_run_buffers)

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
            program = self.ctx.program
            units = self.keys["units"] = program.columns if program is not None else self._texture_units()
        return units

    def key(self, cls, facing, constant_color):
        select = len(self._selection[0]) if self._selection else 0
        merge = self._merge_runs
        k = (cls, facing, constant_color, select, merge)
        key = self.keys.get(k)
        if key is None:
            key = key_for(self.ctx, cls, facing, constant_color)
            if select:   # unit 0 samples one of 1 + select textures, per vertex
                key = dataclasses.replace(key, units=(dataclasses.replace(key.units[0], select=select),) + key.units[1:])
            if merge and key.program is None and not key.hooks and not key.line_stipple \
                    and not needs_eye(key) and not needs_normal(key):   # u_mvp the only uniform of the modelview
                key = dataclasses.replace(key, matrix_runs=True)
            self.keys[k] = key
            self.stats["keys_computed"] += 1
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
        self.applier.forget()
        self.keys.clear()
        self.ctx.raw.glEnable(_PROGRAM_POINT_SIZE)
        # moderngl turns primitive restart on (index 0xFFFFFFFF); GL 1.x has none, glcompat draws
        # independent primitives, and llvmpipe's indexed draws run about a quarter longer with it
        self.ctx.raw.glDisable(c.GL_PRIMITIVE_RESTART)
        if self.ctx.flip_y:   # its rows are stored top first: window y = H - GL's (see Context.flip_rows)
            self.ctx.orient()
        # moderngl turns seamless cube-map filtering on; GL 1.x filters each face on its own
        self.ctx.raw.glDisable(c.GL_TEXTURE_CUBE_MAP_SEAMLESS)

    def dirty(self, group):
        """Drop what was cached for ``group`` (see glapi.common: SHADER, UNIFORMS, RASTER, NOTHING),
        or for each group of a tuple of them."""
        if group is None:
            return
        if isinstance(group, tuple):
            for g in group:
                self.dirty(g)
            return
        if group == "shader":
            self.keys.clear()
            return
        # each other group caches one entry under its own name: "raster" (the state applied) and
        # "uniforms" (the programs whose uniforms were given, see StateApplier.set_uniforms)
        self.keys.pop(group, None)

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
            vertices = as_vertices(batch.data, BASE_FLOATS + 4 * batch.units)
            vertices = self.passes.reduce_texcoords(batch, vertices)
            stack = self.ctx.stacks[c.GL_MODELVIEW]
            current = stack.top
            # carried modelview changes: the vertices' own modelview where they share one, else run
            # by run under each one's (_draw), the CPU passes seeing eye positions under an identity
            drawn_under = current
            if batch.colors:   # carried changes (of any kind) closed stretches
                draw_runs = batch.draw_runs(len(vertices), current)
                drawn_under = draw_runs[0][1]
                if len(draw_runs) > 1 or draw_runs[0][3] is not None:   # (one run of an earlier raster state)
                    self._matrix_runs = (draw_runs, vertices)
                    if any(m is not drawn_under and not np.array_equal(m, drawn_under) for _, m, *_ in draw_runs):
                        # runs of several matrices: drawn in one call where they can (a texture row each)
                        self._merge_runs = self._runs_unit is not None and len(draw_runs) <= self._max_runs
                        vertices = batch.eye_positions(vertices, draw_runs)
                        drawn_under = _IDENTITY
            choice = batch.texture_choice(len(vertices), self._unit0_name()) if batch.textures else None
            if choice is not None:
                names, which = choice
                self._selbo = self._upload(self._selbo, which)
                self._selection = ([self.ctx.textures.objects[n] for n in names], self._selbo)
            if drawn_under is not current:
                stack.stand_in(drawn_under)
            try:
                self._draw(vertices, runs(batch.ranges), constant_color=batch.constant_color())
            finally:
                if drawn_under is not current:
                    stack.stand_in(current)
                self._selection = self._matrix_runs = None
                self._merge_runs = self._runs_written = False
        finally:
            batch.clear()

    def flush_before_primitive(self):
        """Inside glBegin/glEnd: draw the primitives pending before the current one, which goes on
        (its vertices and Mesa's vertex format kept)."""
        ctx, batch = self.ctx, self.batch
        start = ctx.begin_start
        if not batch.ranges or start == 0:
            return
        # a quad strip cut where the format grew shares its last edge with the current primitive:
        # the ranges may reach past begin_start
        width = BASE_FLOATS + 4 * batch.units
        end = max(start, max(r[1] + r[2] for r in batch.ranges) * width)
        current, fmt = batch.data[start:], list(batch.fmt)
        del batch.data[end:]
        ctx.in_begin = False
        try:
            self.flush()
        finally:
            ctx.in_begin = True
            batch.data.extend(current)   # the same list: glVertex extends it
            batch.fmt[:] = fmt
            ctx.begin_start = 0

    def _unit0_name(self):
        return self.ctx.state.texture.units[0].bindings[c.GL_TEXTURE_2D]

    # 2-D textures beyond unit 0's own one draw may sample (carry_texture).
    MAX_SELECTED = 7

    # Carried modelview changes a batch may hold before it is drawn (each keeps a 4 x 4 matrix).
    MAX_CARRIED = 4096

    def carry_modelview(self):
        """Before a modelview change: may the pending immediate-mode primitives stay pending, to be
        drawn at the next flush with what follows?  They are then drawn from one vertex buffer, a
        draw call per run of one modelview with the uniforms an uncarried draw has (_render_runs),
        or one call for runs alike in all but their u_mvp, each vertex reading its own
        (_render_merged): the same fragments, GL's invariance kept.  Not with a GLSL program,
        shader hooks, a list being compiled, selection or feedback, unfilled polygons or stippled
        lines (their vertices are made on the CPU).  A run whose vertices have colours of their own (Mesa's draw
        interpolates those) gets the program that interpolates them, one of constant colours the one
        that keeps them.  True: the batch carries the change (the caller draws nothing); False: the
        caller flushes."""
        batch = self.batch
        if batch.carried_at == len(batch.data) and batch.ranges:
            # no vertex since the last carried change, which nothing could undo without drawing
            # them: the vertices before it keep their matrices, none come under this one
            return True
        if len(batch.modelviews) >= self.MAX_CARRIED or not self._can_carry():
            return False
        batch.carry(BASE_FLOATS + 4 * batch.units, self.ctx.stacks[c.GL_MODELVIEW].top)
        return True

    def carry_raster(self):
        """Before a change of raster state alone (glBlendFunc, glDepthMask, glEnable(GL_BLEND), ...:
        the calls whose dirty group is RASTER, see glapi.common.commit): may the pending primitives
        stay pending, to be drawn at the next flush, each run under the raster state it was given
        under (_render_runs applies it)?  As carry_modelview, and only while every pending primitive
        is of the triangle class (the state is taken as a triangle draw gets it).  True: carried."""
        batch = self.batch
        if len(batch.rasters) >= self.MAX_CARRIED or not self._can_carry():
            return False
        ranges = batch.ranges
        for r in ranges[batch.triangles_upto:]:
            if r[0] < c.GL_TRIANGLES:
                return False
        batch.triangles_upto = len(ranges)
        batch.carry_raster(BASE_FLOATS + 4 * batch.units, self.applier.raster_values(TRIANGLE_CLASS))
        return True

    def _can_carry(self):
        """What every kind of carried change needs: primitives pending and drawn as given -- no GLSL
        program, no shader hooks (they may take uniforms of the modelview beyond those each run gets,
        applier.set_modelview_uniforms), no list being compiled, GL_RENDER, filled polygons and
        unstippled lines (unfilled polygons and stippled lines draw vertices of their own making)."""
        batch, ctx = self.batch, self.ctx
        state = ctx.state
        return bool(batch.ranges) and not ctx.in_begin and ctx.program is None and ctx.compiling is None \
            and ctx.render_mode == c.GL_RENDER and not ctx.hooks \
            and (state.polygon.mode_front, state.polygon.mode_back) == (c.GL_FILL, c.GL_FILL) \
            and not state.enable.caps[c.GL_LINE_STIPPLE]

    def carry_texture(self, old, new):
        """Before glBindTexture(GL_TEXTURE_2D) on unit 0 replaces texture object ``old`` (sampled
        now) by ``new``: may the pending primitives stay pending, to be drawn with what follows in
        one call that samples both?  Where the change is the only texture unit's 2-D texture, the
        two are alike for the shader (the caller checks their signature), their sampling needs no
        level of detail (the same GL_NEAREST or GL_LINEAR for minification and magnification, no
        anisotropy -- so each fragment's texel is the same whichever sampler a draw gives it), they
        wrap alike, polygons are filled and lines unstippled (their vertices are drawn as given),
        and the draw has at most 1 + MAX_SELECTED textures.  Each vertex then carries which texture
        it samples (a_select, see texunits._selected).  True: carried; False: the caller flushes."""
        ctx, batch = self.ctx, self.batch
        if not self._select_units or ctx.state.texture.active != 0 or not self._can_carry():
            return False
        units = self.key(TRIANGLE_CLASS, None, False).units   # unit 0 samples ``old`` (its 2-D binding) alone
        if len(units) != 1 or units[0] is None or units[0].target != 2 or old is None or new is None or not old.name \
                or not (_lod_free(old) and _lod_free(new)) \
                or _wraps(old) != _wraps(new):
            return False
        names = batch.texture_names
        count = len(names) + (old.name not in names) + (new.name not in names and new.name != old.name)
        if count > 1 + min(self.MAX_SELECTED, len(self._select_units)):
            return False
        batch.carry_texture(BASE_FLOATS + 4 * batch.units, old.name)
        return True

    def draw(self, vertices, ranges, geometry=None, constant_color=False):
        """Draw ``vertices`` (float32, one row per vertex in the batch layout) as ``ranges`` now:
        vertex arrays and display lists come here.  ``geometry`` keeps the buffers on the GPU;
        ``constant_color``: no vertex has a colour of its own, all have the current one."""
        self.flush()
        self.ctx.activate()
        self._draw(vertices, runs(ranges), geometry, constant_color)

    def _draw(self, vertices, groups, geometry=None, constant_color=False):
        if self.ctx.render_mode != c.GL_RENDER:   # selection and feedback: records instead of pixels
            from .glapi.selection import select_primitives

            return select_primitives(self.ctx, vertices, groups)
        state = self.ctx.state
        self.stats["flushes"] += 1
        self.stats["vertices"] += len(vertices)
        p = state.polygon
        filled = (p.mode_front, p.mode_back) == (c.GL_FILL, c.GL_FILL)
        flat = state.lighting.shade_model == c.GL_FLAT
        if geometry is None:
            with np.errstate(invalid="ignore", over="ignore"):   # non-finite vertices: Mesa drops them
                clipped = self.passes.clipped(vertices, groups)
            cached = None
        else:   # kept geometry is a display list's: its flags and pieces kept by what they depend on
            in_list = not self.executing_compiled   # (GL_COMPILE_AND_EXECUTE: split as immediate mode)
            clip_key = self.passes.clip_key() + bytes((in_list,))
            flags = geometry.clip_flags.get(clip_key)
            if flags is None:
                with np.errstate(invalid="ignore", over="ignore"):
                    clipped = self.passes.clipped(vertices, groups, in_list)
                if len(geometry.clip_flags) >= 16:
                    geometry.clip_flags.clear()
                flags = geometry.clip_flags[clip_key] = (
                    clipped, b"".join(np.asarray(f).tobytes() for group in clipped for f in group))
            clipped, layout = flags[0], (flat, flags[1])
            cached = geometry.pieces.get(layout) if filled else None
        depth_shift = None
        if cached is None:
            drawn, pieces, depth_shift = self.passes.pieces(vertices, groups, clipped)
            if not pieces:
                return
            all_idx = np.concatenate([p.indices for p in pieces]) if len(pieces) > 1 else pieces[0].indices
            if geometry is not None and filled:   # filled: the pieces depend on shading and clipping alone
                geometry.pieces[layout] = (drawn, pieces, all_idx)
        else:
            drawn, pieces, all_idx = cached
        if not len(all_idx):   # primitives too short to draw (a list's glDrawArrays of 2 triangles' vertices)
            return
        if geometry is not None and filled:
            vbo, ibo = geometry.buffers(self.ctx.mgl, vertices, all_idx, layout)
        else:   # a draw of several modelviews' vertices: the vertices as given (carry_modelview)
            vbo = self._vbo = self._upload(self._vbo, self._matrix_runs[1] if self._matrix_runs else drawn)
            if all_idx is not self._ibo_content:   # the same cached indices as the last draw's: in the buffer
                ibo = self._ibo = self._upload(self._ibo, all_idx)
                self._ibo_content = all_idx if not all_idx.flags.writeable else None
            ibo = self._ibo
        units = drawn.shape[1] // 4 - 3
        offsets = (0,) if len(pieces) == 1 else np.cumsum([0] + [len(p.indices) for p in pieces])
        self.passes.stipple_carry = 0.0  # the stipple counter runs on across the pieces of one flush
        dbo = self._dbo = self._upload(self._dbo, depth_shift) if depth_shift is not None else None
        for (cls, idx, restart, cpu_culled, facing, shifted), offset in zip(pieces, offsets):
            key = self.key(cls, facing, constant_color)
            piece_vbo, piece_ibo, sbo, piece_dbo = vbo, ibo, None, dbo if shifted else None
            if key.line_stipple:  # its own vertices and indices
                segment_vertices, counters = self.passes.stipple_counters(drawn, idx.reshape(-1, 2), restart)
                piece_vbo = self._svbo = self._upload(self._svbo, segment_vertices)
                sbo = self._sbo = self._upload(self._sbo, counters)
                piece_ibo = self._sibo = self._upload(self._sibo, np.arange(len(idx), dtype=np.uint32))
                if shifted:
                    piece_dbo = self._sdbo = self._upload(self._sdbo, depth_shift[idx])
                offset = 0
            program = self._use(cls, key, cpu_culled)
            selbo = self._selection[1] if self._selection and key.units and key.units[0] and key.units[0].select \
                else None
            runbo = self._run_buffers() if key.matrix_runs else None
            vao = self._vao(program, piece_vbo, piece_ibo, sbo, piece_dbo, units, key.program, selbo, runbo)
            if self._matrix_runs:
                def program_of(constant, key=key, cpu_culled=cpu_culled, facing=facing, buffers=(
                        piece_vbo, piece_ibo, sbo, piece_dbo, units, key.program, selbo, runbo)):
                    run_key = self.key(key.prim, facing, constant)
                    run_program = self._use(cls, run_key, cpu_culled)
                    return run_key, run_program, self._vao(run_program, *buffers)
                self._render_runs(cls, (key, program, vao), program_of, idx, int(offset), constant_color, cpu_culled)
                continue
            vao.render(_MODES[cls], vertices=len(idx), first=int(offset))
            self.stats["draw_calls"] += 1

    def _render_runs(self, cls, drawn, program_of, idx, offset, constant_color, cpu_culled=False):
        """A piece of a draw whose vertices came in runs (Batch.draw_runs): one draw call per run,
        each under its own matrix -- the uniforms an uncarried draw would have -- with the program
        of its colours (constant or their own) and the raster state it was given under, from the one
        vertex and index buffer.
        ``drawn``: (key, program, vertex array) of ``constant_color``; ``program_of(constant)``
        gives the others."""
        runs, _ = self._matrix_runs
        stack = self.ctx.stacks[c.GL_MODELVIEW]
        saved = stack.top
        ends = np.array([end for end, *_ in runs])
        which = np.searchsorted(ends, idx, side="right")   # each index's run (ranges come in order)
        cuts = np.flatnonzero(np.diff(which)) + 1
        starts = np.concatenate(([0], cuts)).tolist()
        stops = np.concatenate((cuts, [len(idx)])).tolist()
        if drawn[0].matrix_runs:
            return self._render_merged(cls, drawn, program_of, which, starts, stops, offset, constant_color,
                                       cpu_culled)
        mvps = self._run_mvps(runs)
        programs = {constant_color: drawn}
        last = (None, None)   # the matrix and program whose uniforms were given last
        rastered = False   # has a run had raster state of its own (carry_raster)?
        try:
            for start, stop, run in zip(starts, stops, which[starts].tolist()):
                _end, matrix, own, raster = runs[run]
                if (not own) not in programs:
                    programs[not own] = program_of(not own)
                key, program, vao = programs[not own]
                if matrix is not last[0] or program is not last[1]:   # (runs cut by other changes share one)
                    stack.stand_in(matrix)
                    self.applier.set_modelview_uniforms(program, key, mvps[run])
                    last = (matrix, program)
                rastered = self._run_raster(cls, raster, rastered, cpu_culled)
                vao.render(_MODES[cls], vertices=stop - start, first=offset + start)
                self.stats["draw_calls"] += 1
        finally:
            stack.stand_in(saved)
            if rastered:   # the next draw applies the current state again
                self.keys.pop("raster", None)

    def _use(self, cls, key, cpu_culled=False):
        """The program of ``key``, with its uniforms, the raster state and its textures applied."""
        if key.program is not None:
            program = key.program.variant(key.variant)
            self.applier.set_program_uniforms(program, cls, key)
        else:
            program = self.programs.get(key)
            self.applier.set_uniforms(program, cls, key)
        # Raster state changes drop the keys; within a flush, culling and polygon offset differ
        # between filled triangles and lines or points, so a change of class applies again.
        if self.keys.get("raster") != (cls, cpu_culled):
            self.applier.apply_raster(cls, cpu_culled)
            self.keys["raster"] = (cls, cpu_culled)
        if key.program is not None:   # its samplers' units are uniforms: bound every draw
            self.applier.bind_program_textures(key.program, program)
            self.keys["bound"] = None
        elif self.keys.get("bound") != (key.units, key.hooks):   # glBindTexture drops it
            self.applier.bind_textures(key)
            self.keys["bound"] = (key.units, key.hooks)
        if key.units and key.units[0] is not None and key.units[0].select:
            self._bind_selected(program)
        if cls == POINT_CLASS and self.ctx.rows_flipped:   # see shadergen.rows_top_first
            state = self.ctx.state
            x, y, w, h = state.scissor.box if state.enable.caps[c.GL_SCISSOR_TEST] else (-1 << 20, -1 << 20, 1 << 21, 1 << 21)
            member = program.get("glc_point_scissor", None)
            if member is not None:
                member.value = (x, y, x + w, y + h)
        return program

    def _run_raster(self, cls, raster, rastered, cpu_culled):
        """A run's raster state: the values it was given under (only triangles are carried so), or
        the current state again after runs that had their own; True once any run had its own."""
        if raster is not None:
            self.applier.apply_raster(cls, False, raster)
            return True
        if rastered:
            self.applier.apply_raster(cls, cpu_culled)
        return rastered

    def _run_mvps(self, runs):
        """Each run's u_mvp: projection @ its modelview for all runs in one product (per run the
        same float64 product mvp64 makes, so the same float32 uniform), column-major float32."""
        mvps = np.matmul(self.ctx.stacks[c.GL_PROJECTION].top, np.array([m for _, m, *_ in runs]))
        return np.ascontiguousarray(mvps.transpose(0, 2, 1), np.float32)

    def _run_buffers(self):
        """What the ShaderKey.matrix_runs programs of this flush read, written at its first such draw
        (a lit flush of several matrices draws a call per run and needs neither): each vertex's run
        (the buffer, returned), each run's u_mvp in a row of the texture on the runs' unit."""
        runs = self._matrix_runs[0]
        if not self._runs_written:
            ends = [end for end, *_ in runs]
            self._runbo = self._upload(self._runbo, np.repeat(np.arange(len(ends), dtype=np.float32),
                                                              np.diff([0] + ends)))
            mgl, unit = self.ctx.mgl, self._runs_unit
            saved, mgl.default_texture_unit = mgl.default_texture_unit, unit   # (moderngl binds through it to
            try:                                                                # upload: not a texture's unit)
                tex = self._runs_texture
                if tex is None or tex.height < len(runs):
                    if tex is not None:
                        tex.release()
                    tex = self._runs_texture = mgl.texture((4, max(64, 1 << (len(runs) - 1).bit_length())), 4,
                                                           dtype="f4")
                    tex.filter = (mgl.NEAREST, mgl.NEAREST)
                tex.write(self._run_mvps(runs).tobytes(), viewport=(0, 0, 4, len(runs)))
                tex.use(unit)
            finally:
                mgl.default_texture_unit = saved
            # no sampler object there: a custom pass's (mipmapping) one would leave the texture incomplete
            self.ctx.raw.glBindSampler(unit, 0)
            self.ctx.raw.glActiveTexture(c.GL_TEXTURE0)
            self._runs_written = True
        return self._runbo

    def _render_merged(self, cls, drawn, program_of, which, starts, stops, offset, constant_color, cpu_culled):
        """_render_runs where the programs read each vertex's u_mvp from its run (ShaderKey.matrix_runs,
        the texture _run_buffers filled): one draw call for each stretch of runs alike in their
        colours and raster state -- the same float32 values the runs' own draws give u_mvp, so the
        same fragments."""
        runs, _ = self._matrix_runs
        programs = {constant_color: drawn}
        stretches = []   # [first index, end index, own colours, raster values]
        for start, stop, run in zip(starts, stops, which[starts].tolist()):
            _end, _matrix, own, raster = runs[run]
            if stretches and stretches[-1][2] == own and stretches[-1][3] is raster:
                stretches[-1][1] = stop
            else:
                stretches.append([start, stop, own, raster])
        rastered = False
        try:
            for start, stop, own, raster in stretches:
                if (not own) not in programs:
                    programs[not own] = program_of(not own)
                _key, program, vao = programs[not own]
                sampler = program.get("u_run_mvps", None)
                if sampler is not None:
                    sampler.value = self._runs_unit
                rastered = self._run_raster(cls, raster, rastered, cpu_culled)
                vao.render(_MODES[cls], vertices=stop - start, first=offset + start)
                self.stats["draw_calls"] += 1
        finally:
            if rastered:
                self.keys.pop("raster", None)

    def _bind_selected(self, program):
        """The textures of a draw that samples several (carry_texture), on units of their own."""
        raw, store = self.ctx.raw, self.ctx.textures
        for k, (tex, unit) in enumerate(zip(self._selection[0], self._select_units), start=1):
            raw.glActiveTexture(c.GL_TEXTURE0 + unit)
            raw.glBindTexture(c.GL_TEXTURE_2D, store.gl_texture(tex))
            raw.glBindSampler(unit, 0)   # a custom pass's sampler object would override the texture's state
            store.apply_sampler(tex, self.core_wraps(tex))
            sampler = program.get(f"u_select0_{k}", None)
            if sampler is not None:
                sampler.value = unit
        raw.glActiveTexture(c.GL_TEXTURE0)

    def draw_attributes(self, columns, constants, cls, indices, constant_color, kept=None):
        """Vertex arrays drawn from buffers of their own: ``columns`` maps attribute names (a_position,
        a_color, a_normal, a_fogcoord, a_texcoordN) to float32 (n, size) arrays, ``constants`` the
        others to the current values every vertex has (GL's current generic attribute values, not
        copied per vertex), ``indices`` (uint32) the vertices of the independent primitives of
        class ``cls``.  What glcompat's arrays give where no CPU pass needs the vertices (see
        glapi.arrays.direct), and display lists (``kept``: a dict that keeps their buffers, by
        column name and "indices", made at the first draw; the caller releases them)."""
        program = self._direct_program(cls, constant_color, len(next(iter(columns.values()))))
        slots = self._attribute_buffers
        content = []
        for slot, (name, values) in enumerate(columns.items()):
            if program.get(name, None) is None:   # optimized out, or not in this key's shader
                continue
            if kept is not None:
                if name not in kept:
                    kept[name] = self.ctx.mgl.buffer(np.ascontiguousarray(values).tobytes())
                content.append((kept[name], f"{values.shape[1]}f", name))
                continue
            while len(slots) <= slot:
                slots.append(None)
            slots[slot] = self._upload(slots[slot], values)
            content.append((slots[slot], f"{values.shape[1]}f", name))
        if kept is not None:
            ibo = kept.get("indices")
            if ibo is None:
                ibo = kept["indices"] = self.ctx.mgl.buffer(np.ascontiguousarray(indices, np.uint32).tobytes())
        else:
            ibo = self._attribute_ibo = self._upload(self._attribute_ibo, indices)
        vao_key = (id(program), id(ibo), *(id(b) for b, _, _ in content), tuple((f, n) for _, f, n in content))
        vao = self._vaos.get(vao_key)
        if vao is None:
            vao = self._vaos[vao_key] = self.ctx.mgl.vertex_array(program, content, index_buffer=ibo,
                                                                   index_element_size=4, skip_errors=True)
        self._render_with(program, vao, constants, _MODES[cls], len(indices), 0)

    def _direct_program(self, cls, constant_color, vertices):
        """What a draw of arrays from buffers of their own does first (draw_attributes, draw_bound):
        the pending primitives drawn, ``vertices`` counted, the program of its key in use."""
        self.flush()
        self.ctx.activate()
        self.stats["flushes"] += 1
        self.stats["vertices"] += vertices
        return self._use(cls, self.key(cls, None, constant_color))

    def _render_with(self, program, vao, constants, mode, count, first):
        """``vao``'s draw with the inputs of ``constants`` (name -> current value) set as GL's
        current generic attribute values for it, GL's default (0, 0, 0, 1) again after: other
        vertex arrays leave inputs unbound (a_depth_offset)."""
        raw = self.ctx.raw
        locations = []
        for name, value in constants.items():
            member = program.get(name, None)
            if member is not None:
                locations.append(member.location)
                raw.glVertexAttrib4f(member.location, *(tuple(value) + (0.0, 0.0, 0.0, 1.0)[len(value):]))
        try:
            vao.render(mode, vertices=count, first=first)
        finally:
            for location in locations:
                raw.glVertexAttrib4f(location, 0.0, 0.0, 0.0, 1.0)
        self.stats["draw_calls"] += 1

    def gpu_buffer(self, client, name):
        """The GPU copy of buffer object ``name`` of ``client`` (glapi.arrays.ClientState), made or
        written again when its version moved since -- only the span glBufferSubData wrote, where
        that was all -- ; None for an empty buffer (GL has no store)."""
        version = client.versions.get(name)
        kept = self._gpu_buffers.get(name)
        written = client.written.pop(name, None)
        if kept is not None and kept[0] == version:
            return kept[1]
        data = client.buffers[name]
        if not len(data):
            return None
        buf = kept[1] if kept is not None else None
        if buf is not None and buf.size != len(data):
            self.forget(buf)
            buf.release()
            buf = None
        if buf is None:
            buf = self.ctx.mgl.buffer(bytes(data))
        elif written is not None:
            first, end = written
            buf.write(bytes(data[first:end]), offset=first)
        else:
            buf.write(bytes(data))
        self._gpu_buffers[name] = (version, buf)
        return buf

    def drop_gpu_buffer(self, name):
        """glDeleteBuffers: the GPU copy goes, and the vertex arrays that use it."""
        kept = self._gpu_buffers.pop(name, None)
        if kept is not None:
            self.forget(kept[1])
            kept[1].release()

    def draw_bound(self, columns, constants, cls, ebo, first, count, constant_color):
        """A draw from buffer objects (glapi.arrays._draw_bound): ``columns`` maps attribute names to
        (GPU buffer, format, offset, stride) -- bound as they are, no copy --, ``constants`` the
        others to current values; ``ebo``: (GPU buffer of the indices, index size, first index), or
        None to draw ``count`` vertices from ``first``."""
        program = self._direct_program(cls, constant_color, count)
        used = [(name, column) for name, column in columns.items() if program.get(name, None) is not None]
        # (the buffers' ids right after the program's, as forget looks for them)
        layout = tuple((name, fmt, offset, stride) for name, (_, fmt, offset, stride) in used)
        vao_key = (id(program), id(ebo[0]) if ebo is not None else None, *(id(col[0]) for _, col in used), "bound",
                   ebo[1] if ebo is not None else 0, layout)
        vao = self._vaos.get(vao_key)
        if vao is None:
            vao = self.ctx.mgl.vertex_array(program, [], index_buffer=None if ebo is None else ebo[0],
                                            index_element_size=4 if ebo is None else ebo[1], skip_errors=True)
            for name, (buf, fmt, offset, stride) in used:
                vao.bind(program[name].location, "f", buf, fmt, offset=offset, stride=stride)
            self._vaos[vao_key] = vao
        self._render_with(program, vao, constants, _MODES[cls], count, ebo[2] if ebo is not None else first)

    def _upload(self, buf, array):
        data = np.ascontiguousarray(array)
        if buf is None or buf.size < data.nbytes:
            if buf is not None:
                self.forget(buf)   # its vertex arrays go with it (released, not left to leak)
                buf.release()
            buf = self.ctx.mgl.buffer(reserve=max(1 << 16, 1 << (data.nbytes - 1).bit_length()), dynamic=True)
        buf.write(data)  # no orphaning: on llvmpipe a new store costs more than waiting for the old
        return buf

    def _vao(self, program, vbo, ibo, sbo, dbo, units, user=None, selbo=None, runbo=None):
        """The vertex array of ``program`` on these buffers; ``user``: the GLSL program object whose
        variant ``program`` is (its attributes' names for the columns); ``selbo``: the texture each
        vertex samples (carry_texture); ``runbo``: each vertex's run (ShaderKey.matrix_runs)."""
        key = (id(program), id(vbo), id(ibo), id(sbo), id(dbo), id(selbo), id(runbo), units)
        vaos = self._vaos if user is None else self._program_vaos
        vao = vaos.get(key)
        if vao is None:
            names = (*_ATTRS, *(f"a_texcoord{i}" for i in range(units))) if user is None else \
                user.column_names[:4 + units]
            content = [(vbo, "4f 4f 3f 1f" + " 4f" * units, *names)]
            if sbo is not None:
                content.append((sbo, "4f 4f", "a_stipple", "a_stipple_end"))
            if dbo is not None:   # unbound, a_depth_offset reads GL's default 0
                content.append((dbo, "1f", "a_depth_offset"))
            if selbo is not None:
                content.append((selbo, "1f", "a_select0"))
            if runbo is not None:
                content.append((runbo, "1f", "a_run"))
            vao = self.ctx.mgl.vertex_array(program, content, index_buffer=ibo, index_element_size=4,
                                            skip_errors=True)
            vaos[key] = vao
        return vao

    def forget(self, *buffers):
        """Drop the vertex arrays that use ``buffers`` (before those are released).  A vertex
        array's key is the id of its program, then the ids of its buffers, then what else tells
        it apart (see _vao and draw_attributes)."""
        ids = {id(b) for b in buffers}
        for vaos in (self._vaos, self._program_vaos):
            for key in [k for k in vaos if ids.intersection(k[1:])]:
                vaos.pop(key).release()

    def forget_programs(self):
        """A GLSL program was linked again or deleted: drop its variants' vertex arrays (all
        programs' -- they are cheap to make) and the keys that name it."""
        self.flush()
        for vao in self._program_vaos.values():
            vao.release()
        self._program_vaos.clear()
        self.keys.clear()

    def release(self):
        for vaos in (self._vaos, self._program_vaos):
            for vao in vaos.values():
                vao.release()
            vaos.clear()
        for buf in (self._vbo, self._ibo, self._sbo, self._svbo, self._sibo, self._dbo, self._sdbo,
                    self._attribute_ibo, self._selbo, self._runbo, self._runs_texture, *self._attribute_buffers,
                    *(kept for _, kept in self._gpu_buffers.values())):
            if buf is not None:
                buf.release()
        self.programs.release()


