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

import glut_stub
from conftest import BAR
from oracle import agreement
from xvfb import start as start_xvfb, stop as stop_xvfb

TESTS = Path(__file__).parent
PROGRAMS = sorted((TESTS / "programs").glob("glut_*.py"))
FRAMES = 3
# Programs whose frames are known to differ from freeglut's, with the measured agreement and the cause
# (test_a_divergent_program_matches_mesa_in_a_framebuffer_object checks that cause).
DIVERGENT = {
    "glut_redbook_texture_env": "0.9825, 0.9861, 0.9861 of pixels within 1/255 in frames 0-2: freeglut's window "
                                "is a window-system framebuffer, which Mesa rasterizes upside down (its FlipY), "
                                "glcompat draws into a framebuffer object; nearest-filtered texel edges that fall "
                                "on pixel centres (s, t = 0.25, 0.75 across a 70 x 50 pixel quad) round to the "
                                "other texel",
}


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


@pytest.mark.parametrize("name", sorted(DIVERGENT))
def test_a_divergent_program_matches_mesa_in_a_framebuffer_object(mesa, name, tmp_path):
    """What DIVERGENT says of the window: the first frame of each program listed there is Mesa's own,
    pixel for pixel, where Mesa draws it into a framebuffer object as glcompat does (through the
    GLUT of glut_stub)."""
    program = TESTS / "programs" / f"{name}.py"
    got = glcompat_frames(program, 1, tmp_path)["frame_0000.png"]
    expected = glut_stub.render_on(mesa, program, 1, got.shape[1::-1])[..., :3]
    assert agreement(got, expected) == (1.0, 0)


def test_an_animated_program_differs_from_frame_to_frame(display, tmp_path):
    """The comparison above would pass for a program stuck on one frame; NeHe's lesson 4 turns its
    shapes every frame on both sides."""
    frames = reference_frames(TESTS / "programs" / "glut_nehe_idle.py", 2, tmp_path, display)
    first, second = frames.values()
    assert (np.abs(first.astype(int) - second).max(axis=2) > 10).mean() > 0.01
