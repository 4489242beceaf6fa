"""PyOpenGL's module tree on glcompat, so that a PyOpenGL program runs unchanged: ``install()`` (before
the program imports OpenGL) makes ``OpenGL``, ``OpenGL.GL``, ``OpenGL.GLU``, ``OpenGL.GLUT``,
``OpenGL.GLUT.freeglut``, ``OpenGL.error``, ``OpenGL.constants``, ``OpenGL.arrays`` (with
``arrays.vbo``), ``OpenGL._bytes``, ``OpenGL.extensions``, ``OpenGL.GL.shaders``, the version modules
``OpenGL.GL.VERSION.GL_1_1`` ... and every extension module ``OpenGL.GL.<VENDOR>.<name>`` resolve to
glcompat.

``OpenGL.GL`` is glcompat.gl's namespace with the names PyOpenGL's module adds (its error classes,
array types, ``glInit...()`` availability checks and byte helpers), so ``from OpenGL.GL import *``
gives a program what it had.  An extension module holds its ARB/EXT-named entry points and
enumerants and a ``glInit<Name><VENDOR>()`` that says whether glcompat emulates it; one glcompat
does not know still imports, says it is unavailable, and its functions raise NullFunctionError (a
NotImplementedError) when called.  The shim needs no PyOpenGL.
"""
import ctypes
import importlib.abc
import importlib.machinery
import re
import sys
import types

from . import errors, gl, glu, glut
from .gl_functions import EXTENSIONS, LATER, VERSIONS

FLAGS = {"ERROR_LOGGING": False, "ERROR_ON_COPY": False, "CONTEXT_CHECKING": False, "STORE_POINTERS": True,
         "FULL_LOGGING": False, "ALLOW_NUMPY_SCALARS": False, "UNSIGNED_BYTE_IMAGES_AS_STRING": True,
         "FORWARD_COMPATIBLE_ONLY": False, "WARN_ON_FORMAT_UNAVAILABLE": False, "SIZE_1_ARRAY_UNPACK": True,
         "USE_ACCELERATE": False, "MODULE_ANNOTATIONS": False, "__version__": "3.1.7"}


class _Package(types.ModuleType):
    """``OpenGL``: PyOpenGL's flags; ERROR_CHECKING is glcompat.ERROR_CHECKING itself."""

    @property
    def ERROR_CHECKING(self):
        import glcompat
        return glcompat.ERROR_CHECKING

    @ERROR_CHECKING.setter
    def ERROR_CHECKING(self, value):
        import glcompat
        glcompat.ERROR_CHECKING = bool(value)


def _module(name, values=(), package=False):
    module = types.ModuleType(name)
    module.__dict__.update(values)
    if package:
        module.__path__ = []
    return module


def _camel(words):
    return "".join(w.title() for w in words.split("_"))   # as PyOpenGL: ES2 -> Es2, 420pack -> 420Pack


def _init_name(extension):
    """glInitMultitextureARB for GL_ARB_multitexture, as PyOpenGL names its availability checks."""
    _, vendor, rest = extension.split("_", 2)
    return f"glInit{_camel(rest)}{vendor}"


def available(extension):
    """Whether glcompat emulates the extension (on the current context, for those passed through)."""
    from . import context
    from .glapi import query

    ctx = context._thread.ctx
    return extension in (query.extensions(ctx) if ctx is not None else query.EMULATED_EXTENSIONS)


def _extension_module(fullname):
    """OpenGL.GL.ARB.multitexture: GL_ARB_multitexture's entry points, enumerants and glInit check."""
    _, _, vendor, rest = fullname.split(".", 3)
    extension = f"GL_{vendor}_{rest}"
    functions, enums = (words.split() for words in EXTENSIONS.get(extension, ("", "")))
    values = {name: getattr(gl, name) for name in functions + enums if hasattr(gl, name)}
    values[_init_name(extension)] = lambda: available(extension)
    values.update(_type_enums(), EXTENSION_NAME=extension)
    module = _module(fullname, values)
    if extension not in EXTENSIONS:
        module.__getattr__ = _unavailable(extension)
    return module


