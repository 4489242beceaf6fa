"""Benchmarks: glcompat against PyOpenGL on Mesa's compatibility profile, measured in the same run on
the same machine and reported as ratios.

    python -m glcompat.bench [all | textures | mapping | shading | bump | volume | billboards] [--quick] [--out DIR]
    python -m glcompat.bench report [--quick] [--jobs N] [--out DIR]

Needs the test extras (PyOpenGL as the baseline); writes DIR/benchmarks.md (DIR/textures.md for the
texture uploads alone) and, with matplotlib, a plot beside it.  ``report`` runs every benchmark and
writes one report with a section each (DIR defaults to docs/ there; see glcompat.bench_report).
"""
import argparse
import ctypes
import os
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np


def _best(fn, repeat):
    """The best of ``repeat`` timings of ``fn()`` in seconds (the least disturbed by the machine)."""
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


# --- the workloads, written once for either GL ------------------------------------------------------------

def immediate(g, n):
    g.glBegin(g.GL_TRIANGLES)
    for i in range(n):
        x = (i % 97) / 97.0
        g.glColor3f(x, 0.5, 1.0 - x)
        g.glTexCoord2f(x, 0.25)
        g.glVertex3f(x * 2 - 1, ((i * 7) % 89) / 44.5 - 1, 0.0)
    g.glEnd()
    g.glFinish()


def _empty_calls(n):
    def f(*args):
        return None
    for i in range(n):
        x = (i % 97) / 97.0
        f(x, 0.5, 1.0 - x)
        f(x, 0.25)
        f(x * 2 - 1, ((i * 7) % 89) / 44.5 - 1, 0.0)


def small_objects(g, textures, n=1000):
    g.glClear(g.GL_COLOR_BUFFER_BIT)
    g.glEnable(g.GL_TEXTURE_2D)
    for i in range(n):
        g.glPushMatrix()
        g.glTranslatef((i % 32) / 16.0 - 1.0, (i // 32) / 16.0 - 1.0, 0.0)
        g.glBindTexture(g.GL_TEXTURE_2D, int(textures[i % len(textures)]))
        g.glColor3f(1.0, i / n, 0.3)
        g.glBegin(g.GL_QUADS)
        g.glTexCoord2f(0, 0); g.glVertex2f(0, 0)
        g.glTexCoord2f(1, 0); g.glVertex2f(0.05, 0)
        g.glTexCoord2f(1, 1); g.glVertex2f(0.05, 0.05)
        g.glTexCoord2f(0, 1); g.glVertex2f(0, 0.05)
        g.glEnd()
        g.glPopMatrix()
    g.glFinish()


def make_textures(g, count=8):
    names = g.glGenTextures(count)
    for k, name in enumerate(np.atleast_1d(names)):
        g.glBindTexture(g.GL_TEXTURE_2D, int(name))
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR)
        img = np.full((4, 4, 3), 30 * k % 256, np.uint8)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 4, 4, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, img)
    return np.atleast_1d(names)


def big_mesh(subdivisions):
    import trimesh

    mesh = trimesh.creation.icosphere(subdivisions=subdivisions)
    vertices = np.ascontiguousarray(mesh.vertices, np.float32)
    normals = vertices / np.linalg.norm(vertices, axis=1, keepdims=True)   # a unit sphere's normals
    return vertices, np.ascontiguousarray(normals, np.float32), np.ascontiguousarray(mesh.faces, np.uint32).ravel()


def mesh_setup(g):
    g.glEnable(g.GL_DEPTH_TEST)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(-1.2, 1.2, -1.2, 1.2, -2, 2)
    g.glMatrixMode(g.GL_MODELVIEW)


def mesh_arrays(g, mesh):
    positions, normals, faces = mesh
    g.glEnableClientState(g.GL_VERTEX_ARRAY)
    g.glEnableClientState(g.GL_NORMAL_ARRAY)
    g.glVertexPointer(3, g.GL_FLOAT, 0, positions)
    g.glNormalPointer(g.GL_FLOAT, 0, normals)


def mesh_frame_arrays(g, mesh):
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glDrawElements(g.GL_TRIANGLES, len(mesh[2]), g.GL_UNSIGNED_INT, mesh[2])
    g.glFinish()


