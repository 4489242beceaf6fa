"""Raster state and the simple per-fragment operations against Mesa."""
import pytest

from test_immediate import COLORS, RING, _projection


def _coloured(gl, mode, points):
    """One primitive of ``mode`` through ``points``, each vertex its colour from COLORS."""
    gl.glBegin(mode)
    for (x, y), col in zip(points, COLORS):
        gl.glColor3f(*col)
        gl.glVertex2f(x, y)
    gl.glEnd()


def _quad(gl, x0, y0, x1, y1, z=0.0, color=(0.5, 0.5, 0.5)):
    gl.glColor3f(*color)
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex3f(x0, y0, z); gl.glVertex3f(x1, y0, z); gl.glVertex3f(x1, y1, z); gl.glVertex3f(x0, y1, z)
    gl.glEnd()


@pytest.mark.parametrize("func", ["GL_LESS", "GL_GREATER", "GL_EQUAL", "GL_ALWAYS", "GL_NEVER", "GL_LEQUAL",
                                  "GL_GEQUAL", "GL_NOTEQUAL"])
def test_depth_test(differential, func):
    def scene(gl, glu):
        _projection(gl)
        _quad(gl, 2.2, 2.3, 62.1, 62.2, z=0.9, color=(0.3, 0.3, 0.3))  # not depth tested: a backdrop
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glClearDepth(0.75)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        gl.glDepthFunc(getattr(gl, func))
        _quad(gl, 4.2, 4.3, 40.1, 40.2, z=0.25, color=(1, 0, 0))
        _quad(gl, 20.3, 20.2, 60.2, 60.1, z=-0.5, color=(0, 1, 0))
        _quad(gl, 10.3, 30.2, 50.2, 50.1, z=-0.5, color=(0, 0, 1))
    differential(scene)


