"""The aliasing study of 9.3 (Figure 9.2): periodic textures on a receding plane and on the quarter
cylinder of Example 9.2, mapped by every method -- point and area backward mapping, exact-coverage
forward mapping, GL's nearest, linear, mipmap and anisotropic filters -- and measured against a heavily
supersampled area-averaged truth.

For each method: the mean and 99th-percentile error per covered pixel, the moire energy, and the time.
The moire energy is the spectral power a method adds over the truth: the sum over the 2-D frequency
bins of max(0, |F(method)|^2 - |F(truth)|^2), over the truth's total power (both images' covered
pixels, mean removed).  The texture's frequencies above the pixel Nyquist limit fold into false low
frequencies there, and the area average has (nearly) none.
"""
import time

import numpy as np

from ..matrix import look_at, ortho, perspective   # GLU's and glOrtho's matrices, in float64
from .mapping import (LinearMP, Plane, QuarterCylinder, ScreenMap, ViewProjection, backward_map, forward_map,
                      gl_map)
from .solid import SolidSpace

METHODS = ("point", "area", "forward", "gl nearest", "gl linear", "gl mipmap", "gl anisotropic")


def receding_plane(size):
    """A floor from z = 2 to z = -28 under a 60-degree perspective, the eye 0.5 above it."""
    mv = np.eye(4)
    mv[:3, 3] = (0, -0.5, -1.5)
    vp = ViewProjection(mv, perspective(60, size[0] / size[1], 0.1, 50), (0, 0) + tuple(size))
    return ScreenMap(vp, Plane((-4, 0, 2), (8, 0, 0), (0, 0, -30)), LinearMP(1, 0, 0, 0, 1, 0))


def quarter_cylinder(size):
    """Example 9.2's quarter cylinder (r = 1, h = 0.5) seen from outside."""
    vp = ViewProjection(look_at((3.0, 3.0, 1.0), (0.0, 0.0, 1.0), (0, 0, 1)),
                        perspective(45, size[0] / size[1], 0.5, 10), (0, 0) + tuple(size))
    return ScreenMap(vp, QuarterCylinder(1.0, 0.5), QuarterCylinder.MP)


def checkerboard(tiles=16):
    return SolidSpace.from_function(
        lambda p: ((np.floor(p[:, 0] * tiles) + np.floor(p[:, 1] * tiles)) % 2)[:, None], dims=2)


def rotated_checkerboard(tiles=100, degrees=20.0):
    """A checkerboard of ``tiles`` squares a side turned by ``degrees``: no edge lies along a pixel row."""
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))

    def squares(p):
        u, v = p[:, 0] * c - p[:, 1] * s, p[:, 0] * s + p[:, 1] * c
        return ((np.floor(u * tiles) + np.floor(v * tiles)) % 2)[:, None]
    return SolidSpace.from_function(squares, dims=2)


def stripes(count=24):
    return SolidSpace.from_function(lambda p: (np.floor(p[:, 1] * 2 * count) % 2)[:, None], dims=2)


def parallel_plane(size):
    """The receding plane's floor seen by a parallel (orthographic) view looking down onto it, a 4 x 4
    window of it: every row of pixels covers the same depth of the floor."""
    mv = look_at((0.0, 6.0, 0.0), (0.0, 0.0, -10.0), (0, 1, 0))     # 31 degrees down onto z = -10
    vp = ViewProjection(mv, ortho(-2.0, 2.0, -2.0, 2.0, 0.1, 60), (0, 0) + tuple(size))
    return ScreenMap(vp, Plane((-4, 0, 2), (8, 0, 0), (0, 0, -30)), LinearMP(1, 0, 0, 0, 1, 0))


SCENES = {"receding plane": receding_plane, "quarter cylinder": quarter_cylinder}
TEXTURES = {"checkerboard": checkerboard, "stripes": stripes}


def moire_energy(image, truth, covered):
    """The spectral power ``image`` adds over ``truth`` (see the module), on the covered pixels."""
    a = np.where(covered, image - image[covered].mean(), 0.0)
    b = np.where(covered, truth - truth[covered].mean(), 0.0)
    pa, pb = np.abs(np.fft.fft2(a)) ** 2, np.abs(np.fft.fft2(b)) ** 2
    return float(np.maximum(pa - pb, 0.0).sum() / max(pb.sum(), 1e-30))


def _run(method, texture, M, size, forward_texels):
    if method in ("point", "area"):
        kwargs = {"tolerance": 1 / 64, "max_samples": 8} if method == "area" else {}
        return backward_map(texture, M, size, method, **kwargs)[0]
    if method == "forward":
        return forward_map(texture, M, size, texels=forward_texels)[0]
    return gl_map(texture, M, size, method.split()[1], texels=256)[0]


