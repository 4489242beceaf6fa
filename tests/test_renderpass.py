"""The render-pass seam: moderngl programs of one's own on glcompat's framebuffer and depth buffer."""
import numpy as np
import pytest

import glcompat
from glcompat import constants as c
from glcompat import gl

FULLSCREEN_VS = """#version 330
in vec2 pos;
out vec2 uv;
void main() { uv = pos * 0.5 + 0.5; gl_Position = vec4(pos, 0.0, 1.0); }
"""


def _fullscreen(p, fragment_shader):
    """A program and a vertex array drawing one triangle that covers the viewport."""
    prog = p.mgl.program(vertex_shader=FULLSCREEN_VS, fragment_shader=fragment_shader)
    vbo = p.mgl.buffer(np.array([-1, -1, 3, -1, -1, 3], "f4").tobytes())
    return prog, p.mgl.vertex_array(prog, [(vbo, "2f", "pos")])


def _quad(z, color, x0=-1.0, x1=1.0):
    gl.glColor3f(*color)
    gl.glBegin(c.GL_QUADS)
    for x, y in ((x0, -1), (x1, -1), (x1, 1), (x0, 1)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


DEPTH_AS_RED = """#version 330
uniform sampler2D depth;
in vec2 uv;
out vec4 color;
void main() { color = vec4(texture(depth, uv).r, 0.0, 0.0, 1.0); }
"""


@pytest.mark.parametrize("copy", [True, False])
def test_a_pass_samples_the_scene_depth(copy):
    """Two quads at eye depths -0.5 and 0.25 under an identity projection: window depth is
    (z_ndc + 1) / 2 in a depth range of (0, 1), so 0.25 and 0.625; the pass writes it as 8-bit red
    (tolerance: one step of that rounding)."""
    with glcompat.create_context(32, 32) as ctx:
        gl.glEnable(c.GL_DEPTH_TEST)
        _quad(-0.5, (0, 0, 1), -1, 0)
        _quad(0.25, (0, 0, 1), 0, 1)
        with ctx.custom_pass() as p:
            prog, vao = _fullscreen(p, DEPTH_AS_RED)
            p.depth_texture(copy=copy).use(3)
            prog["depth"] = 3
            p.mgl.disable(p.mgl.DEPTH_TEST)
            vao.render()
        img = ctx.read_pixels().astype(int)
    assert abs(img[16, 4, 0] - 0.25 * 255) <= 1 and abs(img[16, 28, 0] - 0.625 * 255) <= 1
    assert (img[..., 2] == 0).all()   # the pass covered everything


def test_pending_geometry_is_drawn_before_the_pass():
    with glcompat.create_context(16, 16) as ctx:
        _quad(0, (1, 0, 0))                       # buffered, not drawn yet
        with ctx.custom_pass() as p:
            _, vao = _fullscreen(p, "#version 330\nout vec4 color; void main() { color = vec4(0, 1, 0, 1); }")
            vao.render()
        assert (ctx.read_pixels() == (0, 255, 0, 255)).all()


def _scene():
    """Fixed-function state that a pass could disturb: depth test, blending, scissor, a texture,
    culling, a viewport smaller than the window, polygon offset, stencil."""
    gl.glViewport(2, 3, 28, 25)
    gl.glEnable(c.GL_DEPTH_TEST)
    gl.glDepthFunc(c.GL_LEQUAL)
    gl.glEnable(c.GL_BLEND)
    gl.glBlendFunc(c.GL_SRC_ALPHA, c.GL_ONE_MINUS_SRC_ALPHA)
    gl.glEnable(c.GL_SCISSOR_TEST)
    gl.glScissor(1, 1, 29, 27)
    gl.glEnable(c.GL_CULL_FACE)
    gl.glEnable(c.GL_STENCIL_TEST)
    gl.glStencilFunc(c.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(c.GL_KEEP, c.GL_KEEP, c.GL_INCR)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(c.GL_TEXTURE_2D, tex)
    texels = (np.arange(4 * 4 * 4) * 16 % 256).astype(np.uint8).reshape(4, 4, 4)
    gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGBA, 4, 4, 0, c.GL_RGBA, c.GL_UNSIGNED_BYTE, texels)
    gl.glTexParameteri(c.GL_TEXTURE_2D, c.GL_TEXTURE_MIN_FILTER, c.GL_NEAREST)
    gl.glTexParameteri(c.GL_TEXTURE_2D, c.GL_TEXTURE_MAG_FILTER, c.GL_NEAREST)
    gl.glEnable(c.GL_TEXTURE_2D)
    return tex


def _draw_after():
    gl.glBegin(c.GL_TRIANGLES)
    gl.glColor4f(1, 1, 1, 0.6)
    for (s, t), (x, y) in (((0, 0), (-1, -1)), ((1, 0), (1, -1)), ((0, 1), (-1, 1))):
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, y, 0.2)
    gl.glEnd()
    gl.glBegin(c.GL_TRIANGLES)   # clockwise: culled
    gl.glVertex3f(1, 1, 0); gl.glVertex3f(1, -1, 0); gl.glVertex3f(-1, 1, 0)
    gl.glEnd()


