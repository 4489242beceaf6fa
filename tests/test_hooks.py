"""Shader hook points: a technique's GLSL inside the fixed-function shaders, reusing their lighting."""
import numpy as np
import pytest

from oracle import agreement

import glcompat
import glcompat.debug
from glcompat import constants as c
from glcompat import gl
from glcompat.shadergen import HOOKS, Snippet

BAR = 0.999   # the project's bar: the same llvmpipe rasterizer on both sides


def _lit_quad(g, normals):
    """A quad lit by GL_LIGHT0 (directional, default position), one normal per corner."""
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glMaterialfv(g.GL_FRONT, g.GL_SPECULAR, (0.6, 0.6, 0.6, 1))
    g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 12)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0.3, 0.4, 1.0, 0.0))
    g.glBegin(g.GL_QUADS)
    for (x, y), n in zip(((-0.9, -0.9), (0.9, -0.9), (0.9, 0.9), (-0.9, 0.9)), normals):
        g.glNormal3f(*n)
        g.glVertex2f(x, y)
    g.glEnd()


TILTED = [(0.6, 0, 0.8), (0, 0.6, 0.8), (-0.6, 0, 0.8), (0, -0.6, 0.8)]


def _compare(got, expected):
    share, worst = agreement(got, expected, 1)
    assert expected[..., :3].any(), "the reference image is blank"
    assert share >= BAR, f"only {share:.4%} of pixels within 1/255 (max diff {worst})"


def test_fragment_normal_hook_replaces_the_lighting_normal(mesa):
    """n = (0, 0, 1) at the fragment_normal hook: the tilted-normal quad lights as Mesa lights a quad
    whose normals are all (0, 0, 1) (a directional light and infinite viewer: one colour, so per
    fragment and per vertex agree)."""
    expected, _ = mesa.render(lambda g, glu: _lit_quad(g, [(0, 0, 1)] * 4), 48, 48)
    with glcompat.create_context(48, 48) as ctx:
        ctx.set_shader_hook("fragment_normal", Snippet("n = vec3(0.0, 0.0, 1.0);", name="flat"))
        _lit_quad(gl, TILTED)
        got = ctx.read_pixels()
        assert "hook fragment_normal (flat)" in glcompat.debug.shader_source()["fragment"]
    _compare(got, expected)


def test_vertex_normal_hook_runs_before_per_vertex_lighting(mesa):
    """n = reflect(n, x axis) at the vertex_normal hook equals Mesa given the reflected normals."""
    reflected = [(-x, y, z) for x, y, z in TILTED]
    expected, _ = mesa.render(lambda g, glu: _lit_quad(g, reflected), 48, 48)
    with glcompat.create_context(48, 48) as ctx:
        ctx.set_shader_hook("vertex_normal", Snippet("n.x = -n.x;"))
        _lit_quad(gl, TILTED)
        got = ctx.read_pixels()
    _compare(got, expected)


TINT = Snippet("color.rgb *= texture(u_tint, vec2(0.5)).rgb * u_gain;",
               "uniform sampler2D u_tint;\nuniform float u_gain;", "tint")


def _tint_texture(rgb):
    tex = gl.glGenTextures(1)
    gl.glBindTexture(c.GL_TEXTURE_2D, tex)
    gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGBA, 1, 1, 0, c.GL_RGBA, c.GL_UNSIGNED_BYTE,
                    np.array([[rgb + (255,)]], np.uint8))
    gl.glTexParameteri(c.GL_TEXTURE_2D, c.GL_TEXTURE_MIN_FILTER, c.GL_NEAREST)
    gl.glBindTexture(c.GL_TEXTURE_2D, 0)
    return tex


def _flat_rect(color):
    gl.glColor3f(*color)
    gl.glRectf(-1, -1, 1, 1)


