# The Red Book's picksquare.c, driven by the program itself: a 3 x 3 board of squares; each frame
# picks the square under a point that moves along the board (gluPickMatrix, glRenderMode(GL_SELECT),
# the name stack) and lights up the squares picked so far.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

board = [[0] * 3 for _ in range(3)]
frame = 0
PICKS = [(30, 25), (80, 60), (130, 100), (50, 100)]


def draw_squares(mode):
    for i in range(3):
        if mode == GL_SELECT:
            glLoadName(i)
        for j in range(3):
            if mode == GL_SELECT:
                glPushName(j)
            glColor3f(i / 3.0, j / 3.0, board[i][j] / 3.0)
            glRecti(i, j, i + 1, j + 1)
            if mode == GL_SELECT:
                glPopName()


def pick(x, y):
    viewport = glGetIntegerv(GL_VIEWPORT)
    glSelectBuffer(512)
    glRenderMode(GL_SELECT)
    glInitNames()
    glPushName(0)
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    gluPickMatrix(x, viewport[3] - y, 5.0, 5.0, viewport)
    gluOrtho2D(0.0, 3.0, 0.0, 3.0)
    draw_squares(GL_SELECT)
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glFlush()
    for hit in glRenderMode(GL_RENDER):
        names = list(hit.names)
        if len(names) == 2:
            i, j = names
            board[i][j] = (board[i][j] + 1) % 3


def display():
    global frame
    pick(*PICKS[frame % len(PICKS)])
    frame += 1
    glClear(GL_COLOR_BUFFER_BIT)
    draw_squares(GL_RENDER)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, 3.0, 0.0, 3.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(160, 120)
glutCreateWindow(b"picksquare")
glClearColor(0.0, 0.0, 0.0, 0.0)
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
