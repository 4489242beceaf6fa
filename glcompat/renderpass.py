"""The render-pass seam: a program of one's own on the same framebuffer as the fixed-function draws.

    with ctx.custom_pass() as p:
        prog = p.mgl.program(vertex_shader=..., fragment_shader=...)
        prog["u_mvp"].write(p.glsl(p.mvp))
        p.depth_texture().use(0)            # the scene's depth so far, to stop a ray at
        vao.render()

On entry, what glcompat has buffered is drawn and glcompat's framebuffer is bound with the GL
viewport; everything else (blending, depth test, masks ...) is the pass's to set through moderngl.
The pass reads the current fixed-function state as plain values: matrices as float64 numpy arrays
(math convention: ``p.mvp @ point``; ``p.glsl(m)`` gives the column-major bytes a mat4 uniform
takes), lights, material, fog as dicts of tuples.  On exit glcompat forgets the GL state it had
applied -- raw state, framebuffer and texture bindings, the sampler state of the textures the pass was
handed -- and applies it again at its next draw; its programs and buffers are untouched.
"""
import math

import numpy as np

from . import constants as c
from .errors import ContextError
from .state import MAX_TEXTURE_UNITS

_TARGET_NAMES = {c.GL_TEXTURE_1D: "1D", c.GL_TEXTURE_2D: "2D", c.GL_TEXTURE_3D: "3D",
                 c.GL_TEXTURE_CUBE_MAP: "CUBE_MAP"}


class PassTexture:
    """A GL texture a pass samples: ``use(unit)`` binds it; ``glo``, ``target``, ``size``."""

    def __init__(self, raw, glo, target, size):
        self._raw, self.glo, self.target, self.size = raw, glo, target, size

    def use(self, location=0):
        self._raw.glActiveTexture(c.GL_TEXTURE0 + int(location))
        self._raw.glBindTexture(self.target, self.glo)
        self._raw.glActiveTexture(c.GL_TEXTURE0)

    def __repr__(self):
        return f"<PassTexture GL_TEXTURE_{_TARGET_NAMES.get(self.target, '?')} {self.glo} {self.size}>"


def normal_matrix(modelview):
    """The 3x3 matrix GL transforms normals with: the inverse transpose of the modelview's upper
    left (a singular one's pseudo-inverse; GL leaves those normals undefined)."""
    mv3 = np.asarray(modelview, np.float64)[:3, :3]
    (a, b, c_), (d, e, f), (g, h, i) = mv3.tolist()
    # the cofactors over the determinant (as Mesa inverts a 3-D matrix): cheaper than a general inverse
    cof = ((e * i - f * h, f * g - d * i, d * h - e * g),
           (c_ * h - b * i, a * i - c_ * g, b * g - a * h),
           (b * f - c_ * e, c_ * d - a * f, a * e - b * d))
    det = a * cof[0][0] + b * cof[0][1] + c_ * cof[0][2]
    if det == 0.0:
        return np.linalg.pinv(mv3).T
    return np.array(cof) / det


def normal_scale(inv_t):
    """GL_RESCALE_NORMAL's factor (gl_NormalScale) for the normal matrix ``inv_t``: one over the
    length of its third column, 1 for a degenerate one."""
    x, y, z = np.asarray(inv_t, np.float64)[:, 2].tolist()
    norm = math.sqrt(x * x + y * y + z * z)
    return 1.0 / norm if norm else 1.0


def light_values(light):
    """One light as uniform-ready values: position in eye space (w 0: a direction; a positional
    light divided by w), the unit spot direction, cos(cutoff), exponent and attenuation."""
    p = np.array(light.position, np.float64)
    position = tuple(p[:3] / p[3]) + (1.0,) if p[3] != 0.0 else tuple(p[:3]) + (0.0,)
    d = np.array(light.spot_direction, np.float64)
    n = np.linalg.norm(d)
    return {"ambient": tuple(light.ambient), "diffuse": tuple(light.diffuse), "specular": tuple(light.specular),
            "position": position, "spot_direction": tuple(d / n if n else d),
            "spot_cos_cutoff": float(np.cos(np.radians(light.spot_cutoff))), "spot_cutoff": light.spot_cutoff,
            "spot_exponent": light.spot_exponent, "attenuation": tuple(light.attenuation)}


def enabled_lights(state):
    """Uniform-ready values of the enabled lights, in order (see light_values), with their index."""
    caps, lights = state.enable.caps, state.lighting.lights
    return [dict(light_values(lt), index=i) for i, lt in enumerate(lights) if caps[c.GL_LIGHT0 + i]]


