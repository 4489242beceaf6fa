"""Display lists, vertex arrays and buffer objects against Mesa (and against immediate mode)."""
import ctypes

import numpy as np
import pytest

import glcompat
from conftest import BAR
from glcompat import constants as c
from glcompat import gl
from oracle import agreement
from scenes import ortho, perspective
from test_immediate import COLORS, PRIMITIVES, RING
from test_textures import make_texture, texels


def _unit_quad(g):
    g.glBegin(g.GL_QUADS)
    g.glTexCoord2f(0, 0); g.glVertex2f(0, 0)
    g.glTexCoord2f(1, 0); g.glVertex2f(1, 0)
    g.glTexCoord2f(1, 1); g.glVertex2f(1, 1)
    g.glTexCoord2f(0, 1); g.glVertex2f(0, 1)
    g.glEnd()


def test_list_takes_the_current_colour_at_the_call(differential):
    def scene(g, u):
        ortho(g)
        quad = g.glGenLists(1)
        g.glNewList(quad, g.GL_COMPILE)
        _unit_quad(g)
        g.glEndList()
        for i, col in enumerate(COLORS[:6]):
            g.glColor3f(*col)
            g.glPushMatrix()
            g.glTranslatef(3.3 + 10 * i, 5.2 + 8 * i, 0)
            g.glScalef(8.2, 7.3, 1)
            g.glCallList(quad)
            g.glPopMatrix()
    *_, stats = differential(scene)


def test_list_with_state_changes_and_textures(differential):
    def scene(g, u):
        ortho(g)
        tex = make_texture(g, texels(4, 4, 3, seed=70))
        g.glBindTexture(g.GL_TEXTURE_2D, 0)
        obj = g.glGenLists(1)
        g.glNewList(obj, g.GL_COMPILE)
        g.glColor3f(1, 0.5, 0.2)                       # sets the current colour for what follows
        g.glBindTexture(g.GL_TEXTURE_2D, tex)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glPushMatrix()
        g.glScalef(20, 20, 1)
        _unit_quad(g)
        g.glTranslatef(1.2, 0.2, 0)
        g.glRotatef(15, 0, 0, 1)
        _unit_quad(g)
        g.glPopMatrix()
        g.glDisable(g.GL_TEXTURE_2D)
        g.glEndList()
        assert g.glIsEnabled(g.GL_TEXTURE_2D) == 0      # GL_COMPILE executes nothing
        g.glColor3f(0, 0, 1)
        g.glTranslatef(2.7, 2.3, 0)      # texel edges off the pixel centres
        g.glCallList(obj)
        g.glTranslatef(5.1, 30.2, 0)
        g.glCallList(obj)
        g.glRectf(-2, -2, 3, 3)                        # the list left the colour (1, 0.5, 0.2) current
    differential(scene)


def test_compile_and_execute_nesting_and_call_lists(differential):
    def scene(g, u):
        ortho(g)
        base = g.glGenLists(3)
        g.glNewList(base, g.GL_COMPILE_AND_EXECUTE)    # drawn now, and again below
        g.glBegin(g.GL_TRIANGLES)
        g.glColor3f(0.9, 0.2, 0.1); g.glVertex2f(2.2, 2.3); g.glVertex2f(12.1, 2.4); g.glVertex2f(6.3, 10.2)
        g.glEnd()
        g.glEndList()
        g.glNewList(base + 1, g.GL_COMPILE)
        g.glTranslatef(12, 0, 0)
        g.glCallList(base)                             # nested: resolved when called
        g.glEndList()
        g.glNewList(base + 2, g.GL_COMPILE)
        g.glTranslatef(0, 12, 0)
        g.glCallList(base + 1)
        g.glEndList()
        g.glListBase(base)
        g.glCallLists(5, g.GL_UNSIGNED_BYTE, bytes([1, 2, 2, 1, 0]))
        g.glCallLists(np.array([2, 2], np.uint32))
    differential(scene)


def _smooth_quads(g, x, y):
    """Two quads, not planar in colour: which diagonal a quad is split along shows."""
    g.glBegin(g.GL_QUADS)
    for dx in (0.0, 30.0):
        for k, (px, py) in enumerate(((0, 0), (26, 2), (24, 28), (1, 25))):
            g.glColor4f(*((1, 0, 0, 0.6), (0, 1, 0, 0.7), (0, 0, 1, 0.8), (1, 1, 1, 0.5))[k])
            g.glVertex2f(x + dx + px, y + py)
    g.glEnd()


def test_compile_and_execute_quads_split_as_immediate_mode_lists_as_lists(differential):
    """Mesa executes a GL_COMPILE_AND_EXECUTE list's calls as they come: its quads split as
    immediate mode's ((0,1,2)(0,2,3) inside the view); the same list called later, and a list called
    inside it, split as a list's ((0,1,3)(1,2,3))."""
    def scene(g, u):
        ortho(g)
        inner = g.glGenLists(2)
        outer = inner + 1
        g.glNewList(inner, g.GL_COMPILE)
        _smooth_quads(g, 2, 34)
        g.glEndList()
        g.glNewList(outer, g.GL_COMPILE_AND_EXECUTE)
        _smooth_quads(g, 2, 2)
        g.glCallList(inner)
        g.glEndList()
        g.glTranslatef(0, 0, 0.5)
        g.glColor4f(1, 1, 1, 1)
        g.glEnable(g.GL_SCISSOR_TEST)
        g.glScissor(0, 20, 64, 12)   # a band of the first quads again, as the list draws them
        g.glCallList(outer)
    differential(scene)


@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
@pytest.mark.parametrize("set_before", [False, True], ids=["colour unset before the push", "colour set before it"])
def test_push_and_pop_of_the_current_values_inside_a_list(mesa, mode, set_before):
    """glPushAttrib(GL_CURRENT_BIT) ... glPopAttrib inside a list: after the pop, a primitive with
    no colour of its own and the current colour after the list are what the pop restored (the
    call's colour, or the one the list set before the push), as in Mesa."""
    def scene(g, u):
        ortho(g)
        g.glColor4f(0.7, 0.1, 0.1, 1.0)
        name = g.glGenLists(1)
        g.glNewList(name, getattr(g, mode))
        if set_before:
            g.glColor4f(0.2, 0.3, 0.9, 1.0)
        g.glPushAttrib(g.GL_CURRENT_BIT)
        g.glColor4f(0.1, 0.8, 0.2, 1.0)
        g.glBegin(g.GL_TRIANGLES); g.glVertex2f(2, 2); g.glVertex2f(30, 3); g.glVertex2f(12, 30); g.glEnd()
        g.glPopAttrib()
        g.glBegin(g.GL_TRIANGLES); g.glVertex2f(34, 2); g.glVertex2f(62, 3); g.glVertex2f(44, 30); g.glEnd()
        g.glEndList()
        if mode == "GL_COMPILE":
            g.glCallList(name)
        after = [round(float(x), 4) for x in np.ravel(g.glGetFloatv(g.GL_CURRENT_COLOR))]
        g.glBegin(g.GL_TRIANGLES); g.glVertex2f(20, 34); g.glVertex2f(50, 36); g.glVertex2f(34, 62); g.glEnd()
        return after
    expected, mesa_after = mesa.render(scene, 64, 64)
    with glcompat.create_context(64, 64) as context:
        after = scene(glcompat.gl, glcompat.glu)
        got = context.read_pixels()
    assert after == mesa_after == ([0.2, 0.3, 0.9, 1.0] if set_before else [0.7, 0.1, 0.1, 1.0])
    share, worst = agreement(got, expected, 1)
    assert share >= BAR, f"only {share:.4%} of pixels within 1/255 of Mesa (max diff {worst})"


