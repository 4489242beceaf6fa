"""PyOpenGL's conveniences over GL's entry points: the polymorphic calls (glVertex, glColor,
glMaterial, glTexParameter ...) and the typed variants that take sizes and types from their arrays
(glTexImage2Dub, glDrawPixelsf, glReadPixelsf, glGetTexImagef, glDrawElementsus, glVertexPointeri
...), with PyOpenGL's argument lists -- an image array's first axis is its width, as PyOpenGL takes it.

They are not GL entry points, so the registry does not list them: ``install`` adds them to
glcompat.gl's namespace after the registry has filled it.  Each calls the namespace's own entry
point (so a display list records that one call), and where that entry point is a stub the variant
is a stub too, false and naming the feature.
"""
import numpy as np

from .. import constants as c

SUFFIX_TYPES = {"b": c.GL_BYTE, "d": c.GL_DOUBLE, "f": c.GL_FLOAT, "i": c.GL_INT, "s": c.GL_SHORT,
                "ub": c.GL_UNSIGNED_BYTE, "ui": c.GL_UNSIGNED_INT, "us": c.GL_UNSIGNED_SHORT}
DTYPES = {c.GL_BYTE: np.int8, c.GL_DOUBLE: np.float64, c.GL_FLOAT: np.float32, c.GL_INT: np.int32,
          c.GL_SHORT: np.int16, c.GL_UNSIGNED_BYTE: np.uint8, c.GL_UNSIGNED_INT: np.uint32,
          c.GL_UNSIGNED_SHORT: np.uint16}
IMAGE_SUFFIXES = ("b", "f", "i", "s", "ub", "ui", "us")
# name -> what PyOpenGL's GL namespace binds it to
ALIASES = {"glRotate": "glRotated", "glTranslate": "glTranslated", "glScale": "glScaled",
           "glLight": "glLightfv", "glTexCoord": "glTexCoord2d", "glNormal": "glNormal3d"}


def _by_count(ns, stem, suffix):
    """glVertex(x, y[, z[, w]]) or glVertex(sequence): glVertex{2,3,4}{suffix} by the count."""
    def call(*args):
        if len(args) == 1:
            args = tuple(args[0])
        if len(args) not in (2, 3, 4):
            raise TypeError(f"{stem} takes 2, 3 or 4 coordinates (or one sequence of them), got {len(args)}")
        return ns[f"{stem}{len(args)}{suffix}"](*args)
    return call


def _polymorphic(ns):
    def glColor(*args):
        values = tuple(args[0]) if len(args) == 1 else args
        if len(values) not in (3, 4):
            raise TypeError(f"glColor takes 3 or 4 components (or one sequence of them), got {len(values)}")
        return ns[f"glColor{len(values)}fv"](values)

    def glTexParameter(target, pname, parameter):
        if isinstance(parameter, float):
            return ns["glTexParameterf"](target, pname, parameter)
        if isinstance(parameter, (int, np.integer)):
            return ns["glTexParameteri"](target, pname, parameter)
        return ns["glTexParameterfv"](target, pname, parameter)

    def glMaterial(faces, pname, *args):
        if len(args) == 1:
            return ns["glMaterialfv"](faces, pname, args[0])
        return ns["glMaterialf"](faces, pname, *args)

    return {"glVertex": (_by_count(ns, "glVertex", "d"), "glVertex3d"),
            "glRasterPos": (_by_count(ns, "glRasterPos", "d"), "glRasterPos3d"),
            "glColor": (glColor, "glColor4fv"), "glTexParameter": (glTexParameter, "glTexParameterf"),
            "glMaterial": (glMaterial, "glMaterialfv")}


def _pixels(pixels, gl_type, rank):
    """The array as the type, and its (width, height[, depth]) as PyOpenGL reads them: its first
    axes."""
    array = np.ascontiguousarray(pixels, dtype=DTYPES[gl_type])
    if array.ndim < rank:
        raise ValueError(f"an image of {rank} dimensions needs an array of at least {rank} axes, got shape {array.shape}")
    return array, array.shape[:rank]


