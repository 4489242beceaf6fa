"""GLU's tessellator against libGLU's (through PyOpenGL, drawn by Mesa): concave polygons, holes,
self-intersections with the combine callback, every winding rule, boundary-only output and edge
flags, in the styles of the Red Book's tess.c and tesswind.c."""
import numpy as np
import pytest

import glcompat
from glcompat import gl, glu

STAR = [(250, 50), (325, 200), (400, 50), (250, 150), (400, 150)]          # self-intersecting
RECT_WITH_HOLE = [[(50, 50), (200, 50), (200, 200), (50, 200)], [(75, 75), (125, 175), (175, 75)]]
CONCAVE = [[(20, 230), (120, 330), (150, 260), (220, 340), (190, 230), (110, 280)]]
NESTED = [[(300, 230), (460, 230), (460, 390), (300, 390)], [(320, 250), (440, 250), (440, 370), (320, 370)],
          [(340, 270), (420, 270), (420, 350), (340, 350)]]   # three nested squares, all counter-clockwise


def _draw(g, u, contours, rule=None, boundary=False, flags=False, colors=False):
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0, 480, 0, 400, -1, 1)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glColor3f(1.0, 0.8, 0.2)
    tess = u.gluNewTess()
    u.gluTessCallback(tess, u.GLU_TESS_BEGIN, g.glBegin)
    u.gluTessCallback(tess, u.GLU_TESS_VERTEX, g.glVertex3dv)
    u.gluTessCallback(tess, u.GLU_TESS_END, g.glEnd)
    u.gluTessCallback(tess, u.GLU_TESS_COMBINE, lambda coords, data, weights: coords)
    if flags:
        u.gluTessCallback(tess, u.GLU_TESS_EDGE_FLAG, g.glEdgeFlag)
    if rule is not None:
        u.gluTessProperty(tess, u.GLU_TESS_WINDING_RULE, getattr(u, rule))
    if boundary:
        u.gluTessProperty(tess, u.GLU_TESS_BOUNDARY_ONLY, 1)
    u.gluTessBeginPolygon(tess, None)
    for contour in contours:
        u.gluTessBeginContour(tess)
        for x, y in contour:
            point = np.array([x, y, 0.0])
            u.gluTessVertex(tess, point, point)
        u.gluTessEndContour(tess)
    u.gluTessEndPolygon(tess)
    u.gluDeleteTess(tess)


SHAPES = {"concave": CONCAVE, "hole": RECT_WITH_HOLE, "star": [STAR], "nested": NESTED}


@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_filled_regions_are_libglus(differential, shape):
    differential(lambda g, u: _draw(g, u, SHAPES[shape]), 96, 80)


@pytest.mark.parametrize("rule", ["GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO", "GLU_TESS_WINDING_POSITIVE",
                                  "GLU_TESS_WINDING_NEGATIVE", "GLU_TESS_WINDING_ABS_GEQ_TWO"])
def test_winding_rules_on_nested_and_overlapping_contours(differential, rule):
    """tesswind.c's test: nested squares and the self-intersecting star under each rule (one of them
    the other way round, so that NEGATIVE has something to fill)."""
    contours = NESTED + [STAR, [(x, y + 200) for x, y in STAR[::-1]]]
    differential(lambda g, u: _draw(g, u, contours, rule), 96, 80)


def test_boundary_only_outlines_the_region(differential):
    differential(lambda g, u: _draw(g, u, RECT_WITH_HOLE + [STAR], "GLU_TESS_WINDING_ODD", boundary=True), 96, 80)


def test_edge_flags_mark_the_boundary():
    """With an edge-flag callback the output is GL_TRIANGLES whose edges on the region's boundary
    are flagged true and whose diagonals false: the flagged edges are exactly the contours'."""
    events = []
    square = [(0, 0, 0), (4, 0, 0), (4, 4, 0), (2, 1, 0), (0, 4, 0)]    # concave: it needs diagonals
    with glcompat.create_context(8, 8):
        tess = glu.gluNewTess()
        glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, lambda mode: events.append(("begin", mode)))
        glu.gluTessCallback(tess, glu.GLU_TESS_EDGE_FLAG, lambda flag: events.append(("flag", bool(flag))))
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, lambda v: events.append(("vertex", tuple(v))))
        glu.gluTessBeginPolygon(tess, None)
        glu.gluTessBeginContour(tess)
        for p in square:
            glu.gluTessVertex(tess, p, p)
        glu.gluTessEndContour(tess)
        glu.gluTessEndPolygon(tess)
    assert events[0] == ("begin", gl.GL_TRIANGLES)
    flag, flagged, vertices = None, set(), [e[1] for e in events if e[0] == "vertex"]
    triangle = []
    for kind, value in events[1:]:
        if kind == "flag":
            flag = value
        else:
            triangle.append((value, flag))
            if len(triangle) == 3:
                flagged |= {frozenset((v, triangle[(k + 1) % 3][0])) for k, (v, f) in enumerate(triangle) if f}
                triangle = []
    assert len(vertices) == 9                                  # three triangles
    assert flagged == {frozenset((square[k], square[(k + 1) % 5])) for k in range(5)}


