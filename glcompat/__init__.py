"""glcompat: the OpenGL 1.x fixed-function pipeline on a modern core-profile context (moderngl).

    import glcompat
    from glcompat.gl import *
    ctx = glcompat.create_context(256, 256)      # headless: EGL, else OSMesa
    glBegin(GL_TRIANGLES); ...; glEnd()
    ctx.save("out.png")
"""
from .context import Context, create_context, current as current_context, make_current
from .errata import BookModeWarning, book_mode
from .errors import ContextError, GLError
from .state import LIGHTING_HINT, TEXGEN_HINT

__version__ = "0.1.0"

#: When True (the default, as in PyOpenGL) a failing GL call raises GLError; when False it only
#: records the error for glGetError, as in C.
ERROR_CHECKING = True

__all__ = ["Context", "ContextError", "GLError", "create_context", "current_context", "make_current",
           "ERROR_CHECKING", "LIGHTING_HINT", "TEXGEN_HINT", "book_mode", "BookModeWarning"]
