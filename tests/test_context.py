"""Contexts and backends: creation, reading, saving, resizing, switching, closing."""
import gc
import os
import weakref

import moderngl
import numpy as np
import pytest
from PIL import Image

import glcompat
import glcompat.debug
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
    glcompat.context.NATIVE_POOL.drain()   # no closed context's native context to reuse either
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


# --- per-context state and the thread rule -------------------------------------------------------

def _vertices(*points):
    for x, y in points:
        gl.glVertex2f(x, y)


def test_switching_inside_begin_keeps_each_contexts_vertices_and_colour():
    """make_current between glBegin and glEnd: the vertices and current values belong to the
    context they were given to, as in GL, where each context has its own."""
    a, b = glcompat.create_context(16, 16), glcompat.create_context(16, 16)
    glcompat.make_current(a)
    gl.glColor3f(1, 0, 0)
    gl.glBegin(c.GL_TRIANGLES)
    _vertices((-1, -1), (1, -1))          # two of a's three vertices
    glcompat.make_current(b)
    gl.glColor3f(0, 0, 1)
    gl.glBegin(c.GL_TRIANGLES)
    _vertices((1, 1), (-1, 1), (1, -1))
    gl.glEnd()
    glcompat.make_current(a)
    _vertices((-1, 1))
    gl.glEnd()
    assert list(gl.glGetFloatv(c.GL_CURRENT_COLOR)) == [1, 0, 0, 1]
    img_a, img_b = a.read_pixels(), b.read_pixels()
    assert tuple(img_a[15, 0]) == (255, 0, 0, 255) and not img_a[0, 15].any()   # a's lower-left triangle only
    assert tuple(img_b[0, 15]) == (0, 0, 255, 255) and not img_b[15, 0].any()   # b's upper-right one only
    a.close()
    b.close()


def _in_thread(fn):
    """Run ``fn`` in a new thread; return what it returned or raise what it raised."""
    import threading

    result = {}

    def run():
        try:
            result["value"] = fn()
        except BaseException as exc:  # handed to the caller
            result["error"] = exc
    t = threading.Thread(target=run)
    t.start()
    t.join(60)
    assert not t.is_alive(), "the thread did not finish"
    if "error" in result:
        raise result["error"]
    return result.get("value")


def test_a_context_current_in_another_thread_is_a_clear_error():
    ctx = glcompat.create_context(8, 8)
    with pytest.raises(glcompat.ContextError, match="no current glcompat context in this thread"):
        _in_thread(lambda: gl.glClear(c.GL_COLOR_BUFFER_BIT))
    with pytest.raises(glcompat.ContextError, match="current in another thread"):
        _in_thread(ctx.read_pixels)
    with pytest.raises(glcompat.ContextError, match="current in another thread"):
        _in_thread(lambda: glcompat.make_current(ctx))
    with pytest.raises(glcompat.ContextError, match="no current glcompat context"):
        _in_thread(lambda: gl.glColor3f(1, 0, 0))   # the hot path says so too, once a thread was seen
    assert list(gl.glGetFloatv(c.GL_CURRENT_COLOR)) == [1, 1, 1, 1]   # and never reached this context
    _triangle()
    assert tuple(ctx.read_pixels()[7, 0]) == (255, 0, 0, 255)   # still usable here
    ctx.close()


def test_a_context_moves_to_another_thread_and_back():
    ctx = glcompat.create_context(16, 16)
    gl.glColor3f(0, 1, 0)
    glcompat.make_current(None)

    def draw_there():
        glcompat.make_current(ctx)
        assert list(gl.glGetFloatv(c.GL_CURRENT_COLOR)) == [0, 1, 0, 1]   # the context's own colour
        gl.glBegin(c.GL_TRIANGLES)
        _vertices((-1, -1), (1, -1), (-1, 1))
        gl.glEnd()
        image = ctx.read_pixels()
        glcompat.make_current(None)
        return image
    there = _in_thread(draw_there)
    assert tuple(there[15, 0]) == (0, 255, 0, 255)
    glcompat.make_current(ctx)
    assert (ctx.read_pixels() == there).all()
    ctx.close()


