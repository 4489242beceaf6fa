"""The state applier: what the fixed-function state means for one draw, given to GL -- uniforms of
the program the key chose, texture bindings, and the raw GL state (blending, depth, stencil,
culling, viewport ...) set with GL calls, each diffed against what was last applied.
"""
import math

import numpy as np

from . import constants as c
from .assembly import LINE_CLASS, POINT_CLASS, TRIANGLE_CLASS
from .matrix import gl_bytes
from .renderpass import enabled_lights, fog_values, material_values, normal_matrix, normal_scale
from .shadergen import needs_eye, needs_normal
from .state import CLIP_CAPS, MAX_TEXTURE_UNITS

_TEXMAT = tuple(f"u_texmat{i}" for i in range(MAX_TEXTURE_UNITS))

HOOK_TEXTURE_UNIT = MAX_TEXTURE_UNITS   # hook snippets' textures go to the units after GL's own


class StateApplier:
    def __init__(self, renderer):
        self.renderer = renderer
        self.ctx = renderer.ctx
        self._applied = {}          # raw GL state name -> the value last given to GL
        self._mvp_serials = None
        self._mvp = self._mvp64 = self._mvp_rows = None
        self._needs = {}   # id(key) -> (key, needs_eye, needs_normal)

    def forget(self, *names):
        """Raw state set behind the applier's back (a blit's scissor): applied again next time;
        no names: all of it (after a context switch or a custom pass)."""
        if not names:
            self._applied.clear()
            self.renderer.keys.pop("raster", None)   # the renderer's marks that raster state and
            self.renderer.keys.pop("bound", None)    # textures are applied go with it
        for name in names:
            self._applied.pop(name, None)

    def mvp64(self):
        """projection @ modelview in float64, computed once per change of either."""
        stacks = self.ctx.stacks
        serials = (stacks[c.GL_PROJECTION].serial, stacks[c.GL_MODELVIEW].serial,
                   id(stacks[c.GL_PROJECTION].top), id(stacks[c.GL_MODELVIEW].top))
        if serials != self._mvp_serials:
            self._mvp64 = stacks[c.GL_PROJECTION].top @ stacks[c.GL_MODELVIEW].top
            self._mvp = self._mvp_rows = None
            self._mvp_serials = serials
        return self._mvp64

    def mvp64_rows(self):
        """mvp64 as four rows of Python floats."""
        mvp = self.mvp64()
        if self._mvp_rows is None:
            self._mvp_rows = mvp.tolist()
        return self._mvp_rows

    def _mvp_matrix(self):
        mvp = self.mvp64()
        if self._mvp is None:
            self._mvp = gl_bytes(mvp)
        return self._mvp

    def set_modelview_uniforms(self, program, key, mvp=None):
        """The uniforms made from the modelview (and the projection): the matrix product (``mvp``:
        its float32 column-major values, where the caller has them), the modelview where eye
        coordinates are used, the normal matrix where normals are."""
        if not key.matrix_runs:   # (else each vertex reads its run's, see Renderer._render_merged)
            program["u_mvp"].write(self._mvp_matrix() if mvp is None else mvp)
        needs = self._needs.get(id(key))
        if needs is None or needs[0] is not key:   # (the key itself kept: an id is reused only after it goes)
            needs = self._needs[id(key)] = (key, needs_eye(key), needs_normal(key))
            if len(self._needs) > 256:
                self._needs = {id(key): needs}
        if needs[1]:
            member = program.get("u_modelview", None)
            if member is not None:
                member.write(self.ctx.stacks[c.GL_MODELVIEW].derived("gl", gl_bytes))
        if needs[2]:
            self._set_normal_matrix(program)

    def set_uniforms(self, program, cls, key):
        """The matrix uniforms every draw (matrix calls keep the keys); the rest once a program
        until the next change that drops the cached keys."""
        state = self.ctx.state
        self.set_modelview_uniforms(program, key)
        for i, unit in enumerate(key.units):
            if unit is not None:
                member = program.get(_TEXMAT[i], None)
                if member is not None:
                    member.write(self.ctx.texture_stacks[i].derived("gl", gl_bytes))
        keys = self.renderer.keys
        done = keys.get("uniforms")
        if done is None:
            done = keys["uniforms"] = set()
        elif id(program) in done:
            return
        done.add(id(program))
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
            fog = fog_values(state)
            _write(program, "u_fog_color", fog["color"])
            _write(program, "u_fog_params", (fog["density"], fog["end"], fog["scale"]))
        if key.alpha_func:
            _write(program, "u_alpha_ref", np.floor(state.blend.alpha_ref * 255.0 + 0.5))
        if key.clip_planes:
            _write(program, "u_clip_plane", state.transform.clip_planes)
        if key.hooks:
            self._set_hook_uniforms(program)

    def set_program_uniforms(self, program, cls, key):
        """A GLSL program's built-in uniforms from the state (glapi.program_state), every draw, and
        what its variant adds: the fixed point size and viewport for points, the alpha reference."""
        from .glapi.program_state import builtin_uniforms

        state = self.ctx.state
        for name, value in builtin_uniforms(self.ctx, program):
            _write(program, name, value)
        if key.variant.points:
            _write(program, "glc_PointSizeFixed", rasterized_point_size(state.point.size))
            _write(program, "glc_ViewportSize", state.viewport.viewport[2:])
            _write(program, "glc_ViewportMargin", point_viewport_margin(state.viewport.viewport))
        if key.variant.alpha_func:
            _write(program, "glc_AlphaRef", state.blend.alpha_ref)

    def bind_program_textures(self, user, program):
        """The texture each sampler of a GLSL program reads: the one bound to its unit's target,
        enabled or not (GL 2.0, 2.15.3); an incomplete one reads as (0, 0, 0, 1), as GL says."""
        from .glapi.texture import bound

        raw, store = self.ctx.raw, self.ctx.textures
        for unit, target in user.samplers(program):
            if not 0 <= unit < MAX_TEXTURE_UNITS:
                continue
            tex = bound(self.ctx, target, unit)
            raw.glActiveTexture(c.GL_TEXTURE0 + unit)
            if tex.complete():
                raw.glBindTexture(tex.target, store.gl_texture(tex))
                store.apply_sampler(tex, self.renderer.core_wraps(tex))
            else:
                raw.glBindTexture(target, 0)
        raw.glActiveTexture(c.GL_TEXTURE0)

    def _set_hook_uniforms(self, program):
        """The values the hook snippets' uniforms were given, and their samplers' units (see
        bind_textures)."""
        for name, value in self.ctx.hook_uniforms.items():
            uniform = program.get(name, None)
            if uniform is None:
                continue
            if isinstance(value, (int, np.integer)) and not isinstance(value, bool):
                uniform.value = int(value)
            else:
                _write(program, name, value)
        for k, name in enumerate(self.ctx.hook_textures):
            sampler = program.get(name, None)
            if sampler is not None:
                sampler.value = HOOK_TEXTURE_UNIT + k

    def _set_normal_matrix(self, program):
        matrix, rescale = self.ctx.stacks[c.GL_MODELVIEW].derived("normal", _normal_uniforms)
        _write(program, "u_normal_matrix", matrix)
        _write(program, "u_rescale", rescale)

    def _set_unit(self, program, i):
        unit = self.ctx.state.texture.units[i]
        _write(program, f"u_object_plane{i}", unit.object_plane)
        _write(program, f"u_eye_plane{i}", unit.eye_plane)
        _write(program, f"u_env_color{i}", unit.env.color)
        sampler = program.get(f"u_sampler{i}", None)
        if sampler is not None:
            sampler.value = i

    def bind_textures(self, key):
        raw, store = self.ctx.raw, self.ctx.textures
        for i, unit in enumerate(key.units):
            if unit is None:
                continue
            tex = self.renderer.unit_texture(i)
            raw.glActiveTexture(c.GL_TEXTURE0 + i)
            raw.glBindTexture(tex.target, store.gl_texture(tex))
            store.apply_sampler(tex, self.renderer.core_wraps(tex))
        if key.hooks:
            for k, name in enumerate(self.ctx.hook_textures.values()):
                tex = store.objects.get(name)
                if tex is None or not tex.complete():
                    continue   # deleted or incomplete since: sampling gives (0, 0, 0, 1), as GL does
                raw.glActiveTexture(c.GL_TEXTURE0 + HOOK_TEXTURE_UNIT + k)
                raw.glBindTexture(tex.target, store.gl_texture(tex))
                store.apply_sampler(tex, self.renderer.core_wraps(tex))
        raw.glActiveTexture(c.GL_TEXTURE0)

    def _set_lighting(self, program, key):
        state = self.ctx.state
        lm = state.lighting
        _write(program, "u_model_ambient", lm.model_ambient)
        lights = enabled_lights(state)
        if lights:
            columns = {"u_light_ambient": [lt["ambient"] for lt in lights],
                       "u_light_diffuse": [lt["diffuse"] for lt in lights],
                       "u_light_specular": [lt["specular"] for lt in lights],
                       "u_light_position": [_light_direction(lt["position"]) for lt in lights],
                       "u_light_half": [_infinite_half(lt["position"]) for lt in lights],
                       "u_light_spot": [lt["spot_direction"] + (lt["spot_cos_cutoff"],) for lt in lights],
                       "u_light_params": [lt["attenuation"] + (lt["spot_exponent"],) for lt in lights]}
            for name, values in columns.items():
                _write(program, name, values)
        for prefix, mat in (("u_front", lm.front), ("u_back", lm.back)):
            for f, value in material_values(mat).items():
                if f == "shininess" and value != value:
                    value = 128.0   # Mesa's LIT clamps the exponent by min and max, which drop a NaN: 128
                _write(program, f"{prefix}.{f}", value)

    def _stored_rows(self, box):
        """A window rectangle (x, y, w, h) in the framebuffer's stored rows: the same, or for a
        framebuffer kept top row first (Context.flip_y) mirrored, y = H - y - h."""
        if not self.ctx.rows_flipped:
            return box
        x, y, w, h = box
        return x, self.ctx.height - y - h, w, h

    def apply_clear_state(self):
        """What glClear obeys: scissor box and masks."""
        self._apply(self._clear_values())

    def _clear_values(self):
        s = self.ctx.state
        return [("scissor_test", s.enable.caps[c.GL_SCISSOR_TEST]), ("scissor", self._stored_rows(s.scissor.box)),
                ("color_mask", s.color.mask), ("depth_mask", s.depth.mask), ("stencil_mask", s.stencil.writemask)]

    def raster_values(self, cls, cpu_culled=False):
        """The raw GL state a draw of class ``cls`` gets, as (group, value) pairs: what apply_raster
        gives GL now, or later for primitives given under this state (Renderer.carry_raster)."""
        s = self.ctx.state
        caps = s.enable.caps
        b, st, p = s.blend, s.stencil, s.polygon
        values = self._clear_values()
        values.append(("blend", (True, b.src_rgb, b.dst_rgb, b.src_alpha, b.dst_alpha, b.eq_rgb, b.eq_alpha, b.color)
                       if caps[c.GL_BLEND] else (False,)))
        values.append(("logic", (True, b.logic_op) if caps[c.GL_COLOR_LOGIC_OP] else (False,)))
        values.append(("stencil", (True, st.func, st.ref, st.value_mask, st.fail, st.zfail, st.zpass)
                       if caps[c.GL_STENCIL_TEST] else (False,)))
        values.append(("clip", tuple(caps[cap] for cap in CLIP_CAPS)))   # GL_CLIP_DISTANCEi is GL_CLIP_PLANEi
        x, y, w, h = s.viewport.viewport
        if cls == POINT_CLASS:   # points are clipped in the vertex stage (see ffp.vert)
            m = point_viewport_margin(s.viewport.viewport)
            x, y, w, h = x - m, y - m, w + 2 * m, h + 2 * m
        values.append(("viewport", (self._stored_rows((x, y, w, h)), s.viewport.depth_range)))
        values.append(("depth", (caps[c.GL_DEPTH_TEST], s.depth.func)))
        # Unfilled polygons arrive here as lines and points (see unfilled.py), so the core profile
        # always fills; their GL_POLYGON_OFFSET_LINE / _POINT shift travels with their vertices.
        fill = cls == TRIANGLE_CLASS
        values.append(("faces", (caps[c.GL_CULL_FACE] and fill and not cpu_culled, p.cull_face, p.front_face,
                                 fill and caps[c.GL_POLYGON_OFFSET_FILL], p.offset_factor, p.offset_units)))
        if cls == LINE_CLASS:
            values.append(("line_width", rasterized_width(s.line.width)))
        return values

    def apply_raster(self, cls, cpu_culled=False, values=None):
        """GL's raster state for a draw of class ``cls`` (or ``values`` of raster_values), a group
        of GL calls at a time: each group's value is compared with the one it last gave GL, and
        given again only if they differ."""
        self._apply(self.raster_values(cls, cpu_culled) if values is None else values)

    def _apply(self, values):
        applied, raw = self._applied, self.ctx.raw
        for name, value in values:
            old = applied.get(name)
            if old != value:
                if name == "blend" and old is not None and old[0] and value[0]:
                    _blend_changes(raw, old, value)   # (blending stays on: only what differs)
                else:
                    _RASTER_CALLS[name](raw, value)
                applied[name] = value


