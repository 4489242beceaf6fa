"""The benchmark command runs end to end (a smoke run: timings are read from its output, never
asserted here, since these machines are noisy).  One bounded run of the whole report (``bench report
--quick --jobs 2``) feeds the checks of every section, so the report cannot rot."""
import importlib.util
import subprocess
import sys

import pytest


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    proc = subprocess.run([sys.executable, "-m", "glcompat.bench", "report", "--quick", "--jobs", "2", "--out", str(out)],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return out, (out / "benchmarks.md").read_text()


def test_the_report_has_every_section_with_its_machine(report):
    out, text = report
    for title in ("The GL layer against PyOpenGL on Mesa", "Texture filters and mapping methods",
                  "Per-vertex against per-fragment lighting, texgen and fog", "Bump mapping",
                  "Volume rendering of gases", "Smoke billboards against volume rendering"):
        assert f"## {title}" in text and f"| {title}" in text   # a section and its summary row
    assert "Machine:" in text and " cores, " in text and "; GL: " in text
    assert "with 2 jobs" in text and "Not run" not in text and "| missing:" not in text
    if importlib.util.find_spec("matplotlib"):   # the plots need the report extra, CI installs the test one
        for key in ("gl", "mapping", "shading", "bump", "volume", "billboards"):
            assert (out / f"benchmarks_{key}.png").exists() and f"](benchmarks_{key}.png)" in text


def test_pareto_front_keeps_exactly_the_undominated():
    from glcompat.bench_report import pareto

    points = [("g", "a", 1.0, 5.0), ("g", "b", 2.0, 1.0), ("g", "c", 3.0, 2.0), ("g", "d", 1.0, 5.0), ("g", "e", 0.5, 9.0)]
    assert pareto(points) == [0, 1, 3, 4]   # c is slower and worse than b; a and d tie


def test_bench_shading_from_the_command_line(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "glcompat.bench", "shading", "--quick", "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    text = (tmp_path / "shading.md").read_text()
    for study in ("lighting", "sphere-map texgen", "fog (linear)", "fog (exp)", "fog (exp2)"):
        assert f"| {study} | per" in text


def test_bench_quick(report):
    out, text = report
    for row in ("immediate mode, ns per vertex", "from vertex arrays", "from a display list", "1000 small objects",
                "first frame of"):
        assert row in text
    assert "glcompat / Mesa" in text


def test_bench_without_pyopengl_says_what_to_install(tmp_path):
    # PyOpenGL blocked as if it were not installed: one clear line, no traceback.
    code = ("import sys; sys.modules['OpenGL'] = None; import glcompat.bench; "
            f"glcompat.bench.main(['--quick', '--out', {str(tmp_path)!r}])")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode != 0
    assert "pip install 'glcompat[test]'" in proc.stderr
    assert "Traceback" not in proc.stderr, proc.stderr
    assert not (tmp_path / "benchmarks.md").exists()


def test_bench_textures_quick(report):
    # small images: the rows and the memory columns are there; no timing or memory is asserted
    out, text = report
    for row in ("glTexImage2D 512 x 512 RGBA, GL_UNSIGNED_BYTE, ms", "256 x 256 RGB", "32 x 32 x 32 3-D LUMINANCE",
                "RGBA from GL_FLOAT data", "peak MB added (resident)", "tracemalloc"):
        assert row in text
    assert "glcompat / Mesa" in text and "goal: within 2x" in text


def test_bench_mapping_quick(report):
    # the speed-against-error table of every mapping method; nothing timed is asserted
    out, text = report
    for scene in ("receding plane", "quarter cylinder"):
        for method in ("point", "area", "forward", "gl nearest", "gl linear", "gl mipmap", "gl anisotropic"):
            assert f"| {scene} | checkerboard | {method} |" in text and f"| {scene} | stripes | {method} |" in text
    assert "| post: 4 x 4 gl nearest, box-averaged |" in text and "| pre: gl mipmap |" in text
    for surface in ("sphere", "cylinder", "box"):
        for strategy in ("surface normal", "object normal", "centroid"):
            assert f"| {surface} | {strategy} | 2 |" in text


def test_bench_bump_quick(report):
    # per vertex, per fragment and DOT3 bump mapping: time against error; nothing timed is asserted
    out, text = report
    for method in ("unbumped", "per vertex", "per fragment", "DOT3"):
        assert f"| {method} |" in text
    assert "analytic derivatives" in text and "numeric derivatives" in text and "height map" in text


def test_bench_billboards_quick(report):
    # every way of drawing the billboards has its row, at both viewports; nothing timed is asserted
    out, text = report
    for row in ("the billboard library", "with soft particles", "today's demos' loop", "bare immediate-mode calls",
                "PyOpenGL on Mesa", "advancing the system"):
        assert row in text
    assert "goal: >= 20x" in text and "glcompat / Mesa = " in text and "| 1 x 1 |" in text
    for row in ("| volume | step 0.2 |", "| volume | step 0.05 |", "| billboards | 6^3 grid |", "| billboards | 12^3 grid |"):
        assert row in text
    if importlib.util.find_spec("matplotlib"):   # the plot needs the report extra, CI installs the test one
        assert (out / "benchmarks_billboards.png").exists()


def test_bench_volume_quick(report):
    # every study of the volume renderer's sweep is in the table; nothing timed is asserted
    out, text = report
    for study in ("step, quadrature", "shadows", "early termination", "slices vs marching", "closed form: slab"):
        assert f"| {study} |" in text
    assert "shadow rays" in text and "table 32^3" in text and "Least cost at a max error of 1/255" in text
    assert "numpy / GPU" in text


def test_gallery_and_animate_with_jobs_equal_one_process(tmp_path):
    """--jobs N renders in worker processes with their own contexts: the same images as one process,
    for a gallery of two entries and for an animation whose state builds up frame by frame."""
    import numpy as np
    from PIL import Image

    def run(*args):
        proc = subprocess.run([sys.executable, "-m", "glcompat", *args], capture_output=True, text=True, timeout=300)
        assert proc.returncode == 0, proc.stderr[-2000:]

    for jobs in ("1", "2"):
        run("gallery", "--out", str(tmp_path / f"gallery{jobs}"), "--size", "96x64", "--frames", "3",
            "--only", "fog_9_9,smoke_9_12", "--jobs", jobs)
        run("animate", "smoke_9_12", "--seconds", "0.5", "--fps", "8", "--size", "64x48",
            "--out", str(tmp_path / f"frames{jobs}"), "--jobs", jobs)
    for folder in ("gallery", "frames"):
        names = sorted(p.name for p in (tmp_path / f"{folder}1").glob("*.png"))
        assert names and names == sorted(p.name for p in (tmp_path / f"{folder}2").glob("*.png"))
        for name in names:
            one, two = (np.asarray(Image.open(tmp_path / f"{folder}{j}" / name)) for j in "12")
            assert np.array_equal(one, two), (folder, name)
    assert len(list((tmp_path / "frames1").glob("*.png"))) == 4
