# A 3-D scene with a 2-D HUD on top, the way game-style GLUT programs draw one: the scene lit and
# depth-tested, then glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT), both matrix
# stacks pushed, glOrtho in window pixels, a translucent panel, a health bar and a frame counter
# made of boxes; glPopAttrib restores what the scene needs.  Timer-driven.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

ticks = 0
width, height = 160, 120
quadric = None


def init():
    global quadric
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    quadric = gluNewQuadric()


def reshape(w, h):
    global width, height
    width, height = w, max(h, 1)
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50.0, float(width) / height, 0.5, 50.0)
    glMatrixMode(GL_MODELVIEW)


def scene():
    glLoadIdentity()
    gluLookAt(0.0, 2.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glRotatef(ticks * 12.0, 0.0, 1.0, 0.0)
    for i in range(4):
        glPushMatrix()
        glRotatef(i * 90.0, 0.0, 1.0, 0.0)
        glTranslatef(1.8, 0.0, 0.0)
        glColor3f(0.3 + 0.2 * i, 0.8 - 0.15 * i, 0.4)
        gluSphere(quadric, 0.6, 20, 14)
        glPopMatrix()


def hud():
    glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT)
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    glOrtho(0, width, 0, height, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    glColor4f(0.1, 0.2, 0.6, 0.6)
    glRecti(4, 4, width - 4, 26)
    health = 0.9 - 0.2 * (ticks % 4)
    glColor4f(1.0 - health, health, 0.1, 0.9)
    glRectf(10.0, 10.0, 10.0 + 80.0 * health, 20.0)
    glColor3f(1.0, 1.0, 1.0)
    glBegin(GL_LINE_LOOP)
    glVertex2f(9.5, 9.5); glVertex2f(90.5, 9.5); glVertex2f(90.5, 20.5); glVertex2f(9.5, 20.5)
    glEnd()
    for i in range(ticks % 6 + 1):
        glRecti(width - 12 - 8 * i, 10, width - 6 - 8 * i, 20)
    glPopMatrix()
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    glPopAttrib()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    scene()
    hud()
    glutSwapBuffers()


def timer(value):
    global ticks
    ticks += 1
    glutPostRedisplay()
    glutTimerFunc(100, timer, 0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"HUD")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutTimerFunc(100, timer, 0)
glutMainLoop()
