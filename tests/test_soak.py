"""Soak: many frames that create and delete GL objects and change state, and many contexts created
and closed, must not leak -- resident memory after warm-up grows by at most 5% and the live object
counts (glcompat's and the driver's, glcompat.debug.live_objects) stay flat.

CI runs a bounded version; the full one is
    GLCOMPAT_SOAK_FRAMES=10000 GLCOMPAT_SOAK_CONTEXTS=1000 python -m pytest -m soak
"""
import os

import numpy as np
import pytest

import glcompat
import glcompat.debug
from glcompat.gl import *  # noqa: F403

FRAMES = int(os.environ.get("GLCOMPAT_SOAK_FRAMES", "600"))
CONTEXTS = int(os.environ.get("GLCOMPAT_SOAK_CONTEXTS", "60"))
GROWTH = 0.05   # the bound on resident memory after warm-up


def resident_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def frame(i, quad):
    """One frame: a new texture, display list and buffer object, each used and deleted, a GLSL
    program every tenth frame, and state that changes every frame."""
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_BLEND) if i % 2 else glDisable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, (GL_ONE_MINUS_SRC_ALPHA, GL_ONE)[i % 2])
    glFogf(GL_FOG_DENSITY, 0.1 + (i % 7) * 0.05)
    glEnable(GL_FOG) if i % 3 == 0 else glDisable(GL_FOG)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, (i % 5) / 5.0, 0.5, 1.0))
    glEnable(GL_LIGHTING) if i % 4 == 1 else glDisable(GL_LIGHTING)

    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    size = 4 << (i % 3)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 np.full((size, size, 4), i % 256, np.uint8))
    glEnable(GL_TEXTURE_2D)

    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glBegin(GL_TRIANGLES)
    glTexCoord2f(0, 0); glVertex2f(-0.5, -0.5)
    glTexCoord2f(1, 0); glVertex2f(0.5, -0.5)
    glTexCoord2f(0.5, 1); glVertex2f(0.0, 0.5 + (i % 10) / 40.0)
    glEnd()
    glEndList()
    glCallList(lst)

    buffer = glGenBuffers(1)
    glBindBuffer(GL_ARRAY_BUFFER, buffer)
    glBufferData(GL_ARRAY_BUFFER, quad.nbytes, quad, GL_STATIC_DRAW)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, None)
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
    glDisableClientState(GL_VERTEX_ARRAY)
    glBindBuffer(GL_ARRAY_BUFFER, 0)

    if i % 10 == 0:   # a GLSL program made, used and deleted: its generated variants go with it
        shaders = []
        for kind, source in ((GL_VERTEX_SHADER, "void main() { gl_Position = ftransform(); }"),
                             (GL_FRAGMENT_SHADER, f"void main() {{ gl_FragColor = vec4({i % 7} / 7.0); }}")):
            shader = glCreateShader(kind)
            glShaderSource(shader, source)
            glCompileShader(shader)
            shaders.append(shader)
        program = glCreateProgram()
        for shader in shaders:
            glAttachShader(program, shader)
            glDeleteShader(shader)
        glLinkProgram(program)
        glUseProgram(program)
        glCallList(lst)
        glBegin(GL_POINTS)
        glVertex2f(0.1, 0.1)
        glEnd()
        glUseProgram(0)
        glDeleteProgram(program)

    glDeleteBuffers(1, [buffer])
    glDeleteLists(lst, 1)
    glDeleteTextures([texture])
    glDisable(GL_TEXTURE_2D)
    if i % 50 == 0:
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE)


@pytest.mark.soak
def test_frames_that_create_and_delete_objects_do_not_leak():
    quad = np.array([-0.9, -0.9, 0.9, -0.9, 0.9, 0.9, -0.9, 0.9], np.float32)
    warm = max(50, FRAMES // 5)
    with glcompat.create_context(64, 64) as ctx:
        for i in range(warm):
            frame(i, quad)
        ctx.read_pixels()
        before, memory_before = glcompat.debug.live_objects(ctx), resident_bytes()
        for i in range(warm, warm + FRAMES):
            frame(i, quad)
        ctx.read_pixels()
        after, memory_after = glcompat.debug.live_objects(ctx), resident_bytes()
    growth = memory_after / memory_before - 1.0
    print(f"{FRAMES} frames: resident {memory_before / 2**20:.1f} -> {memory_after / 2**20:.1f} MiB "
          f"({growth:+.2%}); objects {before} -> {after}")
    assert after == before
    assert growth <= GROWTH


@pytest.mark.soak
def test_contexts_created_and_closed_do_not_leak():
    def one():
        with glcompat.create_context(32, 32):
            glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(48))
            glEnable(GL_TEXTURE_2D)
            glBegin(GL_TRIANGLES)
            glVertex2f(0, 0); glVertex2f(1, 0); glVertex2f(0, 1)
            glEnd()
            glFinish()
    warm = max(10, CONTEXTS // 5)
    for _ in range(warm):
        one()
    memory_before = resident_bytes()
    for _ in range(CONTEXTS):
        one()
    growth = resident_bytes() / memory_before - 1.0
    print(f"{CONTEXTS} contexts: resident {memory_before / 2**20:.1f} MiB, {growth:+.2%}")
    assert growth <= GROWTH
