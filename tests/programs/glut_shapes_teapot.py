# The Red Book's teapot scene, in miniature: a solid teapot, lit with a specular highlight and a
# checker texture on its patches (freeglut gives the solid teapot texture coordinates), beside a
# wire teapot drawn unlit (stippled every other frame), both turning.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 0.0


def checker():
    rows = []
    for i in range(8):
        for j in range(8):
            value = 255 if (i + j) % 2 else 90
            rows.extend((value, value, 255 - value // 2))
    return bytes(rows)


def init():
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    glEnable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.7, 0.5, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker())
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, float(w) / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 1.5, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glPushMatrix()
    glTranslatef(-1.3, 0.0, 0.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_TEXTURE_2D)
    glutSolidTeapot(1.0)
    glDisable(GL_TEXTURE_2D)
    glDisable(GL_LIGHTING)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(1.3, 0.0, 0.0)
    glRotatef(-angle, 0.0, 1.0, 0.0)
    glColor3f(0.4, 0.9, 0.6)
    if int(angle / 35.0) % 2:
        glEnable(GL_LINE_STIPPLE)
        glLineStipple(1, 0xE4E4)
    glutWireTeapot(0.8)
    glDisable(GL_LINE_STIPPLE)
    glPopMatrix()
    glutSwapBuffers()


def idle():
    global angle
    angle += 35.0
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(200, 100)
glutCreateWindow(b"teapots")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
