"""The demo gallery: every demo and every chapter snippet rendered headless, a contact sheet and an
index.html.  The demos are the repository's ``demos/``, installed with the package as
``glcompat.demos``, so the gallery runs from any directory."""
import html
import importlib

from PIL import Image, ImageDraw

SNIPPETS = ("s9_5_texture", "s9_5_mipmaps", "s9_6_sphere_map", "s9_8_blending", "s9_9_fog")


def entry_names():
    """The gallery's entries in order: the demos, then the chapter's snippets as chapter9_<name>."""
    from glcompat.demos import DEMOS

    return list(DEMOS) + [f"chapter9_{name}" for name in SNIPPETS]


def _entry(name):
    """(title, render(size, frames) -> image) of one entry."""
    if name.startswith("chapter9_"):
        snippet = name[len("chapter9_"):]
        module = importlib.import_module(f"glcompat.demos.chapter9.{snippet}")
        return f"chapter snippet {snippet[1:].replace('_', '.', 1)}", lambda size, frames: module.render(min(size))
    demo = importlib.import_module(f"glcompat.demos.{name}").DEMO
    return demo.title, demo.render


def render_entry(name, size, frames):
    """One entry's image (a worker's job with --jobs)."""
    import warnings

    import glcompat

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", glcompat.BookModeWarning)
        return _entry(name)[1](size, frames)


def render_gallery(out, size=(480, 320), frames=60, only=None, jobs=1):
    """Render the entries named in ``only`` (default: all of them) into the folder ``out``; ``jobs``
    worker processes (each with its own headless contexts) render them side by side."""
    import warnings

    from tqdm import tqdm

    import glcompat

    names = entry_names()
    unknown = sorted(set(only or ()) - set(names))
    if unknown:
        raise ValueError(f"no gallery entry {', '.join(unknown)}; the entries are {', '.join(names)}")
    if jobs < 1:
        raise ValueError(f"--jobs must be at least 1, got {jobs}")
    out.mkdir(parents=True, exist_ok=True)
    entries = [(name, *_entry(name)) for name in names if not only or name in only]
    images = []
    if jobs > 1:
        from concurrent.futures import ProcessPoolExecutor
        from multiprocessing import get_context

        pool = ProcessPoolExecutor(jobs, mp_context=get_context("spawn"))
        rendered = pool.map(render_entry, [n for n, _, _ in entries], [size] * len(entries), [frames] * len(entries))
    else:
        pool, rendered = None, (render_entry(n, size, frames) for n, _, _ in entries)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", glcompat.BookModeWarning)
        for (name, title, _render), pixels in tqdm(zip(entries, rendered), total=len(entries), desc="gallery",
                                                    unit="demo"):
            image = Image.fromarray(pixels)
            image.save(out / f"{name}.png")
            images.append((name, title, image))
    if pool is not None:
        pool.shutdown()
    sheet = contact_sheet(images)
    sheet.save(out / "contact_sheet.png")
    (out / "index.html").write_text(index_html(images))
    print(f"wrote {len(images)} images, {out / 'contact_sheet.png'} and {out / 'index.html'}")
    return images


def contact_sheet(images, columns=3, cell=(320, 240)):
    rows = -(-len(images) // columns)
    sheet = Image.new("RGB", (columns * cell[0], rows * (cell[1] + 18)), (24, 24, 28))
    draw = ImageDraw.Draw(sheet)
    for k, (_name, title, image) in enumerate(images):
        x, y = (k % columns) * cell[0], (k // columns) * (cell[1] + 18)
        thumb = image.convert("RGB")
        thumb.thumbnail(cell)
        sheet.paste(thumb, (x + (cell[0] - thumb.width) // 2, y))
        draw.text((x + 6, y + cell[1] + 3), title, fill=(220, 220, 220))
    return sheet


def index_html(images):
    cards = "\n".join(f'<figure><img src="{html.escape(n)}.png" alt="{html.escape(t)}">'
                      f"<figcaption>{html.escape(t)}</figcaption></figure>" for n, t, _ in images)
    return (f"<!doctype html><html><head><meta charset='utf-8'><title>glcompat gallery</title>"
            f"<style>body{{background:#18181c;color:#ddd;font-family:sans-serif}}figure{{display:inline-block;"
            f"margin:8px}}img{{max-width:480px}}</style></head><body><h1>glcompat gallery</h1>"
            f"<p><img src='contact_sheet.png' alt='contact sheet'></p>\n{cards}\n</body></html>\n")
