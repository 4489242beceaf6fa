"""Geometry the differential tests draw with either GL (Mesa's through PyOpenGL, or glcompat's)."""
import math


def ortho(gl, w=64, h=64):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, w, 0, h, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def perspective(gl, glu, eye=(0.3, 0.4, 4.0)):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(40.0, 1.0, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(*eye, 0, 0, 0, 0, 1, 0)


def sphere(gl, radius=1.0, slices=24, stacks=16, colors=False, cap=1.0):
    """A latitude-longitude sphere of quad strips with unit normals (and per-vertex colours).
    ``cap`` < 1 stops short of the poles, where quads degenerate into zero-area triangles whose
    facing is rounding noise."""
    for i in range(stacks):
        lat0 = cap * math.pi * (-0.5 + i / stacks)
        lat1 = cap * math.pi * (-0.5 + (i + 1) / stacks)
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(slices + 1):
            lng = 2 * math.pi * j / slices
            for lat in (lat1, lat0):
                x, y, z = math.cos(lat) * math.cos(lng), math.sin(lat), math.cos(lat) * math.sin(lng)
                if colors:
                    gl.glColor3f(0.5 + 0.5 * x, 0.5 + 0.5 * y, 0.5 + 0.5 * z)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(radius * x, radius * y, radius * z)
        gl.glEnd()


def quad(gl, x0, y0, x1, y1, z=0.0, color=None):
    if color is not None:
        gl.glColor4f(*color) if len(color) == 4 else gl.glColor3f(*color)
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex3f(x0, y0, z); gl.glVertex3f(x1, y0, z); gl.glVertex3f(x1, y1, z); gl.glVertex3f(x0, y1, z)
    gl.glEnd()
