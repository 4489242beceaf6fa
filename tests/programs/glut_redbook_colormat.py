# The Red Book's colormat.c, single buffered: GL_COLOR_MATERIAL tracking GL_DIFFUSE on the front
# face, a specular highlight from glMaterial, glColor changing the diffuse colour between objects.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

diffuseMaterial = [0.5, 0.5, 0.5, 1.0]
sphere = None


def init():
    global sphere
    mat_specular = [1.0, 1.0, 1.0, 1.0]
    light_position = [1.0, 1.0, 1.0, 0.0]
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_DEPTH_TEST)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuseMaterial)
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular)
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0)
    glLightfv(GL_LIGHT0, GL_POSITION, light_position)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    sphere = gluNewQuadric()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glColor4fv(diffuseMaterial)
    glPushMatrix()
    glTranslatef(-0.6, 0.0, 0.0)
    gluSphere(sphere, 0.6, 20, 16)
    glPopMatrix()
    glColor3f(0.2, 0.6, 0.9)
    glPushMatrix()
    glTranslatef(0.7, 0.0, 0.0)
    gluSphere(sphere, 0.5, 20, 16)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -10.0, 10.0)
    else:
        glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def mouse(button, state, x, y):
    if button == GLUT_LEFT_BUTTON and state == GLUT_DOWN:
        diffuseMaterial[0] = (diffuseMaterial[0] + 0.1) % 1.0
        glutPostRedisplay()


glutInit()
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"colormat")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMouseFunc(mouse)
glutMainLoop()
