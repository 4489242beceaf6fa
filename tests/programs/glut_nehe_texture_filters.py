# NeHe lesson 7 as PyOpenGL ports write it: a lit, textured cube with three textures of the same
# image (GL_NEAREST, GL_LINEAR and gluBuild2DMipmaps with GL_LINEAR_MIPMAP_NEAREST), switched with
# the 'f' key -- here every frame -- and 'l' toggling the light; the cube turns in the idle function.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

xrot = yrot = 0.0
xspeed, yspeed = 7.0, 11.0
z = -5.0
filter = 0
textures = []
LightAmbient = (0.5, 0.5, 0.5, 1.0)
LightDiffuse = (1.0, 1.0, 1.0, 1.0)
LightPosition = (0.0, 0.0, 2.0, 1.0)
FACES = (((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
         ((0, 0, -1), ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1))),
         ((0, 1, 0), ((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1))),
         ((0, -1, 0), ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1))),
         ((1, 0, 0), ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1))),
         ((-1, 0, 0), ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1))))
UV = ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0))


def crate_image(size=64):
    data = bytearray()
    for y in range(size):
        for x in range(size):
            edge = x < 4 or y < 4 or x >= size - 4 or y >= size - 4 or abs(x - y) < 3
            grain = (x * 7 + y * 3) % 23
            data += bytes((150, 110, 60)) if edge else bytes((200 + grain, 160 + grain, 90))
    return size, bytes(data)


def LoadGLTextures():
    global textures
    size, image = crate_image()
    textures = glGenTextures(3)
    for tex, filt in zip(textures[:2], (GL_NEAREST, GL_LINEAR)):
        glBindTexture(GL_TEXTURE_2D, tex)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filt)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filt)
        glTexImage2D(GL_TEXTURE_2D, 0, 3, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    glBindTexture(GL_TEXTURE_2D, textures[2])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST)
    gluBuild2DMipmaps(GL_TEXTURE_2D, 3, size, size, GL_RGB, GL_UNSIGNED_BYTE, image)


def InitGL(Width, Height):
    LoadGLTextures()
    glEnable(GL_TEXTURE_2D)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearDepth(1.0)
    glDepthFunc(GL_LESS)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glLightfv(GL_LIGHT1, GL_AMBIENT, LightAmbient)
    glLightfv(GL_LIGHT1, GL_DIFFUSE, LightDiffuse)
    glLightfv(GL_LIGHT1, GL_POSITION, LightPosition)
    glEnable(GL_LIGHT1)
    glEnable(GL_LIGHTING)


def ReSizeGLScene(Width, Height):
    glViewport(0, 0, Width, max(Height, 1))
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(max(Height, 1)), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def DrawGLScene():
    global xrot, yrot
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, z)
    glRotatef(xrot, 1.0, 0.0, 0.0)
    glRotatef(yrot, 0.0, 1.0, 0.0)
    glBindTexture(GL_TEXTURE_2D, textures[filter])
    glBegin(GL_QUADS)
    for normal, corners in FACES:
        glNormal3f(*normal)
        for uv, corner in zip(UV, corners):
            glTexCoord2f(*uv)
            glVertex3f(*corner)
    glEnd()
    xrot += xspeed
    yrot += yspeed
    glutSwapBuffers()


def idle():
    keyPressed(b"f", 0, 0)
    DrawGLScene()


def keyPressed(key, x, y):
    global filter
    if key == b"\x1b":
        sys.exit()
    elif key == b"f":
        filter = (filter + 1) % 3
    elif key == b"l":
        if glIsEnabled(GL_LIGHTING):
            glDisable(GL_LIGHTING)
        else:
            glEnable(GL_LIGHTING)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutInitWindowPosition(0, 0)
glutCreateWindow(b"NeHe lesson 7")
glutDisplayFunc(DrawGLScene)
glutIdleFunc(idle)
glutReshapeFunc(ReSizeGLScene)
glutKeyboardFunc(keyPressed)
InitGL(160, 120)
glutMainLoop()
