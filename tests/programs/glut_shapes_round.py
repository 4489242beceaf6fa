# GLUT's round shapes in the style of the classic shape demos: each frame the solid sphere, cone,
# cylinder and torus on the top row and their wire frames below, turning; frames alternate between
# lit (one light, colour material) and unlit.
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

frame = 0
SHAPES = (
    (glutSolidSphere, glutWireSphere, (0.8, 16, 12)),
    (glutSolidCone, glutWireCone, (0.7, 1.4, 12, 4)),
    (glutSolidCylinder, glutWireCylinder, (0.6, 1.2, 12, 3)),
    (glutSolidTorus, glutWireTorus, (0.25, 0.6, 10, 16)),
)


def init():
    glClearColor(0.1, 0.1, 0.2, 1.0)
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-4.0, 4.0, -2.0, 2.0, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    if frame % 2 == 0:
        glEnable(GL_LIGHTING)
    else:
        glDisable(GL_LIGHTING)
    for i, (solid, wire, args) in enumerate(SHAPES):
        for row, draw in ((1.0, solid), (-1.0, wire)):
            glLoadIdentity()
            glTranslatef(-3.0 + 2.0 * i, row, 0.0)
            glRotatef(20.0 + 25.0 * frame, 1.0, 0.0, 0.0)
            glRotatef(30.0 * i + 10.0 * frame, 0.0, 1.0, 0.0)
            glColor3f(0.3 + 0.2 * i, 0.8 - 0.15 * i, 0.5)
            draw(*args)
    glutSwapBuffers()


def idle():
    global frame
    frame += 1
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(240, 120)
glutCreateWindow(b"round shapes")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
