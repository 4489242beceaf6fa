"""The benchmark command runs end to end (a smoke run: timings are read from its output, never
asserted here, since these machines are noisy)."""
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
