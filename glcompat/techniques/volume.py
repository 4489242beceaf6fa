"""Volume rendering of solid spaces (section 9.10, after Ebert and Parent 1990): a ray marcher in
float64 numpy and on the GPU (shaders/volume.glsl through the render-pass seam), the same model.

    B, T = march(origins, directions, Steam(), bounds=((-1, -1, -1), (1, 1, 1)), tau=4.0, step=0.02,
                 lights=[Light((0, 1, 1, 0), 2.0)], phase=("hg", 0.3), shadows="table")

Per ray: the box ``bounds`` (world space, mapped to the density's unit cube) clips the ray to
[u_near, u_far]; segment i is [u_near + i du, u_near + (i + 1) du], the last one clamped to u_far,
and its sample sits at u_near + (i + j) du (j = 1/2, or one jitter value per ray), never at a
position accumulated by u += du.  With rho_i the density there and l_i the segment's length:

    optical depth  D_i = sum_{k < i} rho_k l_k                (summed in chunks: no drift)
    transmittance  T = exp(-tau D), opacity = 1 - T
    brightness     B = sum_i exp(-tau D_i) I_i rho_i l_i w_i
    illumination   I = ambient + sum_lights I_k phase(theta_k) S_k

w_i = 1 is the chapter's Riemann sum ("riemann"); w_i = (1 - exp(-x)) / x with x = tau rho_i l_i
("exact") integrates each segment's exponential, so a constant medium is exact at any step.  theta_k
is the scattering angle between the light's travel and the way to the eye (cos theta = l . d, l
toward the light, d the ray's direction); S_k the attenuation toward light k: 1 ("none"),
exp(-tau x the optical depth along a ray to the light, step du, midpoint samples) ("rays"), or that
attenuation precomputed at the voxel centres of a ``table_size``^3 grid and interpolated trilinearly
(Ebert's solid shadow table, "table").  Tracing stops after the sample at which T falls below
``early_stop``.  ``ambient`` defaults to 1 without lights (a self-lit gas: B = (1 - T) / tau
exactly for a constant medium) and to 0 with them.
"""
import math
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np
from tqdm import tqdm

from .density import as_density
from .noise import as_points
from .solid import SolidSpace

PHASES = ("none", "isotropic", "rayleigh", "hg")
SHADOWS = ("none", "rays", "table")
QUADRATURES = ("riemann", "exact")
BACKENDS = ("gpu", "numpy")
MAX_LIGHTS = 4
MAX_STEPS = 1_000_000        # per ray: a smaller step is refused, not marched for minutes
SAMPLES_PER_CHUNK = 1 << 19  # the numpy backend evaluates this many samples at a time


@dataclass(frozen=True)
class Light:
    """A light as GL gives one: ``position`` (x, y, z, w) in world space, w = 0 a direction toward
    the light, else a point (divided by w); ``intensity`` its brightness (no fall-off with distance)."""
    position: tuple
    intensity: float = 1.0

    def __post_init__(self):
        p = np.asarray(self.position, np.float64).ravel()
        if p.shape != (4,) or not np.isfinite(p).all() or (p[3] == 0 and not p[:3].any()):
            raise ValueError(f"a Light's position is (x, y, z, w), finite, not a zero direction; got {self.position!r}")
        with np.errstate(over="ignore", invalid="ignore"):
            if p[3] != 0 and not np.isfinite(p[:3] / p[3]).all():
                raise ValueError(f"a positional Light's point (x, y, z) / w must be finite; {self.position!r} "
                                 "overflows (give a direction, w = 0, for a light that far)")
        if not (np.isfinite(self.intensity) and self.intensity >= 0):
            raise ValueError(f"a Light's intensity is finite and >= 0, got {self.intensity!r}")
        object.__setattr__(self, "position", tuple(float(v) for v in p))

    @property
    def directional(self):
        return self.position[3] == 0.0

    def toward(self, x):
        """Unit vectors from the points x toward the light."""
        p = np.array(self.position)
        v = np.broadcast_to(p[:3], x.shape) if self.directional else p[:3] / p[3] - x
        n = np.linalg.norm(v, axis=-1, keepdims=True)
        return v / np.where(n > 0, n, 1.0)

    def reach(self, x):
        """How far a shadow ray from x may go: to the light (a point), or without end."""
        if self.directional:
            return np.full(x.shape[:-1], np.inf)
        return np.linalg.norm(np.array(self.position[:3]) / self.position[3] - x, axis=-1)