def test_depth_mask_and_range(differential):
    def scene(gl, glu):
        _projection(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthRange(0.2, 0.6)
        _quad(gl, 4.2, 4.3, 40.1, 40.2, z=0.1, color=(1, 0, 0))
        gl.glDepthMask(gl.GL_FALSE)
        _quad(gl, 20.3, 20.2, 60.2, 60.1, z=0.3, color=(0, 1, 0))
        gl.glDepthMask(gl.GL_TRUE)
        gl.glDepthFunc(gl.GL_GREATER)
        _quad(gl, 10.3, 10.2, 50.2, 50.1, z=-0.2, color=(0, 0, 1))
    differential(scene)


@pytest.mark.parametrize("cull", ["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"])
@pytest.mark.parametrize("front", ["GL_CCW", "GL_CW"])
def test_culling(differential, cull, front):
    def scene(gl, glu):
        _projection(gl)
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(getattr(gl, cull))
        gl.glFrontFace(getattr(gl, front))
        _quad(gl, 4.2, 4.3, 30.1, 30.2, color=(1, 0, 0))         # counter-clockwise
        gl.glColor3f(0, 1, 0)
        gl.glBegin(gl.GL_TRIANGLES)                               # clockwise
        gl.glVertex2f(34.2, 34.1); gl.glVertex2f(34.3, 60.2); gl.glVertex2f(60.1, 34.3)
        gl.glEnd()
        gl.glBegin(gl.GL_LINES)                                   # lines are never culled
        gl.glVertex2f(2.5, 50.5); gl.glVertex2f(30.5, 55.5)
        gl.glEnd()
    differential(scene)


def test_scissor_and_clear(differential):
    def scene(gl, glu):
        _projection(gl)
        gl.glClearColor(0.2, 0.4, 0.6, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(10, 12, 30, 20)
        gl.glClearColor(0.9, 0.1, 0.1, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glScissor(20, 5, 40, 50)
        _quad(gl, 4.2, 4.3, 60.1, 60.2, color=(0, 1, 0.5))
    differential(scene)


def test_color_mask(differential):
    def scene(gl, glu):
        _projection(gl)
        gl.glClearColor(0.5, 0.5, 0.5, 0.5)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_FALSE)
        _quad(gl, 4.2, 4.3, 40.1, 40.2, color=(1, 1, 0))
        gl.glClearColor(0, 0, 0, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)  # the mask applies to clears too
        gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
        _quad(gl, 30.2, 30.3, 60.1, 60.2, color=(0.2, 0.9, 0.4))
    differential(scene)


@pytest.mark.parametrize("size", [1.0, 1.5, 2.0, 2.5, 3.4, 3.5, 5.6, 8.0])
def test_point_size(differential, size):
    def scene(gl, glu):
        _projection(gl)
        gl.glPointSize(size)
        _coloured(gl, gl.GL_POINTS, RING)
    differential(scene)


@pytest.mark.parametrize("offset", [0.0, 0.5, 0.25, -0.001, 0.499])
@pytest.mark.parametrize("size", [1.0, 2.0, 3.0, 4.0, 5.0])
def test_points_on_pixel_corners_and_centres(differential, size, offset):
    """GL 1.x's aliased point is the size x size square about the nearest pixel centre (odd sizes)
    or pixel corner (even sizes): points at whole (or half) window coordinates light the pixels Mesa
    lights, where a core-profile sprite's pixels would tie.  llvmpipe first snaps the point to its
    1/256-pixel grid: 0.001 short of a pixel corner is on it."""
    def scene(gl, glu):
        _projection(gl)
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for i, (x, y) in enumerate(((4, 4), (10, 6), (16, 12), (20, 20), (0, 30), (63, 63))):
            gl.glColor3f(*COLORS[i])
            gl.glVertex2f(x + offset, y + offset)
        gl.glEnd()
    differential(scene)


def test_points_in_a_zero_sized_viewport(differential):
    """Mesa draws a point at the corner of an empty viewport (whole, when it is wide), nothing of
    polygons."""
    def scene(gl, glu):
        gl.glViewport(5, 7, 0, 0)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(0.3, 0.2)
        gl.glEnd()
        gl.glPointSize(3.0)
        gl.glViewport(20, 30, 0, 10)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(-0.3, 0.5)
        gl.glEnd()
        gl.glRectf(-1, -1, 1, 1)
    differential(scene)


@pytest.mark.parametrize("width", [1.0, 1.5, 2.0, 2.5, 3.0, 4.4])
def test_line_width(differential, width):
    def scene(gl, glu):
        _projection(gl)
        gl.glLineWidth(width)
        _coloured(gl, gl.GL_LINE_LOOP, RING)
    differential(scene)


@pytest.mark.parametrize("mode", ["GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP"])
@pytest.mark.parametrize("factor,pattern", [(1, 0x0F0F), (2, 0xAAAA), (3, 0x00FF), (1, 0x1C47)])
def test_line_stipple(differential, mode, factor, pattern):
    def scene(gl, glu):
        _projection(gl)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(factor, pattern)
        _coloured(gl, getattr(gl, mode), RING)
    differential(scene)


OFF_VIEW_LINES = {   # lines that start, end or pass outside the view
    "enters": ("GL_LINES", [(-20.3, 10.2), (50.1, 30.4)]),
    "crosses": ("GL_LINES", [(-20.3, 10.2), (90.1, 50.4), (30.2, -10.1), (34.3, 80.2)]),
    "strip": ("GL_LINE_STRIP", [(-20.3, 10.2), (30.1, 20.4), (40.2, 80.3), (10.1, 50.2), (-5.3, 90.1), (20.2, 4.3)]),
    "loop": ("GL_LINE_LOOP", [(-20.3, 10.2), (50.1, 6.4), (70.2, 50.3), (10.1, 50.2)]),
}


@pytest.mark.parametrize("plane", [False, True], ids=["view", "clip_plane"])
@pytest.mark.parametrize("name", sorted(OFF_VIEW_LINES))
def test_line_stipple_starts_where_the_line_enters_the_view(differential, name, plane):
    """Mesa stipples after clipping: the pattern starts at the view's (or a clip plane's) edge, and
    counts only the visible pixels of the segments before."""
    mode, points = OFF_VIEW_LINES[name]

    def scene(gl, glu):
        _projection(gl)
        if plane:
            gl.glClipPlane(gl.GL_CLIP_PLANE0, (1, 0.3, 0, -8.5))
            gl.glEnable(gl.GL_CLIP_PLANE0)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x3F07)
        _coloured(gl, getattr(gl, mode), points)
    differential(scene)


@pytest.mark.parametrize("width", [2.0, 3.0, 5.0])
@pytest.mark.parametrize("factor,pattern", [(1, 0x3333), (2, 0x0F0F), (3, 0x1C47)])
def test_wide_stippled_lines(differential, width, factor, pattern):
    """Wide stippled lines: the pattern advances along the major axis and is constant across the
    width, so each dash is a rectangle as wide as the line (x- and y-major, every direction)."""
    def scene(gl, glu):
        _projection(gl)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(factor, pattern)
        gl.glLineWidth(width)
        _coloured(gl, gl.GL_LINE_LOOP, RING)
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(14.3, 20.2); gl.glVertex2f(50.1, 44.4)
        gl.glVertex2f(40.2, 12.3); gl.glVertex2f(24.1, 52.2)
        gl.glEnd()
    differential(scene)


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("mode", ["GL_POINT", "GL_LINE"])
@pytest.mark.parametrize("prim", ["GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS",
                                  "GL_QUAD_STRIP", "GL_POLYGON"])
def test_polygon_mode(differential, prim, mode, shade):
    """Outlines are the polygon's own edges (no quad diagonals), points its vertices."""
    from test_immediate import PRIMITIVES

    def scene(gl, glu):
        _projection(gl)
        gl.glShadeModel(getattr(gl, shade))
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        gl.glPointSize(2.0)
        _coloured(gl, getattr(gl, prim), PRIMITIVES[prim])
    differential(scene)


@pytest.mark.parametrize("front,back", [("GL_LINE", "GL_FILL"), ("GL_FILL", "GL_POINT"), ("GL_POINT", "GL_LINE")])
@pytest.mark.parametrize("cull", [None, "GL_BACK", "GL_FRONT"])
def test_polygon_mode_per_face(differential, front, back, cull):
    def scene(gl, glu):
        _projection(gl)
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, front))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, back))
        if cull:
            gl.glEnable(gl.GL_CULL_FACE)
            gl.glCullFace(getattr(gl, cull))
        gl.glPointSize(3.0)
        _quad(gl, 4.2, 4.3, 30.1, 30.2, color=(1, 0, 0))         # front
        gl.glBegin(gl.GL_QUADS)                                   # back
        gl.glColor3f(0, 1, 0)
        gl.glVertex2f(34.2, 34.1); gl.glVertex2f(34.3, 60.2); gl.glVertex2f(60.1, 60.3); gl.glVertex2f(60.1, 34.3)
        gl.glEnd()
    differential(scene)


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_unfilled_polygons_all_culled_draw_nothing(differential, mode):
    def scene(gl, glu):
        _projection(gl)
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, mode))
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(gl.GL_FRONT)
        gl.glBegin(gl.GL_TRIANGLES)       # counter-clockwise: front, culled; the batch is empty
        gl.glColor3f(1, 0, 0)
        gl.glVertex2f(4.2, 4.3); gl.glVertex2f(50.1, 6.2); gl.glVertex2f(30.3, 50.4)
        gl.glEnd()
        gl.glDisable(gl.GL_CULL_FACE)     # flushes the culled triangle
        _quad(gl, 40.2, 40.3, 60.1, 60.2, color=(0, 1, 0))    # drawn, outlined
    differential(scene)


