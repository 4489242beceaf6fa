"""Contexts and backends: creation, reading, saving, resizing, switching, closing."""
import gc
import os
import weakref

import numpy as np
import pytest
from PIL import Image

import glcompat
from glcompat import backends
from glcompat import constants as c
from glcompat import gl


def _triangle(color=(1.0, 0.0, 0.0)):
    gl.glColor3f(*color)
    gl.glBegin(c.GL_TRIANGLES)
    gl.glVertex2f(-1, -1); gl.glVertex2f(1, -1); gl.glVertex2f(-1, 1)
    gl.glEnd()


@pytest.mark.parametrize("backend", ["egl", "osmesa", "auto"])
def test_backends_draw_the_same(backend):
    with glcompat.create_context(32, 24, backend=backend) as ctx:
        assert ctx.backend == ("egl" if backend == "auto" else backend)
        _triangle()
        img = ctx.read_pixels()
    assert img.shape == (24, 32, 4) and img.dtype == np.uint8
    assert tuple(img[23, 0]) == (255, 0, 0, 255)   # bottom-left corner is inside, top row first
    assert not img[0, 31].any()


def test_osmesa_and_egl_agree_pixel_for_pixel():
    images = []
    for backend in ("egl", "osmesa"):
        with glcompat.create_context(40, 40, backend=backend) as ctx:
            gl.glShadeModel(c.GL_SMOOTH)
            gl.glBegin(c.GL_TRIANGLES)
            gl.glColor3f(1, 0, 0); gl.glVertex2f(-0.9, -0.8)
            gl.glColor3f(0, 1, 0); gl.glVertex2f(0.8, -0.7)
            gl.glColor3f(0, 0, 1); gl.glVertex2f(0.1, 0.9)
            gl.glEnd()
            images.append(ctx.read_pixels())
    assert np.array_equal(images[0], images[1])


def test_auto_reports_every_failure(monkeypatch):
    def broken(name):
        def make():
            raise OSError(f"{name} is missing")
        return make
    monkeypatch.setitem(backends.BACKENDS, "egl", broken("libEGL"))
    monkeypatch.setitem(backends.BACKENDS, "osmesa", broken("libOSMesa"))
    with pytest.raises(glcompat.ContextError) as info:
        glcompat.create_context(8, 8)
    text = str(info.value)
    assert "egl: OSError: libEGL is missing" in text and "osmesa: OSError: libOSMesa is missing" in text
    assert "apt-get install" in text and "libosmesa6" in text


def test_bad_arguments():
    with pytest.raises(ValueError, match="backend"):
        glcompat.create_context(8, 8, backend="vulkan")
    with pytest.raises(ValueError, match="width"):
        glcompat.create_context(0, 8)
    with pytest.raises(TypeError, match="height"):
        glcompat.create_context(8, 8.5)


def test_save_png(tmp_path):
    with glcompat.create_context(20, 10) as ctx:
        _triangle((0.0, 0.0, 1.0))
        ctx.save(tmp_path / "out.png")
        expected = ctx.read_pixels()
    saved = np.asarray(Image.open(tmp_path / "out.png"))
    assert np.array_equal(saved, expected)


def test_resize_keeps_state_and_follows_viewport():
    with glcompat.create_context(16, 16) as ctx:
        gl.glClearColor(0, 1, 0, 1)
        ctx.resize(48, 32)
        assert list(gl.glGetIntegerv(c.GL_VIEWPORT)) == [0, 0, 48, 32]
        gl.glClear(c.GL_COLOR_BUFFER_BIT)
        img = ctx.read_pixels()
        assert img.shape == (32, 48, 4) and (img == (0, 255, 0, 255)).all()
        gl.glViewport(0, 0, 10, 10)
        ctx.resize(20, 20)
        assert list(gl.glGetIntegerv(c.GL_VIEWPORT)) == [0, 0, 10, 10]  # a user's viewport stays


def test_several_contexts_keep_their_own_state():
    a = glcompat.create_context(8, 8)
    gl.glClearColor(1, 0, 0, 1)
    gl.glColor3f(0.0, 0.0, 1.0)
    b = glcompat.create_context(8, 8)
    assert glcompat.current_context() is b
    gl.glClearColor(0, 1, 0, 1)
    gl.glColor3f(1.0, 1.0, 0.0)
    glcompat.make_current(a)
    gl.glClear(c.GL_COLOR_BUFFER_BIT)
    assert list(gl.glGetFloatv(c.GL_CURRENT_COLOR)) == [0, 0, 1, 1]
    glcompat.make_current(b)
    gl.glClear(c.GL_COLOR_BUFFER_BIT)
    assert list(gl.glGetFloatv(c.GL_CURRENT_COLOR)) == [1, 1, 0, 1]
    assert tuple(a.read_pixels()[0, 0]) == (255, 0, 0, 255)   # reading makes it current
    assert tuple(b.read_pixels()[0, 0]) == (0, 255, 0, 255)
    a.close()
    b.close()


def test_pending_geometry_drawn_before_switch():
    a = glcompat.create_context(8, 8)
    gl.glBegin(c.GL_QUADS)
    gl.glColor3f(1, 1, 1)
    gl.glVertex2f(-1, -1); gl.glVertex2f(1, -1); gl.glVertex2f(1, 1); gl.glVertex2f(-1, 1)
    gl.glEnd()
    b = glcompat.create_context(8, 8)
    assert not b.read_pixels().any()
    assert (a.read_pixels() == 255).all()
    a.close()
    b.close()


def test_use_after_close_is_a_clear_error():
    ctx = glcompat.create_context(8, 8)
    ctx.close()
    ctx.close()  # twice is harmless
    with pytest.raises(glcompat.ContextError, match="closed"):
        ctx.read_pixels()
    with pytest.raises(glcompat.ContextError, match="no current glcompat context"):
        gl.glClear(c.GL_COLOR_BUFFER_BIT)
    with pytest.raises(glcompat.ContextError, match="closed"):
        glcompat.make_current(ctx)
    with pytest.raises(glcompat.ContextError, match="closed"):
        ctx.resize(4, 4)
    assert "closed" in repr(ctx)


def _resident_mib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2 ** 20


def _drawn_and_closed():
    with glcompat.create_context(64, 64) as ctx:
        _triangle()
        ctx.read_pixels()
    return weakref.ref(ctx)


@pytest.mark.skipif(not os.path.exists("/proc/self/statm"), reason="resident size from Linux's /proc")
def test_many_contexts_do_not_leak():
    """Closed contexts are freed: none stays reachable, and 30 of them grow the process by well under
    what they hold while open (about 4 MiB each on llvmpipe, 114 MiB for 30 kept open)."""
    for _ in range(5):   # libraries and caches settle first
        _drawn_and_closed()
    gc.collect()
    before = _resident_mib()
    contexts = [_drawn_and_closed() for _ in range(30)]
    gc.collect()
    assert all(ref() is None for ref in contexts)
    assert _resident_mib() - before < 30