def mesh_buffers(g, mesh):
    """The mesh in buffer objects: positions then normals in one array buffer, the faces in an
    element buffer; the arrays point into them (offsets as PyOpenGL passes them)."""
    positions, normals, faces = mesh
    vbo, ebo = g.glGenBuffers(2)
    g.glBindBuffer(g.GL_ARRAY_BUFFER, vbo)
    data = np.concatenate([positions.ravel(), normals.ravel()])
    g.glBufferData(g.GL_ARRAY_BUFFER, data.nbytes, data, g.GL_STATIC_DRAW)
    g.glBindBuffer(g.GL_ELEMENT_ARRAY_BUFFER, ebo)
    g.glBufferData(g.GL_ELEMENT_ARRAY_BUFFER, faces.nbytes, faces, g.GL_STATIC_DRAW)
    g.glEnableClientState(g.GL_VERTEX_ARRAY)
    g.glEnableClientState(g.GL_NORMAL_ARRAY)
    g.glVertexPointer(3, g.GL_FLOAT, 0, ctypes.c_void_p(0))
    g.glNormalPointer(g.GL_FLOAT, 0, ctypes.c_void_p(positions.nbytes))
    return vbo, ebo


def mesh_frame_buffers(g, mesh):
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glDrawElements(g.GL_TRIANGLES, len(mesh[2]), g.GL_UNSIGNED_INT, ctypes.c_void_p(0))
    g.glFinish()


def mesh_unbind(g, buffers):
    g.glBindBuffer(g.GL_ARRAY_BUFFER, 0)
    g.glBindBuffer(g.GL_ELEMENT_ARRAY_BUFFER, 0)
    g.glDeleteBuffers(2, buffers)


def mesh_frame_list(g, name):
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glCallList(name)
    g.glFinish()


# --- the baseline: PyOpenGL on Mesa's compatibility profile -------------------------------------------

MISSING_PYOPENGL = ("python -m glcompat.bench measures PyOpenGL on Mesa's compatibility profile as its "
                    "baseline and needs the test extras: pip install 'glcompat[test]' "
                    "(in the repository: pip install -e '.[test]')")


def import_pyopengl():
    """PyOpenGL's EGL and GL modules on Mesa's surfaceless EGL; SystemExit saying what to install when
    PyOpenGL is missing."""
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    os.environ.setdefault("EGL_PLATFORM", "surfaceless")
    try:
        from OpenGL import EGL, GL
    except ImportError as exc:
        raise SystemExit(f"{MISSING_PYOPENGL}\n({exc})") from None
    return EGL, GL


class MesaBaseline:
    """Mesa's fixed-function GL through PyOpenGL, set up as the tests' oracle (tests/oracle.py) sets it
    up: a surfaceless EGL compatibility context per session, drawing into an RGBA8 + depth24/stencil8
    framebuffer object, as glcompat's own contexts do."""

    def __init__(self, EGL, GL):
        self.EGL, self.GL = EGL, GL
        self.display = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
        if not EGL.eglInitialize(self.display, None, None):
            raise RuntimeError("eglInitialize failed: Mesa's EGL is needed for the baseline")
        attrs = [EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
                 EGL.EGL_NONE]
        self.config = EGL.EGLConfig()
        n = EGL.EGLint()
        EGL.eglChooseConfig(self.display, (EGL.EGLint * len(attrs))(*attrs), ctypes.pointer(self.config), 1,
                            ctypes.pointer(n))
        EGL.eglBindAPI(EGL.EGL_OPENGL_API)

    @contextmanager
    def session(self, width, height):
        """A fresh context with its framebuffer, current inside the block."""
        EGL, GL = self.EGL, self.GL
        ctx = EGL.eglCreateContext(self.display, self.config, EGL.EGL_NO_CONTEXT, None)
        EGL.eglMakeCurrent(self.display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, ctx)
        try:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, GL.glGenFramebuffers(1))
            for rb, fmt, att in zip(GL.glGenRenderbuffers(2), (GL.GL_RGBA8, GL.GL_DEPTH24_STENCIL8),
                                    (GL.GL_COLOR_ATTACHMENT0, GL.GL_DEPTH_STENCIL_ATTACHMENT)):
                GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
                GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, fmt, width, height)
                GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, att, GL.GL_RENDERBUFFER, rb)
            GL.glViewport(0, 0, width, height)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
            yield
        finally:   # destroying the context frees its framebuffer
            EGL.eglMakeCurrent(self.display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT)
            EGL.eglDestroyContext(self.display, ctx)


# --- running both sides --------------------------------------------------------------------------------

def _accelerated():
    try:
        import OpenGL_accelerate  # noqa: F401
    except ImportError:
        return False
    return True