def phase_function(phase):
    """(code, g) of a phase: "none", "isotropic", "rayleigh" or ("hg", g) with -1 < g < 1."""
    if isinstance(phase, (tuple, list)) and len(phase) == 2 and phase[0] == "hg":
        g = float(phase[1])
        if not -1.0 < g < 1.0:
            raise ValueError(f"the Henyey-Greenstein g lies in (-1, 1), got {phase[1]!r}")
        return 3, g
    if isinstance(phase, str) and phase in PHASES[:3]:
        return PHASES.index(phase), 0.0
    raise ValueError(f"phase must be 'none', 'isotropic', 'rayleigh' or ('hg', g), got {phase!r}")


def phase_value(cos_theta, code, g):
    if code == 0:
        return np.ones_like(cos_theta)
    if code == 1:
        return np.full_like(cos_theta, 1.0 / (4.0 * math.pi))
    if code == 2:
        return 3.0 / (16.0 * math.pi) * (1.0 + cos_theta ** 2)
    return (1.0 - g * g) / (4.0 * math.pi * (1.0 + g * g - 2.0 * g * cos_theta) ** 1.5)


def one_minus_exp_over(x):
    """(1 - exp(-x)) / x, 1 at x = 0: -expm1(-x) / x has no cancellation near 0."""
    x = np.asarray(x, np.float64)
    safe = np.where(x > 0, x, 1.0)
    return np.where(x > 0, -np.expm1(-safe) / safe, 1.0)


@dataclass(frozen=True)
class Settings:
    """march()'s parameters, checked; what both backends read."""
    lo: tuple
    hi: tuple
    tau: float
    step: float
    lights: tuple
    phase: tuple
    shadows: str
    quadrature: str
    early_stop: float
    ambient: float
    table_size: int

    @property
    def diagonal_steps(self):
        """Steps of du across the box's diagonal: the most any ray inside it takes."""
        return int(np.ceil(np.linalg.norm(np.subtract(self.hi, self.lo)) / self.step))

    def unit(self, x):
        """World points -> the density's unit cube."""
        return (x - np.array(self.lo)) / (np.array(self.hi) - np.array(self.lo))


def settings(bounds, tau, step, lights, phase, shadows, quadrature, early_stop, ambient, table_size):
    lo, hi = (np.asarray(b, np.float64) for b in _pair(bounds))
    if not (np.isfinite(lo).all() and np.isfinite(hi).all() and (hi > lo).all()):
        raise ValueError(f"bounds is ((x0, y0, z0), (x1, y1, z1)) with x1 > x0, y1 > y0, z1 > z0, got {bounds!r}")
    if not (np.isfinite(tau) and tau >= 0):
        raise ValueError(f"tau (the optical depth of the material) is finite and >= 0, got {tau!r}")
    if not (np.isfinite(step) and step > 0):
        raise ValueError(f"step (du) is finite and > 0, got {step!r}")
    if np.linalg.norm(hi - lo) / step > MAX_STEPS:
        raise ValueError(f"step {step!r} takes more than {MAX_STEPS} steps across the box: use a larger one")
    lights = tuple(lights)
    if not all(isinstance(lt, Light) for lt in lights) or len(lights) > MAX_LIGHTS:
        raise ValueError(f"lights are up to {MAX_LIGHTS} glcompat.techniques.volume.Light, got {lights!r}")
    if shadows not in SHADOWS:
        raise ValueError(f"shadows must be one of {SHADOWS}, got {shadows!r}")
    if quadrature not in QUADRATURES:
        raise ValueError(f"quadrature must be one of {QUADRATURES}, got {quadrature!r}")
    if not (np.isfinite(early_stop) and 0 <= early_stop < 1):
        raise ValueError(f"early_stop is a transparency in [0, 1), got {early_stop!r}")
    ambient = (0.0 if lights else 1.0) if ambient is None else float(ambient)
    if not (np.isfinite(ambient) and ambient >= 0):
        raise ValueError(f"ambient is finite and >= 0, got {ambient!r}")
    if not (isinstance(table_size, (int, np.integer)) and 2 <= table_size <= 256):
        raise ValueError(f"table_size is an int in [2, 256], got {table_size!r}")
    shadows = shadows if lights else "none"      # nothing to shadow: no table to compute
    return Settings(tuple(lo), tuple(hi), float(tau), float(step), lights, phase_function(phase), shadows,
                    quadrature, float(early_stop), ambient, int(table_size))


