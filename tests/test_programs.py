"""PyOpenGL programs written the usual way run unchanged on glcompat and draw what Mesa draws."""
import importlib.util
import sys
from pathlib import Path

import pytest

import glcompat
import glcompat.shim
from oracle import agreement
from conftest import BAR

# The GLUT programs (glut_*.py) run through `python -m glcompat run`, see test_glut_demos.
PROGRAMS = sorted(p for p in (Path(__file__).parent / "programs").glob("*.py") if not p.name.startswith("glut_"))


def _load(path, name):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _with_glcompat_imports(path):
    """Import the program with OpenGL.* resolved to glcompat, then put real PyOpenGL back."""
    saved = {k: sys.modules[k] for k in ("OpenGL", "OpenGL.GL", "OpenGL.GLU") if k in sys.modules}
    glcompat.shim.install()
    try:
        return _load(path, f"glcompat_{path.stem}")
    finally:
        glcompat.shim.uninstall()
        sys.modules.update(saved)


@pytest.mark.parametrize("path", PROGRAMS, ids=[p.stem for p in PROGRAMS])
def test_program_runs_unchanged(mesa, path):
    real = _load(path, f"mesa_{path.stem}")
    assert real.glBegin.__module__.startswith("OpenGL")
    expected, _ = mesa.render(lambda gl, glu: real.main(96, 72), 96, 72)
    ported = _with_glcompat_imports(path)
    assert ported.glBegin is glcompat.gl.glBegin
    with glcompat.create_context(96, 72) as ctx:
        ported.main(96, 72)
        got = ctx.read_pixels()
    share, worst = agreement(got, expected)
    print(f"{path.stem}: {share:.5f} of pixels within 1/255, max diff {worst}")
    assert expected.any()
    assert share >= BAR, (share, worst)
