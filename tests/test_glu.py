"""GLU against SGI's libGLU (through PyOpenGL): gluScaleImage's bytes, gluBuild2DMipmaps' levels,
and the quadrics' images on Mesa."""
import ctypes

import numpy as np
import pytest

import glcompat
from glcompat import constants as c
from glcompat import gl, glu
from scenes import perspective


def _image(w, h, comps, seed):
    rng = np.random.default_rng(seed)
    return rng.integers(0, 256, size=(h, w, comps), dtype=np.uint8)


SCALES = [((5, 3), (4, 2)), ((7, 5), (16, 8)), ((64, 48), (32, 32)), ((3, 3), (8, 8)), ((10, 1), (4, 1)),
          ((8, 8), (4, 4)), ((100, 60), (64, 64))]


@pytest.mark.parametrize("size_in,size_out", SCALES)
@pytest.mark.parametrize("fmt,comps", [("GL_RGB", 3), ("GL_LUMINANCE", 1), ("GL_RGBA", 4)])
def test_scale_image_matches_libglu(mesa, ctx, size_in, size_out, fmt, comps):
    img = _image(*size_in, comps, seed=size_in[0])
    (wi, hi), (wo, ho) = size_in, size_out

    def run(g, u):
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glPixelStorei(g.GL_PACK_ALIGNMENT, 1)
        out = np.zeros(wo * ho * comps, np.uint8)
        code = u.gluScaleImage(getattr(g, fmt), wi, hi, g.GL_UNSIGNED_BYTE, img.tobytes(), wo, ho,
                               g.GL_UNSIGNED_BYTE, out)
        return code, out
    _, (code, expected) = mesa.render(run, 8, 8)
    glcompat.make_current(ctx)
    got_code, got = run(gl, glu)
    assert got_code == code == 0
    diff = np.abs(got.astype(int) - expected)
    # The same float32 box filter, summed in another order: a total can land on the other side of
    # a rounding step, which changes a 16-bit intermediate by one and, rarely, a byte by one.
    assert diff.max() <= 1 and (diff > 0).mean() < 0.02, (diff.max(), (diff > 0).mean())


@pytest.mark.parametrize("size", [(8, 8), (5, 3), (64, 64), (100, 60), (1, 16), (13, 1), (3, 3)])
@pytest.mark.parametrize("gl_type", ["GL_UNSIGNED_BYTE", "GL_FLOAT"])
def test_build_2d_mipmaps_levels_match_libglu(mesa, ctx, size, gl_type):
    w, h = size
    img = _image(w, h, 3, seed=w * h)
    data = img if gl_type == "GL_UNSIGNED_BYTE" else (img / 255.0).astype(np.float32)

    def run(g, u):
        tex = g.glGenTextures(1)
        g.glBindTexture(g.GL_TEXTURE_2D, tex)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glPixelStorei(g.GL_PACK_ALIGNMENT, 1)
        code = u.gluBuild2DMipmaps(g.GL_TEXTURE_2D, g.GL_RGB, w, h, g.GL_RGB, getattr(g, gl_type), data)
        levels = []
        for level in range(16):
            lw = int(g.glGetTexLevelParameteriv(g.GL_TEXTURE_2D, level, g.GL_TEXTURE_WIDTH))
            lh = int(g.glGetTexLevelParameteriv(g.GL_TEXTURE_2D, level, g.GL_TEXTURE_HEIGHT))
            if lw == 0:
                break
            levels.append((lw, lh, g.glGetTexImage(g.GL_TEXTURE_2D, level, g.GL_RGB, g.GL_UNSIGNED_BYTE)))
        return code, levels
    _, (code, expected) = mesa.render(run, 8, 8)
    glcompat.make_current(ctx)
    got_code, got = run(gl, glu)
    assert got_code == code == 0
    assert [(lw, lh) for lw, lh, _ in got] == [(lw, lh) for lw, lh, _ in expected]
    for (lw, lh, a), (_, _, b) in zip(got, expected):
        diff = np.abs(np.frombuffer(a, np.uint8).astype(int) - np.frombuffer(b, np.uint8))
        assert diff.max() <= 1, (lw, lh, diff.max())   # a non-power-of-two scale may round a byte apart


