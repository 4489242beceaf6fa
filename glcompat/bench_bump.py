"""``python -m glcompat.bench bump``: speed against error for bump mapping (9.7).  One lit sphere with
analytic ripples, drawn per vertex (fixed-function lighting of CPU-bumped normals, analytic or
numeric derivatives, three mesh sizes), per fragment (the fragment_normal hook, height maps of
several resolutions) and with the DOT3 combiner; each image against the float64 ray-cast reference
of the analytic bump.  Times are per frame (clear, draw, read back), the median of several, with the
unbumped sphere's frame measured in the same run as the baseline; "prep" is the one-time CPU work
(normals, height or normal map).  The last column holds each image against the diffuse term alone
(no ambient, no highlight): DOT3's own accuracy.  Writes bump.md and, with matplotlib, bump.png."""
import dataclasses
import time

import numpy as np

import glcompat
from .bench import pyplot, write_report
from glcompat import gl, glu
from .techniques import bump_render as br
from .techniques.bump import BumpFunction, HeightMap, ParametricSurface
from .techniques.bump_dot3 import dot3_scene, normal_map, object_direction
from .techniques.lighting import GLScene, camera

SPHERE = ParametricSurface.sphere(1.0)


def ripples(periods, amplitude, numeric=False):
    """a sin(2 pi k u) sin(pi k v): k periods around the sphere, k / 2 from pole to pole."""
    w = 2 * np.pi * periods

    def d(u, v):
        return amplitude * np.sin(w * u) * np.sin(w / 2 * v)

    if numeric:
        return BumpFunction(d, name=f"{periods} ripples")
    return BumpFunction(d, lambda u, v: amplitude * w * np.cos(w * u) * np.sin(w / 2 * v),
                        lambda u, v: amplitude * w / 2 * np.sin(w * u) * np.cos(w / 2 * v), name=f"{periods} ripples")


# (periods, amplitude): bumps the coarse meshes resolve, and bumps finer than their vertices
BUMPS = ((6, 0.03), (24, 0.008))
LIGHT_EYE = (-0.5, 0.6, 1.0)
DIFFUSE = (0.8, 0.3, 0.2)


def scene():
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    camera(gl, glu, (0, -4, 1.2), lights=[(gl.GL_LIGHT0, LIGHT_EYE + (0.0,))])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, DIFFUSE + (1,))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 24)


def _frame_ms(ctx, draw, frames):
    times, image = [], None
    for _ in range(frames + 1):   # the first frame compiles: not counted
        start = time.perf_counter()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        draw()
        image = ctx.read_pixels()
        times.append(time.perf_counter() - start)
    return float(np.median(times[1:])) * 1e3, image


def _timed(f):
    start = time.perf_counter()
    value = f()
    return value, (time.perf_counter() - start) * 1e3


def _cases(bump, numeric, quick):
    """(method, setting, prep -> draw) per row; prep runs once, timed, and returns the frame's draw."""
    meshes = (32, 64) if quick else (32, 64, 128)
    texels = (32, 128) if quick else (32, 64, 128, 256, 512)
    fine = br.tessellate(SPHERE, 128, 64)
    cases = [("unbumped", "per-vertex lighting, 128 x 64 mesh", lambda: lambda: br.draw_vertex_bumped(fine, fine.normals))]
    for n in meshes:
        mesh = br.tessellate(SPHERE, 2 * n, n)
        for label, b in (("analytic", bump), ("numeric", numeric)):
            def prep(mesh=mesh, b=b):
                normals = SPHERE.bumped_normal(b, *mesh.uv.T)
                return lambda: br.draw_vertex_bumped(mesh, normals)
            cases.append(("per vertex", f"{label} derivatives, {2 * n} x {n} mesh", prep))
    for size in texels:
        def prep(size=size):
            height = br.HeightTexture(HeightMap.from_function(bump, (2 * size, size)))
            return lambda: br.draw_bumped(fine, height)
        cases.append(("per fragment", f"height map {2 * size} x {size}", prep))
    dot3_mesh = br.tessellate(SPHERE, 96, 48)
    for size in texels[-2:]:
        def prep(size=size):
            draw = dot3_scene(dot3_mesh, normal_map(SPHERE, bump, size), object_direction(LIGHT_EYE), DIFFUSE)
            return lambda: (gl.glDisable(gl.GL_LIGHTING), draw(gl, glu), gl.glEnable(gl.GL_LIGHTING))
        cases.append(("DOT3", f"normal map {size} x {size}, 96 x 48 mesh", prep))
    return cases


