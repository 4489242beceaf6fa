"""The chapter's snippets as printed (demos/chapter9), its errata in both modes, and the snippets'
images against Mesa drawing the corrected calls."""
import importlib
import warnings

import numpy as np
import pytest

import glcompat
from glcompat import constants as c
from glcompat import gl, glu
from oracle import agreement
from conftest import BAR


@pytest.fixture(autouse=True)
def _book_mode_off():
    glcompat.book_mode(False)
    yield
    glcompat.book_mode(False)


def _snippet(name):
    return importlib.import_module(f"glcompat.demos.chapter9.{name}")


def _camera(g, u, eye=(0.0, 0.6, 3.0)):
    g.glClearColor(0.15, 0.15, 0.2, 1.0)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    u.gluPerspective(40.0, 1.0, 0.5, 40.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    u.gluLookAt(*eye, 0, 0, 0, 0, 1, 0)


def corrected_9_5(g, u):
    m = _snippet("s9_5_texture")
    _camera(g, u)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, 3, 512, 512, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, m.my_texels)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glTexParameterf(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_LINEAR)
    g.glTexParameterf(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR)
    g.glBegin(g.GL_QUADS)
    for (s, t), (x, y) in zip(((0, 0), (1, 0), (1, 1), (0, 1)), ((-1, -1), (1, -1), (1, 1), (-1, 1))):
        g.glTexCoord2f(s, t)
        g.glVertex3f(x, y, 0.0)
    g.glEnd()


def corrected_9_5_mipmaps(g, u):
    m = _snippet("s9_5_mipmaps")
    _camera(g, u, eye=(0.0, 1.0, 2.5))
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    u.gluBuild2DMipmaps(g.GL_TEXTURE_2D, 3, 64, 64, g.GL_RGB, g.GL_UNSIGNED_BYTE, m.my_texels)
    g.glTexParameterf(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST_MIPMAP_NEAREST)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glBegin(g.GL_QUADS)
    for (s, t), v in zip(((0, 0), (4, 0), (4, 12), (0, 12)), ((-1, 0, 1), (1, 0, 1), (1, 0, -10), (-1, 0, -10))):
        g.glTexCoord2f(s, t)
        g.glVertex3f(*v)
    g.glEnd()


