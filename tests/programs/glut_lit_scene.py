# A classic PyOpenGL + GLUT program in the style of the well-known tutorials: a lit, rotating pair
# of quadrics with an idle callback, a reshape callback and a keyboard handler.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 30.0
quadric = None


def init():
    global quadric
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    glEnable(GL_COLOR_MATERIAL)
    glShadeModel(GL_SMOOTH)
    quadric = gluNewQuadric()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(w) / float(h), 0.5, 20.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 1.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    glColor3f(0.8, 0.3, 0.2)
    glPushMatrix()
    glTranslatef(-0.8, 0.0, 0.0)
    gluSphere(quadric, 0.7, 32, 24)
    glPopMatrix()
    glColor3f(0.2, 0.5, 0.9)
    glPushMatrix()
    glTranslatef(0.9, -0.6, 0.0)
    glRotatef(-90.0, 1.0, 0.0, 0.0)
    gluCylinder(quadric, 0.5, 0.0, 1.4, 24, 4)
    glPopMatrix()
    glutSwapBuffers()


def idle():
    global angle
    angle += 2.0
    glutPostRedisplay()


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(120, 90)
glutCreateWindow(b"lit scene")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutKeyboardFunc(keyboard)
glutMainLoop()
