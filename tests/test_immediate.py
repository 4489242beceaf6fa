"""Immediate mode against Mesa: every primitive type, smooth and flat, every colour type."""
import pytest


def _projection(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 64, 0, 64, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


# Vertices off the pixel centres so that no edge falls exactly on a sample point.
RING = [(32 + 26 * dx, 32 + 26 * dy) for dx, dy in
        ((-0.93, -0.31), (0.17, -0.97), (0.87, -0.41), (0.98, 0.47), (0.31, 0.93), (-0.61, 0.77),
         (-0.97, 0.13), (-0.51, -0.69))]
COLORS = [(1.0, 0.1, 0.1), (0.1, 1.0, 0.2), (0.2, 0.3, 1.0), (1.0, 1.0, 0.1), (0.9, 0.2, 0.9),
          (0.1, 0.9, 0.9), (0.6, 0.4, 0.2), (0.3, 0.6, 0.9)]
STRIP = [(6.3 + 7.1 * (i // 2), 12.2 + 37.4 * (i % 2) + 1.3 * i) for i in range(8)]

PRIMITIVES = {
    "GL_POINTS": RING, "GL_LINES": RING, "GL_LINE_STRIP": RING, "GL_LINE_LOOP": RING,
    "GL_TRIANGLES": RING[:6], "GL_TRIANGLE_STRIP": STRIP, "GL_TRIANGLE_FAN": RING,
    "GL_QUADS": RING, "GL_QUAD_STRIP": STRIP, "GL_POLYGON": RING,
}


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("prim", sorted(PRIMITIVES))
def test_primitive_matches_mesa(differential, prim, shade):
    def scene(gl, glu):
        _projection(gl)
        gl.glShadeModel(getattr(gl, shade))
        gl.glPointSize(3.0)
        gl.glBegin(getattr(gl, prim))
        for (x, y), col in zip(PRIMITIVES[prim], COLORS):
            gl.glColor3f(*col)
            gl.glVertex2f(x, y)
        gl.glEnd()
    scene.__name__ = f"{prim}_{shade}"
    differential(scene)