def material_values(material):
    return {f: (tuple(getattr(material, f)) if f != "shininess" else float(material.shininess))
            for f in ("ambient", "diffuse", "specular", "emission", "shininess")}


def fog_values(state):
    """The fog as uniform-ready values; ``scale`` is 1 / (end - start), or -1 where end == start
    (as Mesa: the factor is then computed as z - end)."""
    fog = state.fog
    return {"enabled": state.enable.caps[c.GL_FOG], "mode": fog.mode, "color": tuple(fog.color),
            "density": fog.density, "start": fog.start, "end": fog.end,
            "scale": 1.0 / (fog.end - fog.start) if fog.end != fog.start else -1.0}


class CustomPass:
    """What ``Context.custom_pass()`` hands out; valid inside its ``with`` block only."""

    def __init__(self, ctx):
        self._ctx = ctx
        self._handed = []
        self._open = True
        self.mgl = ctx.mgl
        self.framebuffer = ctx.moderngl_framebuffer()
        self.framebuffer.use()   # moderngl's own idea of the bound framebuffer (mgl.clear, mgl.fbo)
        state, stacks = ctx.state, ctx.stacks
        self.modelview = stacks[c.GL_MODELVIEW].top.copy()
        self.projection = stacks[c.GL_PROJECTION].top.copy()
        self.mvp = self.projection @ self.modelview
        self.normal_matrix = normal_matrix(self.modelview)
        self.texture_matrices = [s.top.copy() for s in ctx.texture_stacks[:MAX_TEXTURE_UNITS]]
        self.viewport = tuple(state.viewport.viewport)
        self.depth_range = tuple(state.viewport.depth_range)
        self.size = (ctx.width, ctx.height)
        lm = state.lighting
        self.lighting = {"enabled": state.enable.caps[c.GL_LIGHTING], "model_ambient": tuple(lm.model_ambient),
                         "local_viewer": lm.local_viewer, "two_side": lm.two_side,
                         "separate_specular": lm.color_control == c.GL_SEPARATE_SPECULAR_COLOR,
                         "shade_model": lm.shade_model}
        self.lights = enabled_lights(state)
        self.material = {"front": material_values(lm.front), "back": material_values(lm.back)}
        self.fog = fog_values(state)
        self.current_color = tuple(ctx.immediate.color)
        self.mgl.viewport = self.viewport

    @staticmethod
    def glsl(matrix):
        """Column-major float32 bytes of a numpy matrix, as a matN uniform's ``write`` takes them."""
        return np.ascontiguousarray(np.asarray(matrix, np.float64).T, np.float32).tobytes()

    def texture_matrix(self, unit=0):
        return self.texture_matrices[unit]

    def texture(self, name, target=None):
        """The GL texture of glcompat texture object ``name`` (as glGenTextures gave it; 0 is the
        default texture of ``target``), with its sampler state, swizzle and wrap modes applied."""
        ctx = self._check("texture")
        store = ctx.textures
        if name == 0:
            if target is None:
                raise ValueError("texture(0) needs the target whose default texture is meant")
            tex = store.default(target)
        else:
            tex = store.objects.get(int(name))
            if tex is None:
                raise ValueError(f"texture({name}): no texture object of that name (glGenTextures gives names)")
        if target is not None and tex.target not in (0, target):
            raise ValueError(f"texture({name}): it is a GL_TEXTURE_{_TARGET_NAMES.get(tex.target)} texture, "
                             f"not GL_TEXTURE_{_TARGET_NAMES.get(target, target)}")
        if not tex.levels:
            raise ValueError(f"texture({name}): it has no image yet (glTexImage* defines one)")
        ctx.raw.glBindTexture(tex.target, store.gl_texture(tex))
        store.apply_sampler(tex, ctx.renderer.core_wraps(tex))
        self._handed.append(tex)
        first = tex.base()
        return PassTexture(ctx.raw, tex.gl_name, tex.target, (first.width, first.height, first.depth))

    def depth_texture(self, copy=True):
        """The depth-stencil buffer as a texture (GL_DEPTH24_STENCIL8; sampled, .r is the window-space
        depth in [0, 1]).  ``copy=True``: a copy taken now, safe to sample while the pass draws with
        depth test or writes on.  ``copy=False``: the buffer itself, no copy -- GL calls sampling an
        attached texture a feedback loop; Mesa and NVIDIA give the stored depth as long as the pass
        neither tests nor writes depth."""
        ctx = self._check("depth_texture")
        glo = ctx.depth_snapshot() if copy else ctx.depth_texture_glo
        return PassTexture(ctx.raw, glo, c.GL_TEXTURE_2D, (ctx.width, ctx.height, 1))

    def _check(self, what):
        if not self._open:
            raise ContextError(f"{what}: the custom pass has ended (use it inside its with block)")
        from .context import current_or_none

        if current_or_none() is not self._ctx:
            raise ContextError(f"{what}: the pass's context is not current in this thread")
        return self._ctx

    def close(self):
        """End the pass: GL state a pass may set that glcompat does not track is put back to what
        glcompat assumes, and what it tracks is applied again at its next draw."""
        ctx = self._ctx
        self._open = False
        ctx.in_pass = False
        for tex in self._handed:
            tex.applied.clear()   # the pass may have changed its sampler state through the GL name
        self._handed.clear()
        if ctx.closed:
            return
        _reset_foreign_state(ctx)
        if ctx.flip_y and not ctx.rows_flipped:
            ctx.flip_rows()
        ctx.renderer.rebind()


