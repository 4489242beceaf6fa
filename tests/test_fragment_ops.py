"""Fog, blending, alpha test, stencil, clip planes, polygon offset and logic ops against Mesa, and
the fog factor against its float64 definition."""
import math

import numpy as np
import pytest

import glcompat
from glcompat import constants as c
from glcompat import gl
from scenes import ortho, perspective, quad, sphere


def _depth_row(g):
    """Quads at eye depths 1.5 .. 15 under a perspective projection."""
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glFrustum(-0.1, 0.1, -0.1, 0.1, 0.2, 40.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    for i in range(8):
        z = -1.5 - 1.9 * i
        x = -0.75 * (-z) * 0.5 + (i % 4) * 0.2 * (-z) * 0.5
        g.glColor4f(0.9, 0.3 + 0.08 * i, 0.2, 0.8)
        g.glBegin(g.GL_QUADS)
        h = 0.2 * -z * 0.5
        y = (-0.8 + 0.4 * (i // 4)) * -z * 0.5
        g.glVertex3f(x, y, z); g.glVertex3f(x + h, y, z); g.glVertex3f(x + h, y + h * 1.6, z); g.glVertex3f(x, y + h * 1.6, z)
        g.glEnd()


FOGS = {
    "chapter_exp": lambda g: (g.glFogf(g.GL_FOG_MODE, g.GL_EXP), g.glFogf(g.GL_FOG_DENSITY, 0.5),
                              g.glFogfv(g.GL_FOG_COLOR, (0.5, 0.5, 0.5, 1.0))),
    "exp2": lambda g: (g.glFogi(g.GL_FOG_MODE, g.GL_EXP2), g.glFogf(g.GL_FOG_DENSITY, 0.15),
                       g.glFogfv(g.GL_FOG_COLOR, (0.2, 0.3, 0.9, 1.0))),
    "linear": lambda g: (g.glFogi(g.GL_FOG_MODE, g.GL_LINEAR), g.glFogf(g.GL_FOG_START, 2.0),
                         g.glFogf(g.GL_FOG_END, 12.0), g.glFogfv(g.GL_FOG_COLOR, (0.9, 0.9, 1.0, 1.0))),
    "linear_start_equals_end": lambda g: (g.glFogi(g.GL_FOG_MODE, g.GL_LINEAR), g.glFogf(g.GL_FOG_START, 6.0),
                                          g.glFogf(g.GL_FOG_END, 6.0), g.glFogfv(g.GL_FOG_COLOR, (0, 1, 0, 1))),
    "linear_reversed": lambda g: (g.glFogi(g.GL_FOG_MODE, g.GL_LINEAR), g.glFogf(g.GL_FOG_START, 14.0),
                                  g.glFogf(g.GL_FOG_END, 3.0)),
    "integer_color": lambda g: (g.glFogiv(g.GL_FOG_COLOR, (2147483647, 0, 1073741823, 2147483647)),
                                g.glFogf(g.GL_FOG_DENSITY, 0.3)),
    "default_exp": lambda g: None,
}


@pytest.mark.parametrize("name", sorted(FOGS))
def test_fog_matches_mesa(differential, name):
    def scene(g, u):
        g.glClearColor(0.1, 0.1, 0.1, 1)
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        g.glEnable(g.GL_FOG)
        FOGS[name](g)
        _depth_row(g)
    differential(scene)


def test_fog_coordinate_source(differential):
    def scene(g, u):
        ortho(g)
        g.glEnable(g.GL_FOG)
        g.glFogi(g.GL_FOG_MODE, g.GL_LINEAR)
        g.glFogf(g.GL_FOG_START, 0.0)
        g.glFogf(g.GL_FOG_END, 10.0)
        g.glFogfv(g.GL_FOG_COLOR, (0.0, 0.0, 1.0, 1.0))
        g.glFogi(g.GL_FOG_COORD_SRC, g.GL_FOG_COORD)
        g.glColor3f(1, 0.5, 0)
        g.glBegin(g.GL_QUADS)
        g.glFogCoordf(0.0); g.glVertex2f(3.3, 4.2)
        g.glFogCoordf(10.0); g.glVertex2f(60.1, 4.4)
        g.glFogCoordf(5.0); g.glVertex2f(60.2, 60.3)
        g.glFogCoordd(-2.0); g.glVertex2f(3.2, 60.1)   # negative: Mesa fogs by its magnitude
        g.glEnd()
    differential(scene)


def test_fog_on_lit_blended_scene(differential):
    """Lighting + fog + blending in one scene."""
    def scene(g, u):
        perspective(g, u, eye=(0.5, 1.0, 5.0))
        g.glClearColor(0.3, 0.3, 0.35, 1)
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1, 1, 2, 0))
        g.glMaterialfv(g.GL_FRONT, g.GL_SPECULAR, (0.8, 0.8, 0.8, 1))
        g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 30)
        g.glEnable(g.GL_FOG)
        g.glFogi(g.GL_FOG_MODE, g.GL_LINEAR)
        g.glFogf(g.GL_FOG_START, 3.5)
        g.glFogf(g.GL_FOG_END, 7.0)
        g.glFogfv(g.GL_FOG_COLOR, (0.3, 0.3, 0.35, 1))
        for i in range(3):
            g.glPushMatrix()
            g.glTranslatef(-1.2 + 1.2 * i, 0, -1.5 * i)
            sphere(g, radius=0.6, slices=16, stacks=10)
            g.glPopMatrix()
        g.glDisable(g.GL_LIGHTING)
        g.glEnable(g.GL_BLEND)
        g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
        g.glDepthMask(g.GL_FALSE)
        g.glColor4f(0.2, 0.6, 1.0, 0.4)
        g.glBegin(g.GL_QUADS)
        g.glVertex3f(-2, -0.4, 0.8); g.glVertex3f(2, -0.4, 0.8); g.glVertex3f(2, 0.5, -2); g.glVertex3f(-2, 0.5, -2)
        g.glEnd()
    differential(scene, width=80, height=80)


