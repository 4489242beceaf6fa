# Two-sided lighting, as the Red Book shows it: an open cylinder (gluCylinder without caps) whose
# inside gets GL_BACK material of its own with GL_LIGHT_MODEL_TWO_SIDE; a clip plane cuts it open so
# the inside shows.  A timer turns it one step a tick.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

spin = 0
quadric = None


def init():
    global quadric
    glClearColor(0.2, 0.2, 0.2, 0.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.5, 0.1, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0)
    glMaterialfv(GL_BACK, GL_DIFFUSE, (0.1, 0.4, 0.9, 1.0))
    glMaterialfv(GL_BACK, GL_AMBIENT, (0.0, 0.1, 0.3, 1.0))
    quadric = gluNewQuadric()
    gluQuadricNormals(quadric, GLU_SMOOTH)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -10.0, 10.0)
    else:
        glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 3.0, 0.0))
    glRotatef(20.0, 1.0, 0.0, 0.0)
    glRotatef(spin, 0.0, 1.0, 0.0)
    glClipPlane(GL_CLIP_PLANE0, (0.0, 0.0, -1.0, 0.3))
    glEnable(GL_CLIP_PLANE0)
    glPushMatrix()
    glRotatef(-90.0, 1.0, 0.0, 0.0)
    glTranslatef(0.0, 0.0, -1.0)
    gluCylinder(quadric, 0.8, 0.8, 2.0, 32, 6)
    glPopMatrix()
    glDisable(GL_CLIP_PLANE0)
    glPopMatrix()
    glutSwapBuffers()


def timer(value):
    global spin
    spin = (spin + 15) % 360
    glutPostRedisplay()
    glutTimerFunc(100, timer, 0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"two-sided lighting")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutTimerFunc(100, timer, 0)
glutMainLoop()