def test_current_values_around_a_nested_call(differential):
    """A colour set in a list before it calls another list is the one the called list draws with,
    a primitive after the call inherits what the called list left current, and a nested call in a
    GL_COMPILE_AND_EXECUTE list runs once, after the calls recorded before it."""
    def scene(g, u):
        ortho(g)
        quad = g.glGenLists(3)
        g.glNewList(quad, g.GL_COMPILE)
        g.glScalef(6.3, 5.2, 1)
        _unit_quad(g)
        g.glEndList()
        g.glNewList(quad + 1, g.GL_COMPILE)
        g.glColor3f(0.9, 0.3, 0.1)
        g.glPushMatrix(); g.glCallList(quad); g.glPopMatrix()
        g.glColor3f(0.2, 0.8, 0.4)
        g.glTranslatef(8.1, 0, 0)
        g.glEndList()
        g.glNewList(quad + 2, g.GL_COMPILE_AND_EXECUTE)
        g.glTranslatef(2.2, 3.4, 0)
        g.glCallList(quad + 1)
        g.glCallList(quad + 1)
        g.glRectf(0.3, 8.2, 6.1, 14.3)                  # green: what quad + 1 left current
        g.glEndList()
        g.glColor3f(0.1, 0.2, 0.9)
        g.glTranslatef(0, 20, 0)
        g.glCallList(quad + 2)
    differential(scene)


def _list_names(g, u):
    """glIsList over a list's life: generated, compiled (asked inside and after), deleted."""
    n = g.glGenLists(2)
    seen = [g.glIsList(n), g.glIsList(n + 1), g.glIsList(n + 2)]
    g.glNewList(n, g.GL_COMPILE)
    g.glColor3f(1, 0, 0)
    g.glEndList()
    seen += [g.glIsList(n), g.glIsList(n + 1)]
    g.glNewList(n + 40, g.GL_COMPILE)          # a name glGenLists did not hand out
    seen.append(g.glIsList(n + 40))
    g.glEndList()
    seen.append(g.glIsList(n + 40))
    g.glDeleteLists(n, 2)
    seen += [g.glIsList(n), g.glIsList(n + 1)]
    g.glCallList(n)          # an undefined list does nothing
    g.glCallList(12345)
    return seen


def test_list_names_generated_redefined_and_deleted(mesa, ctx):
    _, expected = mesa.render(_list_names, 8, 8)
    glcompat.make_current(ctx)
    assert _list_names(gl, None) == expected == [1, 1, 0, 1, 1, 0, 1, 0, 0]


LIST_ERRORS = [
    (lambda: gl.glNewList(0, c.GL_COMPILE), c.GL_INVALID_VALUE),
    (lambda: gl.glNewList(1, c.GL_FILL), c.GL_INVALID_ENUM),
    (lambda: gl.glEndList(), c.GL_INVALID_OPERATION),
    (lambda: gl.glGenLists(-1), c.GL_INVALID_VALUE),
    (lambda: gl.glCallLists(2, c.GL_DOUBLE, [1, 2]), c.GL_INVALID_ENUM),
    (lambda: (gl.glNewList(1, c.GL_COMPILE), gl.glNewList(2, c.GL_COMPILE)), c.GL_INVALID_OPERATION),
]


@pytest.mark.parametrize("call,err", LIST_ERRORS)
def test_list_errors(ctx, call, err):
    with pytest.raises(glcompat.GLError) as info:
        call()
    assert info.value.err == err


def test_bad_vertex_in_a_list_leaves_a_usable_context(differential):
    """A string vertex raises at the call on both sides (PyOpenGL's ctypes ArgumentError, glcompat's
    TypeError); a vertex that is an array of two numbers passes glcompat's cheap check and is
    reported at glEndList, where PyOpenGL would have raised at once.  Either way the list is ended,
    without the bad primitives, and later calls compile and draw."""
    import ctypes

    def scene(g, u):
        ortho(g)
        n = g.glGenLists(2)
        g.glNewList(n, g.GL_COMPILE)
        g.glColor3f(0.9, 0.2, 0.1)
        g.glBegin(g.GL_TRIANGLES)
        g.glVertex2f(2.2, 2.3); g.glVertex2f(40.1, 2.4); g.glVertex2f(20.3, 30.2)
        g.glEnd()
        g.glTranslatef(10, 20, 0)
        g.glBegin(g.GL_TRIANGLES)
        with pytest.raises((TypeError, ctypes.ArgumentError)):
            g.glVertex2f("x", 0)
        g.glVertex2f(30, 0); g.glVertex2f(0, 30)
        g.glEnd()
        if g is gl:
            g.glBegin(g.GL_TRIANGLES)
            g.glVertex2f(np.zeros(2), 0); g.glVertex2f(30, 0); g.glVertex2f(0, 30)
            g.glEnd()
            with pytest.raises(TypeError, match="need numbers"):
                g.glEndList()
        else:
            g.glEndList()
        g.glNewList(n + 1, g.GL_COMPILE)
        g.glRectf(50, 50, 60, 60)
        g.glEndList()
        g.glColor3f(0.1, 0.3, 0.8)
        g.glRectf(30, 40, 45, 62)
        g.glCallList(n)
        g.glCallList(n + 1)
    differential(scene)


def test_quadric_in_a_lit_display_list(differential):
    def scene(g, u):
        perspective(g, u)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        g.glEnable(g.GL_COLOR_MATERIAL)
        ball = g.glGenLists(1)
        g.glNewList(ball, g.GL_COMPILE)
        q = u.gluNewQuadric()
        u.gluSphere(q, 0.5, 16, 12)
        g.glEndList()
        for i, col in enumerate(COLORS[:3]):
            g.glColor3f(*col)
            g.glPushMatrix()
            g.glTranslatef(-1 + i, 0.3 * i - 0.3, 0)
            g.glCallList(ball)
            g.glPopMatrix()
    *_, stats = differential(scene)
    assert stats["vertices"] > 0


# --- vertex arrays --------------------------------------------------------------------------------------

def _arrays_for(prim):
    pts = np.array(PRIMITIVES[prim], np.float32)
    cols = np.array(COLORS[:len(pts)], np.float32)
    return pts, cols


@pytest.mark.parametrize("prim", sorted(PRIMITIVES))
def test_draw_arrays_matches_mesa(differential, prim):
    pts, cols = _arrays_for(prim)

    def scene(g, u):
        ortho(g)
        g.glPointSize(2)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_COLOR_ARRAY)
        g.glVertexPointer(2, g.GL_FLOAT, 0, pts)
        g.glColorPointer(3, g.GL_FLOAT, 0, cols)
        g.glDrawArrays(getattr(g, prim), 0, len(pts))
    differential(scene)


@pytest.mark.parametrize("index_type", ["GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT"])
def test_draw_elements_with_types_and_strides(differential, index_type):
    # interleaved: x, y (float) then an RGBA ubyte colour, 12 bytes a vertex
    dtype = np.dtype([("pos", np.float32, 2), ("col", np.uint8, 4)])
    verts = np.zeros(len(RING), dtype)
    verts["pos"] = RING
    verts["col"] = (np.array(COLORS) * 255).astype(np.uint8).tolist() and \
        np.hstack([(np.array(COLORS) * 255).astype(np.uint8), np.full((len(RING), 1), 255, np.uint8)])
    raw = verts.tobytes()
    elements = np.array([0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7, 1, 3, 5], dtype={"GL_UNSIGNED_BYTE": np.uint8,
                        "GL_UNSIGNED_SHORT": np.uint16, "GL_UNSIGNED_INT": np.uint32}[index_type])

    def scene(g, u):
        ortho(g)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_COLOR_ARRAY)
        g.glVertexPointer(2, g.GL_FLOAT, 12, raw)
        g.glColorPointer(4, g.GL_UNSIGNED_BYTE, 12, raw[8:])
        g.glDrawElements(g.GL_TRIANGLES, len(elements), getattr(g, index_type), elements)
    differential(scene)


