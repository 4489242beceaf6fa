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


def _hill(g, u, mode=None):
    """The Red Book's view of its lit hill: a NURBS renderer sampling to 10 pixels, in GLU_DISPLAY_MODE
    ``mode``, inside gluBeginSurface with the hill's surface given."""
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
    if mode is not None:
        u.gluNurbsProperty(n, u.GLU_DISPLAY_MODE, getattr(u, mode))
    u.gluBeginSurface(n)
    u.gluNurbsSurface(n, [0, 0, 0, 0, 1, 1, 1, 1], [0, 0, 0, 0, 1, 1, 1, 1], _surface_points(), g.GL_MAP2_VERTEX_3)
    return n


def surface(g, u):
    """The Red Book's surface.c: a lit bicubic hill, sampled to 10 pixels."""
    u.gluEndSurface(_hill(g, u))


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


def test_bad_input_gives_libglus_error_codes(mesa):
    """Each wrong call reports libGLU's error for it: decreasing knots (4), a trim outside a surface
    (15), a trim curve outside a trim (19), a nested trim (16).  (libGLU goes on to report the
    states its recovery passes through -- ERROR9 after the bad curve, 27/12/18 at the next surface --
    which glcompat does not imitate: the first code of each call is compared.)"""
    def scene(g, u):
        errors = []
        n = u.gluNewNurbsRenderer()
        u.gluNurbsCallback(n, u.GLU_NURBS_ERROR, errors.append)
        firsts = []
        for call in (lambda: (u.gluBeginCurve(n), u.gluNurbsCurve(n, [0, 1, 0.5, 2, 3, 4, 5, 6, 7, 8], CURVE,
                                                                   g.GL_MAP1_VERTEX_3), u.gluEndCurve(n)),
                     lambda: u.gluBeginTrim(n),
                     lambda: (u.gluBeginSurface(n), errors.clear(),
                              u.gluPwlCurve(n, np.zeros((3, 2), np.float32), u.GLU_MAP1_TRIM_2)),
                     lambda: (u.gluBeginTrim(n), u.gluBeginTrim(n))):
            call()
            firsts.append(int(errors[0]) if errors else 0)
            errors.clear()
        return firsts
    expected = mesa.render(scene, 8, 8)[1]
    with glcompat.create_context(8, 8):
        assert scene(gl, glu) == expected
    assert expected == [glu.GLU_NURBS_ERROR4, glu.GLU_NURBS_ERROR15, glu.GLU_NURBS_ERROR19, glu.GLU_NURBS_ERROR16]
    with glcompat.create_context(8, 8), pytest.raises(ValueError, match="at least two points"):
        n = glu.gluNewNurbsRenderer()
        glu.gluBeginSurface(n)
        glu.gluBeginTrim(n)
        glu.gluPwlCurve(n, np.zeros((0, 2), np.float32), glu.GLU_MAP1_TRIM_2)


EDGE = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]], np.float32)
HOLE_CURVE = np.array([[0.25, 0.5], [0.25, 0.75], [0.75, 0.75], [0.75, 0.5]], np.float32)
HOLE_PWL = np.array([[0.75, 0.5], [0.5, 0.25], [0.25, 0.5]], np.float32)


def trimmed(g, u, mode=None):
    """The Red Book's trim.c: the hill with a hole of a NURBS curve and a piecewise-linear one."""
    n = _hill(g, u, mode)
    u.gluBeginTrim(n)
    u.gluPwlCurve(n, EDGE, u.GLU_MAP1_TRIM_2)
    u.gluEndTrim(n)
    u.gluBeginTrim(n)
    u.gluNurbsCurve(n, [0, 0, 0, 0, 1, 1, 1, 1], HOLE_CURVE, u.GLU_MAP1_TRIM_2)
    u.gluPwlCurve(n, HOLE_PWL, u.GLU_MAP1_TRIM_2)
    u.gluEndTrim(n)
    u.gluEndSurface(n)


def test_a_trimmed_surface_is_libglus_but_for_its_edges(mesa):
    """The hole is where libGLU puts it: the drawn pixels differ along the trim edges alone
    (measured: 0.18% of the image); the shading inside is the untrimmed surface's, and along the
    trimmed edges and the domain's border, where libGLU triangulates the cut cells its own way, it
    differs by more than 8/255 in 1.5% of the pixels (measured 98.5% within 8/255)."""
    expected, _ = mesa.render(trimmed, 128, 128)
    with glcompat.create_context(128, 128) as ctx:
        trimmed(gl, glu)
        got = ctx.read_pixels()
    drawn = lambda image: image[..., :3].max(axis=2) > 0   # noqa: E731
    untrimmed, _ = mesa.render(surface, 128, 128)
    hole = drawn(untrimmed) & ~drawn(expected)
    print(f"hole {hole.mean():.4f} of the image; drawn differs in {(drawn(got) != drawn(expected)).mean():.4f}, "
          f"within 8/255: {agreement(got, expected, 8)[0]:.4f}")
    assert hole.mean() > 0.02                       # libGLU cut a hole
    assert not (drawn(got) & hole).mean() > 0.003   # and glcompat's is there
    assert (drawn(got) != drawn(expected)).mean() < 0.004
    assert agreement(got, expected, 8)[0] >= 0.98


@pytest.mark.parametrize("mode", ["GLU_OUTLINE_POLYGON", "GLU_OUTLINE_PATCH"])
def test_trimmed_outlines_stay_out_of_the_hole(mesa, mode):
    """Outlines of a trimmed surface: the triangles' edges, or the trim loops; none crosses the
    hole libGLU cuts, and they run along its edge (libGLU's own triangles are other ones, so the
    lines are not compared pixel for pixel)."""
    filled, _ = mesa.render(trimmed, 128, 128)
    untrimmed, _ = mesa.render(surface, 128, 128)
    drawn = lambda image: image[..., :3].max(axis=2) > 0   # noqa: E731
    hole = drawn(untrimmed) & ~drawn(filled)
    inner = hole & np.roll(hole, 2, 0) & np.roll(hole, -2, 0) & np.roll(hole, 2, 1) & np.roll(hole, -2, 1)
    with glcompat.create_context(128, 128) as ctx:
        gl.glDisable(gl.GL_LIGHTING)
        trimmed(gl, glu, mode)
        got = ctx.read_pixels()
    assert drawn(got).mean() > 0.01
    assert not (drawn(got) & inner).any()
    near = drawn(got)
    for axis in (0, 1):
        for shift in (-2, -1, 1, 2):
            near = near | np.roll(drawn(got), shift, axis)
    edge = hole & ~inner
    assert (near & edge).sum() >= 0.8 * edge.sum()   # the hole's outline is drawn
