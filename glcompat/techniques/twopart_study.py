"""Two-part mapping's strategies measured (9.4): a triangulated sphere (trimesh icospheres of several
subdivisions) given texture coordinates by each intermediate surface and strategy, drawn through the
GL layer, against the same strategy applied exactly to the smooth sphere it approximates.

The drawn texture holds its own coordinates (texel (i, j) stores i and j in red and green), so the
image read back is the (s, t) the GL interpolated at each pixel, to 1/256.  The reference casts
each pixel's ray at the unit sphere in float64 and maps the hit point p by the strategy: along the
line from the centre (``"centroid"``), along the sphere's normal p (``"object normal"``), or to the
intermediate surface's point whose normal line passes through p (``"surface normal"``: the foot).
The error is in texels of a 256-texel texture: max(|ds| w, |dt|) per pixel, compared modulo 1 (as
the repeating texture shows them), with w = sin(latitude) on an intermediate sphere (an error in s near a pole moves the texture
little) and 1 otherwise.
"""
import time

import numpy as np

from ..matrix import look_at, perspective
from .mapping import ViewProjection
from .twopart import STRATEGIES, Box, Cylinder, Sphere, draw, two_part_uv

TEXELS = 256
SURFACES = {"sphere": lambda: Sphere(radius=1.25), "cylinder": lambda: Cylinder(radius=1.25, height=2.5),
            "box": lambda: Box(half=(1.25, 1.25, 1.25))}


def _view(size):
    return ViewProjection(look_at((3.0, 1.2, 1.4), (0, 0, 0), (0, 0, 1)), perspective(40, size[0] / size[1], 1, 10),
                          (0, 0) + tuple(size))


def coordinate_texture():
    """A TEXELS x TEXELS RGB texture, nearest-filtered and repeating, whose texel (i, j) is
    (i, j, 0): bound; returns its name."""
    from glcompat import gl

    i = np.arange(TEXELS, dtype=np.uint8)
    image = np.zeros((TEXELS, TEXELS, 3), np.uint8)
    image[..., 0], image[..., 1] = i[None, :], i[:, None]
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, TEXELS, TEXELS, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_NEAREST)
    return name


def reference_st(surface, strategy, size):
    """(H, W, 2) exact (s, t) of the strategy on the smooth unit sphere at each pixel centre, rows
    top first; NaN where the pixel misses the sphere or the strategy does not reach the surface."""
    from .mapping import quadratic_roots

    w, h = size
    xs, ys = np.meshgrid(np.arange(w) + 0.5, h - 1 - np.arange(h) + 0.5)
    window = np.stack([xs.ravel(), ys.ravel()], axis=1)
    vp = _view(size)
    near = vp.inverse(np.concatenate([window, np.zeros((len(window), 1))], axis=1))
    d = vp.inverse(np.concatenate([window, np.ones((len(window), 1))], axis=1)) - near
    roots = quadratic_roots((d * d).sum(1), 2 * (near * d).sum(1), (near * near).sum(1) - 1.0)
    with np.errstate(invalid="ignore"):
        t = np.where(roots[:, 0] >= 0, roots[:, 0], roots[:, 1])     # the nearer hit
    p = near + t[:, None] * d
    with np.errstate(invalid="ignore", divide="ignore"):
        if strategy == "surface normal":
            q = surface.foot(p)
        else:
            origin = np.zeros_like(p) if strategy == "centroid" else p
            q = origin + surface.ray(origin, p)[:, None] * p     # direction p: from the centre, or the normal
        st = surface.st(q)
    st[~np.isfinite(q).all(axis=1)] = np.nan
    return st.reshape(h, w, 2)


def drawn_st(result, size):
    """(H, W, 2) (s, t) the GL layer interpolated for ``result`` (a TwoPartUV), NaN off the mesh;
    needs a current glcompat context of at least ``size``.  Returns (st, seconds to draw)."""
    import glcompat
    from glcompat import gl

    ctx = glcompat.current_context()
    vp = _view(size)
    gl.glViewport(0, 0, *size)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadMatrixd(vp.projection.T)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadMatrixd(vp.modelview.T)
    name = coordinate_texture()
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    start = time.perf_counter()
    draw(result)
    gl.glFinish()
    seconds = time.perf_counter() - start
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glDeleteTextures([name])
    w, h = size
    image = ctx.read_pixels()[ctx.height - h:, :w].astype(np.float64)
    st = (image[..., :2] + 0.5) / TEXELS
    st[image[..., 3] == 0] = np.nan
    return st, seconds


def st_error(drawn, reference, surface):
    """Per-pixel error in texels (see the module) where both are finite.  Both are compared modulo
    1, as the repeating texture shows them (a cylinder's t runs past [0, 1] near its axis)."""
    d = np.abs(drawn - reference) % 1.0
    d = np.minimum(d, 1.0 - d)
    weight = np.sin(np.pi * reference[..., 1]) if isinstance(surface, Sphere) else 1.0
    error = np.maximum(d[..., 0] * weight, d[..., 1]) * TEXELS
    return error[np.isfinite(error)]


def study(size=(96, 96), subdivisions=(1, 2, 3), surfaces=None, strategies=STRATEGIES):
    """Rows of {surface, strategy, subdivisions, mean, p99, missed, uv_seconds, frame_seconds}; needs
    a current glcompat context of at least ``size``."""
    import trimesh

    rows = []
    for surface_name in surfaces or SURFACES:
        surface = SURFACES[surface_name]()
        for strategy in strategies:
            reference = reference_st(surface, strategy, size)
            for level in subdivisions:
                mesh = trimesh.creation.icosphere(level, 1.0)
                start = time.perf_counter()
                result = two_part_uv(mesh, surface, strategy)
                uv_seconds = time.perf_counter() - start
                drawn, frame_seconds = drawn_st(result, size)
                error = st_error(drawn, reference, surface)
                rows.append({"surface": surface_name, "strategy": strategy, "subdivisions": level,
                             "mean": float(error.mean()), "p99": float(np.percentile(error, 99)),
                             "missed": len(result.missed), "uv_seconds": uv_seconds,
                             "frame_seconds": frame_seconds})
    return rows


def table(rows):
    lines = ["| surface | strategy | icosphere subdivisions | mean error, texels | 99th pct | missed vertices | "
             "uv time, ms | frame, ms |", "|---|---|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['surface']} | {r['strategy']} | {r['subdivisions']} | {r['mean']:.2f} | {r['p99']:.1f} | "
                     f"{r['missed']} | {r['uv_seconds'] * 1e3:.1f} | {r['frame_seconds'] * 1e3:.1f} |")
    return "\n".join(lines)
