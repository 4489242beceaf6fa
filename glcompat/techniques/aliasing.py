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

from ..matrix import look_at, perspective   # gluPerspective's and gluLookAt's matrices, in float64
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


def stripes(count=24):
    return SolidSpace.from_function(lambda p: (np.floor(p[:, 1] * 2 * count) % 2)[:, None], dims=2)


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