def _toggle(raw, cap, on):
    (raw.glEnable if on else raw.glDisable)(cap)


def _blend(raw, v):
    _toggle(raw, c.GL_BLEND, v[0])
    if v[0]:
        raw.glBlendFuncSeparate(*v[1:5])
        raw.glBlendEquationSeparate(*v[5:7])
        raw.glBlendColor(*v[7])


def _blend_changes(raw, old, v):
    if old[1:5] != v[1:5]:
        raw.glBlendFuncSeparate(*v[1:5])
    if old[5:7] != v[5:7]:
        raw.glBlendEquationSeparate(*v[5:7])
    if old[7] != v[7]:
        raw.glBlendColor(*v[7])


def _logic(raw, v):
    _toggle(raw, c.GL_COLOR_LOGIC_OP, v[0])
    if v[0]:
        raw.glLogicOp(v[1])


def _stencil(raw, v):
    _toggle(raw, c.GL_STENCIL_TEST, v[0])
    if v[0]:
        raw.glStencilFunc(*v[1:4])
        raw.glStencilOp(*v[4:7])


def _clip(raw, v):
    for cap, on in zip(CLIP_CAPS, v):
        _toggle(raw, cap, on)


def _viewport(raw, v):
    raw.glViewport(*v[0])
    raw.glDepthRange(*v[1])


