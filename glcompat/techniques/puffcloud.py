"""Billboards against volume rendering (9.12 against 9.10): the chapter's trade-off measured on one
density field, drawn by the ray marcher (glcompat.techniques.volume.march) and as a cloud of
billboard puffs.

    cloud = puff_cloud(SphericalGas(), BOUNDS, cells=16, tau=4.0)     # Particles, one per grid cell
    draw_puff_cloud(cloud, puff_texture(tent_puff()))                  # white puffs, blended
    opacity = volume_opacity(SphericalGas(), BOUNDS, 4.0, 0.01, modelview, projection, (w, h))

Both show the same model: white, self-lit gas over the background, a pixel's colour
1 - (1 - background) T with T the transmittance along its ray.  The marcher integrates
T = exp(-tau * integral of rho); the puffs sample rho at the centres of a cells^3 grid of spacing h,
each a tent-shaped billboard of edge 2h (the tents of neighbours sum to 1 across the view) with
opacity 1 - exp(-tau rho h), so blending them back to front multiplies the cells' transmittances.
"""
import numpy as np

from .billboards import BillboardStyle
from .density import as_density
from .particles import Particles

BOUNDS = ((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0))


def _box(bounds):
    lo, hi = (np.asarray(b, np.float64) for b in bounds)
    if lo.shape != (3,) or hi.shape != (3,) or not np.all(hi > lo):
        raise ValueError(f"bounds is ((x0, y0, z0), (x1, y1, z1)) with x1 > x0 ..., got {bounds!r}")
    return lo, hi


def puff_cloud(density, bounds, cells, tau, visible=1 / 512):
    """One billboard per cell of a cells^3 grid over ``bounds``: at the cell's centre, edge 2h (h
    the cell's size; a cubic box, so h is one number), opacity 1 - exp(-tau rho h) from the
    density at the centre; cells with less opacity than ``visible`` are left out."""
    lo, hi = _box(bounds)
    sizes = (hi - lo) / cells
    if not isinstance(cells, (int, np.integer)) or cells < 1 or not np.allclose(sizes, sizes[0]):
        raise ValueError(f"puff_cloud: cells an int >= 1 over a cubic box, got {cells!r} over {bounds!r}")
    h = float(sizes[0])
    axis = (np.arange(cells) + 0.5) / cells
    unit = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1).reshape(-1, 3)
    rho = np.clip(np.asarray(as_density(density)(unit), np.float64), 0.0, None)   # float64, the reference
    opacity = -np.expm1(-tau * rho * h)
    keep = opacity >= visible
    n = int(keep.sum())
    return Particles(lo + unit[keep] * (hi - lo), np.full(n, 2 * h), opacity[keep], np.zeros(n), np.zeros(n),
                     np.ones(n))


def draw_puff_cloud(cloud, texture, gl=None):
    """White billboards, blended back to front, facing the eye; returns how many."""
    return BillboardStyle(texture, (1.0, 1.0, 1.0, 1.0)).draw(cloud, gl=gl)


def camera_rays(modelview, projection, size):
    """(origins, directions) (W H, 3) of the rays through the pixel centres of a ``size`` = (W, H)
    viewport, top row first (as read_pixels gives the image): the eye and the unprojected far point."""
    width, height = size
    inverse = np.linalg.inv(np.asarray(projection, np.float64) @ np.asarray(modelview, np.float64))
    y, x = np.mgrid[0:height, 0:width]
    ndc_x = (x.ravel() + 0.5) / width * 2 - 1
    ndc_y = 1 - (y.ravel() + 0.5) / height * 2
    ends = []
    for z in (-1.0, 1.0):
        p = np.stack([ndc_x, ndc_y, np.full(ndc_x.shape, z), np.ones(ndc_x.shape)], axis=1) @ inverse.T
        ends.append(p[:, :3] / p[:, 3:])
    return ends[0], ends[1] - ends[0]


def volume_opacity(density, bounds, tau, step, modelview, projection, size, early_stop=1e-3, backend="gpu"):
    """1 - T per pixel (H, W), top row first: the ray marcher's transmittance from the near plane
    (march on the current context's GPU, or its float64 reference with backend="numpy")."""
    from .volume import march

    origins, directions = camera_rays(modelview, projection, size)
    _brightness, transmittance = march(origins, directions, density, bounds=bounds, tau=tau, step=step,
                                       early_stop=early_stop, backend=backend)
    return (1.0 - transmittance).reshape(size[1], size[0])


