"""Billboards (9.12-9.13): the quads' geometry against closed forms, and the drawing against Mesa's
fixed-function GL given the same client-array calls (tests/oracle.py), with fog, GL_MODULATE,
blending and the depth test on."""
import math

import numpy as np
import pytest

import glcompat
from glcompat import gl
from glcompat.matrix import look_at
from glcompat.techniques.billboards import (billboard_axes, billboard_corners, back_to_front, draw_billboards,
                                            smoke, vapor_trail)
from glcompat.techniques.puffs import gas_puff, load_puff, puff_texture, radial_puff
from glcompat.techniques.particles import Keyframes, ParticleSystem, Particles, over_life


def _particles(positions, size=1.0, angle=0.0, opacity=1.0):
    p = np.asarray(positions, np.float64).reshape(-1, 3)
    n = len(p)
    full = lambda v: np.broadcast_to(np.asarray(v, np.float64), (n,)).copy()   # noqa: E731
    return Particles(p, full(size), full(opacity), full(angle), np.zeros(n), np.ones(n))


EYE = np.array([1.0, 2.0, 6.0])
VIEW = look_at(EYE, (0, 0, 0), (0, 1, 0))


def test_identity_view_corners_are_the_closed_form():
    corners = billboard_corners(_particles([(0, 0, -5)], size=2.0), np.eye(4))
    np.testing.assert_allclose(corners[0], [(-1, -1, -5), (1, -1, -5), (1, 1, -5), (-1, 1, -5)], atol=1e-15)
    turned = billboard_corners(_particles([(0, 0, -5)], size=2.0, angle=math.pi / 2), np.eye(4))
    np.testing.assert_allclose(turned[0], [(1, -1, -5), (1, 1, -5), (-1, 1, -5), (-1, -1, -5)], atol=1e-15)


def test_spherical_billboards_face_the_eye_and_are_squares_of_their_size():
    rng = np.random.default_rng(1)
    centres = rng.uniform(-3, 3, (50, 3))
    sizes = rng.uniform(0.1, 2, 50)
    p = _particles(centres, size=sizes, angle=rng.uniform(0, 6, 50))
    corners = billboard_corners(p, VIEW)
    edge1, edge2 = corners[:, 1] - corners[:, 0], corners[:, 3] - corners[:, 0]
    np.testing.assert_allclose(np.linalg.norm(edge1, axis=1), sizes, atol=1e-12)
    np.testing.assert_allclose(np.sum(edge1 * edge2, axis=1), 0, atol=1e-12)
    normal = np.cross(edge1, edge2)
    to_eye = EYE - centres
    cosine = np.sum(normal * to_eye, axis=1) / np.linalg.norm(normal, axis=1) / np.linalg.norm(to_eye, axis=1)
    np.testing.assert_allclose(cosine, 1.0, atol=1e-12)   # counter-clockwise, facing the eye: front faces
    np.testing.assert_allclose(corners.mean(axis=1), centres, atol=1e-12)


def test_cylindrical_billboards_stand_on_their_axis_and_turn_towards_the_eye():
    rng = np.random.default_rng(2)
    centres = rng.uniform(-3, 3, (40, 3))
    right, up = billboard_axes(centres, VIEW, "cylindrical", (0, 1, 0))
    np.testing.assert_allclose(up, np.tile([0, 1, 0], (40, 1)), atol=1e-15)
    normal = np.cross(right, up)
    flat_to_eye = (EYE - centres) * [1, 0, 1]
    flat_to_eye /= np.linalg.norm(flat_to_eye, axis=1, keepdims=True)
    np.testing.assert_allclose(normal, flat_to_eye, atol=1e-12)


def test_degenerate_directions_stay_finite():
    """A billboard exactly at the eye is parallel to the screen; one straight below the eye (and
    an eye on a cylindrical billboard's axis) takes the camera's right."""
    right, up = billboard_axes([EYE, EYE - (0, 5, 0)], VIEW)
    view_right, view_up = VIEW[0, :3], VIEW[1, :3]
    np.testing.assert_allclose(right[0], view_right, atol=1e-12)
    np.testing.assert_allclose(up[0], view_up, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(right[1]), 1, atol=1e-12)
    right, up = billboard_axes([EYE - (0, 3, 0)], VIEW, "cylindrical")
    assert np.all(np.isfinite(right)) and abs(np.dot(right[0], (0, 1, 0))) < 1e-12
    with pytest.raises(ValueError, match="billboard mode must be one of spherical, cylindrical"):
        billboard_axes([(0, 0, 0)], VIEW, "round")


