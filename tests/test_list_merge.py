"""Display lists draw their primitives as Mesa's compile merged them (glcompat.listmerge), against
Mesa: incomplete independent primitives shift the next ones, line strips beside strips or lines
become GL_LINES (stipple starts again at every segment), and a vertex list ends at a list command, at a vertex call outside glBegin/glEnd and where
the vertex format grows; an attribute first given inside a begun primitive keeps the whole list as
given, as do GL_COMPILE_AND_EXECUTE's own execution and GLU's recorded quadrics.  Each scene is
also right where nothing merges: drawn directly."""
import math

import numpy as np
import pytest

from glcompat import constants as c
from glcompat.listmerge import called_ranges
from scenes import perspective


def _ortho(g):
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0, 48, 0, 48, -1, 1)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()


def _primitives(g, prims, colour_before=None):
    for k, (mode, count) in enumerate(prims):
        if k == colour_before:
            g.glColor3f(1.0, 0.5, 0.2)
        g.glBegin(getattr(g, mode))
        for j in range(count):
            a = 2 * math.pi * j / count
            if colour_before is None:
                g.glColor3f(0.3 + 0.1 * j, 0.5, 0.2 + 0.2 * k)
            g.glVertex2f(8 + 14 * k + 6 * math.cos(a) + (j % 2) * 3, 24 + 18 * math.sin(a))
        g.glEnd()


def _scene(prims, listed, stipple=False, colour_before=None):
    def body(g):
        if stipple:
            g.glEnable(g.GL_LINE_STIPPLE)
            g.glLineStipple(1, 0x0F0F)
        _primitives(g, prims, colour_before)
    return _listed(body) if listed else lambda g, u: (_ortho(g), body(g))


SEQUENCES = {
    "triangles 4 + 3": [("GL_TRIANGLES", 4), ("GL_TRIANGLES", 3)],
    "triangles 5 + 3 + 3": [("GL_TRIANGLES", 5), ("GL_TRIANGLES", 3), ("GL_TRIANGLES", 3)],
    "quads 5 + 4": [("GL_QUADS", 5), ("GL_QUADS", 4)],
    "triangles 4, quads 4 (two modes: no merge)": [("GL_TRIANGLES", 4), ("GL_QUADS", 4)],
    "lines 3 + 2": [("GL_LINES", 3), ("GL_LINES", 2)],
    "lines 1 + 2 (too short first)": [("GL_LINES", 1), ("GL_LINES", 2)],
    "triangles 2 + 3 (too short first)": [("GL_TRIANGLES", 2), ("GL_TRIANGLES", 3)],
    "strip 3, lines 3 + 2": [("GL_LINE_STRIP", 3), ("GL_LINES", 3), ("GL_LINES", 2)],
    "triangle strips 4 + 5": [("GL_TRIANGLE_STRIP", 4), ("GL_TRIANGLE_STRIP", 5)],
    "fans 5 + 4 (never merged)": [("GL_TRIANGLE_FAN", 5), ("GL_TRIANGLE_FAN", 4)],
}


@pytest.mark.parametrize("listed", [False, True], ids=["direct", "list"])
@pytest.mark.parametrize("name", sorted(SEQUENCES))
def test_merged_primitives_as_mesa_draws_them(differential, name, listed):
    differential(_scene(SEQUENCES[name], listed), width=48, height=48)


@pytest.mark.parametrize("prims", [[("GL_LINE_STRIP", 3)] * 3, [("GL_LINE_STRIP", 4)] * 2, [("GL_LINE_STRIP", 3)],
                                   [("GL_LINE_LOOP", 3)] * 3, [("GL_LINE_STRIP", 1), ("GL_LINE_STRIP", 3)]],
                         ids=["3 strips", "2 strips of 4", "1 strip", "3 loops", "strips of 1 and 3"])
@pytest.mark.parametrize("listed", [False, True], ids=["direct", "list"])
def test_stippled_strips_as_mesa_draws_them(differential, prims, listed):
    """Strips next to strips are segments of GL_LINES in Mesa's list (the stipple pattern starts
    again at each); one strip alone, and loops, keep theirs running."""
    differential(_scene(prims, listed, stipple=True), width=48, height=48)


@pytest.mark.parametrize("mode, counts", [("GL_LINES", (3, 2)), ("GL_TRIANGLES", (4, 3)), ("GL_LINE_STRIP", (3, 3))])
@pytest.mark.parametrize("colour_before", [0, 1], ids=["colour first", "colour after a primitive"])
def test_a_growing_vertex_format_starts_a_vertex_list(differential, mode, counts, colour_before):
    """A colour first given after a primitive without one: Mesa's compile starts a new vertex list
    there, and nothing merges across it."""
    differential(_scene([(mode, n) for n in counts], True, stipple=mode == "GL_LINE_STRIP",
                        colour_before=colour_before), width=48, height=48)


