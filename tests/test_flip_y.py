"""Contexts that keep their rows top first (create_context(flip_y=True)), as Mesa keeps a window's
framebuffer: geometry rasterizes as Mesa rasterizes into a window, and everything GL reads or writes
by window position stays where GL says.

Mesa's window is reproduced on the oracle by a framebuffer object drawn with
glClipControl(GL_UPPER_LEFT) and mirrored viewport and scissor rectangles, read back upside down:
test_classic_programs shows that this equals freeglut's window pixel for pixel for the program that
motivated it.  Pixel operations (glDrawPixels, glBitmap, glCopyPixels, glReadPixels, glCopyTexImage,
glAccum) and gl_FragCoord follow window coordinates, which clip control does not turn; for them the
reference is the same context without flip_y: GL's results do not depend on how rows are stored.
"""
import numpy as np
import pytest

import glcompat
from glcompat import constants as c
from glcompat import gl, glu
from oracle import agreement
from scenes import ortho, perspective, sphere

W, H = 96, 80


def _array(data):
    """glReadPixels' result (bytes for GL_UNSIGNED_BYTE, as PyOpenGL gives) as a flat array."""
    return np.frombuffer(data, np.uint8) if isinstance(data, bytes) else np.asarray(data).reshape(-1)


def _same(x, y, w, h):
    return x, y, w, h


def mesa_window(mesa, scene, w=W, h=H):
    """``scene(GL, GLU, rect)`` as Mesa draws it into a window (top row first)."""
    def run(g, u):
        g.glClipControl(g.GL_UPPER_LEFT, g.GL_NEGATIVE_ONE_TO_ONE)
        return scene(g, u, lambda x, y, ww, hh: (x, h - y - hh, ww, hh))
    return mesa.render(run, w, h)[0][::-1]


def ours(scene, flip_y, w=W, h=H):
    with glcompat.create_context(w, h, flip_y=flip_y) as ctx:
        value = scene(gl, glu, _same)
        return ctx.read_pixels(), value


