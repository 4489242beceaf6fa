"""Helpers shared by the GL entry points: the current context, the glBegin/glEnd rule, enum checks."""
import numpy as np

from .. import constants as c
from .. import context as _context
from ..errors import record


def changing(name, affects_key=True):
    """The current context, ready for a state change by ``name``: a call between glBegin and glEnd
    is GL_INVALID_OPERATION (returns None); otherwise pending geometry is drawn with the old state.
    Unless the caller says the change cannot alter the shader key (matrix calls), the renderer's
    cached keys are dropped."""
    ctx = _context.current()
    if ctx.in_begin:
        record(ctx, c.GL_INVALID_OPERATION, name, f"{name} is not allowed between glBegin and glEnd")
        return None
    ctx.renderer.flush()
    if affects_key:
        ctx.renderer.keys.clear()
    return ctx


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


def texture_unit(ctx, name, value, what="texture"):
    """The unit index of ``value`` (GL_TEXTURE0 + i), or None after GL_INVALID_ENUM."""
    from ..state import MAX_TEXTURE_UNITS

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
    each caller decides what they mean."""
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


def integer_query(values, normalized):
    """A float query's answer as glGet*iv gives it: normalized values (colours, depth range) map
    [0, 1] to [0, 2^31 - 1] (GL 1.5, 6.1.2), others round to the nearest integer."""
    v = np.asarray(values, dtype=np.float64)
    out = (np.trunc(v * 2147483647) if normalized else np.round(v)).astype(np.int32)
    return out[()] if out.ndim == 0 else out   # one value: a numpy scalar, as PyOpenGL returns
