"""Helpers shared by the GL entry points: the current context, the glBegin/glEnd rule, enum checks."""
import numpy as np

from .. import constants as c
from .. import context as _context
from ..errors import ShortArrayWarning, record, warn_at_caller
from ..state import MAX_TEXTURE_UNITS


# What a state change makes the renderer recompute (Renderer.dirty): like Mesa's _NEW_* bits, each
# call names the cached work its state feeds, and the next draw redoes only that.
SHADER = "shader"       # the shader key and all that is cached with it (the safe default)
UNIFORMS = "uniforms"   # continuous values the programs take as uniforms
RASTER = "raster"       # GL state applied with GL calls: blending, depth, stencil, culling, viewport ...
NOTHING = None          # queries; matrices (written every draw); state read at the draw itself


def checked(name):
    """The current context, if ``name`` may be called now: between glBegin and glEnd GL forbids it
    (GL_INVALID_OPERATION; None is returned).  Nothing is drawn yet: see commit."""
    ctx = _context.current()
    if ctx.in_begin:
        record(ctx, c.GL_INVALID_OPERATION, name, f"{name} is not allowed between glBegin and glEnd")
        return None
    if ctx.in_pass:
        raise _context.ContextError(f"{name}: glcompat's GL calls are not allowed inside a custom pass "
                                    "(its state would be drawn with the pass's GL state); call it after the block")
    return ctx


def commit(ctx, dirty=SHADER):
    """Before state changes: pending geometry is drawn with the old state, and the renderer drops
    what it cached for the ``dirty`` group.  A change of raster state alone may leave the pending
    primitives pending, to be drawn with that old state later (Renderer.carry_raster)."""
    renderer = ctx.renderer
    if not (dirty == RASTER and renderer.batch.ranges and renderer.carry_raster()):
        renderer.flush()
    renderer.dirty(dirty)


def changing(name, dirty=SHADER):
    """checked + commit, for calls that change state whatever their arguments."""
    ctx = checked(name)
    if ctx is not None:
        commit(ctx, dirty)
    return ctx


def assign(ctx, obj, field, value, dirty=SHADER):
    """``obj.field = value`` as a state change: nothing at all when it already holds (a redundant
    glEnable or glBlendFunc keeps the batch going, as in Mesa); else commit first.  True if changed."""
    return assign_fields(ctx, obj, dirty, **{field: value})


def assign_fields(ctx, obj, dirty=SHADER, **values):
    """assign for several fields of one state object at once."""
    if all(getattr(obj, f) == v for f, v in values.items()):
        return False
    commit(ctx, dirty)
    for f, v in values.items():
        setattr(obj, f, v)
    return True


def enum_name(value):
    """'GL_FOO (0x1234)' for a GL enum value, for messages."""
    from ..gl_names import name_of

    return name_of(value)


def no_string(name, value, what):
    """``value``, or TypeError for a string: PyOpenGL takes no "3042" for a GL enum."""
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name}: {what} must be a GL enum, got {value!r}")
    return value


def check_enum(ctx, name, value, allowed, what):
    """True when ``value`` is one of ``allowed``; else GL_INVALID_ENUM naming the choices."""
    if no_string(name, value, what) in allowed:
        return True
    choices = ", ".join(enum_name(a).split(" ")[0] for a in allowed)
    record(ctx, c.GL_INVALID_ENUM, name, f"{what} must be one of {choices}; got {enum_name(value)}")
    return False


def negative_size(ctx, name, width, height):
    """True, after GL_INVALID_VALUE, when a rectangle's width or height is negative."""
    if width < 0 or height < 0:
        record(ctx, c.GL_INVALID_VALUE, name, f"width and height must be >= 0, got {width} x {height}")
        return True
    return False


def texture_unit(ctx, name, value, what="texture"):
    """The unit index of ``value`` (GL_TEXTURE0 + i), or None after GL_INVALID_ENUM."""
    unit = int(value) - c.GL_TEXTURE0
    if 0 <= unit < MAX_TEXTURE_UNITS:
        return unit
    record(ctx, c.GL_INVALID_ENUM, name,
           f"{what} must be GL_TEXTURE0..GL_TEXTURE{MAX_TEXTURE_UNITS - 1}, got {enum_name(value)}")
    return None


def real(value):
    """``value`` as a float; TypeError for what is no number, numeric strings included ("0.5"):
    PyOpenGL's ctypes arguments take no strings, and float() would."""
    if isinstance(value, (str, bytes, bytearray)):
        raise TypeError(f"must be a real number, not {type(value).__name__}")
    return float(value)


def finite_numbers(ctx, name, values, what="arguments"):
    """Floats of ``values``, or TypeError for non-numbers.  NaN and infinity pass: GL takes them,
    each caller decides what they mean.  Python floats (the usual call) are taken as they are."""
    for v in values:
        if type(v) is not float:
            break
    else:
        return list(values)
    try:
        return [real(v) for v in values]
    except (TypeError, ValueError):
        raise TypeError(f"{name}: {what} must be numbers, got {values!r}") from None


def number_array(name, values):
    """A float64 array of a vector argument; TypeError for None, strings (numeric ones too) and
    other non-numbers (numpy would turn None into NaN and "0.5" into 0.5 without a word)."""
    if values is None or isinstance(values, (str, bytes)):
        raise TypeError(f"{name}: expected a sequence or array of numbers, got {values!r}")
    try:
        array = np.asarray(values)
        if array.dtype.kind in "USO":   # strings, or objects that may be anything
            array = np.array([real(v) for v in array.ravel()])
        return np.atleast_1d(array.astype(np.float64)).ravel()
    except (TypeError, ValueError):
        raise TypeError(f"{name}: expected a sequence or array of numbers, got {values!r}") from None


def completed(name, pname, values, size, fill):
    """``values`` (a list) with at least ``size`` entries: where a four-valued parameter has three,
    as PyOpenGL lets a program pass them, the fourth is ``fill`` with a ShortArrayWarning (once per
    line of the program); fewer is a ValueError naming the call."""
    if len(values) >= size:
        return values
    what = f"{name}({enum_name(pname)})"
    if size == 4 and len(values) == 3:
        warn_at_caller(f"{what} was given 3 values: the fourth is taken as {fill} (PyOpenGL would pass GL "
                       f"whatever follows the array)", ShortArrayWarning)
        return list(values) + [fill]
    raise ValueError(f"{what} needs {size} values, got {len(values)}")


def integer_query(values, normalized):
    """A float query's answer as glGet*iv gives it: normalized values (colours, depth range) map
    [0, 1] to [0, 2^31 - 1] (GL 1.5, 6.1.2), others round to the nearest integer."""
    v = np.asarray(values, dtype=np.float64)
    out = (np.trunc(v * 2147483647) if normalized else np.round(v)).astype(np.int32)
    return out[()] if out.ndim == 0 else out   # one value: a numpy scalar, as PyOpenGL returns
