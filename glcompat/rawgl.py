"""The GL entry points glcompat calls directly (those moderngl does not wrap), bound with ctypes
from the backend's loader.  Only plain state setters live here; objects stay moderngl's."""
import ctypes

_u, _i, _f, _d, _p = ctypes.c_uint, ctypes.c_int, ctypes.c_float, ctypes.c_double, ctypes.c_void_p
_b = ctypes.c_ubyte

SIGNATURES = {
    "glEnable": (None, _u), "glDisable": (None, _u),
    "glViewport": (None, _i, _i, _i, _i), "glScissor": (None, _i, _i, _i, _i),
    "glDepthRange": (None, _d, _d), "glDepthFunc": (None, _u), "glDepthMask": (None, _b),
    "glColorMask": (None, _b, _b, _b, _b), "glCullFace": (None, _u), "glFrontFace": (None, _u),
    "glLineWidth": (None, _f), "glPolygonOffset": (None, _f, _f),
    "glClearColor": (None, _f, _f, _f, _f), "glClearDepth": (None, _d), "glClearStencil": (None, _i),
    "glClear": (None, _u), "glReadPixels": (None, _i, _i, _i, _i, _u, _u, _p),
    "glPixelStorei": (None, _u, _i), "glFinish": (None,), "glFlush": (None,),
    "glGenFramebuffers": (None, _i, _p), "glBindFramebuffer": (None, _u, _u),
    "glDeleteFramebuffers": (None, _i, _p), "glGenRenderbuffers": (None, _i, _p),
    "glBindRenderbuffer": (None, _u, _u), "glDeleteRenderbuffers": (None, _i, _p),
    "glRenderbufferStorage": (None, _u, _u, _i, _i),
    "glFramebufferRenderbuffer": (None, _u, _u, _u, _u), "glFramebufferTexture2D": (None, _u, _u, _u, _u, _i), "glCheckFramebufferStatus": (_u, _u),
    "glStencilFunc": (None, _u, _i, _u), "glStencilOp": (None, _u, _u, _u), "glStencilMask": (None, _u),
    "glBlendFuncSeparate": (None, _u, _u, _u, _u), "glBlendEquationSeparate": (None, _u, _u),
    "glBlendColor": (None, _f, _f, _f, _f), "glLogicOp": (None, _u),
    "glGenTextures": (None, _i, _p), "glDeleteTextures": (None, _i, _p), "glBindTexture": (None, _u, _u),
    "glActiveTexture": (None, _u), "glIsEnabled": (_b, _u), "glBindSampler": (None, _u, _u),
    "glBindBuffer": (None, _u, _u), "glClipControl": (None, _u, _u), "glPointParameteri": (None, _u, _i),
    "glVertexAttrib4f": (None, _u, _f, _f, _f, _f), "glGetVertexAttribfv": (None, _u, _u, _p),
    "glBlitFramebuffer": (None, _i, _i, _i, _i, _i, _i, _i, _i, _u, _u),
    "glTexImage1D": (None, _u, _i, _i, _i, _i, _u, _u, _p),
    "glTexImage2D": (None, _u, _i, _i, _i, _i, _i, _u, _u, _p),
    "glTexImage3D": (None, _u, _i, _i, _i, _i, _i, _i, _u, _u, _p),
    "glTexSubImage1D": (None, _u, _i, _i, _i, _u, _u, _p),
    "glTexSubImage2D": (None, _u, _i, _i, _i, _i, _i, _u, _u, _p),
    "glTexSubImage3D": (None, _u, _i, _i, _i, _i, _i, _i, _i, _u, _u, _p),
    "glGetTexImage": (None, _u, _i, _u, _u, _p), "glGenerateMipmap": (None, _u), "glGetError": (_u,),
    "glTexParameteri": (None, _u, _u, _i), "glTexParameterf": (None, _u, _u, _f),
    "glTexParameterfv": (None, _u, _u, _p), "glTexParameteriv": (None, _u, _u, _p),
    "glIsTexture": (_b, _u), "glIsBuffer": (_b, _u), "glIsVertexArray": (_b, _u), "glIsProgram": (_b, _u),
    "glIsFramebuffer": (_b, _u), "glIsRenderbuffer": (_b, _u),
    # GLSL programs: compiling one stage for its log, and uniforms by location
    "glCreateShader": (_u, _u), "glShaderSource": (None, _u, _i, _p, _p), "glCompileShader": (None, _u),
    "glGetShaderiv": (None, _u, _u, _p), "glGetShaderInfoLog": (None, _u, _i, _p, _p), "glDeleteShader": (None, _u),
    "glGetUniformLocation": (_i, _u, ctypes.c_char_p),
    "glGetUniformfv": (None, _u, _i, _p), "glGetUniformiv": (None, _u, _i, _p),
    **{f"glProgramUniform{n}{t}v": (None, _u, _i, _i, _p) for n in (1, 2, 3, 4) for t in "fi"},
    **{f"glProgramUniformMatrix{n}fv": (None, _u, _i, _i, _b, _p) for n in (2, 3, 4)},
}


# GL 4.5 (ARB_clip_control): only contexts with flip_y need it; where the driver lacks it, None.
OPTIONAL = {"glClipControl"}


class RawGL:
    """Attribute access gives the bound C function: ``raw.glEnable(GL_DEPTH_TEST)``."""

    def __init__(self, loader):
        for name, (restype, *argtypes) in SIGNATURES.items():
            address = loader.load_opengl_function(name)
            if not address and name in OPTIONAL:
                setattr(self, name, None)
                continue
            if not address:
                raise RuntimeError(f"the GL driver has no {name}")
            setattr(self, name, ctypes.CFUNCTYPE(restype, *argtypes)(address))