def study(size=(64, 64), truth_samples=32, scenes=None, textures=None, methods=METHODS, forward_texels=128):
    """Rows of {scene, texture, method, mean, p99, moire, seconds}.  The GL methods need a current
    glcompat context of at least ``size``; forward mapping splats ``forward_texels`` per side."""
    rows = []
    for scene in scenes or SCENES:
        M = SCENES[scene](size)
        for name in textures or TEXTURES:
            texture = TEXTURES[name]()
            truth, coverage = backward_map(texture, M, size, "area", tolerance=1 / 512, max_samples=truth_samples)
            covered = coverage > 0.999
            for method in methods:
                start = time.perf_counter()
                image = _run(method, texture, M, size, forward_texels)
                seconds = time.perf_counter() - start
                error = np.abs(image[..., 0] - truth[..., 0])[covered]
                rows.append({"scene": scene, "texture": name, "method": method, "mean": float(error.mean()),
                             "p99": float(np.percentile(error, 99)),
                             "moire": moire_energy(image[..., 0], truth[..., 0], covered), "seconds": seconds})
    return rows


def table(rows):
    lines = ["| scene | texture | method | mean error | 99th pct | moire energy | time, ms |",
             "|---|---|---|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['scene']} | {r['texture']} | {r['method']} | {r['mean']:.4f} | {r['p99']:.3f} | "
                     f"{r['moire']:.3f} | {r['seconds'] * 1e3:.1f} |")
    return "\n".join(lines)


def _truth(texture, M, size, samples=32):
    return backward_map(texture, M, size, "area", tolerance=1 / 512, max_samples=samples)


def pre_versus_post(size=(64, 64), factors=(2, 4, 8), texture=None, truth_samples=32):
    """Exercise 9.7: pre-filtering (the texture filtered before it is sampled: GL's mipmap chain,
    anisotropic filtering, the area-averaged backward map) against post-filtering (the scene
    rendered with GL_NEAREST at k x k the resolution, then each k x k block averaged), on the
    receding checkerboard.  Rows of {method, k, mean, p99, seconds}; needs a current glcompat context
    of at least ``max(factors) * size``."""
    texture = texture or checkerboard()
    truth, coverage = _truth(texture, receding_plane(size), size, truth_samples)
    covered = coverage > 0.999
    w, h = size
    runs = [("pre: gl mipmap", 1, lambda: gl_map(texture, receding_plane(size), size, "mipmap")[0]),
            ("pre: gl anisotropic", 1, lambda: gl_map(texture, receding_plane(size), size, "anisotropic")[0]),
            ("pre: area backward map", 1, lambda: _run("area", texture, receding_plane(size), size, 0)),
            ("no filter: gl nearest", 1, lambda: gl_map(texture, receding_plane(size), size, "nearest")[0])]
    for k in factors:
        big = (w * k, h * k)
        runs.append((f"post: {k} x {k} gl nearest, box-averaged", k,
                     lambda k=k, big=big: gl_map(texture, receding_plane(big), big, "nearest")[0]
                     .reshape(h, k, w, k, -1).mean(axis=(1, 3))))
    rows = []
    for method, k, render in runs:
        start = time.perf_counter()
        image = render()
        seconds = time.perf_counter() - start
        error = np.abs(image[..., 0] - truth[..., 0])[covered]
        rows.append({"method": method, "k": k, "mean": float(error.mean()), "p99": float(np.percentile(error, 99)),
                     "seconds": seconds})
    return rows


def error_by_row(size=(64, 64), texture=None, truth_samples=16):
    """Exercise 9.10: point sampling's mean error against the area truth in each row of pixels (top
    first; NaN where no pixel of the row is covered), under the perspective view of the receding
    plane and under the parallel view of the same floor, by default with a fine, turned checkerboard.
    Returns {"perspective": (H,), "parallel": (H,)}."""
    texture = texture or rotated_checkerboard()
    out = {}
    for view, scene in (("perspective", receding_plane), ("parallel", parallel_plane)):
        M = scene(size)
        truth, coverage = _truth(texture, M, size, truth_samples)
        point, _ = backward_map(texture, M, size, "point")
        covered = coverage > 0.999
        error = np.where(covered, np.abs(point[..., 0] - truth[..., 0]), 0.0)
        count = covered.sum(axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            out[view] = np.where(count > 0, error.sum(axis=1) / count, np.nan)
    return out
