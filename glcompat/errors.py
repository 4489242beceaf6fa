"""GL error semantics: the sticky error flag, GLError, and the unsupported-call error.

GL keeps the first error until glGetError reads it.  Like PyOpenGL, glcompat by default also raises
GLError from the failing call (and, as PyOpenGL's checker does by calling glGetError, that consumes
the flag); with ``glcompat.ERROR_CHECKING = False`` the error is only recorded, as in C.
"""
from . import constants as _c

DESCRIPTIONS = {
    _c.GL_NO_ERROR: b"no error",
    _c.GL_INVALID_ENUM: b"invalid enumerant",
    _c.GL_INVALID_VALUE: b"invalid value",
    _c.GL_INVALID_OPERATION: b"invalid operation",
    _c.GL_STACK_OVERFLOW: b"stack overflow",
    _c.GL_STACK_UNDERFLOW: b"stack underflow",
    _c.GL_OUT_OF_MEMORY: b"out of memory",
    _c.GL_INVALID_FRAMEBUFFER_OPERATION: b"invalid framebuffer operation",
}


class Error(Exception):
    """The base of glcompat's GL errors, as PyOpenGL's ``OpenGL.error.Error`` is of its own."""


class GLError(Error):
    """A GL call failed: ``err`` is the GL error code, ``description`` GL's wording (bytes, as in
    PyOpenGL), ``baseOperation`` the name of the call and ``message`` what was expected and given."""

    def __init__(self, err, baseOperation, message="", cArguments=()):
        self.err = err
        self.description = DESCRIPTIONS.get(err, b"unknown error")
        self.baseOperation = baseOperation
        self.cArguments = tuple(cArguments)
        self.message = message
        super().__init__(err, self.description, baseOperation, message)

    def __str__(self):
        return (f"GLError(err={self.err} ({self.description.decode()}), baseOperation={self.baseOperation}"
                f"{', ' + self.message if self.message else ''})")


class ContextError(Error, RuntimeError):
    """No usable context: none current, a closed one used, or no backend could be created."""


class NoContext(ContextError):
    """A GL call with no context current in the calling thread (PyOpenGL's ``OpenGL.error.NoContext``)."""


class NullFunctionError(Error, NotImplementedError):
    """A call of an entry point glcompat does not emulate (PyOpenGL raises its NullFunctionError for
    an entry point the driver lacks); it is a NotImplementedError too."""


class CopyError(Error):
    """PyOpenGL's ``OpenGL.error.CopyError`` (an array copied while ``OpenGL.ERROR_ON_COPY`` is set)."""


def record(ctx, err, func, message, args=()):
    """Record ``err`` as GL does (the first one sticks) and raise GLError unless checking is off.

    Between glBegin and glEnd nothing is raised (glGetError is illegal there, so PyOpenGL checks
    nothing either); glEnd raises what was recorded, through ``raise_pending``."""
    import glcompat

    if ctx.error == _c.GL_NO_ERROR:
        ctx.error = err
        ctx.error_message = (func, message)
    if glcompat.ERROR_CHECKING and not ctx.in_begin:
        raise_pending(ctx, func, args)


def raise_pending(ctx, func, args=()):
    """In checking mode, raise (and consume) the recorded error, as PyOpenGL's checker does."""
    import glcompat

    if glcompat.ERROR_CHECKING and ctx.error != _c.GL_NO_ERROR:
        err, ctx.error = ctx.error, _c.GL_NO_ERROR
        origin, message = ctx.error_message
        if origin != func:
            message = f"{origin}: {message}"
        raise GLError(err, func, message, args)


def unsupported(name, why="is not emulated by glcompat"):
    """Make a GL entry point that raises NotImplementedError naming itself: never a silent no-op."""

    def call(*args, **kwargs):
        raise NullFunctionError(f"{name} {why}")

    call.__name__ = name
    call.__qualname__ = name
    call.__doc__ = f"Not emulated: {name} {why}."
    return call


class ShortArrayWarning(UserWarning):
    """A four-valued parameter given three values, which PyOpenGL passes on (GL reads a fourth past
    the array) and glcompat completes: alpha or w = 1.0, a plane's d = 0.0."""


def warn_at_caller(message, category):
    """Warn once per line of the program that called into glcompat (the first frame outside the
    glcompat package), as Python's default filter does for a warning raised there."""
    import os
    import sys
    import warnings

    here = os.path.dirname(os.path.abspath(__file__))
    frame = sys._getframe(1)
    while frame is not None and os.path.abspath(frame.f_code.co_filename).startswith(here + os.sep):
        frame = frame.f_back
    if frame is None:
        return warnings.warn(message, category, stacklevel=2)
    registry = frame.f_globals.setdefault("__warningregistry__", {})
    warnings.warn_explicit(message, category, frame.f_code.co_filename, frame.f_lineno,
                           module=frame.f_globals.get("__name__"), registry=registry)
