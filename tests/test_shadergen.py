"""The state key, its pruning, the generated GLSL and the program cache."""
import pytest

import glcompat
import glcompat.debug
from glcompat import constants as c
from glcompat import gl
from glcompat.assembly import LINE_CLASS, POINT_CLASS, TRIANGLE_CLASS
from glcompat.shadergen import ShaderKey, key_for, sources


def test_irrelevant_fields_are_zeroed(ctx):
    s = ctx.state
    s.lighting.shade_model = c.GL_FLAT
    s.enable.caps[c.GL_LINE_STIPPLE] = True
    assert key_for(ctx, TRIANGLE_CLASS) == ShaderKey(prim=TRIANGLE_CLASS, shade_flat=True, line_stipple=False)
    assert key_for(ctx, TRIANGLE_CLASS).lights == ()  # lighting is off: no light matters
    assert key_for(ctx, POINT_CLASS) == ShaderKey(prim=POINT_CLASS)            # a point has one colour
    assert key_for(ctx, LINE_CLASS) == ShaderKey(prim=LINE_CLASS, shade_flat=True, line_stipple=True)
    s.lighting.shade_model = c.GL_SMOOTH
    assert key_for(ctx, TRIANGLE_CLASS) == ShaderKey()  # stipple cannot matter to triangles
    s.lighting.two_side = True
    s.fog.mode = c.GL_LINEAR
    assert key_for(ctx, TRIANGLE_CLASS) == ShaderKey()  # nor two-sided lighting nor fog mode while off
    s.enable.caps[c.GL_LIGHTING] = True
    assert key_for(ctx, LINE_CLASS).two_side is False and key_for(ctx, TRIANGLE_CLASS).two_side


def test_defines_select_features():
    vs, fs = sources(ShaderKey(prim=LINE_CLASS, shade_flat=True, line_stipple=True))
    assert "#define SHADE_FLAT 1" in vs and "#define LINE_STIPPLE 1" in fs
    assert "#define PRIM PRIM_LINES" in vs
    vs, fs = sources(ShaderKey())
    assert "#define LINE_STIPPLE 0" in fs and vs.startswith("#version 330 core")


def test_debug_source_and_stats(ctx):
    gl.glShadeModel(c.GL_FLAT)
    src = glcompat.debug.shader_source("triangles")
    assert src["key"].shade_flat and "#define SHADE_FLAT 1" in src["vertex"] and "#define VARYING flat out" in src["vertex"]
    assert glcompat.debug.stats() == ctx.stats


def test_cache_compiles_each_key_once(ctx):
    def tri():
        gl.glBegin(c.GL_TRIANGLES)
        gl.glVertex2f(0, 0); gl.glVertex2f(1, 0); gl.glVertex2f(0, 1)
        gl.glEnd()
    for i in range(6):
        gl.glShadeModel(c.GL_FLAT if i % 2 else c.GL_SMOOTH)
        tri()
    ctx.read_pixels()
    assert ctx.stats["programs_compiled"] == 2
    assert ctx.stats["cache_hits"] == 4
    assert ctx.stats["draw_calls"] == 6
    # a state that cannot matter to points does not make a new program for them
    gl.glBegin(c.GL_POINTS); gl.glVertex2f(0, 0); gl.glEnd()
    gl.glShadeModel(c.GL_SMOOTH)
    gl.glBegin(c.GL_POINTS); gl.glVertex2f(0, 0); gl.glEnd()
    ctx.read_pixels()
    assert ctx.stats["programs_compiled"] == 3


# --- dirty groups: what a state change makes the next draw redo ------------------------------------

def _tri(x=0.0):
    gl.glBegin(c.GL_TRIANGLES)
    gl.glVertex2f(x - 0.5, -0.5); gl.glVertex2f(x + 0.5, -0.5); gl.glVertex2f(x, 0.5)
    gl.glEnd()