def _lit_and_textured(g, u, cap, seed):
    """The perspective view, GL_LIGHT0 lighting with ``cap`` enabled too, a 4 x 4 texture on."""
    perspective(g, u)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glEnable(cap)
    make_texture(g, texels(4, 4, 3, seed=seed))
    g.glEnable(g.GL_TEXTURE_2D)


# GL_QUADS go through glcompat's vertex layout (Mesa's split of a quad depends on its clipping);
# GL_TRIANGLE_FAN goes from the arrays to GL as they are (glapi.arrays.direct).
@pytest.mark.parametrize("mode", ["GL_QUADS", "GL_TRIANGLE_FAN"])
def test_texture_normal_and_fog_arrays_with_lighting(differential, mode):
    pts = np.array([(-1, -1, 0), (1, -1, 0.2), (1, 1, 0), (-1, 1, -0.3)], np.float64)
    normals = np.array([(0, 0, 1), (0.3, 0, 1), (0, 0.3, 1), (-0.2, -0.2, 1)], np.float32)
    tcs = np.array([(0, 0), (1, 0), (1, 1), (0, 1)], np.int16)

    def scene(g, u):
        _lit_and_textured(g, u, g.GL_NORMALIZE, seed=80)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_NORMAL_ARRAY)
        g.glEnableClientState(g.GL_TEXTURE_COORD_ARRAY)
        g.glVertexPointer(3, g.GL_DOUBLE, 0, pts)
        g.glNormalPointer(g.GL_FLOAT, 0, normals)
        g.glTexCoordPointer(2, g.GL_SHORT, 0, tcs)
        g.glDrawArrays(getattr(g, mode), 0, 4)
    differential(scene)


@pytest.mark.parametrize("fmt", ["GL_V2F", "GL_C4UB_V3F", "GL_C3F_V3F", "GL_N3F_V3F", "GL_T2F_V3F", "GL_T2F_C3F_V3F",
                                 "GL_T2F_C4F_N3F_V3F", "GL_C4F_N3F_V3F", "GL_T4F_C4F_N3F_V4F"])
@pytest.mark.parametrize("mode", ["GL_QUADS", "GL_TRIANGLE_FAN"])
def test_interleaved_arrays(differential, fmt, mode):
    rng = np.random.default_rng(3)
    layout = {"GL_V2F": (0, 0, 0, 2), "GL_C4UB_V3F": (0, -1, 0, 3), "GL_C3F_V3F": (0, 3, 0, 3),
              "GL_N3F_V3F": (0, 0, 3, 3), "GL_T2F_V3F": (2, 0, 0, 3), "GL_T2F_C3F_V3F": (2, 3, 0, 3),
              "GL_T2F_C4F_N3F_V3F": (2, 4, 3, 3), "GL_C4F_N3F_V3F": (0, 4, 3, 3),
              "GL_T4F_C4F_N3F_V4F": (4, 4, 3, 4)}[fmt]
    t, col, n, v = layout
    rows = []
    for (x, y), cc in zip(RING[:4], COLORS):
        row = b""
        row += np.array([x / 64, y / 64, 0, 1][:t], np.float32).tobytes()
        if col == -1:
            row += (np.array(list(cc) + [1]) * 255).astype(np.uint8).tobytes()
        elif col:
            row += np.array((list(cc) + [0.8])[:col], np.float32).tobytes()
        row += np.array([0, 0.2, 1][:n], np.float32).tobytes()
        row += np.array([(x - 32) / 30, (y - 32) / 30, 0.1, 1][:v], np.float32).tobytes()
        rows.append(row)
    data = b"".join(rows)
    del rng

    def scene(g, u):
        g.glEnable(g.GL_LIGHTING) if n else None
        g.glEnable(g.GL_LIGHT0) if n else None
        if t:
            make_texture(g, texels(4, 4, 3, seed=81))
            g.glEnable(g.GL_TEXTURE_2D)
        g.glInterleavedArrays(getattr(g, fmt), 0, data)
        g.glDrawArrays(getattr(g, mode), 0, 4)
    differential(scene)


def _count_direct(monkeypatch):
    """How many draws went from the arrays to GL as they are (Renderer.draw_attributes)."""
    from glcompat.renderer import Renderer

    calls = []
    original = Renderer.draw_attributes
    monkeypatch.setattr(Renderer, "draw_attributes", lambda self, *a, **k: (calls.append(a[2]), original(self, *a, **k)))
    return calls


DIRECT_CASES = {
    # the current colour, normal and texture coordinates where an array is off, lit and fogged
    "current values": dict(color=False, normal=False, tex1=False, fog_coord=False, flat=False),
    # a second unit's coordinates alone (unit 0 textured from its current value), fog coordinates
    "unit 1 and fog coordinates": dict(color=True, normal=True, tex1=True, fog_coord=True, flat=False),
    "flat shaded strips": dict(color=True, normal=False, tex1=False, fog_coord=False, flat=True),
}


