"""The texture upload benchmark: glTexImage of large images, glcompat against PyOpenGL on Mesa, in time
and in memory.  Goal: glcompat within 2x of Mesa in both.

    python -m glcompat.bench textures [--quick]

Each case runs on each side in a subprocess of its own, so that its memory is its own: the process
makes its context and the client's data, then uploads.  Memory is reported two ways: the peak
resident memory the upload added (the process's high-water mark, the counter ``ru_maxrss`` reads,
reset through /proc/self/clear_refs just before the upload, less the resident memory then: all of
it, the GL driver's copy of the texels included) and, for glcompat, the peak of the Python-side
allocations during the upload (tracemalloc: numpy's arrays are traced).
"""
import json
import subprocess
import sys
import time
import tracemalloc

import numpy as np

# name -> (target dims, internal format, client format, client type, full size, quick size)
CASES = {
    "RGBA, GL_UNSIGNED_BYTE": (2, "GL_RGBA", "GL_RGBA", "GL_UNSIGNED_BYTE", 8192, 512),
    "RGB, GL_UNSIGNED_BYTE": (2, "GL_RGB", "GL_RGB", "GL_UNSIGNED_BYTE", 4096, 256),
    "3-D LUMINANCE, GL_UNSIGNED_BYTE": (3, "GL_LUMINANCE", "GL_LUMINANCE", "GL_UNSIGNED_BYTE", 256, 32),
    "RGBA from GL_FLOAT data": (2, "GL_RGBA", "GL_RGBA", "GL_FLOAT", 2048, 128),
}
REPEAT = 3


def client_data(case, size):
    dims, _internal, fmt, gl_type, *_ = CASES[case]
    comps = {"GL_RGBA": 4, "GL_RGB": 3, "GL_LUMINANCE": 1}[fmt]
    shape = (size,) * dims + (comps,)
    rng = np.random.default_rng(0)
    if gl_type == "GL_FLOAT":
        return rng.random(shape, dtype=np.float32)
    return rng.integers(0, 256, shape, dtype=np.uint8)


def upload(g, case, size, data):
    dims, internal, fmt, gl_type, *_ = CASES[case]
    args = (getattr(g, internal),) + (size,) * dims + (0, getattr(g, fmt), getattr(g, gl_type), data)
    if dims == 3:
        g.glTexImage3D(g.GL_TEXTURE_3D, 0, *args)
    else:
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, *args)
    g.glFinish()


def _reset_peak_rss():
    """Start the high-water mark of resident memory again from now (Linux 4.0 and later)."""
    with open("/proc/self/clear_refs", "w") as f:
        f.write("5")


def _rss_bytes(field):
    """VmRSS (resident now) or VmHWM (its high-water mark) of this process, in bytes."""
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(field + ":"):
                return int(line.split()[1]) * 1024
    raise RuntimeError(f"/proc/self/status has no {field}")


def measure(case, side, size):
    """One case on one side, in this process: {"seconds", "rss_added", "traced_peak"}."""
    if side == "mesa":
        from .bench import MesaBaseline, import_pyopengl

        EGL, g = import_pyopengl()
        session = MesaBaseline(EGL, g).session(64, 64)
    else:
        import glcompat
        from glcompat import gl as g

        session = glcompat.create_context(64, 64)
    with session:
        data = client_data(case, size)
        target = g.GL_TEXTURE_3D if CASES[case][0] == 3 else g.GL_TEXTURE_2D
        g.glBindTexture(target, int(g.glGenTextures(1)))
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        _reset_peak_rss()
        before = _rss_bytes("VmRSS")
        tracemalloc.start()
        t = time.perf_counter()
        upload(g, case, size, data)
        times = [time.perf_counter() - t]
        traced_peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        rss_added = _rss_bytes("VmHWM") - before
        for _ in range(REPEAT - 1):
            t = time.perf_counter()
            upload(g, case, size, data)
            times.append(time.perf_counter() - t)
    return {"seconds": min(times), "rss_added": rss_added, "traced_peak": traced_peak}


def _measure_in_subprocess(case, side, size):
    code = ("import json, sys; from glcompat.bench_textures import measure; "
            "print(json.dumps(measure(sys.argv[1], sys.argv[2], int(sys.argv[3]))))")
    proc = subprocess.run([sys.executable, "-c", code, case, side, str(size)], capture_output=True, text=True,
                          timeout=600)
    if proc.returncode != 0:
        raise RuntimeError(f"the {side} run of {case!r} failed:\n{proc.stderr[-2000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def run(quick=False):
    """Rows for bench.table: (benchmark, Mesa, glcompat, note) per case, in time and in memory."""
    from .bench import import_pyopengl

    import_pyopengl()   # SystemExit naming the extras before any subprocess starts
    rows = []
    for case, (dims, *_, full, small) in CASES.items():
        size = small if quick else full
        mesa = _measure_in_subprocess(case, "mesa", size)
        ours = _measure_in_subprocess(case, "glcompat", size)
        label = f"glTexImage{dims}D {' x '.join([str(size)] * dims)} {case}"
        rows.append((f"{label}, ms", mesa["seconds"] * 1e3, ours["seconds"] * 1e3, "goal: within 2x"))
        traced = ours["traced_peak"] / 2**20
        rows.append((f"{label}, peak MB added (resident)", mesa["rss_added"] / 2**20, ours["rss_added"] / 2**20,
                     f"goal: within 2x; glcompat's Python-side peak (tracemalloc) {traced:.1f} MB"))
    return rows
