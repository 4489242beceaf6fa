"""Solid spaces (9.1): the float64 sampling against closed forms, and the GPU path (the texture GL
samples) against the float64 reference."""
import numpy as np
import pytest

import glcompat
from glcompat import gl
from glcompat.techniques.solid import SolidSpace

RNG = np.random.default_rng(7)


def test_nearest_and_linear_sample_as_gl_does():
    a = np.arange(12, dtype=float).reshape(3, 4)      # 3 rows (t), 4 columns (s)
    nearest = SolidSpace.from_array(a, sampling="nearest")
    assert nearest([[0.1, 0.1], [0.9, 0.1], [0.1, 0.9], [0.99, 0.99]]).ravel().tolist() == [0, 3, 8, 11]
    linear = SolidSpace.from_array(a)
    # texel centres give the texels; halfway between two centres, their mean
    assert linear([[0.125, 1 / 6], [0.375, 0.5]]).ravel() == pytest.approx([0.0, 5.0])
    assert linear([[0.25, 1 / 6], [0.375, 1 / 3]]).ravel() == pytest.approx([0.5, 3.0])


def test_wrap_modes():
    a = RNG.random((5, 7, 2))
    rep = SolidSpace.from_array(a, dims=2, wrap="repeat")
    p = RNG.random((50, 2))
    np.testing.assert_allclose(rep(p + [3.0, -2.0]), rep(p), atol=1e-12)
    clamp = SolidSpace.from_array(a, dims=2, wrap="clamp")
    np.testing.assert_allclose(clamp([[-4.0, 0.5 / 5]]), [a[0, 0]], atol=1e-12)      # held at the edge texel
    np.testing.assert_allclose(clamp([[9.0, 4.5 / 5]]), [a[4, 6]], atol=1e-12)


def test_linear_is_the_trilinear_closed_form_in_3d():
    """A linear function of the voxel index is reproduced exactly between the centres."""
    d, h, w = 4, 5, 6
    k, j, i = np.meshgrid(np.arange(d), np.arange(h), np.arange(w), indexing="ij")
    vol = 0.3 * i + 0.7 * j - 0.2 * k
    space = SolidSpace.from_array(vol, dims=3, wrap="clamp")
    p = RNG.uniform(0.5, 1.0, (200, 3)) * [1 / w * (w - 1), 1 / h * (h - 1), 1 / d * (d - 1)]
    p += [0.5 / w, 0.5 / h, 0.5 / d]       # inside the centres' hull
    expected = 0.3 * (p[:, 0] * w - 0.5) + 0.7 * (p[:, 1] * h - 0.5) - 0.2 * (p[:, 2] * d - 0.5)
    np.testing.assert_allclose(space(p).ravel(), expected, atol=1e-12)


def test_time_is_one_more_dimension():
    frames = np.stack([np.zeros((2, 2)), np.ones((2, 2)) * 10])
    space = SolidSpace.from_array(frames, timed=True)
    assert space.arity == 3
    assert space([[0.5, 0.5, 0.0], [0.5, 0.5, 0.25], [0.5, 0.5, 1.0], [0.5, 0.5, 7.0]]).ravel() == pytest.approx(
        [0.0, 2.5, 10.0, 10.0])


def test_from_function_and_bad_input():
    rings = SolidSpace.from_function(lambda p: np.hypot(p[:, 0] - 0.5, p[:, 1] - 0.5), dims=2)
    assert rings([[0.5, 0.5], [1.0, 0.5]]).ravel() == pytest.approx([0.0, 0.5])
    with pytest.raises(ValueError, match="NaN"):
        rings([[0.5, np.nan]])
    with pytest.raises(ValueError, match=r"\(N, 2\)"):
        rings(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="dims=2 or dims=3"):
        SolidSpace.from_array(np.zeros((4, 4, 3)))
    with pytest.raises(ValueError, match="2 or 3 dimensions"):
        SolidSpace.from_function(lambda p: p[:, 0], dims=4)
    with pytest.raises(ValueError, match="NaN or infinite"):
        SolidSpace.from_array(np.full((2, 2), np.inf))
    with pytest.raises(ValueError, match="returned shape"):
        SolidSpace.from_function(lambda p: p, dims=2, channels=1)([[0.1, 0.2]])


def _draw_textured_quad(target, r=0.5):
    gl.glEnable(target)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glBegin(gl.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        if target == gl.GL_TEXTURE_3D:
            gl.glTexCoord3f(s, t, r)
        else:
            gl.glTexCoord2f(s, t)
        gl.glVertex2f(2 * s - 1, 2 * t - 1)
    gl.glEnd()


@pytest.mark.parametrize("sampling", ["nearest", "linear"])
def test_the_texture_gl_samples_is_the_space(sampling):
    """A 2-D space on a full-window quad: pixel (i, j) samples at its centre ((i + 0.5) / W, ...).
    Reference: the float64 space at those points, from the 8-bit texels GL keeps.  Tolerance 1.5/255:
    the framebuffer's rounding (0.5/255) plus, for linear, llvmpipe's fixed-point filter weights
    (1/256 steps: up to 1/512 per axis on a texel difference of at most 1, so 1/256 for two axes)."""
    texels = RNG.integers(0, 256, (8, 8, 3)).astype(np.float64) / 255
    space = SolidSpace.from_array(texels, dims=2, sampling=sampling)
    with glcompat.create_context(40, 40) as ctx:
        space.to_texture()
        _draw_textured_quad(gl.GL_TEXTURE_2D)
        img = ctx.read_pixels()[::-1, :, :3].astype(np.float64) / 255    # bottom row first
    centres, _ = space.texel_centres((40, 40))
    expected = space(centres).reshape(40, 40, 3)
    assert np.abs(img - expected).max() <= 1.5 / 255


def test_a_function_space_as_a_3d_texture():
    """A smooth 3-D function uploaded at 16^3 and sampled by GL on the slice r = 0.5 matches the
    float64 function within the texture's resolution (linear interpolation of a function with
    second derivatives <= 2 * pi^2 over texels of 1/16: |error| <= 0.04) plus 8-bit rounding."""
    space = SolidSpace.from_function(lambda p: 0.5 + 0.5 * np.sin(np.pi * p[:, 0]) * np.cos(np.pi * p[:, 1]),
                                     dims=3)
    with glcompat.create_context(32, 32) as ctx:
        name = space.to_texture(16)
        assert gl.glIsTexture(name)
        _draw_textured_quad(gl.GL_TEXTURE_3D, r=0.5)
        img = ctx.read_pixels()[::-1, :, 0].astype(np.float64) / 255
    centres, _ = space.texel_centres((32, 32, 1))
    centres[:, 2] = 0.5
    truth = space(centres).reshape(32, 32)
    inner = (slice(1, -1), slice(1, -1))    # away from the clamped borders
    assert np.abs(img - truth)[inner].max() <= 0.04 + 1.0 / 255