def _disturbing_pass(ctx, tex):
    """A pass that changes every piece of GL state it can reach and draws nothing visible."""
    with ctx.custom_pass() as p:
        mgl = p.mgl
        mgl.enable(mgl.BLEND)
        mgl.blend_func = mgl.ONE, mgl.ONE
        mgl.disable(mgl.DEPTH_TEST | mgl.CULL_FACE)
        mgl.depth_func = ">"
        mgl.viewport = (0, 0, 5, 5)
        mgl.scissor = (0, 0, 3, 3)
        t = p.texture(tex)
        t.use(0)
        ctx.raw.glTexParameteri(c.GL_TEXTURE_2D, c.GL_TEXTURE_MAG_FILTER, c.GL_LINEAR)
        ctx.raw.glTexParameteri(c.GL_TEXTURE_2D, c.GL_TEXTURE_WRAP_S, c.GL_MIRRORED_REPEAT)
        other = mgl.texture((2, 2), 4, b"\xff" * 16)
        other.use(0)
        prog, vao = _fullscreen(p, "#version 330\nout vec4 color; void main() { color = vec4(0); }")
        mgl.enable(mgl.BLEND)
        mgl.blend_func = mgl.ZERO, mgl.ONE      # leaves the colour as it is
        vao.render()
        mgl.wireframe = True                    # state glcompat never sets itself
        mgl.sampler(filter=(mgl.LINEAR, mgl.LINEAR)).use(0)
        for cap in (0x8C89, 0x864F):            # GL_RASTERIZER_DISCARD, GL_DEPTH_CLAMP
            ctx.raw.glEnable(cap)
        ctx.raw.glPixelStorei(c.GL_PACK_SKIP_ROWS, 4)
        ctx.raw.glPixelStorei(c.GL_UNPACK_ROW_LENGTH, 7)


def _upload_after(tex):
    """An upload after the pass (it must not inherit the pass's pixel-store state)."""
    gl.glBindTexture(c.GL_TEXTURE_2D, tex)
    texels = (np.arange(4 * 4 * 4) * 7 % 256).astype(np.uint8).reshape(4, 4, 4)
    gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGBA, 4, 4, 0, c.GL_RGBA, c.GL_UNSIGNED_BYTE, texels)


def test_after_a_pass_the_fixed_function_state_is_applied_again():
    """The same scene with and without a pass that disturbs all GL state in between: identical."""
    images = []
    for with_pass in (False, True):
        with glcompat.create_context(32, 32) as ctx:
            tex = _scene()
            _quad(0.5, (0.2, 0.4, 0.9))
            ctx.flush()
            if with_pass:
                _disturbing_pass(ctx, tex)
            _upload_after(tex)
            _draw_after()
            images.append(ctx.read_pixels())
    assert images[0][..., :3].any()
    assert (images[0] == images[1]).all()


