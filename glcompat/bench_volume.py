"""``python -m glcompat.bench volume``: speed against error for the volume renderer (9.10) -- step
size, quadrature, shadow table against shadow rays, the early-termination threshold, and exercise
9.9's texture slices against ray marching -- on a lit, self-shadowing gas against the float64
reference, and on a constant slab against its closed form; writes volume.md and volume.png."""
import math
import time

import numpy as np

import glcompat
from glcompat import gl, glu
from .bench import pyplot, write_report
from .techniques.density import GLSLDensity
from .techniques.gas import Steam
from .techniques.slices import draw_slices
from .techniques.volume import Light, march, pixel_rays

LSB = 1.0 / 255
BOX = ((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0))
LIGHT = Light((0.6, 1.0, 0.4, 0.0), 6.0)
SCENE = dict(bounds=BOX, tau=4.0, lights=[LIGHT], phase=("hg", 0.3), ambient=0.4)


def timed(run, repeat):
    """(best seconds of ``repeat`` runs after one warm-up -- compiling, the shadow table --, result)."""
    result = run()
    best = math.inf
    for _ in range(repeat):
        start = time.perf_counter()
        result = run()
        best = min(best, time.perf_counter() - start)
    return best, result


def camera(width, height):
    gl.glViewport(0, 0, width, height)
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(40.0, width / height, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0, 0, -4.2)
    gl.glRotatef(20, 1, 0, 0)


def frame_rays(ctx, size):
    camera(*size)
    with ctx.custom_pass() as p:
        return pixel_rays(p.mvp, p.viewport)


def row(study, setting, seconds, got, reference, **extra):
    error = np.abs(np.clip(got, 0, 1) - np.clip(reference, 0, 1))
    return dict(study=study, setting=setting, ms=seconds * 1e3, max=error.max() / LSB, mean=error.mean() / LSB, **extra)


def marcher_rows(rays, gas, reference, repeat, fine):
    """The GPU marcher's settings against the reference image (brightness per pixel)."""
    o, d = rays
    rows = []

    def gpu(study, setting, **kw):
        settings = dict(SCENE, step=0.02, quadrature="exact", shadows="table", early_stop=0.01)
        settings.update(kw)
        seconds, (B, _T) = timed(lambda: march(o, d, gas, backend="gpu", **settings), repeat)
        rows.append(row(study, setting, seconds, B, reference))

    for step in fine["steps"]:
        for quadrature in ("riemann", "exact"):
            gpu("step, quadrature", f"du {step}, {quadrature}", step=step, quadrature=quadrature)
    gpu("shadows", "shadow rays, du 0.04", shadows="rays", step=0.04)
    for size in (8, 16, 32, 64):
        gpu("shadows", f"table {size}^3, du 0.02", table_size=size)
    for stop in (0.0, 0.01, 0.05, 0.2):
        gpu("early termination", f"early_stop {stop}", early_stop=stop)
    return rows


def slice_rows(ctx, size, gas, reference, repeat, counts):
    """Exercise 9.9 through the GL layer: the slab texture is built once per view (its time is shown
    apart), the frame is the slices drawn and blended."""
    rows = []
    for count in counts:
        camera(*size)
        start = time.perf_counter()
        name = draw_slices(gas, count=count, size=64, shadows="table", **SCENE)
        build = time.perf_counter() - start

        def draw():
            camera(*size)
            draw_slices(gas, count=count, size=64, shadows="table", texture=name, **SCENE)
            return ctx.read_pixels()[::-1, :, 0].reshape(-1) / 255.0
        seconds, image = timed(draw, repeat)
        gl.glDeleteTextures([name])
        rows.append(row("slices vs marching", f"{count} slices of 64^3 (texture built in {build:.1f} s)", seconds,
                        image, reference))
    return rows


def ratio_rows(rays, gas, repeat):
    """The GPU against the numpy reference at equal settings, timed in this run: each side's best
    time (the GPU's of three times as many runs: a frame of a few milliseconds on llvmpipe, which
    shares the two cores with everything else, varies by a third between runs)."""
    o, d = rays
    rows = []
    for label, kw in (("du 0.02, exact, table 32^3", dict(step=0.02, quadrature="exact", shadows="table")),
                      ("du 0.04, shadow rays", dict(step=0.04, quadrature="exact", shadows="rays"))):
        settings = dict(SCENE, **kw)
        t_gpu, (b_gpu, _) = timed(lambda: march(o, d, gas, backend="gpu", **settings), 3 * repeat)
        t_np, (b_np, _) = timed(lambda: march(o, d, gas, backend="numpy", **settings), repeat)
        rows.append(dict(setting=label, gpu_ms=t_gpu * 1e3, numpy_ms=t_np * 1e3, ratio=t_np / t_gpu,
                         agree=np.abs(b_gpu - b_np).max() / LSB))
    return rows


