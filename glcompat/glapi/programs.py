"""GLSL programs (GL 2.0, 2.15 and 2.20): shader and program objects, uniforms, generic attributes.

A shader's source is rewritten to core GLSL (glcompat.glsl) and compiled by the driver, whose info
log glGetShaderInfoLog returns, line numbers the user's.  glLinkProgram links the translated stages;
what GL does around a program's shaders (the point size, flat shading of the colours, two-sided
colour, clip planes against gl_ClipVertex, the alpha test) is compiled into a variant of the linked
program for each combination the draws need (see glsl.Variant).  Uniform values are kept by name
and given to every variant; the built-in uniforms are set from glcompat's state at every draw
(programs_state).  Generic attribute 0 is the vertex position (GL 2.0, 2.7); attribute ``i`` > 0 is
a column of glcompat's vertex layout after the texture coordinates (``generic_column``).
"""
import ctypes
import re

import moderngl
import numpy as np

from .. import constants as c
from .. import context as _context
from .. import glsl
from ..errors import record
from . import vertex
from ..shadergen import rows_top_first
from .common import NOTHING, SHADER, checked, commit, enum_name

MAX_VERTEX_ATTRIBS = 16
_KINDS = {c.GL_VERTEX_SHADER: "vertex", c.GL_FRAGMENT_SHADER: "fragment"}
SAMPLER_TARGETS = {0x8B5D: c.GL_TEXTURE_1D, 0x8B5E: c.GL_TEXTURE_2D, 0x8B5F: c.GL_TEXTURE_3D,
                   0x8B60: c.GL_TEXTURE_CUBE_MAP, 0x8B61: c.GL_TEXTURE_1D, 0x8B62: c.GL_TEXTURE_2D}


def generic_column(index):
    """The texture-coordinate column of glcompat's vertex layout that generic attribute ``index``
    (1..15) occupies: after the eight texture units'."""
    return vertex.MAX_TEXTURE_UNITS - 1 + index


class ShaderObject:
    def __init__(self, name, kind):
        self.name, self.kind = name, kind
        self.source = ""
        self.compiled = False
        self.log = ""
        self.stage = None           # the glsl.Stage of the last successful compile
        self.delete_pending = False
        self.attached = 0           # programs it is attached to