@pytest.mark.parametrize("case", sorted(DIRECT_CASES))
def test_arrays_drawn_from_buffers_of_their_own_match_mesa(differential, monkeypatch, case):
    opts = DIRECT_CASES[case]
    n = 12
    angle = np.linspace(0, 2 * np.pi, n // 2)
    pts = np.stack([np.repeat(np.cos(angle), 2) * np.tile([0.5, 1.0], n // 2),
                    np.repeat(np.sin(angle), 2) * np.tile([0.5, 1.0], n // 2), np.linspace(-0.5, 0.5, n)], 1)
    rng = np.random.default_rng(11)
    colors = rng.integers(0, 256, (n, 4)).astype(np.uint8)
    normals = (rng.normal(size=(n, 3)) * 0.3 + (0, 0, 1)).astype(np.float32)
    tcs = (rng.random((n, 2)) * 2).astype(np.float32)
    fogs = np.linspace(0.0, 6.0, n).astype(np.float32)
    direct = _count_direct(monkeypatch)

    def scene(g, u):
        perspective(g, u)
        g.glShadeModel(g.GL_FLAT if opts["flat"] else g.GL_SMOOTH)
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        g.glEnable(g.GL_COLOR_MATERIAL)
        g.glEnable(g.GL_FOG)
        g.glFogi(g.GL_FOG_MODE, g.GL_LINEAR)
        g.glFogf(g.GL_FOG_END, 8.0)
        if opts["fog_coord"]:
            g.glFogi(g.GL_FOG_COORD_SRC, g.GL_FOG_COORD)
        g.glColor4f(0.2, 0.9, 0.4, 1.0)
        g.glNormal3f(0.2, 0.3, 0.9)
        g.glMultiTexCoord2f(g.GL_TEXTURE0, 0.3, 0.6)
        g.glMultiTexCoord2f(g.GL_TEXTURE1, 0.7, 0.2)
        for unit, seed in ((g.GL_TEXTURE0, 82), (g.GL_TEXTURE1, 83)):
            g.glActiveTexture(unit)
            make_texture(g, texels(4, 4, 3, seed=seed))
            g.glEnable(g.GL_TEXTURE_2D)
        g.glActiveTexture(g.GL_TEXTURE0)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glVertexPointer(3, g.GL_DOUBLE, 0, pts)
        for on, array, point in ((opts["color"], g.GL_COLOR_ARRAY, lambda: g.glColorPointer(4, g.GL_UNSIGNED_BYTE, 0, colors)),
                                 (opts["normal"], g.GL_NORMAL_ARRAY, lambda: g.glNormalPointer(g.GL_FLOAT, 0, normals)),
                                 (opts["fog_coord"], g.GL_FOG_COORD_ARRAY, lambda: g.glFogCoordPointer(g.GL_FLOAT, 0, fogs))):
            if on:
                g.glEnableClientState(array)
                point()
        if opts["tex1"]:
            g.glClientActiveTexture(g.GL_TEXTURE1)
            g.glEnableClientState(g.GL_TEXTURE_COORD_ARRAY)
            g.glTexCoordPointer(2, g.GL_FLOAT, 0, tcs)
            g.glClientActiveTexture(g.GL_TEXTURE0)
        g.glDrawArrays(g.GL_TRIANGLE_STRIP, 0, n)
        g.glDrawElements(g.GL_TRIANGLES, 6, g.GL_UNSIGNED_SHORT, np.array([0, 3, 6, 6, 9, 1], np.uint16))
    differential(scene)
    assert direct == [0, 0]   # both draws, triangles (class 0), went from the arrays as they are


def test_array_element_and_multi_draw(differential):
    pts = np.array(RING, np.float32)
    cols = np.array(COLORS, np.float32)

    def scene(g, u):
        ortho(g)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_COLOR_ARRAY)
        g.glVertexPointer(2, g.GL_FLOAT, 0, pts)
        g.glColorPointer(3, g.GL_FLOAT, 0, cols)
        g.glBegin(g.GL_TRIANGLES)
        for i in (0, 2, 4, 1, 5, 7):
            g.glArrayElement(i)
        g.glEnd()
        g.glTranslatef(3, 4, 0)
        g.glMultiDrawArrays(g.GL_LINE_STRIP, [0, 4], [4, 4], 2)
    differential(scene)


def test_buffer_objects_with_offsets(differential):
    pts = np.array(RING, np.float32)
    cols = (np.array(COLORS) * 255).astype(np.uint8)
    elements = np.array([0, 1, 2, 3, 4, 5, 6, 7], np.uint16)

    def scene(g, u):
        ortho(g)
        vbo, ibo = g.glGenBuffers(2)
        g.glBindBuffer(g.GL_ARRAY_BUFFER, vbo)
        g.glBufferData(g.GL_ARRAY_BUFFER, pts.nbytes + cols.nbytes, None, g.GL_STATIC_DRAW)
        g.glBufferSubData(g.GL_ARRAY_BUFFER, 0, pts.nbytes, pts)
        g.glBufferSubData(g.GL_ARRAY_BUFFER, pts.nbytes, cols.nbytes, cols)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_COLOR_ARRAY)
        g.glVertexPointer(2, g.GL_FLOAT, 0, None)
        g.glColorPointer(3, g.GL_UNSIGNED_BYTE, 0, ctypes.c_void_p(pts.nbytes))   # offsets, as PyOpenGL takes them
        g.glBindBuffer(g.GL_ELEMENT_ARRAY_BUFFER, ibo)
        g.glBufferData(g.GL_ELEMENT_ARRAY_BUFFER, elements.nbytes, elements, g.GL_STATIC_DRAW)
        g.glDrawElements(g.GL_POLYGON, 8, g.GL_UNSIGNED_SHORT, None)
        g.glTranslatef(1.5, 2.5, 0)
        g.glDrawElements(g.GL_LINE_LOOP, 6, g.GL_UNSIGNED_SHORT, ctypes.c_void_p(2 * 2))  # into the buffer
        g.glBindBuffer(g.GL_ARRAY_BUFFER, 0)
        g.glBindBuffer(g.GL_ELEMENT_ARRAY_BUFFER, 0)
    differential(scene)


def test_arrays_compiled_into_a_list(differential):
    pts = np.array(RING, np.float32)

    def scene(g, u):
        cols = np.array(COLORS, np.float32)   # each side gets its own, the scene changes it
        ortho(g)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_COLOR_ARRAY)
        g.glVertexPointer(2, g.GL_FLOAT, 0, pts)
        g.glColorPointer(3, g.GL_FLOAT, 0, cols)
        lst = g.glGenLists(1)
        g.glNewList(lst, g.GL_COMPILE)
        g.glDrawArrays(g.GL_TRIANGLE_FAN, 0, 8)      # the data is taken now, at compile time
        g.glEndList()
        cols[:] = 0                                   # later changes to the array do not reach the list
        g.glCallList(lst)
        g.glDisableClientState(g.GL_COLOR_ARRAY)
    differential(scene)


def test_array_errors(ctx):
    for call, err in ((lambda: gl.glVertexPointer(5, c.GL_FLOAT, 0, [0] * 10), c.GL_INVALID_VALUE),
                      (lambda: gl.glVertexPointer(3, c.GL_UNSIGNED_BYTE, 0, [0] * 9), c.GL_INVALID_ENUM),
                      (lambda: gl.glColorPointer(3, c.GL_FLOAT, -4, [0] * 9), c.GL_INVALID_VALUE),
                      (lambda: gl.glDrawArrays(12, 0, 3), c.GL_INVALID_ENUM),
                      (lambda: gl.glDrawArrays(c.GL_TRIANGLES, 0, -1), c.GL_INVALID_VALUE),
                      (lambda: gl.glBufferData(c.GL_ARRAY_BUFFER, 4, None, c.GL_STATIC_DRAW), c.GL_INVALID_OPERATION),
                      (lambda: gl.glEnableClientState(c.GL_TEXTURE_2D), c.GL_INVALID_ENUM)):
        with pytest.raises(glcompat.GLError) as info:
            call()
        assert info.value.err == err
    gl.glEnableClientState(c.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, c.GL_FLOAT, 0, np.zeros(9, np.float32))
    with pytest.raises(glcompat.GLError, match="element 5 needs"):   # reading past the array is caught
        gl.glDrawArrays(c.GL_TRIANGLES, 0, 6)
    with pytest.raises(NotImplementedError, match="edge flags"):
        gl.glEnableClientState(c.GL_EDGE_FLAG_ARRAY)


def test_arrays_are_read_at_the_draw_not_at_the_pointer_call(differential):
    """GL reads client memory when it draws: a float32 array changed after glVertexPointer /
    glColorPointer draws its new contents (PyOpenGL passes such an array's own memory to Mesa); a
    list converted at the call (float64 -> the declared float) is a copy and keeps its old ones."""
    def scene(g, u):
        g.glLoadIdentity()      # normalized device coordinates
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_COLOR_ARRAY)
        quad = np.array([(-0.9, -0.9), (0.0, -0.9), (0.0, 0.0), (-0.9, 0.0)], np.float32)
        colors = np.array([(1, 0, 0)] * 4, np.float32)
        g.glVertexPointer(2, g.GL_FLOAT, 0, quad)
        g.glColorPointer(3, g.GL_FLOAT, 0, colors)
        quad += 0.9            # moved to the upper right quadrant ...
        colors[:] = (0, 0, 1)  # ... and blue, before the draw
        g.glDrawArrays(g.GL_QUADS, 0, 4)
        copied = [(-0.9, 0.1), (-0.1, 0.1), (-0.1, 0.9), (-0.9, 0.9)]
        g.glVertexPointer(2, g.GL_FLOAT, 0, np.array(copied, np.float64))   # converted: a copy
        g.glColorPointer(3, g.GL_FLOAT, 0, colors)
        g.glDrawArrays(g.GL_QUADS, 0, 4)
    got, expected, *_ = differential(scene)
    # rows top first: the moved quad at the upper right, the copied one at the upper left, none where
    # the first quad was given (lower left)
    assert tuple(expected[16, 48]) == (0, 0, 255, 255) and tuple(expected[16, 16]) == (0, 0, 255, 255)
    assert not expected[48, 16].any() and tuple(got[16, 48]) == (0, 0, 255, 255)


@pytest.mark.parametrize("kind", ["bytearray", "memoryview"])
def test_buffers_of_the_user_are_read_at_the_draw_too(differential, kind):
    """A bytearray, or a memoryview of an array, given to glVertexPointer and changed before the
    draw: the draw shows the change, as Mesa reads the memory then (bytes cannot change)."""
    def scene(g, u):
        g.glLoadIdentity()
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        quad = np.array([(-0.9, -0.9), (0.0, -0.9), (0.0, 0.0), (-0.9, 0.0)], np.float32)
        if kind == "bytearray":
            memory = bytearray(quad.tobytes())
            g.glVertexPointer(2, g.GL_FLOAT, 0, memory)
            memory[:] = (quad + 0.9).tobytes()
        else:
            g.glVertexPointer(2, g.GL_FLOAT, 0, memoryview(quad))
            quad += 0.9
        g.glColor3f(0.2, 0.8, 0.4)
        g.glDrawArrays(g.GL_QUADS, 0, 4)
    got, expected, *_ = differential(scene)
    assert expected[16, 48].any() and not expected[48, 16].any()   # rows top first: the moved quad


def test_glu_look_at_and_perspective_in_a_list_are_recorded_not_applied(mesa):
    """libGLU's gluLookAt and gluPerspective are glMultMatrix calls: GL_COMPILE records them (the
    matrices stay as they are) and each glCallList applies them again."""
    def scene(g, u):
        n = g.glGenLists(1)
        g.glNewList(n, g.GL_COMPILE)
        g.glMatrixMode(g.GL_PROJECTION)
        u.gluPerspective(50.0, 1.0, 0.5, 20.0)
        g.glMatrixMode(g.GL_MODELVIEW)
        u.gluLookAt(0.5, 0.5, 4.0, 0, 0, 0, 0, 1, 0)
        g.glEndList()
        matrices = [np.round(np.array(g.glGetFloatv(p), np.float64).ravel(), 5).tolist()
                    for p in (g.GL_MODELVIEW_MATRIX, g.GL_PROJECTION_MATRIX)]
        g.glCallList(n)
        g.glBegin(g.GL_TRIANGLES)
        g.glColor3f(1, 1, 0); g.glVertex3f(-1, -1, 0); g.glVertex3f(1, -1, 0); g.glVertex3f(0, 1, 0)
        g.glEnd()
        return matrices
    expected, mesa_matrices = mesa.render(scene, 64, 64)
    with glcompat.create_context(64, 64) as context:
        matrices = scene(glcompat.gl, glcompat.glu)
        got = context.read_pixels()
    identity = np.eye(4).ravel().tolist()
    assert mesa_matrices == [identity, identity] and matrices == mesa_matrices
    assert expected.any() and np.array_equal(got, expected)


def test_a_list_copies_ctypes_arrays_at_compile_time(differential):
    """A (GLfloat * 4) fog colour changed after glEndList: the list keeps the compile-time colour."""
    import ctypes

    def scene(g, u):
        color = (ctypes.c_float * 4)(0.0, 1.0, 0.0, 1.0)
        n = g.glGenLists(1)
        g.glNewList(n, g.GL_COMPILE)
        g.glFogfv(g.GL_FOG_COLOR, color)
        g.glEndList()
        color[0], color[1] = 1.0, 0.0
        g.glEnable(g.GL_FOG)
        g.glFogi(g.GL_FOG_MODE, g.GL_LINEAR)
        g.glFogf(g.GL_FOG_START, -10.0)
        g.glFogf(g.GL_FOG_END, -5.0)      # every fragment is all fog
        g.glCallList(n)
        g.glRectf(-0.5, -0.5, 0.5, 0.5)
    got, expected, *_ = differential(scene)
    assert tuple(expected[32, 32]) == (0, 255, 0, 255)


@pytest.mark.parametrize("mode", ["GL_QUADS", "GL_QUAD_STRIP"])
@pytest.mark.parametrize("flat", [False, True])
def test_non_planar_quads_in_a_list_split_as_mesa_stores_them(differential, mode, flat):
    """Mesa stores a list's GL_QUADS as the triangles (0,1,3)(1,2,3), whatever the clipping: it shows
    with smooth colours on non-planar quads inside the view (immediate mode splits (0,1,2)(0,2,3))."""
    pts = [(-0.9, -0.8, 0.3), (-0.7, 0.9, -0.2), (0.1, -0.95, 0.5), (0.2, 0.8, -0.4), (0.9, -0.7, 0.1),
           (0.8, 0.95, 0.6)]

    def scene(g, u):
        if flat:
            g.glShadeModel(g.GL_FLAT)
        n = g.glGenLists(1)
        g.glNewList(n, g.GL_COMPILE)
        g.glBegin(getattr(g, mode))
        order = [0, 2, 3, 1, 2, 4, 5, 3] if mode == "GL_QUADS" else range(6)
        for i in order:
            g.glColor3f((i * 0.37) % 1, (i * 0.61) % 1, (i * 0.13) % 1)
            g.glVertex3f(*pts[i])
        g.glEnd()
        g.glEndList()
        g.glCallList(n)
    differential(scene, 48, 48)


def test_is_enabled_takes_the_vertex_arrays(mesa):
    def scene(g, u):
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_TEXTURE_COORD_ARRAY)
        g.glClientActiveTexture(g.GL_TEXTURE1)
        first = [g.glIsEnabled(a) for a in (g.GL_VERTEX_ARRAY, g.GL_COLOR_ARRAY, g.GL_TEXTURE_COORD_ARRAY,
                                            g.GL_NORMAL_ARRAY, g.GL_EDGE_FLAG_ARRAY, g.GL_INDEX_ARRAY)]
        g.glClientActiveTexture(g.GL_TEXTURE0)
        return [int(v) for v in first] + [int(g.glIsEnabled(g.GL_TEXTURE_COORD_ARRAY))]
    _, theirs = mesa.render(scene, 4, 4)
    with glcompat.create_context(4, 4):
        assert scene(glcompat.gl, glcompat.glu) == theirs == [1, 0, 0, 0, 0, 0, 1]


