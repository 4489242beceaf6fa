"""Evaluators (glMap1/2, glMapGrid, glEvalCoord/Point/Mesh, glGetMap) against Mesa's, in the styles of
the Red Book's bezcurve, bezsurf, bezmesh and texturesurf programs."""
import numpy as np
import pytest

import glcompat
from glcompat import gl
from oracle import mesa_error

CURVE = [[-4.0, -4.0, 0.0], [-2.0, 4.0, 0.0], [2.0, -4.0, 0.0], [4.0, 4.0, 0.0]]


def _surface():
    u, v = np.meshgrid(np.arange(4), np.arange(4), indexing="ij")
    z = np.where(((u == 1) | (u == 2)) & ((v == 1) | (v == 2)), 3.0, -1.0)
    return np.stack([2.0 * (u - 1.5), 2.0 * (v - 1.5), z], axis=-1)


def _curve_view(g):
    g.glMatrixMode(g.GL_PROJECTION)
    g.glOrtho(-5.0, 5.0, -5.0, 5.0, -5.0, 5.0)
    g.glMatrixMode(g.GL_MODELVIEW)


def _surface_view(g, u):
    g.glMatrixMode(g.GL_PROJECTION)
    u.gluPerspective(40.0, 1.0, 1.0, 40.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    u.gluLookAt(4.0, -9.0, 8.0, 0, 0, 0, 0, 0, 1)


def test_bezcurve_with_evalcoord_in_a_line_strip(differential):
    def scene(g, u):
        _curve_view(g)
        g.glMap1f(g.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
        g.glEnable(g.GL_MAP1_VERTEX_3)
        g.glColor3f(1.0, 1.0, 0.0)
        g.glBegin(g.GL_LINE_STRIP)
        for i in range(31):
            g.glEvalCoord1f(i / 30.0)
        g.glEnd()
        g.glPointSize(5.0)
        g.glBegin(g.GL_POINTS)
        for p in CURVE:
            g.glVertex3fv(p)
        g.glEnd()
    differential(scene)


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_evalmesh1_on_a_grid_with_a_colour_map(differential, mode):
    def scene(g, u):
        _curve_view(g)
        g.glMap1f(g.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
        g.glMap1f(g.GL_MAP1_COLOR_4, 0.0, 1.0, [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]])
        g.glEnable(g.GL_MAP1_VERTEX_3)
        g.glEnable(g.GL_MAP1_COLOR_4)
        g.glMapGrid1f(17, 0.1, 0.9)
        g.glEvalMesh1(getattr(g, mode), 2, 15)
    differential(scene)


@pytest.mark.parametrize("mode", ["GL_FILL", "GL_LINE", "GL_POINT"])
def test_bezsurf_lit_with_auto_normal(differential, mode):
    def scene(g, u):
        _surface_view(g, u)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0.0, -1.0, 2.0, 0.0))
        g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_DIFFUSE, (0.6, 0.6, 0.6, 1.0))
        g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        g.glMaterialf(g.GL_FRONT_AND_BACK, g.GL_SHININESS, 50.0)
        g.glMap2f(g.GL_MAP2_VERTEX_3, 0, 1, 0, 1, _surface())
        g.glEnable(g.GL_MAP2_VERTEX_3)
        g.glEnable(g.GL_AUTO_NORMAL)
        g.glMapGrid2f(9, 0.0, 1.0, 7, 0.0, 1.0)
        g.glEvalMesh2(getattr(g, mode), 0, 9, 0, 7)
    differential(scene)


def test_texturesurf_colour_and_texcoord_maps_and_evalpoint(differential):
    """A texture-coordinate map with a checker texture, plus glEvalPoint2 quads of a shifted grid."""
    def scene(g, u):
        _surface_view(g, u)
        g.glEnable(g.GL_DEPTH_TEST)
        image = ((np.indices((8, 8)).sum(axis=0) % 2)[..., None] * np.array([250, 200, 40])).astype(np.uint8)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glBindTexture(g.GL_TEXTURE_2D, g.glGenTextures(1))
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 8, 8, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, image)
        for pname in (g.GL_TEXTURE_MIN_FILTER, g.GL_TEXTURE_MAG_FILTER):
            g.glTexParameteri(g.GL_TEXTURE_2D, pname, g.GL_NEAREST)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glMap2f(g.GL_MAP2_VERTEX_3, 0, 1, 0, 1, _surface())
        g.glMap2f(g.GL_MAP2_TEXTURE_COORD_2, 0, 1, 0, 1, [[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]])
        g.glEnable(g.GL_MAP2_VERTEX_3)
        g.glEnable(g.GL_MAP2_TEXTURE_COORD_2)
        g.glMapGrid2f(12, 0.0, 1.0, 12, 0.0, 1.0)
        g.glEvalMesh2(g.GL_FILL, 0, 12, 0, 6)
        g.glBegin(g.GL_QUADS)
        for i in range(0, 12, 2):
            for j in (8, 10):
                for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    g.glEvalPoint2(i + di, j + dj)
        g.glEnd()
    differential(scene)


