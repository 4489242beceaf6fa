"""``python -m glcompat.bench billboards``: 10,000 live smoke billboards drawn every frame by the
billboard library (glcompat.techniques.billboards: quads built with numpy, one vertex-array draw)
against the same quads drawn by a Python loop of immediate-mode calls on glcompat, and against the
library's own calls on PyOpenGL with Mesa's compatibility profile, all in the same run; writes
billboards.md and, with matplotlib, billboards.png."""
import dataclasses
from pathlib import Path

import numpy as np

from .bench import MesaBaseline, _best, import_pyopengl, pyplot

SIZE = (256, 256)


def cloud(count, seed=5):
    """``count`` live puffs in a 3 x 2 x 2 box, of sizes 0.04-0.2, ages 0-4 s (a ParticleSystem)."""
    from .techniques.particles import Keyframes, ParticleSystem, over_life

    rng = np.random.default_rng(seed)
    system = ParticleSystem(count, 8.0, seed=seed, wind=(0.3, 0, 0), drag=0.5)
    system.size = Keyframes([0, 4], [0.04, 0.2])
    system.opacity = over_life(lambda f: 1 - f)
    births = np.sort(rng.uniform(-4, 0, count))
    system.spawn(births, rng.uniform((-1.5, -1, -1), (1.5, 1, 1), (count, 3)), rng.normal(0, 0.1, (count, 3)))
    system.advance(0.0)
    return system


def view(g):
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glTranslatef(0, 0, -5)
    g.glRotatef(20, 1, 0, 0)
    g.glEnable(g.GL_DEPTH_TEST)


def library_frame(g, system, style):
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    style.draw(system, gl=g)
    g.glFinish()


def immediate_frame(g, quads, style):
    """The same sorted quads, one glColor4f and four glTexCoord2f + glVertex3f each, from Python
    lists made beforehand (so the loop costs only its GL calls), under the same GL state."""
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glPushAttrib(g.GL_ENABLE_BIT | g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT | g.GL_TEXTURE_BIT)
    _state(g, style)
    g.glBegin(g.GL_QUADS)
    for color, corners in quads:
        g.glColor4f(*color)
        for (s, t), (x, y, z) in zip(((0, 0), (1, 0), (1, 1), (0, 1)), corners):
            g.glTexCoord2f(s, t)
            g.glVertex3f(x, y, z)
    g.glEnd()
    g.glPopAttrib()
    g.glFinish()


def immediate_quads(system, style, modelview):
    from .techniques.billboards import back_to_front, billboard_corners

    particles = system.particles()
    particles = particles.take(back_to_front(particles.position, modelview))
    corners = billboard_corners(particles, modelview, style.mode, style.axis).tolist()
    colors = [tuple(style.color[:3]) + (style.color[3] * a,) for a in particles.opacity.tolist()]
    return list(zip(colors, corners))


def _setup(g, count):
    from .techniques.billboards import current_modelview, smoke
    from .techniques.puffs import puff_texture, radial_puff

    view(g)
    style = smoke(puff_texture(radial_puff(32), gl=g))
    return cloud(count), style, current_modelview(g)


def old_demo_frame(g, puffs, style, modelview):
    """The demos' loop before this library (demos/particles.py's draw_billboards): a Python object
    per puff, sorted by its eye-space depth (the homogeneous position through the modelview, as it
    did; here farthest first, where it sorted nearest first), each quad's corners computed with
    numpy inside the loop, one glColor4f and four glTexCoord2f + glVertex3f each."""
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    right, up = modelview[0, :3], modelview[1, :3]
    g.glBegin(g.GL_QUADS)
    for p in sorted(puffs, key=lambda q: float((modelview @ np.append(q.position, 1))[2])):
        c, s = np.cos(p.angle), np.sin(p.angle)
        r, u = (right * c + up * s) * p.half, (up * c - right * s) * p.half
        g.glColor4f(*style.color[:3], style.color[3] * p.opacity)
        for (tx, ty), (a, b) in zip(((0, 0), (1, 0), (1, 1), (0, 1)), ((-1, -1), (1, -1), (1, 1), (-1, 1))):
            g.glTexCoord2f(tx, ty)
            g.glVertex3f(*(p.position + a * r + b * u))
    g.glEnd()
    g.glFinish()


