# NeHe lesson 26: a reflection with the stencil buffer -- the floor marks the stencil, the ball is
# drawn mirrored (glScalef(1, -1, 1), a clip plane at the floor, the light mirrored too) where the
# stencil is set, then the floor is blended over it and the ball drawn for real.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

LightPos = [2.0, 3.0, 3.0, 1.0]
xrot, yrot, height = 10.0, 0.0, 1.2
q = None


def InitGL():
    global q
    glShadeModel(GL_SMOOTH)
    glClearColor(0.2, 0.5, 1.0, 1.0)
    glClearDepth(1.0)
    glClearStencil(0)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LEQUAL)
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.7, 0.7, 0.7, 1.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT0, GL_POSITION, LightPos)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHTING)
    q = gluNewQuadric()
    gluQuadricNormals(q, GL_SMOOTH)


def DrawObject():
    glColor3f(1.0, 1.0, 1.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.9, 0.4, 0.2, 1.0))
    gluSphere(q, 0.35, 24, 16)
    glPushMatrix()
    glTranslatef(0.0, -0.5, 0.0)
    glRotatef(-90.0, 1.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.3, 0.8, 0.3, 1.0))
    gluCylinder(q, 0.1, 0.1, 0.3, 12, 1)
    glPopMatrix()


def DrawFloor():
    glBegin(GL_QUADS)
    glNormal3f(0.0, 1.0, 0.0)
    glVertex3f(-2.0, 0.0, 2.0)
    glVertex3f(2.0, 0.0, 2.0)
    glVertex3f(2.0, 0.0, -2.0)
    glVertex3f(-2.0, 0.0, -2.0)
    glEnd()


def DrawGLScene():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, -0.8, -6.0)
    glRotatef(25.0, 1.0, 0.0, 0.0)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 1, 1)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glDisable(GL_DEPTH_TEST)
    DrawFloor()
    glEnable(GL_DEPTH_TEST)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glStencilFunc(GL_EQUAL, 1, 1)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glEnable(GL_CLIP_PLANE0)
    glClipPlane(GL_CLIP_PLANE0, (0.0, -1.0, 0.0, 0.0))
    glPushMatrix()
    glScalef(1.0, -1.0, 1.0)
    glLightfv(GL_LIGHT0, GL_POSITION, LightPos)
    glTranslatef(0.0, height, 0.0)
    glRotatef(xrot, 1.0, 0.0, 0.0)
    glRotatef(yrot, 0.0, 1.0, 0.0)
    DrawObject()
    glPopMatrix()
    glDisable(GL_CLIP_PLANE0)
    glDisable(GL_STENCIL_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, LightPos)
    glEnable(GL_BLEND)
    glDisable(GL_LIGHTING)
    glColor4f(0.6, 0.6, 0.7, 0.7)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    DrawFloor()
    glEnable(GL_LIGHTING)
    glDisable(GL_BLEND)
    glTranslatef(0.0, height, 0.0)
    glRotatef(xrot, 1.0, 0.0, 0.0)
    glRotatef(yrot, 0.0, 1.0, 0.0)
    DrawObject()
    glFlush()
    glutSwapBuffers()


def ReSizeGLScene(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(w) / float(h), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def idle():
    global xrot, yrot, height
    xrot += 12.0
    yrot += 20.0
    height -= 0.15
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(160, 120)
glutCreateWindow(b"NeHe lesson 26")
InitGL()
glutDisplayFunc(DrawGLScene)
glutReshapeFunc(ReSizeGLScene)
glutIdleFunc(idle)
glutMainLoop()