REDUNDANT_CALLS = {
    "glEnable": lambda tex: gl.glEnable(c.GL_DEPTH_TEST),
    "glDisable": lambda tex: gl.glDisable(c.GL_FOG),
    "glBindTexture": lambda tex: gl.glBindTexture(c.GL_TEXTURE_2D, tex),
    "glColorMaterial": lambda tex: gl.glColorMaterial(c.GL_FRONT_AND_BACK, c.GL_AMBIENT_AND_DIFFUSE),
    "glBlendFunc": lambda tex: gl.glBlendFunc(c.GL_ONE, c.GL_ZERO),
    "glShadeModel": lambda tex: gl.glShadeModel(c.GL_SMOOTH),
    "glDepthFunc": lambda tex: gl.glDepthFunc(c.GL_LESS),
    "glTexEnvi": lambda tex: gl.glTexEnvi(c.GL_TEXTURE_ENV, c.GL_TEXTURE_ENV_MODE, c.GL_MODULATE),
    "glMaterialfv": lambda tex: gl.glMaterialfv(c.GL_FRONT, c.GL_DIFFUSE, (0.8, 0.8, 0.8, 1.0)),
    "glFogf": lambda tex: gl.glFogf(c.GL_FOG_DENSITY, 1.0),
    "glMatrixMode": lambda tex: gl.glMatrixMode(c.GL_MODELVIEW),
    "glActiveTexture": lambda tex: gl.glActiveTexture(c.GL_TEXTURE0),
    "glHint": lambda tex: gl.glHint(c.GL_FOG_HINT, c.GL_DONT_CARE),
    "glLineWidth": lambda tex: gl.glLineWidth(1.0),
    "glPolygonOffset": lambda tex: gl.glPolygonOffset(0.0, 0.0),
    "glStencilFunc": lambda tex: gl.glStencilFunc(c.GL_ALWAYS, 0, 0xFF),
    "glStencilOp": lambda tex: gl.glStencilOp(c.GL_KEEP, c.GL_KEEP, c.GL_KEEP),
    "glLogicOp": lambda tex: gl.glLogicOp(c.GL_COPY),
    "glBlendColor": lambda tex: gl.glBlendColor(0, 0, 0, 0),
    "glViewport": lambda tex: gl.glViewport(0, 0, 64, 64),
    "glDepthRange": lambda tex: gl.glDepthRange(0.0, 1.0),
    "glLineStipple": lambda tex: gl.glLineStipple(1, 0xFFFF),
}


@pytest.mark.parametrize("name", sorted(REDUNDANT_CALLS))
def test_a_call_that_changes_nothing_keeps_the_batch(ctx, name):
    """As in Mesa, a call that sets what is already set draws nothing and drops nothing: the two
    triangles around it are one draw call, with one shader key."""
    gl.glEnable(c.GL_DEPTH_TEST)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(c.GL_TEXTURE_2D, tex)
    ctx.read_pixels()
    before = dict(ctx.stats)
    _tri(-0.4)
    REDUNDANT_CALLS[name](tex)
    _tri(0.4)
    ctx.read_pixels()
    assert ctx.stats["draw_calls"] - before["draw_calls"] == 1
    assert ctx.stats["keys_computed"] - before["keys_computed"] <= 1


@pytest.mark.parametrize("change, keys", [
    (lambda: gl.glDepthFunc(c.GL_LEQUAL), 0),                      # raster state: applied with GL calls
    (lambda: gl.glBlendFunc(c.GL_SRC_ALPHA, c.GL_ONE), 0),
    (lambda: gl.glViewport(0, 0, 32, 32), 0),
    (lambda: gl.glFogf(c.GL_FOG_DENSITY, 0.5), 0),                 # a uniform: the key stands
    (lambda: gl.glMaterialf(c.GL_FRONT, c.GL_SHININESS, 5), 0),
    (lambda: gl.glEnable(c.GL_FOG), 1),                            # the key changes
    (lambda: gl.glShadeModel(c.GL_FLAT), 1),
])
def test_a_change_redoes_only_its_group(ctx, change, keys):
    """A change draws what is pending (two draw calls) but rebuilds the shader key only when the
    key depends on it."""
    _tri(-0.4)
    ctx.read_pixels()
    before = dict(ctx.stats)
    _tri(-0.4)
    change()
    _tri(0.4)
    ctx.read_pixels()
    assert ctx.stats["draw_calls"] - before["draw_calls"] == 2
    assert ctx.stats["keys_computed"] - before["keys_computed"] == keys