# GL state a pass can change through moderngl or raw GL that glcompat never sets itself.
_FOREIGN_CAPS = (0x8C89, 0x864F, 0x8F9D, 0x8D69, 0x8DB9, 0x809E, 0x809F, 0x2A01, 0x2A02, 0x0B20, 0x0B10)
# RASTERIZER_DISCARD, DEPTH_CLAMP, PRIMITIVE_RESTART, PRIMITIVE_RESTART_FIXED_INDEX, FRAMEBUFFER_SRGB,
# SAMPLE_ALPHA_TO_COVERAGE, SAMPLE_ALPHA_TO_ONE, POLYGON_OFFSET_POINT, POLYGON_OFFSET_LINE,
# LINE_SMOOTH, POINT_SMOOTH
_PIXEL_STORE = ((c.GL_UNPACK_ROW_LENGTH, 0), (c.GL_UNPACK_SKIP_ROWS, 0), (c.GL_UNPACK_SKIP_PIXELS, 0),
                (c.GL_UNPACK_IMAGE_HEIGHT, 0), (c.GL_UNPACK_SKIP_IMAGES, 0), (c.GL_UNPACK_SWAP_BYTES, 0),
                (c.GL_UNPACK_LSB_FIRST, 0), (c.GL_PACK_ROW_LENGTH, 0), (c.GL_PACK_SKIP_ROWS, 0),
                (c.GL_PACK_SKIP_PIXELS, 0), (c.GL_PACK_IMAGE_HEIGHT, 0), (c.GL_PACK_SKIP_IMAGES, 0),
                (c.GL_PACK_SWAP_BYTES, 0), (c.GL_PACK_LSB_FIRST, 0))


def _reset_foreign_state(ctx):
    from .context import orient

    raw = ctx.raw
    ctx.mgl.wireframe = False
    for cap in _FOREIGN_CAPS:
        raw.glDisable(cap)
    for unit in range(MAX_TEXTURE_UNITS + len(ctx.hook_textures)):   # GL's units, then the hooks'
        raw.glBindSampler(unit, 0)   # a sampler object would override the textures' own state
    for pname, value in _PIXEL_STORE:
        raw.glPixelStorei(pname, value)
    raw.glBindBuffer(c.GL_PIXEL_PACK_BUFFER, 0)
    raw.glBindBuffer(c.GL_PIXEL_UNPACK_BUFFER, 0)
    for location in range(16):   # unbound inputs read the current generic values: GL's default
        raw.glVertexAttrib4f(location, 0.0, 0.0, 0.0, 1.0)
    orient(raw, False)   # a flip_y context's orientation goes too


def open_pass(ctx):
    if ctx.in_begin:
        raise ContextError("custom_pass: not allowed between glBegin and glEnd")
    if ctx.compiling is not None:
        raise ContextError("custom_pass: not allowed while a display list is compiled (glNewList)")
    ctx.flush()
    ctx.activate()
    ctx.bind_framebuffer()
    ctx.renderer.rebind()       # from here on glcompat assumes nothing about GL's state
    if ctx.rows_flipped:        # a pass sees GL's orientation, rows bottom first
        ctx.flip_rows()
        ctx.renderer.rebind()
    p = CustomPass(ctx)
    ctx.in_pass = True
    return p
