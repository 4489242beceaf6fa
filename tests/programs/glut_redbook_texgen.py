# The Red Book's texgen.c: a 1-D stripe texture generated onto a lit sphere with GL_OBJECT_LINEAR
# and a slanted plane, then GL_EYE_LINEAR (the stripes stay with the eye as the object turns), the
# modes switching by timer ticks as the 'e' and 'o' keys would; single buffered.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

stripeImageWidth = 32
xequalzero = (1.0, 0.0, 0.0, 0.0)
slanted = (1.0, 1.0, 1.0, 0.0)
currentCoeff = xequalzero
currentGenMode = GL_OBJECT_LINEAR
currentPlane = GL_OBJECT_PLANE
tick = 0
quadric = None


def makeStripeImage():
    data = bytearray()
    for j in range(stripeImageWidth):
        data += bytes((255 if j <= 4 else 0, 0 if j <= 4 else 255, 0, 255))
    return bytes(data)


def init():
    global quadric
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    texName = glGenTextures(1)
    glBindTexture(GL_TEXTURE_1D, texName)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, stripeImageWidth, 0, GL_RGBA, GL_UNSIGNED_BYTE, makeStripeImage())
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, currentGenMode)
    glTexGenfv(GL_S, currentPlane, currentCoeff)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_1D)
    glEnable(GL_CULL_FACE)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glFrontFace(GL_CCW)
    glCullFace(GL_BACK)
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0)
    quadric = gluNewQuadric()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(45.0 + 30.0 * tick, 0.0, 0.0, 1.0)
    glRotatef(20.0, 1.0, 0.0, 0.0)
    glScalef(1.0, 1.3, 1.0)
    gluSphere(quadric, 2.0, 28, 20)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-3.5, 3.5, -3.5 * h / w, 3.5 * h / w, -3.5, 3.5)
    else:
        glOrtho(-3.5 * w / h, 3.5 * w / h, -3.5, 3.5, -3.5, 3.5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global currentGenMode, currentPlane, currentCoeff
    if key in (b"e", b"E"):
        currentGenMode, currentPlane = GL_EYE_LINEAR, GL_EYE_PLANE
    elif key in (b"o", b"O"):
        currentGenMode, currentPlane = GL_OBJECT_LINEAR, GL_OBJECT_PLANE
    elif key in (b"s", b"S"):
        currentCoeff = slanted
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, currentGenMode)
    glTexGenfv(GL_S, currentPlane, currentCoeff)
    glutPostRedisplay()


def timer(value):
    global tick
    tick += 1
    keyboard((b"s", b"e", b"o")[value % 3], 0, 0)
    glutTimerFunc(100, timer, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"texgen")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutTimerFunc(100, timer, 0)
glutMainLoop()
