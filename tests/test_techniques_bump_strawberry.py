"""Exercise 9.2, the strawberry: the seed dimples are where the seeds are, in float64 and in the
image the per-fragment program draws."""
import numpy as np
import pytest

import glcompat
from glcompat import gl, glu
from glcompat.techniques import bump_render as br
from glcompat.techniques.bump import HeightMap, ParametricSurface
from glcompat.techniques.lighting import camera
from glcompat.techniques.strawberry import seed_directions, strawberry_bump

SEEDS = seed_directions(150)
BUMP = strawberry_bump(SEEDS)
SPHERE = ParametricSurface.sphere(1.0)


def _uv_of(directions):
    u = (np.arctan2(directions[:, 1], directions[:, 0]) / (2 * np.pi)) % 1.0
    return u, 1.0 - np.arccos(np.clip(directions[:, 2], -1, 1)) / np.pi


def test_seeds_are_spread_evenly_below_the_calyx():
    """Nearest-neighbour angles of the Fibonacci lattice vary little (within 20% of their mean)."""
    assert (SEEDS[:, 2] <= 0.8).all()
    np.testing.assert_allclose(np.linalg.norm(SEEDS, axis=1), 1.0)
    cos = SEEDS @ SEEDS.T
    np.fill_diagonal(cos, -1)
    nearest = np.arccos(cos.max(axis=1))
    assert nearest.std() < 0.2 * nearest.mean()


def test_the_dimples_bottom_out_at_the_seeds_float64():
    """At each seed the height is the dimple's depth (-0.02, neighbours add < 1e-3) and the
    gradient vanishes; a ring around it at the dimple's width is higher."""
    u, v = _uv_of(SEEDS)
    d, d_u, d_v = BUMP.derivatives(u, v)
    np.testing.assert_allclose(d, -0.02, atol=1e-3)
    interior = (v > 0.02) & (v < 0.98)
    assert np.abs(d_u[interior]).max() < 2e-3 and np.abs(d_v[interior]).max() < 2e-3
    e1 = np.cross(SEEDS, [0.0, 0.0, 1.0])
    e1 /= np.linalg.norm(e1, axis=1, keepdims=True)
    e2 = np.cross(SEEDS, e1)
    for a in np.linspace(0, 2 * np.pi, 12, endpoint=False):   # 0.07 rad (the width) from each seed
        around = np.cos(0.07) * SEEDS + np.sin(0.07) * (np.cos(a) * e1 + np.sin(a) * e2)
        assert (BUMP(*_uv_of(around)) > d + 0.005).all()


def test_analytic_derivatives_match_central_differences():
    rng = np.random.default_rng(2)
    u, v = rng.uniform(0, 1, 300), rng.uniform(0.05, 0.95, 300)
    _, d_u, d_v = BUMP.derivatives(u, v)
    h = 1e-6
    np.testing.assert_allclose(d_u, (BUMP(u + h, v) - BUMP(u - h, v)) / (2 * h), atol=1e-6)
    np.testing.assert_allclose(d_v, (BUMP(u, v + h) - BUMP(u, v - h)) / (2 * h), atol=1e-6)


SIZE = 160


def _render(height):
    with glcompat.create_context(SIZE, SIZE) as ctx:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        camera(gl, glu, (0, -4, 0.5), fovy=30, lights=[(gl.GL_LIGHT0, (0.3, 0.3, 1, 0))])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.8, 0.1, 0.1, 1))
        br.draw_bumped(br.tessellate(SPHERE, 128, 64), br.HeightTexture(height))
        image = ctx.read_pixels()[..., :3].astype(float)
        window = [glu.gluProject(*s) for s in SEEDS]
        modelview = np.asarray(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)).T
    return image, np.array(window), modelview


def test_the_rendered_dimples_are_at_the_projected_seeds():
    """The bumped minus the unbumped image: zero at a dimple's centre (its gradient vanishes), large
    on the ring where its slope is steepest.  For the seeds facing the viewer, the centre pixel's
    difference is under a third of the ring's on average."""
    bumped, window, modelview = _render(HeightMap.from_function(BUMP, (512, 256)))
    flat, _, _ = _render(HeightMap(np.zeros((4, 4))))
    diff = np.abs(bumped - flat).max(axis=2)
    facing = (SEEDS @ modelview[:3, :3].T)[:, 2] > 0.6
    centre, ring = [], []
    for x, y, _ in window[facing]:
        px, py = int(x), SIZE - 1 - int(y)
        centre.append(diff[py, px])
        yy, xx = np.mgrid[-5:6, -5:6]
        r = np.hypot(xx, yy)
        ring.append(diff[py - 5:py + 6, px - 5:px + 6][(r >= 1.5) & (r <= 3.5)].mean())
    centre, ring = np.array(centre), np.array(ring)
    print(f"{facing.sum()} seeds facing: centre difference {centre.mean():.1f}/255, ring {ring.mean():.1f}/255")
    assert facing.sum() > 20
    assert centre.mean() < ring.mean() / 3


def test_bad_seeds_are_clear_errors():
    with pytest.raises(ValueError, match="at least one seed"):
        seed_directions(0)
    with pytest.raises(ValueError, match=r"\(K, 3\)"):
        strawberry_bump(np.zeros((4, 2)))
    with pytest.raises(ValueError, match="width must be positive"):
        strawberry_bump(SEEDS, width=0)