def run(quick=False):
    EGL, GL = import_pyopengl()
    import OpenGL

    import glcompat
    from glcompat import gl as cgl

    accelerated = _accelerated()
    baseline = MesaBaseline(EGL, GL)
    rows = []
    n_vertices = 30_000 if quick else 300_000
    repeat = 3 if quick else 5

    # 1. immediate mode
    with baseline.session(256, 256):
        immediate(GL, 1000)
        mesa = _best(lambda: immediate(GL, n_vertices), repeat)
    with glcompat.create_context(256, 256):
        immediate(cgl, 1000)
        ours = _best(lambda: immediate(cgl, n_vertices), repeat)
    empty = _best(lambda: _empty_calls(n_vertices), repeat)
    rows.append(("immediate mode, ns per vertex (glColor3f + glTexCoord2f + glVertex3f)",
                 mesa / n_vertices * 1e9, ours / n_vertices * 1e9, f"3 empty calls: {empty / n_vertices * 1e9:.0f} ns"))

    # 2. a million triangles from vertex arrays and from a display list
    mesh = big_mesh(6 if quick else 8)
    tris = len(mesh[2]) // 3
    results = {}
    for label, g, make in (("mesa", GL, lambda: baseline.session(512, 512)),
                           ("glcompat", cgl, lambda: glcompat.create_context(512, 512))):
        with make():
            mesh_setup(g)
            mesh_arrays(g, mesh)
            mesh_frame_arrays(g, mesh)
            arrays = _best(lambda: mesh_frame_arrays(g, mesh), repeat)
            name = g.glGenLists(1)
            t = time.perf_counter()
            g.glNewList(name, g.GL_COMPILE)
            g.glDrawElements(g.GL_TRIANGLES, len(mesh[2]), g.GL_UNSIGNED_INT, mesh[2])
            g.glEndList()
            compile_time = time.perf_counter() - t
            mesh_frame_list(g, name)
            listed = _best(lambda: mesh_frame_list(g, name), repeat)
            buffers = mesh_buffers(g, mesh)
            mesh_frame_buffers(g, mesh)
            bound = _best(lambda: mesh_frame_buffers(g, mesh), repeat)
            mesh_unbind(g, buffers)
            results[label] = (arrays, listed, compile_time, bound)
    rows.append((f"{tris:,} triangles from vertex arrays, ms per frame", results["mesa"][0] * 1e3,
                 results["glcompat"][0] * 1e3, ""))
    rows.append((f"{tris:,} triangles from buffer objects, ms per frame", results["mesa"][3] * 1e3,
                 results["glcompat"][3] * 1e3, ""))
    rows.append((f"{tris:,} triangles from a display list, ms per frame", results["mesa"][1] * 1e3,
                 results["glcompat"][1] * 1e3,
                 f"compile: Mesa {results['mesa'][2] * 1e3:.0f} ms, glcompat {results['glcompat'][2] * 1e3:.0f} ms"))

    # 3. 1000 small objects, each with its own matrix, colour and texture
    with baseline.session(256, 256):
        tex = make_textures(GL)
        small_objects(GL, tex)
        mesa = _best(lambda: small_objects(GL, tex), repeat)
    with glcompat.create_context(256, 256) as ctx:
        tex = make_textures(cgl)
        small_objects(cgl, tex)
        before = dict(ctx.stats)
        ours = _best(lambda: small_objects(cgl, tex), repeat)
        draws = (ctx.stats["draw_calls"] - before["draw_calls"]) / repeat
    rows.append(("1000 small objects (matrix, colour, texture each), ms per frame", mesa * 1e3, ours * 1e3,
                 f"{draws:.0f} draw calls a frame"))

    # 4. first frame and programs compiled
    for label, scene in first_frame_scenes():
        with glcompat.create_context(256, 256) as ctx:
            t = time.perf_counter()
            scene(cgl)
            ctx.read_pixels()
            first = time.perf_counter() - t
            st = ctx.stats
            hits = st["cache_hits"] / max(1, st["cache_hits"] + st["programs_compiled"])
            rows.append((f"first frame of {label}, ms (programs compiled: {st['programs_compiled']})",
                         float("nan"), first * 1e3, f"program cache hit rate {hits:.0%}"))

    # 5. chapter-style scenes and GLU quadrics against Mesa and libGLU
    from OpenGL import GLU

    from . import bench_scenes

    rows += bench_scenes.run(baseline, GL, GLU, quick)
    return rows, {"accelerated": accelerated, "pyopengl": OpenGL.__version__}