class ProgramObject:
    def __init__(self, name, mgl, raw, flip_y=False):
        self.name, self._mgl, self._raw = name, mgl, raw
        self.flip_y = flip_y   # the context keeps its rows top first (see shadergen.rows_top_first)
        self.shaders = []
        self.bindings = {}          # glBindAttribLocation: attribute name -> index (applied at link)
        self.linked = False
        self.validated = False
        self.log = ""
        self.delete_pending = False
        self.base = None            # the linked moderngl program of the default variant
        self.stages = None          # (vertex Stage, fragment Stage) of the last link
        self.fixed = None           # "vertex" or "fragment": the stage it has no shader for
        self.variants = {}          # glsl.Variant -> moderngl program
        self._sampler_locations = {}  # id(variant program) -> [(location, target)]
        self.values = {}            # uniform name (translated) -> (setter, count, data bytes)
        self.locations = {}         # location in base -> uniform name (translated)
        self.renamed = {}
        self.attributes = {}        # user attribute name (translated) -> location
        self.columns = 1            # texture-coordinate columns the vertices carry for it
        self.column_names = ()

    # --- linking ------------------------------------------------------------------------------

    def link(self):
        """Link the attached shaders.  On failure the log says why and, as GL 2.0 says, the
        executable of the last successful link stays in use where it is current."""
        self.linked, self.log = False, ""
        stages = {}
        for kind in ("vertex", "fragment"):
            attached = [s for s in self.shaders if s.kind == kind]
            if not all(s.compiled for s in attached):
                self.log = f"error: a {kind} shader attached to the program is not compiled\n"
                return
            stages[kind] = glsl.merged([s.stage for s in attached]) if attached else None
        if stages["vertex"] is None and stages["fragment"] is None:
            self.log = "error: no shaders attached\n"
            return
        fixed = None   # the stage GL does with fixed-function processing
        if stages["vertex"] is None:
            fixed = "vertex"
            stages["vertex"] = glsl.fixed_vertex_stage(stages["fragment"].texcoords)
        elif stages["fragment"] is None:
            fixed = "fragment"
            stages["fragment"] = glsl.fixed_fragment_stage()
        new_stages = (stages["vertex"], stages["fragment"])
        renamed = {**new_stages[0].renamed, **new_stages[1].renamed}
        try:
            base = self._compile(glsl.Variant(), new_stages, renamed)
        except moderngl.Error as e:
            self.log = glsl.user_log(_log_of(str(e)))
            return
        self.release()
        self.stages, self.renamed, self.base, self.fixed = new_stages, renamed, base, fixed
        self.variants[glsl.Variant()] = base
        self.linked = True
        self.values = {}   # GL 2.0: a successful link sets every uniform to 0
        self._read_interface()

    def _compile(self, variant, stages=None, renamed=None):
        vs_stage, fs_stage = stages or self.stages
        renamed = self.renamed if renamed is None else renamed
        vs = glsl.vertex_source(vs_stage, fs_stage, variant)
        for name, index in self.bindings.items():   # each attribute has a declaration of its own (glsl.parse)
            translated = renamed.get(name, name)
            vs = re.sub(rf"(?<![\w.])in(\s+(?:\w+\s+)+?{re.escape(translated)}\s*;)",
                        rf"layout(location = {int(index)}) in\1", vs, count=1)
        fs = glsl.fragment_source(fs_stage, vs_stage, variant)
        if self.flip_y:
            fs = rows_top_first(fs, variant.points)
        return self._mgl.program(vertex_shader=vs, fragment_shader=fs)

    def _read_interface(self):
        self.attributes = {}
        for name in self.base:
            member = self.base[name]
            if isinstance(member, moderngl.Attribute) and not glsl.is_builtin(name):
                self.attributes[name] = member.location
        generic = [loc for loc in self.attributes.values() if loc > 0]
        texcoords = self.stages[0].texcoords
        self.columns = max(1, texcoords, generic_column(max(generic)) + 1 if generic else 0)
        names = [f"glc_MultiTexCoord{i}" for i in range(self.columns)]
        for attr, loc in self.attributes.items():
            if loc > 0:
                names[generic_column(loc)] = attr
        position = next((a for a, loc in self.attributes.items() if loc == 0), "glc_Vertex")
        self.column_names = (position, "glc_Color", "glc_Normal", "glc_FogCoord", *names)
        self.locations = {}   # every uniform location, array elements too: glUniform takes any of them
        for name in self.base:
            member = self.base[name]
            if isinstance(member, moderngl.Uniform) and not glsl.is_builtin(name):
                elements = [name] if member.array_length == 1 else [f"{name}[{k}]" for k in range(member.array_length)]
                for element in elements:
                    location = self.uniform_location(self.base, element)
                    if location >= 0:
                        self.locations[location] = element

    def variant(self, v):
        program = self.variants.get(v)
        if program is None:
            program = self.variants[v] = self._compile(v)
            for name, stored in self.values.items():
                self._give(program, name, *stored)
        return program

    def samplers(self, program):
        """(unit, target) of each sampler ``program`` uses, array elements too, with the unit GL
        holds for it."""
        found = self._sampler_locations.get(id(program))
        if found is None:
            found = []
            for name in program:
                member = program[name]
                if isinstance(member, moderngl.Uniform) and member.gl_type in SAMPLER_TARGETS:
                    elements = [name] if member.array_length == 1 else \
                        [f"{name}[{k}]" for k in range(member.array_length)]
                    found += [(self.uniform_location(program, e), SAMPLER_TARGETS[member.gl_type]) for e in elements]
            self._sampler_locations[id(program)] = found
        unit = ctypes.c_int()
        out = []
        for location, target in found:
            self._raw.glGetUniformiv(program.glo, location, ctypes.byref(unit))
            out.append((unit.value, target))
        return out

    # --- uniforms -----------------------------------------------------------------------------

    def uniform_location(self, program, name):
        return self._raw.glGetUniformLocation(program.glo, name.encode())

    def set_uniform(self, location, setter, count, data):
        """Give the uniform at ``location`` of the base program its value; False if GL refuses
        (type or size mismatch)."""
        name = self.locations.get(location)
        if name is None:
            return False
        raw = self._raw
        while raw.glGetError():
            pass
        self._call(setter, self.base.glo, location, count, data)
        if raw.glGetError():
            return False
        self.values.pop(name, None)   # replayed into later variants in the order they were set
        self.values[name] = (setter, count, data)
        for program in self.variants.values():
            if program is not self.base:
                self._give(program, name, setter, count, data)
        return True

    def _give(self, program, name, setter, count, data):
        location = self.uniform_location(program, name)
        if location >= 0:
            self._call(setter, program.glo, location, count, data)

    def _call(self, setter, glo, location, count, data):
        fn = getattr(self._raw, setter)
        if setter.startswith("glProgramUniformMatrix"):
            fn(glo, location, count, 0, data)
        else:
            fn(glo, location, count, data)

    def release(self):
        for program in self.variants.values():
            program.release()
        self.variants.clear()
        self._sampler_locations.clear()
        self.base = None


