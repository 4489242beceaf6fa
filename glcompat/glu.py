"""``from glcompat.glu import *``: the GLU calls glcompat implements, computed in float64 as SGI's
libGLU does, and the GLU constants."""
import math

import numpy as np

from . import constants as c
from . import context as _context
from . import glu_mipmap as mip
from . import glu_quadrics as quad
from . import matrix as m
from . import pixels as px
from .errors import DESCRIPTIONS
from .glapi import transform as _t
from .glapi.common import finite_numbers
from .glapi.query import glGetDoublev, glGetIntegerv
from .glu_constants import *  # noqa: F401,F403
from .glu_nurbs import (gluBeginCurve, gluBeginSurface, gluBeginTrim, gluDeleteNurbsRenderer,  # noqa: F401
                        gluEndCurve, gluEndSurface, gluEndTrim, gluGetNurbsProperty, gluNewNurbsRenderer,
                        gluNurbsCallback, gluNurbsCurve, gluNurbsProperty, gluNurbsSurface, gluPwlCurve)
from .glu_tess import (gluBeginPolygon, gluDeleteTess, gluEndPolygon, gluGetTessProperty,  # noqa: F401
                       gluNewTess, gluNextContour, gluTessBeginContour, gluTessBeginPolygon, gluTessCallback,
                       gluTessEndContour, gluTessEndPolygon, gluTessNormal, gluTessProperty, gluTessVertex)


from .glapi.lists import compilable, replay_recorded  # noqa: E402


@compilable
def gluPerspective(fovy, aspect, zNear, zFar):
    ctx = _t._changing_matrix("gluPerspective")
    if ctx:
        mat = m.perspective(*finite_numbers(ctx, "gluPerspective", (fovy, aspect, zNear, zFar)))
        if mat is not None:
            _t._stack(ctx).mult(mat)


@compilable
def gluPickMatrix(x, y, delX, delY, viewport):
    """Restrict drawing to a delX x delY region about window point (x, y): libGLU's translation and
    scale, in float as it issues them (a non-positive size does nothing)."""
    if delX <= 0 or delY <= 0:
        return
    vx, vy, vw, vh = (int(v) for v in viewport)
    _t.glTranslatef((vw - 2 * (x - vx)) / delX, (vh - 2 * (y - vy)) / delY, 0)
    _t.glScalef(vw / delX, vh / delY, 1.0)


@compilable
def gluLookAt(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ):
    ctx = _t._changing_matrix("gluLookAt")   # a matrix call: recorded in a list, as libGLU's glMultMatrix
    if ctx:
        v = finite_numbers(ctx, "gluLookAt", (eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ))
        _t._stack(ctx).mult(m.look_at(v[0:3], v[3:6], v[6:9]))


@compilable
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
    100903: b"incompatible gl version", 100904: b"invalid operation",
}


def gluErrorString(error):
    """GL and GLU error codes in words (bytes, as PyOpenGL returns them)."""
    return DESCRIPTIONS.get(error) or GLU_ERRORS.get(error)


def gluGetString(name):
    return {100800: b"1.3", 100801: b"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess"}.get(name)




# --- mipmaps and scaling (SGI's algorithms, see glu_mipmap) ------------------------------------------------

def gluScaleImage(format, widthin, heightin, typein, datain, widthout, heightout, typeout, dataout):
    """Scale ``datain`` into the writable buffer ``dataout`` (a numpy array or ctypes array, as in
    PyOpenGL); returns 0 or a GLU error code.  The GL_UNPACK_* state applies to the input."""
    ctx = _context.current()
    code, out = mip.scale_image(format, int(widthin), int(heightin), typein, datain, int(widthout),
                                int(heightout), typeout, ctx.unpack)
    if code == 0 and out:
        view = memoryview(dataout).cast("B")
        if view.nbytes < len(out):
            raise ValueError(f"gluScaleImage: dataout holds {view.nbytes} bytes, the image needs {len(out)}")
        view[: len(out)] = out
    return code


def _mipmap_args(format, type):
    if format not in px.FORMAT_LAYOUT or type not in px.TYPE_DTYPES:
        return mip.GLU_INVALID_ENUM
    return 0


def _unpacked(ctx, data, width, height, format, type):
    unpack = ctx.unpack
    raw = px.as_buffer(data, type)
    *_, needed = px.layout(unpack, width, height, 1, format, type)
    if len(raw) < needed:
        raise ValueError(f"the data holds {len(raw)} bytes, a {width} x {height} image needs {needed}")
    return px.unpack_image(raw, unpack, width, height, 1, format, type)[0]


