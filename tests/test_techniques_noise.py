"""Noise and turbulence (9.11): the float64 reference against its definition and closed forms, and
the GLSL twins (shaders/noise.glsl) against the reference."""
import functools
import warnings

import numpy as np
import pytest

import glcompat
from glcompat.errata import BookModeWarning
from glcompat.techniques import noise as nz

RNG = np.random.default_rng(11)


@pytest.fixture(scope="module")
def gpu():
    with glcompat.create_context(8, 8) as context:
        yield context


def test_lattice_points_give_the_lattice_values_and_the_grid_is_periodic():
    table = nz.lattice_values(seed=3, size=8)
    k, j, i = RNG.integers(0, 8, (3, 50))
    points = np.stack([i, j, k], axis=1).astype(float)
    np.testing.assert_array_equal(nz.lattice_noise(points, seed=3, size=8), table[k, j, i])
    p = RNG.uniform(0, 8, (200, 3))
    # the period shift is exact in float64 for these magnitudes, so the values agree to rounding
    np.testing.assert_allclose(nz.lattice_noise(p + [8, -16, 24], seed=3, size=8), nz.lattice_noise(p, seed=3, size=8),
                               atol=1e-12)


def test_lattice_noise_is_trilinear_between_the_points():
    """Along each axis inside a cell the noise is linear: the midpoint is the mean of the ends."""
    base = np.floor(RNG.uniform(-20, 20, (100, 3)))
    f = RNG.random((100, 3))
    for axis in range(3):
        a, b = base + f, base + f
        a[:, axis], b[:, axis] = base[:, axis], base[:, axis] + 1
        mid = (a + b) / 2
        np.testing.assert_allclose(nz.lattice_noise(mid), (nz.lattice_noise(a) + nz.lattice_noise(b)) / 2, atol=1e-12)


def test_lattice_noise_values_and_seeds():
    v = nz.lattice_noise(RNG.uniform(-100, 100, (20000, 3)))
    assert v.min() >= 0.0 and v.max() < 1.0
    assert 0.45 < v.mean() < 0.55                   # uniform lattice values: mean 1/2
    table = nz.lattice_values(seed=0, size=32)
    assert abs(table.mean() - 0.5) < 0.01 and abs(table.var() - 1 / 12) < 0.005   # U(0, 1): var 1/12
    assert not np.array_equal(table, nz.lattice_values(seed=1, size=32))
    np.testing.assert_array_equal(table, nz.lattice_values(seed=0, size=32))       # same seed, same values


def test_perlin_reference_value():
    assert nz.perlin_noise([3.14, 42, 7])[0] == pytest.approx(0.13691995878400012, abs=1e-15)
    # zero at every lattice point (a gradient noise), period 256
    assert np.abs(nz.perlin_noise(np.floor(RNG.uniform(-500, 500, (50, 3))))).max() == 0.0
    p = RNG.uniform(0, 1, (50, 3))
    np.testing.assert_allclose(nz.perlin_noise(p + 256 * 3), nz.perlin_noise(p), atol=1e-9)


def test_turbulence_is_the_sum_of_octaves():
    p = RNG.uniform(-3, 3, (100, 3))
    expected = sum(nz.lattice_noise(p * 2 ** k) / 2 ** k for k in range(6))   # scales 1 .. 1/32 > 1/64
    np.testing.assert_allclose(nz.turbulence(p, 1 / 64), expected, atol=1e-12)
    assert nz.octaves(1 / 64) == 6 and nz.octaves(0.5) == 1 and nz.octaves(1.0) == 0
    assert np.all(nz.turbulence(p, 2.0) == 0.0)       # the loop never runs


def test_printed_turbulence_compounds_the_division_and_warns():
    p = RNG.uniform(-3, 3, (100, 3))
    with pytest.warns(BookModeWarning, match="1, 2, 8, 64"):
        printed = nz.turbulence(p, 1 / 16, printed=True)
    expected = sum(nz.lattice_noise(p * f) * s for f, s in ((1, 1), (2, 0.5), (8, 0.25), (64, 0.125)))
    np.testing.assert_allclose(printed, expected, atol=1e-12)
    glcompat.book_mode(True)
    try:
        with pytest.warns(BookModeWarning):
            np.testing.assert_allclose(nz.turbulence(p, 1 / 16), expected, atol=1e-12)
    finally:
        glcompat.book_mode(False)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        nz.turbulence(p, 1 / 16)                        # the intended loop: no warning


