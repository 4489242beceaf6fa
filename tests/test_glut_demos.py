"""GLUT, `python -m glcompat run`, real windows under Xvfb, the demos and the gallery."""
import inspect
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import glcompat
from glcompat import glut
from oracle import agreement
from conftest import BAR
import glut_stub
from xvfb import start as start_xvfb, stop as stop_xvfb

ROOT = Path(__file__).parent.parent
PROGRAMS = Path(__file__).parent / "programs"


def _run_cli(*args, env=None, timeout=120):
    return subprocess.run([sys.executable, "-m", "glcompat", *args], capture_output=True, text=True,
                          timeout=timeout, cwd=ROOT, env={**os.environ, **(env or {})})


@pytest.mark.parametrize("program,frames", [("glut_lit_scene.py", 3), ("glut_textured_quads.py", 4)])
def test_glut_program_runs_unchanged_and_matches_mesa(mesa, tmp_path, program, frames):
    proc = _run_cli("run", str(PROGRAMS / program), "--frames", str(frames), "--out", str(tmp_path))
    assert proc.returncode == 0, proc.stderr
    got = np.asarray(Image.open(tmp_path / f"frame_{frames - 1:04d}.png"))
    expected = glut_stub.render_on(mesa, PROGRAMS / program, frames, (120, 90))
    share, worst = agreement(got, expected)
    print(f"{program}: {share:.5f} of pixels within 1/255 of Mesa, max diff {worst}")
    assert share >= BAR


def test_unsupported_call_stops_the_program_naming_it(tmp_path):
    prog = tmp_path / "stipple.py"
    prog.write_text("from OpenGL.GL import *\nfrom OpenGL.GLUT import *\nglutInit()\nglutCreateWindow(b'x')\n"
                    "glPolygonStipple(bytes(128))\n")
    proc = _run_cli("run", str(prog))
    assert proc.returncode == 2
    assert "glPolygonStipple" in proc.stderr and "not emulated" in proc.stderr


@pytest.fixture
def headless_glut():
    glut.reset()
    glut.configure(frames=1, window=False)
    glut.options.out = None
    yield glut
    glut.reset()


def test_headless_loop_timers_and_callbacks(headless_glut):
    g = headless_glut
    events = []
    g.glutInit()
    g.glutInitWindowSize(32, 24)
    g.glutCreateWindow(b"t")
    g.glutDisplayFunc(lambda: events.append(("display", g.glutGet(g.GLUT_ELAPSED_TIME))))
    g.glutReshapeFunc(lambda w, h: events.append(("reshape", w, h)))
    g.glutVisibilityFunc(lambda s: events.append(("visible", s)))
    g.glutTimerFunc(40, lambda v: (events.append(("timer", v)), g.glutPostRedisplay()), 7)
    g.configure(frames=6)
    g.glutMainLoop()
    assert events[:3] == [("reshape", 32, 24), ("visible", g.GLUT_VISIBLE), ("display", 0)]
    assert ("timer", 7) in events and events[-1][0] == "display" and events[-1][1] >= 40
    assert g.glutGet(g.GLUT_WINDOW_WIDTH) == 32


def test_leave_main_loop_and_shapes(headless_glut, tmp_path):
    g = headless_glut
    g.glutInit()
    g.glutInitWindowSize(48, 48)
    g.glutCreateWindow(b"shapes")
    frames = []

    def display():
        from glcompat import gl
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(-2, 2, -2, 2, -3, 3)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        for x, y, shape in ((-1, 1, lambda: g.glutSolidSphere(0.6, 16, 12)), (1, 1, lambda: g.glutSolidCube(0.9)),
                            (-1, -1, lambda: g.glutSolidTorus(0.2, 0.5, 12, 16)),
                            (1, -1, lambda: g.glutSolidCone(0.6, 1.0, 16, 2))):
            gl.glPushMatrix()
            gl.glTranslatef(x, y, 0)
            gl.glRotatef(30, 1, 1, 0)
            shape()
            gl.glPopMatrix()
        frames.append(glcompat.current_context().read_pixels())
        g.glutLeaveMainLoop()
        g.glutPostRedisplay()
    g.glutDisplayFunc(display)
    g.configure(frames=10)
    g.glutMainLoop()
    assert len(frames) == 1                       # left after the first frame
    img = frames[0][..., :3].astype(int).sum(axis=2)
    for qy, qx in ((12, 12), (12, 36), (36, 12), (36, 36)):   # every quadrant holds a lit shape
        assert (img[qy - 8:qy + 8, qx - 8:qx + 8] > 60).mean() > 0.2, (qy, qx)


