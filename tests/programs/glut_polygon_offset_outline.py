# Polygon offset outlines, the Red Book's polyoff.c way: a lit filled sphere pushed back with
# GL_POLYGON_OFFSET_FILL, then the same quadric drawn as lines in black on top (GL_LINE polygon
# mode, lighting off) -- hidden-line style; the factor and units change between frames.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

spinx, spiny = 30.0, 0.0
polyfactor, polyunits = 1.0, 1.0
quadric = None
sphere = 0


def init():
    global quadric, sphere
    glClearColor(0.9, 0.9, 0.9, 0.0)
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    glEnable(GL_LIGHT0)
    quadric = gluNewQuadric()
    sphere = glGenLists(1)
    glNewList(sphere, GL_COMPILE)
    gluSphere(quadric, 1.0, 16, 12)
    glEndList()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(0.0, 0.0, -4.0)
    glRotatef(spinx, 1.0, 0.0, 0.0)
    glRotatef(spiny, 0.0, 1.0, 0.0)
    glEnable(GL_LIGHTING)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.6, 0.7, 0.9, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(polyfactor, polyunits)
    glCallList(sphere)
    glDisable(GL_POLYGON_OFFSET_FILL)
    glDisable(GL_LIGHTING)
    glColor3f(0.0, 0.0, 0.0)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glCallList(sphere)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(w) / float(h), 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def timer(value):
    global spiny, polyfactor, polyunits
    spiny += 20.0
    polyfactor += 0.5
    polyunits += 1.0
    glutPostRedisplay()
    glutTimerFunc(100, timer, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"polyoff")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutTimerFunc(100, timer, 0)
glutMainLoop()
