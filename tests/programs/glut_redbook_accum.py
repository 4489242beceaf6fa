# Motion blur and jittered antialiasing with the accumulation buffer, as the Red Book's accanti and
# motion-blur examples do: each frame accumulates sub-frames of a turning, lit scene, fades the
# previous frames with GL_MULT, lifts them with GL_ADD, and returns part of it through a scissor box.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

JITTER = [(0.375, 0.25), (0.125, 0.75), (0.875, 0.125), (0.625, 0.625)]
frame = 0


def init():
    glClearColor(0.05, 0.05, 0.1, 1.0)
    glClearAccum(0.0, 0.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 1.0, 0.0))


def scene(angle, dx, dy):
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    viewport = glGetIntegerv(GL_VIEWPORT)
    glTranslatef(2.0 * dx / viewport[2], 2.0 * dy / viewport[3], 0.0)
    gluPerspective(40.0, viewport[2] / float(viewport[3]), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -6.0)
    glRotatef(angle, 0.2, 1.0, 0.1)
    glColor3f(0.9, 0.5, 0.2)
    glBegin(GL_QUADS)
    for z in (-0.8, 0.8):
        glNormal3f(0.0, 0.0, 1.0 if z > 0 else -1.0)
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            glVertex3f(1.2 * x, 0.7 * y, z)
    glEnd()
    glColor3f(0.2, 0.6, 0.9)
    gluSphere(QUADRIC, 0.6, 20, 14)


def display():
    global frame
    glDisable(GL_SCISSOR_TEST)
    glAccum(GL_MULT, 0.5)          # the frames before fade
    for i, (dx, dy) in enumerate(JITTER):
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        scene(20.0 * frame + 3.0 * i, dx, dy)
        glAccum(GL_ACCUM, 0.125)
    if frame % 2:
        glAccum(GL_ADD, 0.05)
    glAccum(GL_RETURN, 1.0)
    glEnable(GL_SCISSOR_TEST)
    glScissor(10, 10, 60, 40)
    glAccum(GL_LOAD, 0.5)          # inside the box only: the frame at half strength
    glAccum(GL_RETURN, 1.5)
    glDisable(GL_SCISSOR_TEST)
    frame += 1
    glutSwapBuffers()


def idle():
    glutPostRedisplay()


glutInit()
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_ACCUM)
glutInitWindowSize(160, 120)
glutCreateWindow(b"accumulation")
QUADRIC = gluNewQuadric()
init()
glClear(GL_ACCUM_BUFFER_BIT)
glutDisplayFunc(display)
glutIdleFunc(idle)
glutMainLoop()
