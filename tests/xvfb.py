"""A private X display for the tests that need one (real windows, the freeglut reference)."""
import os
import shutil
import subprocess

import pytest


def start(screen="640x480x24"):
    """(process, ":N"): an Xvfb on a free display; skips the test where Xvfb is missing."""
    if shutil.which("Xvfb") is None:
        pytest.skip("Xvfb is not installed (.ci/run installs it with apt-get)")
    read, write = os.pipe()   # Xvfb picks a free display and writes its number here when ready
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", screen, "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, pass_fds=(write,))
    os.close(write)
    with os.fdopen(read) as pipe:
        number = pipe.readline().strip()   # empty when Xvfb exits first
    if not number:
        proc.kill()
        pytest.skip("Xvfb did not start")
    return proc, ":" + number


def stop(proc):
    proc.terminate()
    proc.wait(timeout=10)
