"""The state key, its pruning, the generated GLSL and the program cache."""
import glcompat
import glcompat.debug
from glcompat import constants as c
from glcompat import gl
from glcompat.assembly import LINE_CLASS, POINT_CLASS, TRIANGLE_CLASS
from glcompat.shadergen import ShaderKey, key_for, sources
from glcompat.state import State


def test_irrelevant_fields_are_zeroed():
    s = State()
    s.lighting.shade_model = c.GL_FLAT
    s.enable.caps[c.GL_LINE_STIPPLE] = True
    assert key_for(s, TRIANGLE_CLASS) == ShaderKey(prim=TRIANGLE_CLASS, shade_flat=True, line_stipple=False)
    assert key_for(s, TRIANGLE_CLASS).lights == ()  # lighting is off: no light matters
    assert key_for(s, POINT_CLASS) == ShaderKey(prim=POINT_CLASS)            # a point has one colour
    assert key_for(s, LINE_CLASS) == ShaderKey(prim=LINE_CLASS, shade_flat=True, line_stipple=True)
    s2 = State()
    s2.enable.caps[c.GL_LINE_STIPPLE] = True
    assert key_for(s2, TRIANGLE_CLASS) == key_for(State(), TRIANGLE_CLASS)  # stipple cannot matter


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
