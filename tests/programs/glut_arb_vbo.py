# Vertex buffer objects both ways PyOpenGL programs use them: OpenGL.arrays.vbo.VBO wrapping a numpy
# array (bind, pointer with the VBO as offset, unbind) and the raw ARB entry points from
# OpenGL.GL.ARB.vertex_buffer_object (glGenBuffersARB, glBufferDataARB, an element buffer and
# byte offsets into an interleaved buffer); a lit grid and a spinning fan.
import ctypes
import sys

import numpy as np
from OpenGL.arrays import vbo
from OpenGL.GL import *
from OpenGL.GL.ARB.vertex_buffer_object import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 0.0
grid = None
fan_buffer = index_buffer = 0
index_count = 0


def make_grid(n=8):
    rows = []
    for j in range(n):
        for i in range(n):
            x, z = i / (n - 1) * 2 - 1, j / (n - 1) * 2 - 1
            rows.append((x, 0.15 * np.sin(3 * x) * np.cos(2 * z), z))
    return np.array(rows, np.float32)


def init():
    global grid, fan_buffer, index_buffer, index_count
    if not glInitVertexBufferObjectARB():
        sys.exit("no GL_ARB_vertex_buffer_object")
    glClearColor(0.1, 0.1, 0.1, 1.0)
    glEnable(GL_DEPTH_TEST)
    grid = vbo.VBO(make_grid())
    n = 8
    strip = [j * n + i + k * n for j in range(n - 1) for i in range(n) for k in (1, 0)]
    index_count = len(strip)
    index_buffer = glGenBuffersARB(1)
    glBindBufferARB(GL_ELEMENT_ARRAY_BUFFER_ARB, index_buffer)
    glBufferDataARB(GL_ELEMENT_ARRAY_BUFFER_ARB, np.array(strip, np.uint16), GL_STATIC_DRAW_ARB)
    glBindBufferARB(GL_ELEMENT_ARRAY_BUFFER_ARB, 0)
    fan = [(0.0, 0.0, 1.0, 1.0, 1.0, 0.0)]
    for k in range(13):
        a = k * 2 * np.pi / 12
        fan.append((np.cos(a), np.sin(a), 0.0, 0.5 + 0.5 * np.cos(a), 0.3, 0.5 + 0.5 * np.sin(a)))
    fan_buffer = glGenBuffersARB(1)
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, fan_buffer)
    glBufferDataARB(GL_ARRAY_BUFFER_ARB, np.array(fan, np.float32), GL_STATIC_DRAW_ARB)
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, 0)


def draw_grid():
    glColor3f(0.3, 0.8, 0.5)
    grid.bind()
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, grid)
    glBindBufferARB(GL_ELEMENT_ARRAY_BUFFER_ARB, index_buffer)
    for row in range(7):
        glDrawElements(GL_TRIANGLE_STRIP, 16, GL_UNSIGNED_SHORT, ctypes.c_void_p(row * 16 * 2))
    glBindBufferARB(GL_ELEMENT_ARRAY_BUFFER_ARB, 0)
    grid.unbind()
    glDisableClientState(GL_VERTEX_ARRAY)


def draw_fan():
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, fan_buffer)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(3, GL_FLOAT, 24, None)
    glColorPointer(3, GL_FLOAT, 24, ctypes.c_void_p(12))
    glDrawArrays(GL_TRIANGLE_FAN, 0, 14)
    glDisableClientState(GL_COLOR_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, 0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 1.6, 2.6, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    draw_grid()
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glTranslatef(0.0, 0.6, 0.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    glScalef(0.5, 0.5, 0.5)
    draw_fan()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50.0, w / float(h), 0.5, 20.0)
    glMatrixMode(GL_MODELVIEW)


def timer(value):
    global angle
    angle += 25.0
    glutPostRedisplay()
    glutTimerFunc(100, timer, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"vbo")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutTimerFunc(100, timer, 0)
glutMainLoop()
