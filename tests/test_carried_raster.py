"""Raster state changes between immediate-mode primitives are carried, not drawn at (see
Renderer.carry_raster): glBlendFunc, glDepthMask, glEnable(GL_BLEND) and the other calls that change
GL state applied with GL calls alone leave the pending triangles pending; the next flush draws them
from one vertex buffer, a draw call per run, each run under the raster state it was given under.
Each case is drawn on Mesa (which draws at every such change) and on glcompat; the images must agree
as any differential test's (BAR of the pixels within 1/255), the GL errors and queried values must be
the same, and the flush count says whether the change was carried."""
import numpy as np
import pytest

import glcompat
from conftest import BAR
from error_sequences import run_sequence
from oracle import agreement
from scenes import ortho


def _run(mesa, scene, size=64):
    """(glcompat's value, Mesa's value, glcompat's stats) after asserting the images agree."""
    expected, mesa_value = mesa.render(scene, size, size)
    with glcompat.create_context(size, size) as context:
        value = scene(glcompat.gl, glcompat.glu)
        got = context.read_pixels()
        stats = dict(context.stats)
    share, worst = agreement(got, expected, 1)
    assert (expected[..., :3] != expected[:1, :1, :3]).any(), "the Mesa image is one colour: the scene draws nothing"
    assert share >= BAR, f"only {share:.4%} of pixels within 1/255 of Mesa (max diff {worst})"
    return value, mesa_value, stats


def _view(g, depth=True):
    ortho(g, 4, 4)
    g.glClearColor(0.1, 0.2, 0.3, 1.0)
    g.glClearStencil(0)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT | g.GL_STENCIL_BUFFER_BIT)
    if depth:
        g.glEnable(g.GL_DEPTH_TEST)


def _quad(g, x, y, size=1.6, z=0.0, colors=None, tilt=0.0):
    """A quad from (x, y), tilted in depth (so depth tests decide per pixel), with one colour or
    one per vertex."""
    g.glBegin(g.GL_QUADS)
    for k, (dx, dy) in enumerate(((0, 0), (1, 0), (1, 1), (0, 1))):
        if colors is not None:
            g.glColor4f(*colors[k])
        g.glVertex3f(x + dx * size, y + dy * size, z + tilt * (dx - dy))
    g.glEnd()