def test_push_client_attrib_restores_arrays_and_pixel_store(differential):
    """Arrays set up, pushed, changed, popped: the draw uses the restored pointers and enables, and
    the unpack alignment comes back, as on Mesa."""
    def scene(g, u):
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_COLOR_ARRAY)
        g.glVertexPointer(2, g.GL_FLOAT, 0, np.array([[-0.9, -0.9], [0.8, -0.6], [0.0, 0.9]], np.float32))
        g.glColorPointer(3, g.GL_FLOAT, 0, np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1]], np.float32))
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 2)
        g.glPushClientAttrib(g.GL_CLIENT_ALL_ATTRIB_BITS)
        g.glDisableClientState(g.GL_COLOR_ARRAY)
        g.glVertexPointer(2, g.GL_FLOAT, 0, np.array([[0.0, 0.0], [0.1, 0.0], [0.0, 0.1]], np.float32))
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 8)
        assert g.glGetIntegerv(g.GL_CLIENT_ATTRIB_STACK_DEPTH) == 1
        g.glPopClientAttrib()
        assert g.glGetIntegerv(g.GL_UNPACK_ALIGNMENT) == 2 and g.glIsEnabled(g.GL_COLOR_ARRAY)
        g.glDrawArrays(g.GL_TRIANGLES, 0, 3)
    differential(scene)


def _generic_values(ctx):
    import ctypes

    out = []
    for location in range(16):
        value = (ctypes.c_float * 4)()
        ctx.raw.glGetVertexAttribfv(location, c.GL_CURRENT_VERTEX_ATTRIB, value)
        out.append(tuple(value))
    return out