def test_fog_reference_and_hard_cases(ctx):
    """The fog factor per fragment against its float64 definition (GL 1.5, 3.10), at single pixels;
    START == END gives no NaN, a distance of 1e6 gives the fog colour."""
    ctx.resize(8, 1)
    gl.glMatrixMode(c.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 8, 0, 1, 0.0, 2e6)
    gl.glEnable(c.GL_FOG)
    fog_color = np.array([0.25, 0.5, 1.0])
    gl.glFogfv(c.GL_FOG_COLOR, (*fog_color, 1.0))
    base = np.array([1.0, 0.2, 0.0])
    depths = [0.5, 1.0, 2.0, 3.5, 5.0, 9.0, 40.0, 1e6]
    cases = [(c.GL_EXP, dict(density=0.5)), (c.GL_EXP2, dict(density=0.3)),
             (c.GL_LINEAR, dict(start=1.0, end=6.0)), (c.GL_LINEAR, dict(start=4.0, end=4.0))]
    for mode, p in cases:
        gl.glFogi(c.GL_FOG_MODE, mode)
        for k, v in p.items():
            gl.glFogf(getattr(c, f"GL_FOG_{k.upper()}"), v)
        gl.glClear(c.GL_COLOR_BUFFER_BIT)
        gl.glColor3f(*base)
        gl.glBegin(c.GL_POINTS)
        for i, z in enumerate(depths):
            gl.glVertex3f(i + 0.5, 0.5, -z)
        gl.glEnd()
        img = ctx.read_pixels()[0, :, :3].astype(float) / 255
        for i, z in enumerate(depths):
            if mode == c.GL_EXP:
                f = math.exp(-p["density"] * z)
            elif mode == c.GL_EXP2:
                f = math.exp(-(p["density"] * z) ** 2)
            elif p["end"] != p["start"]:
                f = (p["end"] - z) / (p["end"] - p["start"])
            else:
                f = z - p["end"]  # Mesa's rule for START == END, clamped below
            f = min(max(f, 0.0), 1.0)
            expected = f * base + (1 - f) * fog_color
            assert np.all(np.isfinite(img[i]))
            assert np.abs(img[i] - expected).max() <= 1 / 255 + 1e-6, (mode, p, z, img[i] * 255, expected * 255)
        if mode != c.GL_LINEAR or p["start"] != p["end"]:
            assert np.abs(img[-1] - fog_color).max() <= 1 / 255  # 1e6 away: the fog colour


