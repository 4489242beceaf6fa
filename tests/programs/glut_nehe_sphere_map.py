# NeHe lesson 23: sphere mapping -- GL_SPHERE_MAP texgen on S and T for an environment-mapped
# sphere and cylinder, a background quad drawn with texgen off; the objects turn each frame.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

xrot, yrot = 15.0, 0.0
quadratic = None
textures = []


def env_image(size=64):
    data = bytearray()
    for y in range(size):
        for x in range(size):
            dx, dy = x - size / 2 + 0.5, y - size / 2 + 0.5
            r2 = (dx * dx + dy * dy) / (size * size / 4)
            sky = y > size // 2
            data += bytes((int(80 + 150 * r2) % 256, 140 if sky else 90, 230 if sky else 60))
    return size, bytes(data)


def LoadGLTextures():
    global textures
    size, image = env_image()
    textures = glGenTextures(2)
    for tex in textures:
        glBindTexture(GL_TEXTURE_2D, tex)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST)
        gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, size, size, GL_RGB, GL_UNSIGNED_BYTE, image)


def InitGL(Width, Height):
    global quadratic
    LoadGLTextures()
    glEnable(GL_TEXTURE_2D)
    glShadeModel(GL_SMOOTH)
    glClearColor(0.0, 0.0, 0.0, 0.5)
    glClearDepth(1.0)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LEQUAL)
    glLightfv(GL_LIGHT1, GL_AMBIENT, (0.5, 0.5, 0.5, 1.0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT1, GL_POSITION, (0.0, 0.0, 2.0, 1.0))
    glEnable(GL_LIGHT1)
    glEnable(GL_LIGHTING)
    quadratic = gluNewQuadric()
    gluQuadricNormals(quadratic, GLU_SMOOTH)
    gluQuadricTexture(quadratic, GL_TRUE)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)


def ReSizeGLScene(Width, Height):
    glViewport(0, 0, Width, Height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def DrawGLScene():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -10.0)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glBindTexture(GL_TEXTURE_2D, textures[1])
    glPushMatrix()
    glTranslatef(-1.6, 0.0, 0.0)
    glRotatef(xrot, 1.0, 0.0, 0.0)
    glRotatef(yrot, 0.0, 1.0, 0.0)
    gluSphere(quadratic, 1.3, 32, 32)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(1.8, 0.0, 0.0)
    glRotatef(xrot + 60.0, 1.0, 0.0, 0.0)
    glRotatef(yrot, 0.0, 1.0, 0.0)
    glTranslatef(0.0, 0.0, -1.2)
    gluCylinder(quadratic, 0.9, 0.9, 2.4, 32, 4)
    glPopMatrix()
    glDisable(GL_TEXTURE_GEN_S)
    glDisable(GL_TEXTURE_GEN_T)
    glBindTexture(GL_TEXTURE_2D, textures[0])
    glTranslatef(0.0, 0.0, -14.0)
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, 1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(-13.0, -9.0, 0.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(13.0, -9.0, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(13.0, 9.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-13.0, 9.0, 0.0)
    glEnd()
    glutSwapBuffers()


def idle():
    global xrot, yrot
    xrot += 9.0
    yrot += 14.0
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"NeHe lesson 23")
glutDisplayFunc(DrawGLScene)
glutIdleFunc(idle)
glutReshapeFunc(ReSizeGLScene)
InitGL(160, 120)
glutMainLoop()
