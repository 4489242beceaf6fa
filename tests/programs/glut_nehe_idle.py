# NeHe lesson 4 as PyOpenGL ports write it: the display function is also the idle function, and it
# turns the triangle and the quad a little every time it draws.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

rtri = 0.0
rquad = 0.0


def InitGL(width, height):
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearDepth(1.0)
    glDepthFunc(GL_LESS)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(width) / float(height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def ReSizeGLScene(width, height):
    if height == 0:
        height = 1
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(width) / float(height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def DrawGLScene():
    global rtri, rquad
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(-1.5, 0.0, -6.0)
    glRotatef(rtri, 0.0, 1.0, 0.0)
    glBegin(GL_TRIANGLES)
    glColor3f(1.0, 0.0, 0.0); glVertex3f(0.0, 1.0, 0.0)
    glColor3f(0.0, 1.0, 0.0); glVertex3f(-1.0, -1.0, 0.0)
    glColor3f(0.0, 0.0, 1.0); glVertex3f(1.0, -1.0, 0.0)
    glEnd()
    glLoadIdentity()
    glTranslatef(1.5, 0.0, -6.0)
    glRotatef(rquad, 1.0, 0.0, 0.0)
    glColor3f(0.3, 0.5, 1.0)
    glBegin(GL_QUADS)
    glVertex3f(-1.0, 1.0, 0.0)
    glVertex3f(1.0, 1.0, 0.0)
    glVertex3f(1.0, -1.0, 0.0)
    glVertex3f(-1.0, -1.0, 0.0)
    glEnd()
    rtri = rtri + 25.0
    rquad = rquad - 20.0
    glutSwapBuffers()


def keyPressed(*args):
    if args[0] == b"\x1b":
        sys.exit()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(160, 120)
    glutInitWindowPosition(0, 0)
    glutCreateWindow(b"NeHe lesson 4")
    glutDisplayFunc(DrawGLScene)
    glutIdleFunc(DrawGLScene)
    glutReshapeFunc(ReSizeGLScene)
    glutKeyboardFunc(keyPressed)
    InitGL(160, 120)
    glutMainLoop()


main()
