"""Two-part mapping (9.4) onto trimesh meshes: the strategies of Figure 9.4 against closed forms,
seams and poles, rays that miss or are blocked, and Exercise 9.11's equal texel density."""
import numpy as np
import pytest
import trimesh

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