def test_fragment_color_hook_with_a_texture_and_uniforms():
    """The hook samples a glcompat texture on a unit of its own while unit 0 keeps the scene's
    texture; its uniform changes without a new key.  Reference: the 8-bit product, in float64
    (tolerance 1/255: one rounding of the result)."""
    with glcompat.create_context(16, 16) as ctx:
        tint = _tint_texture((128, 255, 64))
        scene = _tint_texture((255, 255, 255))      # the scene's own texture on unit 0: white, modulated
        gl.glBindTexture(c.GL_TEXTURE_2D, scene)
        gl.glEnable(c.GL_TEXTURE_2D)
        ctx.set_shader_hook("fragment_color", TINT, uniforms={"u_gain": 1.0}, textures={"u_tint": tint})
        _flat_rect((0.8, 0.6, 1.0))
        img = ctx.read_pixels().astype(int)
        expected = np.floor(np.array([0.8, 0.6, 1.0]) * 255 + 0.5) / 255 * np.array([128, 255, 64]) / 255 * 255
        assert np.abs(img[8, 8, :3] - expected).max() <= 1, (img[8, 8], expected)
        keys = ctx.stats["keys_computed"]
        ctx.set_hook_uniforms(u_gain=0.5)
        _flat_rect((0.8, 0.6, 1.0))
        img = ctx.read_pixels().astype(int)
        assert np.abs(img[8, 8, :3] - expected * 0.5).max() <= 1
        assert ctx.stats["keys_computed"] == keys   # a uniform: the key stands


def test_a_hook_is_part_of_the_key_and_both_programs_stay_cached():
    with glcompat.create_context(16, 16) as ctx:
        invert = Snippet("color.rgb = 1.0 - color.rgb;")
        _flat_rect((0.2, 0.4, 0.6))
        plain = ctx.read_pixels().astype(int)
        ctx.set_shader_hook("fragment_color", invert)
        _flat_rect((0.2, 0.4, 0.6))
        inverted = ctx.read_pixels().astype(int)
        assert (inverted[..., :3] == 255 - plain[..., :3]).all()
        compiled = ctx.stats["programs_compiled"]
        ctx.set_shader_hook("fragment_color", None)
        _flat_rect((0.2, 0.4, 0.6))
        assert (ctx.read_pixels() == plain).all()
        ctx.set_shader_hook("fragment_color", Snippet("color.rgb = 1.0 - color.rgb;"))   # equal content
        _flat_rect((0.2, 0.4, 0.6))
        assert (ctx.read_pixels() == inverted).all()
        assert ctx.stats["programs_compiled"] == compiled   # both programs came from the cache


def test_a_normal_hook_where_no_normal_is_used_is_pruned():
    with glcompat.create_context(8, 8):
        ctx = glcompat.current_context()
        ctx.set_shader_hook("fragment_normal", Snippet("n = -n;"))
        ctx.set_shader_hook("vertex_normal", Snippet("n = -n;"))
        assert glcompat.debug.shader_key().hooks == ()     # lighting off: no normal is used
        gl.glEnable(c.GL_LIGHTING)
        assert [p for p, _ in glcompat.debug.shader_key().hooks] == ["fragment_normal", "vertex_normal"]


def test_bad_hooks_are_clear_errors():
    with glcompat.create_context(8, 8) as ctx:
        with pytest.raises(ValueError, match="point must be one of " + ", ".join(HOOKS)):
            ctx.set_shader_hook("normal", Snippet("n = -n;"))
        with pytest.raises(TypeError, match="Snippet"):
            ctx.set_shader_hook("fragment_color", "color = vec4(1);")
        with pytest.raises(ValueError, match="'typo' does not compile"):
            ctx.set_shader_hook("fragment_color", Snippet("color = vec4(undefined_thing);", name="typo"))
        assert ctx.hooks == {}             # the bad snippet was not taken
        _flat_rect((0.2, 0.4, 0.6))
        assert ctx.read_pixels()[4, 4, 2] == 153   # and drawing goes on
        gl.glBegin(c.GL_POINTS)
        with pytest.raises(glcompat.ContextError, match="between glBegin and glEnd"):
            ctx.set_shader_hook("fragment_color", None)
        gl.glEnd()
