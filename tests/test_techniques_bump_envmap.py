"""Exercise 9.4: a mirror sphere near other objects, environment-mapped through GL (sphere map and
cube map) against float64 ray tracing; the difference is the map's parallax."""
import numpy as np
import pytest

import glcompat
from glcompat import gl, glu
from glcompat.techniques import envmap
from glcompat.techniques.lighting import GLScene, camera

SIZE = 128
MIRROR = ((0.0, 0.0, 0.0), 1.0)
ENV = envmap.Environment.default()


def view():
    camera(gl, glu, (0.5, -4.5, 1.0), fovy=40, near=0.5, far=20)


def test_sphere_map_directions_invert_gls_formula():
    """s = r_x / m + 1/2, t = r_y / m + 1/2 (GL 1.5, 2.11.4) of the inverted directions gives back
    each texel centre, for the texels inside the disc; the directions are unit vectors."""
    size = 32
    r = envmap.sphere_map_directions(size)
    np.testing.assert_allclose(np.linalg.norm(r, axis=1), 1.0, atol=1e-12)
    m = 2 * np.sqrt(r[:, 0] ** 2 + r[:, 1] ** 2 + (r[:, 2] + 1) ** 2)
    c = (np.arange(size) + 0.5) / size
    s, t = (g.ravel() for g in np.meshgrid(c, c))
    inside = (2 * s - 1) ** 2 + (2 * t - 1) ** 2 < 0.98
    np.testing.assert_allclose(r[inside, 0] / m[inside] + 0.5, s[inside], atol=1e-9)
    np.testing.assert_allclose(r[inside, 1] / m[inside] + 0.5, t[inside], atol=1e-9)


def test_cube_map_faces_look_along_gls_axes():
    """Each face's centre texel sees straight along its axis: the +Z face sees the sky overhead,
    the -Z face the floor, +X the red sphere at x = 1.9."""
    faces = envmap.cube_map(ENV, MIRROR[0], 16)
    centre = [f[7:9, 7:9].reshape(-1, 3).mean(axis=0) for f in faces]
    sky_up = envmap.Environment()._sky(np.array([[0, 0, 1.0]]))[0] * 255
    np.testing.assert_allclose(centre[4], sky_up, atol=2)
    assert centre[0][0] > 1.5 * centre[0][1]          # +X: red
    assert np.abs(centre[5] - centre[5].mean()).max() < 15   # -Z: the grey checker floor


def _panels():
    """(sphere map, cube map) GL images, the map-assumption reference, the ray-traced truth, mask."""
    with glcompat.create_context(SIZE, SIZE) as ctx:
        view()
        scene = GLScene.current()
        images = []
        for cube in (False, True):
            gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
            if cube:
                texture = envmap.upload_cube_map(envmap.cube_map(ENV, MIRROR[0], 128))
            else:
                texture = envmap.upload_sphere_map(envmap.sphere_map(ENV, MIRROR[0], scene.modelview, 256))
            gl.glHint(glcompat.TEXGEN_HINT, gl.GL_NICEST)   # texgen per fragment: the map, not the mesh
            envmap.draw_mirror(MIRROR, texture, cube=cube)
            images.append(ctx.read_pixels()[..., :3].astype(float) / 255)
    lookup, hit = envmap.lookup_reference(ENV, MIRROR, scene, SIZE, SIZE)
    truth, _ = envmap.ray_traced(ENV, MIRROR, scene, SIZE, SIZE)
    inner = hit.copy()
    for _ in range(2):   # 2 pixels inside the silhouette: the 64 x 32 gluSphere's edge is inside the sphere's
        inner[1:-1, 1:-1] &= inner[:-2, 1:-1] & inner[2:, 1:-1] & inner[1:-1, :-2] & inner[1:-1, 2:]
    return images, lookup, truth, inner


@pytest.fixture(scope="module")
def panels():
    return _panels()


def _err(a, b, mask):
    return np.abs(a - b).max(axis=2)[mask] * 255


def test_gl_environment_maps_match_the_maps_own_assumption(panels):
    """Against the reflected ray traced from the centre (what a perfect map holds), GL's images
    differ by the maps' sampling: the 256-texel sphere map is coarsest at its rim (grazing
    reflections), the 128-texel cube map is uniform.  Bounds: mean < 6/255 for both."""
    (sphere, cube), lookup, _, inner = panels
    for name, image in (("sphere map", sphere), ("cube map", cube)):
        e = _err(image, lookup, inner)
        print(f"{name} vs exact lookup from the centre: mean {e.mean():.2f}/255, p99 {np.percentile(e, 99):.0f}/255")
        assert e.mean() < 6


def test_the_ray_traced_sphere_shows_the_parallax_the_maps_miss(panels):
    """The ray traced reflection starts on the sphere, not at its centre: near objects (the red and
    green spheres, within two radii) are displaced in the maps.  The maps' error against the truth
    is concentrated where the two references differ (the parallax pixels): there it is several
    times the error elsewhere."""
    (sphere, cube), lookup, truth, inner = panels
    parallax = _err(lookup, truth, inner) > 24
    assert 0.01 < parallax.mean() < 0.5
    for name, image in (("sphere map", sphere), ("cube map", cube)):
        e = _err(image, truth, inner)
        print(f"{name} vs ray traced: mean {e.mean():.2f}/255; on the {parallax.mean():.1%} parallax pixels "
              f"{e[parallax].mean():.0f}/255, elsewhere {e[~parallax].mean():.1f}/255")
        assert e[parallax].mean() > 4 * e[~parallax].mean()