def test_fog_errors(ctx):
    with pytest.raises(glcompat.GLError) as info:
        gl.glFogf(c.GL_FOG_DENSITY, -0.5)
    assert info.value.err == c.GL_INVALID_VALUE
    with pytest.raises(glcompat.GLError) as info:
        gl.glFogi(c.GL_FOG_MODE, c.GL_LINE)
    assert info.value.err == c.GL_INVALID_ENUM
    with pytest.raises(glcompat.GLError) as info:
        gl.glFogf(c.GL_FOG_COLOR, 1.0)
    assert info.value.err == c.GL_INVALID_ENUM


FACTORS = ["GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR", "GL_ONE_MINUS_DST_COLOR",
           "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA", "GL_ONE_MINUS_DST_ALPHA", "GL_CONSTANT_COLOR",
           "GL_ONE_MINUS_CONSTANT_COLOR", "GL_CONSTANT_ALPHA", "GL_ONE_MINUS_CONSTANT_ALPHA", "GL_SRC_ALPHA_SATURATE"]


def _blend_scene(src, dst, equation="GL_FUNC_ADD", separate=None):
    def scene(g, u):
        ortho(g)
        g.glShadeModel(g.GL_SMOOTH)
        g.glBegin(g.GL_QUADS)   # a destination with varying colour and alpha
        g.glColor4f(1, 0, 0, 0.2); g.glVertex2f(0, 0)
        g.glColor4f(0, 1, 0, 0.9); g.glVertex2f(64, 0)
        g.glColor4f(0, 0, 1, 0.5); g.glVertex2f(64, 64)
        g.glColor4f(1, 1, 1, 0.0); g.glVertex2f(0, 64)
        g.glEnd()
        g.glEnable(g.GL_BLEND)
        g.glBlendColor(0.3, 0.6, 0.9, 0.4)
        if separate:
            g.glBlendFuncSeparate(getattr(g, src), getattr(g, dst), *(getattr(g, f) for f in separate))
        else:
            g.glBlendFunc(getattr(g, src), getattr(g, dst))
        g.glBlendEquation(getattr(g, equation))
        g.glBegin(g.GL_TRIANGLES)
        g.glColor4f(0.9, 0.8, 0.1, 0.7); g.glVertex2f(2.3, 3.1)
        g.glColor4f(0.1, 0.5, 0.9, 0.3); g.glVertex2f(61.7, 10.4)
        g.glColor4f(0.7, 0.2, 0.6, 1.0); g.glVertex2f(30.2, 61.3)
        g.glEnd()
    return scene


@pytest.mark.parametrize("src", FACTORS)
def test_blend_source_factors(differential, src):
    differential(_blend_scene(src, "GL_ONE_MINUS_SRC_ALPHA"))


@pytest.mark.parametrize("dst", [f for f in FACTORS if f != "GL_SRC_ALPHA_SATURATE"] + ["GL_SRC_ALPHA_SATURATE"])
def test_blend_destination_factors(differential, dst):
    differential(_blend_scene("GL_SRC_ALPHA", dst))


@pytest.mark.parametrize("equation", ["GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN", "GL_MAX"])
def test_blend_equations(differential, equation):
    differential(_blend_scene("GL_ONE", "GL_ONE", equation))


def test_blend_func_separate_and_equation_separate(differential):
    def scene(g, u):
        _blend_scene("GL_SRC_COLOR", "GL_DST_ALPHA", separate=("GL_ONE", "GL_ZERO"))(g, u)
        g.glBlendEquationSeparate(g.GL_FUNC_REVERSE_SUBTRACT, g.GL_MAX)
        g.glBlendFunc(g.GL_ONE, g.GL_ONE)
        quad(g, 10.3, 10.2, 40.1, 40.4, color=(0.3, 0.2, 0.1, 0.6))
    differential(scene)


