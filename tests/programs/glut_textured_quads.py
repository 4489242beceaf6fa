# A NeHe-style texture program: a checkerboard texture built in Python, mipmapped with GLU, drawn on
# quads with a timer that moves them, and a special-key handler.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

offset = 0.0
texture = None


def make_texture():
    global texture
    size = 32
    data = bytearray()
    for y in range(size):
        for x in range(size):
            on = ((x // 4) + (y // 4)) % 2
            data += bytes((230, 200, 40) if on else (30, 60, 160))
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, size, size, GL_RGB, GL_UNSIGNED_BYTE, bytes(data))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_TEXTURE_2D)
    for i in range(3):
        glPushMatrix()
        glTranslatef(-1.2 + 1.2 * i + offset, 0.0, -3.0 - 2.0 * i)
        glBegin(GL_QUADS)
        glTexCoord2f(0.0, 0.0); glVertex3f(-0.5, -0.5, 0.0)
        glTexCoord2f(2.0, 0.0); glVertex3f(0.5, -0.5, 0.0)
        glTexCoord2f(2.0, 2.0); glVertex3f(0.5, 0.5, 0.0)
        glTexCoord2f(0.0, 2.0); glVertex3f(-0.5, 0.5, 0.0)
        glEnd()
        glPopMatrix()
    glutSwapBuffers()


def timer(value):
    global offset
    offset += 0.05
    glutPostRedisplay()
    glutTimerFunc(16, timer, value + 1)


def special(key, x, y):
    global offset
    if key == GLUT_KEY_LEFT:
        offset -= 0.1


if __name__ == "__main__":
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
    glutInitWindowSize(120, 90)
    glutCreateWindow(b"textured quads")
    make_texture()
    glutDisplayFunc(display)
    glutTimerFunc(16, timer, 0)
    glutSpecialFunc(special)
    glutMainLoop()
