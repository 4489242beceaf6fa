"""Every error path: the GL error each bad call sets (as the GL 1.5 spec says, and as Mesa does),
GLError in checking mode, NotImplementedError for what glcompat does not emulate."""
import numpy as np
import pytest

import glcompat
from glcompat import constants as c
from glcompat import gl, glu
from error_sequences import run_sequence

E, V, O = c.GL_INVALID_ENUM, c.GL_INVALID_VALUE, c.GL_INVALID_OPERATION
OVER, UNDER, OK = c.GL_STACK_OVERFLOW, c.GL_STACK_UNDERFLOW, c.GL_NO_ERROR

# (name, [(call, args), ...], the glGetError values after each call outside glBegin/glEnd)
CASES = [
    # Mesa's compatibility profile also takes the GL 3.2 adjacency modes (10-13) and GL_PATCHES (14):
    # GL 1.x knows only 0-9, so 10 is GL_INVALID_ENUM here (tested below, without Mesa).
    ("begin_bad_mode", [("glBegin", [15]), ("glBegin", [0x1234])], [E, E]),
    ("end_without_begin", [("glEnd", [])], [O]),
    ("nested_begin", [("glBegin", [c.GL_TRIANGLES]), ("glBegin", [c.GL_LINES]), ("glEnd", [])], [None, None, O]),
    ("state_inside_begin", [("glBegin", [c.GL_QUADS]), ("glTranslatef", [1, 2, 3]), ("glEnd", [])], [None, None, O]),
    ("matrix_mode_inside_begin", [("glBegin", [c.GL_POINTS]), ("glMatrixMode", [c.GL_PROJECTION]),
                                  ("glEnd", []), ("glGetIntegerv", [c.GL_MATRIX_MODE])], [None, None, O, OK]),
    ("clear_inside_begin", [("glBegin", [c.GL_LINES]), ("glClear", [c.GL_COLOR_BUFFER_BIT]), ("glEnd", [])],
     [None, None, O]),
    ("push_inside_begin", [("glBegin", [c.GL_LINES]), ("glPushMatrix", []), ("glEnd", []), ("glPopMatrix", [])],
     [None, None, O, UNDER]),
    ("matrix_mode_bad", [("glMatrixMode", [0x1234]), ("glMatrixMode", [c.GL_TEXTURE])], [E, OK]),
    ("modelview_overflow", [("glPushMatrix", [])] * 32, [OK] * 31 + [OVER]),
    ("projection_overflow", [("glMatrixMode", [c.GL_PROJECTION])] + [("glPushMatrix", [])] * 32,
     [OK] * 32 + [OVER]),
    ("texture_overflow", [("glMatrixMode", [c.GL_TEXTURE])] + [("glPushMatrix", [])] * 10, [OK] * 10 + [OVER]),
    ("underflow", [("glPopMatrix", []), ("glMatrixMode", [c.GL_PROJECTION]), ("glPopMatrix", [])],
     [UNDER, OK, UNDER]),
    ("viewport_negative", [("glViewport", [0, 0, -1, 5]), ("glViewport", [0, 0, 4, -5]), ("glViewport", [-3, -3, 4, 4])],
     [V, V, OK]),
    ("scissor_negative", [("glScissor", [0, 0, -1, 5])], [V]),
    ("point_size", [("glPointSize", [0.0]), ("glPointSize", [-1.0]), ("glPointSize", [2.5])], [V, V, OK]),
    ("line_width", [("glLineWidth", [0.0]), ("glLineWidth", [-2.0]), ("glLineWidth", [3.0])], [V, V, OK]),
    ("enums", [("glDepthFunc", [c.GL_ADD]), ("glCullFace", [c.GL_LEFT]), ("glFrontFace", [c.GL_FRONT]),
               ("glShadeModel", [c.GL_LINE]), ("glPolygonMode", [c.GL_LEFT, c.GL_LINE]),
               ("glPolygonMode", [c.GL_FRONT_AND_BACK, c.GL_FRONT]), ("glHint", [c.GL_FOG, c.GL_NICEST]),
               ("glHint", [c.GL_FOG_HINT, c.GL_FOG])], [E] * 8),
    ("enable_bad_cap", [("glEnable", [0x1234]), ("glDisable", [0x1234]), ("glIsEnabled", [0x1234])], [E, E, E]),
    ("clear_bad_bits", [("glClear", [0x1]), ("glClear", [c.GL_COLOR_BUFFER_BIT | 0x20])], [V, V]),
    ("frustum", [("glFrustum", [-1, 1, -1, 1, 0, 10]), ("glFrustum", [-1, 1, -1, 1, -1, 10]),
                 ("glFrustum", [1, 1, -1, 1, 1, 10]), ("glFrustum", [-1, 1, 2, 2, 1, 10]),
                 ("glFrustum", [-1, 1, -1, 1, 5, 5])], [V] * 5),
    ("ortho", [("glOrtho", [1, 1, -1, 1, 0, 10]), ("glOrtho", [-1, 1, 0, 0, 1, 10]), ("glOrtho", [-1, 1, -1, 1, 2, 2]),
               ("glOrtho", [-1, 1, -1, 1, 1, -1])], [V, V, V, OK]),
    ("attrib_stack", [("glPopAttrib", [])] + [("glPushAttrib", [c.GL_ALL_ATTRIB_BITS])] * 17,
     [UNDER] + [OK] * 16 + [OVER]),
    ("first_error_sticks", [("glBegin", [c.GL_LINES]), ("glPushMatrix", []), ("glMatrixMode", [0x9999]),
                            ("glEnd", []), ("glEnd", [])], [None, None, None, O, O]),
    ("get_error_inside_begin", [("glBegin", [c.GL_LINES]), ("glGetError", []), ("glEnd", [])], [None, None, O]),
    ("rect_inside_begin", [("glBegin", [c.GL_LINES]), ("glRectf", [0, 0, 1, 1]), ("glEnd", [])], [None, None, O]),
    # Mesa's range checks are comparisons that NaN passes: it takes every one of these
    ("nan_parameters", [("glPointSize", [float("nan")]), ("glLineWidth", [float("nan")]),
                        ("glFogf", [c.GL_FOG_DENSITY, float("nan")]),
                        ("glLightf", [c.GL_LIGHT0, c.GL_SPOT_CUTOFF, float("nan")]),
                        ("glLightf", [c.GL_LIGHT0, c.GL_SPOT_EXPONENT, float("nan")]),
                        ("glLightf", [c.GL_LIGHT0, c.GL_LINEAR_ATTENUATION, float("nan")]),
                        ("glMaterialf", [c.GL_FRONT, c.GL_SHININESS, float("nan")])], [OK] * 7),
    ("copy_tex_sub_image_negative", [
        ("glTexImage2D", [c.GL_TEXTURE_2D, 0, c.GL_RGBA, 4, 4, 0, c.GL_RGBA, c.GL_UNSIGNED_BYTE, None]),
        ("glCopyTexSubImage2D", [c.GL_TEXTURE_2D, 0, 0, 0, 0, 0, -1, 2]),
        ("glCopyTexSubImage2D", [c.GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, -1]),
        ("glCopyTexSubImage2D", [c.GL_TEXTURE_2D, 0, 1, 1, 0, 0, 2, 2])], [OK, V, V, OK]),
]


