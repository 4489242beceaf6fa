# NeHe lesson 18 style: quadrics with gluQuadricTexture and gluQuadricNormals -- a textured, lit
# sphere, cylinder, disk and partial disk, one object per frame as the space bar would switch them.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

xrot, yrot = 10.0, 20.0
part1, part2 = 0.0, 60.0
obj = 0
quadratic = None
texture = 0


def make_texture(size=64):
    data = bytearray()
    for y in range(size):
        for x in range(size):
            band = (y * 6 // size) % 2
            data += bytes((40 + 3 * x, 120 + 100 * band, 250 - 3 * y))
    return size, bytes(data)


def InitGL(Width, Height):
    global quadratic, texture
    size, image = make_texture()
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, size, size, GL_RGB, GL_UNSIGNED_BYTE, image)
    glEnable(GL_TEXTURE_2D)
    glShadeModel(GL_SMOOTH)
    glClearColor(0.0, 0.0, 0.0, 0.5)
    glClearDepth(1.0)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LEQUAL)
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)
    glLightfv(GL_LIGHT1, GL_AMBIENT, (0.5, 0.5, 0.5, 1.0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT1, GL_POSITION, (0.0, 0.0, 2.0, 1.0))
    glEnable(GL_LIGHT1)
    glEnable(GL_LIGHTING)
    quadratic = gluNewQuadric()
    gluQuadricNormals(quadratic, GLU_SMOOTH)
    gluQuadricTexture(quadratic, GL_TRUE)


def ReSizeGLScene(Width, Height):
    glViewport(0, 0, Width, Height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def DrawGLScene():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)
    glRotatef(xrot, 1.0, 0.0, 0.0)
    glRotatef(yrot, 0.0, 1.0, 0.0)
    if obj == 0:
        glTranslatef(0.0, 0.0, -1.0)
        gluCylinder(quadratic, 1.0, 1.0, 2.5, 32, 32)
    elif obj == 1:
        gluDisk(quadratic, 0.5, 1.5, 32, 32)
    elif obj == 2:
        gluSphere(quadratic, 1.3, 32, 32)
    else:
        gluPartialDisk(quadratic, 0.5, 1.5, 32, 32, part1, part2 - part1)
    glutSwapBuffers()


def idle():
    global xrot, yrot, obj, part2
    xrot += 13.0
    yrot += 17.0
    obj = (obj + 1) % 4
    part2 += 40.0
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"NeHe lesson 18")
glutDisplayFunc(DrawGLScene)
glutIdleFunc(idle)
glutReshapeFunc(ReSizeGLScene)
InitGL(160, 120)
glutMainLoop()
