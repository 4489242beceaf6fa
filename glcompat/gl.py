"""``from glcompat.gl import *``: the GL 1.x entry points glcompat emulates and every GL constant.

A call that glcompat does not emulate is still defined, and raises NotImplementedError naming
itself, so a program fails at the call that needs the missing feature and never draws something
else in silence.
"""
import ctypes
import sys

from .constants import *  # noqa: F401,F403  (every GL enumerant, as in PyOpenGL)
from .errors import GLError, unsupported
from .glapi.arrays import *  # noqa: F401,F403
from .glapi.fragment import *  # noqa: F401,F403
from .glapi.lists import *  # noqa: F401,F403
from .glapi.lighting import *  # noqa: F401,F403
from .glapi.query import *  # noqa: F401,F403
from .glapi.raster import *  # noqa: F401,F403
from .glapi.texenv import *  # noqa: F401,F403
from .glapi.texture import *  # noqa: F401,F403
from .glapi.transform import *  # noqa: F401,F403
from .glapi.vertex import *  # noqa: F401,F403

# Legacy features outside glcompat's scope: evaluators, selection and feedback, the accumulation
# buffer, colour-index mode, raster-position images and edge flags.
NOT_EMULATED = """
glMap1f glMap1d glMap2f glMap2d glMapGrid1f glMapGrid1d glMapGrid2f glMapGrid2d glEvalCoord1f
glEvalCoord1d glEvalCoord2f glEvalCoord2d glEvalCoord1fv glEvalCoord2fv glEvalMesh1 glEvalMesh2
glEvalPoint1 glEvalPoint2 glGetMapfv glGetMapdv glGetMapiv
glSelectBuffer glRenderMode glInitNames glLoadName glPushName glPopName glFeedbackBuffer glPassThrough
glAccum glClearAccum
glIndexi glIndexf glIndexd glIndexs glIndexub glClearIndex glIndexMask
glRasterPos2f glRasterPos2i glRasterPos2d glRasterPos3f glRasterPos3i glRasterPos3d glRasterPos4f
glWindowPos2f glWindowPos2i glWindowPos3f glWindowPos3i
glBitmap glDrawPixels glCopyPixels glPixelZoom glPixelTransferf glPixelTransferi glPixelMapfv
glPixelMapuiv glPixelMapusv glReadBuffer glDrawBuffer glEdgeFlag glEdgeFlagv
glPolygonStipple glGetPolygonStipple
""".split()

# Parts of GL 1.x that later glcompat features cover; until then they fail loudly.
NOT_EMULATED_YET = """
glMapBuffer glUnmapBuffer glPushClientAttrib glPopClientAttrib glSecondaryColor3f glSecondaryColorPointer
""".split()

for _name in NOT_EMULATED:
    globals()[_name] = unsupported(_name)
for _name in NOT_EMULATED_YET:
    globals().setdefault(_name, unsupported(_name, "is not emulated yet"))


def _wrap_for_lists():
    """Every call GL compiles into display lists records itself while one is being compiled."""
    from .glapi.lists import compilable, compiled_in_lists

    for name, value in list(globals().items()):
        if name.startswith("gl") and callable(value) and compiled_in_lists(name) \
                and getattr(value, "__module__", "").startswith("glcompat.glapi"):
            globals()[name] = compilable(value)


_wrap_for_lists()
del _name

# The C type names, as PyOpenGL exports them.
GLbyte, GLubyte, GLshort, GLushort = ctypes.c_byte, ctypes.c_ubyte, ctypes.c_short, ctypes.c_ushort
GLint, GLuint, GLsizei, GLenum, GLbitfield = ctypes.c_int, ctypes.c_uint, ctypes.c_int, ctypes.c_uint, ctypes.c_uint
GLfloat, GLdouble, GLclampf, GLclampd = ctypes.c_float, ctypes.c_double, ctypes.c_float, ctypes.c_double
GLboolean = ctypes.c_ubyte

__all__ = [n for n in globals() if n.startswith(("gl", "GL"))]


def __getattr__(name):
    """The chapter's misspelled names: an AttributeError saying the right one, or in book mode the
    right value (see glcompat.errata)."""
    from . import errata

    return errata.module_getattr(sys.modules[__name__], name)
