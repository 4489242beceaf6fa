"""GLUT's shapes: argument checking and the client state they leave.  That they draw what freeglut
draws is test_classic_programs' comparison of tests/programs/glut_shapes.py and glut_shapes_teapot.py
with freeglut itself."""
import numpy as np
import pytest

import glcompat
from glcompat import gl, glut, glut_shapes


@pytest.fixture
def context():
    with glcompat.create_context(32, 32) as ctx:
        yield ctx


@pytest.mark.parametrize("call,message", [
    (lambda: glut.glutSolidSphere(1.0, -3, 4), r"slices must be an integer >= 0, got -3"),
    (lambda: glut.glutWireCone(1.0, 2.0, 8, 2.5), r"stacks must be an integer >= 0, got 2.5"),
    (lambda: glut.glutSolidTorus("a", 1.0, 8, 8), r"innerRadius must be a number, got 'a'"),
    (lambda: glut.glutSolidSphere(1.0, 300, 300), r"at most 65535 vertices .* make 89702"),
    (lambda: glut.glutWireSierpinskiSponge(-1, (0, 0, 0), 1.0), r"num_levels must be an integer >= 0, got -1"),
])
def test_bad_arguments_say_what_was_expected(context, call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_too_few_subdivisions_draw_nothing_as_in_freeglut(context):
    gl.glClearColor(0.2, 0.2, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    before = context.read_pixels()
    glut.glutSolidSphere(0.9, 8, 1)
    glut.glutSolidCone(0.9, 1.0, 0, 3)
    glut.glutSolidTorus(0.2, 0.6, 1, 8)
    assert np.array_equal(context.read_pixels(), before)
    glut.glutSolidSphere(0.9, 8, 2)     # the smallest sphere freeglut draws: two fans of 8
    assert not np.array_equal(context.read_pixels(), before)


def _enabled(context, kind):
    return context.client.pointer(kind, 0).enabled


def test_shapes_leave_the_vertex_and_normal_arrays_off(context):
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    glut.glutSolidCube(1.0)
    assert not _enabled(context, "vertex") and not _enabled(context, "normal")
    gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    glut.glutSolidTeapot(0.5)
    assert not _enabled(context, "texcoord")


def test_teapot_normals_are_unit_and_fixed_at_the_lid_and_bottom():
    vertices, normals = glut_shapes.teapot(1.0, wire=False)
    assert vertices.shape == normals.shape == (32 * 64, 3)
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-6)
    # patches 3 (lid) and 5 (bottom) come 4th and 6th of the turned ones: copies 12-15 and 20-23
    assert np.array_equal(normals[12 * 64:12 * 64 + 8], np.tile([0, 1, 0], (8, 1)))
    assert np.array_equal(normals[20 * 64:20 * 64 + 8], np.tile([0, -1, 0], (8, 1)))