def corrected_9_6(g, u):
    m = _snippet("s9_6_sphere_map")
    _camera(g, u)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 128, 128, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, m.environment)
    g.glTexParameterf(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glTexGeni(g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP)
    g.glTexGeni(g.GL_T, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP)
    g.glEnable(g.GL_TEXTURE_GEN_S)
    g.glEnable(g.GL_TEXTURE_GEN_T)
    u.gluSphere(u.gluNewQuadric(), 0.9, 48, 32)


def corrected_9_8(g, u, order=(0, 1, 2)):
    m = _snippet("s9_8_blending")
    g.glClearColor(0.15, 0.15, 0.2, 1.0)
    g.glClear(g.GL_COLOR_BUFFER_BIT)
    g.glEnable(g.GL_BLEND)
    g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
    for i in order:
        (x0, y0, x1, y1), rgba = m.PANES[i]
        g.glColor4f(*rgba)
        g.glRectf(x0, y0, x1, y1)


def corrected_9_9(g, u):
    m = _snippet("s9_9_fog")
    g.glClearColor(*m.fcolor)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    u.gluPerspective(40.0, 1.0, 0.5, 40.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    u.gluLookAt(0.6, 0.4, 1.8, 0, 0, 0, 0, 1, 0)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glEnable(g.GL_FOG)
    g.glFogi(g.GL_FOG_MODE, g.GL_EXP)
    g.glFogf(g.GL_FOG_DENSITY, 0.5)
    g.glFogfv(g.GL_FOG_COLOR, m.fcolor)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glEnable(g.GL_COLOR_MATERIAL)
    g.glColor3f(0.9, 0.4, 0.2)
    q = u.gluNewQuadric()
    for i in range(6):
        g.glPushMatrix()
        g.glTranslatef(0.45 * i - 0.8, 0.0, 0.6 - 0.9 * i)
        u.gluSphere(q, 0.45, 24, 16)
        g.glPopMatrix()


SNIPPETS = [("s9_5_texture", corrected_9_5), ("s9_5_mipmaps", corrected_9_5_mipmaps),
            ("s9_6_sphere_map", corrected_9_6), ("s9_8_blending", corrected_9_8), ("s9_9_fog", corrected_9_9)]


@pytest.mark.parametrize("name,corrected", SNIPPETS, ids=[n for n, _ in SNIPPETS])
def test_snippet_renders_as_its_section_means(mesa, name, corrected):
    """The printed snippet in book mode draws what Mesa draws from the corrected calls."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", glcompat.BookModeWarning)
        got = _snippet(name).render(96)
    expected, _ = mesa.render(corrected, 96, 96)
    share, worst = agreement(got, expected)
    print(f"{name}: {share:.5f} of pixels within 1/255 of Mesa, max diff {worst}")
    assert share >= BAR
    assert len(np.unique(got.reshape(-1, 4), axis=0)) >= 6   # an image, not a flat fill


def test_draw_order_changes_the_glass(mesa):
    """9.8: 'the order in which we render the polygons affects the image'."""
    m = _snippet("s9_8_blending")
    a, b = m.render(64, order=(0, 1, 2)), m.render(64, order=(2, 1, 0))
    assert (np.abs(a.astype(int) - b).max(axis=2) > 8).mean() > 0.05
    expected, _ = mesa.render(lambda g, u: corrected_9_8(g, u, order=(2, 1, 0)), 64, 64)
    assert agreement(b, expected)[0] >= BAR


# --- the errata, as GL does them (the default) and as the author meant (book mode) ---------------------

def test_misspelled_names_are_errors_naming_the_right_one():
    for printed, right in (("GL_QUAD", "GL_QUADS"), ("GL_UNISIGNED_BYTE", "GL_UNSIGNED_BYTE"), ("glubyte", "GLubyte")):
        with pytest.raises(AttributeError, match=right):
            getattr(gl, printed)
        assert printed not in gl.__all__
    with pytest.raises(AttributeError, match="gluBuild2DMipmaps"):
        glu.gluBuild2Dmipmaps
    namespace = {}
    exec("from glcompat.gl import *", namespace)
    assert "GL_QUAD" not in namespace
    with pytest.raises(NameError):
        exec("glBegin(GL_QUAD)", namespace)


def test_book_mode_takes_the_printed_names_with_one_warning():
    glcompat.book_mode()
    with pytest.warns(glcompat.BookModeWarning, match="GL_QUADS"):
        namespace = {}
        exec("from glcompat.gl import *\nfrom glcompat.glu import *", namespace)
    assert namespace["GL_QUAD"] == c.GL_QUADS and namespace["GL_UNISIGNED_BYTE"] == c.GL_UNSIGNED_BYTE
    assert namespace["gluBuild2Dmipmaps"] is glu.gluBuild2DMipmaps
    with warnings.catch_warnings():
        warnings.simplefilter("error", glcompat.BookModeWarning)
        assert gl.GL_QUAD == c.GL_QUADS      # one warning per printed form


def test_vertex2f_with_three_coordinates(ctx):
    with pytest.raises(TypeError, match=r"glVertex2f\(x1, y1, z1\): three coordinates need glVertex3f"):
        gl.glVertex2f(0.1, 0.2, 0.3)
    glcompat.book_mode()
    with pytest.warns(glcompat.BookModeWarning, match="glVertex3f"):
        gl.glBegin(c.GL_TRIANGLES)
        gl.glColor3f(1, 0, 0)
        gl.glVertex2f(-1.0, -1.0, 0.5)
        gl.glVertex2f(1.0, -1.0, 0.5)
        gl.glVertex2f(-1.0, 1.0, 0.5)
        gl.glEnd()
    assert tuple(ctx.read_pixels()[60, 2]) == (255, 0, 0, 255)


def test_texgen_with_the_mode_as_pname(ctx):
    with pytest.raises(glcompat.GLError, match=r"glTexGeni\(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP\)") as info:
        gl.glTexGenfv(c.GL_S, c.GL_SPHERE_MAP, 0)
    assert info.value.err == c.GL_INVALID_ENUM
    assert gl.glGetTexGenfv(c.GL_S, c.GL_TEXTURE_GEN_MODE) == c.GL_EYE_LINEAR   # nothing changed
    glcompat.book_mode()
    with pytest.warns(glcompat.BookModeWarning, match="GL_TEXTURE_GEN_MODE"):
        gl.glTexGenfv(c.GL_T, c.GL_SPHERE_MAP, 0)
    assert gl.glGetTexGenfv(c.GL_T, c.GL_TEXTURE_GEN_MODE) == c.GL_SPHERE_MAP


def test_texel_array_a_third_too_small_is_always_an_error(mesa, ctx):
    """glubyte my_texels[512][512] as GL_RGB: 262144 bytes where 786432 are needed, in both modes.
    (Mesa itself reads past the end of such an array; PyOpenGL passes it on without a word.)"""
    my_texels = np.zeros((512, 512), np.uint8)
    for book in (False, True):
        glcompat.book_mode(book)
        with pytest.raises(glcompat.GLError, match=r"holds 262144 bytes.*needs 786432 bytes.*\(512, 512, 3\)") as info:
            gl.glTexImage2D(c.GL_TEXTURE_2D, 0, 3, 512, 512, 0, c.GL_RGB, c.GL_UNSIGNED_BYTE, my_texels)
        assert info.value.err == c.GL_INVALID_VALUE


def test_snippet_files_keep_the_printed_forms():
    """The ports are line for line: the printed (wrong) forms are in the files."""
    from pathlib import Path

    root = Path(__file__).parent.parent / "demos" / "chapter9"
    text = {p.stem: p.read_text() for p in root.glob("s9_*.py")}
    assert "glBegin(GL_QUAD)" in text["s9_5_texture"] and "glVertex2f(x1, y1, z1)" in text["s9_5_texture"]
    assert "GL_UNISIGNED_BYTE" in text["s9_5_texture"]
    assert "gluBuild2Dmipmaps(GL_TEXTURE_2D, 3, 64, 64, GL_RGB" in text["s9_5_mipmaps"]
    assert "glTexGenfv(GL_S, GL_SPHERE_MAP, 0)" in text["s9_6_sphere_map"]
    assert "glFogf(GL_FOG_MODE, GL_EXP)" in text["s9_9_fog"] and "glFogf(GL_FOG_DENSITY, 0.5)" in text["s9_9_fog"]
    assert "glBlendFunc(source_factor, destination_factor)" in text["s9_8_blending"]
