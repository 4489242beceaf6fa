"""``python -m glcompat.bench mapping``: speed against error for every texture-mapping method of the
chapter (glcompat.techniques.aliasing), on the receding plane and the quarter cylinder with a
checkerboard and stripes, for pre- against post-filtering (Exercise 9.7), and for every intermediate
surface and strategy of two-part mapping (glcompat.techniques.twopart_study); writes mapping.md and,
with matplotlib (the report extra), mapping.png."""
import glcompat
from .bench import pyplot, write_report
from .techniques import aliasing, twopart_study


def run(out, quick=False):
    size, samples, texels = ((24, 24), 8, 32) if quick else ((64, 64), 32, 128)
    factors = (2, 4) if quick else (2, 4, 8)
    with glcompat.create_context(size[0] * max(factors), size[1] * max(factors)):
        rows = aliasing.study(size, truth_samples=samples, forward_texels=texels)
        filtering = aliasing.pre_versus_post(size, factors, truth_samples=samples)
        strategies = twopart_study.study((48, 48) if quick else (96, 96), (1, 2) if quick else (1, 2, 3))
    text = (f"Texture mapping at {size[0]} x {size[1]} pixels against an area-averaged truth of "
            f"{samples} x {samples} samples a pixel (errors in [0, 1] per pixel):\n\n" + aliasing.table(rows)
            + "\n\nPre-filtering against post-filtering (Exercise 9.7), the receding checkerboard:\n\n"
            + filtering_table(filtering)
            + "\n\nTwo-part mapping of an icosphere against the exact mapping of the sphere "
              "(texture coordinates' error in texels of a 256-texel texture):\n\n" + twopart_study.table(strategies))
    write_report(out, "mapping", text, plot, (rows, strategies))
    return rows + filtering + strategies


def filtering_table(rows):
    lines = ["| method | mean error | 99th pct | time, ms |", "|---|---:|---:|---:|"]
    lines += [f"| {r['method']} | {r['mean']:.4f} | {r['p99']:.3f} | {r['seconds'] * 1e3:.1f} |" for r in rows]
    return "\n".join(lines)


def plot(reports, path):
    """Time against mean error: one panel per aliasing scene (a marker per method and texture) and
    one for two-part mapping (a line per surface and strategy through the mesh subdivisions)."""
    plt = pyplot()
    if plt is None:
        return False
    rows, strategies = reports
    scenes = sorted({r["scene"] for r in rows})
    fig, axes = plt.subplots(1, len(scenes) + 1, figsize=(5 * (len(scenes) + 1), 4), squeeze=False)
    for ax, scene in zip(axes[0], scenes):
        for r in (r for r in rows if r["scene"] == scene):
            marker = "o" if r["texture"] == "checkerboard" else "s"
            ax.scatter(r["seconds"] * 1e3, r["mean"], marker=marker)
            ax.annotate(f"{r['method']} ({r['texture'][0]})", (r["seconds"] * 1e3, r["mean"]), fontsize=7)
        ax.set_xscale("log")
        ax.set_xlabel("time per frame, ms")
        ax.set_ylabel("mean error per pixel")
        ax.set_title(scene)
    ax = axes[0][-1]
    for key in sorted({(r["surface"], r["strategy"]) for r in strategies}):
        line = [r for r in strategies if (r["surface"], r["strategy"]) == key]
        ax.plot([(r["uv_seconds"] + r["frame_seconds"]) * 1e3 for r in line], [r["mean"] for r in line],
                marker="o", label=" / ".join(key))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("uv computation + frame, ms")
    ax.set_ylabel("mean error, texels")
    ax.set_title("two-part mapping (icosphere subdivisions 1..)")
    ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return True
