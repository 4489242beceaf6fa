"""``python -m glcompat.bench mapping``: speed against error for every texture-mapping method of the
chapter (glcompat.techniques.aliasing), on the receding plane and the quarter cylinder with a
checkerboard and stripes; writes mapping.md and, with matplotlib (the report extra), mapping.png."""
import glcompat
from .bench import pyplot, write_report
from .techniques import aliasing


def run(out, quick=False):
    size, samples, texels = ((24, 24), 8, 32) if quick else ((64, 64), 32, 128)
    with glcompat.create_context(*size):
        rows = aliasing.study(size, truth_samples=samples, forward_texels=texels)
    text = (f"Texture mapping at {size[0]} x {size[1]} pixels against an area-averaged truth of "
            f"{samples} x {samples} samples a pixel (errors in [0, 1] per pixel):\n\n" + aliasing.table(rows))
    write_report(out, "mapping", text, plot, rows)
    return rows


def plot(rows, path):
    """Time against mean error, one panel per scene, a marker per method and texture."""
    plt = pyplot()
    if plt is None:
        return False
    scenes = sorted({r["scene"] for r in rows})
    fig, axes = plt.subplots(1, len(scenes), figsize=(5 * len(scenes), 4), squeeze=False)
    for ax, scene in zip(axes[0], scenes):
        for r in (r for r in rows if r["scene"] == scene):
            marker = "o" if r["texture"] == "checkerboard" else "s"
            ax.scatter(r["seconds"] * 1e3, r["mean"], marker=marker)
            ax.annotate(f"{r['method']} ({r['texture'][0]})", (r["seconds"] * 1e3, r["mean"]), fontsize=7)
        ax.set_xscale("log")
        ax.set_xlabel("time per frame, ms")
        ax.set_ylabel("mean error per pixel")
        ax.set_title(scene)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return True
