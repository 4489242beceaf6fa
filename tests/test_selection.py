"""Selection (glSelectBuffer, glRenderMode, the name stack, gluPickMatrix): hit records against Mesa's,
in the style of the Red Book's select and picksquare programs."""
import numpy as np
import pytest

import glcompat
from glcompat import gl, glu
from oracle import mesa_error


def _records(result):
    """(count, zmin, zmax, names) per hit, from either side's glRenderMode(GL_RENDER) result."""
    return [(len(r.names), round(r.near * 4294967295.0), round(r.far * 4294967295.0), list(r.names))
            for r in result]


def _triangles(g):
    """The Red Book's select.c scene: four triangles at depths, one outside the view volume."""
    def triangle(x1, y1, x2, y2, x3, y3, z):
        g.glBegin(g.GL_TRIANGLES)
        g.glVertex3f(x1, y1, z)
        g.glVertex3f(x2, y2, z)
        g.glVertex3f(x3, y3, z)
        g.glEnd()
    g.glLoadName(1)
    triangle(2.0, 2.0, 3.0, 2.0, 2.5, 3.0, -5.0)
    g.glLoadName(2)
    triangle(2.0, 7.0, 3.0, 7.0, 2.5, 8.0, -5.0)
    g.glLoadName(3)
    triangle(2.0, 2.0, 3.0, 2.0, 2.5, 3.0, 0.0)
    triangle(2.0, 2.0, 3.0, 2.0, 2.5, 3.0, -10.0)
    g.glPushName(4)
    triangle(9.0, 9.0, 10.0, 9.0, 9.5, 10.0, -7.5)   # outside: no hit
    g.glPopName()


def select_scene(g, u):
    g.glSelectBuffer(64)
    g.glRenderMode(g.GL_SELECT)
    g.glInitNames()
    g.glPushName(0)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0.0, 5.0, 0.0, 5.0, 0.0, 10.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    _triangles(g)
    return _records(g.glRenderMode(g.GL_RENDER))


def test_the_red_books_select_program_gives_mesas_hit_records(mesa):
    _, theirs = mesa.render(select_scene, 16, 16)
    with glcompat.create_context(16, 16):
        ours = select_scene(gl, glu)
    assert [r[3] for r in ours] == [[1], [3]]     # triangle 2 is above the view, the pushed 4 outside
    assert ours == theirs


