# The Red Book's varray.c ideas: client-side vertex and colour arrays drawn with glDrawArrays,
# glDrawElements over an index list, glArrayElement inside glBegin/glEnd, and glInterleavedArrays
# with GL_C3F_V3F; numpy arrays as PyOpenGL programs pass them.  The shapes wobble by frame count.
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *

frame = 0
vertices = np.array([[25, 25], [100, 325], [175, 25], [175, 325], [250, 25], [325, 325]], dtype=np.int32)
colors = np.array([[1.0, 0.2, 0.2], [0.2, 0.2, 1.0], [0.8, 1.0, 0.2],
                   [0.75, 0.75, 0.75], [0.35, 0.35, 0.35], [0.5, 0.5, 0.5]], dtype=np.float32)
interleaved = np.array([1.0, 0.2, 1.0, 100.0, 100.0, 0.0,
                        1.0, 0.2, 0.2, 0.0, 200.0, 0.0,
                        1.0, 1.0, 0.2, 100.0, 300.0, 0.0,
                        0.2, 1.0, 0.2, 200.0, 300.0, 0.0,
                        0.2, 1.0, 1.0, 300.0, 200.0, 0.0,
                        0.2, 0.2, 1.0, 200.0, 100.0, 0.0], dtype=np.float32)
indices = np.array([0, 1, 3, 4], dtype=np.uint8)


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    shift = np.int32(4 * frame)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(2, GL_INT, 0, vertices + shift)
    glColorPointer(3, GL_FLOAT, 0, colors)
    glDrawArrays(GL_TRIANGLES, 0, 3)
    glPushMatrix()
    glTranslatef(200.0, 0.0, 0.0)
    glDrawElements(GL_TRIANGLE_STRIP, 4, GL_UNSIGNED_BYTE, indices)
    glBegin(GL_LINE_LOOP)
    for i in (0, 2, 4):
        glArrayElement(i)
    glEnd()
    glPopMatrix()
    glDisableClientState(GL_COLOR_ARRAY)
    glPushMatrix()
    glTranslatef(250.0 + 6 * frame, 0.0, 0.0)
    glScalef(0.6, 0.6, 1.0)
    glInterleavedArrays(GL_C3F_V3F, 0, interleaved)
    glDrawArrays(GL_POLYGON, 0, 6)
    glPopMatrix()
    glDisableClientState(GL_VERTEX_ARRAY)
    glDisableClientState(GL_COLOR_ARRAY)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, 480.0, 0.0, 360.0, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)


def idle():
    global frame
    frame += 1
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(160, 120)
glutCreateWindow(b"varray")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
