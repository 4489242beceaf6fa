"""The GPU half of the volume renderer: shaders/volume.glsl through the render-pass seam.

``march_gpu`` runs one ray per pixel of an offscreen float target (glcompat.techniques.shaderpass)
and reads the (brightness, transmittance) back; ``draw_volume`` marches one ray per pixel of the
current frame -- the rays of the current projection and modelview, stopped at the depth the
fixed-function geometry left -- and blends the gas over what the GL layer drew ("create a buffer
fragment"): colour = B * gas colour + T * scene.  The shadow table is computed on the GPU by the
same shadow rays, at the voxel centres, and uploaded through glTexImage3D of the GL layer (RGBA16,
one light a component), once per density, lights and settings.
"""
import weakref
from collections import OrderedDict

import numpy as np

from .density import as_density
from .shaderpass import bind_textures, evaluate, fullscreen, program, set_uniforms, shader_source
from .solid import SolidSpace
from .volume import MAX_STEPS, SHADOWS, TABLES_KEPT, clip, jitters, settings, table_key, voxel_centres

LLVMPIPE_LOOP_LIMIT = 65535                  # loop iterations llvmpipe lets one fragment program run, in all
_TABLES = weakref.WeakKeyDictionary()        # glcompat context -> OrderedDict((density, settings) -> name)


def defines(s):
    return (f"#define VOL_LIGHTS {len(s.lights)}\n#define VOL_SHADOWS {SHADOWS.index(s.shadows)}\n"
            f"#define VOL_QUADRATURE {int(s.quadrature == 'exact')}\n#define VOL_PHASE {s.phase[0]}\n"
            f"#define VOL_MAX_STEPS {MAX_STEPS}\n")


def uniforms(s):
    values = {"vol_lo": s.lo, "vol_hi": s.hi, "vol_tau": s.tau, "vol_step": s.step, "vol_early_stop": s.early_stop,
              "vol_ambient": s.ambient, "vol_g": s.phase[1]}
    if s.lights:
        values["vol_light_position"] = [lt.position for lt in s.lights]
        values["vol_light_intensity"] = [lt.intensity for lt in s.lights]
    return values


# Padding of a density's support box (unit-cube coordinates): float32 positions near its faces can
# be off by ulps, far less than this.
SUPPORT_MARGIN = 1e-3


def support_uniforms(density, s):
    """vol_support_lo/hi: the world box outside which ``density`` is 0 (its ``support``, padded), or
    the whole box where it names none."""
    support = getattr(density, "support", None)
    box = support() if callable(support) else None
    lo, hi = np.asarray(s.lo, np.float64), np.asarray(s.hi, np.float64)
    if box is None:
        return {"vol_support_lo": tuple(lo), "vol_support_hi": tuple(hi)}
    unit_lo, unit_hi = (np.asarray(v, np.float64) for v in box)
    size = hi - lo
    return {"vol_support_lo": tuple(lo + (unit_lo - SUPPORT_MARGIN) * size),
            "vol_support_hi": tuple(lo + (unit_hi + SUPPORT_MARGIN) * size)}


def _parts(density, s, shadows=None):
    """(declarations, uniforms, textures) of the marcher for this density and these settings."""
    source, density_uniforms, textures = density.glsl()
    textures = list(textures)
    if (shadows or s.shadows) == "table":
        textures.append(("vol_shadow_table", shadow_table_gpu(density, s)))
    values = dict(density_uniforms, **uniforms(s), **support_uniforms(density, s))
    return defines(s) + source + shader_source("volume.glsl"), values, textures


def shadow_table_gpu(density, s):
    """The glcompat texture name of the shadow table of (density, s), computed on the GPU."""
    from glcompat import gl
    from glcompat.context import current

    tables = _TABLES.setdefault(current(), OrderedDict())
    key = table_key(density, s)
    if key in tables:
        tables.move_to_end(key)
        return tables[key]
    world = voxel_centres(s.table_size, s.lo, s.hi)
    check_loop_limit(1, s, shadow_rays=True)
    declarations, values, textures = _parts(density, s, shadows="none")
    attenuation = evaluate("result = vol_shadow_rays(x.xyz);", {"x": world}, declarations=declarations,
                           uniforms=values, textures=textures)
    table = SolidSpace.from_array(attenuation.reshape((s.table_size,) * 3 + (4,)), dims=3, wrap="clamp")
    tables[key] = table.to_texture(bits=16)
    if len(tables) > TABLES_KEPT:
        gl.glDeleteTextures([tables.popitem(last=False)[1]])
    return tables[key]