def slab_rows(repeat):
    """A constant slab lit from behind the eye, self-shadowing: B = (1 - e^{-2 tau rho L}) / (2 tau)."""
    slab = GLSLDensity("float density(vec3 p) { return 1.0; }", numpy=lambda p: np.ones(len(p)))
    n = 256
    o = np.column_stack([np.random.default_rng(0).uniform(-0.9, 0.9, (n, 2)), np.full(n, -3.0)])
    d = np.tile([0.0, 0.0, 1.0], (n, 1))
    tau = 2.0
    exact = (1 - math.exp(-2 * tau * 2.0)) / (2 * tau)
    rows = []
    for step in (0.2, 0.1, 0.05, 0.02):
        for quadrature in ("riemann", "exact"):
            for shadows in ("rays", "table"):
                kw = dict(bounds=BOX, tau=tau, step=step, lights=[Light((0, 0, -1, 0))], shadows=shadows,
                          quadrature=quadrature, early_stop=0.0, table_size=32)
                seconds, (B, _T) = timed(lambda: march(o, d, slab, backend="gpu", **kw), repeat)
                rows.append(row("closed form: slab", f"du {step}, {quadrature}, {shadows}", seconds, B,
                                np.full(n, exact)))
    return rows


def run(out, quick=False):
    size, repeat = ((24, 18), 1) if quick else ((96, 72), 3)
    fine = {"steps": (0.08, 0.04) if quick else (0.08, 0.04, 0.02), "reference_step": 0.04 if quick else 0.01,
            "slices": (32,) if quick else (32, 64, 128, 256)}
    gas = Steam(time=0.4)
    with glcompat.create_context(*size) as ctx:
        rays = frame_rays(ctx, size)
        start = time.perf_counter()
        reference, _T = march(*rays, gas, backend="numpy", step=fine["reference_step"], quadrature="exact",
                              shadows="rays", early_stop=0.0, **SCENE)
        reference_seconds = time.perf_counter() - start
        rows = marcher_rows(rays, gas, reference, repeat, fine)
        rows += slice_rows(ctx, size, gas, reference, repeat, fine["slices"])
        rows += slab_rows(repeat)
        ratios = ratio_rows(rays, gas, repeat)
        renderer = ctx.mgl.info["GL_RENDERER"]
    text = report(rows, ratios, size, renderer, fine["reference_step"], reference_seconds)
    write_report(out, "volume", text, plot, rows)
    return rows, ratios


def cheapest(rows, study_prefix=""):
    ok = [r for r in rows if r["max"] <= 1.0 and r["study"].startswith(study_prefix)]
    return min(ok, key=lambda r: r["ms"]) if ok else None


def report(rows, ratios, size, renderer, reference_step, reference_seconds):
    lines = [f"Volume rendering on {renderer}, {size[0]} x {size[1]} rays (one a pixel): steam lit by one light "
             f"(Henyey-Greenstein g = 0.3), self-shadowing, against the float64 reference (numpy, du "
             f"{reference_step}, exact quadrature, shadow rays, no early stop: {reference_seconds:.1f} s). "
             "Errors in 1/255 of the brightness, time per frame in ms (best of the runs after a warm-up):", "",
             "| study | setting | ms | max error | mean error |", "|---|---|---:|---:|---:|"]
    lines += [f"| {r['study']} | {r['setting']} | {r['ms']:.1f} | {r['max']:.2f} | {r['mean']:.3f} |" for r in rows]
    best = cheapest([r for r in rows if not r["study"].startswith("closed form")])
    lines.append("")
    lines.append("Least cost at a max error of 1/255 or less: " +
                 (f"{best['setting']} ({best['study']}), {best['ms']:.1f} ms." if best else "no setting reached it."))
    lines += ["", "GPU against the numpy reference at equal settings (same rays, same run):", "",
              "| setting | GPU ms | numpy ms | numpy / GPU | max difference, 1/255 |", "|---|---:|---:|---:|---:|"]
    lines += [f"| {r['setting']} | {r['gpu_ms']:.1f} | {r['numpy_ms']:.0f} | {r['ratio']:.1f}x | {r['agree']:.3f} |"
              for r in ratios]
    return "\n".join(lines)


def plot(rows, path):
    """Time per frame against the max error, a colour per study, the 1/255 goal as a line."""
    plt = pyplot()
    if plt is None:
        return False
    fig, ax = plt.subplots(figsize=(8, 5))
    for study in dict.fromkeys(r["study"] for r in rows):
        mine = [r for r in rows if r["study"] == study]
        ax.scatter([r["ms"] for r in mine], [max(r["max"], 1e-3) for r in mine], label=study)
    ax.axhline(1.0, color="grey", linestyle="--", linewidth=1)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("time per frame, ms")
    ax.set_ylabel("max error, 1/255")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return True
