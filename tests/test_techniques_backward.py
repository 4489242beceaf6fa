"""Backward texture mapping (9.3.2): the inverse screen map, point and area sampling in float64, and
GL's filters through the GL layer, on the chapter's receding checkerboard (Figure 9.2)."""
import numpy as np
import pytest

import glcompat
from glcompat.techniques.mapping import (LinearMP, Plane, ScreenMap, ViewProjection,
                                         backward_map, forward_map, gl_map)
from glcompat.techniques.aliasing import checkerboard, quarter_cylinder, receding_plane
from glcompat.techniques.solid import SolidSpace

SIZE = (32, 32)
RNG = np.random.default_rng(3)


def _floor_map():
    return receding_plane(SIZE)


def _checker():
    return checkerboard(16)


def test_the_screen_map_round_trips_on_a_plane_and_the_quarter_cylinder():
    floor = _floor_map()
    st = RNG.uniform([0, 0.05], [1, 1], (300, 2))   # t < 1/60 lies behind the eye: no window point
    np.testing.assert_allclose(floor.inverse(floor.forward(st)), st, atol=1e-10)
    cylinder = quarter_cylinder(SIZE)   # seen from outside, on its convex side
    st = RNG.uniform(0.05, 0.95, (300, 2))
    np.testing.assert_allclose(cylinder.inverse(cylinder.forward(st)), st, atol=1e-9)


def test_point_sampling_is_the_texture_at_each_pixel_centre():
    """A plane filling an orthographic view: pixel (row i, column j) samples the texture at
    s = (j + 0.5) / W, t = (H - i - 0.5) / H; a linear ramp gives exactly that."""
    vp = ViewProjection(np.eye(4), np.eye(4), (0, 0) + SIZE)
    M = ScreenMap(vp, Plane((-1, -1, 0), (2, 0, 0), (0, 2, 0)), LinearMP(1, 0, 0, 0, 1, 0))
    ramp = SolidSpace.from_function(lambda p: np.stack([p[:, 0], p[:, 1]], axis=1), dims=2, channels=2)
    image, coverage = backward_map(ramp, M, SIZE, "point")
    w, h = SIZE
    np.testing.assert_allclose(image[..., 0], np.tile((np.arange(w) + 0.5) / w, (h, 1)), atol=1e-12)
    np.testing.assert_allclose(image[..., 1], np.tile(((h - np.arange(h) - 0.5) / h)[:, None], (1, w)), atol=1e-12)
    assert (coverage == 1).all()


def test_rays_that_miss_the_surface_are_uncovered_not_zero():
    """A floor seen from above its horizon: the upper half of the window looks at the sky."""
    image, coverage = backward_map(_checker(), _floor_map(), SIZE, "point")
    assert coverage[0].sum() == 0 and coverage[-1].all()
    assert np.isfinite(image).all()


@pytest.fixture(scope="module")
def truth():
    """The area-averaged checkerboard, 16 x 16 samples a pixel (converged to 1/512)."""
    return backward_map(_checker(), _floor_map(), SIZE, "area", tolerance=1 / 512, max_samples=16)


def _error(image, truth):
    reference, coverage = truth
    covered = coverage > 0.99
    return np.abs(image[..., 0] - reference[..., 0])[covered].mean()


def test_area_averaging_removes_most_of_the_point_samplings_aliasing(truth):
    """Figure 9.2's moire: point sampling of the receding checkerboard errs by about 0.12 a pixel on
    average; area averaging (at most 8 x 8 samples) by a tenth of that."""
    point = _error(backward_map(_checker(), _floor_map(), SIZE, "point")[0], truth)
    area = _error(backward_map(_checker(), _floor_map(), SIZE, "area", tolerance=1 / 64, max_samples=8)[0], truth)
    print(f"mean error against the area-averaged truth: point {point:.4f}, area {area:.4f}")
    assert point > 0.05 and area < point / 5


def test_gl_filters_through_the_gl_layer(truth):
    """GL_NEAREST aliases as point sampling does; the mipmap chain (prefiltered, isotropic) errs less
    than GL_NEAREST against the area truth, and more than the area average (it blurs along the
    receding axis); anisotropic filtering takes several mipmap probes along the footprint's long
    axis, so it blurs less there and errs less than the isotropic chain."""
    with glcompat.create_context(*SIZE):
        errors = {f: _error(gl_map(_checker(), _floor_map(), SIZE, f, texels=256)[0], truth)
                  for f in ("nearest", "linear", "mipmap", "anisotropic")}
    point = _error(backward_map(_checker(), _floor_map(), SIZE, "point")[0], truth)
    print("GL filters' mean error against the area truth:", {k: round(v, 4) for k, v in errors.items()})
    assert abs(errors["nearest"] - point) < 0.03          # the same aliasing, up to texel rounding
    assert errors["mipmap"] < errors["nearest"] * 0.8
    assert errors["anisotropic"] < errors["mipmap"]


