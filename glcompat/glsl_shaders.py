"""PyOpenGL's ``OpenGL.GL.shaders`` conveniences over glcompat's GLSL entry points, with its
exceptions and messages: compileShader raises ShaderCompilationError with the info log,
compileProgram links (and validates), raising ShaderLinkError / ShaderValidationError, and returns
a ShaderProgram -- an int usable as a ``with`` block that glUseProgram's it."""
from . import gl


class ShaderCompilationError(RuntimeError):
    """A shader did not compile: (message with the info log, source, shader type)."""


class ShaderValidationError(RuntimeError):
    """glValidateProgram said no."""


class ShaderLinkError(RuntimeError):
    """The program did not link."""


class ShaderProgram(int):
    """A linked program's name, as PyOpenGL returns it."""

    def __enter__(self):
        gl.glUseProgram(self)
        return self

    def __exit__(self, *exc):
        gl.glUseProgram(0)

    def check_validate(self):
        gl.glValidateProgram(self)
        if not gl.glGetProgramiv(self, gl.GL_VALIDATE_STATUS):
            raise ShaderValidationError(f"Validation failure ({gl.GL_FALSE}): {gl.glGetProgramInfoLog(self)}")
        return self

    def check_linked(self):
        if not gl.glGetProgramiv(self, gl.GL_LINK_STATUS):
            raise ShaderLinkError(f"Link failure ({gl.GL_FALSE}): {gl.glGetProgramInfoLog(self)}")
        return self

    def retrieve(self):
        raise NotImplementedError("ShaderProgram.retrieve: program binaries are not emulated")


def compileShader(source, shaderType):
    """A compiled shader of ``shaderType`` from ``source`` (a str, bytes, or a sequence of them)."""
    if isinstance(source, (str, bytes)):
        source = [source]
    shader = gl.glCreateShader(shaderType)
    gl.glShaderSource(shader, source)
    gl.glCompileShader(shader)
    result = gl.glGetShaderiv(shader, gl.GL_COMPILE_STATUS)
    if not result:
        raise ShaderCompilationError(f"Shader compile failure ({result}): {gl.glGetShaderInfoLog(shader)}",
                                     source, shaderType)
    return shader


def compileProgram(*shaders, **named):
    """Link ``shaders`` into a program (``validate=False`` skips glValidateProgram); they are
    detached afterwards, as PyOpenGL does."""
    program = gl.glCreateProgram()
    for shader in shaders:
        gl.glAttachShader(program, shader)
    program = ShaderProgram(program)
    gl.glLinkProgram(program)
    if named.get("validate", True):
        program.check_validate()
    program.check_linked()
    for shader in shaders:
        gl.glDeleteShader(shader)
    return program


glUseProgram = gl.glUseProgram
glCreateShader, glShaderSource, glCompileShader = gl.glCreateShader, gl.glShaderSource, gl.glCompileShader
glCreateProgram, glAttachShader, glLinkProgram = gl.glCreateProgram, gl.glAttachShader, gl.glLinkProgram
glGetUniformLocation, glGetAttribLocation = gl.glGetUniformLocation, gl.glGetAttribLocation
GL_VERTEX_SHADER, GL_FRAGMENT_SHADER = gl.GL_VERTEX_SHADER, gl.GL_FRAGMENT_SHADER

__all__ = ["ShaderCompilationError", "ShaderValidationError", "ShaderLinkError", "ShaderProgram", "compileShader",
           "compileProgram", "glUseProgram", "glCreateShader", "glShaderSource", "glCompileShader",
           "glCreateProgram", "glAttachShader", "glLinkProgram", "glGetUniformLocation", "glGetAttribLocation",
           "GL_VERTEX_SHADER", "GL_FRAGMENT_SHADER"]