def test_glass_draw_order(differential):
    """9.8: overlapping glass panes; the order changes the image, on both sides alike."""
    def scene(g, u):
        ortho(g)
        g.glClearColor(1, 1, 1, 1)
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        g.glEnable(g.GL_BLEND)
        g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
        quad(g, 4.2, 4.3, 40.1, 40.2, color=(0.9, 0.1, 0.1, 0.5))
        quad(g, 20.3, 20.2, 60.2, 60.1, color=(0.1, 0.2, 0.9, 0.6))
        quad(g, 12.2, 30.3, 50.1, 56.2, color=(0.1, 0.9, 0.2, 0.3))
    differential(scene)


@pytest.mark.parametrize("func", ["GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
                                  "GL_GEQUAL", "GL_ALWAYS"])
@pytest.mark.parametrize("ref", [0.0, 0.5, 128 / 255, 0.25, 1.0])
def test_alpha_test(differential, func, ref):
    def scene(g, u):
        ortho(g)
        g.glClearColor(0.2, 0.2, 0.2, 1)
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        g.glEnable(g.GL_ALPHA_TEST)
        g.glAlphaFunc(getattr(g, func), ref)
        g.glShadeModel(g.GL_FLAT)
        for i in range(64):   # 64 flat columns with alpha i * 4 / 255, plus exact 8-bit steps
            g.glColor4ub(200, 100 + i, 50, min(255, i * 4))
            g.glRectf(i, 0, i + 1, 32)
        g.glShadeModel(g.GL_SMOOTH)
        g.glBegin(g.GL_QUADS)  # and a smooth ramp
        g.glColor4f(1, 1, 1, 0); g.glVertex2f(0, 33); g.glVertex2f(0, 64)
        g.glColor4f(0, 1, 1, 1); g.glVertex2f(64, 64); g.glVertex2f(64, 33)
        g.glEnd()
    differential(scene)


def test_stencil(differential):
    def scene(g, u):
        ortho(g)
        g.glClearStencil(1)
        g.glClear(g.GL_STENCIL_BUFFER_BIT)
        g.glEnable(g.GL_STENCIL_TEST)
        g.glStencilFunc(g.GL_ALWAYS, 3, 0xFF)
        g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_REPLACE)
        g.glColorMask(0, 0, 0, 0)
        quad(g, 10.2, 10.3, 50.1, 50.2)                 # stencil 3 inside
        g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_INCR)
        quad(g, 30.2, 5.3, 60.1, 30.2)                  # 4 where both, 2 outside
        g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_INVERT)
        g.glStencilMask(0x0F)
        quad(g, 2.2, 40.3, 20.1, 62.2)
        g.glStencilMask(0xFF)
        g.glColorMask(1, 1, 1, 1)
        g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_KEEP)
        for ref, func, color in ((3, "GL_EQUAL", (1, 0, 0)), (4, "GL_EQUAL", (0, 1, 0)), (2, "GL_EQUAL", (0, 0, 1)),
                                 (1, "GL_LESS", (1, 1, 0))):
            g.glStencilFunc(getattr(g, func), ref, 0xFF)
            quad(g, 0, 0, 64, 64, color=color)
    differential(scene)


@pytest.mark.parametrize("ops", [("GL_DECR", "GL_DECR_WRAP"), ("GL_INCR_WRAP", "GL_ZERO")])
def test_stencil_wrap_ops(differential, ops):
    def scene(g, u):
        ortho(g)
        g.glEnable(g.GL_STENCIL_TEST)
        g.glStencilFunc(g.GL_ALWAYS, 0, 0xFF)
        g.glStencilOp(g.GL_KEEP, g.GL_KEEP, getattr(g, ops[0]))
        g.glColorMask(0, 0, 0, 0)
        quad(g, 10.2, 10.3, 50.1, 50.2)
        g.glStencilOp(g.GL_KEEP, g.GL_KEEP, getattr(g, ops[1]))
        quad(g, 30.2, 5.3, 60.1, 30.2)
        g.glColorMask(1, 1, 1, 1)
        g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_KEEP)
        for ref, color in ((0, (1, 0, 0)), (255, (0, 1, 0)), (1, (0, 0, 1)), (254, (1, 1, 1))):
            g.glStencilFunc(g.GL_EQUAL, ref, 0xFF)
            quad(g, 0, 0, 64, 64, color=color)
    differential(scene)