def _log_of(message):
    """The driver's log from moderngl's exception text (its header lines dropped)."""
    lines = [ln for ln in message.splitlines() if ln.strip() and not set(ln.strip()) <= {"="}
             and ln.strip() not in ("GLSL Compiler failed", "GLSL Linker failed", "vertex_shader", "fragment_shader",
                                           "Program")]
    return "\n".join(lines) + "\n"


class ProgramState:
    """One context's shader and program objects (one namespace, as GL 2.0) and generic attributes."""

    def __init__(self):
        self.objects = {}
        self.next_name = 1
        self.current = None          # the ProgramObject glUseProgram made current
        self.generic = [(0.0, 0.0, 0.0, 1.0)] * MAX_VERTEX_ATTRIBS   # glVertexAttrib's current values


def programs(ctx):
    if ctx.programs is None:
        ctx.programs = ProgramState()
    return ctx.programs


def _new(ctx, make):
    state = programs(ctx)
    name = state.next_name
    state.next_name += 1
    state.objects[name] = make(name)
    return name


def _object(ctx, name, fname, cls):
    """The ``cls`` object named ``name``: GL_INVALID_VALUE for no object, GL_INVALID_OPERATION for
    an object of the other kind (GL 2.0's rule)."""
    obj = programs(ctx).objects.get(int(name)) if int(name) else None
    if obj is None:
        record(ctx, c.GL_INVALID_VALUE, fname, f"{name} is not the name of a shader or program object")
        return None
    if not isinstance(obj, cls):
        what = "program" if cls is ProgramObject else "shader"
        record(ctx, c.GL_INVALID_OPERATION, fname, f"{name} is not a {what} object")
        return None
    return obj


def _text(value):
    return value.decode() if isinstance(value, (bytes, bytearray)) else str(value)


# --- shader objects ------------------------------------------------------------------------------

def glCreateShader(shaderType):
    ctx = checked("glCreateShader")
    if not ctx:
        return 0
    if shaderType not in _KINDS:
        record(ctx, c.GL_INVALID_ENUM, "glCreateShader",
               f"type must be GL_VERTEX_SHADER or GL_FRAGMENT_SHADER, got {enum_name(shaderType)}")
        return 0
    return _new(ctx, lambda name: ShaderObject(name, _KINDS[shaderType]))


def glShaderSource(shader, string, length=None, *rest):
    """glShaderSource(shader, source) as PyOpenGL takes it: a str or bytes, or a sequence of them
    (concatenated); the C form's count and length arguments are accepted too."""
    ctx = checked("glShaderSource")
    if not ctx:
        return
    if isinstance(string, (int, np.integer)) and not isinstance(string, bool):  # (shader, count, strings, lengths)
        string = length
    obj = _object(ctx, shader, "glShaderSource", ShaderObject)
    if obj is None:
        return
    parts = [string] if isinstance(string, (str, bytes, bytearray)) else list(string)
    obj.source = "".join(_text(p) for p in parts)


