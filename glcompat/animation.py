"""Animation export: a demo's frames to a PNG sequence or an animated GIF, WebP or PNG (Pillow),
with a tqdm progress bar; behind ``python -m glcompat animate DEMO --seconds S --fps F --out FILE``.

    frames = DEMO.frames((480, 320), count=90, dt=1 / 30)
    save_animation(frames, "smoke.gif", fps=30, count=90)
"""
from pathlib import Path

ANIMATED = {".gif": "GIF", ".webp": "WEBP", ".png": "PNG"}   # an animated .png is an APNG


def save_animation(images, out, fps, count=None):
    """Write ``images`` (an iterable of (H, W, 3 or 4) uint8 arrays, e.g. Demo.frames) to ``out``:
    a folder (a path without a suffix, or an existing directory) gets frame_0000.png ...; a .gif,
    .webp or .png file is one animated image at ``fps`` frames a second.  ``count`` sizes the
    progress bar.  Returns the number of frames written."""
    from tqdm import tqdm

    out = Path(out)
    fps = float(fps)
    if not fps > 0:
        raise ValueError(f"fps must be > 0, got {fps!r}")
    suffix = out.suffix.lower()
    if suffix and not out.is_dir() and suffix not in ANIMATED:
        raise ValueError(f"--out must be a folder (a PNG sequence) or a file ending in "
                         f"{', '.join(ANIMATED)}, got {str(out)!r}")
    bar = tqdm(images, total=count, desc=f"animate {out.name}", unit="frame")
    if not suffix or out.is_dir():
        return _png_sequence(bar, out)
    return _animated(bar, out, ANIMATED[suffix], fps)


def _png_sequence(images, folder):
    from PIL import Image

    folder.mkdir(parents=True, exist_ok=True)
    n = 0
    for n, image in enumerate(images, 1):
        Image.fromarray(image).save(folder / f"frame_{n - 1:04d}.png")
    return n


def _animated(images, path, fmt, fps):
    from PIL import Image

    # GIF keeps no alpha worth having and WebP/APNG keep it: the frames are opaque renders, so RGB
    frames = [Image.fromarray(image).convert("RGB") for image in images]
    if not frames:
        raise ValueError("no frames to write")
    path.parent.mkdir(parents=True, exist_ok=True)
    duration = round(1000 / fps)        # milliseconds a frame (GIF keeps hundredths of a second)
    frames[0].save(path, format=fmt, save_all=True, append_images=frames[1:], duration=duration, loop=0)
    return len(frames)


def _demo_frames(name, size, dt, start, stop):
    """A worker's share of an animation: frames start..stop-1 of demo ``name`` (drawing the ones
    before too, without reading them back, so that its state is what it is in one process)."""
    import importlib

    demo = importlib.import_module(f"glcompat.demos.{name}").DEMO
    return list(demo.frames(size, stop, dt, start=start))


def parallel_frames(name, size, count, dt, jobs):
    """All ``count`` frames of demo ``name``, rendered by ``jobs`` worker processes in contiguous
    shares, each with its own headless context; the same images as one process draws."""
    from concurrent.futures import ProcessPoolExecutor
    from multiprocessing import get_context

    bounds = [round(count * k / jobs) for k in range(jobs + 1)]
    shares = [(a, b) for a, b in zip(bounds, bounds[1:]) if b > a]
    with ProcessPoolExecutor(len(shares), mp_context=get_context("spawn")) as pool:
        parts = pool.map(_demo_frames, *zip(*[(name, size, dt, a, b) for a, b in shares]))
        for part in parts:
            yield from part


def animate_demo(name, seconds, fps, out, size=(480, 320), jobs=1):
    """Render demo ``name`` (one of glcompat.demos.DEMOS) for ``seconds`` at ``fps`` and save it;
    ``jobs`` > 1 renders in that many worker processes (see parallel_frames)."""
    import importlib

    from glcompat.demos import DEMOS

    if name not in DEMOS:
        raise ValueError(f"no demo {name!r}; the demos are {', '.join(DEMOS)}")
    if not (seconds > 0 and fps > 0):
        raise ValueError(f"--seconds and --fps must be > 0, got {seconds!r} and {fps!r}")
    if jobs < 1:
        raise ValueError(f"--jobs must be at least 1, got {jobs}")
    count = max(1, round(seconds * fps))
    if jobs > 1:
        return save_animation(parallel_frames(name, size, count, 1.0 / fps, min(jobs, count)), out, fps, count)
    demo = importlib.import_module(f"glcompat.demos.{name}").DEMO
    return save_animation(demo.frames(size, count, 1.0 / fps), out, fps, count)