def loop_iterations(view_steps, s, shadow_rays=None):
    """The most loop iterations one ray's program runs: the view steps two at a time, and, with
    shadow rays, one shadow ray per step and light across at most the box's diagonal (chunks of 64
    count once more each)."""
    shadow_rays = s.shadows == "rays" if shadow_rays is None else shadow_rays
    shadow = 0
    if shadow_rays:
        shadow = len(s.lights) * (s.diagonal_steps + -(-s.diagonal_steps // 64))
    return -(-view_steps // 2) + -(-view_steps // 64) + view_steps * shadow


def check_loop_limit(view_steps, s, shadow_rays=None):
    """llvmpipe silently ends a fragment program's loops after 65535 iterations in all: settings
    that need more are refused there, with what to change."""
    from glcompat.context import current

    needed = loop_iterations(view_steps, s, shadow_rays)
    if needed > LLVMPIPE_LOOP_LIMIT and "llvmpipe" in current().mgl.info.get("GL_RENDERER", ""):
        raise ValueError(f"llvmpipe ends a fragment program after {LLVMPIPE_LOOP_LIMIT} loop iterations and these "
                         f"settings need up to {needed} ({view_steps} steps a ray, shadows={s.shadows!r}): use a larger "
                         "step, shadows='table', or backend='numpy'")


def march_gpu(o, d, density, s, j, far=None):
    """(brightness, transmittance) of each ray on the GPU; the rays are clipped to the box in
    float64 on the CPU (as the reference clips them), then marched in float32."""
    near, end = clip(o, d, s.lo, s.hi, far)
    check_loop_limit(int(np.ceil(np.max(end - near, initial=0.0) / s.step)), s)
    declarations, values, textures = _parts(density, s)
    out = evaluate("result.xy = vol_march(origin.xyz, direction.xyz, span.x, span.y, span.z);",
                   {"origin": o, "direction": d, "span": np.stack([near, end, j], axis=1)},
                   declarations=declarations, uniforms=values, textures=textures)
    return out[:, 0], out[:, 1]


def draw_volume(density, *, bounds, tau, step, lights=(), phase="none", shadows="none", quadrature="riemann",
                early_stop=0.01, jitter=False, ambient=None, table_size=32, color=(1.0, 1.0, 1.0)):
    """Render ``density`` filling the box ``bounds`` (in the current modelview's object coordinates,
    like geometry drawn now) into the current frame, after the fixed-function geometry: one ray per
    pixel of the viewport, stopped at the depth buffer (geometry in front hides the gas, gas in
    front tints the geometry), blended over the frame as B * color + T * what is there.  The
    settings are march()'s; the lights are in the box's coordinates too; ``jitter`` gives the
    pixels, in pixel_rays' order, the offsets march gives its rays."""
    from glcompat.context import current

    density = as_density(density)
    s = settings(bounds, tau, step, lights, phase, shadows, quadrature, early_stop, ambient, table_size)
    check_loop_limit(s.diagonal_steps, s)
    declarations, values, textures = _parts(density, s)     # uploads happen before the pass
    rgb = tuple(float(v) for v in color)
    if len(rgb) != 3 or not all(np.isfinite(rgb)):
        raise ValueError(f"color is (r, g, b), got {color!r}")
    with current().custom_pass() as p:
        prog = program(p, "#version 330\n" + declarations + shader_source("volume.frag"))
        unit = bind_textures(p, prog, textures)
        p.depth_texture().use(unit)
        width, height = (int(v) for v in p.viewport[2:])
        offsets = jitters(jitter, width * height).astype("f4")
        jitter_texture = p.mgl.texture((width, height), 1, offsets.tobytes(), dtype="f4")
        jitter_texture.use(unit + 1)
        values.update(vol_scene_depth=unit, vol_jitter=unit + 1, vol_viewport=tuple(float(v) for v in p.viewport),
                      vol_depth_range=tuple(float(v) for v in p.depth_range), vol_color=rgb)
        set_uniforms(prog, values)
        prog["vol_inverse_mvp"].write(p.glsl(np.linalg.inv(p.mvp)))
        p.mgl.disable(p.mgl.DEPTH_TEST)
        p.mgl.enable(p.mgl.BLEND)
        p.mgl.blend_func = p.mgl.ONE, p.mgl.ONE_MINUS_SRC_ALPHA
        p.mgl.blend_equation = p.mgl.FUNC_ADD
        fullscreen(p, prog)
        jitter_texture.release()
