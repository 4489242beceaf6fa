# Every GLUT shape in the style of the classic shape demos: sphere, cone, cylinder, torus, cube,
# tetrahedron, octahedron, dodecahedron, icosahedron, rhombic dodecahedron and a Sierpinski sponge,
# solid on the top row and wire below, turning; frames alternate between lit (one light with a
# specular highlight, colour material, GL_NORMALIZE for the scaled ones) and unlit, and every third
# frame is flat shaded (the colour of each triangle's provoking vertex) with the front faces culled
# (the insides show: a triangle wound the wrong way would show its lit outside instead).
# The wire row is drawn without the depth test: a polyhedron's edges are drawn twice, once for each
# face, with that face's normal, and with the depth test the colour an edge pixel keeps depends on
# rounding in the last bit of its depth (a z-fight of two coincident lines); without it the later
# face's colour wins.
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

frame = 0
SHAPES = (
    (glutSolidSphere, glutWireSphere, (0.8, 16, 12), 1.0),
    (glutSolidCone, glutWireCone, (0.7, 1.4, 12, 4), 1.0),
    (glutSolidCylinder, glutWireCylinder, (0.6, 1.2, 12, 3), 1.0),
    (glutSolidTorus, glutWireTorus, (0.25, 0.6, 10, 16), 1.0),
    (glutSolidCube, glutWireCube, (1.1,), 1.0),
    (glutSolidTetrahedron, glutWireTetrahedron, (), 0.8),
    (glutSolidOctahedron, glutWireOctahedron, (), 0.8),
    (glutSolidDodecahedron, glutWireDodecahedron, (), 0.45),
    (glutSolidIcosahedron, glutWireIcosahedron, (), 0.8),
    (glutSolidRhombicDodecahedron, glutWireRhombicDodecahedron, (), 0.8),
    (glutSolidSierpinskiSponge, glutWireSierpinskiSponge, (2, (0.0, 0.0, 0.0), 0.9), 1.0),
)


def init():
    glClearColor(0.12, 0.1, 0.15, 1.0)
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
    glOrtho(-11.0, 11.0, -2.0, 2.0, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    (glEnable if frame % 2 == 0 else glDisable)(GL_LIGHTING)
    glShadeModel(GL_FLAT if frame % 3 == 2 else GL_SMOOTH)
    (glEnable if frame % 3 == 2 else glDisable)(GL_CULL_FACE)
    glCullFace(GL_FRONT)
    for i, (solid, wire, args, scale) in enumerate(SHAPES):
        for row, draw in ((1.0, solid), (-1.0, wire)):
            (glEnable if draw is solid else glDisable)(GL_DEPTH_TEST)
            glLoadIdentity()
            glTranslatef(-10.0 + 2.0 * i, row, 0.0)
            glRotatef(15.0 + 20.0 * frame, 1.0, 0.0, 0.0)
            glRotatef(25.0 * i + 15.0 * frame, 0.0, 1.0, 0.0)
            glScalef(scale, scale, scale)
            glColor3f(0.9 - 0.06 * i, 0.4 + 0.05 * i, 0.3 + 0.03 * i)
            draw(*args)
    glutSwapBuffers()


def idle():
    global frame
    frame += 1
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(550, 100)
glutCreateWindow(b"shapes")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
