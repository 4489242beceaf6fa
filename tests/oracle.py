"""Mesa's real fixed-function pipeline, the reference glcompat is tested against: PyOpenGL on a
surfaceless EGL compatibility-profile context, drawing into an RGBA8 + depth24/stencil8 framebuffer
object.  Needs the test extra (PyOpenGL).  The benchmark (glcompat.bench) sets up the same context
for its baseline without the read-back."""
import os

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
os.environ.setdefault("EGL_PLATFORM", "surfaceless")

import numpy as np  # noqa: E402
from OpenGL import EGL  # noqa: E402
from OpenGL import GL, GLU  # noqa: E402

from glcompat.bench import MesaBaseline  # noqa: E402


class MesaOracle(MesaBaseline):
    """The benchmark's baseline display and config (glcompat.bench.MesaBaseline), with sessions that
    read the image back."""

    def __init__(self):
        super().__init__(EGL, GL)

    def render(self, scene, width, height):
        """Run ``scene(GL, GLU)`` on a fresh compatibility context; the image top row first."""
        with self.session(width, height) as result:
            result.value = scene(GL, GLU)
        return result.image, result.value

    def session(self, width, height):
        """A context manager: a fresh compatibility context with its framebuffer, current inside
        the block; afterwards ``.image`` holds the framebuffer (top row first)."""
        return _Session(self, width, height)


class _Session:
    def __init__(self, oracle, width, height):
        self.oracle, self.width, self.height = oracle, width, height
        self.image = self.value = None

    def __enter__(self):
        o = self.oracle
        self.ctx = EGL.eglCreateContext(o.display, o.config, EGL.EGL_NO_CONTEXT, None)
        EGL.eglMakeCurrent(o.display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, self.ctx)
        width, height = self.width, self.height
        version = GL.glGetString(GL.GL_VERSION)
        if b"Compatibility" not in version and version.startswith(b"3"):
            raise RuntimeError(f"the oracle needs a compatibility profile, got {version!r}")
        fbo = GL.glGenFramebuffers(1)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
        rbs = GL.glGenRenderbuffers(2)
        for rb, fmt, att in zip(rbs, (GL.GL_RGBA8, GL.GL_DEPTH24_STENCIL8),
                                (GL.GL_COLOR_ATTACHMENT0, GL.GL_DEPTH_STENCIL_ATTACHMENT)):
            GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
            GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, fmt, width, height)
            GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, att, GL.GL_RENDERBUFFER, rb)
        GL.glViewport(0, 0, width, height)
        GL.glScissor(0, 0, width, height)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
        self.fbo, self.rbs = fbo, rbs
        return self

    def __exit__(self, *exc):
        o = self.oracle
        try:
            if exc[0] is None:
                GL.glFinish()
                data = GL.glReadPixels(0, 0, self.width, self.height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
                self.image = np.frombuffer(data, np.uint8).reshape(self.height, self.width, 4)[::-1].copy()
            GL.glDeleteFramebuffers(1, [self.fbo])
            GL.glDeleteRenderbuffers(2, self.rbs)
        finally:
            EGL.eglMakeCurrent(o.display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT)
            EGL.eglDestroyContext(o.display, self.ctx)


def agreement(a, b, tol=1):
    """(fraction of pixels whose every channel is within ``tol``, largest channel difference)."""
    diff = np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=2)
    return float((diff <= tol).mean()), int(diff.max())


def glcompat_error(call):
    """The GL error code ``call(glcompat.gl)`` records, with error checking off (as in C)."""
    import glcompat
    import glcompat.gl as cgl

    glcompat.ERROR_CHECKING = False
    try:
        cgl.glGetError()
        call(cgl)
        return cgl.glGetError()
    finally:
        glcompat.ERROR_CHECKING = True


def mesa_error(mesa, call):
    """The GL error code ``call(GL)`` leaves on Mesa (PyOpenGL raises it as a GLError, or it stays
    for glGetError)."""
    import OpenGL.error

    def scene(g, u):
        try:
            call(g)
        except OpenGL.error.GLError as error:
            return error.err
        return g.glGetError()
    return mesa.render(scene, 8, 8)[1]