def test_combine_gets_the_crossing_and_its_weights():
    calls = []

    def combine(coords, data, weights):
        calls.append((coords, weights))
        return np.asarray(coords)
    with glcompat.create_context(8, 8):
        tess = glu.gluNewTess()
        glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE, combine)
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, lambda v: None)
        glu.gluTessBeginPolygon(tess, None)
        glu.gluTessBeginContour(tess)
        for p in ((0, 0, 0), (2, 2, 0), (2, 0, 0), (0, 2, 0)):     # a bow tie crossing at (1, 1)
            glu.gluTessVertex(tess, p, p)
        glu.gluTessEndContour(tess)
        glu.gluTessEndPolygon(tess)
    assert len(calls) == 1
    coords, weights = calls[0]
    assert np.allclose(coords, (1, 1, 0)) and np.isclose(sum(weights), 1.0) and len(weights) == 4


def test_errors_go_to_the_error_callback():
    errors = []
    with glcompat.create_context(8, 8):
        tess = glu.gluNewTess()
        glu.gluTessCallback(tess, glu.GLU_TESS_ERROR, errors.append)
        glu.gluTessVertex(tess, (0, 0, 0))                        # no contour
        glu.gluTessBeginContour(tess)                             # no polygon
        glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, 7)
        glu.gluTessBeginPolygon(tess)
        glu.gluTessBeginContour(tess)
        for p in ((0, 0, 0), (2, 2, 0), (2, 0, 0), (0, 2, 0)):   # a crossing, and no combine callback
            glu.gluTessVertex(tess, p)
        glu.gluTessEndPolygon(tess)                               # the contour left open
    assert errors == [glu.GLU_TESS_MISSING_BEGIN_CONTOUR, glu.GLU_TESS_MISSING_BEGIN_POLYGON, glu.GLU_INVALID_VALUE,
                      glu.GLU_TESS_MISSING_END_CONTOUR, glu.GLU_TESS_NEED_COMBINE_CALLBACK]


def test_several_holes_stay_empty(differential):
    """Two and three holes in one region: each bridge to a hole must cross none made before it (a
    finer image than above, so that a sliver of error shows)."""
    contours = [[(20, 20), (460, 20), (460, 380), (20, 380)],
                [(60, 60), (60, 160), (160, 160), (160, 60)], [(220, 60), (220, 160), (320, 160), (320, 60)],
                [(140, 220), (140, 340), (380, 340), (380, 220)]]

    def scene(g, u):
        g.glEnable(g.GL_BLEND)
        g.glBlendFunc(g.GL_ONE, g.GL_ONE)            # an area drawn twice shows brighter
        _draw(g, u, contours)
    got, *_ = differential(scene, 240, 200)
    hole = got[200 - 1 - 110 // 2, 110 // 2, :3]     # the middle of the first hole, in a 240 x 200 image
    assert not hole.any()


def test_huge_coordinates_are_clamped_and_tessellated():
    """libGLU clamps a coordinate beyond 1e150, reports GLU_TESS_COORD_TOO_LARGE and goes on; far
    smaller ones (1e80) need no clamping, only a normal that does not overflow."""
    for size, expected_errors in ((1e80, []), (1e200, [glu.GLU_TESS_COORD_TOO_LARGE] * 3)):
        triangles, errors = [], []
        with glcompat.create_context(8, 8):
            tess = glu.gluNewTess()
            glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, triangles.append)
            glu.gluTessCallback(tess, glu.GLU_TESS_ERROR, errors.append)
            glu.gluTessBeginPolygon(tess, None)
            glu.gluTessBeginContour(tess)
            for p in ((0, 0, 0), (size, 0, 0), (size, size, 0), (0, size, 0)):
                glu.gluTessVertex(tess, p, p)
            glu.gluTessEndContour(tess)
            glu.gluTessEndPolygon(tess)
        assert len(triangles) == 6 and errors == expected_errors, (size, errors)


@pytest.mark.parametrize("nx,ny", [(1, 3), (3, 3), (6, 6)])
def test_a_grid_of_holes_leaves_exactly_the_region(nx, ny):
    """A (2nx+1) x (2ny+1) square with nx * ny unit holes: the triangles cover the region's area,
    (2nx+1)(2ny+1) - nx ny, exactly once (every triangle counter-clockwise, none overlapping a hole)."""
    w, h = 2 * nx + 1, 2 * ny + 1
    contours = [[(0, 0), (w, 0), (w, h), (0, h)]] + [
        [(1 + 2 * i, 1 + 2 * j), (1 + 2 * i, 2 + 2 * j), (2 + 2 * i, 2 + 2 * j), (2 + 2 * i, 1 + 2 * j)]
        for i in range(nx) for j in range(ny)]
    points = []
    with glcompat.create_context(4, 4):
        tess = glu.gluNewTess()
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, points.append)
        glu.gluTessBeginPolygon(tess, None)
        for contour in contours:
            glu.gluTessBeginContour(tess)
            for x, y in contour:
                glu.gluTessVertex(tess, (x, y, 0.0))
            glu.gluTessEndContour(tess)
        glu.gluTessEndPolygon(tess)
    t = np.array(points, float).reshape(-1, 3, 3)[:, :, :2]
    signed = 0.5 * ((t[:, 1, 0] - t[:, 0, 0]) * (t[:, 2, 1] - t[:, 0, 1]) - (t[:, 1, 1] - t[:, 0, 1]) * (t[:, 2, 0] - t[:, 0, 0]))
    assert (signed >= 0).all()
    assert signed.sum() == pytest.approx(w * h - nx * ny)
