# Transparency done properly, as the blending tutorials teach it: opaque objects first with depth
# writes, then translucent quads sorted back to front by their eye-space depth and drawn with
# glDepthMask(GL_FALSE) and GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA; the panes orbit, so the order
# changes between frames.
import sys
from math import cos, radians, sin

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

step = 0
quadric = None
PANES = ((1.0, 0.2, 0.2, 0.5), (0.2, 1.0, 0.3, 0.4), (0.3, 0.4, 1.0, 0.6), (1.0, 1.0, 0.2, 0.35))


def init():
    global quadric
    glClearColor(0.15, 0.15, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    glEnable(GL_LIGHT0)
    quadric = gluNewQuadric()


def pane_positions():
    out = []
    for i, colour in enumerate(PANES):
        a = radians(step * 25.0 + i * 90.0)
        out.append(((1.6 * cos(a), 0.2 * i - 0.3, 1.6 * sin(a)), colour))
    return out


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 1.5, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glEnable(GL_LIGHTING)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.8, 0.8, 1.0))
    gluSphere(quadric, 0.8, 24, 16)
    glDisable(GL_LIGHTING)
    modelview = glGetDoublev(GL_MODELVIEW_MATRIX)
    def eye_z(p):
        return p[0] * modelview[0][2] + p[1] * modelview[1][2] + p[2] * modelview[2][2] + modelview[3][2]
    panes = sorted(pane_positions(), key=lambda pc: eye_z(pc[0]))
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glDepthMask(GL_FALSE)
    for (x, y, z), colour in panes:
        glColor4fv(colour)
        glBegin(GL_QUADS)
        glVertex3f(x - 0.7, y - 0.5, z)
        glVertex3f(x + 0.7, y - 0.5, z)
        glVertex3f(x + 0.7, y + 0.5, z)
        glVertex3f(x - 0.7, y + 0.5, z)
        glEnd()
    glDepthMask(GL_TRUE)
    glDisable(GL_BLEND)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(w) / float(h), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def idle():
    global step
    step += 1
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"sorted transparency")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