def test_what_is_at_the_eye_is_judged_per_billboard():
    """A far billboard in the same batch does not make a near one count as being at the eye."""
    right, up = billboard_axes([(3, 0, -4), (0, 0, -1e10)], np.eye(4))
    normal = np.cross(right[0], up[0])
    np.testing.assert_allclose(normal, [-0.6, 0, 0.8], atol=1e-12)      # towards the eye, not the screen's +z


def test_back_to_front_draws_the_farthest_first():
    positions = np.array([(0, 0, 0), (0, 0, 3), (0, 0, -4), (1, 0, 0)], float)
    order = back_to_front(positions, VIEW)
    distances = (positions @ VIEW[:3, :3].T + VIEW[:3, 3])[:, 2]
    assert np.all(np.diff(distances[order]) >= 0)
    assert order[0] == 2


def test_puff_images_from_files(tmp_path):
    from PIL import Image

    la = radial_puff(16)
    Image.fromarray(la[::-1], "LA").save(tmp_path / "puff.png")
    np.testing.assert_array_equal(load_puff(tmp_path / "puff.png"), la)
    Image.fromarray(la[::-1, :, 1], "L").save(tmp_path / "alpha.png")
    np.testing.assert_array_equal(load_puff(tmp_path / "alpha.png", alpha_only=True), la[..., 1:])
    with glcompat.create_context(8, 8):
        with pytest.raises(ValueError, match=r"uint8 \(h, w, 2\) luminance-alpha or \(h, w, 1\) alpha"):
            puff_texture(np.zeros((4, 4, 3), np.uint8))


@pytest.mark.parametrize("backend", ["numpy", "gpu"])
def test_gas_puff_is_the_volume_integral_of_its_gas(backend):
    """A uniform medium rho0 filling the cube: every ray's opacity is 1 - exp(-k rho0) and a row's
    luminance the light reaching it, ambient + (1 - ambient) exp(-k rho0 (1 - y)) at the row's
    height y, the same at every sample of the ray.  1/255: the 8-bit rounding (half a level) and
    the GPU's float32."""
    from glcompat.techniques.solid import SolidSpace

    rho0, k, ambient, n = 0.3, 4.0, 0.4, 12
    uniform = SolidSpace.from_array(np.full((2, 2, 2), rho0), dims=3)
    with glcompat.create_context(8, 8):
        image = gas_puff(uniform, size=n, depth=7, extinction=k, ambient=ambient, backend=backend)
        puff = gas_puff(size=16, backend=backend)           # the default SphericalGas: nothing at the corners
    np.testing.assert_allclose(image[..., 1] / 255, 1 - np.exp(-k * rho0), atol=1 / 255)
    height = (np.arange(n) + 0.5) / n
    light = ambient + (1 - ambient) * np.exp(-k * rho0 * (1 - height))
    np.testing.assert_allclose(image[..., 0] / 255, np.repeat(light[:, None], n, axis=1), atol=1 / 255)
    assert puff[0, 0, 1] == 0 and puff[8, 8, 1] > 100
    with pytest.raises(ValueError, match="size an int >= 2"):
        gas_puff(size=1)


# --- against Mesa ------------------------------------------------------------------------------------

def _plume(seed=4, capacity=400):
    s = ParticleSystem(capacity, 3.0, seed=seed, wind=(0.6, 0, 0), drag=0.9, acceleration=(0, 0.4, 0))
    s.size = Keyframes([0, 3], [0.25, 1.4])
    s.opacity = over_life(lambda f: 1 - f)
    s.emit(path=(-0.8, -1.2, 0), rate=25, velocity=(0, 0.6, 0), spread=0.25)
    for k in range(1, 91):
        s.advance(k / 30)
    return s


def _view(g, u, eye=(0.5, 0.8, 5.0), at=(0, 0, 0)):
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    u.gluPerspective(45, 1.25, 0.5, 30)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    u.gluLookAt(*eye, *at, 0, 1, 0)


def _wall(g):
    """An opaque quad through the plume, so the depth test cuts billboards."""
    g.glColor3f(0.6, 0.3, 0.2)
    g.glBegin(g.GL_QUADS)
    for x, y, z in ((-0.2, -2, -0.6), (2, -2, 0.8), (2, 2, 0.8), (-0.2, 2, -0.6)):
        g.glVertex3f(x, y, z)
    g.glEnd()