def _glcompat_codes(seq, checking):
    glcompat.ERROR_CHECKING = checking
    try:
        with glcompat.create_context(16, 16):
            return run_sequence(gl, glu, seq)
    finally:
        glcompat.ERROR_CHECKING = True


@pytest.mark.parametrize("checking", [True, False], ids=["raising", "record-only"])
@pytest.mark.parametrize("name,seq,expected", CASES, ids=[c_[0] for c_ in CASES])
def test_error_codes_follow_the_spec(name, seq, expected, checking):
    assert _glcompat_codes(seq, checking) == expected


@pytest.mark.parametrize("name,seq,expected", CASES, ids=[c_[0] for c_ in CASES])
def test_error_codes_match_mesa(mesa, name, seq, expected):
    """The same sequence on Mesa's fixed-function GL leaves the same errors."""
    _, codes = mesa.render(lambda gl_, glu_: run_sequence(gl_, glu_, seq), 16, 16)
    assert codes == _glcompat_codes(seq, True)


def test_glbegin_takes_only_gl1_modes(ctx):
    for mode in (10, 13, 14):
        with pytest.raises(glcompat.GLError, match="GL_POINTS..GL_POLYGON"):
            gl.glBegin(mode)


def test_error_inside_begin_raises_at_glend(ctx):
    gl.glBegin(c.GL_LINES)
    gl.glTranslatef(1, 2, 3)  # recorded, not raised: as PyOpenGL, which checks nothing inside
    with pytest.raises(glcompat.GLError, match="glTranslatef is not allowed between glBegin and glEnd") as info:
        gl.glEnd()
    assert info.value.baseOperation == "glEnd" and info.value.err == c.GL_INVALID_OPERATION