def _pair(bounds):
    try:
        lo, hi = bounds
        if np.shape(lo) == (3,) and np.shape(hi) == (3,):
            return lo, hi
    except (TypeError, ValueError):
        pass
    raise ValueError(f"bounds is ((x0, y0, z0), (x1, y1, z1)), got {bounds!r}")


# --- rays --------------------------------------------------------------------------------------------

def rays(origins, directions):
    """(N, 3) origins and unit directions (a zero direction is a ValueError)."""
    o = as_points(origins, "origins")
    d = as_points(directions, "directions")
    if o.shape != d.shape:
        raise ValueError(f"origins and directions differ in shape: {o.shape} and {d.shape}")
    n = np.linalg.norm(d, axis=1)
    if (n == 0).any():
        raise ValueError(f"direction {int(np.argmin(n))} is zero")
    return o, d / n[:, None]


def clip(o, d, lo, hi, far=None):
    """[near, far] of each ray inside the box (slab method, faces included: a ray along a face
    grazes it and is traced), near >= 0; [0, 0] where a ray misses (or has a NaN direction)."""
    o_axes, d_axes = np.ascontiguousarray(o.T), np.ascontiguousarray(d.T)   # (3, N): rows contiguous
    lo, hi = np.asarray(lo, np.float64)[:, None], np.asarray(hi, np.float64)[:, None]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        t0, t1 = (lo - o_axes) / d_axes, (hi - o_axes) / d_axes
    # A ray parallel to a slab (d = +-0) gets +-inf from the divisions: (-inf, inf) inside the slab,
    # both bounds infinite on one side outside it; on a face 0 / 0 is NaN, and a face is inside.
    # (A NaN direction stays NaN: a miss.)
    enter, leave = np.minimum(t0, t1), np.maximum(t0, t1)
    on_face = np.isnan(enter) & (d_axes == 0)
    enter[on_face] = -np.inf
    leave[on_face] = np.inf
    near = np.maximum(np.maximum(np.maximum(enter[0], enter[1]), enter[2]), 0.0)
    end = np.minimum(np.minimum(leave[0], leave[1]), leave[2])
    if far is not None:
        end = np.minimum(end, far)
    miss = ~(end > near)
    near[miss] = 0.0
    end[miss] = 0.0          # a miss: the empty span [0, 0]
    return near, end


def segments(near, far, step, j):
    """Per ray (rows) and segment (columns): the sample's distance and the segment's length
    (0 past the ray's end).  The last segment is clamped to far; the sample at start + j length."""
    count = np.where(far > near, np.ceil((far - near) / step), 0).astype(np.int64)
    i = np.arange(max(int(count.max(initial=0)), 1))
    start = near[:, None] + i * step
    length = np.clip(far[:, None] - start, 0.0, step)
    return start + j[:, None] * length, length


