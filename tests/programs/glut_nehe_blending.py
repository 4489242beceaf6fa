# NeHe lesson 8: a glass cube -- blending with GL_SRC_ALPHA, GL_ONE and the depth test off, faces
# drawn in whatever order they come (unsorted additive transparency), over a textured background.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

xrot, yrot = 20.0, 30.0
texture = 0
FACES = (((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
         ((0, 0, -1), ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1))),
         ((0, 1, 0), ((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1))),
         ((0, -1, 0), ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1))),
         ((1, 0, 0), ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1))),
         ((-1, 0, 0), ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1))))
UV = ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0))


def glass_texture(size=32):
    data = bytearray()
    for y in range(size):
        for x in range(size):
            v = 255 if (x % 8 == 0 or y % 8 == 0) else 120 + (x ^ y) * 3
            data += bytes((v // 2, v * 3 // 4 % 256, v % 256))
    return size, bytes(data)


def init():
    global texture
    size, image = glass_texture()
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST)
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, size, size, GL_RGB, GL_UNSIGNED_BYTE, image)
    glEnable(GL_TEXTURE_2D)
    glShadeModel(GL_SMOOTH)
    glClearColor(0.05, 0.05, 0.1, 0.0)
    glClearDepth(1.0)
    glDepthFunc(GL_LEQUAL)
    glLightfv(GL_LIGHT1, GL_AMBIENT, (0.5, 0.5, 0.5, 1.0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT1, GL_POSITION, (0.0, 0.0, 2.0, 1.0))
    glEnable(GL_LIGHT1)
    glEnable(GL_LIGHTING)
    glColor4f(1.0, 1.0, 1.0, 0.5)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE)
    glEnable(GL_BLEND)
    glDisable(GL_DEPTH_TEST)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(h), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)
    glRotatef(xrot, 1.0, 0.0, 0.0)
    glRotatef(yrot, 0.0, 1.0, 0.0)
    glBegin(GL_QUADS)
    for normal, corners in FACES:
        glNormal3fv(normal)
        for uv, corner in zip(UV, corners):
            glTexCoord2fv(uv)
            glVertex3fv(corner)
    glEnd()
    glutSwapBuffers()


def timer(value):
    global xrot, yrot
    xrot += 6.0
    yrot += 9.0
    glutPostRedisplay()
    glutTimerFunc(100, timer, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"NeHe lesson 8: blending")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutTimerFunc(100, timer, 0)
glutMainLoop()