def _unavailable(extension):
    """Module __getattr__ of an extension glcompat does not know: its gl* names are false stubs."""
    from .registry import EMULATED, NOT_EMULATED, EntryPoint, Stub

    def getattr_(name):
        if name.startswith("gl"):
            return Stub(EntryPoint(name, "", NOT_EMULATED, EMULATED, 0, (), (), f"{extension} is not emulated"))
        raise AttributeError(f"{extension} is not emulated by glcompat: it has no {name}")
    return getattr_


def _version_module(fullname):
    """OpenGL.GL.VERSION.GL_1_3: that version's entry points and glInitGl13VERSION."""
    version = ".".join(fullname.rsplit(".", 1)[1].split("_")[1:])
    names = [n for n, v in {**VERSIONS, **LATER}.items() if v.split()[0] == version or (version in ("1.0", "1.1")
                                                                                           and v == "1.1")]
    values = {n: getattr(gl, n) for n in names if hasattr(gl, n)}
    values[f"glInitGl{version.replace('.', '')}VERSION"] = lambda: _version_available(version)
    return _module(fullname, values)


def _version_available(version):
    """GL 1.0-1.5 are emulated; 2.0 and 2.1 need GLSL programs, which are not (yet)."""
    return tuple(int(v) for v in version.split(".")) <= (1, 5)


def _error_module():
    names = ("Error", "GLError", "NoContext", "NullFunctionError", "CopyError", "ContextError")
    values = {name: getattr(errors, name) for name in names}
    values.update(GLerror=errors.GLError, GLUError=errors.GLError, GLUTError=errors.GLError,
                  GLUerror=errors.GLError, GLUTerror=errors.GLError, ArgumentError=ctypes.ArgumentError)
    return values


def _bytes_module():
    def as_8_bit(x, encoding="utf-8"):
        if isinstance(x, bytes):
            return x
        return str(x).encode(encoding)
    return {"as_8_bit": as_8_bit, "bytes": bytes, "unicode": str, "long": int, "integer_types": (int,),
            "maxsize": sys.maxsize, "STR_IS_BYTES": False, "STR_IS_UNICODE": True}


def _ctypes_names():
    """The C type names and PyOpenGL's fixed-size array types (GLfloat_3 ...)."""
    values = {name: getattr(gl, name) for name in ("GLbyte", "GLubyte", "GLshort", "GLushort", "GLint", "GLuint",
                                                   "GLsizei", "GLenum", "GLbitfield", "GLfloat", "GLdouble",
                                                   "GLclampf", "GLclampd", "GLboolean")}
    values.update(GLchar=ctypes.c_char, GLcharARB=ctypes.c_char, GLvoid=None, GLvoidp=ctypes.c_void_p,
                  GLintptr=ctypes.c_ssize_t, GLsizeiptr=ctypes.c_ssize_t, GLintptrARB=ctypes.c_ssize_t,
                  GLsizeiptrARB=ctypes.c_ssize_t, GLhandle=ctypes.c_uint, GLhandleARB=ctypes.c_uint,
                  GLint64=ctypes.c_int64, GLuint64=ctypes.c_uint64, GLint64EXT=ctypes.c_int64,
                  GLuint64EXT=ctypes.c_uint64, GLsync=ctypes.c_void_p, GLhalfARB=ctypes.c_ushort,
                  GLhalfNV=ctypes.c_ushort, GLfixed=ctypes.c_int32, GLclampx=ctypes.c_int32, GLulong=ctypes.c_ulong)
    for base in ("GLfloat", "GLdouble"):
        for n in (2, 3, 4):
            values[f"{base}_{n}"] = values[base] * n
    values["GLubyte_3"] = ctypes.c_ubyte * 3
    return values


def _shaders_module():
    """OpenGL.GL.shaders: PyOpenGL's compileShader / compileProgram and ShaderProgram."""
    from . import glsl_shaders

    return {name: getattr(glsl_shaders, name) for name in glsl_shaders.__all__}


