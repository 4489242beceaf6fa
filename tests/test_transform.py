"""Matrix functions: against their GL man-page / SGI GLU definitions in float64, and against the
matrices Mesa's fixed-function GL reports through glGetDoublev after the same calls."""
import math

import numpy as np
import pytest

import glcompat
from glcompat import constants as c
from glcompat import gl, glu
from glcompat import matrix as m


def test_rotate_is_the_man_page_matrix():
    angle, axis = 37.0, np.array([0.3, -1.2, 0.7])
    x, y, z = axis / np.linalg.norm(axis)
    cs, sn = math.cos(math.radians(angle)), math.sin(math.radians(angle))
    expected = np.array([
        [x * x * (1 - cs) + cs, x * y * (1 - cs) - z * sn, x * z * (1 - cs) + y * sn, 0],
        [y * x * (1 - cs) + z * sn, y * y * (1 - cs) + cs, y * z * (1 - cs) - x * sn, 0],
        [x * z * (1 - cs) - y * sn, y * z * (1 - cs) + x * sn, z * z * (1 - cs) + cs, 0],
        [0, 0, 0, 1]])
    np.testing.assert_allclose(m.rotate(angle, *axis), expected, rtol=0, atol=1e-15)
    assert m.rotate(30, 0, 0, 0) is None  # a zero axis changes nothing, as in Mesa


