"""Soft particles: a billboard crossing a slanted wall fades as the float64 closed form of its
distance in front of the wall says; the hook is gone afterwards and bad input is refused."""
import numpy as np
import pytest

import glcompat
from glcompat import gl, glu
from glcompat.techniques.billboards import BillboardStyle
from glcompat.techniques.particles import Particles
from glcompat.techniques.softparticles import projection_uniforms, soft_particles

W, H = 96, 72
WALL = (0.6, 0.3, 0.2)
FADE = 0.6


def _billboard():
    """One white quad of edge 3 at eye depth 5, facing the eye (modelview identity)."""
    return Particles(np.array([[0.0, 0.0, -5.0]]), np.array([3.0]), np.ones(1), np.zeros(1), np.zeros(1), np.ones(1))


def _scene(soft, resized_from=None):
    """A wall through (x, z) = (-3, -3) and (3, -7), y in [-2, 2] (eye space: z = -5 - 2x/3), then
    the billboard; returns the image and the projection GL used.  ``resized_from``: first draw the
    same at that size, then resize the context to W x H."""
    with glcompat.create_context(*(resized_from or (W, H))) as ctx:
        if resized_from:
            _draw(soft)
            ctx.resize(W, H)
            gl.glViewport(0, 0, W, H)
            gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        projection = _draw(soft)
        assert "fragment_color" not in ctx.hooks        # the hook is only there while the billboards draw
        return ctx.read_pixels(), projection


def _draw(soft):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(45, W / H, 1, 20)
    projection = np.array(gl.glGetDoublev(gl.GL_PROJECTION_MATRIX), np.float64).reshape(4, 4).T
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glColor3f(*WALL)
    gl.glBegin(gl.GL_QUADS)
    for x, y, z in ((-3, -2, -3), (3, -2, -7), (3, 2, -7), (-3, 2, -3)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    BillboardStyle(None, (1, 1, 1, 1), soft=soft).draw(_billboard())
    return projection


def test_soft_billboard_fades_as_its_distance_in_front_of_the_wall():
    got, projection = _scene(FADE)
    # every pixel centre's ray: eye-space x = t xn / P00, y = t yn / P11 at eye distance t
    yn, xn = (np.mgrid[H - 1:-1:-1, 0:W] + 0.5) / np.array([H, W])[:, None, None] * 2 - 1
    gx, gy = xn / projection[0, 0], yn / projection[1, 1]
    wall_t = 5.0 / (1.0 - 2.0 / 3.0 * gx)                       # where the ray meets the wall
    inside = (np.abs(5 * gx) < 1.5 - 0.05) & (np.abs(5 * gy) < 1.5 - 0.05) & (np.abs(wall_t * gy) < 2 - 0.05)
    alpha = np.clip((wall_t - 5.0) / FADE, 0.0, 1.0)            # 0 where the wall is in front (depth test)
    wall = np.round(np.array(WALL) * 255)
    expected = alpha[..., None] * 255 + (1 - alpha[..., None]) * wall
    error = np.abs(got[..., :3].astype(float) - expected)[inside].max(axis=1)
    # 2/255: the 8-bit blend's rounding (1) and the 16-bit distance texture (20 / 65535 over a 0.6
    # fade: 0.13/255); the depth buffer's 24 bits add less than 1e-5 of a unit at distance 5
    print(f"soft particles: {inside.sum()} pixels, max error {error.max():.2f}/255, mean {error.mean():.3f}/255")
    assert inside.sum() > 1500 and error.max() <= 2.0
    assert (alpha[inside] > 0.05).any() and (alpha[inside] < 0.95).any()   # the fade itself is in view


def test_a_resized_context_gets_a_distance_texture_of_its_new_size():
    fresh, _ = _scene(FADE)
    resized, _ = _scene(FADE, resized_from=(40, 30))
    np.testing.assert_array_equal(resized, fresh)


def test_without_soft_the_billboard_cuts_the_wall_hard():
    hard, _ = _scene(None)
    soft, _ = _scene(FADE)
    assert (np.abs(hard.astype(int) - soft.astype(int)).max(axis=2) > 40).mean() > 0.02


def test_soft_particles_refuse_bad_input():
    with glcompat.create_context(8, 8):
        with pytest.raises(ValueError, match="a distance > 0"):
            with soft_particles(0.0):
                pass
        with pytest.raises(ValueError, match="draw them with glcompat.gl"):
            BillboardStyle(None, soft=0.5).draw(_billboard(), gl=object())
    infinite_far = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, -2], [0, 0, -1, 0]], float)
    with pytest.raises(ValueError, match="far plane"):
        projection_uniforms(infinite_far, (0, 0, 8, 8), (0, 1))
