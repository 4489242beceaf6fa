"""What the snippets share: a headless context in book mode, a camera, a texel array to map."""
import argparse
import warnings

import numpy as np

import glcompat
from glcompat import gl, glu


def solid_space(n, seed=1):
    """A discretized solid space to map, as 9.5 has it: rings of a wood-like pattern (RGB bytes)."""
    y, x = np.mgrid[0:n, 0:n] / n
    rings = np.sin(40 * np.hypot(x - 0.4, y - 0.55) + 3 * np.sin(7 * x)) * 0.5 + 0.5
    rgb = np.stack([0.55 + 0.35 * rings, 0.3 + 0.25 * rings, 0.1 + 0.1 * rings], axis=-1)
    return (rgb * 255).astype(np.uint8)


def context(size):
    glcompat.book_mode(True)
    ctx = glcompat.create_context(size, size)
    gl.glClearColor(0.15, 0.15, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    return ctx


def camera(eye=(0.0, 0.6, 3.0)):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(40.0, 1.0, 0.5, 40.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(*eye, 0, 0, 0, 0, 1, 0)


def finish(ctx):
    image = ctx.read_pixels()
    ctx.close()
    glcompat.book_mode(False)
    return image


def run_script(render, doc):
    parser = argparse.ArgumentParser(description=doc)
    parser.add_argument("--out", default=None)
    parser.add_argument("--size", type=int, default=256)
    args = parser.parse_args()
    with warnings.catch_warnings():
        warnings.simplefilter("always", glcompat.BookModeWarning)
        image = render(args.size)
    if args.out:
        from PIL import Image
        Image.fromarray(image).save(args.out)
        print(f"wrote {args.out}")
