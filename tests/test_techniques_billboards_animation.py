"""Animation export and ``python -m glcompat animate``: PNG sequences and animated GIF / WebP files
hold the demo's frames, and a demo's frame at a given time does not depend on the frame rate."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
from PIL import Image

from glcompat.animation import save_animation
from glcompat.demos import vapor_9_13

ROOT = Path(__file__).parent.parent


def _animate(*args):
    return subprocess.run([sys.executable, "-m", "glcompat", "animate", *args], capture_output=True, text=True,
                          timeout=120, cwd=ROOT, env=dict(os.environ))


def test_the_same_frame_at_10_and_at_20_frames_a_second():
    """Frame k at 10 fps and frame 2k at 20 fps show the same time: the trails (births by distance
    flown, closed-form motion) must be the same image, pixel for pixel."""
    slow = list(vapor_9_13.DEMO.frames((64, 48), 6, 1 / 10))
    fast = list(vapor_9_13.DEMO.frames((64, 48), 11, 1 / 20))
    for k in range(6):
        np.testing.assert_array_equal(slow[k], fast[2 * k], err_msg=f"t = {k / 10} s")
    assert not np.array_equal(slow[0], slow[5])          # it moves


def test_animate_writes_a_gif_and_a_png_sequence_of_the_demo(tmp_path):
    proc = _animate("vapor_9_13", "--seconds", "0.4", "--fps", "10", "--out", str(tmp_path / "jet.gif"),
                    "--size", "64x48")
    assert proc.returncode == 0, proc.stderr[-2000:]
    with Image.open(tmp_path / "jet.gif") as gif:
        assert (gif.n_frames, gif.size, gif.info["duration"]) == (4, (64, 48), 100)
    proc = _animate("vapor_9_13", "--seconds", "0.4", "--fps", "10", "--out", str(tmp_path / "seq"),
                    "--size", "64x48")
    assert proc.returncode == 0, proc.stderr[-2000:]
    expected = list(vapor_9_13.DEMO.frames((64, 48), 4, 1 / 10))
    for k in range(4):
        np.testing.assert_array_equal(np.asarray(Image.open(tmp_path / "seq" / f"frame_{k:04d}.png")), expected[k])


def test_webp_and_animated_png(tmp_path):
    frames = [np.full((8, 8, 4), v, np.uint8) for v in (0, 120, 240)]
    for name in ("a.webp", "a.png"):
        assert save_animation(iter(frames), tmp_path / name, fps=5) == 3
        with Image.open(tmp_path / name) as image:
            assert image.n_frames == 3


def test_bad_demo_or_file_says_what_was_expected(tmp_path):
    proc = _animate("smoke", "--out", str(tmp_path / "x.gif"))
    assert proc.returncode == 2 and "no demo 'smoke'; the demos are" in proc.stderr and "smoke_9_12" in proc.stderr
    proc = _animate("smoke_9_12", "--out", str(tmp_path / "x.mp4"))
    assert proc.returncode == 2 and "a file ending in .gif, .webp, .png" in proc.stderr
    proc = _animate("smoke_9_12", "--fps", "0", "--out", str(tmp_path / "x.gif"))
    assert proc.returncode == 2 and "must be > 0" in proc.stderr
