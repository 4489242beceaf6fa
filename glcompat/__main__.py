"""python -m glcompat: run a PyOpenGL + GLUT program on glcompat, or render the demo gallery.

    python -m glcompat run PROGRAM.py [--frames N] [--out DIR] [--window]
    python -m glcompat gallery --out DIR [--size WxH] [--frames N] [--only NAME,...] [--jobs N]
    python -m glcompat animate DEMO --seconds S --fps F --out FILE [--size WxH] [--jobs N]
        (FILE: a .gif, .webp or .png animation, or a folder for a PNG sequence)
"""
import argparse
import runpy
import sys
from pathlib import Path


def run_program(args):
    import random

    import numpy as np

    from . import glut, shim

    random.seed(0)          # programs that scatter things at random draw the same each run
    np.random.seed(0)
    shim.install()
    glut.configure(frames=args.frames, out=args.out, window=args.window, seconds=args.seconds)
    sys.argv = [args.program] + args.args
    sys.path.insert(0, str(Path(args.program).resolve().parent))
    try:
        runpy.run_path(args.program, run_name="__main__")
    except NotImplementedError as exc:
        print(f"glcompat: {exc}", file=sys.stderr)
        return 2
    except SystemExit as exc:  # GLUT programs often sys.exit from a key callback
        return exc.code or 0
    return 0


def gallery(args):
    from .gallery import render_gallery

    only = args.only.split(",") if args.only else None
    try:
        render_gallery(Path(args.out), size=tuple(int(v) for v in args.size.split("x")), frames=args.frames,
                       only=only, jobs=args.jobs)
    except ValueError as exc:
        print(f"glcompat gallery: {exc}", file=sys.stderr)
        return 2
    return 0


def animate(args):
    from .animation import animate_demo

    try:
        n = animate_demo(args.demo, args.seconds, args.fps, args.out, size=tuple(int(v) for v in args.size.split("x")),
                         jobs=args.jobs)
    except ValueError as exc:
        print(f"glcompat animate: {exc}", file=sys.stderr)
        return 2
    print(f"wrote {n} frames to {args.out}")
    return 0


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m glcompat", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run a PyOpenGL + GLUT program unchanged")
    run.add_argument("program")
    run.add_argument("--frames", type=int, default=1, help="headless: frames to draw (default 1)")
    run.add_argument("--out", help="headless: save the frames as PNGs in this folder")
    run.add_argument("--window", action="store_true", help="open real windows (needs a display)")
    run.add_argument("--seconds", type=float, help="windows: stop after this long")
    gal = sub.add_parser("gallery", help="render every demo headless: PNGs, a contact sheet, index.html")
    gal.add_argument("--out", default="gallery")
    gal.add_argument("--size", default="480x320")
    gal.add_argument("--frames", type=int, default=60)
    gal.add_argument("--only", help="comma-separated entries to render (default: all), "
                                    "e.g. fog_9_9,chapter9_s9_9_fog")
    gal.add_argument("--jobs", type=int, default=1, help="worker processes rendering side by side")
    ani = sub.add_parser("animate", help="render a demo's animation: a GIF, WebP or PNG, or a PNG sequence")
    ani.add_argument("demo", help="a demo's name, e.g. smoke_9_12")
    ani.add_argument("--seconds", type=float, default=3.0)
    ani.add_argument("--fps", type=float, default=30.0)
    ani.add_argument("--out", required=True, help="FILE.gif / FILE.webp / FILE.png, or a folder")
    ani.add_argument("--size", default="480x320")
    ani.add_argument("--jobs", type=int, default=1, help="worker processes, each rendering a share of the frames")
    args, extra = parser.parse_known_args(argv)   # what glcompat does not know goes to the program
    if extra and args.command != "run":
        parser.error(f"unrecognized arguments: {' '.join(extra)}")
    args.args = extra
    return {"run": run_program, "gallery": gallery, "animate": animate}[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