def glCompileShader(shader):
    ctx = checked("glCompileShader")
    if not ctx:
        return
    obj = _object(ctx, shader, "glCompileShader", ShaderObject)
    if obj is None:
        return
    try:
        stage = glsl.parse(obj.source, obj.kind)
        ok, log = _compile_alone(ctx, obj.kind, glsl.standalone(stage))
    except glsl.TranslationError as e:
        ok, log = False, f"{e}\n"
    obj.compiled, obj.log = ok, log
    obj.stage = stage if ok else None


def _compile_alone(ctx, kind, source):
    """Compile one stage with the driver: (status, info log)."""
    ctx.activate()
    raw = ctx.raw
    gl_kind = c.GL_VERTEX_SHADER if kind == "vertex" else c.GL_FRAGMENT_SHADER
    sh = raw.glCreateShader(gl_kind)
    try:
        text = ctypes.c_char_p(source.encode())
        raw.glShaderSource(sh, 1, ctypes.byref(text), None)
        raw.glCompileShader(sh)
        status, length = ctypes.c_int(), ctypes.c_int()
        raw.glGetShaderiv(sh, c.GL_COMPILE_STATUS, ctypes.byref(status))
        raw.glGetShaderiv(sh, c.GL_INFO_LOG_LENGTH, ctypes.byref(length))
        buf = ctypes.create_string_buffer(max(1, length.value))
        raw.glGetShaderInfoLog(sh, len(buf), None, buf)
        return bool(status.value), glsl.user_log(buf.value.decode(errors="replace"))
    finally:
        raw.glDeleteShader(sh)


def glDeleteShader(shader):
    ctx = checked("glDeleteShader")
    if not ctx or not int(shader):
        return
    obj = _object(ctx, shader, "glDeleteShader", ShaderObject)
    if obj is None:
        return
    obj.delete_pending = True
    if not obj.attached:
        del programs(ctx).objects[obj.name]


def glGetShaderiv(shader, pname, params=None):
    ctx = checked("glGetShaderiv")
    if not ctx:
        return None
    obj = _object(ctx, shader, "glGetShaderiv", ShaderObject)
    if obj is None:
        return None
    values = {c.GL_SHADER_TYPE: c.GL_VERTEX_SHADER if obj.kind == "vertex" else c.GL_FRAGMENT_SHADER,
              c.GL_DELETE_STATUS: int(obj.delete_pending), c.GL_COMPILE_STATUS: int(obj.compiled),
              c.GL_INFO_LOG_LENGTH: len(obj.log) + 1 if obj.log else 0,
              c.GL_SHADER_SOURCE_LENGTH: len(obj.source) + 1 if obj.source else 0}
    if pname not in values:
        return record(ctx, c.GL_INVALID_ENUM, "glGetShaderiv", f"pname {enum_name(pname)} is not a shader parameter")
    return _out(params, values[pname])


def _out(params, value):
    """PyOpenGL returns the value; a C-style caller's array gets it too."""
    if params is not None:
        try:
            params[0] = value
        except TypeError:
            pass
    return value


def _is(fname, cls):
    def call(name):
        ctx = checked(fname)
        return bool(ctx) and isinstance(programs(ctx).objects.get(int(name)), cls)
    call.__name__ = call.__qualname__ = fname
    return call


def _text_of(fname, cls, field):
    """glGetShaderInfoLog, glGetShaderSource, glGetProgramInfoLog: bytes, as PyOpenGL returns them
    (C's length and buffer arguments are accepted and ignored)."""
    def call(name, *c_args):
        ctx = checked(fname)
        obj = _object(ctx, name, fname, cls) if ctx else None
        return getattr(obj, field).encode() if obj is not None else b""
    call.__name__ = call.__qualname__ = fname
    return call