def diffuse_only(scene):
    """The same GLScene without ambient light or highlights: what DOT3 computes."""
    black = (0.0, 0.0, 0.0, 1.0)
    return dataclasses.replace(scene, model_ambient=black, lights=[dict(lt, ambient=black) for lt in scene.lights],
                               material=dict(scene.material, ambient=black, emission=black))


def _errors(image, expected, inner):
    e = np.abs(image[..., :3].astype(float) / 255 - expected[..., :3]).max(axis=2)[inner] * 255
    return float(e.mean()), float(np.percentile(e, 99))


def study(size=96, frames=5, quick=False):
    rows = []
    with glcompat.create_context(size, size) as ctx:
        scene()
        for periods, amplitude in BUMPS:
            rows += _sweep(ctx, size, frames, quick, ripples(periods, amplitude), ripples(periods, amplitude, True))
    return rows


def _sweep(ctx, size, frames, quick, bump, numeric):
    expected, hit = br.reference_image(SPHERE, bump, size, size)
    diffuse, _ = br.reference_image(SPHERE, bump, size, size, diffuse_only(GLScene.current()), specular=False)
    inner = hit.copy()
    for _ in range(2):   # inside the silhouette, where every mesh covers the sphere's pixels
        inner[1:-1, 1:-1] &= inner[:-2, 1:-1] & inner[2:, 1:-1] & inner[1:-1, :-2] & inner[1:-1, 2:]
    cases = _cases(bump, numeric, quick)
    _frame_ms(ctx, cases[0][2](), frames)   # warm the context up before the baseline is timed
    rows = []
    for method, setting, prep in cases:
        draw, prep_ms = _timed(prep)
        ms, image = _frame_ms(ctx, draw, frames)
        mean, p99 = _errors(image, expected, inner)
        rows.append(dict(bump=bump.name, method=method, setting=setting, prep_ms=prep_ms, ms=ms, mean=mean,
                         p99=p99, diffuse_mean=_errors(image, diffuse, inner)[0], ratio=ms / rows[0]["ms"] if rows else 1.0))
    return rows


def table(rows):
    lines = ["| bump | method | setting | prep, ms | ms per frame | x unbumped | mean error /255 | p99 error /255 "
             "| mean error /255, diffuse-only reference |", "|---|---|---|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['bump']} | {r['method']} | {r['setting']} | {r['prep_ms']:.0f} | {r['ms']:.1f} | {r['ratio']:.2f} | "
                     f"{r['mean']:.2f} | {r['p99']:.1f} | {r['diffuse_mean']:.1f} |")
    return "\n".join(lines)


def run(out, quick=False):
    size, frames = (48, 2) if quick else (96, 21)
    rows = study(size, frames, quick)
    text = (f"Bump mapping at {size} x {size} pixels against the float64 ray-cast reference of the analytic "
            f"ripples (error per pixel inside the silhouette):\n\n" + table(rows))
    write_report(out, "bump", text, plot, rows)
    return rows


def plot(rows, path):
    """Time per frame against mean error, a colour per method."""
    plt = pyplot()
    if plt is None:
        return False
    bumps = list(dict.fromkeys(r["bump"] for r in rows))
    fig, axes = plt.subplots(1, len(bumps), figsize=(6 * len(bumps), 4.5), squeeze=False)
    for ax, bump in zip(axes[0], bumps):
        for method in dict.fromkeys(r["method"] for r in rows):
            mine = [r for r in rows if r["method"] == method and r["bump"] == bump]
            ax.scatter([r["ms"] for r in mine], [r["mean"] for r in mine], label=method)
            for r in mine:
                ax.annotate(r["setting"].split(",")[0] if method != "per vertex" else r["setting"],
                            (r["ms"], r["mean"]), fontsize=6)
        ax.set_xlabel("time per frame, ms")
        ax.set_ylabel("mean error per pixel, /255")
        ax.set_yscale("log")
        ax.set_title(bump)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return True