def test_build_mipmaps_errors_and_error_string(ctx):
    assert glu.gluBuild2DMipmaps(c.GL_TEXTURE_2D, c.GL_RGB, 4, 4, c.GL_RGB, 0x1234, b"\0" * 48) == 100900
    assert glu.gluBuild2DMipmaps(c.GL_TEXTURE_2D, c.GL_RGB, 0, 4, c.GL_RGB, c.GL_UNSIGNED_BYTE, b"") == 100901
    assert glu.gluErrorString(100900) == b"invalid enumerant"
    assert glu.gluErrorString(100901) == b"invalid value"
    assert glu.gluErrorString(c.GL_STACK_OVERFLOW) == b"stack overflow"


def test_build_1d_mipmaps_draws_like_libglu(differential):
    def scene(g, u):
        g.glMatrixMode(g.GL_PROJECTION)
        g.glLoadIdentity()
        g.glOrtho(0, 64, 0, 64, -1, 1)
        tex = g.glGenTextures(1)
        g.glBindTexture(g.GL_TEXTURE_1D, tex)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        u.gluBuild1DMipmaps(g.GL_TEXTURE_1D, g.GL_RGB, 13, g.GL_RGB, g.GL_UNSIGNED_BYTE, _image(13, 1, 3, 5))
        g.glTexParameteri(g.GL_TEXTURE_1D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST_MIPMAP_NEAREST)
        g.glEnable(g.GL_TEXTURE_1D)
        for k, width in enumerate((60, 14, 7, 3, 1.5)):
            g.glBegin(g.GL_QUADS)
            y = 2 + 12 * k
            g.glTexCoord1f(0); g.glVertex2f(2, y); g.glTexCoord1f(1); g.glVertex2f(2 + width, y)
            g.glTexCoord1f(1); g.glVertex2f(2 + width, y + 10); g.glTexCoord1f(0); g.glVertex2f(2, y + 10)
            g.glEnd()
    differential(scene)


def test_chapter_mipmapped_texture(differential):
    """9.5: gluBuild2DMipmaps on a 64x64 array with GL_NEAREST_MIPMAP_NEAREST, on a receding quad."""
    def scene(g, u):
        perspective(g, u, eye=(0.0, 1.0, 2.5))
        tex = g.glGenTextures(1)
        g.glBindTexture(g.GL_TEXTURE_2D, tex)
        checker = ((np.indices((64, 64)).sum(axis=0) // 8) % 2 * 255).astype(np.uint8)
        img = np.stack([checker, 255 - checker, np.full_like(checker, 128)], axis=-1)
        u.gluBuild2DMipmaps(g.GL_TEXTURE_2D, 3, 64, 64, g.GL_RGB, g.GL_UNSIGNED_BYTE, img)
        g.glTexParameterf(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST_MIPMAP_NEAREST)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glBegin(g.GL_QUADS)
        g.glTexCoord2f(0, 0); g.glVertex3f(-1, 0, 1)
        g.glTexCoord2f(4, 0); g.glVertex3f(1, 0, 1)
        g.glTexCoord2f(4, 12); g.glVertex3f(1, 0, -10)
        g.glTexCoord2f(0, 12); g.glVertex3f(-1, 0, -10)
        g.glEnd()
    differential(scene)


STYLES = ["GLU_FILL", "GLU_LINE", "GLU_SILHOUETTE", "GLU_POINT"]
NORMALS = ["GLU_SMOOTH", "GLU_FLAT"]


def _quadric_scene(shape, style, normals, orientation="GLU_OUTSIDE", texture=False):
    def scene(g, u):
        perspective(g, u, eye=(1.5, 2.0, 4.0))
        g.glEnable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1, 2, 3, 0))
        g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, 1)
        if texture:
            tex = g.glGenTextures(1)
            g.glBindTexture(g.GL_TEXTURE_2D, tex)
            g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
            g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 8, 8, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, _image(8, 8, 3, 9))
            g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR)
            g.glEnable(g.GL_TEXTURE_2D)
        q = u.gluNewQuadric()
        u.gluQuadricDrawStyle(q, getattr(u, style))
        u.gluQuadricNormals(q, getattr(u, normals))
        u.gluQuadricOrientation(q, getattr(u, orientation))
        u.gluQuadricTexture(q, texture)
        g.glRotatef(-70, 1, 0, 0)
        if shape == "sphere":
            u.gluSphere(q, 1.2, 16, 10)
        elif shape == "cylinder":
            u.gluCylinder(q, 1.0, 0.4, 1.5, 14, 3)
        elif shape == "disk":
            u.gluDisk(q, 0.3, 1.4, 12, 3)
        else:
            u.gluPartialDisk(q, 0.0, 1.4, 10, 2, 30.0, -200.0)
        u.gluDeleteQuadric(q)
    return scene