# --- program objects -------------------------------------------------------------------------------

def glCreateProgram():
    ctx = checked("glCreateProgram")
    if not ctx:
        return 0
    return _new(ctx, lambda name: ProgramObject(name, ctx.mgl, ctx.raw, ctx.flip_y))


def glAttachShader(program, shader):
    ctx = checked("glAttachShader")
    if not ctx:
        return
    prog = _object(ctx, program, "glAttachShader", ProgramObject)
    sh = prog and _object(ctx, shader, "glAttachShader", ShaderObject)
    if not sh:
        return
    if sh in prog.shaders:
        return record(ctx, c.GL_INVALID_OPERATION, "glAttachShader", f"shader {shader} is already attached")
    prog.shaders.append(sh)
    sh.attached += 1


def glDetachShader(program, shader):
    ctx = checked("glDetachShader")
    if not ctx:
        return
    prog = _object(ctx, program, "glDetachShader", ProgramObject)
    sh = prog and _object(ctx, shader, "glDetachShader", ShaderObject)
    if not sh:
        return
    if sh not in prog.shaders:
        return record(ctx, c.GL_INVALID_OPERATION, "glDetachShader", f"shader {shader} is not attached")
    _detach(ctx, prog, sh)


def _detach(ctx, prog, sh):
    prog.shaders.remove(sh)
    sh.attached -= 1
    if sh.delete_pending and not sh.attached:
        programs(ctx).objects.pop(sh.name, None)


def glGetAttachedShaders(program, *c_args):
    ctx = checked("glGetAttachedShaders")
    prog = _object(ctx, program, "glGetAttachedShaders", ProgramObject) if ctx else None
    return np.array([s.name for s in prog.shaders] if prog else [], np.uint32)


def glBindAttribLocation(program, index, name):
    ctx = checked("glBindAttribLocation")
    if not ctx:
        return
    prog = _object(ctx, program, "glBindAttribLocation", ProgramObject)
    if prog is None:
        return
    name = _text(name)
    if attrib_index(ctx, "glBindAttribLocation", index) is None:
        return
    if name.startswith("gl_"):
        return record(ctx, c.GL_INVALID_OPERATION, "glBindAttribLocation", f"{name} is a built-in attribute")
    prog.bindings[name] = int(index)


def glLinkProgram(program):
    ctx = checked("glLinkProgram")
    if not ctx:
        return
    prog = _object(ctx, program, "glLinkProgram", ProgramObject)
    if prog is None:
        return
    ctx.renderer.forget_programs()   # draws what is pending with the old executable
    ctx.activate()
    prog.link()


def glUseProgram(program):
    ctx = checked("glUseProgram")
    if not ctx:
        return
    state = programs(ctx)
    prog = None
    if int(program):
        prog = _object(ctx, program, "glUseProgram", ProgramObject)
        if prog is None:
            return
        if not prog.linked:
            return record(ctx, c.GL_INVALID_OPERATION, "glUseProgram", f"program {program} is not linked")
    if prog is state.current:
        return
    commit(ctx, SHADER)
    old, state.current = state.current, prog
    ctx.program = prog
    if old is not None and old.delete_pending:
        _delete_program(ctx, old)


def glDeleteProgram(program):
    ctx = checked("glDeleteProgram")
    if not ctx or not int(program):
        return
    prog = _object(ctx, program, "glDeleteProgram", ProgramObject)
    if prog is None:
        return
    prog.delete_pending = True
    if programs(ctx).current is not prog:
        _delete_program(ctx, prog)


def _delete_program(ctx, prog):
    for sh in list(prog.shaders):
        _detach(ctx, prog, sh)
    ctx.renderer.forget_programs()
    prog.release()
    programs(ctx).objects.pop(prog.name, None)


def glValidateProgram(program):
    ctx = checked("glValidateProgram")
    prog = _object(ctx, program, "glValidateProgram", ProgramObject) if ctx else None
    if prog is not None:
        prog.validated = prog.linked


