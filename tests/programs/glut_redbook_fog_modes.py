# The Red Book's fog.c: five spheres going away from the eye in fog, the fog mode changed from
# GL_EXP to GL_EXP2 to GL_LINEAR ('f' key, here one step per timer tick), fog colour = clear colour.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

fogMode = GL_EXP
quadric = None


def init():
    global quadric
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.5, 0.5, 3.0, 0.0))
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0.1745, 0.01175, 0.01175, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.61424, 0.04136, 0.04136, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.727811, 0.626959, 0.626959, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 0.6 * 128.0)
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, fogMode)
    glFogfv(GL_FOG_COLOR, (0.5, 0.5, 0.5, 1.0))
    glFogf(GL_FOG_DENSITY, 0.35)
    glHint(GL_FOG_HINT, GL_DONT_CARE)
    glFogf(GL_FOG_START, 1.0)
    glFogf(GL_FOG_END, 5.0)
    glClearColor(0.5, 0.5, 0.5, 1.0)
    quadric = gluNewQuadric()


def renderSphere(x, y, z):
    glPushMatrix()
    glTranslatef(x, y, z)
    gluSphere(quadric, 0.4, 16, 12)
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    renderSphere(-2.0, -0.5, -1.0)
    renderSphere(-1.0, -0.5, -2.0)
    renderSphere(0.0, -0.5, -3.0)
    renderSphere(1.0, -0.5, -4.0)
    renderSphere(2.0, -0.5, -5.0)
    glFlush()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-2.5, 2.5, -2.5 * h / w, 2.5 * h / w, -10.0, 10.0)
    else:
        glOrtho(-2.5 * w / h, 2.5 * w / h, -2.5, 2.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global fogMode
    if key in (b"f", b"F"):
        fogMode = {GL_EXP: GL_EXP2, GL_EXP2: GL_LINEAR, GL_LINEAR: GL_EXP}[fogMode]
        glFogi(GL_FOG_MODE, fogMode)
        glutPostRedisplay()
    elif key == b"\x1b":
        sys.exit(0)


def tick(value):
    keyboard(b"f", 0, 0)
    glutTimerFunc(100, tick, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"fog")
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutTimerFunc(100, tick, 0)
glutMainLoop()