class _Puff:
    __slots__ = ("position", "angle", "half", "opacity")

    def __init__(self, position, angle, half, opacity):
        self.position, self.angle, self.half, self.opacity = position, angle, half, opacity


def _viewports(g, frame, repeat):
    """(ms at the full size, ms at a 1 x 1 viewport: the same calls with no fill, the CPU side)."""
    full = _best(frame, repeat)
    g.glViewport(0, 0, 1, 1)
    tiny = _best(frame, repeat)
    g.glViewport(0, 0, *SIZE)
    return full, tiny


def measure(count, repeat, rounds=3):
    """Seconds per frame of each way of drawing, at the full size and at a 1 x 1 viewport: the best
    over ``rounds`` rounds of both GLs, taken in alternating order so that a change in the shared
    machine's load does not favour either."""
    EGL, GL = import_pyopengl()
    baseline = MesaBaseline(EGL, GL)
    best = {}
    for k in range(rounds):
        sides = [lambda: _glcompat_times(count, repeat), lambda: _mesa_times(baseline, GL, count, repeat)]
        for side in sides[::-1] if k % 2 else sides:
            for key, value in side().items():
                best[key] = tuple(min(a, b) for a, b in zip(best.get(key, value), value))
    return best


def _glcompat_times(count, repeat):
    import glcompat
    from glcompat import gl as cgl

    times = {}
    with glcompat.create_context(*SIZE):
        system, style, modelview = _setup(cgl, count)
        library_frame(cgl, system, style)
        times["library"] = _viewports(cgl, lambda: library_frame(cgl, system, style), repeat)
        soft = dataclasses.replace(style, soft=0.3)
        library_frame(cgl, system, soft)
        times["soft"] = _viewports(cgl, lambda: library_frame(cgl, system, soft), repeat)
        times["simulate"] = (_best(lambda: (system.advance(system.time + 1 / 60), system.particles()), repeat),) * 2
        quads = immediate_quads(system, style, modelview)
        times["immediate"] = _viewports(cgl, lambda: immediate_frame(cgl, quads, style), max(2, repeat // 3))
        p = system.particles()
        puffs = [_Puff(*args) for args in zip(p.position, p.angle, 0.5 * p.size, p.opacity)]
        _state(cgl, style)
        times["old demos"] = _viewports(cgl, lambda: old_demo_frame(cgl, puffs, style, modelview), 1)
    return times


def _mesa_times(baseline, GL, count, repeat):
    with baseline.session(*SIZE):
        system, style, _ = _setup(GL, count)
        library_frame(GL, system, style)
        return {"mesa": _viewports(GL, lambda: library_frame(GL, system, style), repeat)}


def _state(g, style):
    g.glEnable(g.GL_TEXTURE_2D)
    g.glBindTexture(g.GL_TEXTURE_2D, style.texture)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_MODULATE)
    g.glEnable(g.GL_BLEND)
    g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
    g.glDepthMask(g.GL_FALSE)


WAYS = [("library", "glcompat, the billboard library (numpy quads, one glDrawElements)"),
        ("soft", "glcompat, the library with soft particles (depth copy, distance pass, fragment_color hook)"),
        ("old demos", "glcompat, today's demos' loop (a Python object per puff, numpy per quad, immediate mode)"),
        ("immediate", "glcompat, the bare immediate-mode calls from prepared lists (glColor4f, 4 x glTexCoord2f + "
                      "glVertex3f)"),
        ("mesa", "PyOpenGL on Mesa, the library's own client-array calls"),
        ("simulate", "advancing the system 1/60 s and reading its active list (numpy, no GL)")]


def _against(key, t, k):
    if key in ("old demos", "immediate"):
        return f"{t[key][k] / t['library'][k]:.1f}x the library's time (goal: >= 20x)"
    if key == "soft":
        return f"+{(t[key][k] - t['library'][k]) * 1e3:.1f} ms"
    if key == "mesa":
        return f"glcompat / Mesa = {t['library'][k] / t[key][k]:.2f} (goal: <= 1)"
    return ""


def table(count, t):
    lines = [f"{count:,} live smoke billboards (textured, blended, sorted back to front), ms per frame (best of "
             f"several, over rounds that alternate the two GLs; each frame ends with glFinish), at {SIZE[0]} x {SIZE[1]} and at a 1 x 1 viewport (the same "
             "calls without the fill: what the CPU pays):", "",
             f"| drawing | {SIZE[0]} x {SIZE[1]} | against the library | 1 x 1 | against the library |",
             "|---|---:|---|---:|---|"]
    for key, name in WAYS:
        full, tiny = t[key]
        lines.append(f"| {name} | {full * 1e3:,.1f} | {_against(key, t, 0)} | {tiny * 1e3:,.1f} | {_against(key, t, 1)} |")
    return "\n".join(lines)


def against_volume(quick):
    """The chapter's trade-off: the same gas ray marched and as puffs (glcompat.techniques.puffcloud)."""
    import glcompat
    from .techniques import puffcloud

    size, cells, steps = ((48, 48), (6, 12), (0.2, 0.05)) if quick else ((128, 128), (8, 12, 16, 24, 32),
                                                                       (0.5, 0.2, 0.1, 0.05, 0.02))
    with glcompat.create_context(*size):
        rows = puffcloud.study(size=size, cells=cells, steps=steps, repeat=2 if quick else 3)
    text = (f"A SphericalGas (tau 4) at {size[0]} x {size[1]}, ray marched (shaders/volume.glsl) and as tent-shaped "
            "billboard puffs on a grid, against the marcher at step 0.004; differences in 8-bit levels of the "
            "grey image (white gas over 0.2 grey):\n\n" + puffcloud.table(rows))
    return rows, text


def run(out, quick=False):
    count, repeat, rounds = (2_000, 3, 1) if quick else (10_000, 10, 3)   # the best of many: a shared machine
    times = measure(count, repeat, rounds)
    rows, volume_text = against_volume(quick)
    text = table(count, times) + "\n\n" + volume_text
    print(text)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "billboards.md").write_text(text + "\n")
    if plot(times, out / "billboards.png", count) and plot_volume(rows, out / "billboards_volume.png"):
        print(f"wrote {out / 'billboards.md'}, {out / 'billboards.png'} and {out / 'billboards_volume.png'}")
    return times, rows