def test_two_threads_draw_at_once_each_on_its_own_context():
    """Immediate mode in two threads at the same time: each context gets exactly its thread's
    vertices and colours (the thread switch happens anywhere between the calls)."""
    import threading

    barrier = threading.Barrier(2)

    def draw(color):
        ctx = glcompat.create_context(32, 32)
        barrier.wait()
        for i in range(300):
            gl.glColor3f(*color)
            gl.glBegin(c.GL_POINTS)
            gl.glVertex2f((i % 32 + 0.5) / 16 - 1, (i // 32 + 0.5) / 16 - 1)
            gl.glEnd()
        image = ctx.read_pixels()
        ctx.close()
        return image
    results = {}
    threads = [threading.Thread(target=lambda k=k: results.__setitem__(k, draw(k))) for k in ((1, 0, 0), (0, 0, 1))]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    for color, image in results.items():
        drawn = image[::-1].reshape(-1, 4)[:300]
        assert (drawn == [255 * color[0], 0, 255 * color[2], 255]).all(), color
        assert not image[::-1].reshape(-1, 4)[300:].any()
    assert len(results) == 2


@pytest.mark.parametrize("backend", ["egl", "osmesa"])
def test_a_context_left_current_in_an_ended_thread_is_usable(backend):
    """A thread that ends with its context current releases it (EGL and OSMesa would keep it bound
    to the dead thread): the context is then read, drawn into and closed from another thread."""
    import threading

    box = {}

    def work():
        box["ctx"] = glcompat.create_context(8, 8, backend=backend)
        gl.glClearColor(1, 0, 0, 1)
        gl.glClear(c.GL_COLOR_BUFFER_BIT)
    t = threading.Thread(target=work)
    t.start()
    t.join()
    ctx = box["ctx"]
    assert tuple(ctx.read_pixels()[0, 0]) == (255, 0, 0, 255)
    gl.glClearColor(0, 1, 0, 1)
    gl.glClear(c.GL_COLOR_BUFFER_BIT)
    assert tuple(ctx.read_pixels()[0, 0]) == (0, 255, 0, 255)
    ctx.close()


def test_make_current_takes_a_context_or_none():
    with pytest.raises(TypeError, match="Context or None, got str"):
        glcompat.make_current("ctx")


def _scene_image():
    with glcompat.create_context(32, 32) as ctx:
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 0.5, 0.25); gl.glVertex2f(-1, -1)
        gl.glColor3f(0, 1, 0.5); gl.glVertex2f(1, -1)
        gl.glColor3f(0.5, 0, 1); gl.glVertex2f(0, 1)
        gl.glEnd()
        return ctx.read_pixels()


def test_a_context_on_a_reused_native_context_starts_clean():
    """Closed contexts' native contexts serve the next create_context (glcompat.context.NATIVE_POOL):
    whatever GL state and objects the last user left, the next context draws as a fresh one."""
    from glcompat.context import NATIVE_POOL

    NATIVE_POOL.drain()
    fresh = _scene_image()          # a new native context, kept when it closes
    with glcompat.create_context(48, 48) as ctx:   # the kept one, left in a state of its own
        gl.glEnable(gl.GL_BLEND); gl.glBlendFunc(gl.GL_ZERO, gl.GL_ONE)
        gl.glEnable(gl.GL_SCISSOR_TEST); gl.glScissor(1, 1, 2, 2)
        gl.glEnable(gl.GL_DEPTH_TEST); gl.glDepthFunc(gl.GL_NEVER)
        gl.glColorMask(0, 1, 0, 1)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 3, 3, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes(27))
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glRectf(-1, -1, 1, 1)
        with ctx.custom_pass() as p:
            p.mgl.enable(moderngl.CULL_FACE)
            ctx.raw.glPixelStorei(gl.GL_PACK_ROW_LENGTH, 7)
        ctx.read_pixels()
        before = glcompat.debug.live_objects(ctx, 4096)
    reused = _scene_image()
    assert np.array_equal(reused, fresh)
    with glcompat.create_context(8, 8) as ctx:
        after = glcompat.debug.live_objects(ctx, 4096)
    assert after["textures"] == after["lists"] == 0 and after["gl_textures"] == 1 < before["gl_textures"]