def pick_scene(g, u, x, y, cull=False):
    """picksquare style: a 3 x 3 grid of quads (and a sphere) picked through gluPickMatrix, with
    perspective, the depth range narrowed, and optionally back faces culled."""
    g.glViewport(0, 0, 64, 64)
    g.glDepthRange(0.2, 0.9)
    if cull:
        g.glEnable(g.GL_CULL_FACE)
    g.glSelectBuffer(256)
    g.glRenderMode(g.GL_SELECT)
    g.glInitNames()
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    u.gluPickMatrix(x, y, 5.0, 5.0, (0, 0, 64, 64))
    u.gluPerspective(50.0, 1.0, 1.0, 20.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glTranslatef(-1.5, -1.5, -6.0)
    g.glRotatef(25.0, 1.0, 0.3, 0.0)
    for i in range(3):
        g.glPushName(i)
        for j in range(3):
            g.glPushName(j)
            g.glBegin(g.GL_QUADS if (i + j) % 2 else g.GL_POLYGON)
            order = ((i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1))
            for a, b in (order if j != 1 else order[::-1]):   # the middle row faces away
                g.glVertex3f(a, b, 0.1 * (i - j))
            g.glEnd()
            g.glPopName()
        g.glPopName()
    g.glPushName(99)
    g.glTranslatef(1.5, 1.5, 0.8)
    u.gluSphere(u.gluNewQuadric(), 0.6, 16, 12)
    g.glPopName()
    return _records(g.glRenderMode(g.GL_RENDER))


@pytest.mark.parametrize("x,y", [(32, 32), (12, 20), (50, 44), (20, 44)])
@pytest.mark.parametrize("cull", [False, True])
def test_picking_through_gluPickMatrix_gives_mesas_records(mesa, x, y, cull):
    """The records equal Mesa's to the last bit, depths of primitives the pick region clips included."""
    _, theirs = mesa.render(lambda g, u: pick_scene(g, u, x, y, cull), 64, 64)
    with glcompat.create_context(64, 64):
        ours = pick_scene(gl, glu, x, y, cull)
    assert theirs, "the pick region hits something"
    assert ours == theirs


def test_nothing_is_drawn_or_cleared_in_select_mode():
    with glcompat.create_context(8, 8) as ctx:
        gl.glClearColor(0.2, 0.4, 0.6, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        before = ctx.read_pixels()
        gl.glSelectBuffer(16)
        gl.glRenderMode(gl.GL_SELECT)
        gl.glClearColor(1, 0, 0, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glRectf(-1, -1, 1, 1)
        assert gl.glGetIntegerv(gl.GL_RENDER_MODE) == gl.GL_SELECT
        hits = gl.glRenderMode(gl.GL_RENDER)
        assert np.array_equal(ctx.read_pixels(), before)
        assert len(hits) == 1 and hits[0].names == []


ERRORS = [
    ("GL_SELECT without a buffer", lambda g: g.glRenderMode(g.GL_SELECT), "GL_INVALID_OPERATION"),
    ("a bad mode", lambda g: g.glRenderMode(g.GL_POINT), "GL_INVALID_ENUM"),
    ("glPopName of an empty stack", lambda g: (g.glSelectBuffer(8), g.glRenderMode(g.GL_SELECT), g.glPopName()),
     "GL_STACK_UNDERFLOW"),
    ("glLoadName of an empty stack", lambda g: (g.glSelectBuffer(8), g.glRenderMode(g.GL_SELECT), g.glLoadName(3)),
     "GL_INVALID_OPERATION"),
]


@pytest.mark.parametrize("name,call,error", ERRORS, ids=[e[0] for e in ERRORS])
def test_errors_are_mesas(mesa, name, call, error):
    expected = mesa_error(mesa, call)
    assert expected == getattr(gl, error)
    with glcompat.create_context(8, 8), pytest.raises(glcompat.GLError) as info:
        call(gl)
    assert info.value.err == expected


def test_a_buffer_too_small_reports_the_overflow_as_pyopengl_does(mesa):
    import OpenGL.error

    def scene(g, u):
        g.glSelectBuffer(5)
        g.glRenderMode(g.GL_SELECT)
        g.glInitNames()
        g.glPushName(7)
        g.glRectf(-0.5, -0.5, 0.5, 0.5)
        g.glLoadName(8)
        g.glRectf(-0.5, -0.5, 0.5, 0.5)
        try:
            g.glRenderMode(g.GL_RENDER)
        except OpenGL.error.GLError as e:
            return e.err
        return None
    _, theirs = mesa.render(scene, 8, 8)
    assert theirs == gl.GL_STACK_OVERFLOW
    with glcompat.create_context(8, 8), pytest.raises(glcompat.GLError, match="too small") as info:
        scene(gl, glu)
    assert info.value.err == theirs


def test_raster_positions_and_non_finite_vertices_as_mesa(mesa):
    """A valid raster position is a hit at its depth; a triangle with a NaN vertex is none."""
    def scene(g, u):
        g.glSelectBuffer(32)
        g.glRenderMode(g.GL_SELECT)
        g.glInitNames()
        g.glPushName(5)
        g.glRasterPos3f(0.2, 0.1, -0.3)
        g.glLoadName(6)
        g.glBegin(g.GL_TRIANGLES)
        g.glVertex3f(0.0, 0.0, 0.0)
        g.glVertex3f(float("nan"), 0.5, 0.0)
        g.glVertex3f(0.5, 0.5, 0.0)
        g.glEnd()
        return _records(g.glRenderMode(g.GL_RENDER))
    _, theirs = mesa.render(scene, 8, 8)
    with glcompat.create_context(8, 8):
        assert scene(gl, glu) == theirs
    assert [r[3] for r in theirs] == [[5]]


def test_depths_of_a_polygon_crossing_the_near_plane_stay_in_range():
    """Clipped at the near plane, a vertex's depth can come out a float32 step below 0: the record
    holds 0, never a value wrapped to 2^32 (zmin <= zmax)."""
    with glcompat.create_context(8, 8):
        gl.glSelectBuffer(32)
        gl.glRenderMode(gl.GL_SELECT)
        gl.glInitNames()
        gl.glPushName(1)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-1, 1, -1, 1, 1, 10)
        gl.glBegin(gl.GL_POLYGON)
        for a in np.linspace(0, 2 * np.pi, 7)[:-1]:
            gl.glVertex3f(np.cos(a), np.sin(a), -2.0 - 3.0 * np.cos(a))
        gl.glEnd()
        (hit,) = gl.glRenderMode(gl.GL_RENDER)
    assert 0.0 <= hit.near <= hit.far <= 1.0 and hit.near == 0.0
