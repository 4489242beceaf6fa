"""Where PyOpenGL is lenient, glcompat is too: three values for a four-valued light, material, light
model, texture environment or texgen parameter (completed with alpha or w = 1.0, a plane's d = 0.0,
one ShortArrayWarning per line of the program), a str as image data; and where PyOpenGL refuses,
glcompat refuses with a message naming the call."""
import warnings

import numpy as np
import pytest

import glcompat
from glcompat import gl
from glcompat.errors import ShortArrayWarning


def calls(g):
    """name -> a call PyOpenGL takes or refuses."""
    return {
        "glLightfv, 3 colour values": lambda: g.glLightfv(g.GL_LIGHT0, g.GL_AMBIENT, [0.1, 0.2, 0.3]),
        "glLightfv, 3 position values": lambda: g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, [0.1, 0.2, 0.3]),
        "glMaterialfv, 3 values": lambda: g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE, [0.1, 0.2, 0.3]),
        "glLightModelfv, 3 values": lambda: g.glLightModelfv(g.GL_LIGHT_MODEL_AMBIENT, [0.1, 0.2, 0.3]),
        "glTexEnvfv colour, 3 values": lambda: g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, (1, 0, 0)),
        "glTexGenfv plane, 3 values": lambda: g.glTexGenfv(g.GL_S, g.GL_OBJECT_PLANE, [1, 0, 0]),
        "glTexImage2D, str data": lambda: g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 2, 2, 0, g.GL_RGB,
                                                         g.GL_UNSIGNED_BYTE, "\x00" * 16),
        "glTexImage2D, nested lists": lambda: g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA, 2, 2, 0, g.GL_RGBA,
                                                             g.GL_UNSIGNED_BYTE, [[[0, 0, 0, 0]] * 2] * 2),
        "glFogf, an enum": lambda: g.glFogf(g.GL_FOG_MODE, g.GL_LINEAR),
        "glColor4fv, 3 values": lambda: g.glColor4fv((1, 0, 0)),
        "glClipPlane, 3 values": lambda: g.glClipPlane(g.GL_CLIP_PLANE0, [1, 0, 0]),
        "glVertex3fv, 2 values": lambda: g.glVertex3fv([1, 2]),
        "glNormal3f, a str": lambda: g.glNormal3f("1", 0, 0),
        "glMultMatrixf, 12 values": lambda: g.glMultMatrixf([1] * 12),
    }


def _accepted(g):
    out = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ShortArrayWarning)
        for name, call in calls(g).items():
            try:
                call()
                out[name] = None
            except Exception as error:   # PyOpenGL's refusal, or glcompat's
                out[name] = error
    return out


def test_glcompat_takes_what_pyopengl_takes_and_refuses_what_it_refuses(mesa):
    """Each call of the table, on PyOpenGL + Mesa and on glcompat: taken by both or refused by both
    (glcompat naming the call in a ValueError or TypeError, as PyOpenGL refuses with those)."""
    _, theirs = mesa.render(lambda g, u: _accepted(g), 8, 8)
    with glcompat.create_context(8, 8):
        ours = _accepted(gl)
    assert {n: e is None for n, e in ours.items()} == {n: e is None for n, e in theirs.items()}
    assert sum(e is None for e in ours.values()) == 9
    for name, error in ours.items():
        if error is not None:
            assert isinstance(error, (ValueError, TypeError)) and str(error).startswith("gl"), (name, error)


