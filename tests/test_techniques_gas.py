"""Gases (9.11): basic_gas against its definition, the shapes against their closed forms, time as a
fourth dimension, and the GLSL twins (shaders/gas.glsl, density textures) against float64."""
import numpy as np
import pytest

import glcompat
from glcompat.techniques import gas
from glcompat.techniques.density import GLSLDensity, SpaceDensity, as_density, density_gpu
from glcompat.techniques.noise import lattice_noise, perlin_noise, turbulence
from glcompat.techniques.solid import SolidSpace

RNG = np.random.default_rng(5)
POINTS = RNG.random((3000, 3))


@pytest.fixture(scope="module")
def gpu():
    with glcompat.create_context(8, 8) as context:
        yield context


def test_basic_gas_is_the_power_of_the_scaled_turbulence():
    p = RNG.uniform(-2, 2, (200, 3))
    expected = (turbulence(p, 1 / 32) * 0.7) ** 2.5     # lattice turbulence is > 0: no clamping here
    np.testing.assert_allclose(gas.basic_gas(p, 0.7, 2.5, 1 / 32), expected, rtol=1e-12)


def test_basic_gas_never_gives_nan():
    """Perlin noise's turbulence goes negative; a negative base to a fractional power is NaN in
    numpy, so the gas clamps it to no gas."""
    p = RNG.uniform(-5, 5, (5000, 3))
    turb = turbulence(p, 1 / 16, perlin_noise)
    assert (turb < 0).any()
    rho = gas.basic_gas(p, 0.9, 1.5, 1 / 16, noise=perlin_noise)
    assert np.isfinite(rho).all() and (rho[turb <= 0] == 0).all() and (rho >= 0).all()
    assert (gas.basic_gas(p, 0.0, 2.0, 1 / 16) == 0).all()           # no density at all


@pytest.mark.parametrize("args, match", [((1.5, 2.0, 0.1), "parms\\[1\\]"), ((0.5, -1.0, 0.1), "parms\\[2\\]"),
                                         ((0.5, 2.0, 0.0), "pixel_size"), ((np.nan, 2.0, 0.1), "parms\\[1\\]")])
def test_bad_parameters_are_value_errors(args, match):
    with pytest.raises(ValueError, match=match):
        gas.basic_gas(np.zeros((1, 3)), *args)


def test_sphere_attenuation_closed_form():
    g = gas.SphericalGas(center=(0.5, 0.5, 0.5), radius=0.4)
    d = RNG.uniform(0, 0.6, 500)
    direction = RNG.normal(size=(500, 3))
    p = 0.5 + direction / np.linalg.norm(direction, axis=1)[:, None] * d[:, None]
    base = gas.BasicGas()(p)
    np.testing.assert_allclose(g(p), base * np.clip(1 - d ** 2 / 0.16, 0, 1), rtol=1e-12, atol=1e-15)
    assert (g(p)[d >= 0.4] == 0).all()


def test_plume_shape_widens_and_fades_with_height():
    g = gas.Plume(base=(0.5, 0.1, 0.5), radius=0.1, height=0.8, spread=1.0)
    h = np.array([0.0, 0.4, 0.8])          # heights above the base
    # at a radius 0.15 the plume is empty at the base (r = 0.1) and inside it higher up (r = 0.15, 0.2)
    p = np.stack([0.5 + np.array([0.15, 0.15, 0.15]), 0.1 + h, np.full(3, 0.5)], axis=1)
    across = np.clip(1 - 0.15 ** 2 / (0.1 * (1 + h / 0.8)) ** 2, 0, 1)
    np.testing.assert_allclose(g.shape(p), across * (1 - h / 0.8), atol=1e-12)
    below_and_above = np.array([[0.5, 0.05, 0.5], [0.5, 0.95, 0.5]])
    assert (g.shape(below_and_above) == 0).all()


