# Text the way GLUT programs write it: a HUD in window coordinates with glRasterPos2i and every
# bitmap font (glutBitmapCharacter per character, glutBitmapString with a newline, glutBitmapHeight
# and glutBitmapWidth to right-align a line), and the Roman and mono-spaced Roman stroke fonts
# scaled into the scene, turning a little from frame to frame.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

frame = 0
FONTS = (GLUT_BITMAP_8_BY_13, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_TIMES_ROMAN_10, GLUT_BITMAP_TIMES_ROMAN_24,
         GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18)


def bitmap_text(x, y, font, text):
    glRasterPos2i(x, y)
    for ch in text:
        glutBitmapCharacter(font, ord(ch))


def hud(w, h):
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    gluOrtho2D(0, w, 0, h)
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    y = h - 16
    for i, font in enumerate(FONTS):
        glColor3f(1.0, 0.9 - 0.1 * i, 0.3 + 0.1 * i)
        bitmap_text(4, y, font, "Font %d: Quick fox {%d}" % (i, frame))
        y -= 4 + glutBitmapHeight(font) if i != 3 else 26
    glColor3f(0.5, 1.0, 0.5)
    glRasterPos2f(4.5, 20.3)
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, b"two lines\nof text")
    label = b"right-aligned"
    glRasterPos2i(w - 4 - sum(glutBitmapWidth(GLUT_BITMAP_9_BY_15, c) for c in label), 6)
    glutBitmapString(GLUT_BITMAP_9_BY_15, label)
    glPopMatrix()
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)


def display():
    w, h = glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(-0.9, 0.1, -3.0)
    glRotatef(10.0 * frame, 0.0, 1.0, 0.0)
    glScalef(0.0035, 0.0035, 0.0035)
    glColor3f(0.4, 0.8, 1.0)
    glutStrokeString(GLUT_STROKE_ROMAN, b"Roman\nStroke")
    glLoadIdentity()
    glTranslatef(0.2, -0.2, -3.0)
    glScalef(0.003, 0.003, 0.003)
    glLineWidth(2.0)
    glPointSize(4.0)    # freeglut draws no dots at the joints unless GLUT_STROKE_FONT_DRAW_JOIN_DOTS is set
    glColor3f(1.0, 0.5, 0.8)
    for ch in "Mono%d" % frame:
        glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, ord(ch))
    glLineWidth(1.0)
    glPointSize(1.0)
    hud(w, h)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(w) / h, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)


def idle():
    global frame
    frame += 1
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutInitWindowSize(260, 200)
glutCreateWindow(b"text")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
