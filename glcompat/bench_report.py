"""``python -m glcompat.bench report``: every benchmark of the project in one report -- the GL layer
against PyOpenGL on Mesa, and each technique's sweep of speed against error -- written to
OUT/benchmarks.md (default docs/) with a table per section and, with matplotlib, a plot per section
of time against error: each point labelled with its setting, the Pareto front (the settings no
other is both faster and more accurate than) marked.  ``--jobs N`` runs the sections in N worker
processes, each with its own headless contexts (the sections' timings then share the machine).
"""
import datetime
import os
import platform
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path

import numpy as np


@dataclass
class Result:
    """A section's outcome: its markdown (the bench's own report), and its points of time against
    error, each (group, label, ms, error) -- one plot panel, with its Pareto front, per group."""
    key: str
    text: str = ""
    points: list = field(default_factory=list)
    error_label: str = "error"
    seconds: float = 0.0
    failure: str = ""
    figure: bytes = b""     # a section's own plot (PNG) where it has no error axis


def _read(out, stem):
    return (Path(out) / f"{stem}.md").read_text()


def gl_layer(out, quick):
    from . import bench, bench_textures

    rows, info = bench.run(quick)
    rows += bench_textures.run(quick)
    text = bench.table(rows, info)
    bench.plot(rows, Path(out) / "gl.png")   # ratios against Mesa: bars, no error axis
    return text, [], ""


def mapping(out, quick):
    from . import bench_mapping

    rows = bench_mapping.run(out, quick)
    points = []
    for r in rows:
        if "scene" in r:
            points.append((f"aliasing: {r['scene']}", f"{r['method']} ({r['texture'][0]})", r["seconds"] * 1e3, r["mean"]))
        elif "surface" in r:
            points.append((f"two-part mapping: {r['surface']}", f"{r['strategy']}, subdivision {r['subdivisions']}",
                           (r["uv_seconds"] + r["frame_seconds"]) * 1e3, r["mean"]))
        else:
            points.append(("pre- against post-filtering", r["method"], r["seconds"] * 1e3, r["mean"]))
    return _read(out, "mapping"), points, "mean error (per pixel in [0, 1]; two-part: texels)"


def shading(out, quick):
    from . import bench_shading

    rows = bench_shading.run(out, quick)
    points = [("fog", f"{r['study'][5:-1]}, {r['setting']}", r["ms"], r["mean"]) if r["study"].startswith("fog")
              else (r["study"], f"{r['method']}, {r['setting']}", r["ms"], r["mean"]) for r in rows]
    return _read(out, "shading"), points, "mean error (1/255; texgen: texels)"


def bump(out, quick):
    from . import bench_bump

    rows = bench_bump.run(out, quick)
    points = [(r["bump"], f"{r['method']}, {r['setting']}", r["ms"], r["mean"]) for r in rows]
    return _read(out, "bump"), points, "mean error, 1/255"


def volume(out, quick):
    from . import bench_volume

    rows, _ratios = bench_volume.run(out, quick)
    points = [("closed forms" if r["study"].startswith("closed form") else "steam", f"{r['study']}: {r['setting']}",
               r["ms"], r["max"]) for r in rows]
    return _read(out, "volume"), points, "max error, 1/255"


def billboards(out, quick):
    from . import bench_billboards

    _times, rows = bench_billboards.run(out, quick)
    points = [("the same gas as puffs and ray marched", f"{r['method']}: {r['setting']}", r["seconds"] * 1e3, r["mean"])
              for r in rows]
    return _read(out, "billboards"), points, "mean difference from the fine volume, 8-bit levels"


# key -> (title, function): every benchmark of the project, in the report's order
SECTIONS = {
    "gl": ("The GL layer against PyOpenGL on Mesa", gl_layer),
    "mapping": ("Texture filters and mapping methods (9.1-9.4, Exercises 9.5-9.7)", mapping),
    "shading": ("Per-vertex against per-fragment lighting, texgen and fog", shading),
    "bump": ("Bump mapping (9.7, Exercises 9.2-9.4)", bump),
    "volume": ("Volume rendering of gases (9.10-9.11)", volume),
    "billboards": ("Smoke billboards against volume rendering (9.12-9.13)", billboards),
}


def run_section(key, quick):
    """Run one section in this process (a worker's job): its Result, or its failure."""
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as out:
        try:
            text, points, error_label = SECTIONS[key][1](out, quick)
            failure = ""
        except ImportError as exc:   # a dependency of the section is not installed
            text, points, error_label, failure = "", [], "", f"missing: {exc}"
        own = Path(out) / f"{key}.png"
        figure = own.read_bytes() if own.exists() and not points else b""
    return Result(key, text, points, error_label, time.perf_counter() - start, failure, figure)


def pareto(points):
    """Indices of the points no other point beats in both time and error (ties kept)."""
    front = []
    for i, (_g, _l, ms, err) in enumerate(points):
        if not any(o_ms <= ms and o_err <= err and (o_ms < ms or o_err < err) for _g2, _l2, o_ms, o_err in points):
            front.append(i)
    return front