def test_a_rational_patch_with_auto_normal(differential):
    """GL_MAP2_VERTEX_4 with weights: the normal of the projected patch (Mesa's rational correction)."""
    def scene(g, u):
        _surface_view(g, u)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        points = np.concatenate([_surface(), np.ones((4, 4, 1))], axis=-1)
        points[1:3, 1:3] *= 2.5                     # heavier inner control points
        g.glMap2f(g.GL_MAP2_VERTEX_4, 0, 1, 0, 1, points)
        g.glEnable(g.GL_MAP2_VERTEX_4)
        g.glEnable(g.GL_AUTO_NORMAL)
        g.glMapGrid2f(10, 0.0, 1.0, 10, 0.0, 1.0)
        g.glEvalMesh2(g.GL_FILL, 0, 10, 0, 10)
    differential(scene)


def test_evaluation_leaves_the_current_values_and_queries_answer_as_mesa(mesa):
    def scene(g, u):
        g.glColor4f(0.25, 0.5, 0.75, 1.0)
        g.glMap1f(g.GL_MAP1_VERTEX_3, 0.0, 2.0, CURVE)
        g.glMap1f(g.GL_MAP1_COLOR_4, 0.0, 1.0, [[1, 0, 0, 1], [0, 1, 0, 1]])
        g.glEnable(g.GL_MAP1_VERTEX_3)
        g.glEnable(g.GL_MAP1_COLOR_4)
        g.glMapGrid1f(5, 0.5, 1.5)
        g.glBegin(g.GL_POINTS)
        g.glEvalCoord1f(0.3)
        g.glEnd()
        def get(target, query, n, dtype=np.float32):   # PyOpenGL's glGetMap*v fill an array given them
            out = np.zeros(n, dtype)
            (g.glGetMapiv if dtype == np.int32 else g.glGetMapfv)(target, query, out)
            return out.tolist()
        return ([float(x) for x in g.glGetFloatv(g.GL_CURRENT_COLOR)],
                get(g.GL_MAP1_VERTEX_3, g.GL_COEFF, 12), get(g.GL_MAP1_VERTEX_3, g.GL_ORDER, 1, np.int32),
                get(g.GL_MAP1_VERTEX_3, g.GL_DOMAIN, 2), get(g.GL_MAP2_NORMAL, g.GL_COEFF, 3),
                get(g.GL_MAP2_NORMAL, g.GL_ORDER, 2, np.int32),
                int(g.glGetIntegerv(g.GL_MAP1_GRID_SEGMENTS)),
                [float(x) for x in g.glGetFloatv(g.GL_MAP1_GRID_DOMAIN)],
                int(g.glIsEnabled(g.GL_MAP1_COLOR_4)), int(g.glIsEnabled(g.GL_AUTO_NORMAL)))
    _, theirs = mesa.render(scene, 8, 8)
    with glcompat.create_context(8, 8):
        assert scene(gl, glcompat.glu) == theirs


def test_eval_bit_saves_the_grids_and_the_enables(mesa):
    def scene(g, u):
        g.glMapGrid2f(4, 0.0, 1.0, 6, -1.0, 1.0)
        g.glEnable(g.GL_MAP2_VERTEX_3)
        g.glPushAttrib(g.GL_EVAL_BIT)
        g.glMapGrid2f(9, 0.5, 0.7, 3, 0.0, 2.0)
        g.glDisable(g.GL_MAP2_VERTEX_3)
        g.glEnable(g.GL_AUTO_NORMAL)
        g.glPopAttrib()
        return ([int(x) for x in g.glGetIntegerv(g.GL_MAP2_GRID_SEGMENTS)],
                [float(x) for x in g.glGetFloatv(g.GL_MAP2_GRID_DOMAIN)],
                int(g.glIsEnabled(g.GL_MAP2_VERTEX_3)), int(g.glIsEnabled(g.GL_AUTO_NORMAL)))
    _, theirs = mesa.render(scene, 8, 8)
    with glcompat.create_context(8, 8):
        assert scene(gl, glcompat.glu) == theirs


ERRORS = [   # PyOpenGL's forms: the orders and the stride are the array's shape
    ("u1 == u2", lambda g: g.glMap1f(g.GL_MAP1_VERTEX_3, 1.0, 1.0, np.zeros((4, 3)))),
    ("order 31", lambda g: g.glMap1f(g.GL_MAP1_VERTEX_3, 0.0, 1.0, np.zeros((31, 3)))),
    ("stride < 3", lambda g: g.glMap1f(g.GL_MAP1_VERTEX_3, 0.0, 1.0, np.zeros((4, 2)))),
    ("a 2-D target for glMap1", lambda g: g.glMap1f(g.GL_MAP2_VERTEX_3, 0.0, 1.0, np.zeros((4, 3)))),
    ("v1 == v2", lambda g: g.glMap2f(g.GL_MAP2_VERTEX_3, 0.0, 1.0, 2.0, 2.0, np.zeros((3, 3, 3)))),
    ("grid of 0", lambda g: g.glMapGrid1f(0, 0.0, 1.0)),
    ("glEvalMesh1 GL_FILL", lambda g: g.glEvalMesh1(g.GL_FILL, 0, 4)),
    ("glGetMapfv GL_TEXTURE_2D", lambda g: g.glGetMapfv(g.GL_TEXTURE_2D, g.GL_COEFF, np.zeros(4, np.float32))),
]