def texels_on_pixel_centres(g, u, rect):
    """The Red Book's texture environments: a 16 x 16 nearest-filtered checker over a 70 x 50 quad,
    so that s, t = 0.25, 0.75 fall on pixel centres."""
    ortho(g, W, H)
    texels = np.zeros((16, 16, 4), np.uint8)
    y, x = np.mgrid[0:16, 0:16]
    texels[((x // 4 + y // 4) % 2) == 1] = (255, 220, 40, 230)
    texels[((x // 4 + y // 4) % 2) == 0] = (40, 90, 250, 90)
    g.glBindTexture(g.GL_TEXTURE_2D, g.glGenTextures(1))
    for pname in (g.GL_TEXTURE_MIN_FILTER, g.GL_TEXTURE_MAG_FILTER):
        g.glTexParameteri(g.GL_TEXTURE_2D, pname, g.GL_NEAREST)
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA, 16, 16, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, texels)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
    g.glBegin(g.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        g.glTexCoord2f(s, t)
        g.glVertex2f(5 + 70 * s, 5 + 50 * t)
    g.glEnd()


def rasterized_geometry(g, u, rect):
    """Culled faces of both windings, two-sided lighting, wide and stippled lines, points, a
    scissored clear and a second viewport."""
    g.glScissor(*rect(10, 6, 50, 30))
    g.glEnable(g.GL_SCISSOR_TEST)
    g.glClearColor(0.2, 0.3, 0.4, 1.0)
    g.glClear(g.GL_COLOR_BUFFER_BIT)
    g.glDisable(g.GL_SCISSOR_TEST)
    g.glViewport(*rect(0, 0, 60, 60))
    perspective(g, u)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, 1)
    g.glMaterialfv(g.GL_BACK, g.GL_DIFFUSE, (0.9, 0.2, 0.1, 1.0))
    sphere(g, 0.9, 12, 8)
    g.glDisable(g.GL_LIGHTING)
    g.glViewport(*rect(40, 20, 56, 60))
    ortho(g, 56, 60)
    g.glEnable(g.GL_CULL_FACE)
    for winding, x in ((g.GL_CCW, 4), (g.GL_CW, 30)):
        g.glFrontFace(winding)
        g.glColor3f(1.0, 0.5, 0.0)
        g.glBegin(g.GL_TRIANGLES)
        g.glVertex2f(x, 4); g.glVertex2f(x + 20, 4); g.glVertex2f(x + 10, 24.5)
        g.glVertex2f(x, 28); g.glVertex2f(x + 10, 48.5); g.glVertex2f(x + 20, 28)
        g.glEnd()
    g.glDisable(g.GL_CULL_FACE)
    g.glLineWidth(3.0)
    g.glColor3f(0.0, 1.0, 0.5)
    g.glBegin(g.GL_LINES)
    g.glVertex2f(2, 55); g.glVertex2f(50, 41.5)
    g.glEnd()
    g.glLineWidth(1.0)
    g.glEnable(g.GL_LINE_STIPPLE)
    g.glLineStipple(2, 0x33F5)
    g.glBegin(g.GL_LINE_STRIP)
    g.glVertex2f(3, 2); g.glVertex2f(53, 20); g.glVertex2f(20, 58)
    g.glEnd()
    g.glDisable(g.GL_LINE_STIPPLE)
    g.glPointSize(3.0)
    g.glBegin(g.GL_POINTS)
    for i in range(6):
        g.glVertex2f(5 + 8.5 * i, 35 + 2 * i)
    g.glEnd()
    g.glViewport(*rect(0, 0, W, H))
    ortho(g, W, H)
    g.glScissor(*rect(60, 10, 30, 20))   # points on and around a scissor box's edges, of 1 and 2 pixels
    g.glEnable(g.GL_SCISSOR_TEST)
    for size, x in ((1.0, 62.5), (2.0, 70.0)):
        g.glPointSize(size)
        g.glBegin(g.GL_POINTS)
        for y in range(6, 34):
            g.glVertex2f(x + (y % 3), y + 0.5)
        g.glEnd()
    g.glDisable(g.GL_SCISSOR_TEST)


def test_texels_on_pixel_centres_round_as_in_mesas_window(mesa):
    window = mesa_window(mesa, texels_on_pixel_centres)
    flipped, _ = ours(texels_on_pixel_centres, True)
    upright, _ = ours(texels_on_pixel_centres, False)
    assert agreement(flipped, window) == (1.0, 0)
    # the case matters: drawn bottom row first, the texels on pixel centres go the other way
    assert agreement(upright, window)[0] < 0.99


def test_geometry_rasterizes_as_in_mesas_window(mesa):
    window = mesa_window(mesa, rasterized_geometry)
    flipped, _ = ours(rasterized_geometry, True)
    # the same rasterizer on both sides, oriented alike: every pixel equal (a few pixels of a
    # scissored point row are what a wrong orientation costs, far below the differential bar)
    assert agreement(flipped, window) == (1.0, 0)


def pixel_operations(g, u, rect):
    """Clears, pixel rectangles, bitmaps, copies and reads by window position; returns the reads."""
    ortho(g, W, H)
    g.glClearColor(0.1, 0.1, 0.1, 1.0)
    g.glClearStencil(0)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT | g.GL_STENCIL_BUFFER_BIT)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glEnable(g.GL_STENCIL_TEST)
    g.glStencilFunc(g.GL_ALWAYS, 5, 0xFF)
    g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_REPLACE)
    g.glColor3f(0.8, 0.3, 0.2)
    g.glBegin(g.GL_QUADS)
    g.glVertex3f(4, 50, 0.5); g.glVertex3f(40, 50, 0.5); g.glVertex3f(40, 76, -0.25); g.glVertex3f(4, 76, -0.25)
    g.glEnd()
    g.glDisable(g.GL_STENCIL_TEST)
    g.glDisable(g.GL_DEPTH_TEST)
    image = (np.arange(12 * 20 * 4).reshape(12, 20, 4) * 7 % 256).astype(np.uint8)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glRasterPos2i(50, 3)
    g.glDrawPixels(20, 12, g.GL_RGBA, g.GL_UNSIGNED_BYTE, image)
    g.glColor3f(1.0, 1.0, 0.0)
    g.glRasterPos2i(76, 30)
    g.glBitmap(16, 8, 0, 0, 0, 0, bytes([0xF0, 0x3C] * 8))
    g.glRasterPos2i(60, 40)
    g.glCopyPixels(50, 3, 20, 12, g.GL_COLOR)
    g.glBindTexture(g.GL_TEXTURE_2D, g.glGenTextures(1))
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_NEAREST)
    g.glCopyTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA, 48, 0, 32, 16, 0)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glColor3f(1, 1, 1)
    g.glBegin(g.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        g.glTexCoord2f(s, t)
        g.glVertex2f(4 + 32 * s, 8 + 16 * t)
    g.glEnd()
    g.glDisable(g.GL_TEXTURE_2D)
    g.glScissor(*rect(0, 30, 48, 20))
    g.glEnable(g.GL_SCISSOR_TEST)
    g.glAccum(g.GL_LOAD, 0.5)
    g.glAccum(g.GL_RETURN, 1.0)
    g.glScissor(*rect(52, 6, 14, 30))   # pixel rectangles and bitmaps (drawn as points) through a scissor box
    g.glRasterPos2i(48, 2)
    g.glDrawPixels(20, 12, g.GL_RGBA, g.GL_UNSIGNED_BYTE, image[::-1].copy())
    g.glRasterPos2i(50, 30)
    g.glBitmap(16, 8, 0, 0, 0, 0, bytes([0xFF, 0xFF] * 8))
    g.glRasterPos2i(56, 20)
    g.glCopyPixels(4, 50, 20, 20, g.GL_COLOR)
    g.glDisable(g.GL_SCISSOR_TEST)
    reads = [_array(g.glReadPixels(3, 45, 40, 33, fmt, kind))
             for fmt, kind in ((g.GL_RGBA, g.GL_UNSIGNED_BYTE), (g.GL_DEPTH_COMPONENT, g.GL_FLOAT),
                               (g.GL_STENCIL_INDEX, g.GL_UNSIGNED_BYTE))]
    reads.append(_array(g.glReadPixels(-5, -4, 30, 20, g.GL_RGB, g.GL_UNSIGNED_BYTE)))
    return reads


def test_pixel_operations_keep_gl_window_coordinates():
    flipped, flipped_reads = ours(pixel_operations, True)
    upright, upright_reads = ours(pixel_operations, False)
    assert agreement(flipped, upright) == (1.0, 0)
    colour, depth, stencil, outside = zip(flipped_reads, upright_reads)
    for a, b in (colour, stencil, outside):
        np.testing.assert_array_equal(a, b)
    # a sloped quad's depth is interpolated along the stored rows: the rounding differs by a few
    # steps of the 24-bit depth buffer (2^-24 each), as between Mesa's window and its framebuffer objects
    np.testing.assert_allclose(*depth, rtol=0, atol=8 * 2.0 ** -24)
    assert np.ptp(depth[0]) > 0.1
    assert len(np.unique(flipped_reads[2])) == 2   # the stencilled quad is in the read, and is not all of it


FRAGCOORD_VS = "void main() { gl_Position = ftransform(); }"
FRAGCOORD_FS = "void main() { gl_FragColor = vec4(gl_FragCoord.x / 96.0, gl_FragCoord.y / 80.0, 0.0, 1.0); }"


def fragcoord_program(g, u, rect):
    from glcompat.glsl_shaders import compileProgram, compileShader

    ortho(g, W, H)
    program = compileProgram(compileShader(FRAGCOORD_VS, c.GL_VERTEX_SHADER),
                             compileShader(FRAGCOORD_FS, c.GL_FRAGMENT_SHADER))
    g.glUseProgram(program)
    g.glRecti(0, 0, W, H)
    g.glUseProgram(0)


def test_gl_fragcoord_counts_from_the_bottom():
    flipped, _ = ours(fragcoord_program, True)
    upright, _ = ours(fragcoord_program, False)
    assert agreement(flipped, upright) == (1.0, 0)
    assert flipped[-1, 0, 1] < 4 and flipped[0, 0, 1] > 250   # the bottom row (last in the image) is y 0


DEPTH_AS_RED = """#version 330
uniform sampler2D depth;
out vec4 color;
void main() { color = vec4(texelFetch(depth, ivec2(gl_FragCoord.xy), 0).r, gl_FragCoord.y / 80.0, 0.0, 1.0); }
"""


def test_a_custom_pass_sees_gl_orientation_and_the_context_draws_on():
    def scene(ctx):
        ortho(gl, W, H)
        gl.glEnable(c.GL_DEPTH_TEST)
        gl.glBegin(c.GL_TRIANGLES)
        gl.glVertex3f(0, 0, 0.5); gl.glVertex3f(90, 0, 0.5); gl.glVertex3f(0, 60, -0.5)
        gl.glEnd()
        with ctx.custom_pass() as p:
            prog = p.mgl.program(vertex_shader="#version 330\nin vec2 pos;\nvoid main() { gl_Position = vec4(pos, 0, 1); }",
                                 fragment_shader=DEPTH_AS_RED)
            vbo = p.mgl.buffer(np.array([-1, -1, 3, -1, -1, 3], "f4").tobytes())
            p.depth_texture().use(2)
            prog["depth"] = 2
            p.mgl.disable(p.mgl.DEPTH_TEST)
            p.mgl.vertex_array(prog, [(vbo, "2f", "pos")]).render()
        gl.glColor3f(0.0, 0.0, 1.0)
        gl.glDisable(c.GL_DEPTH_TEST)
        gl.glRecti(70, 50, 90, 75)   # after the pass, drawn where GL says
        return ctx.read_pixels()

    images = []
    for flip_y in (True, False):
        with glcompat.create_context(W, H, flip_y=flip_y) as ctx:
            images.append(scene(ctx))
            assert ctx.rows_flipped == flip_y
    assert agreement(*images) == (1.0, 0)
    # at (2, 2) the triangle's depth, 0.25 (red 64) near its corner; at (85, 40) the cleared 1.0
    image = images[0].astype(int)
    assert 55 < image[H - 1 - 2, 2, 0] < 80 and image[H - 1 - 40, 85, 0] == 255
    assert abs(image[H - 1 - 2, 2, 1] - 2.5 / 80 * 255) <= 1 and image[H - 1 - 60, 80, 2] == 255


@pytest.mark.parametrize("size", [(W, H), (31, 17)])
def test_resize_and_read_pixels_of_a_flipped_context(size):
    with glcompat.create_context(8, 8, flip_y=True) as ctx:
        ctx.resize(*size)
        gl.glViewport(0, 0, *size)
        ortho(gl, *size)
        gl.glColor3f(1, 0, 0)
        gl.glRecti(0, 0, size[0], 3)   # the bottom three rows
        img = ctx.read_pixels()
        row = _array(gl.glReadPixels(0, 0, size[0], 1, c.GL_RGB, c.GL_UNSIGNED_BYTE)).reshape(-1, 3)
    assert (img[-3:, :, 0] == 255).all() and (img[:-3, :, 0] == 0).all()
    assert (row[:, 0] == 255).all()


GLSL_CASES = {
    # (vertex shader, fragment shader, what is drawn): each reads window coordinates a way of its own
    "gl_PointCoord": ("void main() { gl_Position = ftransform(); }",
                      "void main() { gl_FragColor = vec4(gl_PointCoord, 0.0, 1.0); }", "point"),
    "dFdy": ("varying float y; void main() { y = gl_Vertex.y / 80.0; gl_Position = ftransform(); }",
             "varying float y; void main() { gl_FragColor = vec4(0.5 + 10.0 * dFdy(y), 0.5 - 10.0 * dFdy(y), 0.0, 1.0); }",
             "quad"),
    "gl_FragCoord as written (3.30)": (
        "#version 330 core\nin vec4 position;\nuniform mat4 mvp;\nvoid main() { gl_Position = mvp * position; }",
        "#version 330 core\nout vec4 colour;\nvoid main() { colour = vec4(gl_FragCoord.xy / vec2(96.0, 80.0), 0.0, 1.0); }",
        "core"),
    "origin_upper_left redeclared (3.30)": (
        "#version 330 core\nin vec4 position;\nuniform mat4 mvp;\nvoid main() { gl_Position = mvp * position; }",
        "#version 330 core\nlayout(origin_upper_left) in vec4 gl_FragCoord;\nout vec4 colour;\n"
        "void main() { colour = vec4(gl_FragCoord.xy / vec2(96.0, 80.0), 0.0, 1.0); }", "core"),
    "pixel_center_integer redeclared (3.30)": (
        "#version 330 core\nin vec4 position;\nuniform mat4 mvp;\nvoid main() { gl_Position = mvp * position; }",
        "#version 330 core\nlayout(pixel_center_integer) in vec4 gl_FragCoord;\nout vec4 colour;\n"
        "void main() { colour = vec4(fract(gl_FragCoord.xy / 8.0), gl_FragCoord.y / 80.0, 1.0); }", "core"),
}


@pytest.mark.parametrize("case", sorted(GLSL_CASES))
def test_glsl_programs_see_gl_window_coordinates(case):
    from glcompat.glsl_shaders import compileProgram, compileShader

    vs, fs, what = GLSL_CASES[case]
    images = []
    for flip_y in (True, False):
        with glcompat.create_context(W, H, flip_y=flip_y) as ctx:
            ortho(gl, W, H)
            program = compileProgram(compileShader(vs, c.GL_VERTEX_SHADER), compileShader(fs, c.GL_FRAGMENT_SHADER))
            gl.glUseProgram(program)
            if what == "point":
                gl.glPointSize(16.0)
                gl.glBegin(c.GL_POINTS)
                gl.glVertex2f(30.0, 40.0)
                gl.glEnd()
            elif what == "quad":
                gl.glRecti(0, 0, W, H)
            else:   # generic attribute 0 and a matrix uniform: the program's own inputs
                gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "mvp"), 1, c.GL_FALSE,
                                      np.array([[2 / W, 0, 0, 0], [0, 2 / H, 0, 0], [0, 0, 1, 0], [-1, -1, 0, 1]], np.float32))
                location = gl.glGetAttribLocation(program, "position")
                gl.glEnableVertexAttribArray(location)
                gl.glVertexAttribPointer(location, 2, c.GL_FLOAT, c.GL_FALSE, 0,
                                         np.array([(0, 0), (W, 0), (W, H), (0, 0), (W, H), (0, H)], np.float32))
                gl.glDrawArrays(c.GL_TRIANGLES, 0, 6)
            assert gl.glGetError() == c.GL_NO_ERROR
            images.append(ctx.read_pixels())
    assert agreement(*images) == (1.0, 0)
    if case == "dFdy":   # y grows up the window: dFdy > 0, red over green everywhere
        assert (images[0][..., 0].astype(int) > images[0][..., 1].astype(int) + 40).all()
    else:
        drawn = images[0][..., :3].reshape(-1, 3)
        assert len(np.unique(drawn, axis=0)) > 2, "the case draws too little to tell the orientations apart"


@pytest.mark.parametrize("flip_y", [True, False])
def test_turning_the_rows_twice_leaves_the_scissor_applied(flip_y):
    """Context.flip_rows blits with the scissor test off: the next draw applies it again."""
    with glcompat.create_context(32, 32, flip_y=flip_y) as ctx:
        ortho(gl, 32, 32)
        gl.glScissor(4, 4, 8, 8)
        gl.glEnable(c.GL_SCISSOR_TEST)
        gl.glRecti(0, 0, 2, 2)   # (outside the box: nothing)
        ctx.flush()
        ctx.flip_rows()
        ctx.flip_rows()
        gl.glColor3f(1, 1, 1)
        gl.glRecti(0, 0, 32, 32)
        drawn = ctx.read_pixels()[..., 0] > 0
    assert drawn.sum() == 64 and drawn[32 - 12:32 - 4, 4:12].all()
