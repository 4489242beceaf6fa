"""Two-part mapping (9.4) onto trimesh meshes: the strategies of Figure 9.4 against closed forms,
seams and poles, rays that miss or are blocked, and Exercise 9.11's equal texel density."""
import numpy as np
import pytest
import trimesh

import glcompat
from glcompat.techniques.twopart import STRATEGIES, Box, Cylinder, Sphere, seam_artefacts, two_part_uv


def test_the_centroid_strategy_on_a_sphere_is_its_spherical_coordinates():
    mesh = trimesh.creation.uv_sphere(radius=0.7, count=[12, 20])
    result = two_part_uv(mesh, Sphere(radius=1.0), "centroid")
    v = mesh.vertices
    s = (np.arctan2(v[:, 1], v[:, 0]) / (2 * np.pi)) % 1.0
    t = 1.0 - np.arccos(np.clip(v[:, 2] / 0.7, -1, 1)) / np.pi
    ordinary = np.hypot(v[:, 0], v[:, 1]) > 1e-9           # the input's vertices come first, poles aside
    got = result.uv[: len(v)][ordinary]
    ds = np.abs(got[:, 0] - s[ordinary])
    assert np.minimum(ds, 1.0 - ds).max() < 1e-12           # s on the circle: 0 and 1 are one place
    np.testing.assert_allclose(got[:, 1], t[ordinary], atol=1e-12)
    assert len(result.missed) == 0


@pytest.mark.parametrize("strategy", STRATEGIES)
@pytest.mark.parametrize("mesh, surface", [
    (trimesh.creation.uv_sphere(radius=1.0, count=[16, 24]), Sphere(radius=1.1)),
    (trimesh.creation.icosphere(2, 0.9), Sphere(radius=1.0)),
    (trimesh.creation.cylinder(radius=0.8, height=1.5, sections=20), Cylinder(radius=1.0, height=1.5)),
], ids=["uv sphere", "icosphere", "cylinder"])
def test_seams_are_split_and_poles_take_their_triangles_s(mesh, surface, strategy):
    result = two_part_uv(mesh, surface, strategy)
    if len(result.missed) == len(mesh.vertices):
        pytest.skip("no vertex reached by this strategy here")   # reported by the miss test below
    assert result.seams > 0                     # the wrap of s crosses these meshes ...
    assert seam_artefacts(result) == 0          # ... and no triangle interpolates across it any more
    assert np.isfinite(result.uv[result.mesh.faces[np.isin(result.mesh.faces, result.missed).any(1) == 0]]).all()


def test_rays_that_miss_or_are_blocked_are_reported():
    outside = trimesh.creation.icosphere(2, 1.3)
    assert len(two_part_uv(outside, Sphere(radius=1.1), "object normal").missed) == len(outside.vertices)
    inner, outer = trimesh.creation.icosphere(1, 0.5), trimesh.creation.icosphere(1, 0.8)
    both = trimesh.util.concatenate([inner, outer])
    missed = two_part_uv(both, Sphere(radius=1.0), "surface normal").missed
    # from the intermediate sphere inward, the normal lines meet the outer sphere first
    assert set(missed) == set(range(len(inner.vertices)))


@pytest.mark.parametrize("extents", [(2.0, 1.0, 0.5), (0.3, 3.0, 1.2)])
def test_exercise_9_11_world_scaled_boxes_have_one_texel_density(extents):
    """Texture area over world area, per triangle: 1 / texel^2 on every face of boxes of different
    sizes with scale="world" (within 1%); the [0, 1]-per-face scale differs between faces."""
    box = trimesh.creation.box(extents=extents)
    half = np.asarray(extents) / 2

    def densities(result):
        faces = result.mesh.faces
        world = trimesh.triangles.area(result.mesh.vertices[faces])
        uv = result.uv[faces]
        a, b = uv[:, 1] - uv[:, 0], uv[:, 2] - uv[:, 0]
        tex = 0.5 * np.abs(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])
        return tex / world
    world = densities(two_part_uv(box, Box(half=half, scale="world", texel=0.25), "centroid"))
    np.testing.assert_allclose(world, 1 / 0.25 ** 2, rtol=0.01)
    per_face = densities(two_part_uv(box, Box(half=half), "centroid"))
    assert per_face.max() / per_face.min() > 1.5