def _active(prog, kind):
    if not prog.linked:
        return []
    out = []
    for name in prog.base:
        member = prog.base[name]
        if isinstance(member, kind):
            shown = "gl_" + name[len(glsl.PREFIX):] if glsl.is_builtin(name) else _user_name(prog, name)
            if shown.startswith("gl_") and kind is moderngl.Uniform and shown[3:].split("[")[0] in \
                    ("PointSizeFixed", "ViewportSize", "ViewportMargin", "AlphaRef"):
                continue
            size = member.array_length
            if kind is moderngl.Uniform and size > 1:
                shown += "[0]"
            out.append((shown, size, member.gl_type))
    return out


def _user_name(prog, name):
    """A name of the translated source as the user wrote it (each identifier of "s[0].field")."""
    back = {v: k for k, v in prog.renamed.items()}
    return re.sub(r"[A-Za-z_]\w*", lambda m: back.get(m.group(0), m.group(0)), name)


def glGetProgramiv(program, pname, params=None):
    ctx = checked("glGetProgramiv")
    if not ctx:
        return None
    prog = _object(ctx, program, "glGetProgramiv", ProgramObject)
    if prog is None:
        return None
    uniforms, attributes = _active(prog, moderngl.Uniform), _active(prog, moderngl.Attribute)
    values = {c.GL_DELETE_STATUS: int(prog.delete_pending), c.GL_LINK_STATUS: int(prog.linked),
              c.GL_VALIDATE_STATUS: int(prog.validated),
              c.GL_INFO_LOG_LENGTH: len(prog.log) + 1 if prog.log else 0,
              c.GL_ATTACHED_SHADERS: len(prog.shaders), c.GL_ACTIVE_UNIFORMS: len(uniforms),
              c.GL_ACTIVE_ATTRIBUTES: len(attributes),
              c.GL_ACTIVE_UNIFORM_MAX_LENGTH: max((len(n) + 1 for n, _, _ in uniforms), default=0),
              c.GL_ACTIVE_ATTRIBUTE_MAX_LENGTH: max((len(n) + 1 for n, _, _ in attributes), default=0)}
    if pname not in values:
        return record(ctx, c.GL_INVALID_ENUM, "glGetProgramiv", f"pname {enum_name(pname)} is not a program parameter")
    return _out(params, values[pname])


glIsShader, glIsProgram = _is("glIsShader", ShaderObject), _is("glIsProgram", ProgramObject)
glGetShaderInfoLog = _text_of("glGetShaderInfoLog", ShaderObject, "log")
glGetShaderSource = _text_of("glGetShaderSource", ShaderObject, "source")
glGetProgramInfoLog = _text_of("glGetProgramInfoLog", ProgramObject, "log")


def _get_active(kind, fname):
    def call(program, index, *c_args):
        ctx = checked(fname)
        prog = _object(ctx, program, fname, ProgramObject) if ctx else None
        if prog is None:
            return None
        active = _active(prog, kind)
        if not 0 <= int(index) < len(active):
            return record(ctx, c.GL_INVALID_VALUE, fname, f"index must be below {len(active)}, got {index}")
        name, size, gl_type = active[int(index)]
        return name.encode(), size, gl_type
    call.__name__ = call.__qualname__ = fname
    return call


glGetActiveUniform = _get_active(moderngl.Uniform, "glGetActiveUniform")
glGetActiveAttrib = _get_active(moderngl.Attribute, "glGetActiveAttrib")


def _linked(ctx, program, fname):
    prog = _object(ctx, program, fname, ProgramObject)
    if prog is not None and not prog.linked:
        record(ctx, c.GL_INVALID_OPERATION, fname, f"program {program} is not linked")
        return None
    return prog


def _translated(prog, name):
    return re.sub(r"[A-Za-z_]\w*", lambda m: prog.renamed.get(m.group(0), m.group(0)), name)


def glGetUniformLocation(program, name):
    ctx = checked("glGetUniformLocation")
    prog = _linked(ctx, program, "glGetUniformLocation") if ctx else None
    if prog is None:
        return -1
    name = _text(name)
    if name.startswith("gl_"):
        return -1
    ctx.activate()
    return prog.uniform_location(prog.base, _translated(prog, name))