def _typed_image(ns, base, suffix):
    gl_type, rank = SUFFIX_TYPES[suffix], {"1D": 1, "2D": 2, "3D": 3}.get(base[-2:], 2)
    fn = ns[base]
    if base.startswith("glTexImage"):
        def call(target, level, internalformat, border, format, pixels):
            array, dims = _pixels(pixels, gl_type, rank)
            return fn(target, level, internalformat, *dims, border, format, gl_type, array)
    elif base.startswith("glTexSubImage"):
        def call(target, level, *rest):
            *offsets, format, pixels = rest
            if len(offsets) != rank:
                raise TypeError(f"{base}{suffix} takes {rank} offsets, got {len(offsets)}")
            array, dims = _pixels(pixels, gl_type, rank)
            return fn(target, level, *offsets, *dims, format, gl_type, array)
    else:   # glDrawPixels
        def call(format, pixels):
            array, dims = _pixels(pixels, gl_type, 2)
            return fn(*dims, format, gl_type, array)
    return call


def _from_float(values, gl_type):
    """Normalized colour values in [0, 1] as GL converts them to the integer types (GL 2.1,
    table 4.7: unsigned c = (2^b - 1) f, signed c = ((2^b - 1) f - 1) / 2), or as floats."""
    dtype = DTYPES[gl_type]
    if np.issubdtype(dtype, np.floating):
        return values.astype(dtype)
    bits = np.iinfo(dtype).bits
    scale = 2.0 ** bits - 1
    if np.iinfo(dtype).min < 0:
        return np.round((scale * values - 1) / 2).astype(dtype)
    return np.round(scale * values).astype(dtype)


def _typed_reads(ns, suffix):
    gl_type = SUFFIX_TYPES[suffix]

    def glReadPixels(x, y, width, height, format, type=gl_type, array=None, outputType=bytes):
        if type in (c.GL_UNSIGNED_BYTE, c.GL_FLOAT, c.GL_DOUBLE):   # GL_DOUBLE: GL's invalid enum
            return ns["glReadPixels"](x, y, width, height, format, type)
        return _from_float(ns["glReadPixels"](x, y, width, height, format, c.GL_FLOAT), type)

    def glGetTexImage(target, level, format, type=gl_type, array=None, outputType=bytes):
        return ns["glGetTexImage"](target, level, format, type)

    return glReadPixels, glGetTexImage


def _typed_elements(ns, gl_type):
    def call(mode, indices):
        array = np.ascontiguousarray(indices, dtype=DTYPES[gl_type]).ravel()
        return ns["glDrawElements"](mode, array.size, gl_type, array)
    return call


def _typed_pointer(ns, base, gl_type):
    """glIndexPointerf(array), glEdgeFlagPointerb(array): the type from the suffix, stride 0."""
    def call(array):
        return ns[base](gl_type, 0, np.ascontiguousarray(array, dtype=DTYPES[gl_type]))
    return call


def conveniences(ns):
    """name -> (function, the entry point it stands on) for every convenience of the module."""
    out = {name: (ns[target], target) for name, target in ALIASES.items()}
    out.update(_polymorphic(ns))
    for suffix in IMAGE_SUFFIXES:
        for base in ("glTexImage1D", "glTexImage2D", "glTexImage3D", "glTexSubImage1D", "glTexSubImage2D",
                     "glTexSubImage3D", "glDrawPixels"):
            out[base + suffix] = (_typed_image(ns, base, suffix), base)
    for suffix in SUFFIX_TYPES:
        read, get = _typed_reads(ns, suffix)
        out["glReadPixels" + suffix] = (read, "glReadPixels")
        out["glGetTexImage" + suffix] = (get, "glGetTexImage")
    for suffix in ("ub", "ui", "us"):
        out["glDrawElements" + suffix] = (_typed_elements(ns, SUFFIX_TYPES[suffix]), "glDrawElements")
    for suffix in ("b", "d", "f", "i", "s", "ub"):
        out["glIndexPointer" + suffix] = (_typed_pointer(ns, "glIndexPointer", SUFFIX_TYPES[suffix]), "glIndexPointer")
    out["glEdgeFlagPointerb"] = (_typed_pointer(ns, "glEdgeFlagPointer", c.GL_BYTE), "glEdgeFlagPointer")
    out["glGetPolygonStippleub"] = (lambda: ns["glGetPolygonStipple"](), "glGetPolygonStipple")
    return out


def install(ns):
    """Add the conveniences to ``ns`` (glcompat.gl's globals) where it does not define them."""
    from ..registry import EntryPoint, Stub

    for name, (fn, base) in conveniences(ns).items():
        if name in ns:
            continue
        if isinstance(ns[base], Stub):
            entry = ns[base].entry
            fn = Stub(EntryPoint(name, entry.version, entry.status, entry.in_lists, entry.group, (), (),
                                 entry.feature))
        elif fn is not ns[base]:      # an alias keeps its entry point's own name
            fn.__name__ = fn.__qualname__ = name
        ns[name] = fn
