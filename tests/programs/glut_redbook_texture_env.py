# Texture environments as the Red Book's texbind.c and the texture-env demos show them: one RGBA
# checker on four quads with GL_MODULATE, GL_DECAL, GL_BLEND (GL_TEXTURE_ENV_COLOR) and GL_REPLACE
# over a smooth-shaded colour; then LUMINANCE, ALPHA and INTENSITY textures with the same modes,
# one format per frame as a key would switch them.
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

frame = 0
textures = {}
FORMATS = (GL_RGBA, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY)
MODES = (GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE)


def checker(size=16):
    texels = bytearray()
    for y in range(size):
        for x in range(size):
            on = (x // 4 + y // 4) % 2
            texels += bytes((255, 220, 40, 230) if on else (40, 90, 250, 90))
    return bytes(texels)


def init():
    glClearColor(0.25, 0.25, 0.25, 0.0)
    glShadeModel(GL_SMOOTH)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    image = checker()
    for fmt in FORMATS:
        textures[fmt] = glGenTextures(1)
        glBindTexture(GL_TEXTURE_2D, textures[fmt])
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexImage2D(GL_TEXTURE_2D, 0, fmt, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, image)
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.9, 0.3, 0.6, 1.0))
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)


def quad(x, y):
    glBegin(GL_QUADS)
    glColor4f(1.0, 0.2, 0.2, 1.0); glTexCoord2f(0.0, 0.0); glVertex2f(x, y)
    glColor4f(0.2, 1.0, 0.2, 0.8); glTexCoord2f(1.0, 0.0); glVertex2f(x + 70, y)
    glColor4f(0.2, 0.2, 1.0, 0.6); glTexCoord2f(1.0, 1.0); glVertex2f(x + 70, y + 50)
    glColor4f(1.0, 1.0, 1.0, 1.0); glTexCoord2f(0.0, 1.0); glVertex2f(x, y + 50)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_2D, textures[FORMATS[frame % len(FORMATS)]])
    for i, mode in enumerate(MODES):
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode)
        quad(5 + 78 * (i % 2), 5 + 58 * (i // 2))
    glDisable(GL_TEXTURE_2D)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, w, 0.0, h, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def idle():
    global frame
    frame += 1
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA)
glutInitWindowSize(160, 120)
glutCreateWindow(b"texture environments")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
