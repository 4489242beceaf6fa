"""PyOpenGL's polymorphic and typed conveniences (glcompat.glapi.typed, the typed pointer setters of
glapi.arrays) and the stubs of what glcompat does not emulate, against PyOpenGL on Mesa."""
import numpy as np
import pytest

import glcompat
from glcompat import gl


def test_typed_and_polymorphic_calls_draw_what_pyopengl_draws(differential):
    """The same scene through glTexImage2Dub (the array's first axis is its width, as PyOpenGL takes
    it), glVertexPointeri / glColorPointerub, glDrawElementsus and glColor / glVertex / glRotate."""
    image = np.random.default_rng(4).integers(0, 256, (8, 4, 3)).astype(np.uint8)   # width 8, height 4

    def scene(g, u):
        g.glMatrixMode(g.GL_PROJECTION)
        g.glOrtho(-4, 4, -4, 4, -1, 1)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        tex = g.glGenTextures(1)
        g.glBindTexture(g.GL_TEXTURE_2D, tex)
        g.glTexImage2Dub(g.GL_TEXTURE_2D, 0, g.GL_RGB, 0, g.GL_RGB, image)
        for pname in (g.GL_TEXTURE_MIN_FILTER, g.GL_TEXTURE_MAG_FILTER):
            g.glTexParameteri(g.GL_TEXTURE_2D, pname, g.GL_NEAREST)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glBegin(g.GL_QUADS)
        for s, t, x, y in ((0, 0, -3.7, 0.3), (1, 0, 3.7, 0.3), (1, 1, 3.7, 3.7), (0, 1, -3.7, 3.7)):
            g.glTexCoord2f(s, t)
            g.glVertex(x, y)
        g.glEnd()
        g.glDisable(g.GL_TEXTURE_2D)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_COLOR_ARRAY)
        g.glVertexPointeri([[-3, -3], [0, -1], [-1, 0], [2, -3], [3, -1]])
        g.glColorPointerub([[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 0], [0, 255, 255]])
        g.glDrawElementsus(g.GL_TRIANGLES, [0, 1, 2, 1, 3, 4])
        g.glDisableClientState(g.GL_COLOR_ARRAY)
        g.glDisableClientState(g.GL_VERTEX_ARRAY)
        g.glColor(0.9, 0.5, 0.1)
        g.glRotate(20, 0, 0, 1)
        g.glBegin(g.GL_TRIANGLES)
        g.glVertex((1.0, -0.2))
        g.glVertex(3.5, -0.2, 0.0)
        g.glVertex(2.5, 0.1, 0.0, 1.0)
        g.glEnd()
    differential(scene)


def test_glreadpixelsd_is_an_invalid_enum_as_on_mesa(mesa):
    """GL has no GL_DOUBLE pixels to read: PyOpenGL's glReadPixelsd fails on Mesa, and so does ours."""
    from OpenGL.error import GLError

    with pytest.raises(GLError):
        mesa.render(lambda g, u: g.glReadPixelsd(0, 0, 2, 2, g.GL_RGB), 8, 8)
    with glcompat.create_context(8, 8), pytest.raises(glcompat.GLError, match="invalid enum"):
        gl.glReadPixelsd(0, 0, 2, 2, gl.GL_RGB)


@pytest.mark.parametrize("suffix", ["f", "ub", "us", "b"])
def test_typed_reads_are_pyopengls(mesa, suffix):
    """glReadPixels{suffix} and glGetTexImage{suffix} return what PyOpenGL returns on Mesa (values
    within one step of the type: both convert 8-bit colours)."""
    def scene(g, u):
        g.glClearColor(0.2, 0.4, 0.6, 1.0)
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glPixelStorei(g.GL_PACK_ALIGNMENT, 1)
        g.glBindTexture(g.GL_TEXTURE_2D, g.glGenTextures(1))
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 2, 2, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, bytes(range(0, 240, 20)))
        return (getattr(g, "glReadPixels" + suffix)(0, 0, 3, 2, g.GL_RGB),
                getattr(g, "glGetTexImage" + suffix)(g.GL_TEXTURE_2D, 0, g.GL_RGB))
    _, (mesa_read, mesa_tex) = mesa.render(scene, 8, 8)
    with glcompat.create_context(8, 8):
        ours_read, ours_tex = scene(gl, glcompat.glu)
    for ours, theirs in ((ours_read, mesa_read), (ours_tex, mesa_tex)):
        if isinstance(theirs, bytes):
            assert ours == theirs
            continue
        theirs = np.asarray(theirs)
        assert np.asarray(ours).shape == theirs.shape and np.asarray(ours).dtype == theirs.dtype
        step = 1.0 if theirs.dtype.kind in "iu" else 1e-6
        assert np.abs(np.asarray(ours, float) - theirs).max() <= step


def test_stubs_are_false_and_name_their_feature():
    assert not gl.glBindFramebuffer and not gl.glSecondaryColor3f and not gl.glGetPolygonStippleub and gl.glBegin and gl.glTexImage2Dub
    with pytest.raises(NotImplementedError, match=r"glBindFramebuffer is not emulated by glcompat \(GL 3.0 core"):
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    with pytest.raises(glcompat.errors.NullFunctionError, match=r"glGetPolygonStippleub is not emulated yet .*stipple"):
        gl.glGetPolygonStippleub()


def test_a_call_without_a_context_raises_no_context():
    with pytest.raises(glcompat.errors.NoContext, match="no current glcompat context"):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    with pytest.raises(glcompat.ContextError):
        gl.glVertex3f(0, 0, 0)