def test_glerror_raised_by_default(ctx):
    with pytest.raises(glcompat.GLError) as info:
        gl.glMatrixMode(0x1234)
    err = info.value
    assert err.err == c.GL_INVALID_ENUM and err.baseOperation == "glMatrixMode"
    assert err.description == b"invalid enumerant"
    assert "GL_MODELVIEW" in err.message and "0x1234" in err.message
    assert gl.glGetError() == c.GL_NO_ERROR  # consumed, as PyOpenGL's checker consumes it


def test_glerror_messages_name_expected_and_given(ctx):
    with pytest.raises(glcompat.GLError, match=r"width and height must be >= 0, got -1 x 5"):
        gl.glViewport(0, 0, -1, 5)
    with pytest.raises(glcompat.GLError, match=r"GL_LESS.*got GL_ADD"):
        gl.glDepthFunc(c.GL_ADD)
    with pytest.raises(glcompat.GLError, match=r"stack is full \(32"):
        for _ in range(40):
            gl.glPushMatrix()


def test_record_only_mode_keeps_first_error(ctx):
    glcompat.ERROR_CHECKING = False
    try:
        gl.glPopMatrix()
        gl.glMatrixMode(0x1234)
        assert gl.glGetError() == c.GL_STACK_UNDERFLOW
        assert gl.glGetError() == c.GL_NO_ERROR
    finally:
        glcompat.ERROR_CHECKING = True


def test_failed_call_changes_nothing(ctx):
    gl.glViewport(1, 2, 30, 40)
    with pytest.raises(glcompat.GLError):
        gl.glViewport(0, 0, -5, 5)
    assert list(gl.glGetIntegerv(c.GL_VIEWPORT)) == [1, 2, 30, 40]


@pytest.mark.parametrize("name", ["glSecondaryColor3f", "glPolygonStipple", "glColorTable", "glConvolutionFilter2D",
                                  "glIndexi", "glDrawBuffers", "glStencilFuncSeparate"])
def test_not_emulated_raise_not_implemented(ctx, name):
    with pytest.raises(NotImplementedError, match=name):
        getattr(gl, name)(1, 2, 3)


def test_not_emulated_caps_and_buffers(ctx):
    with pytest.raises(NotImplementedError, match="GL_POLYGON_STIPPLE"):
        gl.glEnable(c.GL_POLYGON_STIPPLE)
    gl.glDisable(c.GL_POLYGON_STIPPLE)  # disabling what is not emulated is harmless


@pytest.mark.parametrize("call", [
    lambda: gl.glTranslatef("x", 0, 0), lambda: gl.glLoadMatrixf([1, 2, 3]), lambda: gl.glLoadMatrixf(None),
    lambda: gl.glViewport("a", 0, 1, 1), lambda: gl.glColor3f(1, 2), lambda: gl.glVertex3fv((1, 2)),
    lambda: gl.glColor3ub(1, 2, 3, 4), lambda: gl.glClearColor(None, 0, 0, 0),
])
def test_python_type_errors(ctx, call):
    with pytest.raises((TypeError, ValueError)):
        call()
    gl.glBegin(c.GL_TRIANGLES)  # a clean frame afterwards
    gl.glColor3f(0, 1, 0)
    gl.glVertex2f(-1, -1); gl.glVertex2f(1, -1); gl.glVertex2f(-1, 1)
    gl.glEnd()
    img = ctx.read_pixels()
    assert tuple(img[60, 2]) == (0, 255, 0, 255) and not img[2, 60].any()