def _chunks(n, columns):
    rows = max(1, SAMPLES_PER_CHUNK // max(columns, 1))
    return [slice(k, min(k + rows, n)) for k in range(0, n, rows)]


def optical_depth(density, s, x, direction, reach):
    """sum rho l along rays from the points x in ``direction`` up to ``reach`` inside the box
    (midpoint samples of step du), float64."""
    near, far = clip(x, direction, s.lo, s.hi, reach)
    out = np.zeros(len(x))
    columns = int(np.ceil(np.max(far - near, initial=0) / s.step)) + 1
    for c in _chunks(len(x), columns):
        u, length = segments(near[c], far[c], s.step, np.full(c.stop - c.start, 0.5))
        rho = _density_at(density, s, x[c, None, :] + u[..., None] * direction[c, None, :], length)
        out[c] = np.sum(rho * length, axis=1)
    return out


def _density_at(density, s, points, length):
    """The density at the world points of the segments that exist (others 0)."""
    rho = np.zeros(length.shape)
    live = length > 0
    if live.any():
        values = np.asarray(density(s.unit(points[live])), np.float64)
        if not np.isfinite(values).all():
            raise ValueError("the density gave NaN or infinite values inside the box: a density is finite")
        rho[live] = np.maximum(values, 0.0)
    return rho


def light_attenuation(density, s, light, x):
    """exp(-tau x optical depth) from the points x toward ``light`` (the shadow rays)."""
    return np.exp(-s.tau * optical_depth(density, s, x, light.toward(x), light.reach(x)))


def voxel_centres(size, lo=(0.0, 0.0, 0.0), hi=(1.0, 1.0, 1.0)):
    """The centres of a size^3 voxel grid over the box [lo, hi], (size^3, 3) in the order of
    glTexImage3D's texels (x fastest), as a 3-D SolidSpace's texels are laid out."""
    centres, _ = SolidSpace.from_array(np.zeros((1, 1, 1)), dims=3).texel_centres(size)
    return np.asarray(lo) + centres * (np.asarray(hi) - np.asarray(lo))


def shadow_table(density, s, light):
    """Ebert's solid shadow table: the attenuation toward ``light`` at the voxel centres of a
    table_size^3 grid over the box, as a SolidSpace that GL-samples it (trilinear, clamped)."""
    world = voxel_centres(s.table_size, s.lo, s.hi)
    table = light_attenuation(density, s, light, world).reshape((s.table_size,) * 3)
    return SolidSpace.from_array(table, dims=3, wrap="clamp")


TABLES_KEPT = 8                   # shadow tables kept (per backend and context), least recently used go
_NUMPY_TABLES = OrderedDict()


def table_key(density, s):
    """What a shadow table depends on: the density, the box, tau, the step of its rays, the lights
    and its size (so it is computed again exactly when one of them changes)."""
    return density, s.lo, s.hi, s.tau, s.step, s.lights, s.table_size


def shadow_tables(density, s):
    """The float64 shadow table of each light, computed once per table_key (kept: TABLES_KEPT)."""
    key = table_key(density, s)
    if key in _NUMPY_TABLES:
        _NUMPY_TABLES.move_to_end(key)
    else:
        _NUMPY_TABLES[key] = [shadow_table(density, s, light) for light in s.lights]
        if len(_NUMPY_TABLES) > TABLES_KEPT:
            _NUMPY_TABLES.popitem(last=False)
    return _NUMPY_TABLES[key]


def illumination(density, s, x, d, tables):
    """I at world points x (..., 3) seen along unit directions d."""
    total = np.full(x.shape[:-1], s.ambient)
    for k, light in enumerate(s.lights):
        toward = light.toward(x)
        cos_theta = np.sum(toward * d, axis=-1)
        received = light.intensity * phase_value(cos_theta, *s.phase)
        if s.shadows == "rays":
            received = received * light_attenuation(density, s, light, x.reshape(-1, 3)).reshape(x.shape[:-1])
        elif s.shadows == "table":
            received = received * tables[k](s.unit(x.reshape(-1, 3)))[:, 0].reshape(x.shape[:-1])
        total = total + received
    return total


def march_numpy(o, d, density, s, j, far=None):
    """The float64 reference: (brightness, transmittance) per ray."""
    near, end = clip(o, d, s.lo, s.hi, far)
    brightness, transmittance = np.zeros(len(o)), np.ones(len(o))
    tables = shadow_tables(density, s) if s.shadows == "table" else None
    columns = int(np.ceil(np.max(end - near, initial=0) / s.step)) + 1
    # a progress bar once a reference render has taken more than a second (on a terminal)
    for c in tqdm(_chunks(len(o), columns), desc="march (numpy)", unit="chunk", delay=1.0, leave=False):
        u, length = segments(near[c], end[c], s.step, j[c])
        x = o[c, None, :] + u[..., None] * d[c, None, :]
        rho = _density_at(density, s, x, length)
        depth_after = np.cumsum(rho * length, axis=1)
        t_before = np.exp(-s.tau * (depth_after - rho * length))
        weight = one_minus_exp_over(s.tau * rho * length) if s.quadrature == "exact" else 1.0
        lit = np.zeros(rho.shape)
        live = rho > 0      # only where there is gas: a shadow ray from each sample is costly
        lit[live] = illumination(density, s, x[live], np.broadcast_to(d[c, None, :], x.shape)[live], tables)
        contribution = t_before * lit * rho * length * weight
        t_after = np.exp(-s.tau * depth_after)
        # the chapter stops after the sample at which the transparency falls below early_stop
        below = (t_after < s.early_stop) & (length > 0)
        last = np.where(below.any(axis=1), below.argmax(axis=1), length.shape[1] - 1)
        keep = np.arange(length.shape[1])[None, :] <= last[:, None]
        brightness[c] = np.sum(np.where(keep, contribution, 0.0), axis=1)
        transmittance[c] = t_after[np.arange(len(last)), last]
    return brightness, transmittance


def pixel_rays(mvp, viewport):
    """The float64 rays draw_volume marches: for each pixel centre of ``viewport`` (x, y, w, h),
    rows bottom first as GL counts them, the point on the near plane and the unit direction through
    the far plane's, in the coordinates ``mvp`` maps to clip space."""
    x, y, w, h = (int(v) for v in viewport)
    px, py = np.meshgrid(np.arange(w) + 0.5, np.arange(h) + 0.5)
    ndc = np.stack([px.ravel() / w * 2 - 1, py.ravel() / h * 2 - 1], axis=1)
    inverse = np.linalg.inv(np.asarray(mvp, np.float64))

    def unproject(z):
        clip_points = np.column_stack([ndc, np.full(len(ndc), z), np.ones(len(ndc))])
        p = clip_points @ inverse.T
        return p[:, :3] / p[:, 3:]

    a = unproject(-1.0)
    d = unproject(1.0) - a
    return a, d / np.linalg.norm(d, axis=1)[:, None]


def jitters(jitter, n):
    """One sample offset j in [0, 1) per ray: 1/2 without jitter; with ``jitter=True`` (or a seed)
    drawn by numpy's generator, so both backends march the same positions; or given as (N,)."""
    if jitter is False or jitter is None:
        return np.full(n, 0.5)
    if jitter is True or isinstance(jitter, (int, np.integer)):
        return np.random.default_rng(0 if jitter is True else int(jitter)).random(n)
    j = np.asarray(jitter, np.float64)
    if j.shape != (n,) or not ((j >= 0) & (j < 1)).all():
        raise ValueError(f"jitter as an array is (N,) = ({n},) values in [0, 1), got shape {j.shape}")
    return j


def march(origins, directions, density, *, bounds, tau, step, lights=(), phase="none", shadows="none",
          quadrature="riemann", early_stop=0.01, jitter=False, backend="gpu", ambient=None, table_size=32,
          far=None):
    """(brightness, transmittance) of each ray (origins + u directions) through ``density`` (a gas,
    a 3-D SolidSpace, or a density of glcompat.techniques.density) filling the world box ``bounds``;
    float64 arrays (N,).  ``far``: per ray, the distance at which it stops (e.g. at the scene's
    depth).  backend "gpu" runs shaders/volume.glsl on the current glcompat context, "numpy" the
    float64 reference.  See the module's docstring for the model."""
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
    density = as_density(density)
    s = settings(bounds, tau, step, lights, phase, shadows, quadrature, early_stop, ambient, table_size)
    o, d = rays(origins, directions)
    j = jitters(jitter, len(o))
    if far is not None:
        far = np.asarray(far, np.float64).reshape(-1)
        if far.shape != (len(o),) or np.isnan(far).any():
            raise ValueError(f"far is (N,) = ({len(o)},) distances, got shape {far.shape}")
    if backend == "numpy":
        return march_numpy(o, d, density, s, j, far)
    from .volume_gpu import march_gpu

    return march_gpu(o, d, density, s, j, far)



def __getattr__(name):
    """``draw_volume`` lives with the GPU half (volume_gpu, which imports this module) and is part
    of this module's API: looked up when asked for, so either module can be imported first."""
    if name == "draw_volume":
        from .volume_gpu import draw_volume

        return draw_volume
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