def draw_triangle(gl):
    """The frame both the window and the headless context draw."""
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0); gl.glVertex2f(-0.8, -0.7)
    gl.glColor3f(0, 1, 0); gl.glVertex2f(0.9, -0.6)
    gl.glColor3f(0, 0, 1); gl.glVertex2f(0.1, 0.85)
    gl.glEnd()


WINDOW_SCRIPT = inspect.getsource(draw_triangle) + r"""
import numpy as np, sys
import glcompat
from glcompat import gl, glut
glut.configure(window=True, seconds=0.5)
glut.glutInit()
glut.glutInitWindowSize(80, 60)
glut.glutCreateWindow(b"window test")
shots = []
def display():
    draw_triangle(gl)
    ctx = glcompat.current_context()
    ctx.present()
    shots.append(ctx.read_window())      # what the window shows, read back from it
    glut.glutSwapBuffers()
    glut.glutLeaveMainLoop()
glut.glutDisplayFunc(display)
glut.glutMainLoop()
np.save(sys.argv[1], shots[0])
"""


def test_real_window_under_xvfb_matches_headless(tmp_path):
    xvfb, display = start_xvfb("320x240x24")
    try:
        script = tmp_path / "window.py"
        script.write_text(WINDOW_SCRIPT)
        proc = subprocess.run([sys.executable, str(script), str(tmp_path / "shot.npy")], capture_output=True,
                              text=True, timeout=60, env={**os.environ, "DISPLAY": display,
                                   "PYTHONPATH": os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")]))},
                              cwd=ROOT)
        assert proc.returncode == 0, proc.stderr
        window = np.load(tmp_path / "shot.npy")
    finally:
        stop_xvfb(xvfb)
    with glcompat.create_context(80, 60) as ctx:
        draw_triangle(glcompat.gl)
        headless = ctx.read_pixels()
    share, worst = agreement(window[..., :3].copy(), headless[..., :3].copy())
    assert share >= BAR, (share, worst)


# --- demos and the gallery ---------------------------------------------------------------------------

def _demo(name):
    import importlib
    return importlib.import_module(f"glcompat.demos.{name}").DEMO


# (top row, left column) of each filter's 120 x 120 panel in a 360 x 240 render
FILTER_PANELS = {"GL_NEAREST": (0, 0), "GL_LINEAR": (0, 120), "GL_NEAREST_MIPMAP_NEAREST": (0, 240),
                 "GL_LINEAR_MIPMAP_LINEAR": (120, 0)}


def test_demo_texture_filters():
    """Near the eye every panel shows the checker's two colours; near the horizon the mipmapped
    panels average it into one colour, the checker's mean, where the others alias it."""
    img = _demo("texture_9_5").render((360, 240), frames=2)
    from demos.framework import checker   # importable once _demo has put the demos on the path
    assert len(np.unique(img.reshape(-1, 4), axis=0)) > 50
    average = checker(64, 8).reshape(-1, 3).mean(axis=0)
    for name, (y, x) in FILTER_PANELS.items():
        near = img[y + 95:y + 118, x + 30:x + 90, :3].reshape(-1, 3)
        assert (near[:, 2] > 150).mean() > 0.2 and (near.sum(axis=1) > 600).mean() > 0.1, name
        far = img[y + 16:y + 32, x + 52:x + 68, :3].reshape(-1, 3).astype(float)
        if "MIPMAP" in name:
            assert far.std(axis=0).max() < 2 and np.abs(far.mean(axis=0) - average).max() < 3, (name, far.mean(axis=0))
        else:
            assert far.std(axis=0).min() > 10, (name, far.std(axis=0))


def test_demo_environment_shows_the_box_walls():
    img = _demo("environment_9_6").render((320, 160), frames=1)
    right = img[:, 160:, :3].reshape(-1, 3)
    wall_colours = [(200, 80, 60), (60, 160, 90), (80, 90, 200)]
    hits = [np.all(np.abs(right.astype(int) - c) < 40, axis=1).mean() for c in wall_colours]
    assert sum(h > 0.005 for h in hits) >= 2, hits


def test_demo_blending_order_matters():
    img = _demo("blending_9_8").render((320, 160), frames=1)
    left, right = img[:, :160, :3].astype(int), img[:, 160:, :3].astype(int)
    assert (np.abs(left - right).max(axis=2) > 10).mean() > 0.02


def test_demo_fog_far_is_foggier():
    img = _demo("fog_9_9").render((480, 320), frames=1)
    panel = img[:160, :160, :3].astype(float)     # GL_LINEAR: fog colour (0.6, 0.65, 0.7)
    fog = np.array([153, 166, 178])
    orange = (panel[..., 0] - panel[..., 2]) > 40
    assert orange.any()
    rows = np.nonzero(orange.any(axis=1))[0]
    top, bottom = panel[rows[:5]][orange[rows[:5]]], panel[rows[-5:]][orange[rows[-5:]]]
    assert np.abs(top - fog).sum(axis=-1).mean() < np.abs(bottom - fog).sum(axis=-1).mean()


def _smoke_slope(panel):
    """How far right the smoke goes per row up (grey pixels: the sky is dark, the ground green and
    the chimney red), by least squares over the smoke's pixels."""
    rgb = panel[..., :3].astype(int)
    grey = (rgb.min(axis=2) > 70) & (np.ptp(rgb, axis=2) < 16)
    rows, cols = np.nonzero(grey)
    assert len(rows) > 100, "no smoke"
    return np.polyfit(-rows.astype(float), cols.astype(float), 1)[0]


def test_smoke_demo_rises_in_still_air_and_leans_in_the_wind():
    demo = _demo("smoke_9_12")
    img = demo.render((480, 160), frames=2)
    still, windy = _smoke_slope(img[:, :160]), _smoke_slope(img[:, 160:320])
    assert abs(still) < 0.3 and windy > 1.0, (still, windy)
    assert demo.stats["programs_compiled"] <= 6


def test_vapor_demo_trails_are_white_and_fade_into_the_sky():
    demo = _demo("vapor_9_13")
    img = demo.render((320, 160), frames=30)
    clear = img[:, :160, :3].astype(int)
    lift = clear[..., 0] - 76                               # the sky's red, 0.3; how much white covers it
    assert (lift > 100).mean() > 0.002                      # dense trail near the jet
    assert ((lift > 15) & (lift < 80)).mean() > 0.01        # and the faded, older part
    assert demo.stats["programs_compiled"] <= 6


def test_billboards_volume_demo_puffs_come_closer_to_the_volume_on_a_finer_grid():
    demo = _demo("billboards_volume")
    img = demo.render((288, 96), frames=1).astype(int)
    volume, coarse, fine = img[:, :96, 0], img[:, 96:192, 0], img[:, 192:, 0]
    assert volume.max() > 200 and volume.min() < 60              # a gas, and the background around it
    assert np.abs(fine - volume).mean() < np.abs(coarse - volume).mean()
    assert np.abs(fine - volume).mean() < 5


def test_gallery(tmp_path):
    proc = _run_cli("gallery", "--out", str(tmp_path), "--frames", "5", "--size", "240x160", timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    pngs = sorted(p.name for p in tmp_path.glob("*.png"))
    assert "contact_sheet.png" in pngs and len(pngs) >= 12
    assert "contact_sheet.png" in (tmp_path / "index.html").read_text()


def test_gallery_from_another_directory(tmp_path):
    # The demos come with the package (glcompat.demos), not from the current directory.
    proc = subprocess.run([sys.executable, "-m", "glcompat", "gallery", "--out", "out", "--frames", "2",
                           "--size", "96x64", "--only", "fog_9_9,chapter9_s9_8_blending"],
                          capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert sorted(p.name for p in (tmp_path / "out").glob("*.png")) == [
        "chapter9_s9_8_blending.png", "contact_sheet.png", "fog_9_9.png"]


def test_gallery_names_its_entries_when_one_is_unknown(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "glcompat", "gallery", "--out", "out", "--only", "fog"],
                          capture_output=True, text=True, timeout=60, cwd=tmp_path)
    assert proc.returncode == 2
    assert "no gallery entry fog; the entries are texture_9_5," in proc.stderr and "fog_9_9" in proc.stderr


def _runnable_demos():
    from glcompat.demos import DEMOS
    from glcompat.gallery import SNIPPETS

    return [f"demos/{name}.py" for name in DEMOS] + [f"demos/chapter9/{name}.py" for name in SNIPPETS]


@pytest.mark.parametrize("path", _runnable_demos())
@pytest.mark.parametrize("form", ["script", "module"])
def test_demo_runs_as_typed(path, form, tmp_path):
    """``python demos/fog_9_9.py ...`` and ``python -m demos.fog_9_9 ...`` from the repository's root."""
    target = [path] if form == "script" else ["-m", path[:-3].replace("/", ".")]
    size = ["--size", "64"] if "chapter9" in path else ["--size", "96x64", "--frames", "2"]
    out = tmp_path / "x.png"
    proc = subprocess.run([sys.executable, *target, "--out", str(out), *size], capture_output=True, text=True,
                          timeout=120, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "Traceback" not in proc.stderr, proc.stderr[-3000:]
    assert Image.open(out).size == ((64, 64) if "chapter9" in path else (96, 64))
