"""``from glcompat.gl import *``: the GL 1.x entry points glcompat emulates and every GL constant.

The namespace is made from the registry (glcompat.registry): every GL 1.0-2.1 function, with its
ARB/EXT aliases.  A call that glcompat does not emulate is still defined, and raises
NotImplementedError naming itself, so a program fails at the call that needs the missing feature and
never draws something else in silence.
"""
import ctypes
import sys

from .constants import *  # noqa: F401,F403  (every GL enumerant, as in PyOpenGL)
from .errors import GLError  # noqa: F401
from . import registry as _registry
from .glapi import accum, arrays, bitmap, evaluators, feedback, fragment, lighting, lists, pixelrect, pixeltransfer, \
    programs, query, raster, selection, texenv, texture, transform, typed, vertex


def _implementations():
    """name -> function of every GL entry point the glapi modules define."""
    out = {}
    for module in (accum, arrays, bitmap, evaluators, feedback, fragment, lists, lighting, pixelrect, pixeltransfer,
                   programs, query, raster, selection, texenv, texture, transform, vertex):
        for name in module.__all__:
            out[name] = getattr(module, name)
    return out


#: Every entry point's status, display-list behaviour, attribute group and glGet names.
REGISTRY = _registry.install(globals(), _implementations())
typed.install(globals())   # PyOpenGL's polymorphic and typed conveniences over the entry points
del accum, arrays, bitmap, evaluators, feedback, fragment, lighting, lists, pixelrect, pixeltransfer, programs, query, \
    raster, selection, texenv, texture, transform, typed, vertex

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
