"""The state key, its pruning, the generated GLSL and the program cache."""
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
