# The Red Book's bezmesh.c: a lit Bezier surface from glMap2f, glMapGrid2f and glEvalMesh2 with
# GL_AUTO_NORMAL, turning a little each frame (idle), beside its control points drawn with
# glEvalCoord2f in a line-strip net.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

CTRL = [[[-1.5, -1.5, 4.0], [-0.5, -1.5, 2.0], [0.5, -1.5, -1.0], [1.5, -1.5, 2.0]],
        [[-1.5, -0.5, 1.0], [-0.5, -0.5, 3.0], [0.5, -0.5, 0.0], [1.5, -0.5, -1.0]],
        [[-1.5, 0.5, 4.0], [-0.5, 0.5, 0.0], [0.5, 0.5, 3.0], [1.5, 0.5, 4.0]],
        [[-1.5, 1.5, -2.0], [-0.5, 1.5, -2.0], [0.5, 1.5, 0.0], [1.5, 1.5, -1.0]]]
angle = 85.0


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 0, 1, CTRL)
    glEnable(GL_MAP2_VERTEX_3)
    glEnable(GL_AUTO_NORMAL)
    glMapGrid2f(12, 0.0, 1.0, 12, 0.0, 1.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 0.0, 2.0, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.6, 0.6, 0.6, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(angle, 1.0, 1.0, 1.0)
    glEvalMesh2(GL_FILL, 0, 12, 0, 12)
    glDisable(GL_LIGHTING)
    glColor3f(1.0, 1.0, 0.0)
    for j in range(0, 9):
        glBegin(GL_LINE_STRIP)
        for i in range(0, 31):
            glEvalCoord2f(i / 30.0, j / 8.0)
        glEnd()
    glEnable(GL_LIGHTING)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-4.0, 4.0, -4.0 * h / w, 4.0 * h / w, -4.0, 4.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def idle():
    global angle
    angle += 7.0
    glutPostRedisplay()


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"bezmesh")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutIdleFunc(idle)
glutMainLoop()
