# A GLSL toon-shading program as the GL 2.0 tutorials wrote it: OpenGL.GL.shaders compiles a
# vertex and a fragment shader that read the fixed-function light and material through the
# built-ins, a uniform changes every frame, and a rotating teapot and sphere are drawn with it
# next to a fixed-function torus.
import sys

from OpenGL.GL import *
from OpenGL.GL import shaders
from OpenGL.GLU import *
from OpenGL.GLUT import *

VERTEX = """
varying vec3 normal;
void main() {
    normal = gl_NormalMatrix * gl_Normal;
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
"""

FRAGMENT = """
uniform float bands;
varying vec3 normal;
void main() {
    float intensity = dot(normalize(gl_LightSource[0].position.xyz), normalize(normal));
    float level = floor(max(intensity, 0.0) * bands) / bands;
    gl_FragColor = vec4(gl_Color.rgb * (0.25 + 0.75 * level), 1.0);
}
"""

angle = 0.0
program = None
bands_location = -1
frame = 0


def init():
    global program, bands_location
    glClearColor(0.9, 0.9, 0.85, 1.0)
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.5, 2.0, 0.0))
    program = shaders.compileProgram(shaders.compileShader(VERTEX, GL_VERTEX_SHADER),
                                     shaders.compileShader(FRAGMENT, GL_FRAGMENT_SHADER))
    bands_location = glGetUniformLocation(program, "bands")


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, float(w) / float(h), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 1.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glUseProgram(program)
    glUniform1f(bands_location, 3.0 + frame)
    glPushMatrix()
    glTranslatef(-0.9, 0.3, 0.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    glColor3f(0.9, 0.4, 0.1)
    glutSolidTeapot(0.8)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(1.2, -0.4, 0.0)
    glColor3f(0.2, 0.5, 0.9)
    glutSolidSphere(0.7, 24, 16)
    glPopMatrix()
    glUseProgram(0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glPushMatrix()
    glTranslatef(0.0, -1.3, 0.5)
    glRotatef(70.0 + angle, 1.0, 0.0, 0.0)
    glutSolidTorus(0.15, 0.5, 12, 24)
    glPopMatrix()
    glDisable(GL_LIGHTING)
    glutSwapBuffers()


def idle():
    global angle, frame
    angle += 15.0
    frame += 1
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(120, 90)
glutCreateWindow(b"toon shading")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