@pytest.mark.parametrize("name,call", ERRORS, ids=[e[0] for e in ERRORS])
def test_errors_are_mesas(mesa, name, call):
    """Each bad call sets the error Mesa sets (PyOpenGL raises it as a GLError; so does glcompat)."""
    expected = mesa_error(mesa, call)
    assert expected != 0
    with glcompat.create_context(8, 8), pytest.raises(glcompat.GLError) as info:
        call(gl)
    assert info.value.err == expected


def test_the_c_forms_define_the_same_maps():
    """glMap1f(target, u1, u2, stride, order, points) and glMap2f's ten arguments, as C programs pass
    them: the same control points as PyOpenGL's forms (read back with glGetMapfv)."""
    surface = _surface()
    with glcompat.create_context(4, 4):
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, surface)
        short = gl.glGetMapfv(gl.GL_MAP2_VERTEX_3, gl.GL_COEFF)
        padded = np.concatenate([surface, np.full((4, 4, 1), 9.0)], axis=-1)   # a stride of 4 values
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 16, 4, 0, 1, 4, 4, padded.ravel())
        assert np.array_equal(gl.glGetMapfv(gl.GL_MAP2_VERTEX_3, gl.GL_COEFF), short)
        gl.glMap1f(gl.GL_MAP1_NORMAL, 0, 1, 4, 3, np.arange(12.0))
        assert gl.glGetMapfv(gl.GL_MAP1_NORMAL, gl.GL_COEFF).tolist() == [0, 1, 2, 4, 5, 6, 8, 9, 10]
        with pytest.raises(ValueError, match="need 11 values, got 10"):
            gl.glMap1f(gl.GL_MAP1_NORMAL, 0, 1, 4, 3, np.arange(10.0))


def test_evalmesh_in_a_display_list_evaluates_when_the_list_is_called(differential):
    """GL evaluates a list's glEvalMesh at glCallList, with the maps and grid of then."""
    def scene(g, u):
        _curve_view(g)
        g.glMap1f(g.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
        g.glEnable(g.GL_MAP1_VERTEX_3)
        g.glMapGrid1f(10, 0.0, 1.0)
        lst = g.glGenLists(1)
        g.glNewList(lst, g.GL_COMPILE)
        g.glEvalMesh1(g.GL_LINE, 0, 10)
        g.glEndList()
        g.glMap1f(g.GL_MAP1_VERTEX_3, 0.0, 1.0, [[x, -y, z] for x, y, z in CURVE])
        g.glMapGrid1f(20, 0.0, 1.0)
        g.glCallList(lst)
    differential(scene)


@pytest.mark.parametrize("change_map", [False, True])
def test_evalcoord_and_evalpoint_in_a_display_list_evaluate_at_the_call(differential, change_map):
    """A primitive of a display list with glEvalCoord and glEvalPoint among its vertices: GL
    evaluates them when the list is called, with the maps and grid of then (a map changed after the
    compile draws the new curve), between the vertices given as they are."""
    def scene(g, u):
        g.glMap1f(g.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
        g.glEnable(g.GL_MAP1_VERTEX_3)
        g.glMapGrid1f(8, 0.0, 1.0)
        lst = g.glGenLists(1)
        g.glNewList(lst, g.GL_COMPILE)
        g.glColor3f(1.0, 0.5, 0.0)
        g.glBegin(g.GL_LINE_STRIP)
        g.glVertex2f(-0.95, -0.95)
        for i in range(11):
            g.glEvalCoord1f(i / 10.0)
        g.glColor3f(0.0, 0.5, 1.0)
        g.glVertex2f(0.95, -0.95)
        for i in range(0, 9, 2):
            g.glEvalPoint1(i)
        g.glEnd()
        g.glPointSize(3.0)
        g.glBegin(g.GL_POINTS)
        g.glEvalCoord1f(0.5)
        g.glEnd()
        g.glEndList()
        if change_map:
            g.glMap1f(g.GL_MAP1_VERTEX_3, 0.0, 1.0, [[x, -y, z] for x, y, z in CURVE])
            g.glMapGrid1f(4, 0.0, 1.0)
        g.glColor3f(1, 1, 1)
        g.glCallList(lst)
        g.glTranslatef(0.1, 0.1, 0)
        g.glCallList(lst)
    differential(scene)