def _gl_module(modules):
    """OpenGL.GL: glcompat.gl's names, and what PyOpenGL's GL module adds."""
    from . import shim_arrays

    values = {k: v for k, v in vars(gl).items() if not k.startswith("__") or k == "__getattr__"}
    values.update(_ctypes_names())
    values.update(_error_module())
    values.update(_bytes_module())
    values.update(shim_arrays.ARRAY_TYPES, ArrayDatatype=shim_arrays.ArrayDatatype)
    values.update(c_int=ctypes.c_int, c_char_p=ctypes.c_char_p, sizeof=ctypes.sizeof, size_t=ctypes.c_size_t,
                  int32_t=ctypes.c_int32, int64_t=ctypes.c_int64, void=None)
    values.update({_init_name(ext): (lambda e: lambda: available(e))(ext) for ext in EXTENSIONS})
    for version in ("1.0", "1.1", "1.2", "1.3", "1.4", "1.5", "2.0", "2.1", "3.0", "3.1", "3.2", "3.3", "4.0",
                    "4.1", "4.2", "4.3", "4.4", "4.5", "4.6"):
        values[f"glInitGl{version.replace('.', '')}VERSION"] = (lambda v: lambda: _version_available(v))(version)
    values.update(_pyopengl_extras())
    values.update(error=modules["OpenGL.error"], arrays=modules["OpenGL.arrays"], constant=modules["OpenGL.constant"],
                  constants=modules["OpenGL.constants"], extensions=modules["OpenGL.extensions"])
    return _module("OpenGL.GL", values, package=True)


def _fixed_modules():
    from . import shim_arrays

    modules = {
        "OpenGL.error": _module("OpenGL.error", _error_module()),
        "OpenGL.constants": _module("OpenGL.constants", {**_ctypes_names(), "GL_TRUE": gl.GL_TRUE,
                                                          "GL_FALSE": gl.GL_FALSE}),
        "OpenGL._bytes": _module("OpenGL._bytes", _bytes_module()),
        "OpenGL.constant": _module("OpenGL.constant", {"Constant": Constant}),
        "OpenGL.arrays.vbo": _module("OpenGL.arrays.vbo", {"VBO": shim_arrays.VBO, "VBOOffset": shim_arrays.VBOOffset}),
        "OpenGL.arrays.arraydatatype": _module("OpenGL.arrays.arraydatatype", {
            "ArrayDatatype": shim_arrays.ArrayDatatype, **shim_arrays.ARRAY_TYPES}),
        "OpenGL.extensions": _module("OpenGL.extensions", {
            "hasGLExtension": lambda name: available(name.decode() if isinstance(name, bytes) else name),
            "hasExtension": lambda name: available(name.decode() if isinstance(name, bytes) else name)}),
    }
    modules["OpenGL.arrays"] = _module("OpenGL.arrays", {"ArrayDatatype": shim_arrays.ArrayDatatype,
                                                         **shim_arrays.ARRAY_TYPES, "vbo": modules["OpenGL.arrays.vbo"],
                                                         "arraydatatype": modules["OpenGL.arrays.arraydatatype"]},
                                       package=True)
    modules["OpenGL.GL"] = _gl_module(modules)
    modules["OpenGL.GL.shaders"] = _module("OpenGL.GL.shaders", _shaders_module())
    for package in ("OpenGL.GL.VERSION", "OpenGL.GL.ARB", "OpenGL.GL.EXT", "OpenGL.GL.KHR"):
        modules[package] = _module(package, package=True)
    modules["OpenGL.GLU"], modules["OpenGL.GLUT"], modules["OpenGL.GLUT.freeglut"] = glu, glut, glut
    return modules


