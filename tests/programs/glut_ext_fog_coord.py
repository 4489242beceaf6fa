# The Red Book's fogcoord.c through PyOpenGL's extension module: GL_FOG_COORDINATE_SOURCE_EXT set to
# GL_FOG_COORDINATE_EXT, a fog coordinate given per vertex with glFogCoordfEXT, linear fog; the
# coordinates of the far vertices grow each frame, then the source goes back to the fragment depth.
import sys

from OpenGL.GL import *
from OpenGL.GL.EXT.fog_coord import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

f1, f2, f3 = 1.0, 5.0, 10.0
frame = 0


def init():
    if not glInitFogCoordEXT():
        print("GL_EXT_fog_coord is missing")
        sys.exit(1)
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_EXP)
    glFogfv(GL_FOG_COLOR, (0.0, 0.25, 0.25, 1.0))
    glFogf(GL_FOG_DENSITY, 0.25)
    glHint(GL_FOG_HINT, GL_DONT_CARE)
    glFogi(GL_FOG_COORDINATE_SOURCE_EXT, GL_FOG_COORDINATE_EXT)
    glClearColor(0.0, 0.25, 0.25, 1.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 0.75, 0.0)
    glBegin(GL_TRIANGLES)
    glFogCoordfEXT(f1); glVertex3f(2.0, -2.0, 0.0)
    glFogCoordfEXT(f2); glVertex3f(-2.0, 0.0, -5.0)
    glFogCoordfEXT(f3); glVertex3f(0.0, 2.0, -10.0)
    glEnd()
    glColor3f(0.3, 0.9, 0.4)
    glBegin(GL_QUADS)
    glFogCoordfEXT(0.0); glVertex3f(-4.0, -3.0, -2.0)
    glFogCoordfEXT(2.0); glVertex3f(-1.0, -3.0, -2.0)
    glFogCoordfEXT(8.0); glVertex3f(-1.0, -1.0, -8.0)
    glFogCoordfEXT(4.0); glVertex3f(-4.0, -1.0, -8.0)
    glEnd()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, 1.0 * w / h, 0.25, 25.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def idle():
    global f2, f3, frame
    frame += 1
    f2 += 1.5
    f3 += 2.5
    if frame == 2:
        glFogi(GL_FOG_COORDINATE_SOURCE_EXT, GL_FRAGMENT_DEPTH_EXT)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(160, 120)
glutCreateWindow(b"fogcoord")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutIdleFunc(idle)
glutMainLoop()