def test_three_light_and_material_values_light_as_four_with_alpha_one(differential):
    def scene(g, u, short):
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        values = (lambda *v: list(v)) if short else (lambda *v: list(v) + [1.0])
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ShortArrayWarning)
            g.glLightfv(g.GL_LIGHT0, g.GL_DIFFUSE, values(0.9, 0.6, 0.3))
            g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, values(0.5, 0.5, 2.0))   # w = 1: a positional light
            g.glMaterialfv(g.GL_FRONT, g.GL_AMBIENT_AND_DIFFUSE, values(0.7, 0.8, 0.9))
            g.glLightModelfv(g.GL_LIGHT_MODEL_AMBIENT, values(0.2, 0.1, 0.1))
        u.gluSphere(u.gluNewQuadric(), 0.8, 24, 16)
    differential(lambda g, u: scene(g, u, False))
    with glcompat.create_context(64, 64) as ctx:
        scene(gl, glcompat.glu, True)
        short = ctx.read_pixels()
    with glcompat.create_context(64, 64) as ctx:
        scene(gl, glcompat.glu, False)
        full = ctx.read_pixels()
    assert np.array_equal(short, full)


def test_one_warning_a_line_of_the_program():
    with glcompat.create_context(4, 4), warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("default")
        for _ in range(3):
            gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0.1, 0.2, 0.3])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, [0.1, 0.2, 0.3])
    short = [w for w in caught if issubclass(w.category, ShortArrayWarning)]
    assert len(short) == 2 and all(w.filename == __file__ for w in short)
    assert "glLightfv(GL_AMBIENT" in str(short[0].message) and "taken as 1.0" in str(short[0].message)


UNKEPT_CAPS = ["GL_POINT_SPRITE", "GL_COLOR_SUM", "GL_INDEX_LOGIC_OP"]


@pytest.mark.parametrize("cap", UNKEPT_CAPS)
def test_a_gl_capability_glcompat_does_not_emulate_is_named_never_an_invalid_enum(mesa, cap):
    """Mesa takes each of them; glcompat's glEnable raises NotImplementedError naming the cap and its
    feature, and glDisable / glIsEnabled answer as GL does for a capability that is off."""
    value = getattr(gl, cap)
    _, mesa_enabled = mesa.render(lambda g, u: (g.glDisable(value), g.glIsEnabled(value))[1], 4, 4)
    with glcompat.create_context(4, 4):
        with pytest.raises(NotImplementedError, match=rf"glEnable\({cap} .*not emulated yet"):
            gl.glEnable(value)
        gl.glDisable(value)
        assert gl.glIsEnabled(value) == mesa_enabled == 0
        assert gl.glGetError() == gl.GL_NO_ERROR


@pytest.mark.parametrize("pname", ["GL_SAMPLE_COVERAGE_VALUE", "GL_INDEX_CLEAR_VALUE",
                                   "GL_CURRENT_SECONDARY_COLOR"])
def test_a_query_of_state_glcompat_does_not_keep_names_its_feature(pname):
    with glcompat.create_context(4, 4), pytest.raises(NotImplementedError, match=rf"{pname} .*not emulated yet"):
        gl.glGetFloatv(getattr(gl, pname))


def test_framebuffer_queries_answer_as_mesa_does(mesa):
    """Including multisampling, which is state only where the framebuffer has no sample buffers."""
    names = ["GL_MULTISAMPLE", "GL_SAMPLE_BUFFERS", "GL_RGBA_MODE", "GL_INDEX_MODE", "GL_STEREO", "GL_AUX_BUFFERS", "GL_RENDER_MODE",
             "GL_LIST_MODE", "GL_GENERATE_MIPMAP_HINT"]

    def scene(g, u):
        g.glHint(g.GL_GENERATE_MIPMAP_HINT, g.GL_NICEST)
        first = [int(g.glGetIntegerv(getattr(g, n))) for n in names]
        g.glDisable(g.GL_MULTISAMPLE)
        g.glEnable(g.GL_SAMPLE_ALPHA_TO_COVERAGE)
        return first + [g.glIsEnabled(g.GL_MULTISAMPLE), g.glIsEnabled(g.GL_SAMPLE_ALPHA_TO_COVERAGE)]
    _, theirs = mesa.render(scene, 4, 4)
    with glcompat.create_context(4, 4):
        assert scene(gl, glcompat.glu) == theirs