def test_frustum_ortho_perspective_definitions():
    l, r, b, t, n, f = -0.7, 0.4, -0.3, 0.6, 0.5, 9.0
    A, B, C, D = (r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -2 * f * n / (f - n)
    np.testing.assert_allclose(m.frustum(l, r, b, t, n, f), [[2 * n / (r - l), 0, A, 0], [0, 2 * n / (t - b), B, 0],
                                                            [0, 0, C, D], [0, 0, -1, 0]])
    np.testing.assert_allclose(m.ortho(l, r, b, t, n, f), [[2 / (r - l), 0, 0, -(r + l) / (r - l)],
                                                          [0, 2 / (t - b), 0, -(t + b) / (t - b)],
                                                          [0, 0, -2 / (f - n), -(f + n) / (f - n)], [0, 0, 0, 1]])
    fovy, aspect = 50.0, 1.3
    fct = 1 / math.tan(math.radians(fovy) / 2)
    np.testing.assert_allclose(m.perspective(fovy, aspect, n, f),
                               [[fct / aspect, 0, 0, 0], [0, fct, 0, 0], [0, 0, C, D], [0, 0, -1, 0]], atol=1e-15)


def test_look_at_maps_eye_to_origin_and_centre_to_minus_z():
    eye, centre = np.array([1.0, 2.0, 5.0]), np.array([0.5, -1.0, 0.0])
    mat = m.look_at(eye, centre, (0, 1, 0))
    np.testing.assert_allclose(mat @ np.append(eye, 1), [0, 0, 0, 1], atol=1e-14)
    v = mat @ np.append(centre, 1)
    np.testing.assert_allclose(v[:2], 0, atol=1e-14)
    assert v[2] == pytest.approx(-np.linalg.norm(centre - eye))


def test_project_unproject_round_trip_and_singular():
    model = m.look_at((1, 2, 3), (0, 0, 0), (0, 1, 0))
    proj = m.perspective(60, 1.5, 0.1, 100)
    view = (10, 20, 300, 200)
    win = m.project((0.3, -0.2, 0.4), model, proj, view)
    np.testing.assert_allclose(m.unproject(win, model, proj, view), (0.3, -0.2, 0.4), atol=1e-12)
    assert m.unproject(win, np.zeros((4, 4)), proj, view) is None


def _ops(g, u):
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    u.gluPerspective(47.0, 1.25, 0.3, 40.0)
    g.glFrustum(-1.1, 0.9, -0.8, 1.2, 0.5, 30.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    u.gluLookAt(2, 3, 7, 0.5, 0, 0, 0.1, 1, 0)
    g.glTranslatef(0.25, -1.5, 3.0)
    g.glRotated(33.0, 0.2, 1.0, -0.4)
    g.glPushMatrix()
    g.glScalef(1.5, 0.5, -2.0)
    g.glMultMatrixf([1, 0.1, 0, 0, 0.2, 1, 0, 0, 0, 0.3, 1, 0, 0.5, 0.6, 0.7, 1])
    mv = g.glGetDoublev(g.GL_MODELVIEW_MATRIX)
    g.glPopMatrix()
    g.glOrtho(-3, 4, -2, 5, -1, 9)
    g.glLoadTransposeMatrixd([1, 0, 0, 2, 0, 1, 0, 3, 0, 0, 1, 4, 0, 0, 0, 1])
    g.glMatrixMode(g.GL_TEXTURE)
    g.glRotatef(10, 0, 0, 1)
    g.glViewport(3, 4, 50, 40)
    g.glDepthRange(0.25, 0.75)
    win = u.gluProject(0.3, 0.2, -0.1)
    obj = u.gluUnProject(20.5, 30.5, 0.4)
    return {"mv": mv, "mv2": g.glGetDoublev(g.GL_MODELVIEW_MATRIX), "proj": g.glGetDoublev(g.GL_PROJECTION_MATRIX),
            "tex": g.glGetFloatv(g.GL_TEXTURE_MATRIX), "viewport": g.glGetIntegerv(g.GL_VIEWPORT),
            "range": g.glGetDoublev(g.GL_DEPTH_RANGE), "win": win, "obj": obj,
            "depths": [int(g.glGetIntegerv(p)) for p in (g.GL_MODELVIEW_STACK_DEPTH, g.GL_PROJECTION_STACK_DEPTH,
                                                          g.GL_MAX_MODELVIEW_STACK_DEPTH,
                                                          g.GL_MAX_PROJECTION_STACK_DEPTH,
                                                          g.GL_MAX_TEXTURE_STACK_DEPTH)]}


def test_matrices_match_mesa(mesa, ctx):
    """Mesa keeps matrices in float32, we keep float64: agreement to float32 precision."""
    _, expected = mesa.render(_ops, 64, 64)
    got = _ops(gl, glu)
    for key in ("mv", "mv2", "proj", "tex", "range"):
        assert got[key].shape == expected[key].shape and got[key].dtype == expected[key].dtype, key
        np.testing.assert_allclose(got[key], expected[key], rtol=2e-6, atol=2e-6, err_msg=key)
    assert list(got["viewport"]) == list(expected["viewport"])
    np.testing.assert_allclose(got["win"], expected["win"], rtol=1e-5)
    np.testing.assert_allclose(got["obj"], expected["obj"], rtol=1e-4, atol=1e-5)
    assert got["depths"] == expected["depths"]


def test_matrix_arithmetic_is_float64(ctx):
    gl.glLoadIdentity()
    for _ in range(1000):
        gl.glTranslated(1e-9, 0, 0)
    assert gl.glGetDoublev(c.GL_MODELVIEW_MATRIX)[3][0] == pytest.approx(1e-6, rel=1e-9)


def test_unproject_singular_raises_value_error(ctx):
    with pytest.raises(ValueError, match="Projection failed"):
        glu.gluUnProject(1, 2, 0.5, np.zeros((4, 4)), np.eye(4), (0, 0, 8, 8))


def test_matrix_mode_selects_stack(ctx):
    gl.glMatrixMode(c.GL_PROJECTION)
    gl.glTranslatef(1, 2, 3)
    gl.glMatrixMode(c.GL_MODELVIEW)
    assert np.array_equal(gl.glGetFloatv(c.GL_MODELVIEW_MATRIX), np.eye(4, dtype=np.float32))
    assert list(gl.glGetFloatv(c.GL_PROJECTION_MATRIX)[3]) == [1, 2, 3, 1]


_SLANTED_FLOOR = ((-2, 0, 2), (2, 0, 2), (2, 0, -2))


def _blended_per_vertex_colour(place, vertices):
    """One triangle whose vertices all carry colour (0.6, 0.6, 0.7, 0.7), blended over orange: every
    fragment's colour is the same up to the last bits of its perspective interpolation, and alpha
    0.7 (178.5/255) sits on a rounding edge, so those last bits show in the blend."""
    def scene(g, u):
        g.glClearColor(207 / 255, 92 / 255, 46 / 255, 1)
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        g.glEnable(g.GL_BLEND)
        g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
        place(g, u)
        g.glBegin(g.GL_TRIANGLES)
        for v in vertices:
            g.glColor4f(0.6, 0.6, 0.7, 0.7)
            g.glVertex4f(*v)
        g.glEnd()
    return scene


def test_interpolation_matches_mesa_from_clip_coordinates(differential):
    """With identity matrices the clip coordinates are the vertices' own on both sides, and the
    interpolated colours agree with Mesa to the last bit."""
    clip = ((-1.2, -0.9, 0.5, 1.5), (1.3, -1.0, 0.6, 1.6), (0.9, 3.0, 5.0, 6.1))
    differential(_blended_per_vertex_colour(lambda g, u: None, clip), 160, 120, bar=1.0, tol=0)


@pytest.mark.xfail(strict=True, reason="0.9137 of pixels within 1/255 (max diff 2): Mesa multiplies its matrix "
                                       "stacks in float32, glcompat in float64, so the clip coordinates differ "
                                       "in their last bits and so does the perspective interpolation")
def test_interpolation_matches_mesa_through_the_matrix_stacks(differential):
    def place(g, u):
        g.glMatrixMode(g.GL_PROJECTION)
        u.gluPerspective(45, 1.33, 0.1, 100)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glTranslatef(0, -0.8, -6)
        g.glRotatef(25, 1, 0, 0)
    differential(_blended_per_vertex_colour(place, [v + (1,) for v in _SLANTED_FLOOR]), 160, 120)