def test_bad_input_is_a_clear_error():
    with pytest.raises(ValueError, match="no faces"):
        two_part_uv(trimesh.Trimesh(np.zeros((3, 3)), np.zeros((0, 3), int)), Sphere())
    with pytest.raises(ValueError, match="non-finite"):
        two_part_uv(trimesh.Trimesh([[0, 0, 0], [1, 0, 0], [np.nan, 1, 0]], [[0, 1, 2]], process=False), Sphere())
    with pytest.raises(ValueError, match="strategy"):
        two_part_uv(trimesh.creation.box(), Box(), "radial")
    flat = trimesh.Trimesh([[0.5, 0, 0], [0.6, 0, 0], [0.7, 0, 0]], [[0, 1, 2]], process=False)   # zero area
    result = two_part_uv(flat, Sphere(), "centroid")
    assert result.uv.shape == (3, 2)


def _drawn(result, uv=None):
    """``result`` drawn by twopart.draw (or its coordinates ``uv`` sent as float32 without the
    reduction) with an 8 x 8 nearest-filtered, repeating checker, into a 64 x 64 image."""
    from glcompat import gl, glu
    from glcompat.techniques.twopart import draw

    with glcompat.create_context(64, 64) as ctx:
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPerspective(40, 1, 0.5, 10)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        glu.gluLookAt(2.2, 1.8, 2.6, 0, 0, 0, 0, 1, 0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        name = checker_texture()
        gl.glEnable(gl.GL_TEXTURE_2D)
        if uv is None:
            draw(result)
        else:
            faces = result.mesh.faces.ravel()
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
            gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.asarray(result.mesh.vertices, np.float32)[faces])
            gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, uv.astype(np.float32)[faces])
            gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(faces))
        gl.glDeleteTextures([name])
        return ctx.read_pixels()[..., :3].astype(int)


def checker_texture():
    from glcompat import gl

    image = ((np.indices((8, 8)).sum(axis=0) % 2) * 255).astype(np.uint8)
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE, 8, 8, 0, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, image)
    for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_NEAREST)
    return name


def test_texture_coordinates_of_a_million_are_reduced_before_float32():
    """A unit box far from the world's origin (x = 1e6) with world-anchored coordinates: s and t
    are about 1e6, where float32 steps by 1/16.  draw reduces each triangle by whole periods in
    float64 first, so the image equals that of the same box at the origin (exactly: the reduced
    coordinates agree to 1e-10); sending the float32 coordinates unreduced visibly does not."""
    near = two_part_uv(trimesh.creation.box(), Box(half=(0.5,) * 3, scale="world", texel=0.25, anchor="world"))
    far_box = Box(centre=(1e6, 0, 0), half=(0.5,) * 3, scale="world", texel=0.25, anchor="world")
    moved = trimesh.creation.box()
    moved.apply_translation((1e6, 0, 0))
    far = two_part_uv(moved, far_box)
    assert np.abs(far.uv).max() > 3.9e6
    far.mesh.vertices = near.mesh.vertices          # drawn where the near box is, with the far box's uv
    reference = _drawn(near)
    assert (reference.max(axis=2) > 200).mean() > 0.05 and (reference.max(axis=2) < 40).mean() > 0.05
    assert np.array_equal(_drawn(far), reference)
    naive = _drawn(far, far.uv)
    assert (np.abs(naive - reference).max(axis=2) > 100).mean() > 0.02


def test_demo_9_1_puts_both_texture_colours_on_every_object():
    """Every panel of the Exercise 9.1 demo shows the checker's cream and red squares (lit)."""
    import importlib

    image = importlib.import_module("glcompat.demos.twopart_9_1").DEMO.render((480, 320), frames=1)
    for row in range(2):
        for col in range(3):
            panel = image[row * 160:(row + 1) * 160, col * 160:(col + 1) * 160, :3].astype(int)
            red = (panel[..., 0] > 100) & (panel[..., 1] < 0.5 * panel[..., 0])
            cream = (panel.min(axis=2) > 120) & (panel[..., 2] > 0.6 * panel[..., 0])
            assert red.mean() > 0.03 and cream.mean() > 0.03, (row, col, red.mean(), cream.mean())
