"""The mapping compositions of 9.2 (Examples 9.1, 9.2): round trips in float64, closed forms, and
ViewProjection against libGLU's gluProject / gluUnProject (PyOpenGL) and the GL pipeline."""
import math

import numpy as np
import pytest

import glcompat
from glcompat import gl
from glcompat.techniques.mapping import (LinearMP, PatchMP, QuarterCylinder, ViewProjection, compose)

RNG = np.random.default_rng(11)


def _round_trip(m, x, rtol=1e-12):
    back = m.inverse(m.forward(x))
    scale = max(1.0, float(np.abs(x).max()))
    np.testing.assert_allclose(back, x, rtol=rtol, atol=rtol * scale)


def test_linear_mp_round_trips_and_its_closed_form():
    m = LinearMP(2.0, 0.5, -1.0, -0.25, 3.0, 4.0)
    st = RNG.uniform(-5, 5, (500, 2))
    _round_trip(m, st)
    u, v = m.forward([[1.0, 2.0]])[0]
    assert (u, v) == (2.0 + 1.0 - 1.0, -0.25 + 6.0 + 4.0)


@pytest.mark.parametrize("coefficients", [(1, 2, 0, 2, 4, 0), (1e-9, 1, 0, 1e-9, 1, 0), (0, 0, 1, 0, 0, 1),
                                          (1e8, 1e8 + 1, 0, 1, 1 + 1e-8, 0)])
def test_a_singular_linear_mp_is_refused_naming_the_determinant(coefficients):
    with pytest.raises(ValueError, match="ae - bd ="):
        LinearMP(*coefficients)


def test_a_nearly_singular_but_invertible_linear_mp_still_round_trips():
    m = LinearMP(1.0, 1.0, 0.0, 1.0, 1.0 + 1e-6, 0.0)   # ae - bd = 1e-6: far above rounding
    _round_trip(m, RNG.uniform(0, 1, (200, 2)), rtol=1e-9)   # the condition number is ~4e6


def test_patch_mp_maps_the_corners():
    m = PatchMP((0.0, 1.0), (0.0, 1.0), (2.0, 4.0), (-1.0, 1.0))
    corners = m.forward([[0, 0], [1, 1], [0.5, 0.25]])
    np.testing.assert_allclose(corners, [[2, -1], [4, 1], [3, -0.5]], atol=1e-15)
    _round_trip(m, RNG.uniform(0, 1, (100, 2)))
    with pytest.raises(ValueError, match="degenerate"):
        PatchMP((0.0, 0.0), (0.0, 1.0), (0, 1), (0, 1))


def test_quarter_cylinder_closed_form_and_atan2():
    f = QuarterCylinder(2.0, 4.0)
    xyz = f.forward([[0.0, 1.0], [math.pi / 2, 2.0]])
    np.testing.assert_allclose(xyz, [[2.0, 0.0, 0.25], [0.0, 2.0, 0.5]], atol=1e-15)
    # the inverse at x = 0 (where the printed tan^-1(y/x) divides by zero) and on the negative axis
    uv = f.inverse([[0.0, 2.0, 0.5], [-2.0, 0.0, 0.25], [0.0, -2.0, 0.0]])
    np.testing.assert_allclose(uv[:, 0], [math.pi / 2, math.pi, -math.pi / 2], atol=1e-15)
    np.testing.assert_allclose(uv[:, 1], [2.0, 1.0, 0.0], atol=1e-15)


def test_quarter_cylinder_round_trips_near_its_edges():
    f = QuarterCylinder(1.5, 3.0)
    u = np.concatenate([RNG.uniform(0, math.pi / 2, 300), [0.0, 1e-12, math.pi / 2 - 1e-12, math.pi / 2]])
    uv = np.stack([u, RNG.uniform(0, 1, len(u))], axis=1)
    _round_trip(f, uv)
    st = uv / [math.pi / 2, 1.0]
    _round_trip(compose(f, QuarterCylinder.MP), st)


def test_view_projection_is_glu_project_and_unproject():
    """Against libGLU through PyOpenGL (float64 both): 1e-9 relative."""
    from OpenGL import GLU

    with glcompat.create_context(64, 48):
        gl.glMatrixMode(gl.GL_PROJECTION)
        glcompat.glu.gluPerspective(50.0, 64 / 48, 0.5, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        glcompat.glu.gluLookAt(1.0, 2.0, 5.0, 0, 0, 0, 0, 1, 0)
        gl.glRotatef(25, 0.3, 1, 0.2)
        mvp = ViewProjection.current()
    mv, pr, vp = mvp.modelview, mvp.projection, mvp.viewport
    points = RNG.uniform(-1.5, 1.5, (20, 3))
    window = mvp.forward(points)
    for p, w in zip(points, window):
        expected = GLU.gluProject(*p, mv.T, pr.T, np.asarray(vp, np.int32))
        np.testing.assert_allclose(w, expected, rtol=1e-9)
        back = GLU.gluUnProject(*w, mv.T, pr.T, np.asarray(vp, np.int32))
        np.testing.assert_allclose(mvp.inverse(w[None])[0], back, rtol=1e-9, atol=1e-9)
    _round_trip(mvp, points, rtol=1e-10)   # perspective division costs a few digits


def test_the_composition_and_its_inverse():
    """M = MVP . F . MP from texture coordinates to the window and back (Figure 9.1)."""
    mvp = ViewProjection(np.eye(4), np.diag([0.5, 0.5, -0.5, 1.0]), (0, 0, 100, 80))
    m = compose(mvp, QuarterCylinder(1.0, 2.0), QuarterCylinder.MP)
    assert m.name == "ViewProjection . QuarterCylinder(r=1, h=2) . QuarterCylinder.MP"
    st = RNG.uniform(0, 1, (100, 2))
    _round_trip(m, st, rtol=1e-12)
    singular = ViewProjection(np.zeros((4, 4)), np.eye(4), (0, 0, 10, 10))
    with pytest.raises(ValueError, match="ViewProjection is not invertible"):
        compose(singular, QuarterCylinder(1.0, 2.0)).inverse(np.zeros((1, 3)))


def test_bad_input_is_a_clear_error():
    with pytest.raises(ValueError, match=r"\(N, 2\)"):
        LinearMP(1, 0, 0, 0, 1, 0).forward(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="finite"):
        LinearMP(float("nan"), 0, 0, 0, 1, 0)
    with pytest.raises(ValueError, match="r > 0"):
        QuarterCylinder(0.0, 1.0)
    with pytest.raises(TypeError, match="compose takes"):
        compose(lambda x: x)
    with pytest.raises(ValueError, match="viewport"):
        ViewProjection(np.eye(4), np.eye(4), (0, 0, 0, 10))
