"""Resolve ``OpenGL``, ``OpenGL.GL`` and ``OpenGL.GLU`` to glcompat, so that a PyOpenGL program runs
unchanged.  ``install()`` must come before the program imports OpenGL."""
import sys
import types

from . import gl, glu


def install():
    """Make ``import OpenGL.GL`` (and ``from OpenGL.GL import *``) give glcompat's namespaces."""
    package = types.ModuleType("OpenGL")
    package.__path__ = []  # a package, so that ``import OpenGL.GL`` looks in sys.modules
    package.GL, package.GLU = gl, glu
    package.ERROR_CHECKING = True
    sys.modules.update({"OpenGL": package, "OpenGL.GL": gl, "OpenGL.GLU": glu})
    return package


def uninstall():
    for name in ("OpenGL", "OpenGL.GL", "OpenGL.GLU"):
        sys.modules.pop(name, None)