def test_cull_and_offset_hold_for_polygons_after_lines_in_one_batch(differential):
    """A line between two polygons of one batch turns culling and polygon offset off for itself
    only: the back-facing quad after it is culled, the offset quad after it is pulled forward."""
    def scene(gl, glu):
        _projection(gl)
        gl.glEnable(gl.GL_CULL_FACE)
        _quad(gl, 4.2, 4.3, 10.1, 10.2, color=(1, 0, 0))         # front: drawn
        gl.glColor3f(0, 1, 0)
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(2.2, 20.3); gl.glVertex2f(60.1, 22.4)
        gl.glEnd()
        gl.glBegin(gl.GL_QUADS)                                   # back: culled
        gl.glColor3f(0, 0, 1)
        gl.glVertex2f(4.2, 30.1); gl.glVertex2f(4.3, 62.2); gl.glVertex2f(60.1, 62.3); gl.glVertex2f(60.1, 30.3)
        gl.glEnd()
    lit = [int(image.any(axis=2).sum()) for image in differential(scene)[:2]]
    assert lit[0] == lit[1]

    def offset_scene(gl, glu):
        _projection(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        _quad(gl, 4.2, 4.3, 60.1, 60.2, z=0.25, color=(1, 0, 0))
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(0.0, -4.0)
        _quad(gl, 8.2, 8.3, 30.1, 30.2, z=0.25, color=(0, 0, 1))  # pulled forward: in front
        gl.glColor3f(0, 1, 0)
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(2.2, 40.3); gl.glVertex2f(60.1, 42.4)
        gl.glEnd()
        _quad(gl, 34.2, 8.3, 56.1, 30.2, z=0.25, color=(0, 0, 1))  # pulled forward too
    got, expected, *_ = differential(offset_scene)
    blue = [int((image[..., 2] > 200).sum()) for image in (got, expected)]
    assert blue[0] == blue[1] > 2 * 21 * 21


@pytest.mark.parametrize("plane", [False, True], ids=["view", "clip_plane"])
@pytest.mark.parametrize("prim", ["GL_TRIANGLES", "GL_QUADS", "GL_POLYGON"])
def test_point_mode_polygons_are_clipped_first(differential, prim, plane):
    """GL_POINT draws the vertices of the clipped polygon: Mesa adds a point where an edge comes
    back into the view (and, for a user clip plane, where one leaves it too)."""
    points = {"GL_TRIANGLES": [(-10.3, 5.2), (40.1, 4.3), (30.2, 70.4), (50.3, 50.1), (70.2, 60.3), (40.1, 80.2)],
              "GL_QUADS": [(-10.3, -5.2), (50.1, 4.3), (70.2, 40.4), (10.2, 75.3)],
              "GL_POLYGON": [(-10.3, 20.2), (20.1, -8.3), (50.2, 6.4), (75.1, 30.2), (40.3, 58.1), (8.2, 70.3)]}[prim]

    def scene(gl, glu):
        _projection(gl)
        if plane:
            gl.glClipPlane(gl.GL_CLIP_PLANE0, (-1, 0.2, 0, 45.5))
            gl.glEnable(gl.GL_CLIP_PLANE0)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
        gl.glPointSize(3.0)
        _coloured(gl, getattr(gl, prim), points)
    differential(scene)


def test_stippled_polygon_outline(differential):
    def scene(gl, glu):
        _projection(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x33FF)
        for scale in (1.0, 0.6):  # two primitives in one batch: the counter restarts with each
            gl.glBegin(gl.GL_POLYGON)
            for (x, y), col in zip(RING, COLORS):
                gl.glColor3f(*col)
                gl.glVertex2f(32 + (x - 32) * scale, 32 + (y - 32) * scale)
            gl.glEnd()
        gl.glBegin(gl.GL_QUADS)
        gl.glVertex2f(28.3, 28.2); gl.glVertex2f(36.1, 28.4); gl.glVertex2f(36.2, 36.3); gl.glVertex2f(28.4, 36.1)
        gl.glEnd()
    *_, stats = differential(scene)
    assert stats["draw_calls"] == 1


SEVERAL_POLYGONS = {   # one glBegin each, several polygons in it
    "GL_QUADS": [(4.3, 4.2), (27.1, 4.4), (29.3, 28.2), (4.4, 25.1), (34.3, 34.2), (60.1, 36.4), (58.3, 60.2),
                 (36.4, 58.1)],
    "GL_QUAD_STRIP": [(4.3, 4.2), (4.4, 30.1), (20.1, 4.4), (21.3, 30.2), (40.3, 4.1), (38.2, 30.3), (60.1, 4.2),
                      (59.2, 30.4)],
    "GL_TRIANGLES": [(4.3, 4.2), (30.1, 4.4), (4.4, 30.1), (34.3, 34.2), (60.1, 34.4), (34.4, 60.1)],
    "GL_TRIANGLE_STRIP": [(4.3, 4.2), (4.4, 30.1), (20.1, 4.4), (20.3, 30.2), (40.3, 4.1), (40.2, 30.3)],
    "GL_TRIANGLE_FAN": [(32.3, 32.2), (60.1, 34.4), (50.4, 60.1), (10.3, 50.2), (6.1, 10.4), (40.2, 3.3)],
}


def _stippled_outlines(gl, prim, points, back=None, cull=False):
    _projection(gl)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glPolygonMode(gl.GL_BACK, getattr(gl, back or "GL_LINE"))
    if cull:
        gl.glEnable(gl.GL_CULL_FACE)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(1, 0x0F0F)
    gl.glBegin(getattr(gl, prim))
    for i, (x, y) in enumerate(points):
        gl.glColor3f(*COLORS[i % len(COLORS)])
        gl.glVertex2f(x, y)
    gl.glEnd()


@pytest.mark.parametrize("back", ["GL_LINE", "GL_FILL"])
@pytest.mark.parametrize("prim", sorted(SEVERAL_POLYGONS))
def test_stippled_outlines_of_several_polygons_in_one_begin(differential, prim, back):
    """Mesa's decomposition restarts the stipple at every triangle of triangles, strips and fans and
    at every quad (of a polygon only at its first triangle); a filled triangle restarts it too."""
    differential(lambda gl, glu: _stippled_outlines(gl, prim, SEVERAL_POLYGONS[prim], back))


@pytest.mark.parametrize("prim", ["GL_TRIANGLES", "GL_QUADS"])
def test_stipple_restart_of_a_culled_polygon_is_lost(differential, prim):
    """The first polygon faces back and is culled: its restart never reaches Mesa's stipple stage,
    so the next polygon's own restart is the first."""
    points = SEVERAL_POLYGONS[prim]
    n = 3 if prim == "GL_TRIANGLES" else 4
    points = points[:n][::-1] + points[n:] + [(x + 3.1, y - 30.2) for x, y in points[n:]]   # 3 polygons
    differential(lambda gl, glu: _stippled_outlines(gl, prim, points, cull=True))


def test_viewport_and_perspective(differential):
    def scene(gl, glu):
        gl.glViewport(8, 4, 48, 40)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPerspective(50.0, 48 / 40, 0.5, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        glu.gluLookAt(1.2, 1.5, 4.0, 0, 0, 0, 0, 1, 0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glRotatef(25, 0.3, 1, 0.2)
        for i, (axis, col) in enumerate((((1, 0, 0), (1, 0.2, 0.2)), ((0, 1, 0), (0.2, 1, 0.2)), ((0, 0, 1), (0.2, 0.2, 1)))):
            gl.glPushMatrix()
            gl.glTranslatef(*[0.4 * a for a in axis])
            gl.glScalef(0.9, 0.7, 0.8)
            gl.glBegin(gl.GL_QUADS)
            gl.glColor3f(*col)
            gl.glVertex3f(-1, -1, 0); gl.glVertex3f(1, -1, 0)
            gl.glColor3f(1, 1, 1)
            gl.glVertex3f(1, 1, 0); gl.glVertex3f(-1, 1, 0.3)
            gl.glEnd()
            gl.glPopMatrix()
            gl.glRotatef(60, *axis)
    differential(scene)


def test_frustum_and_matrices(differential):
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-0.6, 0.5, -0.4, 0.55, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadMatrixf([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.1, -0.2, -3, 1])
        gl.glMultMatrixd([0.8, 0.6, 0, 0, -0.6, 0.8, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])
        gl.glShadeModel(gl.GL_FLAT)
        gl.glBegin(gl.GL_TRIANGLE_FAN)
        for (x, y), col in zip(RING, COLORS):
            gl.glColor3f(*col)
            gl.glVertex3f((x - 32) / 30, (y - 32) / 30, -0.5 + x / 64)
        gl.glEnd()
    differential(scene)


def test_push_pop_attrib(differential):
    def scene(gl, glu):
        _projection(gl)
        gl.glColor3f(0.9, 0.1, 0.1)
        gl.glPushAttrib(gl.GL_CURRENT_BIT | gl.GL_ENABLE_BIT | gl.GL_POLYGON_BIT | gl.GL_COLOR_BUFFER_BIT)
        gl.glColor3f(0.1, 0.9, 0.1)
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(gl.GL_FRONT)
        gl.glColorMask(1, 0, 1, 1)
        _quad(gl, 4.2, 4.3, 30.1, 30.2, color=(0.2, 0.8, 0.8))
        gl.glPopAttrib()
        gl.glBegin(gl.GL_TRIANGLES)  # red again, no culling, full mask
        gl.glVertex2f(34.2, 34.1); gl.glVertex2f(60.1, 34.3); gl.glVertex2f(34.3, 60.2)
        gl.glEnd()
        _quad(gl, 4.2, 34.3, 30.1, 60.2, color=(0.2, 0.8, 0.8))
    differential(scene)
