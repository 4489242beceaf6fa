"""The PyOpenGL shim (glcompat.shim): PyOpenGL's module tree, names and exceptions on glcompat,
checked against PyOpenGL itself."""
import importlib
import sys

import numpy as np
import pytest

import glcompat
import glcompat.shim

# PyOpenGL's internal modules and tables, which glcompat's OpenGL.GL does not imitate (selection and
# feedback appear once PyOpenGL's glRenderMode has imported them)
PYOPENGL_INTERNALS = {"ARRAY_TYPE_TO_CONSTANT", "contextdata", "converters", "exceptional", "glget", "images",
                      "imaging", "platform", "pointers", "vboimplementation", "wrapper", "selection", "feedback"}


@pytest.fixture
def shim():
    glcompat.shim.install()
    yield sys.modules["OpenGL"]
    glcompat.shim.uninstall()


def _pyopengl_names(module):
    real = importlib.import_module(module)
    return {n for n in dir(real) if not n.startswith("_")}


def test_star_import_of_opengl_gl_gives_pyopengls_names():
    real = _pyopengl_names("OpenGL.GL")
    glcompat.shim.install()
    try:
        ours = set(sys.modules["OpenGL.GL"].__all__)
    finally:
        glcompat.shim.uninstall()
    assert real - ours <= PYOPENGL_INTERNALS and len(real - ours) >= 11
    assert importlib.import_module("OpenGL.GL").glBegin.__module__.startswith("OpenGL")   # PyOpenGL is back


IMPORTS = ["OpenGL.GL", "OpenGL.GLU", "OpenGL.GLUT", "OpenGL.GLUT.freeglut", "OpenGL.error", "OpenGL.constants",
           "OpenGL.arrays", "OpenGL.arrays.vbo", "OpenGL.arrays.arraydatatype", "OpenGL._bytes", "OpenGL.extensions",
           "OpenGL.GL.shaders", "OpenGL.GL.ARB.multitexture", "OpenGL.GL.ARB.vertex_buffer_object",
           "OpenGL.GL.EXT.fog_coord", "OpenGL.GL.EXT.texture_filter_anisotropic", "OpenGL.GL.ARB.texture_env_combine",
           "OpenGL.GL.ARB.shader_objects", "OpenGL.GL.NV.register_combiners", "OpenGL.GL.VERSION.GL_1_3"]


@pytest.mark.parametrize("name", IMPORTS)
def test_every_import_that_works_with_pyopengl_works(shim, name):
    """Each import gives the shim's module (glcompat's own, or one the shim made: never a PyOpenGL file)."""
    module = importlib.import_module(name)
    origin = getattr(module, "__file__", None) or ""
    assert origin == "" or "glcompat" in origin, origin
    assert "site-packages/OpenGL" not in origin


@pytest.mark.parametrize("name", ["OpenGL.GL.ARB.multitexture", "OpenGL.GL.ARB.vertex_buffer_object",
                                  "OpenGL.GL.EXT.fog_coord", "OpenGL.GL.EXT.texture_filter_anisotropic",
                                  "OpenGL.GL.ARB.texture_env_combine", "OpenGL.GL.ARB.texture_cube_map"])
def test_extension_modules_hold_pyopengls_names_and_say_they_are_available(name):
    real = {n for n in _pyopengl_names(name) if n.startswith(("gl", "GL_"))}
    glcompat.shim.install()
    try:
        module = importlib.import_module(name)
        ours = {n for n in dir(module) if n.startswith(("gl", "GL_"))}
        init = next(n for n in ours if n.startswith("glInit"))
        with glcompat.create_context(8, 8):
            assert getattr(module, init)() is True, init
    finally:
        glcompat.shim.uninstall()
    assert real <= ours, real - ours


def test_an_extension_glcompat_lacks_imports_says_so_and_refuses_calls(shim):
    from OpenGL.GL.ARB.shader_objects import glInitShaderObjectsARB
    import OpenGL.GL.ARB.shader_objects as objects

    assert glInitShaderObjectsARB() is False
    assert not objects.glCreateShaderObjectARB
    with pytest.raises(NotImplementedError, match="GL_ARB_shader_objects is not emulated"):
        objects.glCreateShaderObjectARB()


def test_pyopengls_exceptions_are_glcompats(shim):
    import OpenGL.error
    from OpenGL.GL import GL_TEXTURE_2D, glBindTexture, glClear, GL_COLOR_BUFFER_BIT

    with pytest.raises(OpenGL.error.NoContext):
        glClear(GL_COLOR_BUFFER_BIT)
    with glcompat.create_context(4, 4), pytest.raises(OpenGL.error.Error) as info:
        glBindTexture(GL_TEXTURE_2D + 1, 1)
    assert isinstance(info.value, OpenGL.error.GLError) and info.value.err == 0x0500


def test_error_checking_flag_is_glcompats(shim):
    import OpenGL

    OpenGL.ERROR_CHECKING = False
    try:
        assert glcompat.ERROR_CHECKING is False
    finally:
        OpenGL.ERROR_CHECKING = True
    assert glcompat.ERROR_CHECKING is True


VBO_PROGRAM = """
from OpenGL.GL import *
from OpenGL.arrays import vbo
import numpy as np

def draw():
    data = np.array([[-0.9, -0.8, 1, 0, 0], [0.8, -0.7, 0, 1, 0], [0.1, 0.9, 0, 0, 1]], 'f')
    buffer = vbo.VBO(data)
    buffer.bind()
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(2, GL_FLOAT, 20, buffer)
    glColorPointer(3, GL_FLOAT, 20, buffer + 8)
    glDrawArrays(GL_TRIANGLES, 0, 3)
    buffer.unbind()
    glDisableClientState(GL_VERTEX_ARRAY)
    glDisableClientState(GL_COLOR_ARRAY)
"""


def test_a_vbo_program_draws_what_pyopengl_draws(mesa, tmp_path):
    from oracle import agreement
    from conftest import BAR

    path = tmp_path / "vbo_program.py"
    path.write_text(VBO_PROGRAM)
    real = {}
    exec(compile(VBO_PROGRAM, str(path), "exec"), real)
    expected, _ = mesa.render(lambda g, u: real["draw"](), 48, 48)
    glcompat.shim.install()
    try:
        ours = {}
        exec(compile(VBO_PROGRAM, str(path), "exec"), ours)
        with glcompat.create_context(48, 48) as ctx:
            ours["draw"]()
            got = ctx.read_pixels()
    finally:
        glcompat.shim.uninstall()
    share, worst = agreement(got, expected)
    assert expected[..., :3].any() and share >= BAR, (share, worst)
    assert len(np.unique(got.reshape(-1, 4), axis=0)) > 20     # the colours come through the buffer