def _clean_frame_is_clean(ctx):
    """After bad input, a plain frame draws as on a fresh context."""
    gl.glMatrixMode(c.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(c.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glViewport(0, 0, 64, 64)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(c.GL_COLOR_BUFFER_BIT)
    gl.glBegin(c.GL_TRIANGLES)
    gl.glColor3f(0, 1, 0)
    gl.glVertex2f(-1, -1); gl.glVertex2f(1, -1); gl.glVertex2f(-1, 1)
    gl.glEnd()
    img = ctx.read_pixels()
    assert tuple(img[60, 2]) == (0, 255, 0, 255) and not img[2, 60].any()
    assert np.isfinite(img).all()


NAN, INF = float("nan"), float("inf")
BAD_DRAWS = {
    "nan_vertex": lambda: (gl.glBegin(c.GL_TRIANGLES), gl.glVertex3f(NAN, 0, 0), gl.glVertex3f(1, 0, 0),
                           gl.glVertex3f(0, 1, 0), gl.glEnd()),
    "inf_vertex": lambda: (gl.glBegin(c.GL_QUADS), gl.glVertex2f(INF, 0), gl.glVertex2f(1, -INF), gl.glVertex2f(1, 1),
                           gl.glVertex2f(0, 1), gl.glEnd()),
    "nan_color": lambda: (gl.glBegin(c.GL_TRIANGLES), gl.glColor3f(NAN, 0.5, INF), gl.glVertex2f(0, 0),
                          gl.glVertex2f(1, 0), gl.glVertex2f(0, 1), gl.glEnd()),
    "nan_matrix": lambda: (gl.glLoadMatrixf([NAN] * 16), gl.glRectf(0, 0, 1, 1)),
    "inf_rotate": lambda: (gl.glRotatef(INF, 0, 0, 1), gl.glRectf(0, 0, 1, 1)),
    "singular_modelview": lambda: (gl.glScalef(0, 0, 0), gl.glRectf(0, 0, 1, 1)),
    "zero_viewport": lambda: (gl.glViewport(0, 0, 0, 0), gl.glRectf(-1, -1, 1, 1)),
    "huge_viewport": lambda: (gl.glViewport(-100000, -100000, 10 ** 9, 10 ** 9), gl.glRectf(-1, -1, 1, 1)),
    "nan_fog_and_depth": lambda: (gl.glEnable(c.GL_FOG), gl.glFogf(c.GL_FOG_START, NAN), gl.glRectf(0, 0, 1, 1),
                                  gl.glDisable(c.GL_FOG)),
}


@pytest.mark.parametrize("name", sorted(BAD_DRAWS))
def test_bad_numbers_never_damage_later_frames(ctx, name):
    try:
        BAD_DRAWS[name]()
        ctx.read_pixels()
    except (glcompat.GLError, TypeError, ValueError):
        pass  # a clear error is fine too; a crash or a hang is not
    _clean_frame_is_clean(ctx)


def _between_begin_end(call, *args):
    """``call(*args)`` inside glBegin/glEnd; glEnd runs even when the call raises (as a program's
    own try/finally would: the primitive stays open after an exception, as in GL)."""
    gl.glBegin(c.GL_POINTS)
    try:
        call(*args)
    finally:
        gl.glEnd()


BAD_TYPES = [
    lambda: _between_begin_end(gl.glVertex3fv, "abc"), lambda: gl.glColor4fv(None), lambda: gl.glLoadMatrixd(np.zeros((3, 3))),
    lambda: gl.glMultMatrixf("x" * 16), lambda: gl.glLightfv(c.GL_LIGHT0, c.GL_POSITION, (1, 2)),
    lambda: gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGB, 2, 2, 0, c.GL_RGB, c.GL_UNSIGNED_BYTE, ["a"] * 12),
    lambda: gl.glClipPlane(c.GL_CLIP_PLANE0, (1, 2, 3)), lambda: gl.glFogfv(c.GL_FOG_COLOR, None),
    lambda: gl.glViewport(None, 0, 1, 1), lambda: gl.glDrawElements(c.GL_TRIANGLES, 3, c.GL_UNSIGNED_INT, "abc"),
]


@pytest.mark.parametrize("call", BAD_TYPES)
def test_python_kinds_of_bad_input(ctx, call):
    """A clear error -- at the call, or for vertex data at the next draw (glVertex only appends) --
    and a clean frame after it."""
    with pytest.raises((TypeError, ValueError, glcompat.GLError)):
        call()
        gl.glBegin(c.GL_POINTS)
        gl.glEnd()
        ctx.read_pixels()
    _clean_frame_is_clean(ctx)


def _spot(g, exponent=1.0, cutoff=30.0):
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0, 0, 1, 1))
    g.glLightf(g.GL_LIGHT0, g.GL_SPOT_CUTOFF, cutoff)
    g.glLightf(g.GL_LIGHT0, g.GL_SPOT_EXPONENT, exponent)
    g.glMaterialfv(g.GL_FRONT, g.GL_SPECULAR, (1, 1, 1, 1))