def _depth(raw, v):
    _toggle(raw, c.GL_DEPTH_TEST, v[0])
    raw.glDepthFunc(v[1])


def _faces(raw, v):
    _toggle(raw, c.GL_CULL_FACE, v[0])
    raw.glCullFace(v[1])
    raw.glFrontFace(v[2])
    _toggle(raw, c.GL_POLYGON_OFFSET_FILL, v[3])
    raw.glPolygonOffset(*v[4:6])


# How each group of raster_values reaches GL.
_RASTER_CALLS = {
    "scissor_test": lambda raw, on: _toggle(raw, c.GL_SCISSOR_TEST, on),
    "scissor": lambda raw, box: raw.glScissor(*box),
    "color_mask": lambda raw, mask: raw.glColorMask(*map(int, mask)),
    "depth_mask": lambda raw, mask: raw.glDepthMask(int(mask)),
    "stencil_mask": lambda raw, mask: raw.glStencilMask(mask),
    "blend": _blend, "logic": _logic, "stencil": _stencil, "clip": _clip, "viewport": _viewport, "depth": _depth,
    "faces": _faces, "line_width": lambda raw, width: raw.glLineWidth(width),
}


def _normalized32(v):
    """Mesa's NORMALIZE_3FV in float32: v / sqrt(v . v), a vector whose squared length is 0 left as
    it is, one whose squared length overflows (1 / sqrt(inf) = 0) made zero."""
    x, y, z = np.float32(v[0]), np.float32(v[1]), np.float32(v[2])
    with np.errstate(over="ignore", invalid="ignore"):
        length = x * x + y * y + z * z
        if not length:
            return float(x), float(y), float(z)
        scale = np.float32(1.0) / np.sqrt(length)
        return float(x * scale), float(y * scale), float(z * scale)


def _light_direction(position):
    """u_light_position: a positional light's eye position; a directional light's unit direction,
    normalized here once, in float32, as Mesa's fixed-function state does (its VP_inf_norm)."""
    return position if position[3] != 0.0 else _normalized32(position) + (0.0,)


def _infinite_half(position):
    """u_light_half: a directional light's half vector for an infinite viewer (Mesa's h_inf_norm),
    normalize(normalize(direction) + (0, 0, 1)) in float32; unused for positional lights."""
    if position[3] != 0.0:
        return (0.0, 0.0, 0.0, 0.0)
    d = _normalized32(position)
    return _normalized32((d[0], d[1], np.float32(d[2]) + np.float32(1.0))) + (0.0,)


def _normal_uniforms(modelview):
    """(u_normal_matrix: the inverse transpose, column-major; u_rescale: GL_RESCALE_NORMAL's factor)."""
    inv_t = normal_matrix(modelview)
    return np.ascontiguousarray(inv_t.T, np.float32), normal_scale(inv_t)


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