def test_stencil_with_depth_fail(differential):
    def scene(g, u):
        ortho(g)
        g.glEnable(g.GL_DEPTH_TEST)
        quad(g, 0, 0, 40.2, 40.1, z=-0.5, color=(0.5, 0.5, 0.5))
        g.glEnable(g.GL_STENCIL_TEST)
        g.glStencilFunc(g.GL_ALWAYS, 0, 0xFF)
        g.glStencilOp(g.GL_KEEP, g.GL_INCR, g.GL_KEEP)  # zfail counts
        g.glColorMask(0, 0, 0, 0)
        quad(g, 20.2, 20.3, 60.1, 60.2, z=0.2)
        g.glColorMask(1, 1, 1, 1)
        g.glDisable(g.GL_DEPTH_TEST)
        g.glStencilFunc(g.GL_EQUAL, 1, 0xFF)
        quad(g, 0, 0, 64, 64, color=(1, 0, 1))
    differential(scene)


@pytest.mark.parametrize("planes", [1, 2, 6])
def test_clip_planes(differential, planes):
    equations = [(1, 0, 0, 0.3), (0, -1, 0, 0.5), (0.5, 0.5, 0.2, 0.4), (-1, 0.2, 0, 0.8), (0, 1, 1, 0.9),
                 (0.3, 0, -1, 0.7)]

    def scene(g, u):
        perspective(g, u)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glPushMatrix()
        g.glRotatef(30, 0, 1, 0)  # the planes are taken through the modelview at the call
        for i in range(planes):
            g.glClipPlane(g.GL_CLIP_PLANE0 + i, equations[i])
            g.glEnable(g.GL_CLIP_PLANE0 + i)
        g.glPopMatrix()
        sphere(g, colors=True)
    differential(scene)


@pytest.mark.parametrize("prim", ["GL_QUADS", "GL_QUAD_STRIP"])
@pytest.mark.parametrize("plane", [(1, 0, 0, 40), (1, 0, 0, -30)], ids=["cuts_nothing", "cuts"])
def test_clip_plane_decides_the_quad_split_by_what_it_cuts(differential, prim, plane):
    """Mesa splits quads (0,1,2)(0,2,3) unless a vertex lies outside the view or an enabled clip
    plane; a plane that cuts nothing leaves that split (smooth colours show which it is)."""
    def scene(g, u):
        ortho(g)
        g.glClipPlane(g.GL_CLIP_PLANE0, plane)
        g.glEnable(g.GL_CLIP_PLANE0)
        g.glBegin(getattr(g, prim))
        corners = [(4.2, 6.3), (58.1, 4.4), (52.3, 58.2), (8.4, 40.1)] if prim == "GL_QUADS" else \
            [(4.2, 6.3), (8.4, 40.1), (58.1, 4.4), (52.3, 58.2)]
        for (x, y), col in zip(corners, [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)]):
            g.glColor3f(*col)
            g.glVertex2f(x, y)
        g.glEnd()
    differential(scene)


def test_clip_plane_query(ctx):
    gl.glTranslatef(0, 0, -2)
    gl.glClipPlane(c.GL_CLIP_PLANE2, (0, 0, 1, 1))
    assert gl.glGetClipPlane(c.GL_CLIP_PLANE2).tolist() == [0, 0, 1, 3]   # eye space
    with pytest.raises(glcompat.GLError) as info:
        gl.glClipPlane(c.GL_CLIP_PLANE0 + 6, (0, 0, 1, 1))
    assert info.value.err == c.GL_INVALID_ENUM