def test_gl_linear_matches_the_float64_linear_sampling_when_magnified():
    """An 8 x 8 texture magnified on a plane filling an orthographic view: GL_LINEAR on the GPU and
    the float64 linear sampling agree within 1.5/255 (llvmpipe's 8-bit filter weights and rounding)."""
    texels = RNG.integers(0, 256, (8, 8, 1)) / 255.0
    space = SolidSpace.from_array(texels, dims=2, wrap="clamp")
    vp = ViewProjection(np.eye(4), np.eye(4), (0, 0) + SIZE)
    M = ScreenMap(vp, Plane((-1, -1, 0), (2, 0, 0), (0, 2, 0)), LinearMP(1, 0, 0, 0, 1, 0))
    reference, _ = backward_map(space, M, SIZE, "point")
    with glcompat.create_context(*SIZE):
        image, coverage = gl_map(space, M, SIZE, "linear", texels=8)
    assert coverage.all()
    assert np.abs(image - reference).max() <= 1.5 / 255


def test_bad_input():
    with pytest.raises(ValueError, match="filter must be"):
        backward_map(_checker(), _floor_map(), SIZE, "bilinear")
    with pytest.raises(ValueError, match="do not span a plane"):
        Plane((0, 0, 0), (1, 0, 0), (2, 0, 0))
    with pytest.raises(TypeError, match="intersect"):
        ScreenMap(_floor_map().view_projection, LinearMP(1, 0, 0, 0, 1, 0), LinearMP(1, 0, 0, 0, 1, 0))


# --- forward mapping (9.3.1) ------------------------------------------------------------------------

def test_forward_mapping_covers_each_pixel_by_its_exact_area():
    """The texture square onto the window rectangle [3.5, 20.25] x [2.0, 10.5] (an orthographic plane):
    each pixel's coverage is the area of its overlap with that rectangle, to 1e-12."""
    w, h = SIZE
    x0, x1, y0, y1 = 3.5, 20.25, 2.0, 10.5
    to_ndc = lambda v, n: 2 * v / n - 1   # noqa: E731
    vp = ViewProjection(np.eye(4), np.eye(4), (0, 0) + SIZE)
    plane = Plane((to_ndc(x0, w), to_ndc(y0, h), 0), (to_ndc(x1, w) - to_ndc(x0, w), 0, 0),
                  (0, to_ndc(y1, h) - to_ndc(y0, h), 0))
    M = ScreenMap(vp, plane, LinearMP(1, 0, 0, 0, 1, 0))
    ones = SolidSpace.from_function(lambda p: np.ones(len(p)), dims=2)
    image, coverage = forward_map(ones, M, SIZE, texels=7)
    px = np.arange(w)
    py = np.arange(h)[::-1]   # rows top first
    overlap_x = np.clip(np.minimum(px + 1, x1) - np.maximum(px, x0), 0, None)
    overlap_y = np.clip(np.minimum(py + 1, y1) - np.maximum(py, y0), 0, None)
    np.testing.assert_allclose(coverage, overlap_y[:, None] * overlap_x[None, :], atol=1e-12)
    assert (image[coverage > 0] == 1).all()


def test_forward_mapping_agrees_with_area_averaged_backward_mapping(truth):
    """On the receding checkerboard, with texels inside single tiles (64 texels, 16 tiles), forward
    mapping's exact coverage reproduces the area-averaged truth where a pixel is covered once
    (mean error < 0.01: the edges flattened to 0.05 pixels and the truth's 1/512 convergence)."""
    image, coverage = forward_map(_checker(), _floor_map(), SIZE, texels=64)
    reference, ref_coverage = truth
    both = (coverage > 0.999) & (coverage < 1.001) & (ref_coverage > 0.999)
    assert both.sum() > 200
    error = np.abs(image[..., 0] - reference[..., 0])[both].mean()
    print(f"forward against the area truth: mean error {error:.4f} over {both.sum()} pixels")
    assert error < 0.01


def test_a_pixel_whose_footprint_is_the_whole_texture_takes_its_mean():
    """The unit square mapped onto exactly one pixel of a 4 x 4 window: its area average is the
    checkerboard's mean 1/2 (within 1/32: 32 x 32 jittered strata over 16 x 16 squares put a whole
    number of squares' edges in each stratum, so the estimate is exact up to the 8-sample levels'
    noise the convergence test passes through), and so is GL's mipmap chain at its 1 x 1 level
    (within 1/255, gluBuild2DMipmaps' rounding), while point sampling and GL_NEAREST see one
    square: 0 or 1."""
    size = (4, 4)
    vp = ViewProjection(np.eye(4), np.eye(4), (0, 0) + size)
    M = ScreenMap(vp, Plane((-0.5, -0.5, 0), (0.5, 0, 0), (0, 0.5, 0)), LinearMP(1, 0, 0, 0, 1, 0))
    area, coverage = backward_map(_checker(), M, size, "area", tolerance=1 / 512, max_samples=32)
    assert coverage[2, 1] == 1 and coverage.sum() == 1
    assert abs(area[2, 1, 0] - 0.5) <= 1 / 32
    point, _ = backward_map(_checker(), M, size, "point")
    assert point[2, 1, 0] in (0.0, 1.0)
    with glcompat.create_context(*size):
        mip, gl_coverage = gl_map(_checker(), M, size, "mipmap", texels=256, grid=1)
        nearest, _ = gl_map(_checker(), M, size, "nearest", texels=256, grid=1)
    assert gl_coverage[2, 1] == 1 and gl_coverage.sum() == 1
    assert abs(mip[2, 1, 0] - 0.5) <= 1 / 255
    assert nearest[2, 1, 0] in (0.0, 1.0)
