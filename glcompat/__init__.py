"""glcompat: the OpenGL 1.x fixed-function pipeline on a modern core-profile context (moderngl).

    import glcompat
    from glcompat.gl import *
    ctx = glcompat.create_context(256, 256)      # headless: EGL, else OSMesa
    glBegin(GL_TRIANGLES); ...; glEnd()
    ctx.save("out.png")
"""
import os as _os

from .context import Context, create_context, current as current_context, make_current
from .errata import BookModeWarning, book_mode
from .errors import ContextError, GLError
from .state import LIGHTING_HINT, TEXGEN_HINT

# pyproject's package-dir installs the repository's top-level shaders/ and demos/ inside the package,
# as glcompat.shaders and glcompat.demos.  Where this is a source checkout's glcompat/ instead (as when
# `python -m glcompat` runs in the repository's root, whose glcompat/ comes before what pip installed),
# the two are found beside the package.
_root = _os.path.dirname(_os.path.dirname(_os.path.abspath(__file__)))
if (not _os.path.isdir(_os.path.join(__path__[0], "shaders"))
        and _os.path.isfile(_os.path.join(_root, "shaders", "__init__.py"))):
    __path__.append(_root)
del _root

__version__ = "0.1.0"

#: When True (the default, as in PyOpenGL) a failing GL call raises GLError; when False it only
#: records the error for glGetError, as in C.
ERROR_CHECKING = True

__all__ = ["Context", "ContextError", "GLError", "create_context", "current_context", "make_current",
           "ERROR_CHECKING", "LIGHTING_HINT", "TEXGEN_HINT", "book_mode", "BookModeWarning"]