def test_the_pass_sees_the_current_matrices_lights_and_fog():
    with glcompat.create_context(16, 16) as ctx:
        gl.glMatrixMode(c.GL_PROJECTION)
        gl.glFrustum(-1, 1, -1, 1, 1, 10)
        gl.glMatrixMode(c.GL_MODELVIEW)
        gl.glTranslatef(0, 0, -3)
        gl.glLightfv(c.GL_LIGHT1, c.GL_POSITION, (1, 2, 3, 2))     # transformed by the modelview at the call
        gl.glLightfv(c.GL_LIGHT1, c.GL_SPOT_DIRECTION, (0, 0, -2))
        gl.glLightf(c.GL_LIGHT1, c.GL_SPOT_CUTOFF, 30)
        gl.glEnable(c.GL_LIGHT1)
        gl.glScalef(2, 1, 1)
        gl.glEnable(c.GL_FOG)
        gl.glFogi(c.GL_FOG_MODE, c.GL_LINEAR)
        gl.glFogf(c.GL_FOG_START, 2)
        gl.glFogf(c.GL_FOG_END, 6)
        gl.glMaterialf(c.GL_FRONT, c.GL_SHININESS, 17)
        with ctx.custom_pass() as p:
            frustum = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -11 / 9, -20 / 9], [0, 0, -1, 0]])
            modelview = np.array([[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -3], [0, 0, 0, 1]], float)
            np.testing.assert_allclose(p.projection, frustum, atol=1e-12)
            np.testing.assert_allclose(p.mvp, frustum @ modelview, atol=1e-12)
            np.testing.assert_allclose(p.normal_matrix, np.linalg.inv(modelview[:3, :3]).T, atol=1e-12)
            assert [lt["index"] for lt in p.lights] == [1]
            np.testing.assert_allclose(p.lights[0]["position"], (0.5, 1.0, -1.5, 1.0))   # (1, 2, 3 - 6) / 2
            np.testing.assert_allclose(p.lights[0]["spot_direction"], (0, 0, -1))
            assert p.lights[0]["spot_cos_cutoff"] == pytest.approx(np.cos(np.radians(30)))
            assert p.fog["enabled"] and p.fog["mode"] == c.GL_LINEAR and p.fog["scale"] == 0.25
            assert p.material["front"]["shininess"] == 17 and p.material["back"]["shininess"] == 0
            assert p.viewport == (0, 0, 16, 16) and p.depth_range == (0.0, 1.0)
            assert np.frombuffer(p.glsl(p.mvp), np.float32).reshape(4, 4).T == pytest.approx(p.mvp)


SAMPLE_2D = """#version 330
uniform sampler2D tex;
in vec2 uv;
out vec4 color;
void main() { color = texture(tex, uv); }
"""
SAMPLE_3D = """#version 330
uniform sampler3D tex;
in vec2 uv;
out vec4 color;
void main() { color = texture(tex, vec3(uv, 0.75)); }
"""
SAMPLE_CUBE = """#version 330
uniform samplerCube tex;
in vec2 uv;
out vec4 color;
void main() { color = texture(tex, vec3(1.0, 0.0, 0.0)); }
"""