def machine():
    """What the report ran on."""
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next((ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name")), cpu)
    except OSError:
        pass
    renderer = "?"
    try:
        import glcompat

        with glcompat.create_context(8, 8) as ctx:
            renderer = ctx.mgl.info["GL_RENDERER"]
    except Exception as exc:   # the report still says what it can
        renderer = f"unavailable ({exc})"
    import moderngl

    try:
        import OpenGL
        pyopengl = OpenGL.__version__
    except ImportError:
        pyopengl = "not installed"
    return {"cpu": cpu, "cores": os.cpu_count(), "platform": platform.platform(), "python": platform.python_version(),
            "numpy": np.__version__, "moderngl": moderngl.__version__, "pyopengl": pyopengl, "renderer": renderer,
            "date": datetime.datetime.now().strftime("%Y-%m-%d %H:%M")}


def plot(result, path):
    """Time against error, a panel per group, each point labelled, the Pareto front joined."""
    from .bench import pyplot

    plt = pyplot()
    if plt is None or not result.points:
        return False
    groups = list(dict.fromkeys(p[0] for p in result.points))
    cols = min(3, len(groups))
    rows = (len(groups) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(5.5 * cols, 4.2 * rows), squeeze=False)
    for ax in axes.ravel()[len(groups):]:
        ax.axis("off")
    for ax, group in zip(axes.ravel(), groups):
        mine = [p for p in result.points if p[0] == group]
        ms = np.array([max(p[2], 1e-3) for p in mine])
        err = np.array([max(p[3], 1e-4) for p in mine])
        front = pareto(mine)
        ax.scatter(ms, err, color="#888", s=14, zorder=2)
        order = sorted(front, key=lambda i: ms[i])
        ax.plot(ms[order], err[order], color="#c33", marker="o", ms=6, lw=1.5, zorder=3, label="Pareto front")
        for (_, label, _, _), x, y in zip(mine, ms, err):
            ax.annotate(label, (x, y), fontsize=5.5, xytext=(2, 2), textcoords="offset points")
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(plt.NullFormatter())
        if err.max() / err.min() > 20:
            ax.set_yscale("log")
            ax.yaxis.set_minor_formatter(plt.NullFormatter())
        ax.set_title(group, fontsize=9)
        ax.set_xlabel("time, ms")
        ax.set_ylabel(result.error_label, fontsize=7)
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return True


def _summary(results):
    lines = ["| section | status | points | Pareto front (fastest to most accurate) | run time, s |",
             "|---|---|---:|---|---:|"]
    for key, (title, _fn) in SECTIONS.items():
        r = results[key]
        if r.failure:
            lines.append(f"| {title} | {r.failure} | | | |")
            continue
        front = []
        for group in dict.fromkeys(p[0] for p in r.points):
            mine = [p for p in r.points if p[0] == group]
            best = sorted((mine[i] for i in pareto(mine)), key=lambda p: p[2])
            front.append(f"{group}: " + " / ".join(p[1] for p in best[:4]) + (" ..." if len(best) > 4 else ""))
        status = "ratios against Mesa" if not r.points else "measured"
        lines.append(f"| {title} | {status} | {len(r.points)} | {'<br>'.join(front)} | {r.seconds:.0f} |")
    return "\n".join(lines)


def compose(results, info, quick, jobs):
    lines = ["# glcompat benchmarks", "",
             "Written by `python -m glcompat.bench report`" + (" --quick (small workloads: a smoke run)" if quick else "")
             + f" with {jobs} job{'s' if jobs > 1 else ''}" + (" (sections ran side by side and shared the machine's "
                                                                "cores)" if jobs > 1 else "") + ".", "",
             f"Machine: {info['cpu']}, {info['cores']} cores, {info['platform']}; GL: {info['renderer']}; Python "
             f"{info['python']}, numpy {info['numpy']}, moderngl {info['moderngl']}, PyOpenGL {info['pyopengl']}; "
             f"{info['date']}.", "",
             "Each technique's plot shows time against error for every setting measured, each point labelled, and "
             "the Pareto front -- the settings that no other is both faster and more accurate than -- in red.", "",
             "## Summary", "", _summary(results), ""]
    for key, (title, _fn) in SECTIONS.items():
        r = results[key]
        lines += [f"## {title}", ""]
        if r.failure:
            lines += [f"Not run: {r.failure}.", ""]
            continue
        lines += [r.text.strip(), ""]
        if (Path(info["out"]) / f"benchmarks_{key}.png").exists():
            lines += [f"![{title}](benchmarks_{key}.png)", ""]
    return "\n".join(lines)


def report(out="docs", quick=False, jobs=1, sections=None):
    """Run the sections (all by default), write OUT/benchmarks.md and OUT/benchmarks_<section>.png;
    the path of the markdown."""
    keys = list(sections or SECTIONS)
    unknown = [k for k in keys if k not in SECTIONS]
    if unknown:
        raise ValueError(f"unknown sections {unknown}; the sections are {list(SECTIONS)}")
    if jobs < 1:
        raise ValueError(f"jobs must be at least 1, got {jobs}")
    if jobs == 1:
        done = [run_section(k, quick) for k in keys]
    else:
        with ProcessPoolExecutor(jobs, mp_context=get_context("spawn")) as pool:
            done = list(pool.map(run_section, keys, [quick] * len(keys)))
    results = {r.key: r for r in done}
    for key in SECTIONS:
        results.setdefault(key, Result(key, failure="not selected in this run"))
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    info = dict(machine(), out=str(out))
    for key, r in results.items():
        if r.figure:
            (out / f"benchmarks_{key}.png").write_bytes(r.figure)
        else:
            plot(r, out / f"benchmarks_{key}.png")
    path = out / "benchmarks.md"
    path.write_text(compose(results, info, quick, jobs) + "\n")
    print(f"wrote {path}")
    return path
