# Multitexturing through PyOpenGL's ARB extension module, as the NeHe-era light-map demos do it: a
# base texture on unit 0 (GL_MODULATE), a luminance light map on unit 1 (GL_MODULATE, then GL_ADD
# and GL_DECAL with an RGBA decal as the frames go on), glMultiTexCoord2fARB per vertex.
import sys

from OpenGL.GL import *
from OpenGL.GL.ARB.multitexture import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

frame = 0
base = lightmap = decal = 0


def make(size, texel):
    return bytes(b for y in range(size) for x in range(size) for b in texel(x, y))


def init():
    global base, lightmap, decal
    if not glInitMultitextureARB():
        sys.exit("GL_ARB_multitexture is missing")
    base, lightmap, decal = glGenTextures(3)
    glBindTexture(GL_TEXTURE_2D, base)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 32, 32, GL_RGB, GL_UNSIGNED_BYTE,
                      make(32, lambda x, y: (180, 90 + 4 * (x % 8), 60) if (x // 8 + y // 4) % 2 else (220, 200, 170)))
    glBindTexture(GL_TEXTURE_2D, lightmap)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE,
                 make(16, lambda x, y: (max(0, 255 - 30 * ((x - 8) ** 2 + (y - 8) ** 2) // 8),)))
    glBindTexture(GL_TEXTURE_2D, decal)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 make(8, lambda x, y: (40, 200, 90, 255 if abs(x - y) < 2 else 0)))
    glClearColor(0.1, 0.1, 0.2, 1.0)
    glEnable(GL_DEPTH_TEST)


def bind_units(mode1, tex1):
    glActiveTextureARB(GL_TEXTURE0_ARB)
    glEnable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_2D, base)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glActiveTextureARB(GL_TEXTURE1_ARB)
    glEnable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_2D, tex1)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode1)


def wall(x0):
    glBegin(GL_QUADS)
    for (s, t), (x, y) in zip(((0, 0), (1, 0), (1, 1), (0, 1)), ((0, 0), (1.6, 0), (1.6, 1.6), (0, 1.6))):
        glMultiTexCoord2fARB(GL_TEXTURE0_ARB, 2 * s, 2 * t)
        glMultiTexCoord2fARB(GL_TEXTURE1_ARB, s, t)
        glVertex3f(x0 + x, y - 0.8, -0.3 * x)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.5)
    glRotatef(10.0 * frame, 0.0, 1.0, 0.0)
    glColor3f(1.0, 0.9, 0.8)
    mode1, tex1 = ((GL_MODULATE, lightmap), (GL_ADD, lightmap), (GL_DECAL, decal))[frame % 3]
    bind_units(mode1, tex1)
    wall(-1.7)
    glActiveTextureARB(GL_TEXTURE1_ARB)
    glDisable(GL_TEXTURE_2D)
    glActiveTextureARB(GL_TEXTURE0_ARB)
    wall(0.1)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(w) / h, 0.5, 20.0)
    glMatrixMode(GL_MODELVIEW)


def timer(value):
    global frame
    frame = value + 1
    glutPostRedisplay()
    glutTimerFunc(100, timer, frame)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"multitexture")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutTimerFunc(100, timer, 0)
glutMainLoop()