def _lit_quad(g):
    g.glNormal3f(0, 0, 1)
    g.glBegin(g.GL_QUADS)
    g.glVertex2f(-0.8, -0.7); g.glVertex2f(0.75, -0.8); g.glVertex2f(0.8, 0.7); g.glVertex2f(-0.7, 0.8)
    g.glEnd()


# What Mesa draws with NaN (or infinite) parameters it takes; glcompat draws the same.
NAN_SCENES = {
    "spot_cutoff": lambda g: (_spot(g, cutoff=NAN), _lit_quad(g)),        # the spot lights nothing
    "spot_exponent": lambda g: (_spot(g, exponent=NAN), _lit_quad(g)),    # NaN colours: saturated to white
    "shininess": lambda g: (_spot(g, cutoff=180.0), g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, NAN),
                            _lit_quad(g)),                                # Mesa's LIT clamp makes it 128
    "fog_density": lambda g: (g.glEnable(g.GL_FOG), g.glFogi(g.GL_FOG_MODE, g.GL_EXP), g.glFogf(g.GL_FOG_DENSITY, NAN),
                              g.glColor3f(1, 0, 0), _lit_quad(g)),        # all fog colour
    "point_size": lambda g: (g.glPointSize(NAN), g.glBegin(g.GL_POINTS), g.glVertex2f(0.01, 0.01), g.glEnd(),
                             g.glRectf(-0.9, -0.9, -0.5, -0.5)),         # one pixel
    "line_width": lambda g: (g.glLineWidth(NAN), g.glBegin(g.GL_LINES), g.glVertex2f(-0.5, 0.01),
                             g.glVertex2f(0.5, 0.21), g.glEnd(), g.glRectf(-0.9, -0.9, -0.5, -0.5)),   # one pixel
    "rotate_nan_x_axis": lambda g: (g.glRotatef(30, NAN, 0, 0), g.glRectf(-0.5, -0.5, 0.5, 0.5)),  # about +x
    "rotate_inf_axis": lambda g: (g.glRotatef(30, 0, -INF, 0), g.glRectf(-0.5, -0.5, 0.5, 0.5)),   # about -y
    "rotate_nan_axis": lambda g: (g.glRotatef(30, NAN, 1, 0), g.glRectf(-0.5, -0.5, 0.5, 0.5),
                                  g.glLoadIdentity(), g.glRectf(0.6, 0.6, 0.9, 0.9)),             # NaN matrix
    "rotate_nan_angle": lambda g: (g.glRotatef(NAN, 0, 0, 1), g.glRectf(-0.5, -0.5, 0.5, 0.5),
                                   g.glLoadIdentity(), g.glRectf(0.6, 0.6, 0.9, 0.9)),            # NaN matrix
    "rotate_tiny_axis": lambda g: (g.glRotatef(30, 1e-5, 1e-5, 0), g.glRectf(-0.5, -0.5, 0.5, 0.5)),  # ignored
}


