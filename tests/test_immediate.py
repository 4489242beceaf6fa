"""Immediate mode against Mesa: every primitive type, smooth and flat, every colour type."""
import numpy as np
import pytest


def _projection(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 64, 0, 64, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


# Vertices off the pixel centres so that no edge falls exactly on a sample point.
RING = [(32 + 26 * dx, 32 + 26 * dy) for dx, dy in
        ((-0.93, -0.31), (0.17, -0.97), (0.87, -0.41), (0.98, 0.47), (0.31, 0.93), (-0.61, 0.77),
         (-0.97, 0.13), (-0.51, -0.69))]
COLORS = [(1.0, 0.1, 0.1), (0.1, 1.0, 0.2), (0.2, 0.3, 1.0), (1.0, 1.0, 0.1), (0.9, 0.2, 0.9),
          (0.1, 0.9, 0.9), (0.6, 0.4, 0.2), (0.3, 0.6, 0.9)]
STRIP = [(6.3 + 7.13 * (i // 2), 12.2 + 37.4 * (i % 2) + 1.3 * i) for i in range(8)]

PRIMITIVES = {
    "GL_POINTS": RING, "GL_LINES": RING, "GL_LINE_STRIP": RING, "GL_LINE_LOOP": RING,
    "GL_TRIANGLES": RING[:6], "GL_TRIANGLE_STRIP": STRIP, "GL_TRIANGLE_FAN": RING,
    "GL_QUADS": RING, "GL_QUAD_STRIP": STRIP, "GL_POLYGON": RING,
}


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("prim", sorted(PRIMITIVES))
def test_primitive_matches_mesa(differential, prim, shade):
    def scene(gl, glu):
        _projection(gl)
        gl.glShadeModel(getattr(gl, shade))
        gl.glPointSize(3.0)
        gl.glBegin(getattr(gl, prim))
        for (x, y), col in zip(PRIMITIVES[prim], COLORS):
            gl.glColor3f(*col)
            gl.glVertex2f(x, y)
        gl.glEnd()
    scene.__name__ = f"{prim}_{shade}"
    differential(scene)


COLOR_FORMS = [
    ("glColor3ub", (200, 30, 90)), ("glColor4ub", (20, 230, 90, 255)), ("glColor3us", (50000, 3000, 65535)),
    ("glColor3ui", (4000000000, 1000000000, 300)), ("glColor3d", (0.25, 0.5, 0.75)),
    ("glColor4f", (0.9, 0.2, 0.3, 0.5)), ("glColor3b", (100, 20, 127)), ("glColor3s", (30000, 1000, 20000)),
    ("glColor3i", (2000000000, 500000000, 100)), ("glColor3fv", ((0.1, 0.6, 0.3),)),
    ("glColor4ubv", ((10, 20, 250, 255),)), ("glColor3dv", ((0.3, 0.3, 0.9),)),
]


@pytest.mark.parametrize("func,args", COLOR_FORMS, ids=[f for f, _ in COLOR_FORMS])
def test_color_forms_match_mesa(differential, func, args):
    """Each integer colour type is converted to float as GL's table 2.9 says."""
    def scene(gl, glu):
        _projection(gl)
        gl.glBegin(gl.GL_TRIANGLES)
        getattr(gl, func)(*args)
        gl.glVertex2f(4.3, 5.2); gl.glVertex2i(60, 7); gl.glVertex3d(30.2, 59.1, 0.0)
        gl.glEnd()
    differential(scene)


VERTEX_FORMS = [("glVertex2i", lambda x, y: (int(x), int(y))), ("glVertex2s", lambda x, y: (int(x), int(y))),
                ("glVertex2d", lambda x, y: (x, y)), ("glVertex3f", lambda x, y: (x, y, 0.5)),
                ("glVertex3i", lambda x, y: (int(x), int(y), 0)), ("glVertex4f", lambda x, y: (x * 2, y * 2, 0, 2.0)),
                ("glVertex4d", lambda x, y: (x, y, 0.0, 1.0)), ("glVertex2fv", lambda x, y: ((x, y),)),
                ("glVertex3dv", lambda x, y: ((x, y, 0.0),)), ("glVertex4iv", lambda x, y: ((int(x), int(y), 0, 1),))]


@pytest.mark.parametrize("func,make", VERTEX_FORMS, ids=[f for f, _ in VERTEX_FORMS])
def test_vertex_forms_match_mesa(differential, func, make):
    def scene(gl, glu):
        _projection(gl)
        gl.glBegin(gl.GL_TRIANGLE_FAN)
        for (x, y), col in zip(RING, COLORS):
            gl.glColor3f(*col)
            getattr(gl, func)(*make(x, y))
        gl.glEnd()
    differential(scene)


def test_current_colour_survives_glend(differential):
    """The last colour applies to later vertices, also after glEnd and in the next primitive."""
    def scene(gl, glu):
        _projection(gl)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(0.9, 0.1, 0.2)
        gl.glVertex2f(3.3, 3.1); gl.glVertex2f(30.2, 3.4)
        gl.glColor3f(0.1, 0.8, 0.3)
        gl.glVertex2f(15.7, 30.2)
        gl.glEnd()
        gl.glBegin(gl.GL_QUADS)  # no colour call: the green stays current
        gl.glVertex2f(35.2, 35.3); gl.glVertex2f(60.1, 35.2); gl.glVertex2f(60.3, 60.4); gl.glVertex2f(35.4, 60.2)
        gl.glEnd()
        gl.glRectf(5.2, 40.3, 25.1, 58.7)
    differential(scene)


def test_rect_forms(differential):
    def scene(gl, glu):
        _projection(gl)
        gl.glColor3f(0.3, 0.7, 0.9)
        gl.glRecti(3, 4, 20, 30)
        gl.glColor3ub(250, 100, 0)
        gl.glRectd(22.5, 4.5, 40.2, 30.3)
        gl.glRectfv((42.3, 5.1), (60.2, 60.4))
    differential(scene)


def test_consecutive_pairs_are_one_draw_call(differential):
    def scene(gl, glu):
        _projection(gl)
        for i in range(20):
            gl.glBegin(gl.GL_QUADS)
            gl.glColor3f(i / 20, 1 - i / 20, 0.5)
            x = 1.3 + i * 3.1
            gl.glVertex2f(x, 4.2); gl.glVertex2f(x + 2.5, 4.2); gl.glVertex2f(x + 2.5, 60.2); gl.glVertex2f(x, 60.2)
            gl.glEnd()
            gl.glBegin(gl.GL_TRIANGLE_STRIP)
            gl.glVertex2f(x, 61.1); gl.glVertex2f(x + 2, 61.1); gl.glVertex2f(x, 63.3)
            gl.glEnd()
    *_, stats = differential(scene)
    assert stats["draw_calls"] == 1, stats
    assert stats["programs_compiled"] == 1, stats


def test_state_change_splits_batches(differential):
    def scene(gl, glu):
        _projection(gl)
        for i in range(4):
            gl.glLineWidth((1.0, 2.0)[i % 2])   # a change of state (no line is drawn)
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glColor3f(0.2 * i, 0.5, 0.9)
            gl.glVertex2f(3.3 + 6 * i, 3.1); gl.glVertex2f(30.2 + 6 * i, 3.4); gl.glVertex2f(15.7, 30.2 + 6 * i)
            gl.glEnd()
    *_, stats = differential(scene)
    assert stats["draw_calls"] == 4 and stats["flushes"] == 4, stats
    assert stats["programs_compiled"] == 1 and stats["cache_hits"] == 3, stats


def test_raster_state_changes_between_triangles_are_carried(differential):
    """A change of raster state alone (here the depth function) between triangles leaves them
    pending: one flush, a draw call per state, as Mesa's four draws."""
    def scene(gl, glu):
        _projection(gl)
        for i in range(4):
            gl.glDepthFunc((gl.GL_LESS, gl.GL_ALWAYS)[i % 2])   # a change of state (the depth test is off)
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glColor3f(0.2 * i, 0.5, 0.9)
            gl.glVertex2f(3.3 + 6 * i, 3.1); gl.glVertex2f(30.2 + 6 * i, 3.4); gl.glVertex2f(15.7, 30.2 + 6 * i)
            gl.glEnd()
    *_, stats = differential(scene)
    assert stats["draw_calls"] == 4 and stats["flushes"] == 1, stats
    assert stats["programs_compiled"] == 1, stats


@pytest.mark.parametrize("lit", [False, True])
def test_modelview_changes_between_primitives_are_carried_into_one_draw(differential, lit):
    """glTranslatef between primitives (a colour between them too): the renderer draws all four
    triangles at the next flush, from one vertex buffer -- in one draw call, each vertex reading
    its matrix's u_mvp (ShaderKey.matrix_runs), where u_mvp is all the matrix gives the shader;
    lit (the normal matrix and the eye position too), a draw call per matrix.  Equal to Mesa's
    four draws."""
    def scene(gl, glu):
        _projection(gl)
        if lit:
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
            gl.glEnable(gl.GL_COLOR_MATERIAL)
            gl.glNormal3f(0.3, 0.2, 0.9)
        for i in range(4):
            gl.glTranslatef(1.5, 2.5, 0)
            gl.glColor3f(0.2 * i, 0.5, 0.9)
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glVertex2f(3.3, 3.1); gl.glVertex2f(30.2, 3.4); gl.glVertex2f(15.7, 30.2)
            gl.glEnd()
    *_, stats = differential(scene)
    assert stats["flushes"] == 1 and stats["draw_calls"] == (4 if lit else 1), stats


def test_too_few_vertices_draw_nothing(ctx):
    from glcompat.gl import glBegin, glEnd, glVertex2f, GL_TRIANGLES, GL_QUADS, GL_LINES
    for mode, n in ((GL_TRIANGLES, 2), (GL_QUADS, 3), (GL_LINES, 1)):
        glBegin(mode)
        for i in range(n):
            glVertex2f(0.1 * i, 0.2)
        glEnd()
    assert not ctx.read_pixels().any()
    assert ctx.stats["draw_calls"] == 0


def test_vertex_outside_begin_is_ignored(ctx):
    from glcompat.gl import glVertex2f, glBegin, glEnd, GL_TRIANGLES
    glVertex2f(0, 0); glVertex2f(1, 0); glVertex2f(0, 1)
    glBegin(GL_TRIANGLES)
    glEnd()
    assert not ctx.read_pixels().any()


def test_bad_vertex_value_is_a_type_error_and_later_frames_are_clean(ctx):
    """A bad value raises at the call (as PyOpenGL's ArgumentError does), stores nothing, and neither
    the geometry buffered before it nor the next calls suffer."""
    from glcompat.gl import glVertex2f, glBegin, glEnd, glColor3f, glColor4f, GL_TRIANGLES
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0); glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(-1, 1)   # valid, kept
    with pytest.raises(TypeError, match="glVertex2f"):
        glVertex2f("a", 0)
    glEnd()
    for bad in (("a", 0, 0), (None, 0, 0), ("0.5", 0, 0), (np.zeros(2), 0, 0)):
        with pytest.raises(TypeError, match="glColor"):
            (glColor3f if len(bad) == 3 else glColor4f)(*bad)
    glBegin(GL_TRIANGLES)
    glVertex2f(1, 1); glVertex2f(-1, 1); glVertex2f(1, -1)   # still red: the bad colours stored nothing
    glEnd()
    img = ctx.read_pixels()
    assert (img[60, 3] == (255, 0, 0, 255)).all() and (img[3, 60] == (255, 0, 0, 255)).all()


# Two smooth-shaded quads, the first reaching outside the view volume: Mesa draws consecutive
# glBegin(GL_QUADS) blocks as one draw and splits all of its quads the clipping pipeline's way,
# which shows because the second quad's colours differ along both diagonals.
_CLIPPED_QUAD = [((0.486, 0.25, 0.72), (-1.3, 1.2, 0)), ((0.486, 0.25, 0.72), (0.822, -0.875, 0.637)),
                 ((0.497, 0.438, 0.485), (-0.81, 0.448, 0.323)), ((0.399, 0.525, 0.395), (-0.536, 0.632, 0.041))]
_INSIDE_QUAD = [((0.624, 0.636, 0.194), (0.159, 0.075, 0.362)), ((0.344, 0.283, 0.778), (-0.71, -0.383, -0.759)),
                ((0.545, 0.917, 0.816), (0.89, 0.069, -0.274)), ((0.505, 0.887, 0.226), (-0.561, 0.436, -0.844))]


@pytest.mark.parametrize("order", ["clipped first", "inside first", "inside alone"])
@pytest.mark.parametrize("blocks", [1, 2])
@pytest.mark.parametrize("between", [None, "glTexCoord2f", "glColor4f", "glVertex4f"])
def test_quad_split_is_chosen_per_draw(differential, order, blocks, between):
    """Mesa ends a draw where its vertex format grows (``between`` the quads: a first texture
    coordinate, four colour components after three, a fourth coordinate), so each part decides alone."""
    quads = {"clipped first": [_CLIPPED_QUAD, _INSIDE_QUAD], "inside first": [_INSIDE_QUAD, _CLIPPED_QUAD],
             "inside alone": [_INSIDE_QUAD]}[order]

    def scene(gl, glu):
        gl.glBegin(gl.GL_QUADS)
        for k, quad in enumerate(quads):
            if k and blocks == 2:
                gl.glEnd()
            if k and between == "glTexCoord2f":
                gl.glTexCoord2f(0.25, 0.5)
            if k and blocks == 2:
                gl.glBegin(gl.GL_QUADS)
            for colour, vertex in quad:
                if k and between == "glColor4f":
                    gl.glColor4f(*colour, 1.0)
                else:
                    gl.glColor3f(*colour)
                if k and between == "glVertex4f":
                    gl.glVertex4f(*vertex, 1.0)
                else:
                    gl.glVertex3f(*vertex)
        gl.glEnd()
    differential(scene, 48, 48)


@pytest.mark.parametrize("after", [1, 2, 3])
def test_quad_strip_goes_on_after_its_vertex_format_grows(differential, after):
    """A first glTexCoord after six strip vertices: Mesa draws the two quads so far and carries the
    last edge into a new draw, which one more vertex does not complete and two more do."""
    points = [(0.595, 0.784, 0.203), (-0.945, 0.679, -0.886), (-0.381, -0.147, -0.896), (-0.221, 0.945, 0.914),
              (-0.693, 0.421, 0.048), (-0.27, 0.136, -0.338), (-0.518, 0.234, -0.79), (0.5, -0.6, 0.1),
              (0.2, -0.9, 0.3)]

    def scene(gl, glu):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for k, p in enumerate(points[:6 + after]):
            if k == 6:
                gl.glTexCoord2f(-1.3, -1.3)
            gl.glColor3f(k / 9, 1 - k / 9, (k % 3) / 2)
            gl.glVertex3f(*p)
        gl.glEnd()
        gl.glBegin(gl.GL_TRIANGLES)   # the next primitive draws as it should
        gl.glColor3f(0.9, 0.9, 0.1)
        gl.glVertex2f(0.3, 0.3); gl.glVertex2f(0.9, 0.35); gl.glVertex2f(0.6, 0.95)
        gl.glEnd()
    differential(scene, 48, 48)


_FLOOR = ((-2, 0, 2), (2, 0, 2), (2, 0, -2), (-2, 0, -2))


def _tilted_floor_view(g, u):
    """A floor seen at a slant through a perspective: its depth, and so 1/w, changes across it."""
    g.glClearColor(207 / 255, 92 / 255, 46 / 255, 1)
    g.glClear(g.GL_COLOR_BUFFER_BIT)
    g.glMatrixMode(g.GL_PROJECTION)
    u.gluPerspective(45, 1.33, 0.1, 100)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glTranslatef(0, -0.8, -6)
    g.glRotatef(25, 1, 0, 0)
    g.glEnable(g.GL_BLEND)
    g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)


def _floor_immediate(g):
    g.glBegin(g.GL_QUADS)
    for v in _FLOOR:
        g.glVertex3f(*v)
    g.glEnd()


def _floor_array(g):
    g.glEnableClientState(g.GL_VERTEX_ARRAY)
    g.glVertexPointer(3, g.GL_FLOAT, 0, np.array(_FLOOR, np.float32))
    g.glDrawArrays(g.GL_QUADS, 0, 4)
    g.glDisableClientState(g.GL_VERTEX_ARRAY)


def _floor_list(g):
    floor = g.glGenLists(1)
    g.glNewList(floor, g.GL_COMPILE)
    _floor_immediate(g)
    g.glEndList()
    g.glCallList(floor)


def _floor_list_setting_its_colour(g):
    floor = g.glGenLists(1)
    g.glNewList(floor, g.GL_COMPILE)
    g.glBegin(g.GL_POINTS)
    g.glVertex3f(0, 50, 0)       # off screen: a primitive before the colour does not change it
    g.glEnd()
    g.glColor4f(0.6, 0.6, 0.7, 0.7)
    _floor_immediate(g)
    g.glEndList()
    g.glColor3f(1, 1, 1)
    g.glCallList(floor)


@pytest.mark.parametrize("draw", [_floor_immediate, _floor_array, _floor_list, _floor_list_setting_its_colour],
                         ids=["immediate", "array", "list", "list-own-colour"])
def test_a_constant_colour_is_not_interpolated(differential, draw):
    """A colour no vertex sets (glColor before glBegin, no colour array, a list that leaves it to the
    call or sets it outside glBegin/glEnd) is the same in every fragment in Mesa: its fixed-function fragment program reads the
    current colour as a constant.  Interpolated with perspective it would wobble in the last bit,
    and alpha 0.7 (178.5/255) sits on a rounding edge, so the blend would differ by 2 in a few
    percent of the pixels."""
    def scene(g, u):
        _tilted_floor_view(g, u)
        g.glColor4f(0.6, 0.6, 0.7, 0.7)
        draw(g)
    differential(scene, 160, 120)