# What PyOpenGL's GL module has beyond the entry points: GL_KHR_debug under its KHR names (the GL 4.3
# debug output, not emulated), availability checks of extensions that are not GL 1.x-2.1 ones, and a
# few of PyOpenGL's own names.  Its internal modules (contextdata, converters, exceptional, glget,
# images, imaging, platform, pointers, vboimplementation, wrapper) and its ARRAY_TYPE_TO_CONSTANT
# table have no counterpart here.
KHR_DEBUG_ENUMS = """BUFFER CONTEXT_FLAG_DEBUG_BIT DEBUG_CALLBACK_FUNCTION DEBUG_CALLBACK_USER_PARAM DEBUG_GROUP_STACK_DEPTH
    DEBUG_LOGGED_MESSAGES DEBUG_NEXT_LOGGED_MESSAGE_LENGTH DEBUG_OUTPUT DEBUG_OUTPUT_SYNCHRONOUS DEBUG_SEVERITY_HIGH
    DEBUG_SEVERITY_LOW DEBUG_SEVERITY_MEDIUM DEBUG_SEVERITY_NOTIFICATION DEBUG_SOURCE_API DEBUG_SOURCE_APPLICATION
    DEBUG_SOURCE_OTHER DEBUG_SOURCE_SHADER_COMPILER DEBUG_SOURCE_THIRD_PARTY DEBUG_SOURCE_WINDOW_SYSTEM
    DEBUG_TYPE_DEPRECATED_BEHAVIOR DEBUG_TYPE_ERROR DEBUG_TYPE_MARKER DEBUG_TYPE_OTHER DEBUG_TYPE_PERFORMANCE
    DEBUG_TYPE_POP_GROUP DEBUG_TYPE_PORTABILITY DEBUG_TYPE_PUSH_GROUP DEBUG_TYPE_UNDEFINED_BEHAVIOR
    MAX_DEBUG_GROUP_STACK_DEPTH MAX_DEBUG_LOGGED_MESSAGES MAX_DEBUG_MESSAGE_LENGTH MAX_LABEL_LENGTH PROGRAM
    PROGRAM_PIPELINE QUERY SAMPLER SHADER STACK_OVERFLOW STACK_UNDERFLOW VERTEX_ARRAY""".split()
KHR_DEBUG_FUNCTIONS = """glDebugMessageCallback glDebugMessageControl glDebugMessageInsert glGetDebugMessageLog
    glGetObjectLabel glGetObjectPtrLabel glGetPointerv glObjectLabel glObjectPtrLabel glPopDebugGroup
    glPushDebugGroup""".split()
UNAVAILABLE_CHECKS = ("glInitEs2CompatibilityARB glInitEs3CompatibilityARB glInitImagingARB "
                      "glInitShadingLanguage420PackARB glInitVertexAttrib64BitARB glInitViewportArrayARB").split()
PYOPENGL_ENUMS = {"GL_DEPTH_BUFFER": 0x1801, "GL_STENCIL_BUFFER": 0x1802, "GL_INTERLEAVED_ARRAY_POINTER": -32910,
                  "GL_OBJECT_COMPILE_STATUS": 0x8B81, "GL_OBJECT_LINK_STATUS": 0x8B82,
                  "GL_OBJECT_ACTIVE_UNIFORMS": 0x8B86, "GL_OBJECT_ACTIVE_UNIFORM_MAX_LENGTH": 0x8B87,
                  "GL_UNSIGNED_INT64": 0x8BC2}


def _type_enums():
    """The data-type enumerants PyOpenGL puts in every GL module (its raw _types)."""
    names = ("GL_BYTE GL_DOUBLE GL_FALSE GL_FIXED GL_FLOAT GL_HALF_FLOAT GL_INT GL_SHORT GL_TRUE GL_UNSIGNED_BYTE "
             "GL_UNSIGNED_INT GL_UNSIGNED_SHORT").split()
    return {**{name: getattr(gl, name) for name in names}, "GL_CHAR": ctypes.c_char, "GL_VOID_P": ctypes.c_void_p,
            "GL_HALF_NV": ctypes.c_ushort, "GL_UNSIGNED_INT64": PYOPENGL_ENUMS["GL_UNSIGNED_INT64"]}


