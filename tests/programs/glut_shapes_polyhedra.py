# GLUT's polyhedra in the style of the classic shape demos: the cube, tetrahedron, octahedron,
# dodecahedron, icosahedron, rhombic dodecahedron and a Sierpinski sponge, solid on the top row and
# wire below, turning; frames alternate between lit (GL_NORMALIZE for the scaled ones) and unlit.
# The wire rows are drawn without the depth test: each edge is drawn twice, once for each face, with
# that face's normal, and with the depth test the colour an edge's pixel keeps depends on rounding
# in the last bit of its depth (a z-fight of two coincident lines); without it, the later face's wins.
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

frame = 0
SHAPES = (
    (glutSolidCube, glutWireCube, (1.1,), 1.0),
    (glutSolidTetrahedron, glutWireTetrahedron, (), 0.8),
    (glutSolidOctahedron, glutWireOctahedron, (), 0.8),
    (glutSolidDodecahedron, glutWireDodecahedron, (), 0.45),
    (glutSolidIcosahedron, glutWireIcosahedron, (), 0.8),
    (glutSolidRhombicDodecahedron, glutWireRhombicDodecahedron, (), 0.8),
    (glutSolidSierpinskiSponge, glutWireSierpinskiSponge, (2, (0.0, 0.0, 0.0), 0.9), 1.0),
)


def init():
    glClearColor(0.15, 0.1, 0.1, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_POSITION, (-1.0, 2.0, 3.0, 0.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.9, 0.9, 0.8, 1.0))
    glEnable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    glEnable(GL_COLOR_MATERIAL)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-7.0, 7.0, -2.0, 2.0, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    if frame % 2 == 0:
        glEnable(GL_LIGHTING)
    else:
        glDisable(GL_LIGHTING)
    for i, (solid, wire, args, scale) in enumerate(SHAPES):
        for row, draw in ((1.0, solid), (-1.0, wire)):
            (glEnable if draw is solid else glDisable)(GL_DEPTH_TEST)
            glLoadIdentity()
            glTranslatef(-6.0 + 2.0 * i, row, 0.0)
            glRotatef(15.0 + 20.0 * frame, 1.0, 0.0, 0.0)
            glRotatef(25.0 * i + 15.0 * frame, 0.0, 1.0, 0.0)
            glScalef(scale, scale, scale)
            glColor3f(0.9 - 0.1 * i, 0.4 + 0.08 * i, 0.3)
            draw(*args)
    glutSwapBuffers()


def idle():
    global frame
    frame += 1
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(350, 100)
glutCreateWindow(b"polyhedra")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