def test_polygon_offset_fill(differential):
    def scene(g, u):
        perspective(g, u, eye=(1.5, 1.0, 3.0))
        g.glEnable(g.GL_DEPTH_TEST)
        quad(g, -1, -1, 1, 1, color=(1, 0, 0))
        g.glEnable(g.GL_POLYGON_OFFSET_FILL)
        g.glPolygonOffset(-1.0, -2.0)
        g.glDepthFunc(g.GL_LESS)
        quad(g, -0.6, -0.6, 0.7, 0.6, color=(0, 1, 0))
        g.glPolygonOffset(1.0, 1.0)
        quad(g, -0.9, -0.3, 0.2, 0.9, color=(0, 0, 1))   # pushed back: hidden
    differential(scene)


def _outline_pixels(image):
    return int(((image[..., 0] > 200) & (image[..., 1] > 200) & (image[..., 2] < 50)).sum())


@pytest.mark.parametrize("mode,cap", [("GL_LINE", "GL_POLYGON_OFFSET_LINE"), ("GL_POINT", "GL_POLYGON_OFFSET_POINT"),
                                      ("GL_LINE", "GL_POLYGON_OFFSET_POINT"), ("GL_POINT", "GL_POLYGON_OFFSET_FILL"),
                                      ("GL_LINE", None)])
@pytest.mark.parametrize("prim", ["GL_TRIANGLES", "GL_QUADS"])
def test_polygon_offset_of_unfilled_polygons(differential, mode, cap, prim):
    """An outline (or the vertices) of a tilted polygon over its own fill: the offset of the unfilled
    polygon's mode pulls it in front (GL_POLYGON_OFFSET_LINE / _POINT), the other caps leave it to
    z-fighting; real lines along the fill get no polygon offset."""
    corners = [(-0.8, -0.7, 0.1), (0.75, -0.8, -0.2), (0.7, 0.65, 0.3), (-0.7, 0.7, -0.1)]

    def polygon(g, color):
        g.glColor3f(*color)
        g.glBegin(getattr(g, prim))
        for p in corners[:3] if prim == "GL_TRIANGLES" else corners:
            g.glVertex3f(*p)
        g.glEnd()

    def scene(g, u):
        perspective(g, u, eye=(1.5, 1.0, 3.0))
        g.glEnable(g.GL_DEPTH_TEST)
        polygon(g, (0.3, 0.3, 0.3))
        g.glPolygonMode(g.GL_FRONT_AND_BACK, getattr(g, mode))
        g.glPointSize(3.0)
        g.glPolygonOffset(-1.0, -1.0)
        if cap:
            g.glEnable(getattr(g, cap))
        polygon(g, (1, 1, 0))
        g.glEnable(g.GL_POLYGON_OFFSET_LINE)    # real lines and points: no polygon offset
        g.glEnable(g.GL_POLYGON_OFFSET_POINT)
        g.glColor3f(0, 1, 1)
        g.glBegin(g.GL_LINES)
        g.glVertex3f(*corners[0]); g.glVertex3f(*corners[2])
        g.glEnd()
        g.glBegin(g.GL_POINTS)
        g.glVertex3f(*corners[1])
        g.glEnd()
    got, expected, *_ = differential(scene)
    assert _outline_pixels(got) == _outline_pixels(expected)


@pytest.mark.parametrize("op", ["GL_XOR", "GL_AND", "GL_OR", "GL_INVERT", "GL_COPY_INVERTED", "GL_NAND", "GL_CLEAR",
                                "GL_SET", "GL_EQUIV", "GL_AND_REVERSE", "GL_OR_INVERTED", "GL_NOOP"])
def test_logic_op(differential, op):
    def scene(g, u):
        ortho(g)
        quad(g, 4.2, 4.3, 40.1, 40.2, color=(0.8, 0.3, 0.55))
        g.glEnable(g.GL_COLOR_LOGIC_OP)
        g.glLogicOp(getattr(g, op))
        g.glEnable(g.GL_BLEND)      # the logic op takes precedence over blending
        g.glBlendFunc(g.GL_ONE, g.GL_ONE)
        quad(g, 20.3, 20.2, 60.2, 60.1, color=(0.4, 0.9, 0.15))
    differential(scene)