def test_time_is_the_fourth_dimension():
    """S(r, s, t, T): the noise moves with the velocity, so the gas at T is the gas at 0 sampled
    where the noise came from; (N, 4) points and at(T) agree."""
    steam = gas.Steam()
    T = 0.75
    moved = steam.at(T)(POINTS)
    np.testing.assert_allclose(gas.Steam(time=T)(POINTS), moved, rtol=1e-12)
    np.testing.assert_allclose(steam(np.column_stack([POINTS, np.full(len(POINTS), T)])), moved, rtol=1e-12)
    # the turbulence part shifts: BasicGas at T equals BasicGas at 0 with the origin moved back
    drift = gas.BasicGas(velocity=(0.0, 2.0, 0.0))
    np.testing.assert_allclose(drift.at(T)(POINTS), gas.BasicGas(origin=(0.0, -1.5, 0.0))(POINTS), rtol=1e-12)
    assert not np.allclose(moved, steam(POINTS))


def test_a_gas_takes_any_glsl_twinned_noise_only():
    with pytest.raises(ValueError, match="GPU twin"):
        gas.BasicGas(noise=lambda p: p[:, 0])


# --- the GPU twins -------------------------------------------------------------------------------------

# float32 turbulence (1e-5, see the noise tests) through the power function with exponents <= 3
# and densities below 2: a few 1e-5
GPU_TOLERANCE = 5e-5


@pytest.mark.parametrize("g", [gas.BasicGas(), gas.BasicGas(noise=perlin_noise, velocity=(1, 2, 3), time=1e5),
                               gas.SphericalGas(), gas.Plume(time=3.0), gas.Steam().at(1e4)],
                         ids=["basic", "perlin-drifting-1e5", "sphere", "plume", "steam-1e4"])
def test_gases_on_the_gpu_agree_with_float64(gpu, g):
    np.testing.assert_allclose(density_gpu(g, POINTS), g(POINTS), atol=GPU_TOLERANCE)


def test_an_array_space_is_a_3d_texture_density(gpu):
    vol = RNG.random((8, 9, 10)) * 3.0
    space = SolidSpace.from_array(vol, dims=3)
    # 16-bit texels of values up to 3: 3 / 65535 / 2 of rounding, plus float32 filtering weights
    np.testing.assert_allclose(density_gpu(space, POINTS), space(POINTS)[:, 0], atol=1e-4)
    clamped = SolidSpace.from_array(vol, dims=3, wrap="clamp", sampling="nearest")
    np.testing.assert_allclose(density_gpu(clamped, POINTS), clamped(POINTS)[:, 0], atol=1e-4)


def test_a_function_space_is_sampled_into_a_texture(gpu):
    space = SolidSpace.from_function(lambda p: p[:, 0] * 0.5 + p[:, 2], dims=3, channels=1)
    # linear in p: trilinear sampling of the 32^3 grid reproduces it between the outer centres
    inner = 1 / 64 + POINTS * (1 - 2 / 64)
    np.testing.assert_allclose(density_gpu(SpaceDensity(space, size=32), inner), space(inner)[:, 0], atol=1e-4)


def test_glsl_source_density(gpu):
    d = GLSLDensity("uniform float k; float density(vec3 p) { return k * p.x * p.y; }",
                    numpy=lambda p: 2.0 * p[:, 0] * p[:, 1], uniforms={"k": 2.0})
    np.testing.assert_allclose(density_gpu(d, POINTS), d(POINTS), atol=1e-6)
    with pytest.raises(ValueError, match="numpy twin"):
        GLSLDensity("float density(vec3 p) { return 1.0; }")(POINTS)
    with pytest.raises(ValueError, match="density must be"):
        as_density(lambda p: p)
    with pytest.raises(ValueError, match=">= 0"):
        density_gpu(SolidSpace.from_array(-np.ones((2, 2, 2)), dims=3), POINTS)


def test_basic_gas_function_uses_the_default_noise():
    np.testing.assert_allclose(gas.basic_gas(POINTS, 0.8, 2.0, 1 / 64),
                               gas.BasicGas(frequency=1.0, noise=lattice_noise)(POINTS), rtol=1e-12)