def glGetAttribLocation(program, name):
    ctx = checked("glGetAttribLocation")
    prog = _linked(ctx, program, "glGetAttribLocation") if ctx else None
    if prog is None:
        return -1
    return prog.attributes.get(_translated(prog, _text(name)), -1)


# --- glUniform -------------------------------------------------------------------------------------------

def _uniform_call(fname, setter, size, dtype, vector, matrix=False):
    def call(location, *args):
        ctx = checked(fname)
        if not ctx:
            return
        prog = programs(ctx).current
        if prog is None:
            return record(ctx, c.GL_INVALID_OPERATION, fname, "no program is in use (glUseProgram)")
        if int(location) == -1:
            return
        if matrix:
            count, transpose, values = args if len(args) == 3 else (None, args[0], args[1])
            data = np.asarray(values, np.float32).reshape(-1, size, size)
            if transpose:
                data = data.transpose(0, 2, 1)
        elif vector:
            count, values = args if len(args) == 2 else (None, args[0])
            data = np.asarray(values, dtype).reshape(-1, size)
        else:
            if len(args) != size:
                raise TypeError(f"{fname} takes a location and {size} values, got {len(args)} values")
            data, count = np.asarray([args], dtype), None
        if count is not None and int(count) < 0:
            return record(ctx, c.GL_INVALID_VALUE, fname, f"count must be >= 0, got {count}")
        if count is not None:
            data = data[:int(count)]
        commit(ctx, NOTHING)
        ctx.activate()
        blob = np.ascontiguousarray(data).tobytes()
        if not prog.set_uniform(int(location), setter, len(data), blob):
            record(ctx, c.GL_INVALID_OPERATION, fname,
                   f"location {location} is no uniform of program {prog.name} that takes {fname}'s type and size")
    call.__name__ = call.__qualname__ = fname
    return call


def _install_uniforms(namespace):
    for size in (1, 2, 3, 4):
        for suffix, dtype in (("f", np.float32), ("i", np.int32)):
            setter = f"glProgramUniform{size}{suffix}v"
            namespace[f"glUniform{size}{suffix}"] = _uniform_call(f"glUniform{size}{suffix}", setter, size, dtype, False)
            namespace[f"glUniform{size}{suffix}v"] = _uniform_call(f"glUniform{size}{suffix}v", setter, size, dtype, True)
    for size in (2, 3, 4):
        namespace[f"glUniformMatrix{size}fv"] = _uniform_call(
            f"glUniformMatrix{size}fv", f"glProgramUniformMatrix{size}fv", size, np.float32, True, matrix=True)


_install_uniforms(globals())


def glGetUniformfv(program, location, params=None):
    return _get_uniform("glGetUniformfv", program, location, np.float32, params)


def glGetUniformiv(program, location, params=None):
    return _get_uniform("glGetUniformiv", program, location, np.int32, params)


def _get_uniform(fname, program, location, dtype, params):
    ctx = checked(fname)
    prog = _linked(ctx, program, fname) if ctx else None
    if prog is None:
        return None
    out = np.zeros(16, dtype)
    ctx.activate()
    getter = ctx.raw.glGetUniformfv if dtype == np.float32 else ctx.raw.glGetUniformiv
    while ctx.raw.glGetError():
        pass
    getter(prog.base.glo, int(location), out.ctypes.data)
    if ctx.raw.glGetError():
        return record(ctx, c.GL_INVALID_OPERATION, fname, f"location {location} is no uniform of program {program}")
    name = prog.locations.get(int(location))
    member = prog.base.get(name.split("[")[0], None) if name else None
    n = member.dimension if member is not None and hasattr(member, "dimension") else 1
    if params is not None:
        params[:n] = out[:n]
    return out[0] if n == 1 else out[:n]


# --- generic vertex attributes ------------------------------------------------------------------------------