# libGLU computes its vertex-normal caches only for GLU_SMOOTH and for GLU_FLAT with GLU_LINE, yet
# reads them for flat-shaded points and silhouettes of spheres and cylinders: those normals are
# whatever its stack held.  glcompat gives those vertices their true normals; nothing to compare.
UNDEFINED_IN_LIBGLU = {("sphere", "GLU_POINT", "GLU_FLAT"), ("sphere", "GLU_SILHOUETTE", "GLU_FLAT"),
                       ("cylinder", "GLU_POINT", "GLU_FLAT"), ("cylinder", "GLU_SILHOUETTE", "GLU_FLAT")}
QUADRIC_CASES = [(shape, style, normals) for shape in ("sphere", "cylinder", "disk", "partial_disk")
                 for style in STYLES for normals in NORMALS if (shape, style, normals) not in UNDEFINED_IN_LIBGLU]


@pytest.mark.parametrize("shape,style,normals", QUADRIC_CASES)
def test_quadrics_match_libglu(differential, shape, style, normals):
    differential(_quadric_scene(shape, style, normals), width=72, height=72)


@pytest.mark.parametrize("shape", ["sphere", "cylinder", "disk", "partial_disk"])
def test_textured_inside_quadrics(differential, shape):
    differential(_quadric_scene(shape, "GLU_FILL", "GLU_SMOOTH", orientation="GLU_INSIDE", texture=True),
                 width=72, height=72)


def test_quadric_errors_reach_the_callback(ctx):
    errors = []
    q = glu.gluNewQuadric()
    glu.gluQuadricCallback(q, glu.GLU_ERROR, errors.append)
    glu.gluSphere(q, -1.0, 8, 8)
    glu.gluCylinder(q, 1, 1, 1, 1, 1)
    glu.gluQuadricDrawStyle(q, 12345)
    assert errors == [glu.GLU_INVALID_VALUE, glu.GLU_INVALID_VALUE, glu.GLU_INVALID_ENUM]


# GLU's quadrics are recorded as a list at the second call with given arguments and settings and
# replayed after (glapi.lists.replay_recorded): what the calls leave current, and what a later call
# inherits, must still be what the per-vertex calls of libGLU give.

@pytest.mark.parametrize("shape,style,normals", QUADRIC_CASES[::3])
def test_replayed_quadrics_match_libglu(differential, shape, style, normals):
    """The third call of a shape draws a recorded one: cleared in between, each frame is the last."""
    scene = _quadric_scene(shape, style, normals)

    def thrice(g, u):
        for _ in range(3):
            g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
            g.glPushAttrib(g.GL_ALL_ATTRIB_BITS)
            g.glPushMatrix()
            scene(g, u)
            g.glPopMatrix()
            g.glPopAttrib()
    differential(thrice, width=72, height=72)


def _recorded_scene(g, u):
    """Spheres, cylinders and disks repeated with new current colours, normals and texture
    coordinates in between, the same shape in and out of a display list; returns the current
    normal and texture coordinates after each quadric."""
    perspective(g, u, eye=(0.0, 0.5, 5.0))
    g.glEnable(g.GL_DEPTH_TEST)
    q, flat = u.gluNewQuadric(), u.gluNewQuadric()
    u.gluQuadricNormals(flat, u.GLU_NONE)   # lit by the current normal of the call
    currents = []
    for i in range(3):
        g.glPushMatrix()
        g.glTranslatef(1.6 * (i - 1), 0.9, 0)
        g.glColor3f(0.2 + 0.3 * i, 0.8 - 0.2 * i, 0.4)
        u.gluSphere(q, 0.5, 12, 8)
        currents.append((tuple(g.glGetFloatv(g.GL_CURRENT_NORMAL)), tuple(g.glGetFloatv(g.GL_CURRENT_TEXTURE_COORDS))))
        g.glTranslatef(0, -1.3, 0)
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        g.glNormal3f(0.3 * i - 0.3, 0.2, 0.9)
        u.gluCylinder(flat, 0.4, 0.2, 0.8, 10, 2)
        g.glDisable(g.GL_LIGHTING)
        g.glTexCoord2f(0.1 * i, 0.5)
        u.gluQuadricTexture(q, i == 2)
        u.gluDisk(q, 0.1, 0.3, 10, 2)
        currents.append((tuple(g.glGetFloatv(g.GL_CURRENT_NORMAL)), tuple(g.glGetFloatv(g.GL_CURRENT_TEXTURE_COORDS))))
        g.glPopMatrix()
    name = g.glGenLists(1)
    g.glNewList(name, g.GL_COMPILE)
    u.gluSphere(q, 0.5, 12, 8)
    g.glEndList()
    g.glColor3f(1.0, 1.0, 0.0)
    g.glTranslatef(0, -2.0, 0)
    g.glCallList(name)
    return currents


