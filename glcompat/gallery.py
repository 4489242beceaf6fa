"""The demo gallery: every demo and every chapter snippet rendered headless, a contact sheet and an
index.html.  Run from the repository root (the demos live in ``demos/`` beside the package)."""
import html
import importlib
import sys
from pathlib import Path

from PIL import Image, ImageDraw


def _entries():
    sys.path.insert(0, str(Path.cwd()))
    import demos
    from demos import chapter9  # noqa: F401

    for name in demos.DEMOS:
        module = importlib.import_module(f"demos.{name}")
        yield name, module.DEMO.title, lambda size, frames, m=module: _demo_image(m, size, frames)
    for name in ("s9_5_texture", "s9_5_mipmaps", "s9_6_sphere_map", "s9_8_blending", "s9_9_fog"):
        module = importlib.import_module(f"demos.chapter9.{name}")
        yield f"chapter9_{name}", f"chapter snippet {name[1:].replace('_', '.', 1)}", \
            lambda size, frames, m=module: m.render(min(size))


def _demo_image(module, size, frames):
    return module.DEMO.render(size, frames)


def render_gallery(out, size=(480, 320), frames=60):
    import warnings

    from tqdm import tqdm

    import glcompat

    out.mkdir(parents=True, exist_ok=True)
    entries = list(_entries())
    images = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", glcompat.BookModeWarning)
        for name, title, render in tqdm(entries, desc="gallery", unit="demo"):
            image = Image.fromarray(render(size, frames))
            image.save(out / f"{name}.png")
            images.append((name, title, image))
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
