"""The benchmark command runs end to end (a smoke run: timings are read from its output, never
asserted here, since these machines are noisy)."""
import importlib.util
import subprocess
import sys


def test_bench_quick(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "glcompat.bench", "--quick", "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    text = (tmp_path / "benchmarks.md").read_text()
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


def test_bench_textures_quick(tmp_path):
    # small images: the rows and the memory columns are there; no timing or memory is asserted
    proc = subprocess.run([sys.executable, "-m", "glcompat.bench", "textures", "--quick", "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    text = (tmp_path / "textures.md").read_text()
    for row in ("glTexImage2D 512 x 512 RGBA, GL_UNSIGNED_BYTE, ms", "256 x 256 RGB", "32 x 32 x 32 3-D LUMINANCE",
                "RGBA from GL_FLOAT data", "peak MB added (resident)", "tracemalloc"):
        assert row in text
    assert "glcompat / Mesa" in text and "goal: within 2x" in text


def test_bench_mapping_quick(tmp_path):
    # the speed-against-error table of every mapping method; nothing timed is asserted
    proc = subprocess.run([sys.executable, "-m", "glcompat.bench", "mapping", "--quick", "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    text = (tmp_path / "mapping.md").read_text()
    for scene in ("receding plane", "quarter cylinder"):
        for method in ("point", "area", "forward", "gl nearest", "gl linear", "gl mipmap", "gl anisotropic"):
            assert f"| {scene} | checkerboard | {method} |" in text and f"| {scene} | stripes | {method} |" in text
    assert "| post: 4 x 4 gl nearest, box-averaged |" in text and "| pre: gl mipmap |" in text
    for surface in ("sphere", "cylinder", "box"):
        for strategy in ("surface normal", "object normal", "centroid"):
            assert f"| {surface} | {strategy} | 2 |" in text


def test_bench_bump_quick(tmp_path):
    # per vertex, per fragment and DOT3 bump mapping: time against error; nothing timed is asserted
    proc = subprocess.run([sys.executable, "-m", "glcompat.bench", "bump", "--quick", "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    text = (tmp_path / "bump.md").read_text()
    for method in ("unbumped", "per vertex", "per fragment", "DOT3"):
        assert f"| {method} |" in text
    assert "analytic derivatives" in text and "numeric derivatives" in text and "height map" in text


def test_bench_billboards_quick(tmp_path):
    # every way of drawing the billboards has its row, at both viewports; nothing timed is asserted
    proc = subprocess.run([sys.executable, "-m", "glcompat.bench", "billboards", "--quick", "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    text = (tmp_path / "billboards.md").read_text()
    for row in ("the billboard library", "with soft particles", "today's demos' loop", "bare immediate-mode calls",
                "PyOpenGL on Mesa", "advancing the system"):
        assert row in text
    assert "goal: >= 20x" in text and "glcompat / Mesa = " in text and "| 1 x 1 |" in text
    for row in ("| volume | step 0.2 |", "| volume | step 0.05 |", "| billboards | 6^3 grid |", "| billboards | 12^3 grid |"):
        assert row in text
    if importlib.util.find_spec("matplotlib"):   # the plot needs the report extra, CI installs the test one
        assert (tmp_path / "billboards_volume.png").exists()


def test_bench_volume_quick(tmp_path):
    # every study of the volume renderer's sweep is in the table; nothing timed is asserted
    proc = subprocess.run([sys.executable, "-m", "glcompat.bench", "volume", "--quick", "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    text = (tmp_path / "volume.md").read_text()
    for study in ("step, quadrature", "shadows", "early termination", "slices vs marching", "closed form: slab"):
        assert f"| {study} |" in text
    assert "shadow rays" in text and "table 32^3" in text and "Least cost at a max error of 1/255" in text
    assert "numpy / GPU" in text
