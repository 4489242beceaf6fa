# Red Book style lighting: three lights on a row of spheres and a floor -- a white directional light,
# a red positional light with quadratic attenuation and a blue spot light (cutoff, exponent,
# direction), specular material with shininess, a local viewer and a global ambient term.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

quadric = None


def init():
    global quadric
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.1, 0.1, 0.1, 1.0))
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.6, 0.6, 0.6, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (1.0, 0.2, 0.2, 1.0))
    glLightfv(GL_LIGHT1, GL_SPECULAR, (1.0, 0.5, 0.5, 1.0))
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.5)
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1)
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.05)
    glLightfv(GL_LIGHT2, GL_DIFFUSE, (0.3, 0.4, 1.0, 1.0))
    glLightfv(GL_LIGHT2, GL_AMBIENT, (0.0, 0.0, 0.1, 1.0))
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 25.0)
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 8.0)
    for light in (GL_LIGHT0, GL_LIGHT1, GL_LIGHT2):
        glEnable(light)
    quadric = gluNewQuadric()
    gluQuadricNormals(quadric, GLU_SMOOTH)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, float(w) / h, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def floor():
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.7, 0.7, 0.7, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))
    glNormal3f(0.0, 1.0, 0.0)
    glBegin(GL_QUADS)
    for i in range(-4, 4):
        for j in range(-4, 2):
            glVertex3f(i, -1.0, j)
            glVertex3f(i, -1.0, j + 1)
            glVertex3f(i + 1, -1.0, j + 1)
            glVertex3f(i + 1, -1.0, j)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    gluLookAt(0.0, 2.0, 7.0, 0.0, -0.3, 0.0, 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, (-1.0, 1.0, 1.0, 0.0))
    glLightfv(GL_LIGHT1, GL_POSITION, (1.5, 0.5, 1.5, 1.0))
    glLightfv(GL_LIGHT2, GL_POSITION, (-1.0, 3.0, 0.5, 1.0))
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, (0.3, -1.0, -0.2))
    floor()
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)
    for i, colour in enumerate(((0.8, 0.8, 0.2, 1.0), (0.2, 0.8, 0.3, 1.0), (0.9, 0.9, 0.9, 1.0))):
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour)
        glPushMatrix()
        glTranslatef(-2.0 + 2.0 * i, -0.3, 0.0)
        gluSphere(quadric, 0.7, 24, 16)
        glPopMatrix()
    glPopMatrix()
    glutSwapBuffers()


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(sys.argv[0].encode())
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