def _grid(g, changes, per_vertex=False):
    """Sixteen overlapping quads, ``changes[i % len(changes)](g, i)`` before each."""
    for i in range(16):
        changes[i % len(changes)](g, i)
        a = 0.35 + 0.04 * i
        color = (0.9 - 0.05 * i, 0.3 + 0.04 * i, 0.2 + 0.03 * (i % 5), a)
        if per_vertex:
            colors = [tuple(min(1.0, v + 0.1 * k) for v in color[:3]) + (a,) for k in range(4)]
            _quad(g, 0.2 * (i % 4) + 0.5 * (i // 4) % 2, 0.45 * (i // 4), colors=colors, tilt=0.3 * ((i % 3) - 1),
                  z=0.1 * (i % 5) - 0.2)
        else:
            g.glColor4f(*color)
            _quad(g, 0.2 * (i % 4) + 0.5 * (i // 4) % 2, 0.45 * (i // 4), tilt=0.3 * ((i % 3) - 1), z=0.1 * (i % 5) - 0.2)


_FACTORS = ("GL_ZERO", "GL_ONE", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_COLOR", "GL_ONE_MINUS_DST_ALPHA")


def test_a_grid_of_blend_factors_is_one_flush(mesa):
    """The chapter's 9.8 grid: a glBlendFunc before each quad (25 pairs); one flush, a draw a quad."""
    def scene(g, u):
        _view(g, depth=False)
        g.glColor4f(0.2, 0.4, 0.8, 1.0)
        _quad(g, 0, 0, 4)
        g.glEnable(g.GL_BLEND)
        for i, src in enumerate(_FACTORS[:5]):
            for j, dst in enumerate(_FACTORS[:5]):
                g.glBlendFunc(getattr(g, src), getattr(g, dst))
                g.glColor4f(0.9, 0.6, 0.1, 0.5)
                _quad(g, 0.8 * i + 0.05, 0.8 * j + 0.05, 0.7)
        g.glDisable(g.GL_BLEND)
    _value, _mesa_value, stats = _run(mesa, scene)
    assert stats["flushes"] == 1 and stats["draw_calls"] == 26, stats


# Each a change of raster state alone, made between primitives; the preamble sets up what it acts on.
_CASES = {
    "blend func": (lambda g: g.glEnable(g.GL_BLEND),
                   lambda g, i: g.glBlendFunc(getattr(g, _FACTORS[i % 6]), getattr(g, _FACTORS[(i * 5 + 1) % 6]))),
    "blend equation": (lambda g: (g.glEnable(g.GL_BLEND), g.glBlendFunc(g.GL_ONE, g.GL_ONE)),
                       lambda g, i: g.glBlendEquation((g.GL_FUNC_ADD, g.GL_FUNC_SUBTRACT, g.GL_FUNC_REVERSE_SUBTRACT,
                                                       g.GL_MIN, g.GL_MAX)[i % 5])),
    "blend colour": (lambda g: (g.glEnable(g.GL_BLEND), g.glBlendFunc(g.GL_CONSTANT_COLOR, g.GL_ONE_MINUS_CONSTANT_ALPHA)),
                     lambda g, i: g.glBlendColor(0.1 * (i % 7), 0.5, 1.0 - 0.1 * (i % 5), 0.2 * (i % 4))),
    "blend on and off": (lambda g: g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA),
                         lambda g, i: (g.glEnable if i % 2 else g.glDisable)(g.GL_BLEND)),
    "depth func": (lambda g: None,
                   lambda g, i: g.glDepthFunc((g.GL_LESS, g.GL_GREATER, g.GL_ALWAYS, g.GL_LEQUAL, g.GL_NOTEQUAL)[i % 5])),
    "depth mask": (lambda g: None, lambda g, i: g.glDepthMask(i % 2 == 0)),
    "depth test on and off": (lambda g: None, lambda g, i: (g.glEnable if i % 2 else g.glDisable)(g.GL_DEPTH_TEST)),
    "colour mask": (lambda g: None, lambda g, i: g.glColorMask(i % 2 == 0, i % 3 != 0, True, True)),
    "stencil": (lambda g: g.glEnable(g.GL_STENCIL_TEST),
                lambda g, i: (g.glStencilFunc((g.GL_ALWAYS, g.GL_EQUAL, g.GL_NOTEQUAL)[i % 3], i % 3, 0xFF),
                              g.glStencilOp(g.GL_KEEP, g.GL_INCR, (g.GL_REPLACE, g.GL_INVERT)[i % 2]))),
    "stencil mask": (lambda g: (g.glEnable(g.GL_STENCIL_TEST), g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_INCR),
                                g.glStencilFunc(g.GL_GEQUAL, 2, 0xFF)),
                     lambda g, i: g.glStencilMask((0xFF, 0x00, 0x01)[i % 3])),
    "culling": (lambda g: g.glEnable(g.GL_CULL_FACE),
                lambda g, i: (g.glCullFace((g.GL_BACK, g.GL_FRONT)[i % 2]), g.glFrontFace((g.GL_CCW, g.GL_CW)[(i // 2) % 2]))),
    "polygon offset": (lambda g: g.glEnable(g.GL_POLYGON_OFFSET_FILL),
                       lambda g, i: g.glPolygonOffset(0.0, (-40000.0, 0.0, 40000.0)[i % 3])),
    "scissor": (lambda g: g.glEnable(g.GL_SCISSOR_TEST),
                lambda g, i: g.glScissor(4 * (i % 4), 3 * (i % 5), 40 + i, 50 - i)),
    "logic op": (lambda g: g.glEnable(g.GL_COLOR_LOGIC_OP),
                 lambda g, i: g.glLogicOp((g.GL_XOR, g.GL_COPY, g.GL_OR_REVERSE, g.GL_AND, g.GL_EQUIV)[i % 5])),
}


@pytest.mark.parametrize("per_vertex", [False, True], ids=["a colour a quad", "colours of their own"])
@pytest.mark.parametrize("case", sorted(_CASES))
def test_each_raster_change_between_quads_is_carried(mesa, case, per_vertex):
    """Every quad after a change (each change after the first is a real one: a colour given after
    pending vertices with no change between would make Mesa draw, see glapi.vertex._grow, and
    glcompat too)."""
    preamble, change = _CASES[case]

    def scene(g, u):
        _view(g)
        preamble(g)
        _grid(g, [change], per_vertex)
    _value, _mesa_value, stats = _run(mesa, scene)
    assert stats["flushes"] == 1, stats


def test_changes_with_no_vertex_between_keep_the_state_the_vertices_had(mesa):
    """Two and three changes in a row, and a change undone before any vertex: each primitive is drawn
    under the state it was given under."""
    def scene(g, u):
        _view(g)
        g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE)

        def change(g, i):
            if i % 3 == 0:
                g.glEnable(g.GL_BLEND)
                g.glDepthMask(False)
                g.glDepthFunc(g.GL_ALWAYS)
            elif i % 3 == 1:
                g.glDisable(g.GL_BLEND)
                g.glEnable(g.GL_BLEND)   # undone: the same state again
                g.glDepthMask(True)
            else:
                g.glDisable(g.GL_BLEND)
                g.glDepthFunc(g.GL_LESS)
        _grid(g, [change])
    _run(mesa, scene)


def test_carried_raster_modelview_texture_and_colour_changes_together(mesa):
    """Runs cut by all four kinds of carried change: each primitive under its own matrix, texture,
    colours and blend state."""
    def scene(g, u):
        _view(g)
        names = [int(n) for n in np.atleast_1d(g.glGenTextures(3))]
        for k, name in enumerate(names):
            g.glBindTexture(g.GL_TEXTURE_2D, name)
            g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
            g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_NEAREST)
            y, x = np.indices((4, 4))
            texels = np.stack([(x * 60 + 50 * k) % 256, ((x + y + k) % 2) * 200 + 30, (y * 60) % 256,
                               np.full_like(x, 255)], -1).astype(np.uint8)
            g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA, 4, 4, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, texels)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
        for i in range(12):
            g.glPushMatrix()
            g.glTranslatef(0.3 * (i % 4), 0.3 * (i // 4), 0.0)
            g.glRotatef(7.0 * i, 0, 0, 1)
            g.glBindTexture(g.GL_TEXTURE_2D, names[i % 3])
            (g.glEnable if i % 2 else g.glDisable)(g.GL_BLEND)
            g.glDepthFunc((g.GL_LESS, g.GL_ALWAYS)[(i // 2) % 2])
            g.glBegin(g.GL_QUADS)
            for k, (dx, dy) in enumerate(((0, 0), (1, 0), (1, 1), (0, 1))):
                if i % 3 == 2:
                    g.glColor4f(0.5 + 0.1 * k, 0.9 - 0.2 * k, 0.6, 0.6)
                g.glTexCoord2f(dx, dy)
                g.glVertex3f(0.3 + 1.8 * dx, 0.3 + 1.8 * dy, 0.2 * (dx - dy))
            g.glEnd()
            g.glPopMatrix()
            if i % 3 == 1:
                g.glColor4f(0.9, 0.8, 0.7, 0.5)
    _value, _mesa_value, stats = _run(mesa, scene)
    assert stats["flushes"] == 1, stats


@pytest.mark.parametrize("mode", ["GL_LINES", "GL_LINE_STRIP", "GL_POINTS"])
def test_lines_and_points_pending_are_drawn_at_a_raster_change(mesa, mode):
    """Only triangles are carried (their state is taken as a triangle draw gets it): with lines or
    points pending a raster change draws them first (six changes, each after a quad and a line or
    point primitive: six flushes and the last); lines and points after a carried change are drawn
    under the current state."""
    def scene(g, u):
        _view(g, depth=False)
        g.glEnable(g.GL_BLEND)
        g.glLineWidth(3.0)
        g.glPointSize(4.0)
        for i in range(7):
            g.glBlendFunc(getattr(g, _FACTORS[i % 6]), getattr(g, _FACTORS[(i + 2) % 6]))
            g.glColor4f(0.8, 0.3 + 0.1 * i, 0.4, 0.5)
            _quad(g, 0.5 * i, 0.3 * i, 1.5)
            g.glBegin(getattr(g, mode))
            g.glVertex2f(0.2 + 0.5 * i, 3.5)
            g.glVertex2f(3.5, 0.2 + 0.5 * i)
            g.glEnd()
    _value, _mesa_value, stats = _run(mesa, scene)
    assert stats["flushes"] == 7, stats


def test_lines_after_a_carried_change_take_the_current_state(mesa):
    """Triangles, a carried change, then lines: the triangles under the old state, the lines (one
    flush with them) under the new."""
    def scene(g, u):
        _view(g, depth=False)
        g.glEnable(g.GL_BLEND)
        g.glLineWidth(5.0)
        g.glBlendFunc(g.GL_ONE, g.GL_ZERO)
        g.glColor4f(0.8, 0.3, 0.4, 0.5)
        _quad(g, 0.3, 0.3, 2.5)
        g.glBlendFunc(g.GL_ZERO, g.GL_ONE)   # the lines leave the framebuffer as it is
        g.glColor4f(0.1, 0.9, 0.2, 1.0)
        g.glBegin(g.GL_LINES)
        g.glVertex2f(0.1, 2.0)
        g.glVertex2f(3.9, 2.0)
        g.glEnd()
        g.glBlendFunc(g.GL_ONE, g.GL_ZERO)
        g.glBegin(g.GL_LINES)
        g.glVertex2f(2.0, 0.1)
        g.glVertex2f(2.0, 3.9)
        g.glEnd()
    _value, _mesa_value, stats = _run(mesa, scene)
    assert stats["flushes"] == 2, stats


def test_quads_partly_outside_the_view_split_per_draw_as_mesa(mesa):
    """Mesa splits a draw's quads through its clipping pipeline where one vertex is outside: each
    carried run is its own draw, so a quad inside next to one outside keeps its own split."""
    def scene(g, u):
        _view(g, depth=False)
        g.glEnable(g.GL_BLEND)
        for i in range(6):
            g.glBlendFunc(g.GL_ONE, (g.GL_ZERO, g.GL_ONE)[i % 2])
            colors = [(1.0, 0.0, 0.0, 1.0), (0.0, 1.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0), (1.0, 1.0, 1.0, 1.0)]
            x = (0.2, 3.2)[i % 2] if i < 4 else 1.0
            g.glBegin(g.GL_QUADS)
            for k, (dx, dy) in enumerate(((0, 0), (1.0, 0.1), (0.9, 1.0), (0.0, 0.8))):   # not planar in colour
                g.glColor4f(*colors[k])
                g.glVertex2f(x + 1.3 * dx, 0.6 * i + 1.3 * dy)
            g.glEnd()
    _value, _mesa_value, stats = _run(mesa, scene)
    assert stats["flushes"] == 1, stats


def test_queries_errors_reads_and_clears_between_carried_changes(mesa):
    """glGet of the changed state, a bad enum (no change, GL_INVALID_ENUM), glReadPixels and a
    glClear under a changed colour mask between carried changes: as Mesa."""
    def scene(g, u):
        _view(g)
        out = []
        g.glEnable(g.GL_BLEND)
        g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE)
        g.glColor4f(0.9, 0.2, 0.1, 0.6)
        _quad(g, 0.2, 0.2)
        g.glBlendFunc(g.GL_ONE, g.GL_ZERO)
        out.append([int(np.ravel(g.glGetIntegerv(g.GL_BLEND_SRC))[0]), int(np.ravel(g.glGetIntegerv(g.GL_BLEND_DST))[0])])
        out.append(run_sequence(g, u, [("glBlendFunc", (0x1234, g.GL_ONE)), ("glDepthFunc", (g.GL_ONE,))]))
        g.glColor4f(0.1, 0.8, 0.3, 0.6)
        _quad(g, 1.0, 1.0)
        g.glDepthMask(False)
        pixels = np.frombuffer(bytes(g.glReadPixels(0, 0, 64, 64, g.GL_RGBA, g.GL_UNSIGNED_BYTE)), np.uint8)
        out.append(int(pixels.reshape(64, 64, 4)[..., :3].astype(np.int64).sum()))
        _quad(g, 2.0, 0.4)
        g.glColorMask(True, False, True, True)
        g.glClearColor(0.5, 0.5, 0.5, 1.0)
        _quad(g, 0.4, 2.2)
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        g.glColorMask(True, True, True, True)
        _quad(g, 2.2, 2.2, 1.0)
        return out
    value, mesa_value, _stats = _run(mesa, scene)
    assert value[:2] == mesa_value[:2]
    assert value[1] == [0x0500, 0x0500]
    assert abs(value[2] - mesa_value[2]) <= 64 * 64 * 3 * 0.002 * 255


def test_a_display_list_and_a_vertex_array_after_carried_changes(mesa):
    """A list called and an array drawn after carried changes draw the pending primitives first,
    each under its own state, then themselves under the current one."""
    def scene(g, u):
        _view(g)
        name = g.glGenLists(1)
        g.glNewList(name, g.GL_COMPILE)
        _quad(g, 1.0, 1.0, 2.0, z=0.5)
        g.glEndList()
        g.glEnable(g.GL_BLEND)
        g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE)
        g.glColor4f(0.9, 0.2, 0.1, 0.6)
        _quad(g, 0.2, 0.2)
        g.glBlendFunc(g.GL_DST_COLOR, g.GL_ZERO)
        g.glColor4f(0.3, 0.8, 0.9, 0.6)
        _quad(g, 0.6, 0.8)
        g.glDepthFunc(g.GL_GREATER)
        g.glColor4f(0.7, 0.7, 0.2, 0.8)
        g.glCallList(name)
        g.glDepthFunc(g.GL_ALWAYS)
        _quad(g, 2.1, 0.1, 1.2)
        g.glBlendFunc(g.GL_ONE, g.GL_ONE)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        points = np.array([[0.1, 3.0, 0.0], [3.9, 3.0, 0.0], [2.0, 3.9, 0.0]], np.float32)
        g.glVertexPointer(3, g.GL_FLOAT, 0, points)
        g.glDrawArrays(g.GL_TRIANGLES, 0, 3)
        g.glDisableClientState(g.GL_VERTEX_ARRAY)
    _run(mesa, scene)