def _pyopengl_extras():
    extras = {f"GL_{name}_KHR": getattr(gl, f"GL_{name}") for name in KHR_DEBUG_ENUMS}
    extras.update({f"{name}KHR": getattr(gl, name) for name in KHR_DEBUG_FUNCTIONS})
    extras.update({name: (lambda: False) for name in UNAVAILABLE_CHECKS})
    extras.update(glDepthRangeArraydvNV=gl.glDepthRangeArrayv, glDepthRangeIndexeddNV=gl.glDepthRangeIndexed)
    extras.update(PYOPENGL_ENUMS)
    callback = ctypes.CFUNCTYPE(None, ctypes.c_uint, ctypes.c_uint, ctypes.c_uint, ctypes.c_uint, ctypes.c_int,
                                ctypes.c_char_p, ctypes.c_void_p)
    extras.update(GLDEBUGPROC=callback, GLDEBUGPROCARB=callback, GLDEBUGPROCKHR=callback, GLDEBUGPROCAMD=callback,
                  GLeglImageOES=ctypes.c_void_p, GLvdpauSurfaceNV=ctypes.c_ssize_t, ctypes_version=[1, 1, 0],
                  Constant=Constant, **_type_enums())
    return extras


class Constant(int):
    """PyOpenGL's named enumerant (``OpenGL.constant.Constant``): an int that knows its name."""

    def __new__(cls, name, value):
        self = super().__new__(cls, value)
        self.name = name
        return self

    def __repr__(self):
        return self.name


_VENDOR = re.compile(r"^OpenGL\.GL\.([A-Z0-9]+)$")
_EXTENSION = re.compile(r"^OpenGL\.GL\.([A-Z0-9]+)\.(\w+)$")
_VERSION = re.compile(r"^OpenGL\.GL\.VERSION\.GL_(\d)_(\d)$")


class _Finder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Makes the on-demand modules: vendor packages, extension and version modules."""

    def find_spec(self, fullname, path=None, target=None):
        if _VERSION.match(fullname):
            return importlib.machinery.ModuleSpec(fullname, self)
        if _VENDOR.match(fullname) and fullname != "OpenGL.GL.VERSION":
            return importlib.machinery.ModuleSpec(fullname, self, is_package=True)
        if _EXTENSION.match(fullname) and not fullname.startswith("OpenGL.GL.VERSION."):
            return importlib.machinery.ModuleSpec(fullname, self)
        return None

    def create_module(self, spec):
        name = spec.name
        if _VERSION.match(name):
            return _version_module(name)
        if _VENDOR.match(name):
            return _module(name, package=True)
        return _extension_module(name)

    def exec_module(self, module):
        pass


_finder = _Finder()


_saved = {}   # the OpenGL modules install() moved aside (PyOpenGL's, where it was imported)


def _ours(name):
    return name == "OpenGL" or name.startswith("OpenGL.")


def install():
    """Make ``import OpenGL...`` (and ``from OpenGL.GL import *``) give glcompat's modules.  Modules
    of a PyOpenGL imported before are moved aside until ``uninstall()``."""
    uninstall()
    package = _Package("OpenGL")
    package.__path__ = []     # a package, so that ``import OpenGL.GL`` looks in sys.modules
    package.__dict__.update(FLAGS)
    modules = _fixed_modules()
    for name, module in modules.items():
        parent, _, child = name.rpartition(".")
        setattr(modules.get(parent, package), child, module)
    package.version = _module("OpenGL.version", {"__version__": FLAGS["__version__"]})
    modules["OpenGL.GL"].OpenGL = package
    modules["OpenGL.GL"].__all__ = [k for k in vars(modules["OpenGL.GL"]) if not k.startswith("_")]
    _saved.update({n: sys.modules.pop(n) for n in [n for n in sys.modules if _ours(n)]})
    sys.modules.update({"OpenGL": package, "OpenGL.version": package.version, **modules})
    sys.meta_path.insert(0, _finder)
    return package


def uninstall():
    """Remove the shim's modules and put back what install() moved aside."""
    if _finder in sys.meta_path:
        sys.meta_path.remove(_finder)
        for name in [n for n in sys.modules if _ours(n)]:
            del sys.modules[name]
    sys.modules.update(_saved)
    _saved.clear()
