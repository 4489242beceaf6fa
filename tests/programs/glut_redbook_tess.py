# The Red Book's tess.c: a rectangle with a triangular hole and a self-intersecting star,
# tessellated by GLU into display lists (the star through a combine callback), single-buffered.
# The star is drawn in one colour: with flat shading, each triangle takes a vertex's colour, and
# which triangles a tessellator makes is its own choice (glcompat's differ from libGLU's).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

RECT = [[50.0, 50.0, 0.0], [200.0, 50.0, 0.0], [200.0, 200.0, 0.0], [50.0, 200.0, 0.0]]
TRI = [[75.0, 75.0, 0.0], [125.0, 175.0, 0.0], [175.0, 75.0, 0.0]]
STAR = [[250.0, 50.0, 0.0, 1.0, 0.0, 1.0], [325.0, 200.0, 0.0, 1.0, 1.0, 0.0], [400.0, 50.0, 0.0, 0.0, 1.0, 1.0],
        [250.0, 150.0, 0.0, 1.0, 0.0, 0.0], [400.0, 150.0, 0.0, 0.0, 1.0, 0.0]]
lists = []


def vertex(data):
    glVertex3f(data[0], data[1], data[2])


def combine(coords, data, weights):
    color = [sum(w * d[3 + k] for w, d in zip(weights, data) if d is not None) for k in range(3)]
    return [coords[0], coords[1], coords[2]] + color


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    start = glGenLists(2)
    tobj = gluNewTess()
    gluTessCallback(tobj, GLU_TESS_VERTEX, glVertex3dv)
    gluTessCallback(tobj, GLU_TESS_BEGIN, glBegin)
    gluTessCallback(tobj, GLU_TESS_END, glEnd)
    glNewList(start, GL_COMPILE)
    glShadeModel(GL_FLAT)
    gluTessBeginPolygon(tobj, None)
    for contour in (RECT, TRI):
        gluTessBeginContour(tobj)
        for v in contour:
            gluTessVertex(tobj, v, v)
        gluTessEndContour(tobj)
    gluTessEndPolygon(tobj)
    glEndList()
    gluTessCallback(tobj, GLU_TESS_VERTEX, vertex)
    gluTessCallback(tobj, GLU_TESS_COMBINE, combine)
    glNewList(start + 1, GL_COMPILE)
    glColor3f(0.3, 0.8, 1.0)
    gluTessProperty(tobj, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE)
    gluTessBeginPolygon(tobj, None)
    gluTessBeginContour(tobj)
    for v in STAR:
        gluTessVertex(tobj, v[:3], v)
    gluTessEndContour(tobj)
    gluTessEndPolygon(tobj)
    glEndList()
    gluDeleteTess(tobj)
    lists.extend([start, start + 1])


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glCallList(lists[0])
    glCallList(lists[1])
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, 450.0, 0.0, 250.0)


glutInit()
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(180, 100)
glutCreateWindow(b"tess")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