def test_smoke_matches_mesa_with_fog_blending_and_depth(differential):
    particles = _plume().particles()

    def scene(g, u):
        _view(g, u)
        g.glClearColor(0.15, 0.2, 0.35, 1)
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_FOG)
        g.glFogi(g.GL_FOG_MODE, g.GL_EXP)
        g.glFogf(g.GL_FOG_DENSITY, 0.12)
        g.glFogfv(g.GL_FOG_COLOR, (0.15, 0.2, 0.35, 1))
        _wall(g)
        style = smoke(puff_texture(radial_puff(32), gl=g), color=(0.85, 0.85, 0.9), opacity=0.7)
        assert style.draw(particles, gl=g) == len(particles)
    got, _, _, _, stats = differential(scene, 80, 64)
    assert stats["draw_calls"] == 2          # the wall, and every billboard in one draw


def test_vapor_trail_alpha_texture_matches_mesa(differential):
    trail = ParticleSystem(2000, 2.5, seed=9, drag=0.5)
    trail.size = Keyframes([0, 2.5], [0.08, 0.5])
    trail.opacity = over_life(lambda f: (1 - f) ** 2)
    trail.emit(path=lambda t: (2.2 * math.cos(0.6 * t), 0.6 * math.sin(1.2 * t), 2.2 * math.sin(0.6 * t)),
               spacing=0.04, spread=0.02)
    for k in range(1, 61):
        trail.advance(k / 30)
    particles = trail.particles()

    def scene(g, u):
        _view(g, u, eye=(0, 2, 6))
        g.glEnable(g.GL_DEPTH_TEST)
        vapor_trail(puff_texture(radial_puff(32, alpha_only=True), gl=g)).draw(particles, gl=g)
    differential(scene, 80, 64)


def test_cylindrical_opaque_billboards_match_mesa_without_blending(differential):
    """No blending: not sorted, depth written, the depth test decides; alpha test cuts the rim."""
    particles = _particles([(-1, 0, 0), (0, 0, -1), (1, 0.2, 0.5), (0.3, -0.5, 1.5)], size=1.2)

    def scene(g, u):
        _view(g, u, eye=(0.5, 3, 4))
        g.glEnable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_ALPHA_TEST)
        g.glAlphaFunc(g.GL_GREATER, 0.3)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glBindTexture(g.GL_TEXTURE_2D, puff_texture(radial_puff(32), gl=g))
        draw_billboards(particles, (0.9, 0.6, 0.3, 1), mode="cylindrical", gl=g)
    differential(scene, 64, 64)


def test_camera_inside_the_puff_cloud_matches_mesa(differential):
    """The eye among the billboards: some behind it, some clipped by the near plane."""
    s = _plume(capacity=300)
    particles = s.particles()
    inside = tuple(particles.position.mean(axis=0))        # the middle of the cloud, looking up the plume
    oldest = tuple(particles.position[0])

    def scene(g, u):
        _view(g, u, eye=inside, at=oldest)
        g.glEnable(g.GL_DEPTH_TEST)
        smoke(puff_texture(radial_puff(32), gl=g)).draw(particles, gl=g)
    got, _, _, _, _ = differential(scene, 64, 64)
    assert got[..., :3].max() > 60           # the view is filled with smoke, not empty


def test_a_billboard_exactly_at_the_eye_draws_nothing_and_breaks_nothing():
    """Parallel to the screen at eye depth 0: in front of the near plane, so clipped whole."""
    eye = (0.5, 0.8, 5.0)
    others = _particles([(0, 0, 0), (0.5, 0.5, -1)], size=1.0)
    with_eye = _particles([(0, 0, 0), (0.5, 0.5, -1), eye], size=1.0)
    images = []
    for particles in (others, with_eye):
        with glcompat.create_context(48, 48) as ctx:
            _view(gl, glcompat.glu, eye=eye)
            smoke(puff_texture(radial_puff(16))).draw(particles)
            images.append(ctx.read_pixels())
    assert images[0][..., :3].any()
    np.testing.assert_array_equal(images[1], images[0])


def test_a_style_leaves_the_scene_state_as_it_found_it():
    with glcompat.create_context(16, 16):
        style = smoke(puff_texture(radial_puff(8)))
        other = puff_texture(radial_puff(4))                 # bound now
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        style.draw(_particles([(0, 0, -2)]))
        assert int(np.ravel(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D))[0]) == other
        assert int(np.ravel(gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE))[0]) == gl.GL_REPLACE
        assert not gl.glIsEnabled(gl.GL_BLEND) and not gl.glIsEnabled(gl.GL_TEXTURE_2D)
        assert bool(np.ravel(gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK))[0])
