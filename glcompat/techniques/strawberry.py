"""Exercise 9.2, the strawberry of section 9.7: a sphere whose surface is dimpled where its seeds
sit, the seeds spread evenly (a Fibonacci lattice) below the calyx.

    bump = strawberry_bump(seed_directions(150))    # a BumpFunction on the sphere's (u, v)
    n = ParametricSurface.sphere().bumped_normal(bump, u, v)

Each seed is a Gaussian pit, d(p) = -depth * sum_k exp(-|p - s_k|^2 / width^2) for p the unit
sphere's point at (u, v); its derivatives are analytic: grad_p d . P_u and grad_p d . P_v.
"""
import numpy as np

from glcompat.techniques.bump import BumpFunction, ParametricSurface

GOLDEN_ANGLE = np.pi * (3.0 - np.sqrt(5.0))
UNIT_SPHERE = ParametricSurface.sphere(1.0)


def seed_directions(count, calyx=0.8):
    """``count`` unit vectors spread evenly over the sphere (the Fibonacci lattice: equal areas in
    z, the golden angle in longitude), leaving out the cap z > ``calyx`` where the leaves are."""
    if int(count) < 1:
        raise ValueError(f"seed_directions needs at least one seed, got {count!r}")
    k = np.arange(int(count))
    top = min(max(float(calyx), -1.0), 1.0)
    z = top - (top + 1.0) * (k + 0.5) / count          # equal steps of z between -1 and the calyx
    r = np.sqrt(1.0 - z * z)
    return np.stack([r * np.cos(k * GOLDEN_ANGLE), r * np.sin(k * GOLDEN_ANGLE), z], axis=1)


def strawberry_bump(seeds, width=0.07, depth=0.02, chunk=4096):
    """A BumpFunction with a Gaussian dimple of ``depth`` and ``width`` (on the unit sphere) at each
    seed direction; analytic derivatives.  Evaluated ``chunk`` points at a time against all seeds."""
    seeds = np.asarray(seeds, np.float64)
    if seeds.ndim != 2 or seeds.shape[1] != 3 or not np.isfinite(seeds).all():
        raise ValueError(f"seeds must be finite (K, 3) directions, got shape {seeds.shape}")
    if not width > 0:
        raise ValueError(f"the dimples' width must be positive, got {width!r}")
    w2 = float(width) ** 2

    def field(u, v):
        """d and grad_p d at the unit sphere's points for (u, v)."""
        p = UNIT_SPHERE(u, v)
        d, grad = np.empty(len(p)), np.empty_like(p)
        for a in range(0, len(p), chunk):
            diff = p[a:a + chunk, None, :] - seeds[None, :, :]
            g = np.exp(-(diff * diff).sum(axis=2) / w2)
            d[a:a + chunk] = -depth * g.sum(axis=1)
            grad[a:a + chunk] = 2 * depth / w2 * np.einsum("nk,nkj->nj", g, diff)
        return d, grad

    def along(which):
        def derivative(u, v):
            _, grad = field(u, v)
            return np.einsum("ij,ij->i", grad, UNIT_SPHERE.partials(u, v)[which])
        return derivative

    return BumpFunction(lambda u, v: field(u, v)[0], along(0), along(1), name=f"{len(seeds)} seed dimples")


def seed_texture(seeds, size=(512, 256), width=0.07, flesh=(0.78, 0.06, 0.08), seed=(0.95, 0.85, 0.35)):
    """An RGB texture over the sphere's (u, v) (uint8, rows from v = 0), the flesh red and the seeds
    yellow in the dimples' middles, so a seed shows where its pit is."""
    w, h = size
    s, t = np.meshgrid((np.arange(w) + 0.5) / w, (np.arange(h) + 0.5) / h)
    p = UNIT_SPHERE(s.ravel(), t.ravel())
    nearest = np.max(p @ np.asarray(seeds, np.float64).T, axis=1)     # cos of the angle to the nearest seed
    core = np.clip((nearest - np.cos(0.45 * width)) / (1 - np.cos(0.45 * width)), 0, 1) ** 0.5
    rgb = (1 - core)[:, None] * np.asarray(flesh) + core[:, None] * np.asarray(seed)
    return np.round(rgb * 255).astype(np.uint8).reshape(h, w, 3)