def test_recorded_quadrics_take_the_current_values_of_each_call(differential, mesa):
    _, expected = mesa.render(_recorded_scene, 64, 64)
    differential(_recorded_scene, width=96, height=96)
    with glcompat.create_context(64, 64) as context:
        got = _recorded_scene(glcompat.gl, glcompat.glu)
        # sphere, cylinder and untextured disk were recorded at their second call; the textured
        # disk, drawn once, is only remembered
        assert sorted(k[0] for k in context.recorded) == ["cylinder", "partial_disk", "sphere"]
        assert [k[0] for k in context.recorded_seen] == ["partial_disk"]
    # the values are float32 on both sides: equal to their last bit but for GL's float formatting
    np.testing.assert_allclose([a + b for a, b in got], [a + b for a, b in expected], atol=1e-6)


def test_a_failed_quadric_is_not_kept_and_its_callback_runs_outside_any_list(ctx):
    seen = []

    def callback(code):   # GL calls in the callback take effect, as with libGLU
        seen.append((code, tuple(gl.glGetFloatv(c.GL_CURRENT_NORMAL))))
        gl.glColor3f(1.0, 0.0, 0.0)
        gl.glEnable(c.GL_BLEND)
    q = glu.gluNewQuadric()
    glu.gluQuadricCallback(q, glu.GLU_ERROR, callback)
    gl.glNormal3f(0.0, 1.0, 0.0)
    for _ in range(3):
        glu.gluSphere(q, 1.0, 1, 8)   # too few slices: an error every call
    assert seen == [(glu.GLU_INVALID_VALUE, (0.0, 1.0, 0.0))] * 3
    assert not ctx.recorded and not ctx.recorded_seen
    assert tuple(gl.glGetFloatv(c.GL_CURRENT_COLOR)) == (1.0, 0.0, 0.0, 1.0) and gl.glIsEnabled(c.GL_BLEND)


def test_recorded_quadrics_are_bounded_and_released(ctx):
    from glcompat import debug
    from glcompat.glapi import lists

    q = glu.gluNewQuadric()
    glu.gluSphere(q, 0.5, 6, 4)
    glu.gluSphere(q, 0.5, 6, 4)
    gl.glFinish()
    one = debug.live_objects(ctx, names=4096)["gl_buffers"]
    for i in range(lists.RECORDED_SIZE + 40):
        for _ in range(2):
            glu.gluSphere(q, 0.01 * (i + 1), 6, 4)
    assert len(ctx.recorded) == lists.RECORDED_SIZE
    assert ("sphere", 0.01, 6, 4) not in {k[:4] for k in ctx.recorded}   # the oldest went first
    # the evicted lists' buffers went with them: as many as the kept lists hold, not one per shape drawn
    assert debug.live_objects(ctx, names=4096)["gl_buffers"] <= one + 2 * lists.RECORDED_SIZE
    glu.gluSphere(q, float("nan"), 6, 4)   # a non-finite size is drawn as given, never kept
    glu.gluSphere(q, float("nan"), 6, 4)
    assert len(ctx.recorded) == lists.RECORDED_SIZE


def test_recorded_quadrics_keep_to_a_byte_budget(ctx, monkeypatch):
    from glcompat.glapi import lists

    monkeypatch.setattr(lists, "RECORDED_BYTES", 1 << 20)
    q = glu.gluNewQuadric()
    for i in range(6):
        for _ in range(2):
            glu.gluSphere(q, 1.0 + i, 48, 32)   # about 0.2 MB of vertices each
    assert sum(dl.nbytes() for dl in ctx.recorded.values()) <= 1 << 20
    assert 1 <= len(ctx.recorded) < 6
