"""``from glcompat.glu import *``: the GLU calls glcompat implements, computed in float64 as SGI's
libGLU does, and the GLU constants."""
import numpy as np

from . import constants as c
from . import context as _context
from . import matrix as m
from .errors import DESCRIPTIONS, unsupported
from .glapi import transform as _t
from .glapi.common import changing, finite_numbers
from .glapi.query import glGetDoublev, glGetIntegerv
from .glu_constants import *  # noqa: F401,F403


def gluPerspective(fovy, aspect, zNear, zFar):
    ctx = changing("gluPerspective")
    if ctx:
        mat = m.perspective(*finite_numbers(ctx, "gluPerspective", (fovy, aspect, zNear, zFar)))
        if mat is not None:
            _t._stack(ctx).mult(mat)


def gluLookAt(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ):
    ctx = changing("gluLookAt")
    if ctx:
        v = finite_numbers(ctx, "gluLookAt", (eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ))
        _t._stack(ctx).mult(m.look_at(v[0:3], v[3:6], v[6:9]))


def gluOrtho2D(left, right, bottom, top):
    _t.glOrtho(left, right, bottom, top, -1.0, 1.0)


def _matrices(model, proj, view):
    model = m.from_gl(model if model is not None else glGetDoublev(c.GL_MODELVIEW_MATRIX))
    proj = m.from_gl(proj if proj is not None else glGetDoublev(c.GL_PROJECTION_MATRIX))
    view = np.asarray(view if view is not None else glGetIntegerv(c.GL_VIEWPORT), dtype=np.float64)
    if view.size != 4:
        raise ValueError(f"a viewport needs 4 values, got {view.size}")
    return model, proj, view


def gluProject(objX, objY, objZ, model=None, proj=None, view=None):
    """(winX, winY, winZ); ValueError where GLU fails (w == 0), as PyOpenGL raises."""
    result = m.project((float(objX), float(objY), float(objZ)), *_matrices(model, proj, view))
    if result is None:
        raise ValueError("Projection failed!")
    return tuple(float(v) for v in result)


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None):
    """(objX, objY, objZ); ValueError where the matrices are singular, as PyOpenGL raises."""
    result = m.unproject((float(winX), float(winY), float(winZ)), *_matrices(model, proj, view))
    if result is None:
        raise ValueError("Projection failed!")
    return result


GLU_ERRORS = {
    100900: b"invalid enumerant", 100901: b"invalid value", 100902: b"out of memory",
    100904: b"invalid operation",
}


def gluErrorString(error):
    """GL and GLU error codes in words (bytes, as PyOpenGL returns them)."""
    return DESCRIPTIONS.get(error) or GLU_ERRORS.get(error)


def gluGetString(name):
    return {100800: b"1.3", 100801: b"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess"}.get(name)


NOT_EMULATED = """
gluNewNurbsRenderer gluDeleteNurbsRenderer gluBeginSurface gluEndSurface gluNurbsSurface gluBeginCurve
gluEndCurve gluNurbsCurve gluNurbsProperty gluNewTess gluDeleteTess gluTessBeginPolygon
gluTessEndPolygon gluTessBeginContour gluTessEndContour gluTessVertex gluTessCallback gluTessProperty
gluPickMatrix
""".split()
NOT_EMULATED_YET = """
gluBuild1DMipmaps gluBuild2DMipmaps gluScaleImage gluNewQuadric gluDeleteQuadric gluQuadricNormals
gluQuadricTexture gluQuadricDrawStyle gluQuadricOrientation gluSphere gluCylinder gluDisk gluPartialDisk
""".split()
for _name in NOT_EMULATED:
    globals()[_name] = unsupported(_name)
for _name in NOT_EMULATED_YET:
    globals()[_name] = unsupported(_name, "is not emulated yet")
del _name

__all__ = [n for n in globals() if n.startswith(("glu", "GLU_"))]
