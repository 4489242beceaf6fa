# Display lists as the Red Book's list.c and torus.c use them: glGenLists for a block of lists, a
# torus compiled once, a list that calls other lists (nested), glListBase + glCallLists over a byte
# string of offsets, state changes (colour, translation) recorded in the lists; spun by a timer.
import sys
from math import cos, pi, sin

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

base = 0
torus = 0
angle = 0.0


def make_torus(numc, numt):
    for i in range(numc):
        glBegin(GL_QUAD_STRIP)
        for j in range(numt + 1):
            for k in (1, 0):
                s = (i + k) % numc + 0.5
                t = j % numt
                x = (1 + 0.1 * cos(s * 2 * pi / numc)) * cos(t * 2 * pi / numt)
                y = (1 + 0.1 * cos(s * 2 * pi / numc)) * sin(t * 2 * pi / numt)
                z = 0.1 * sin(s * 2 * pi / numc)
                glVertex3f(x, y, z)
        glEnd()


def init():
    global base, torus
    torus = glGenLists(1)
    glNewList(torus, GL_COMPILE)
    make_torus(8, 25)
    glEndList()
    base = glGenLists(4)
    for i, colour in enumerate(((1.0, 0.2, 0.2), (0.2, 1.0, 0.2), (0.3, 0.3, 1.0))):
        glNewList(base + i, GL_COMPILE)
        glColor3fv(colour)
        glCallList(torus)
        glTranslatef(0.9, 0.0, 0.0)
        glEndList()
    glNewList(base + 3, GL_COMPILE)
    glPushMatrix()
    glScalef(0.5, 0.5, 0.5)
    glCallList(base + 2)
    glCallList(base + 0)
    glPopMatrix()
    glEndList()
    glShadeModel(GL_FLAT)
    glClearColor(0.0, 0.0, 0.0, 0.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0, 0, 10, 0, 0, 0, 0, 1, 0)
    glRotatef(angle, 1.0, 0.0, 0.0)
    glPushMatrix()
    glTranslatef(-1.8, 0.8, 0.0)
    glListBase(base)
    glCallLists(b"\x00\x01\x02\x01")
    glPopMatrix()
    glTranslatef(-0.5, -1.5, 0.0)
    glCallList(base + 3)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(30, float(w) / float(h), 1.0, 100.0)
    glMatrixMode(GL_MODELVIEW)


def timer(value):
    global angle
    angle = (angle + 30.0) % 360
    glutPostRedisplay()
    glutTimerFunc(100, timer, value)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutInitWindowSize(160, 120)
glutCreateWindow(b"display lists")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutTimerFunc(100, timer, 0)
glutMainLoop()