@pytest.mark.parametrize("first, then, keys", [(5.0, 7.0, 0), (0.0, 5.0, 1), (5.0, 0.0, 1), (0.0, 0.0, 0)])
def test_shininess_changes_the_key_only_to_or_from_zero(ctx, first, then, keys):
    """Lit, a shininess of 0 on both faces is a key field (no pow for the specular factor): a change
    to or from it redoes the key, others are uniforms (unlit, none is: test above)."""
    gl.glEnable(c.GL_LIGHTING)
    gl.glEnable(c.GL_LIGHT0)
    gl.glMaterialf(c.GL_FRONT_AND_BACK, c.GL_SHININESS, first)
    _tri(-0.4)
    ctx.read_pixels()
    before = dict(ctx.stats)
    _tri(-0.4)
    gl.glMaterialf(c.GL_FRONT_AND_BACK, c.GL_SHININESS, then)
    _tri(0.4)
    ctx.read_pixels()
    assert ctx.stats["keys_computed"] - before["keys_computed"] == keys
    assert ctx.renderer.key(0, None, False).shininess_zero == (then == 0.0)


def test_changes_between_draws_still_take_effect(differential):
    """Uniform and raster changes that keep the key are applied: a fogged, blended, lit scene whose
    values change between draws matches Mesa."""
    def scene(gl_, glu):
        gl_.glEnable(gl_.GL_LIGHTING)
        gl_.glEnable(gl_.GL_LIGHT0)
        gl_.glEnable(gl_.GL_FOG)
        gl_.glFogi(gl_.GL_FOG_MODE, gl_.GL_EXP)
        for i, density in enumerate((0.2, 0.9, 2.0)):
            gl_.glFogf(gl_.GL_FOG_DENSITY, density)
            gl_.glMaterialfv(gl_.GL_FRONT, gl_.GL_DIFFUSE, (0.3 * i, 0.5, 1 - 0.3 * i, 1))
            gl_.glDepthFunc((gl_.GL_LESS, gl_.GL_ALWAYS, gl_.GL_LEQUAL)[i])
            gl_.glEnable(gl_.GL_DEPTH_TEST)
            gl_.glBegin(gl_.GL_QUADS)
            gl_.glNormal3f(0, 0, 1)
            x = -1 + i * 0.6
            for px, py in ((x, -1), (x + 0.9, -1), (x + 0.9, 1), (x, 1)):
                gl_.glVertex3f(px, py, -0.5 + 0.3 * i)
            gl_.glEnd()
    differential(scene)


@pytest.mark.parametrize("change", ["viewport", "line_width", "point_size"])
def test_uniform_raster_values_change_between_draws(differential, change):
    """The viewport (points take its size as uniforms) and the line width (stippled lines do) change
    between draws of one program: the second draw uses the new value, as in Mesa."""
    def scene(g, u):
        g.glPointSize(3)
        g.glLineWidth(1)
        g.glEnable(g.GL_LINE_STIPPLE)
        g.glLineStipple(2, 0x0F0F)
        for k in range(2):
            g.glBegin(g.GL_POINTS)
            g.glVertex2f(-0.55 + 0.6 * k, 0.3); g.glVertex2f(0.15 + 0.5 * k, -0.45)
            g.glEnd()
            g.glBegin(g.GL_LINES)
            g.glVertex2f(-0.9, -0.8 + 0.9 * k); g.glVertex2f(0.85, -0.35 + 0.9 * k)
            g.glEnd()
            g.glFlush()
            if change == "viewport":
                g.glViewport(3, 5, 40, 37)
            elif change == "line_width":
                g.glLineWidth(5)
            else:
                g.glPointSize(6)
    differential(scene)