def test_textures_by_gl_name_2d_3d_and_cube():
    """A pass samples glcompat's textures with their GL 1.x meaning: a LUMINANCE texture gives
    (L, L, L, 1) through its swizzle; the 3-D texture's second slice; the cube map's +X face."""
    with glcompat.create_context(8, 8) as ctx:
        gl.glPixelStorei(c.GL_UNPACK_ALIGNMENT, 1)
        t2, t3, tc = gl.glGenTextures(3)
        lum = (np.arange(64) * 4).astype(np.uint8).reshape(8, 8)
        gl.glBindTexture(c.GL_TEXTURE_2D, t2)
        gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_LUMINANCE, 8, 8, 0, c.GL_LUMINANCE, c.GL_UNSIGNED_BYTE, lum)
        gl.glTexParameteri(c.GL_TEXTURE_2D, c.GL_TEXTURE_MIN_FILTER, c.GL_NEAREST)
        gl.glTexParameteri(c.GL_TEXTURE_2D, c.GL_TEXTURE_MAG_FILTER, c.GL_NEAREST)
        vol = np.zeros((2, 1, 1, 4), np.uint8)
        vol[0] = (10, 20, 30, 255)
        vol[1] = (200, 100, 50, 255)
        gl.glBindTexture(c.GL_TEXTURE_3D, t3)
        gl.glTexImage3D(c.GL_TEXTURE_3D, 0, c.GL_RGBA, 1, 1, 2, 0, c.GL_RGBA, c.GL_UNSIGNED_BYTE, vol)
        gl.glTexParameteri(c.GL_TEXTURE_3D, c.GL_TEXTURE_MIN_FILTER, c.GL_NEAREST)
        gl.glTexParameteri(c.GL_TEXTURE_3D, c.GL_TEXTURE_MAG_FILTER, c.GL_NEAREST)
        gl.glBindTexture(c.GL_TEXTURE_CUBE_MAP, tc)
        for i in range(6):
            face = np.full((1, 1, 3), 40 * (i + 1), np.uint8)   # none is black: an unbound map samples black
            gl.glTexImage2D(c.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, 0, c.GL_RGB, 1, 1, 0, c.GL_RGB,
                            c.GL_UNSIGNED_BYTE, face)
        gl.glTexParameteri(c.GL_TEXTURE_CUBE_MAP, c.GL_TEXTURE_MIN_FILTER, c.GL_NEAREST)
        results = []
        for name, target, shader in ((t2, c.GL_TEXTURE_2D, SAMPLE_2D), (t3, c.GL_TEXTURE_3D, SAMPLE_3D),
                                     (tc, c.GL_TEXTURE_CUBE_MAP, SAMPLE_CUBE)):
            with ctx.custom_pass() as p:
                prog, vao = _fullscreen(p, shader)
                texture = p.texture(name, target)
                assert texture.target == target
                texture.use(1)
                prog["tex"] = 1
                vao.render()
            results.append(ctx.read_pixels())
        with ctx.custom_pass() as p:
            with pytest.raises(ValueError, match="no texture object"):
                p.texture(999)
            with pytest.raises(ValueError, match="not GL_TEXTURE_3D"):
                p.texture(t2, c.GL_TEXTURE_3D)
    lum_img = results[0][::-1]   # bottom row first, as the texture's rows
    assert (lum_img[..., 0] == lum).all() and (lum_img[..., 1] == lum).all() and (lum_img[..., 3] == 255).all()
    assert (results[1] == (200, 100, 50, 255)).all()
    assert (results[2] == (40, 40, 40, 255)).all()   # +X is face 0


def test_no_pass_inside_begin_or_a_list():
    with glcompat.create_context(8, 8) as ctx:
        gl.glBegin(c.GL_POINTS)
        with pytest.raises(glcompat.ContextError, match="between glBegin and glEnd"):
            ctx.custom_pass().__enter__()
        gl.glEnd()
        gl.glNewList(gl.glGenLists(1), c.GL_COMPILE)
        with pytest.raises(glcompat.ContextError, match="display list"):
            ctx.custom_pass().__enter__()
        gl.glEndList()


def test_moderngl_clear_and_scissor_inside_a_pass():
    """mgl.clear reaches glcompat's framebuffer; taking the depth copy keeps the pass's scissor."""
    with glcompat.create_context(16, 16) as ctx:
        with ctx.custom_pass() as p:
            p.mgl.clear(0.0, 1.0, 0.0, 1.0)
            p.mgl.scissor = (0, 0, 4, 4)
            p.depth_texture()
            _, vao = _fullscreen(p, "#version 330\nout vec4 color; void main() { color = vec4(1, 0, 0, 1); }")
            vao.render()
        img = ctx.read_pixels()[::-1]
    assert (img[:4, :4] == (255, 0, 0, 255)).all()
    assert (img[4:, :] == (0, 255, 0, 255)).all() and (img[:, 4:] == (0, 255, 0, 255)).all()


def test_misuse_of_a_pass_is_a_clear_error():
    with glcompat.create_context(8, 8) as ctx:
        with ctx.custom_pass() as p:
            with pytest.raises(glcompat.ContextError, match="inside a custom pass"):
                gl.glEnable(c.GL_BLEND)
            with pytest.raises(glcompat.ContextError, match="inside a custom pass"):
                gl.glBegin(c.GL_POINTS)
        with pytest.raises(glcompat.ContextError, match="has ended"):
            p.depth_texture()
        gl.glEnable(c.GL_BLEND)          # glcompat's calls work again after the block
        assert gl.glIsEnabled(c.GL_BLEND)
        with ctx.custom_pass():
            ctx.close()                  # closing inside the block ends it without an error
    assert ctx.closed
