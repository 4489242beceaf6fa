"""Headless GL backends: a core-profile context that moderngl draws with.

Each backend yields a *loader*: an object with ``load_opengl_function(name)`` (an address),
``__enter__`` (make current), ``__exit__`` and ``release``, which moderngl accepts as
``create_context(standalone=True, context=loader)`` and which glcompat also uses to reach the few GL
entry points moderngl does not wrap (stencil, polygon mode, logic op).
"""
import ctypes
import ctypes.util

from .errors import ContextError

# OSMesa attribute tokens from GL/osmesa.h
_OSMESA_FORMAT, _OSMESA_DEPTH_BITS, _OSMESA_STENCIL_BITS = 0x22, 0x30, 0x31
_OSMESA_PROFILE, _OSMESA_CORE_PROFILE = 0x33, 0x34
_OSMESA_MAJOR, _OSMESA_MINOR = 0x36, 0x37
_GL_RGBA, _GL_UNSIGNED_BYTE = 0x1908, 0x1401


def egl_loader():
    """moderngl's own headless EGL context (glcontext), Mesa's llvmpipe or a GPU driver."""
    import glcontext

    loader = glcontext.get_backend_by_name("egl")(glversion=330, mode="standalone")
    return loader, _native_query("EGL", "eglGetCurrentContext")


def _native_query(lib, func):
    """A function returning the backend's current native context, to tell whether ours still is."""
    f = getattr(ctypes.CDLL(ctypes.util.find_library(lib) or f"lib{lib}.so.1"), func)
    f.restype, f.argtypes = ctypes.c_void_p, []
    return f


class OSMesaLoader:
    """A core-profile OSMesa context made with ctypes.  glcompat renders into its own framebuffer
    object, so OSMesa's own colour buffer is a single pixel."""

    def __init__(self):
        name = ctypes.util.find_library("OSMesa") or "libOSMesa.so.8"
        try:
            lib = ctypes.CDLL(name)
        except OSError as exc:
            raise ContextError(f"cannot load {name}: {exc}") from exc
        lib.OSMesaCreateContextAttribs.restype = ctypes.c_void_p
        lib.OSMesaCreateContextAttribs.argtypes = [ctypes.POINTER(ctypes.c_int), ctypes.c_void_p]
        lib.OSMesaMakeCurrent.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_int]
        lib.OSMesaGetProcAddress.restype = ctypes.c_void_p
        lib.OSMesaGetProcAddress.argtypes = [ctypes.c_char_p]
        lib.OSMesaDestroyContext.argtypes = [ctypes.c_void_p]
        attrs = [_OSMESA_FORMAT, _GL_RGBA, _OSMESA_DEPTH_BITS, 24, _OSMESA_STENCIL_BITS, 8,
                 _OSMESA_PROFILE, _OSMESA_CORE_PROFILE, _OSMESA_MAJOR, 3, _OSMESA_MINOR, 3, 0]
        handle = lib.OSMesaCreateContextAttribs((ctypes.c_int * len(attrs))(*attrs), None)
        if not handle:
            raise ContextError("OSMesaCreateContextAttribs returned NULL for a 3.3 core profile")
        self._lib, self._handle = lib, handle
        self._pixel = (ctypes.c_ubyte * 4)()
        lib.OSMesaGetCurrentContext.restype = ctypes.c_void_p
        self.current_native = lib.OSMesaGetCurrentContext
        self.__enter__()

    def load_opengl_function(self, name):
        return self._lib.OSMesaGetProcAddress(name.encode()) or 0

    def __enter__(self):
        if not self._lib.OSMesaMakeCurrent(self._handle, self._pixel, _GL_UNSIGNED_BYTE, 1, 1):
            raise ContextError("OSMesaMakeCurrent failed")

    def __exit__(self, *exc):
        return None

    def release_current(self):
        """Leave the calling thread with no current OSMesa context."""
        self._lib.OSMesaMakeCurrent(None, None, 0, 0, 0)

    def release(self):
        if self._handle:
            self._lib.OSMesaDestroyContext(self._handle)
            self._handle = None


def osmesa_loader():
    loader = OSMesaLoader()
    return loader, loader.current_native


def release_current(loader):
    """Leave the calling thread with no current native context, so that another thread may make
    ours current (EGL and OSMesa contexts are current in one thread at a time)."""
    own = getattr(loader, "release_current", None)
    if own is not None:
        return own()
    egl = ctypes.CDLL(ctypes.util.find_library("EGL") or "libEGL.so.1")
    egl.eglGetCurrentDisplay.restype = ctypes.c_void_p
    egl.eglMakeCurrent.argtypes = [ctypes.c_void_p] * 4
    display = egl.eglGetCurrentDisplay()
    if display:
        egl.eglMakeCurrent(display, None, None, None)


BACKENDS = {"egl": egl_loader, "osmesa": osmesa_loader}

INSTALL_HINT = ("install Mesa's EGL (Debian: apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri) or "
                "OSMesa (apt-get install libosmesa6); a GPU driver's EGL works too")


def create_loader(backend):
    """(name, loader, current-native-context query) for ``backend`` ('egl', 'osmesa' or 'auto':
    EGL, then OSMesa)."""
    names = ["egl", "osmesa"] if backend == "auto" else [backend]
    if any(n not in BACKENDS for n in names):
        raise ValueError(f"backend must be 'auto', 'egl' or 'osmesa', got {backend!r}")
    failures = []
    for name in names:
        try:
            return (name, *BACKENDS[name]())
        except Exception as exc:  # each backend's own failure is reported below
            failures.append(f"{name}: {type(exc).__name__}: {exc}")
    raise ContextError("no headless GL context could be created; tried " + "; ".join(failures) +
                       ". To fix: " + INSTALL_HINT)
