# The Red Book's image.c: a checker image drawn with glDrawPixels at the raster position, zoomed
# with glPixelZoom and copied with glCopyPixels, moving a little each frame (timer).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

W, H = 16, 12
image = bytes(((((i & 4) == 0) ^ ((j & 4) == 0)) * 255 if c < 3 else 255)
              for i in range(H) for j in range(W) for c in range(4))
step = 0


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glRasterPos2i(4 + 3 * step, 6)
    glPixelZoom(1.0, 1.0)
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image)
    glColor3f(0.9, 0.3, 0.2)
    glRecti(60, 10, 90, 40)
    glRasterPos2i(40, 50)
    glPixelZoom(2.5, -1.5)
    glCopyPixels(4 + 3 * step, 6, W, H, GL_COLOR)
    glPixelZoom(1.0, 1.0)
    glutSwapBuffers()


def timer(value):
    global step
    step += 1
    glutPostRedisplay()
    glutTimerFunc(100, timer, 0)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, float(w), 0.0, float(h))
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit()
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
glutInitWindowSize(120, 90)
glutCreateWindow(b"image")
glClearColor(0.1, 0.1, 0.2, 0.0)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutTimerFunc(100, timer, 0)
glutMainLoop()
