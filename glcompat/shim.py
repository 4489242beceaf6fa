"""Resolve ``OpenGL``, ``OpenGL.GL``, ``OpenGL.GLU`` and ``OpenGL.GLUT`` to glcompat, so that a
PyOpenGL program runs unchanged.  ``install()`` must come before the program imports OpenGL."""
import sys
import types

from . import gl, glu, glut

NAMES = ("OpenGL", "OpenGL.GL", "OpenGL.GLU", "OpenGL.GLUT")


def install():
    """Make ``import OpenGL.GL`` (and ``from OpenGL.GL import *``) give glcompat's namespaces."""
    package = types.ModuleType("OpenGL")
    package.__path__ = []  # a package, so that ``import OpenGL.GL`` looks in sys.modules
    package.GL, package.GLU, package.GLUT = gl, glu, glut
    package.ERROR_CHECKING = True
    sys.modules.update({"OpenGL": package, "OpenGL.GL": gl, "OpenGL.GLU": glu, "OpenGL.GLUT": glut})
    return package


def uninstall():
    for name in NAMES:
        sys.modules.pop(name, None)