def test_arrays_leave_the_current_generic_attributes_as_gl_starts_them():
    """The current values an array draw gives GL for the arrays that are off (glVertexAttrib)
    are GL's defaults again afterwards: other draws leave inputs unbound and read them, and a
    closed context's native context is handed to the next (context.NATIVE_POOL)."""
    defaults = [(0.0, 0.0, 0.0, 1.0)] * 16
    for _ in range(2):
        with glcompat.create_context(16, 16) as ctx:
            assert _generic_values(ctx) == defaults
            gl.glColor4f(0.9, 0.5, 0.25, 0.5)
            gl.glNormal3f(0.0, 0.6, 0.8)
            for cap in (c.GL_LIGHTING, c.GL_LIGHT0, c.GL_COLOR_MATERIAL):   # both read by the shader
                gl.glEnable(cap)
            gl.glEnableClientState(c.GL_VERTEX_ARRAY)
            gl.glVertexPointer(2, c.GL_FLOAT, 0, np.array([(-1, -1), (1, -1), (0, 1)], np.float32))
            gl.glDrawArrays(c.GL_TRIANGLES, 0, 3)
            gl.glFinish()
            assert ctx.read_pixels()[8, 8, :3].any()
            assert _generic_values(ctx) == defaults


def _strips_list(g, u):
    """Two triangle strips in a list: colours per vertex, one normal for all (set before glBegin),
    texture coordinates left to the call; called twice with other current coordinates."""
    _lit_and_textured(g, u, g.GL_COLOR_MATERIAL, seed=85)
    name = g.glGenLists(1)
    g.glNewList(name, g.GL_COMPILE)
    g.glNormal3f(0.2, 0.3, 0.9)
    for row in range(2):
        g.glBegin(g.GL_TRIANGLE_STRIP)
        for k in range(8):
            g.glColor3f(0.2 + 0.1 * k, 0.9 - 0.1 * k, 0.3 + 0.3 * row)
            g.glVertex3f(-1.0 + 0.3 * k, -0.6 + 0.5 * (k % 2) + 0.7 * row, 0.1 * k - 0.4)
        g.glEnd()
    g.glEndList()
    plain = g.glGenLists(1)   # a fan that leaves colour, normal and texture coordinates to the call
    g.glNewList(plain, g.GL_COMPILE)
    g.glBegin(g.GL_TRIANGLE_FAN)
    for k in range(6):
        g.glVertex3f(0.6 * np.cos(k), 0.6 * np.sin(k) - 0.2, -0.2)
    g.glEnd()
    g.glEndList()
    for dx, s in ((0.0, 0.2), (0.4, 0.7)):
        g.glPushMatrix()
        g.glTranslatef(dx, -dx * 0.5, 0.0)
        g.glTexCoord2f(s, 1.0 - s)
        g.glCallList(name)
        g.glColor3f(s, 1.0 - s, 0.5)
        g.glNormal3f(s - 0.5, 0.2, 0.8)
        g.glCallList(plain)
        g.glPopMatrix()


def _mixed_lists(g, u):
    """A list of a strip and lines (two classes), and one that sets the colour of some vertices
    only: both keep glcompat's vertex layout."""
    perspective(g, u)
    lists = g.glGenLists(2)
    g.glNewList(lists, g.GL_COMPILE)
    g.glBegin(g.GL_TRIANGLE_STRIP)
    for k in range(6):
        g.glColor3f(0.2 + 0.1 * k, 0.9 - 0.1 * k, 0.5)
        g.glVertex3f(-1.0 + 0.3 * k, -0.6 + 0.5 * (k % 2), 0.1 * k - 0.4)
    g.glEnd()
    g.glBegin(g.GL_LINES)
    g.glVertex2f(-1.0, 0.8); g.glVertex2f(1.0, 0.5)
    g.glEnd()
    g.glEndList()
    g.glNewList(lists + 1, g.GL_COMPILE)
    g.glBegin(g.GL_TRIANGLES)
    g.glVertex2f(-0.9, -0.9); g.glVertex2f(-0.3, -0.9)
    g.glColor3f(1.0, 0.0, 0.5)
    g.glVertex2f(-0.6, -0.4)
    g.glEnd()
    g.glEndList()
    for shade in (0.2, 0.8):
        g.glColor3f(0.3, 0.3, shade)
        g.glCallList(lists)
        g.glCallList(lists + 1)
        g.glTranslatef(0.3, 0.2, 0.0)


def test_lists_drawn_from_buffers_of_their_own_match_mesa(differential, monkeypatch):
    direct = _count_direct(monkeypatch)
    differential(_strips_list)
    assert direct == [0] * 4   # every call drew from the list's own buffers
    direct.clear()
    differential(_mixed_lists)
    assert direct == []


def test_a_list_keeps_its_own_copy_of_the_element_indices(differential):
    """GL copies a glDrawElements' indices into the list: the caller's array may change after."""
    pts = np.array([(-0.8, -0.8), (0.8, -0.8), (0.0, 0.8), (-0.2, -0.2), (0.2, -0.2), (0.0, 0.2)], np.float32)

    def scene(g, u):
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glVertexPointer(2, g.GL_FLOAT, 0, pts)
        elements = np.array([0, 1, 2], np.uint32)
        name = g.glGenLists(1)
        g.glNewList(name, g.GL_COMPILE)
        g.glDrawElements(g.GL_TRIANGLES, 3, g.GL_UNSIGNED_INT, elements)
        g.glEndList()
        elements[:] = [3, 4, 5]
        g.glDisableClientState(g.GL_VERTEX_ARRAY)
        g.glCallList(name)
    differential(scene)


def test_lists_of_primitives_too_short_to_draw(differential):
    """Array draws with fewer vertices than one primitive: nothing is drawn, no error (as Mesa)."""
    pts = np.array([(-0.8, -0.8), (0.8, -0.8), (0.0, 0.8)], np.float32)

    def scene(g, u):
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glVertexPointer(2, g.GL_FLOAT, 0, pts)
        name = g.glGenLists(1)
        g.glNewList(name, g.GL_COMPILE)
        g.glDrawArrays(g.GL_TRIANGLES, 0, 2)
        g.glDrawArrays(g.GL_QUADS, 0, 3)
        g.glDrawElements(g.GL_LINES, 1, g.GL_UNSIGNED_BYTE, bytes([1]))
        g.glDrawArrays(g.GL_TRIANGLE_STRIP, 0, 2)
        g.glEndList()
        g.glCallList(name)
        g.glDrawArrays(g.GL_TRIANGLES, 0, 3)   # something drawn, so that the image is not blank
        assert g.glGetError() == g.GL_NO_ERROR
    differential(scene)


def test_a_list_called_with_more_texture_units_than_it_was_compiled_with(differential, monkeypatch):
    """Units the list knew nothing of take the call's current coordinates."""
    direct = _count_direct(monkeypatch)

    def scene(g, u):
        perspective(g, u)
        for unit, seed in ((g.GL_TEXTURE0, 86), (g.GL_TEXTURE1, 87)):
            g.glActiveTexture(unit)
            make_texture(g, texels(4, 4, 3, seed=seed))
        g.glActiveTexture(g.GL_TEXTURE0)
        g.glEnable(g.GL_TEXTURE_2D)
        name = g.glGenLists(1)
        g.glNewList(name, g.GL_COMPILE)
        g.glBegin(g.GL_TRIANGLE_FAN)
        for k in range(6):
            g.glTexCoord2f(0.5 + 0.5 * np.cos(k), 0.5 + 0.5 * np.sin(k))
            g.glVertex3f(0.9 * np.cos(k), 0.9 * np.sin(k), 0.0)
        g.glEnd()
        g.glEndList()
        g.glActiveTexture(g.GL_TEXTURE1)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_ADD)
        g.glActiveTexture(g.GL_TEXTURE0)
        for s in (0.1, 0.6):
            g.glMultiTexCoord2f(g.GL_TEXTURE1, s, 1.0 - s)
            g.glCallList(name)
            g.glTranslatef(0.3, 0.0, 0.1)
    differential(scene)
    assert direct == [0, 0]


