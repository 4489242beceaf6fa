# A rotating colour cube as tutorials draw it: a display callback with glPushMatrix/glRotatef, six
# GL_QUADS faces, depth testing, and a wireframe overlay of lines.  Queries the viewport as many
# programs do to set up their projection.
import math

from OpenGL.GL import *
from OpenGL.GLU import *

vertices = ((1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, -1), (1, -1, 1), (1, 1, 1), (-1, -1, 1), (-1, 1, 1))
edges = ((0, 1), (0, 3), (0, 4), (2, 1), (2, 3), (2, 7), (6, 3), (6, 4), (6, 7), (5, 1), (5, 4), (5, 7))
surfaces = ((0, 1, 2, 3), (3, 2, 7, 6), (6, 7, 5, 4), (4, 5, 1, 0), (1, 5, 7, 2), (4, 0, 3, 6))
colors = ((1, 0, 0), (0, 1, 0), (0, 0, 1), (0, 1, 1), (1, 1, 0), (1, 0, 1), (0.5, 0.5, 0.5), (1, 1, 1))

angle = 0.0


def Cube():
    glBegin(GL_QUADS)
    for surface in surfaces:
        for x, vertex in enumerate(surface):
            glColor3fv(colors[(x + vertex) % len(colors)])
            glVertex3fv(vertices[vertex])
    glEnd()
    glColor3f(1, 1, 1)
    glLineWidth(2)
    glBegin(GL_LINES)
    for edge in edges:
        for vertex in edge:
            glVertex3fv([v * 1.002 for v in vertices[vertex]])
    glEnd()


def reshape():
    x, y, w, h = glGetIntegerv(GL_VIEWPORT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, w / h, 0.1, 50.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 0, 7, 0, 0, 0, 0, 1, 0)


def display():
    global angle
    glClearColor(0.1, 0.1, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LEQUAL)
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)
    glPushMatrix()
    glRotatef(angle, 3, 1, 1)
    glRotated(math.degrees(0.3), 0, 1, 0)
    Cube()
    glPopMatrix()
    angle += 17.0


def main(width, height):
    reshape()
    for _ in range(3):
        display()
    glFinish()