def _compile_and_execute(call_after):
    def scene(g, u):
        _ortho(g)
        name = g.glGenLists(1)
        g.glNewList(name, g.GL_COMPILE_AND_EXECUTE)
        for k, count in enumerate((4, 3)):
            g.glBegin(g.GL_TRIANGLES)
            for j in range(count):
                g.glVertex2f(4 + 20 * k + 12 * (j % 2), 6 + 30 * (j // 2) + 3 * j)
            g.glEnd()
        g.glEndList()
        if call_after:
            g.glClear(g.GL_COLOR_BUFFER_BIT)
            g.glCallList(name)
    return scene


@pytest.mark.parametrize("call_after", [False, True], ids=["the compile's execution", "a later glCallList"])
def test_compile_and_execute_runs_as_immediate_mode_and_calls_merged(differential, call_after):
    differential(_compile_and_execute(call_after), width=48, height=48)


def test_recorded_quadrics_replay_immediate_mode(differential):
    """GLU's quadrics are recorded as lists of glcompat's own and replayed: as libGLU's immediate
    calls draw them, stippled outline strips running on, not as a list of the user's would."""
    def scene(g, u):
        perspective(g, u)
        g.glEnable(g.GL_LINE_STIPPLE)
        g.glLineStipple(1, 0x0F0F)
        q = u.gluNewQuadric()
        u.gluQuadricDrawStyle(q, u.GLU_LINE)
        for _ in range(3):   # the second call records, the third replays
            g.glClear(g.GL_COLOR_BUFFER_BIT)
            u.gluSphere(q, 1.0, 12, 8)
    differential(scene, width=48, height=48)


def test_ranges_that_merge_nothing_are_kept_as_they_are():
    for ranges in ([[c.GL_TRIANGLES, 0, 6]], [[c.GL_TRIANGLES, 0, 3], [c.GL_LINES, 3, 4]],
                   [[c.GL_LINE_LOOP, 0, 3], [c.GL_LINE_LOOP, 3, 3]], [[c.GL_TRIANGLE_FAN, 0, 4], [c.GL_TRIANGLE_FAN, 4, 4]]):
        assert called_ranges(ranges) is ranges
    merged = called_ranges([[c.GL_TRIANGLES, 0, 4], [c.GL_TRIANGLES, 4, 3]])
    assert merged == [[c.GL_TRIANGLES, 0, 7]]
    strips = called_ranges([[c.GL_LINE_STRIP, 0, 3], [c.GL_LINE_STRIP, 3, 3]])
    assert len(strips) == 1 and strips[0][0] == c.GL_LINES
    np.testing.assert_array_equal(strips[0][3], [0, 1, 1, 2, 3, 4, 4, 5])


def _tri(g, k, count, colour_from=None, vertex2=False):
    """Primitive k of GL_TRIANGLES: ``count`` vertices; a colour from vertex ``colour_from`` on."""
    g.glBegin(g.GL_TRIANGLES)
    for j in range(count):
        if colour_from is not None and j >= colour_from:
            g.glColor3f(0.2 + 0.2 * j, 0.9 - 0.1 * j, 0.3)
        x, y = 4 + 14 * k + 10 * (j % 2), 6 + 9 * j
        if vertex2:
            g.glVertex2f(x, y)
        else:
            g.glVertex3f(x, y, 0.0)
    g.glEnd()


def _listed(body):
    def scene(g, u):
        _ortho(g)
        name = g.glGenLists(1)
        g.glNewList(name, g.GL_COMPILE)
        body(g)
        g.glEndList()
        g.glCallList(name)
    return scene


BETWEEN = {
    "glColor": lambda g: g.glColor3f(1.0, 0.0, 0.0),
    "glNormal": lambda g: g.glNormal3f(0.0, 1.0, 0.0),
    "glTexCoord": lambda g: g.glTexCoord2f(0.5, 0.5),
    "glFogCoord": lambda g: g.glFogCoordf(0.3),
}


@pytest.mark.parametrize("call", sorted(BETWEEN))
def test_a_vertex_call_between_primitives_ends_the_vertex_list(differential, call):
    """A vertex call outside glBegin/glEnd is a list command of Mesa's: nothing merges across it,
    even when it sets the value the list already had."""
    def body(g):
        BETWEEN[call](g)
        _tri(g, 0, 4, colour_from=0)
        BETWEEN[call](g)
        _tri(g, 1, 3, colour_from=0)
    differential(_listed(body), width=48, height=48)


@pytest.mark.parametrize("first, second, merges", [(True, False, True), (False, True, False)],
                         ids=["glVertex3f then 2f (no growth: merged)", "glVertex2f then 3f (growth: a new vertex list)"])
def test_a_vertex_size_that_grows_starts_a_vertex_list(differential, first, second, merges):
    def body(g):
        _tri(g, 0, 4, vertex2=not first)
        _tri(g, 1, 3, vertex2=not second)
    differential(_listed(body), width=48, height=48)


@pytest.mark.parametrize("state_call", [False, True], ids=["one vertex list", "a state call between"])
@pytest.mark.parametrize("at", [1, 2])
def test_an_attribute_first_given_inside_a_primitive_keeps_the_whole_list_as_given(differential, at, state_call):
    """A colour first given at vertex 1 or 2 of a primitive: Mesa replays the whole list as
    immediate mode, merging nothing -- in its other vertex lists either."""
    def body(g):
        _tri(g, 0, 4)
        _tri(g, 1, 3)
        if state_call:
            g.glEnable(g.GL_DITHER)
        _tri(g, 2, 4, colour_from=at)
        _tri(g, 0, 3, colour_from=0)
    differential(_listed(body), width=48, height=48)