def first_frame_scenes():
    import math

    def quickstart(g):
        from glcompat import glu
        g.glMatrixMode(g.GL_PROJECTION)
        glu.gluPerspective(45, 1, 0.1, 10)
        g.glMatrixMode(g.GL_MODELVIEW)
        glu.gluLookAt(0, 0, 3, 0, 0, 0, 0, 1, 0)
        g.glBegin(g.GL_TRIANGLES)
        g.glColor3f(1, 0, 0); g.glVertex3f(-1, -0.8, 0)
        g.glColor3f(0, 1, 0); g.glVertex3f(1, -0.8, 0)
        g.glColor3f(0, 0, 1); g.glVertex3f(0, 0.9, 0)
        g.glEnd()

    def lit_fogged_textured(g):
        from glcompat import glu
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        g.glEnable(g.GL_FOG)
        make_textures(g, 1)
        g.glEnable(g.GL_TEXTURE_2D)
        q = glu.gluNewQuadric()
        glu.gluQuadricTexture(q, True)
        for i in range(3):
            g.glPushMatrix()
            g.glTranslatef(math.cos(i) * 0.5, 0, 0)
            glu.gluSphere(q, 0.3, 24, 16)
            g.glPopMatrix()
    return [("the quickstart triangle", quickstart), ("three lit, fogged, textured spheres", lit_fogged_textured)]


def table(rows, info):
    lines = ["| benchmark | Mesa (PyOpenGL) | glcompat | glcompat / Mesa | note |", "|---|---:|---:|---:|---|"]
    for name, mesa, ours, note in rows:
        ratio = "" if np.isnan(mesa) else f"{ours / mesa:.2f}"
        mesa_s = "" if np.isnan(mesa) else f"{mesa:,.1f}"
        lines.append(f"| {name} | {mesa_s} | {ours:,.1f} | {ratio} | {note} |")
    lines.append("")
    lines.append(f"PyOpenGL {info['pyopengl']}{' with' if info['accelerated'] else ' without'} "
                 "PyOpenGL-accelerate; lower is better; each figure the best of several runs.")
    return "\n".join(lines)


def pyplot():
    """matplotlib's pyplot on the Agg backend, or None without the report extra."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    return plt


def write_report(out, stem, text, plot, rows):
    """Print ``text``, write it to OUT/stem.md and, with matplotlib, plot(rows, OUT/stem.png)."""
    print(text)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / f"{stem}.md").write_text(text + "\n")
    if plot(rows, out / f"{stem}.png"):
        print(f"wrote {out / f'{stem}.md'} and {out / f'{stem}.png'}")


def plot(rows, path):
    plt = pyplot()
    if plt is None:
        return False
    named = [(n, m, o) for n, m, o, _ in rows if not np.isnan(m)]
    fig, ax = plt.subplots(figsize=(8, 0.6 + 0.5 * len(named)))
    ax.barh([n[:60] for n, _, _ in named], [o / m for _, m, o in named], color="#4a7")
    ax.axvline(1.0, color="k", lw=1)
    ax.set_xlabel("glcompat time / Mesa time (lower is better)")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return True


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("benchmark", nargs="?", default="all",
                        choices=("all", "textures", "mapping", "shading", "bump", "volume", "billboards", "report"),
                        help="all benchmarks against Mesa (the default), the texture uploads alone, the "
                             "texture-mapping, per-vertex/per-fragment shading, bump-mapping or volume renderer's "
                             "speed against error, smoke billboards, or the report of them all")
    parser.add_argument("--quick", action="store_true", help="smaller workloads (a smoke run)")
    parser.add_argument("--out", default=None, help="where to write (out/bench; docs for the report)")
    parser.add_argument("--jobs", type=int, default=1, help="report: sections run in this many worker processes")
    parser.add_argument("--sections", nargs="*", default=None, help="report: only these sections")
    args = parser.parse_args(argv)
    from . import bench_textures

    if args.benchmark == "report":
        from . import bench_report

        import_pyopengl()   # the GL section's baseline: say what to install before anything runs
        bench_report.report(args.out or "docs", args.quick, args.jobs, args.sections)
        return
    args.out = args.out or "out/bench"
    if args.benchmark in ("mapping", "shading", "bump", "volume", "billboards"):
        import importlib

        importlib.import_module(f".bench_{args.benchmark}", __package__).run(args.out, args.quick)
        return

    if args.benchmark == "textures":
        import_pyopengl()
        import OpenGL
        rows, info, stem = [], {"accelerated": _accelerated(), "pyopengl": OpenGL.__version__}, "textures"
    else:
        (rows, info), stem = run(args.quick), "benchmarks"
    rows += bench_textures.run(args.quick)
    write_report(args.out, stem, table(rows, info), plot, rows)


if __name__ == "__main__":
    main()