def attrib_index(ctx, fname, index):
    """``index`` as a generic attribute's (an int), or None after GL_INVALID_VALUE."""
    if not 0 <= int(index) < MAX_VERTEX_ATTRIBS:
        record(ctx, c.GL_INVALID_VALUE, fname, f"index must be in [0, {MAX_VERTEX_ATTRIBS - 1}], got {index}")
        return None
    return int(index)


def set_generic(ctx, fname, index, values):
    """glVertexAttrib: attribute 0 is glVertex; others set the current value (and, inside glBegin
    with a program that reads it, the next vertex's)."""
    index = attrib_index(ctx, fname, index)
    if index is None:
        return
    v = tuple(float(x) for x in values) + (0.0, 0.0, 0.0, 1.0)[len(values):]
    if index == 0:
        return vertex.glVertex4f(*v)
    programs(ctx).generic[index] = v
    vertex.set_multi(generic_column(index), v)


def _attrib_call(fname, size, normalize=None, vector=False):
    def call(index, *args):
        ctx = _context.current()
        values = args[0] if vector else args
        if vector or len(args) != size:
            values = list(values) if vector else values
            if len(values) < size:
                raise TypeError(f"{fname} takes an index and {size} values, got {len(values)}")
            values = values[:size]
        if normalize is not None:
            info = np.iinfo(normalize)
            v = np.asarray(values, np.float64)
            values = v / info.max if info.min == 0 else np.maximum(v / info.max, -1.0)
        set_generic(ctx, fname, index, values)
    call.__name__ = call.__qualname__ = fname
    return call


def _install_attribs(namespace):
    for size in (1, 2, 3, 4):
        for suffix in ("f", "d", "s"):
            namespace[f"glVertexAttrib{size}{suffix}"] = _attrib_call(f"glVertexAttrib{size}{suffix}", size)
            namespace[f"glVertexAttrib{size}{suffix}v"] = _attrib_call(f"glVertexAttrib{size}{suffix}v", size, vector=True)
    for suffix in ("b", "i", "ub", "ui", "us"):
        namespace[f"glVertexAttrib4{suffix}v"] = _attrib_call(f"glVertexAttrib4{suffix}v", 4, vector=True)
    for suffix, dtype in (("b", np.int8), ("s", np.int16), ("i", np.int32), ("ub", np.uint8), ("us", np.uint16),
                          ("ui", np.uint32)):
        namespace[f"glVertexAttrib4N{suffix}v"] = _attrib_call(f"glVertexAttrib4N{suffix}v", 4, dtype, vector=True)
    namespace["glVertexAttrib4Nub"] = _attrib_call("glVertexAttrib4Nub", 4, np.uint8)


_install_attribs(globals())


def glGetVertexAttribfv(index, pname, params=None):
    from .arrays import generic_pointer

    ctx = checked("glGetVertexAttribfv")
    if not ctx or attrib_index(ctx, "glGetVertexAttribfv", index) is None:
        return None
    p = generic_pointer(ctx, int(index))
    values = {c.GL_CURRENT_VERTEX_ATTRIB: programs(ctx).generic[int(index)] if int(index) else (0.0, 0.0, 0.0, 1.0),
              c.GL_VERTEX_ATTRIB_ARRAY_ENABLED: int(p.enabled), c.GL_VERTEX_ATTRIB_ARRAY_SIZE: p.size,
              c.GL_VERTEX_ATTRIB_ARRAY_STRIDE: p.stride, c.GL_VERTEX_ATTRIB_ARRAY_TYPE: p.type,
              c.GL_VERTEX_ATTRIB_ARRAY_NORMALIZED: int(p.normalized),
              c.GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING: p.buffer or 0}
    if pname not in values:
        return record(ctx, c.GL_INVALID_ENUM, "glGetVertexAttribfv", f"pname {enum_name(pname)} is not accepted")
    return np.asarray(values[pname], np.float32)


def glGetVertexAttribiv(index, pname, params=None):
    value = glGetVertexAttribfv(index, pname)
    return None if value is None else value.astype(np.int32)


__all__ = [n for n in globals() if n.startswith("gl") and n not in ("glsl",)]