def over_background(opacity, background):
    """The 8-bit grey image of white gas of ``opacity`` over ``background`` (in [0, 1])."""
    return np.round((background + (1.0 - background) * np.asarray(opacity)) * 255).astype(np.uint8)


# --- the study: time per frame against the image's difference from a fine-step volume -------------

EYE, CENTRE = (0.8, 1.0, 3.2), (0.0, 0.0, 0.0)
BACKGROUND = 0.2


def _view(size):
    from glcompat.matrix import look_at, perspective

    return look_at(EYE, CENTRE, (0, 1, 0)), perspective(45.0, size[0] / size[1], 0.5, 20.0)


def _timed(fn, repeat):
    import time

    best, value = np.inf, None
    for _ in range(repeat):
        t = time.perf_counter()
        value = fn()
        best = min(best, time.perf_counter() - t)
    return best, value


def study(gas=None, size=(128, 128), cells=(8, 12, 16, 24, 32), steps=(0.2, 0.1, 0.05, 0.02), tau=4.0,
          truth_step=0.004, repeat=3):
    """Rows (method, setting, count, seconds a frame, build seconds, mean and 99th-percentile
    difference in 8-bit levels) for the marcher at each step and the puffs at each grid, against
    the marcher at ``truth_step``, on the current glcompat context (its size at least ``size``)."""
    from glcompat import gl
    from .gas import SphericalGas
    from .puffs import puff_texture, tent_puff

    gas = SphericalGas() if gas is None else gas
    modelview, projection = _view(size)
    truth = over_background(volume_opacity(gas, BOUNDS, tau, truth_step, modelview, projection, size), BACKGROUND)
    rows = []
    for step in steps:
        seconds, opacity = _timed(lambda: volume_opacity(gas, BOUNDS, tau, step, modelview, projection, size), repeat)
        rows.append(dict(method="volume", setting=f"step {step:g}", count=int(np.ceil(2 * np.sqrt(3) / step)),
                         seconds=seconds, build=0.0, **_stats(over_background(opacity, BACKGROUND), truth)))
    texture = puff_texture(tent_puff())
    gl.glViewport(0, 0, *size)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadMatrixd(projection.T)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadMatrixd(modelview.T)
    gl.glClearColor(BACKGROUND, BACKGROUND, BACKGROUND, 1.0)
    for n in cells:
        build, cloud = _timed(lambda: puff_cloud(gas, BOUNDS, n, tau), 1)

        def frame():
            gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
            draw_puff_cloud(cloud, texture)
            gl.glFinish()
        frame()
        seconds, _ = _timed(frame, repeat)
        image = glcompat_image(size)
        rows.append(dict(method="billboards", setting=f"{n}^3 grid", count=len(cloud), seconds=seconds, build=build,
                         **_stats(image, truth)))
    return rows


def _stats(image, truth):
    """The mean and 99th percentile of the absolute difference, in 8-bit levels."""
    d = np.abs(image.astype(np.int16) - truth.astype(np.int16))
    return {"mean": float(d.mean()), "p99": float(np.percentile(d, 99))}


def glcompat_image(size):
    """The red channel of the current glcompat framebuffer's lower-left ``size`` (top row first)."""
    import glcompat

    pixels = glcompat.current_context().read_pixels()
    return pixels[pixels.shape[0] - size[1]:, :size[0], 0]


def table(rows):
    lines = ["| method | setting | rays' steps / billboards | ms per frame | building the cloud, ms | "
             "mean difference | 99th percentile |", "|---|---|---:|---:|---:|---:|---:|"]
    for r in rows:
        build = f"{r['build'] * 1e3:,.0f}" if r["method"] == "billboards" else ""
        lines.append(f"| {r['method']} | {r['setting']} | {r['count']:,} | {r['seconds'] * 1e3:,.1f} | {build} | "
                     f"{r['mean']:.2f} | {r['p99']:.0f} |")
    return "\n".join(lines)