@pytest.mark.parametrize("name", sorted(NAN_SCENES))
def test_nan_parameters_draw_as_in_mesa(differential, name):
    differential(lambda g, u: NAN_SCENES[name](g), 32, 32)


def _point(g, vertex):
    g.glBegin(g.GL_POINTS)
    try:
        vertex()
    finally:
        g.glEnd()
    g.glFlush()


# Numeric strings: PyOpenGL's ctypes arguments refuse them (ctypes.ArgumentError, or TypeError for
# arrays), and float() would take them.  glcompat raises TypeError: at the call, or for immediate-mode
# values at the next flush (glColor and glVertex only store what they are given).
STRING_CALLS = {
    "glTranslatef": lambda g: g.glTranslatef("0.5", 0, 0),
    "glRotatef": lambda g: g.glRotatef("30", 0, 0, 1),
    "glOrtho": lambda g: g.glOrtho("0", 1, 0, 1, -1, 1),
    "glLoadMatrixf": lambda g: g.glLoadMatrixf(["1"] * 16),
    "glLightf": lambda g: g.glLightf(g.GL_LIGHT0, g.GL_SPOT_EXPONENT, "0.5"),
    "glLightfv": lambda g: g.glLightfv(g.GL_LIGHT0, g.GL_DIFFUSE, ("0.5", 0, 0, 1)),
    "glMaterialf": lambda g: g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, "5"),
    "glFogf": lambda g: g.glFogf(g.GL_FOG_DENSITY, "0.5"),
    "glClearColor": lambda g: g.glClearColor("0.5", 0, 0, 1),
    "glTexParameterf": lambda g: g.glTexParameterf(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_LOD, "0.5"),
    "glPointSize": lambda g: g.glPointSize("2"),
    "glViewport": lambda g: g.glViewport("0", 0, 8, 8),
    "glEnable": lambda g: g.glEnable("3042"),
    "glColor3f": lambda g: (g.glColor3f("0.5", 0, 0), g.glRectf(0, 0, 1, 1), g.glFlush()),
    "glColor3d": lambda g: g.glColor3d("0.5", 0, 0),
    "glVertex2f": lambda g: _point(g, lambda: g.glVertex2f("0.5", 0)),
    "glVertex3fv": lambda g: _point(g, lambda: g.glVertex3fv(("0.5", 0, 0))),
    "glVertex3d": lambda g: _point(g, lambda: g.glVertex3d("0.5", 0, 0)),
    "glTexCoord2f": lambda g: (g.glTexCoord2f("0.5", 0), g.glRectf(0, 0, 1, 1), g.glFlush()),
    "glNormal3f": lambda g: (g.glNormal3f("0.5", 0, 1), g.glRectf(0, 0, 1, 1), g.glFlush()),
    "glRectf": lambda g: g.glRectf("0", 0, 1, 1),
}


def _raised(g, call):
    try:
        call(g)
    except Exception as error:   # PyOpenGL: ctypes.ArgumentError or TypeError
        if g is gl and g.glGetError() != c.GL_NO_ERROR:
            return "GL error"
        return "TypeError" if isinstance(error, TypeError) else type(error).__name__
    return "accepted"


def test_numeric_strings_are_refused_as_in_pyopengl(mesa, ctx):
    _, expected = mesa.render(lambda g, u: {k: _raised(g, f) for k, f in STRING_CALLS.items()}, 8, 8)
    glcompat.make_current(ctx)
    got = {}
    for name, call in STRING_CALLS.items():
        got[name] = _raised(gl, call)
        gl.glColor3f(1, 1, 1)    # a clean current state for the next call
    assert set(expected.values()) <= {"ArgumentError", "TypeError"}, expected
    assert got == dict.fromkeys(STRING_CALLS, "TypeError")