@pytest.mark.parametrize("pixel_size", [0.0, -1.0, float("nan")])
def test_pixel_size_that_never_ends_the_loop_is_a_value_error(pixel_size):
    with pytest.raises(ValueError, match="pixel_size > 0"):
        nz.turbulence(np.zeros((1, 3)), pixel_size)


def test_bad_points_and_lattices_are_value_errors():
    with pytest.raises(ValueError, match=r"\(N, 3\)"):
        nz.lattice_noise(np.zeros((4, 2)))
    with pytest.raises(ValueError, match="NaN"):
        nz.perlin_noise([[0.0, np.nan, 1.0]])
    with pytest.raises(ValueError, match="seed"):
        nz.lattice_noise(np.zeros((1, 3)), seed=-1)
    with pytest.raises(ValueError, match="size"):
        nz.lattice_noise(np.zeros((1, 3)), size=0)


def test_huge_and_negative_coordinates_keep_their_fraction():
    """At 1e6 float64 keeps the fraction to 1e-10: noise(1e6 + f) equals noise(f + 1e6 mod 64)."""
    f = RNG.uniform(0, 1, (100, 3))
    for offset in (1e6, -1e6, 1e6 + 0.5):
        shift = np.mod(offset, 64)          # the period of the default lattice
        np.testing.assert_allclose(nz.lattice_noise(f + offset), nz.lattice_noise(f + shift), atol=1e-9)
        np.testing.assert_allclose(nz.turbulence(f + offset, 1 / 256), nz.turbulence(f + shift, 1 / 256), atol=1e-6)
        assert np.isfinite(nz.turbulence(f + offset, 1 / 256, noise=nz.perlin_noise)).all()


# --- the GLSL twins ------------------------------------------------------------------------------------

# float32 interpolation of float32 lattice values: a few ulps of 1 (1e-7) a noise, summed over octaves
GPU_TOLERANCE = 1e-5


@pytest.mark.parametrize("noise", [nz.lattice_noise, nz.perlin_noise, functools.partial(nz.lattice_noise, seed=9, size=13)],
                         ids=["lattice", "perlin", "lattice-seed9-size13"])
def test_glsl_noise_and_turbulence_agree_with_float64(gpu, noise):
    p = RNG.uniform(-40, 40, (3000, 3))
    np.testing.assert_allclose(nz.noise_gpu(p, noise), noise(p), atol=GPU_TOLERANCE)
    np.testing.assert_allclose(nz.turbulence_gpu(p, 1 / 128, noise), nz.turbulence(p, 1 / 128, noise), atol=GPU_TOLERANCE)


def test_glsl_turbulence_at_a_million(gpu):
    """Split in float64 on the CPU, doubled exactly on the GPU: 1e6 and -1e6 agree as well as 0."""
    p = RNG.uniform(0, 1, (2000, 3)) + RNG.choice([1e6, -1e6, 0.0], (2000, 1))
    np.testing.assert_allclose(nz.turbulence_gpu(p, 1 / 256), nz.turbulence(p, 1 / 256), atol=GPU_TOLERANCE)


def test_glsl_printed_turbulence(gpu):
    # printed frequencies reach 2^6 here: the float32 fraction (24 bits) keeps 18 of them
    p = RNG.uniform(-4, 4, (1000, 3))
    with pytest.warns(BookModeWarning):
        got = nz.turbulence_gpu(p, 1 / 16, printed=True)
    with pytest.warns(BookModeWarning):
        expected = nz.turbulence(p, 1 / 16, printed=True)
    np.testing.assert_allclose(got, expected, atol=1e-4)


def test_noise_without_a_glsl_twin_is_a_value_error(gpu):
    with pytest.raises(ValueError, match="GPU twin"):
        nz.noise_gpu(np.zeros((2, 3)), noise=lambda p: p[:, 0])


def test_glsl_point_forms_for_shaders_of_ones_own(gpu):
    """lattice_noise(vec3 p, seed, size) and perlin_noise(vec3 p) take a float32 point: for points of
    modest size they agree with float64 as the split forms do."""
    from glcompat.techniques.shaderpass import evaluate

    p = RNG.uniform(-20, 20, (2000, 3)).astype(np.float32).astype(np.float64)   # exactly what the GPU gets
    got = evaluate("result.xy = vec2(lattice_noise(p.xyz, 4u, 16), perlin_noise(p.xyz));", {"p": p},
                   declarations=nz.glsl_library())
    np.testing.assert_allclose(got[:, 0], nz.lattice_noise(p, seed=4, size=16), atol=GPU_TOLERANCE)
    np.testing.assert_allclose(got[:, 1], nz.perlin_noise(p), atol=GPU_TOLERANCE)
