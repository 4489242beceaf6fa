"""The chapter's printed GL code, its errata, and book mode.

By default glcompat does what a real GL does with the printed forms: a name GL does not have is a
NameError (AttributeError through the module), an invalid call sets the GL error -- and the message
names the printed form and the correct call.  ``glcompat.book_mode()`` makes each printed form do
what the author meant, with a one-time warning naming the correct call.  The size of the texel
array handed to glTexImage2D is checked in both modes: too small is always GL_INVALID_VALUE.
"""
import ctypes
import warnings


class BookModeWarning(UserWarning):
    """A printed form of the chapter taken as the author meant it (book mode)."""


# printed name -> (module, what it stands for, the correct spelling)
NAMES = {
    "GL_QUAD": ("gl", lambda m: m.GL_QUADS, "GL_QUADS (glBegin(GL_QUAD) is glBegin(GL_QUADS))"),
    "GL_UNISIGNED_BYTE": ("gl", lambda m: m.GL_UNSIGNED_BYTE, "GL_UNSIGNED_BYTE"),
    "glubyte": ("gl", lambda m: ctypes.c_ubyte, "GLubyte"),
    "gluBuild2Dmipmaps": ("glu", lambda m: m.gluBuild2DMipmaps, "gluBuild2DMipmaps"),
}
CALLS = {
    "glVertex2f": "glVertex2f(x1, y1, z1): three coordinates need glVertex3f(x1, y1, z1)",
    "glTexGenfv": "glTexGenfv(GL_S, GL_SPHERE_MAP, 0): GL's call is glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)",
}

_enabled = False
_warned = set()


def book_mode(on=True):
    """Take the chapter's printed forms as the author meant them (True), or as GL does (False).
    Call it before ``from glcompat.gl import *`` so that the printed names are exported."""
    global _enabled
    from . import gl, glu

    _enabled = bool(on)
    _warned.clear()   # each time book mode is switched on, every printed form warns once again
    for name, (module, _value, _fix) in NAMES.items():
        exports = (gl if module == "gl" else glu).__all__
        if _enabled and name not in exports:
            exports.append(name)
        elif not _enabled and name in exports:
            exports.remove(name)


def enabled():
    return _enabled


def warn_once(printed, correct):
    if printed not in _warned:
        _warned.add(printed)
        warnings.warn(f"book mode: the chapter's {printed} is taken as {correct}", BookModeWarning, stacklevel=3)


def module_getattr(module, name):
    """``__getattr__`` of glcompat.gl and glcompat.glu: the chapter's misspelled names."""
    entry = NAMES.get(name)
    if entry is None or entry[0] != module.__name__.rsplit(".", 1)[-1]:
        raise AttributeError(f"module {module.__name__!r} has no attribute {name!r}")
    _module, value, fix = entry
    if not _enabled:
        raise AttributeError(f"{name} is not a GL name (the chapter prints it); write {fix}, "
                             "or call glcompat.book_mode() to take the printed form")
    warn_once(name, fix)
    return value(module)
