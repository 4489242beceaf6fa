"""Mesa's real fixed-function pipeline as the test oracle: PyOpenGL on a surfaceless EGL
compatibility-profile context, drawing into an RGBA8 + depth24/stencil8 framebuffer object."""
import ctypes
import os

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
os.environ.setdefault("EGL_PLATFORM", "surfaceless")

import numpy as np  # noqa: E402
from OpenGL import EGL  # noqa: E402
from OpenGL import GL, GLU  # noqa: E402


class MesaOracle:
    def __init__(self):
        self.display = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
        if not EGL.eglInitialize(self.display, None, None):
            raise RuntimeError("eglInitialize failed")
        attrs = [EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
                 EGL.EGL_NONE]
        self.config = EGL.EGLConfig()
        n = EGL.EGLint()
        EGL.eglChooseConfig(self.display, (EGL.EGLint * len(attrs))(*attrs), ctypes.pointer(self.config), 1,
                            ctypes.pointer(n))
        EGL.eglBindAPI(EGL.EGL_OPENGL_API)

    def render(self, scene, width, height):
        """Run ``scene(GL, GLU)`` on a fresh compatibility context; the image top row first."""
        ctx = EGL.eglCreateContext(self.display, self.config, EGL.EGL_NO_CONTEXT, None)
        EGL.eglMakeCurrent(self.display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, ctx)
        try:
            version = GL.glGetString(GL.GL_VERSION)
            assert b"Compatibility" in version or not version.startswith(b"3"), version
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
            result = scene(GL, GLU)
            GL.glFinish()
            data = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
            image = np.frombuffer(data, np.uint8).reshape(height, width, 4)[::-1].copy()
            GL.glDeleteFramebuffers(1, [fbo])
            GL.glDeleteRenderbuffers(2, rbs)
            return image, result
        finally:
            EGL.eglMakeCurrent(self.display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT)
            EGL.eglDestroyContext(self.display, ctx)


def agreement(a, b, tol=1):
    """(fraction of pixels whose every channel is within ``tol``, largest channel difference)."""
    diff = np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=2)
    return float((diff <= tol).mean()), int(diff.max())