def plot_volume(rows, path):
    """Time per frame against the mean difference, the marcher's steps and the puffs' grids."""
    plt = pyplot()
    if plt is None:
        return False
    fig, ax = plt.subplots(figsize=(6, 4))
    for method, marker in (("volume", "o"), ("billboards", "s")):
        chosen = [r for r in rows if r["method"] == method]
        ax.plot([r["seconds"] * 1e3 for r in chosen], [r["mean"] for r in chosen], marker=marker, label=method)
        for r in chosen:
            ax.annotate(r["setting"], (r["seconds"] * 1e3, r["mean"]), fontsize=7)
    ax.set_xscale("log")
    ax.set_xlabel("ms per frame")
    ax.set_ylabel("mean difference from the fine volume (8-bit levels)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return True


def plot(times, path, count):
    plt = pyplot()
    if plt is None:
        return False
    keys = ("library", "old demos", "immediate", "mesa")
    labels = ["library\n(glcompat)", "old demos' loop\n(glcompat)", "bare immediate\n(glcompat)",
              "library calls\n(PyOpenGL, Mesa)"]
    fig, ax = plt.subplots(figsize=(7, 3.4))
    x = np.arange(len(keys))
    for k, (label, offset) in enumerate(((f"{SIZE[0]} x {SIZE[1]}", -0.2), ("1 x 1 viewport", 0.2))):
        ax.bar(x + offset, [times[key][k] * 1e3 for key in keys], width=0.4, label=label)
    ax.set_xticks(x, labels)
    ax.legend()
    ax.set_yscale("log")
    ax.set_ylabel("ms per frame (log)")
    ax.set_title(f"{count:,} smoke billboards a frame")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return True

