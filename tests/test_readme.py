"""Every ```python block of README.md runs as a reader would paste it: on the installed package, each in
its own interpreter, in an empty temporary directory that holds the files the block reads (made here).
A block fails when it raises or prints a traceback to stderr (a library logging a caught exception
with its traceback counts: that is how trimesh reported a missing scipy).

A block that cannot run headless is marked in the README, on the line before its fence, with
``<!-- readme-test: skip, REASON -->``."""
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).parent.parent
SKIP = re.compile(r"<!--\s*readme-test:\s*skip,?\s*(.*?)\s*-->")


def python_blocks(text):
    """(line number of the fence, code, the skip reason or None) for each ```python block of ``text``."""
    blocks, lines = [], text.splitlines()
    k = 0
    while k < len(lines):
        if lines[k].strip() == "```python":
            end = next(j for j in range(k + 1, len(lines)) if lines[j].strip() == "```")
            mark = SKIP.search(lines[k - 1]) if k else None
            blocks.append((k + 1, "\n".join(lines[k + 1:end]) + "\n", mark.group(1) if mark else None))
            k = end
        k += 1
    return blocks


def provide_files(code, folder):
    """The input files a block names, so that it runs instead of being skipped."""
    if "model.glb" in code:
        import trimesh

        scene = trimesh.Scene([trimesh.creation.icosphere(subdivisions=2),
                               trimesh.creation.box(extents=(0.6, 0.6, 0.6), transform=trimesh.transformations
                                                    .translation_matrix((1.2, 0.0, 0.0)))])
        scene.export(folder / "model.glb")


BLOCKS = python_blocks((ROOT / "README.md").read_text())


def test_the_readme_has_python_blocks():
    assert len(BLOCKS) >= 4


def test_python_blocks_reads_fences_and_skip_marks():
    text = "x\n```python\na = 1\n```\n<!-- readme-test: skip, needs a display -->\n```python\nb\n```\n"
    assert python_blocks(text) == [(2, "a = 1\n", None), (6, "b\n", "needs a display")]


@pytest.mark.parametrize("line, code, skip", BLOCKS, ids=[f"README.md:{line}" for line, _, _ in BLOCKS])
def test_readme_block_runs(line, code, skip, tmp_path):
    if skip:
        pytest.skip(f"README.md:{line}: {skip}")
    provide_files(code, tmp_path)
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=180, cwd=tmp_path)
    assert proc.returncode == 0, f"README.md:{line} failed:\n{proc.stderr[-3000:]}"
    assert "Traceback" not in proc.stderr, f"README.md:{line} printed a traceback:\n{proc.stderr[-3000:]}"
    for written in re.findall(r"""["']([\w.-]+\.png)["']""", code):   # what the block says it saves
        assert (tmp_path / written).is_file(), f"README.md:{line} did not write {written}"