def test_growing_draws_release_the_vertex_arrays_of_the_buffers_they_outgrow(ctx):
    """Each time a draw outgrows glcompat's shared buffers they are made anew; the vertex arrays on
    the old ones are released with them (GL's count follows glcompat's, none left behind)."""
    from glcompat import debug

    def counts():
        live = debug.live_objects(ctx, names=1 << 12)
        return live["vertex_arrays"], live["gl_vertexArrays"]
    gl.glEnableClientState(c.GL_VERTEX_ARRAY)
    ours0, driver0 = counts()
    for k in range(6, 17):   # 64 ... 65,536 triangles: the buffers grow many times
        n = 3 << k
        pts = np.random.default_rng(k).random((n, 2)).astype(np.float32) * 2 - 1
        gl.glVertexPointer(2, c.GL_FLOAT, 0, pts)
        gl.glDrawArrays(c.GL_TRIANGLES, 0, n)
        gl.glBegin(c.GL_TRIANGLES)
        for x, y in pts[: 3 << (k - 4)]:
            gl.glVertex2f(float(x), float(y))
        gl.glEnd()
        gl.glFinish()
    ours, driver = counts()
    assert ours <= ours0 + 4
    assert driver - driver0 == ours - ours0


# --- draws straight from buffer objects (glapi.arrays._draw_bound) ------------------------------------

def _interleaved(n=6, seed=3):
    """``n`` triangles' vertices as rows of position (3 floats), colour (4 floats), texture
    coordinate (2 floats): 36-byte rows, in [-0.9, 0.9]."""
    rng = np.random.default_rng(seed)
    rows = np.zeros((3 * n, 9), np.float32)
    rows[:, :2] = rng.uniform(-0.9, 0.9, (3 * n, 2))
    rows[:, 2] = rng.uniform(-0.5, 0.5, 3 * n)
    rows[:, 3:7] = rng.uniform(0.1, 1.0, (3 * n, 4))
    rows[:, 7:9] = rng.uniform(0, 2, (3 * n, 2))
    return rows


def _bound_scene(case):
    rows = _interleaved()
    stride = rows.itemsize * rows.shape[1]

    def scene(g, u):
        g.glLoadIdentity()
        g.glEnable(g.GL_DEPTH_TEST)
        vbo, ebo = g.glGenBuffers(2)
        g.glBindBuffer(g.GL_ARRAY_BUFFER, vbo)
        lead = 64   # the rows start after some bytes of something else
        g.glBufferData(g.GL_ARRAY_BUFFER, lead + rows.nbytes, None, g.GL_STATIC_DRAW)
        g.glBufferSubData(g.GL_ARRAY_BUFFER, lead, rows.nbytes, rows)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_COLOR_ARRAY)
        g.glVertexPointer(3, g.GL_FLOAT, stride, ctypes.c_void_p(lead))
        g.glColorPointer(4, g.GL_FLOAT, stride, ctypes.c_void_p(lead + 12))
        if case == "textured":
            make_texture(g, texels(8, 8, 4))
            g.glEnable(g.GL_TEXTURE_2D)
            g.glEnableClientState(g.GL_TEXTURE_COORD_ARRAY)
            g.glTexCoordPointer(2, g.GL_FLOAT, stride, ctypes.c_void_p(lead + 28))
        if case in ("elements", "textured", "updated"):
            kind, dtype = {"elements": (g.GL_UNSIGNED_SHORT, np.uint16), "textured": (g.GL_UNSIGNED_BYTE, np.uint8),
                           "updated": (g.GL_UNSIGNED_INT, np.uint32)}[case]
            elements = np.array([5, 4, 3] + list(range(len(rows)))[::-1], dtype)
            g.glBindBuffer(g.GL_ELEMENT_ARRAY_BUFFER, ebo)
            g.glBufferData(g.GL_ELEMENT_ARRAY_BUFFER, elements.nbytes, elements, g.GL_STATIC_DRAW)
            g.glDrawElements(g.GL_TRIANGLES, 9, kind, ctypes.c_void_p(3 * elements.itemsize))   # into the buffer
            if case == "updated":   # new positions for the rows the next draw reads: its copy is written again
                moved = rows.copy()
                moved[:, :2] = -moved[:, :2]
                g.glBufferSubData(g.GL_ARRAY_BUFFER, lead, moved.nbytes, moved)
                g.glDrawElements(g.GL_TRIANGLES, 6, kind, ctypes.c_void_p(0))
                # two small patches far apart (the copy takes the span that covers both): a
                # colour of row 4, the position of row 16
                g.glBufferSubData(g.GL_ARRAY_BUFFER, lead + 4 * stride + 12, 16, np.array([1, 0, 1, 1], np.float32))
                g.glBufferSubData(g.GL_ARRAY_BUFFER, lead + 16 * stride, 8, np.array([0.9, -0.9], np.float32))
                g.glDrawElements(g.GL_TRIANGLES, 6, kind, ctypes.c_void_p(0))
            g.glBindBuffer(g.GL_ELEMENT_ARRAY_BUFFER, 0)
        elif case == "lines and points":
            g.glLineWidth(2.0)
            g.glPointSize(3.0)
            g.glDrawArrays(g.GL_LINES, 1, 8)
            g.glDrawArrays(g.GL_POINTS, 9, 9)
        else:   # "arrays"
            g.glDrawArrays(g.GL_TRIANGLES, 3, 12)
        g.glBindBuffer(g.GL_ARRAY_BUFFER, 0)
    return scene


@pytest.mark.parametrize("case", ["arrays", "elements", "textured", "updated", "lines and points"])
def test_draws_from_buffer_objects_bind_the_buffers_as_they_are(differential, monkeypatch, case):
    """Triangles, lines and points whose arrays all come from buffer objects as floats -- rows of
    position, colour and texture coordinate with their stride, after 64 bytes of something else,
    indices from the element buffer at an offset, of every index type -- are drawn from the
    renderer's GPU copies of the buffers (Renderer.draw_bound: nothing read or uploaded at the draw);
    glBufferSubData between draws -- all the rows, or two small patches -- reaches the next.  Equal
    to Mesa."""
    from glcompat.renderer import Renderer

    calls = []
    original = Renderer.draw_bound
    monkeypatch.setattr(Renderer, "draw_bound", lambda self, *a: (calls.append(a[2]), original(self, *a))[1])
    differential(_bound_scene(case))
    assert len(calls) == {"updated": 3, "lines and points": 2}.get(case, 1)