def _upload_levels(ctx, upload, levels, format, type):
    """Give each level to GL tightly packed, the caller's pixel-store state restored afterwards."""
    saved = ctx.unpack
    ctx.unpack = px.UnpackState()
    ctx.unpack.alignment = 1
    try:
        for level, image in enumerate(levels):
            upload(level, image)
    finally:
        ctx.unpack = saved


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data):
    """Every mipmap level of ``data`` (scaled to libGLU's nearest powers of two first); 0 or a
    GLU error code, as libGLU returns."""
    from .glapi.texture import glTexImage2D

    code = _mipmap_args(format, type)
    if code:
        return code
    if width < 1 or height < 1:
        return mip.GLU_INVALID_VALUE
    ctx = _context.current()
    levels = mip.mipmap_levels_2d(_unpacked(ctx, data, int(width), int(height), format, type), int(width), int(height))
    _upload_levels(ctx, lambda lvl, img: glTexImage2D(target, lvl, internalFormat, img.shape[1], img.shape[0], 0,
                                                      format, type, img), levels, format, type)
    return 0


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data):
    from .glapi.texture import glTexImage1D

    code = _mipmap_args(format, type)
    if code:
        return code
    if width < 1:
        return mip.GLU_INVALID_VALUE
    ctx = _context.current()
    components = _unpacked(ctx, data, int(width), 1, format, type)
    levels = mip.mipmap_levels_1d(components, type, int(width))
    _upload_levels(ctx, lambda lvl, img: glTexImage1D(target, lvl, internalFormat, img.shape[1], 0, format,
                                                      c.GL_UNSIGNED_SHORT, img), levels, format, type)
    return 0


# --- quadrics (SGI's quad.c, see glu_quadrics) -------------------------------------------------------------

def gluNewQuadric():
    return quad.Quadric()


def gluDeleteQuadric(quadric):
    pass  # a Python object: nothing to free


def _quadric_enum(name, quadric, value, allowed, field):
    if value not in allowed:
        return quadric.error(quad.GLU_INVALID_ENUM)
    setattr(quadric, field, int(value))


def gluQuadricNormals(quadric, normals):
    _quadric_enum("gluQuadricNormals", quadric, normals, (quad.GLU_SMOOTH, quad.GLU_FLAT, quad.GLU_NONE), "normals")


def gluQuadricDrawStyle(quadric, draw):
    _quadric_enum("gluQuadricDrawStyle", quadric, draw,
                  (quad.GLU_POINT, quad.GLU_LINE, quad.GLU_FILL, quad.GLU_SILHOUETTE), "draw_style")


def gluQuadricOrientation(quadric, orientation):
    _quadric_enum("gluQuadricOrientation", quadric, orientation, (quad.GLU_OUTSIDE, quad.GLU_INSIDE), "orientation")


def gluQuadricTexture(quadric, texture):
    quadric.texture = bool(texture)


def gluQuadricCallback(quadric, which, callback):
    if which == quad.GLU_ERROR:
        quadric.error_callback = callback


def _quadric(draw, quadric, *args):
    """``draw(quadric, *args)``, recorded at the first call with these arguments and settings and
    replayed after (glapi.lists.replay_recorded): the same primitives without Python per vertex."""
    ctx = _context.current()
    if not all(math.isfinite(a) for a in args) or not quad.valid(draw, *args):
        return draw(quadric, *args)   # (an error goes to the callback from here, not from a recording)
    key = (draw.__name__, *args, quadric.normals, quadric.texture, quadric.orientation, quadric.draw_style)
    replay_recorded(ctx, key, lambda: draw(quadric, *args))


def gluSphere(quadric, radius, slices, stacks):
    _quadric(quad.sphere, quadric, float(radius), int(slices), int(stacks))


def gluCylinder(quadric, base, top, height, slices, stacks):
    _quadric(quad.cylinder, quadric, float(base), float(top), float(height), int(slices), int(stacks))


def gluDisk(quadric, inner, outer, slices, loops):
    _quadric(quad.partial_disk, quadric, float(inner), float(outer), int(slices), int(loops), 0.0, 360.0)


def gluPartialDisk(quadric, inner, outer, slices, loops, start, sweep):
    _quadric(quad.partial_disk, quadric, float(inner), float(outer), int(slices), int(loops), float(start),
             float(sweep))

__all__ = [n for n in globals() if n.startswith(("glu", "GLU_"))]


def __getattr__(name):
    """The chapter's gluBuild2Dmipmaps: see glcompat.errata."""
    import sys

    from . import errata

    return errata.module_getattr(sys.modules[__name__], name)
