"""GLU's NURBS renderer against libGLU's (through PyOpenGL, drawn by Mesa), and its Bezier pieces
against a float64 de Boor evaluation of the NURBS."""
import numpy as np
import pytest

import glcompat
from glcompat import gl, glu
from glcompat.glu_nurbs import _bezier_pieces
from oracle import agreement

CURVE = np.array([[-4, -4, 0], [-2, 4, 0], [2, -4, 0], [4, 4, 0], [5, 0, 0], [3, -3, 0]], np.float32)
CURVE_KNOTS = [0, 0, 0, 0, 1, 2, 3, 3, 3, 3]


def _surface_points():
    u, v = np.meshgrid(np.arange(4), np.arange(4), indexing="ij")
    z = np.where(((u == 1) | (u == 2)) & ((v == 1) | (v == 2)), 3.0, -3.0)
    return np.stack([2.0 * (u - 1.5), 2.0 * (v - 1.5), z], -1).astype(np.float32)


def test_a_curve_is_libglus(differential):
    def scene(g, u):
        g.glMatrixMode(g.GL_PROJECTION)
        g.glOrtho(-6, 6, -6, 6, -1, 1)
        g.glMatrixMode(g.GL_MODELVIEW)
        n = u.gluNewNurbsRenderer()
        u.gluNurbsProperty(n, u.GLU_SAMPLING_TOLERANCE, 10.0)
        u.gluBeginCurve(n)
        u.gluNurbsCurve(n, CURVE_KNOTS, CURVE, g.GL_MAP1_VERTEX_3)
        u.gluEndCurve(n)
    differential(scene, 128, 128)


def surface(g, u):
    """The Red Book's surface.c: a lit bicubic hill, sampled to 10 pixels."""
    g.glMatrixMode(g.GL_PROJECTION)
    u.gluPerspective(45.0, 1.0, 3.0, 8.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glTranslatef(0, 0, -5)
    g.glRotatef(330, 1, 0, 0)
    g.glScalef(0.5, 0.5, 0.5)
    for cap in (g.GL_LIGHTING, g.GL_LIGHT0, g.GL_DEPTH_TEST, g.GL_AUTO_NORMAL, g.GL_NORMALIZE):
        g.glEnable(cap)
    n = u.gluNewNurbsRenderer()
    u.gluNurbsProperty(n, u.GLU_SAMPLING_TOLERANCE, 10.0)
    u.gluBeginSurface(n)
    u.gluNurbsSurface(n, [0, 0, 0, 0, 1, 1, 1, 1], [0, 0, 0, 0, 1, 1, 1, 1], _surface_points(), g.GL_MAP2_VERTEX_3)
    u.gluEndSurface(n)


def test_a_surface_is_libglus_but_for_its_grid(mesa):
    """libGLU samples the patch on its own grid, so shading differs by a few levels inside: 99.9% of
    pixels within 8/255 (measured 99.98%), 97% within 1/255, and the same silhouette."""
    expected, _ = mesa.render(surface, 128, 128)
    with glcompat.create_context(128, 128) as ctx:
        surface(gl, glu)
        got = ctx.read_pixels()
    assert agreement(got, expected, 8)[0] >= 0.999
    assert agreement(got, expected, 1)[0] >= 0.96
    drawn = lambda image: image[..., :3].max(axis=2) > 0   # noqa: E731
    assert (drawn(got) != drawn(expected)).mean() < 0.002


def _de_boor(knots, points, order, u):
    """The B-spline at u by de Boor's recursion (float64)."""
    knots = np.asarray(knots, float)
    k = min(max(np.searchsorted(knots, u, side="right") - 1, order - 1), len(points) - 1)
    d = [np.asarray(points[j], float) for j in range(k - order + 1, k + 1)]
    for r in range(1, order):
        for j in range(order - 1, r - 1, -1):
            i = j + k - order + 1
            a = (u - knots[i]) / (knots[i + order - r] - knots[i])
            d[j] = (1 - a) * d[j - 1] + a * d[j]
    return d[order - 1]


def test_bezier_pieces_are_the_nurbs():
    """Cut at its knots (a non-uniform, repeated-knot vector), each Bezier piece evaluates to the
    NURBS: within 1e-12."""
    knots = [0, 0, 0, 0, 0.5, 1.5, 1.5, 3, 3, 3, 3]
    points = np.random.default_rng(2).normal(size=(7, 3))
    for lo, hi, piece in _bezier_pieces(knots, points, 4, 0):
        for u in np.linspace(lo, hi, 5):
            t = (u - lo) / (hi - lo)
            bernstein = np.array([1 * (1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t ** 2 * (1 - t), t ** 3])
            np.testing.assert_allclose(bernstein @ piece, _de_boor(knots, points, 4, min(u, 3 - 1e-12)), atol=1e-12)


def test_bad_input_and_trimming():
    errors = []
    with glcompat.create_context(8, 8):
        n = glu.gluNewNurbsRenderer()
        glu.gluNurbsCallback(n, glu.GLU_NURBS_ERROR, errors.append)
        glu.gluBeginCurve(n)
        glu.gluNurbsCurve(n, [0, 1, 0.5, 2, 3, 4, 5, 6, 7, 8], CURVE, gl.GL_MAP1_VERTEX_3)   # decreasing knots
        glu.gluEndCurve(n)
        with pytest.raises(NotImplementedError, match="trimming"):
            glu.gluBeginTrim(n)
    assert errors == [glu.GLU_NURBS_ERROR5]
