"""What `pip install .` gives: a wheel built from the repository holds the shader templates (top-level
shaders/) and the demos (top-level demos/) inside the package, and no developer tooling; unpacked away
from the repository, it renders and runs the gallery from any directory."""
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).parent.parent


def _package_dirs(folder, name):
    return {".".join((name, *init.parent.relative_to(folder).parts)) for init in folder.rglob("__init__.py")}


def test_pyproject_lists_every_package():
    # The packages are listed by hand (package-dir maps shaders/ and demos/ into glcompat), so a new
    # subpackage must be added there or it is missing from the wheel.
    tomllib = pytest.importorskip("tomllib")
    listed = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    on_disk = (_package_dirs(ROOT / "glcompat", "glcompat") | _package_dirs(ROOT / "shaders", "glcompat.shaders")
               | _package_dirs(ROOT / "demos", "glcompat.demos"))
    assert listed == on_disk


@pytest.fixture(scope="module")
def checkout(tmp_path_factory):
    """A copy of the repository's files (tracked and untracked, not ignored), as a fresh clone has them."""
    try:
        files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], cwd=ROOT, capture_output=True,
                               text=True, check=True).stdout.split()
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("needs the repository's git checkout to know its files")
    src = tmp_path_factory.mktemp("checkout")
    for name in files:
        if (ROOT / name).is_file():
            (src / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, src / name)
    return src


@pytest.fixture(scope="module")
def wheel(checkout, tmp_path_factory):
    """The wheel `pip install .` builds."""
    dist = tmp_path_factory.mktemp("dist")
    proc = subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(dist), str(checkout)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    (path,) = dist.glob("glcompat-*.whl")
    return path


def _installed(wheel, folder):
    """The environment of a process that finds the wheel's package as if pip had installed it."""
    zipfile.ZipFile(wheel).extractall(folder)
    return {**os.environ, "PYTHONPATH": str(folder)}


WHERE = "import glcompat.demos, glcompat.shaders; print(glcompat.__file__, glcompat.demos.__file__, " \
        "glcompat.shaders.__file__)"


def test_wheel_ships_shaders_and_demos_but_not_the_oracle(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for template in (ROOT / "shaders").glob("*.*"):
        assert f"glcompat/shaders/{template.name}" in names
    assert {"glcompat/demos/fog_9_9.py", "glcompat/demos/framework.py",
            "glcompat/demos/chapter9/s9_9_fog.py"} <= names
    assert not any(n.startswith("tests/") or n.endswith("/oracle.py") for n in names)


def test_installed_wheel_works_from_another_directory(wheel, tmp_path):
    site = tmp_path / "site"
    env = _installed(wheel, site)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    proc = subprocess.run([sys.executable, "-c", WHERE], capture_output=True, text=True, cwd=elsewhere, env=env)
    assert all(Path(p).is_relative_to(site) for p in proc.stdout.split()), proc   # not the repository's copy
    code = """
import glcompat
from glcompat.gl import *
with glcompat.create_context(32, 32) as ctx:
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0); glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(0, 1)
    glEnd()
    assert tuple(ctx.read_pixels()[24, 16]) == (255, 0, 0, 255)
"""
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, cwd=elsewhere,
                          env=env)
    assert proc.returncode == 0, proc.stderr[-3000:]
    proc = subprocess.run([sys.executable, "-m", "glcompat", "gallery", "--out", "gallery", "--size", "96x64",
                           "--frames", "2", "--only", "fog_9_9,chapter9_s9_9_fog"],
                          capture_output=True, text=True, timeout=120, cwd=elsewhere, env=env)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert (elsewhere / "gallery" / "fog_9_9.png").exists() and (elsewhere / "gallery" / "index.html").exists()


def test_checkout_ahead_of_the_installed_wheel(checkout, wheel, tmp_path):
    """`pip install .`, then the README's commands in the repository's root: there the checkout's
    glcompat/ comes first on sys.path, and finds shaders/ and demos/ beside it."""
    env = _installed(wheel, tmp_path / "site")
    proc = subprocess.run([sys.executable, "-c", WHERE], capture_output=True, text=True, cwd=checkout, env=env)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert all(Path(p).is_relative_to(checkout) for p in proc.stdout.split()), proc.stdout
    out = tmp_path / "out"
    for command in (["-m", "glcompat", "gallery", "--out", str(out), "--size", "96x64", "--frames", "2",
                     "--only", "fog_9_9"],
                    ["-m", "demos.fog_9_9", "--out", str(out / "module.png"), "--size", "96x64"],
                    ["demos/fog_9_9.py", "--out", str(out / "script.png"), "--size", "96x64"]):
        proc = subprocess.run([sys.executable, *command], capture_output=True, text=True, timeout=120, cwd=checkout,
                              env=env)
        assert proc.returncode == 0, (command, proc.stderr[-3000:])
    assert {"fog_9_9.png", "module.png", "script.png"} <= {p.name for p in out.iterdir()}