def test_buffer_object_draws_check_their_vertices_fit(ctx):
    """Elements past the arrays' end are GL_INVALID_OPERATION, as for client arrays (Mesa draws
    what it reads there); an emptied buffer draws nothing but the same error; a deleted buffer's GPU
    copy is released with its vertex arrays, the arrays' bindings to it go to 0 (GL 2.1, 2.9: a
    draw then names what is missing), and a buffer of that name made again is read anew."""
    rows = _interleaved(2)
    renderer = ctx.renderer
    vbo, ebo = gl.glGenBuffers(2)
    gl.glBindBuffer(c.GL_ARRAY_BUFFER, vbo)
    gl.glBufferData(c.GL_ARRAY_BUFFER, rows.nbytes, rows, c.GL_STATIC_DRAW)
    gl.glEnableClientState(c.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, c.GL_FLOAT, 36, None)
    gl.glBindBuffer(c.GL_ELEMENT_ARRAY_BUFFER, ebo)
    gl.glBufferData(c.GL_ELEMENT_ARRAY_BUFFER, 12, np.array([0, 1, 6], np.uint32), c.GL_STATIC_DRAW)
    with pytest.raises(glcompat.GLError, match="element 6 needs") as info:
        gl.glDrawElements(c.GL_TRIANGLES, 3, c.GL_UNSIGNED_INT, None)
    assert info.value.err == c.GL_INVALID_OPERATION
    with pytest.raises(glcompat.GLError, match="element 6 needs"):
        gl.glDrawArrays(c.GL_TRIANGLES, 4, 3)
    gl.glBufferData(c.GL_ELEMENT_ARRAY_BUFFER, 12, np.array([0, 1, 2], np.uint32), c.GL_STATIC_DRAW)
    gl.glColor3f(1, 0, 0)
    gl.glDrawElements(c.GL_TRIANGLES, 3, c.GL_UNSIGNED_INT, None)
    red = ctx.read_pixels()
    copy = renderer._gpu_buffers[vbo][1]
    arrays = [k for k in renderer._vaos if id(copy) in k[1:]]
    assert arrays
    gl.glClear(c.GL_COLOR_BUFFER_BIT)
    gl.glDeleteBuffers(1, [vbo])
    assert vbo not in renderer._gpu_buffers and not any(id(copy) in k[1:] for k in renderer._vaos)
    with pytest.raises(glcompat.GLError, match="no data") as info:
        gl.glDrawElements(c.GL_TRIANGLES, 3, c.GL_UNSIGNED_INT, None)   # the vertex array's binding is 0
    assert info.value.err == c.GL_INVALID_OPERATION
    gl.glBindBuffer(c.GL_ARRAY_BUFFER, vbo)   # a buffer of that name made again, of other data
    flipped = rows.copy()
    flipped[:, :2] = -flipped[:, :2]
    gl.glBufferData(c.GL_ARRAY_BUFFER, flipped.nbytes, flipped, c.GL_STATIC_DRAW)
    with pytest.raises(glcompat.GLError, match="no data"):   # the array is not bound to the new buffer
        gl.glDrawElements(c.GL_TRIANGLES, 3, c.GL_UNSIGNED_INT, None)
    gl.glVertexPointer(3, c.GL_FLOAT, 36, None)
    gl.glDrawElements(c.GL_TRIANGLES, 3, c.GL_UNSIGNED_INT, None)
    again = ctx.read_pixels()
    assert red[..., 0].any() and again[..., 0].any()
    assert np.array_equal(again[..., 0] > 0, (red[..., 0] > 0)[::-1, ::-1])   # the triangle turned about the centre
    gl.glClear(c.GL_COLOR_BUFFER_BIT)
    gl.glBufferData(c.GL_ARRAY_BUFFER, 0, None, c.GL_STATIC_DRAW)   # emptied
    with pytest.raises(glcompat.GLError, match="hold 0 bytes"):
        gl.glDrawElements(c.GL_TRIANGLES, 3, c.GL_UNSIGNED_INT, None)
    assert not ctx.read_pixels()[..., 0].any()


def test_pop_client_attrib_puts_the_element_buffer_back(mesa, differential):
    """GL_ELEMENT_ARRAY_BUFFER_BINDING is vertex-array state: glPopClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)
    restores it (as Mesa does), and a glDrawElements with an offset then reads the element buffer."""
    rows = np.array([[-0.8, -0.8, 0, 1, 0, 0, 1], [0.8, -0.8, 0, 0, 1, 0, 1], [0, 0.8, 0, 0, 0, 1, 1]], np.float32)

    def scene(g, u):
        g.glLoadIdentity()
        vbo, ebo = g.glGenBuffers(2)
        g.glBindBuffer(g.GL_ARRAY_BUFFER, vbo)
        g.glBufferData(g.GL_ARRAY_BUFFER, rows.nbytes, rows, g.GL_STATIC_DRAW)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_COLOR_ARRAY)
        g.glVertexPointer(3, g.GL_FLOAT, 28, ctypes.c_void_p(0))
        g.glColorPointer(4, g.GL_FLOAT, 28, ctypes.c_void_p(12))
        g.glBindBuffer(g.GL_ELEMENT_ARRAY_BUFFER, ebo)
        g.glBufferData(g.GL_ELEMENT_ARRAY_BUFFER, 12, np.array([0, 1, 2], np.uint32), g.GL_STATIC_DRAW)
        g.glPushClientAttrib(g.GL_CLIENT_VERTEX_ARRAY_BIT)
        g.glBindBuffer(g.GL_ELEMENT_ARRAY_BUFFER, 0)
        g.glPopClientAttrib()
        binding = int(np.ravel(g.glGetIntegerv(g.GL_ELEMENT_ARRAY_BUFFER_BINDING))[0])
        g.glDrawElements(g.GL_TRIANGLES, 3, g.GL_UNSIGNED_INT, ctypes.c_void_p(0))
        g.glBindBuffer(g.GL_ARRAY_BUFFER, 0)
        g.glBindBuffer(g.GL_ELEMENT_ARRAY_BUFFER, 0)
        return binding
    got, expected, *_ = differential(scene)
    _, mesa_binding = mesa.render(scene, 64, 64)
    with glcompat.create_context(64, 64):
        binding = scene(gl, glcompat.glu)
    assert binding == mesa_binding != 0


def test_a_buffer_deleted_while_the_client_state_is_pushed(mesa):
    """glPushClientAttrib, glDeleteBuffers, glPopClientAttrib: the targets' bindings come back and
    name an empty buffer again (glIsBuffer 1, as Mesa makes it), a glBufferSubData into it is
    GL_INVALID_VALUE (not a crash); the arrays that pointed into it point nowhere."""
    def scene(g, u):
        out = []
        vbo, ebo = (int(x) for x in g.glGenBuffers(2))
        for target, name in ((g.GL_ARRAY_BUFFER, vbo), (g.GL_ELEMENT_ARRAY_BUFFER, ebo)):
            g.glBindBuffer(target, name)
            g.glBufferData(target, 12, np.array([0, 1, 2], np.uint32), g.GL_STATIC_DRAW)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glVertexPointer(3, g.GL_FLOAT, 0, ctypes.c_void_p(0))
        g.glPushClientAttrib(g.GL_CLIENT_VERTEX_ARRAY_BIT)
        g.glDeleteBuffers(2, [vbo, ebo])
        g.glPopClientAttrib()
        for target, binding, name in ((g.GL_ARRAY_BUFFER, g.GL_ARRAY_BUFFER_BINDING, vbo),
                                      (g.GL_ELEMENT_ARRAY_BUFFER, g.GL_ELEMENT_ARRAY_BUFFER_BINDING, ebo)):
            out.append(int(np.ravel(g.glGetIntegerv(binding))[0]) == name)
            out.append(int(g.glIsBuffer(name)))
            try:
                g.glBufferSubData(target, 0, 4, np.array([7], np.uint32))
                out.append("no error")
            except Exception as e:   # PyOpenGL and glcompat raise GLError
                out.append(getattr(e, "err", type(e).__name__))
        g.glDisableClientState(g.GL_VERTEX_ARRAY)
        return out
    _, expected = mesa.render(scene, 16, 16)
    with glcompat.create_context(16, 16):
        got = scene(gl, glcompat.glu)
    assert got == expected == [True, 1, c.GL_INVALID_VALUE] * 2
