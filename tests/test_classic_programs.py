"""Classic PyOpenGL + GLUT programs, unchanged, frame by frame: ``python -m glcompat run`` against the
same program on the real PyOpenGL + freeglut + Mesa's GLX in an Xvfb display (freeglut_reference.py).
Frame i is the image at the i-th glutSwapBuffers (the end of the i-th display callback for a
GLUT_SINGLE window) on both sides, so an animated program must be at the same step in every frame.
A program's timer should wait 100 ms or more: freeglut runs a timer that is due before the window's
first display, so a shorter one can win that race on a loaded machine and put the reference a step
ahead (glut_textured_quads keeps 16 ms: test_glut_demos steps it at 60 frames a second)."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from conftest import BAR
from oracle import agreement
from xvfb import start as start_xvfb, stop as stop_xvfb

TESTS = Path(__file__).parent
PROGRAMS = sorted((TESTS / "programs").glob("glut_*.py"))
FRAMES = 3
# Programs whose frames are known to differ from freeglut's, with the measured agreement and the
# cause (none now: glut_redbook_texture_env differed until glcompat's GLUT windows kept their rows
# top first as Mesa keeps a window's, see tests/test_flip_y.py).
DIVERGENT = {}


@pytest.fixture(scope="module")
def display():
    import ctypes.util

    if ctypes.util.find_library("glut") is None:
        pytest.skip("freeglut is not installed (.ci/run installs libglut3.12 with apt-get)")
    proc, name = start_xvfb()
    yield name
    stop_xvfb(proc)


def _frames(folder):
    return {p.name: np.asarray(Image.open(p))[..., :3].copy() for p in sorted(Path(folder).glob("frame_*.png"))}


def reference_frames(program, frames, out, display):
    env = {k: v for k, v in os.environ.items() if k not in ("PYOPENGL_PLATFORM", "EGL_PLATFORM")}
    proc = subprocess.run([sys.executable, str(TESTS / "freeglut_reference.py"), str(program), "--frames", str(frames),
                           "--out", str(out)], capture_output=True, text=True, timeout=120,
                          env={**env, "DISPLAY": display}, cwd=program.parent)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return _frames(out)


def glcompat_frames(program, frames, out):
    proc = subprocess.run([sys.executable, "-m", "glcompat", "run", str(program), "--frames", str(frames),
                           "--out", str(out)], capture_output=True, text=True, timeout=120, cwd=program.parent)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return _frames(out)


def _case(program):
    reason = DIVERGENT.get(program.stem)
    return pytest.param(program, id=program.stem, marks=[pytest.mark.xfail(strict=True, reason=reason)] if reason else [])


@pytest.mark.parametrize("program", [_case(p) for p in PROGRAMS])
def test_frames_match_freeglut(display, program, tmp_path):
    expected = reference_frames(program, FRAMES, tmp_path / "freeglut", display)
    got = glcompat_frames(program, FRAMES, tmp_path / "glcompat")
    assert expected, "freeglut showed no frame"
    assert list(got) == list(expected)
    for name in expected:
        share, worst = agreement(got[name], expected[name])
        print(f"{program.stem} {name}: {share:.5f} of pixels within 1/255, max diff {worst}")
        assert share >= BAR, (name, share, worst)


def test_an_animated_program_differs_from_frame_to_frame(display, tmp_path):
    """The comparison above would pass for a program stuck on one frame; NeHe's lesson 4 turns its
    shapes every frame on both sides."""
    frames = reference_frames(TESTS / "programs" / "glut_nehe_idle.py", 2, tmp_path, display)
    first, second = frames.values()
    assert (np.abs(first.astype(int) - second).max(axis=2) > 10).mean() > 0.01
