# A GL 2.0 program of the "modern" kind of its time: vertex data in a buffer object read through
# generic attributes (glBindAttribLocation, glVertexAttribPointer with offsets into an interleaved
# VBO), the matrices as glUniformMatrix4fv uniforms, a texture read through a sampler uniform, and
# glDrawElements -- no fixed-function state in the shaders at all.
import math
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *
from OpenGL.arrays import vbo

VERTEX = """
#version 120
attribute vec3 position;
attribute vec2 uv;
attribute vec3 color;
uniform mat4 mvp;
varying vec2 v_uv;
varying vec3 v_color;
void main() {
    v_uv = uv;
    v_color = color;
    gl_Position = mvp * vec4(position, 1.0);
}
"""

FRAGMENT = """
#version 120
uniform sampler2D image;
uniform float mixing;
varying vec2 v_uv;
varying vec3 v_color;
void main() {
    vec4 texel = texture2D(image, v_uv);
    gl_FragColor = vec4(mix(v_color, texel.rgb, mixing), 1.0);
}
"""

program = None
buffer = None
indices = np.array([0, 1, 2, 2, 3, 0, 4, 5, 6, 6, 7, 4], np.uint16)
t = 0.0


def compile_shader(kind, source):
    shader = glCreateShader(kind)
    glShaderSource(shader, source)
    glCompileShader(shader)
    if not glGetShaderiv(shader, GL_COMPILE_STATUS):
        raise RuntimeError(glGetShaderInfoLog(shader))
    return shader


def init():
    global program, buffer
    program = glCreateProgram()
    glAttachShader(program, compile_shader(GL_VERTEX_SHADER, VERTEX))
    glAttachShader(program, compile_shader(GL_FRAGMENT_SHADER, FRAGMENT))
    glBindAttribLocation(program, 0, "position")
    glBindAttribLocation(program, 1, "uv")
    glBindAttribLocation(program, 2, "color")
    glLinkProgram(program)
    if not glGetProgramiv(program, GL_LINK_STATUS):
        raise RuntimeError(glGetProgramInfoLog(program))
    # position (3), uv (2), colour (3): two quads
    data = np.array([
        [-1.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0], [1.0, -1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0],
        [1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0], [-1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0],
        [-0.5, -0.5, 0.5, 0.0, 0.0, 0.3, 0.3, 0.3], [0.5, -0.5, 0.5, 2.0, 0.0, 0.9, 0.9, 0.9],
        [0.5, 0.5, 0.5, 2.0, 2.0, 0.6, 0.2, 0.7], [-0.5, 0.5, 0.5, 0.0, 2.0, 0.2, 0.7, 0.6]], np.float32)
    buffer = vbo.VBO(data)
    texels = np.zeros((16, 16, 3), np.uint8)
    texels[(np.arange(16)[:, None] // 4 + np.arange(16)[None, :] // 4) % 2 == 0] = (250, 220, 40)
    texels[..., 2] += np.arange(16, dtype=np.uint8)[None, :] * 8
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, texels)
    glClearColor(0.05, 0.05, 0.1, 1.0)
    glEnable(GL_DEPTH_TEST)


def perspective(fovy, aspect, near, far):
    f = 1.0 / math.tan(math.radians(fovy) / 2.0)
    return np.array([[f / aspect, 0, 0, 0], [0, f, 0, 0],
                     [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)], [0, 0, -1, 0]], np.float32)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    c, s = math.cos(t), math.sin(t)
    model = np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, -4.0], [0, 0, 0, 1]], np.float32)
    mvp = perspective(40.0, 120.0 / 90.0, 1.0, 10.0) @ model
    glUseProgram(program)
    glUniformMatrix4fv(glGetUniformLocation(program, "mvp"), 1, GL_TRUE, mvp)
    glUniform1i(glGetUniformLocation(program, "image"), 0)
    glUniform1f(glGetUniformLocation(program, "mixing"), 0.3 + 0.2 * math.sin(3 * t))
    buffer.bind()
    stride = 8 * 4
    for index, size, offset in ((0, 3, 0), (1, 2, 12), (2, 3, 20)):
        glEnableVertexAttribArray(index)
        glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride, buffer + offset)
    glDrawElements(GL_TRIANGLES, len(indices), GL_UNSIGNED_SHORT, indices)
    for index in range(3):
        glDisableVertexAttribArray(index)
    buffer.unbind()
    glUseProgram(0)
    glutSwapBuffers()


def idle():
    global t
    t += 0.35
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(120, 90)
glutCreateWindow(b"buffer objects and attributes")
init()
glutDisplayFunc(display)
glutIdleFunc(idle)
glutMainLoop()
