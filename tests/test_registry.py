"""The entry-point registry: every GL 1.0-1.5 name is there, emulated or a stub that says so; list
behaviour, aliases and glGet names as the registry states them."""
import importlib

import numpy as np
import pytest

import glcompat
import glcompat.glu
from glcompat import constants as c
from glcompat import gl, registry
from glcompat.gl_names import name_of

PYOPENGL_VERSIONS = ["GL_1_0", "GL_1_1", "GL_1_2", "GL_1_3", "GL_1_4", "GL_1_5"]


def _pyopengl_names():
    names = set()
    for version in PYOPENGL_VERSIONS:
        module = importlib.import_module(f"OpenGL.raw.GL.VERSION.{version}")
        names |= {n for n in dir(module) if n.startswith("gl") and callable(getattr(module, n))}
    return sorted(names)


PYOPENGL_NAMES = _pyopengl_names()


def test_every_gl_1_x_name_pyopengl_exports_is_emulated_or_says_it_is_not(ctx):
    assert len(PYOPENGL_NAMES) > 400
    stubs = 0
    for name in PYOPENGL_NAMES:
        assert hasattr(gl, name), name
        entry = gl.REGISTRY[name]
        fn = getattr(gl, name)
        if entry.status == registry.EMULATED:
            assert not getattr(fn, "__glcompat_stub__", False), name
        else:
            stubs += 1
            with pytest.raises(NotImplementedError, match=name):
                fn()
    assert 0 < stubs < len(PYOPENGL_NAMES) / 2


def test_the_emulated_calls_include_the_chapters():
    for name in ("glTexImage2D", "glTexGeni", "glFogf", "glBlendFunc", "glBegin", "glEnd", "glTexEnvf",
                 "glBindTexture", "glGenTextures", "glDepthMask", "glAlphaFunc"):
        assert gl.REGISTRY[name].status == registry.EMULATED, name


def test_aliases_are_the_core_functions():
    for alias in ("glActiveTextureARB", "glMultiTexCoord2fARB", "glBindBufferARB", "glGenBuffersARB",
                  "glFogCoordfEXT", "glBlendEquationEXT", "glBlendColorEXT", "glBindTextureEXT"):
        core = alias[:-3]
        assert getattr(gl, alias) is getattr(gl, core), alias
        assert alias in gl.REGISTRY[core].aliases


def test_list_behaviour_follows_the_spec():
    entries = gl.REGISTRY
    for name in ("glGenLists", "glReadPixels", "glPixelStorei", "glGenTextures", "glFinish", "glGetFloatv",
                 "glIsEnabled", "glVertexPointer", "glBufferData"):
        assert entries[name].in_lists == registry.EXECUTED, name
    for name in ("glTexImage2D", "glEnable", "glLightfv", "glBindTexture", "glMultMatrixf", "glClear"):
        assert entries[name].in_lists == registry.COMPILED, name
    for name in ("glVertex3f", "glColor4ub", "glBegin", "glDrawArrays", "glRectf"):
        assert entries[name].in_lists == registry.GEOMETRY, name
    assert entries["glBlendFunc"].group == c.GL_COLOR_BUFFER_BIT
    assert entries["glTexEnvi"].group == c.GL_TEXTURE_BIT
    assert entries["glColor3f"].group == c.GL_CURRENT_BIT


def _mipmap_in_a_list(g, glu):
    """A textured quad drawn before and after calling a list that holds gluBuild2DMipmaps: GL
    compiles the glTexImage2D calls GLU makes, so the texture has no image until the call."""
    tex = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, tex)
    g.glEnable(g.GL_TEXTURE_2D)
    image = np.zeros((8, 8, 3), np.uint8)
    image[..., 0] = 255
    image[::2, ::2, 2] = 200
    name = g.glGenLists(1)
    g.glNewList(name, g.GL_COMPILE)
    glu.gluBuild2DMipmaps(g.GL_TEXTURE_2D, g.GL_RGB, 8, 8, g.GL_RGB, g.GL_UNSIGNED_BYTE, image)
    g.glEndList()

    def quad(x0):
        g.glBegin(g.GL_QUADS)
        for (s, t), (x, y) in zip(((0, 0), (1, 0), (1, 1), (0, 1)), ((x0, -1), (x0 + 0.9, -1), (x0 + 0.9, 1), (x0, 1))):
            g.glTexCoord2f(s, t)
            g.glVertex2f(x, y)
        g.glEnd()
    g.glColor3f(0, 1, 0)
    quad(-1.0)              # no image yet: texturing is off for an incomplete texture -- green
    g.glCallList(name)
    quad(0.1)               # now the mipmaps exist -- red and blue texels, modulated by green


def test_glu_mipmaps_inside_a_list_are_compiled_into_it(differential):
    got, expected, *_ = differential(_mipmap_in_a_list, 32, 32)
    assert (expected[16, 4] == (0, 255, 0, 255)).all()   # the left quad: untextured


def test_every_get_name_the_registry_lists_answers_as_mesa_does(ctx, mesa):
    """Every glGet name the registry gives for an emulated call is answered -- with Mesa's value in
    a fresh context (PyOpenGL's glGetFloatv on Mesa's compatibility profile; float32 tolerance)."""
    pnames = sorted({p for e in gl.REGISTRY.values() if e.status == registry.EMULATED for p in e.gets})
    assert len(pnames) > 60
    ours = {p: np.atleast_1d(np.asarray(gl.glGetFloatv(p), np.float64)).ravel() for p in pnames}
    with mesa.session(8, 8):
        from OpenGL import GL

        theirs = {p: np.atleast_1d(np.asarray(GL.glGetFloatv(p), np.float64)).ravel() for p in pnames}
    differ = [name_of(p) for p in pnames if ours[p].shape != theirs[p].shape
              or not np.allclose(ours[p], theirs[p], atol=1e-6)
              and p not in (c.GL_VIEWPORT, c.GL_SCISSOR_BOX)]   # our fixture is 64x64, Mesa's 8x8
    assert not differ, differ


def test_stubs_name_their_feature():
    with pytest.raises(NotImplementedError, match=r"glSecondaryColor3f is not emulated yet by glcompat \(secondary colours\)"):
        gl.glSecondaryColor3f(1.0, 0.0, 0.0)
    with pytest.raises(NotImplementedError, match=r"glColorTable is not emulated by glcompat \(the imaging subset\)"):
        gl.glColorTable(0, 0, 0, 0, 0, None)
