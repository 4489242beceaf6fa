"""9.10 volume rendering among fixed-function objects: a ball of turbulent gas (a SphericalGas,
marched per pixel with Ebert and Parent's illumination model and a solid shadow table) between a lit
sphere in front of it and a lit box behind it.  The marcher's rays stop at the depth buffer the
fixed-function draws left, so the sphere hides the gas and the gas tints the box.  Keys: t / T
optical depth, s / S step size, h shadows."""
from glcompat import gl, glu
from glcompat.demos.framework import Demo
from glcompat.demos.gases import KEYS, defaults, draw_gas, lit
from glcompat.techniques.gas import SphericalGas

BOX = ((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0))
GASES = [SphericalGas(max_density=1.0, exponent=1.5), SphericalGas(max_density=1.0, exponent=3.0, frequency=6.0)]


def setup(st):
    defaults(st)
    st["quadric"] = glu.gluNewQuadric()
    st["distance"] = 5.5


def _box(size):
    s = size / 2
    faces = (((0, 0, 1), [(-s, -s, s), (s, -s, s), (s, s, s), (-s, s, s)]),
             ((0, 0, -1), [(-s, -s, -s), (-s, s, -s), (s, s, -s), (s, -s, -s)]),
             ((1, 0, 0), [(s, -s, -s), (s, s, -s), (s, s, s), (s, -s, s)]),
             ((-1, 0, 0), [(-s, -s, -s), (-s, -s, s), (-s, s, s), (-s, s, -s)]),
             ((0, 1, 0), [(-s, s, -s), (-s, s, s), (s, s, s), (s, s, -s)]),
             ((0, -1, 0), [(-s, -s, -s), (s, -s, -s), (s, -s, s), (-s, -s, s)]))
    gl.glBegin(gl.GL_QUADS)
    for normal, corners in faces:
        gl.glNormal3f(*normal)
        for corner in corners:
            gl.glVertex3f(*corner)
    gl.glEnd()


def draw(option, st):
    lit()
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.2, 0.5, 0.9, 1.0))
    gl.glPushMatrix()
    gl.glTranslatef(0.7, 0.3, 0.9)          # in front of the gas, to the right
    glu.gluSphere(st["quadric"], 0.45, 32, 16)
    gl.glPopMatrix()
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.9, 0.8, 0.2, 1.0))
    gl.glPushMatrix()
    gl.glTranslatef(-0.6, -0.3, -1.2)       # behind it, to the left
    gl.glRotatef(30, 0, 1, 0)
    _box(1.1)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_LIGHTING)
    draw_gas(st, GASES[option], BOX)


DEMO = Demo("9.10 gas among lit objects", ["gas (exponent 1.5)", "wisps (exponent 3, finer)"], draw, setup, keys=KEYS)

if __name__ == "__main__":
    DEMO.run()
