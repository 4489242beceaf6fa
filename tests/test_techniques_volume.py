"""The volume renderer (9.10): both backends against closed forms derived here, numerical stability,
and the GPU against the float64 reference at equal settings.

Notation: a constant medium of density rho, optical depth tau, steps du, k = tau rho du, and L the
length of the ray inside the box."""
import math

import numpy as np
import pytest

import glcompat
from glcompat.techniques.density import GLSLDensity
from glcompat.techniques import volume_gpu
from glcompat.techniques.gas import BasicGas, Plume, SphericalGas, Steam
from glcompat.techniques.volume import Light, march, one_minus_exp_over

UNIT = ((0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
BACKENDS = ["numpy", "gpu"]
# float32 on the GPU: exp and sums at about 1e-7 relative, summed over at most a few hundred steps
GPU_CLOSE = 2e-5
LSB = 1.0 / 255


@pytest.fixture(scope="module", autouse=True)
def gpu():
    with glcompat.create_context(8, 8) as context:
        yield context


def constant(rho):
    return GLSLDensity("uniform float rho; float density(vec3 p) { return rho; }",
                       numpy=lambda p: np.full(len(p), rho), uniforms={"rho": rho})


def slab_rays(n=16):
    """Rays along +z through the unit box from z = -1 (L = 1), at scattered (x, y)."""
    xy = np.random.default_rng(3).uniform(0.05, 0.95, (n, 2))
    return np.column_stack([xy, np.full(n, -1.0)]), np.tile([0.0, 0.0, 1.0], (n, 1))


def slab(backend, rho=1.0, **kw):
    o, d = slab_rays()
    kw.setdefault("early_stop", 0.0)
    return march(o, d, constant(rho), bounds=UNIT, backend=backend, **kw)


def close(backend):
    return 1e-12 if backend == "numpy" else GPU_CLOSE


# --- closed forms --------------------------------------------------------------------------------------

@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("step", [0.1, 0.3, 0.0137])
def test_constant_slab_is_exact_with_the_exact_quadrature_at_any_step(backend, step):
    """Self-lit (ambient 1): B = integral of exp(-tau rho u) rho du = (1 - exp(-tau rho L)) / tau,
    T = exp(-tau rho L).  Each segment's exponential integrated exactly: the sum telescopes."""
    B, T = slab(backend, rho=1.5, tau=2.0, step=step, quadrature="exact")
    np.testing.assert_allclose(T, math.exp(-3.0), rtol=close(backend))
    np.testing.assert_allclose(B, (1 - math.exp(-3.0)) / 2.0, rtol=close(backend))


@pytest.mark.parametrize("backend", BACKENDS)
def test_riemann_relative_error_approaches_k_over_2(backend):
    """Riemann: B_r = rho du sum_i exp(-k i) = rho du (1 - e^{-kn}) / (1 - e^{-k}), against the exact
    (1 - e^{-kn}) / tau: B_r / B = k / (1 - e^{-k}) = 1 + k/2 + k^2/12 + ..., so the relative error
    over k/2 is 1 + k/6 + O(k^2)."""
    tau = 2.0
    for step in (0.1, 0.02, 0.005):
        k = tau * step
        B, _T = slab(backend, tau=tau, step=step)
        relative = B / ((1 - math.exp(-tau)) / tau) - 1
        np.testing.assert_allclose(relative, k / (1 - math.exp(-k)) - 1, rtol=1e-10 if backend == "numpy" else 1e-3)
        # float32 keeps B to about 1e-6 relative: that much of the error is rounding on the GPU
        rounding = 0.0 if backend == "numpy" else 2e-6 / (k / 2)
        assert abs(relative[0] / (k / 2) - 1 - k / 6) < k * k / 10 + rounding


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("phase, value", [("none", 1.0), ("isotropic", 1 / (4 * math.pi)),
                                          ("rayleigh", 3 / (16 * math.pi) * 2), (("hg", 0.6), 0.64 / (4 * math.pi * 1.6 ** 3)),
                                          (("hg", -0.3), 0.91 / (4 * math.pi * 0.7 ** 3))])
def test_light_behind_the_eye_without_shadows(backend, phase, value):
    """A directional light behind the eye (toward it: -d, cos theta = -1, back-scattering): every
    sample receives I phase(pi), so B = I phase(pi) (1 - exp(-tau rho L)) / tau (exact quadrature).
    HG at cos -1: (1 - g^2) / (4 pi (1 + g)^3)."""
    B, _T = slab(backend, tau=1.5, step=0.05, quadrature="exact", lights=[Light((0, 0, -1, 0), 2.0)], phase=phase)
    np.testing.assert_allclose(B, 2.0 * value * (1 - math.exp(-1.5)) / 1.5, rtol=close(backend))


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("shadows", ["rays", "table"])
def test_light_behind_the_eye_with_self_shadowing(backend, shadows):
    """The light enters where the ray does: at depth u both paths have optical depth rho u, so
    B = I rho integral exp(-2 tau rho u) du = I (1 - e^{-2 tau rho L}) / (2 tau).  Discretely (exact
    quadrature, shadow rays from the midpoints, exact for a constant medium) B_d = rho du phi(k)
    e^{-k/2} (1 - e^{-2kn}) / (1 - e^{-2k}) with phi(k) = (1 - e^{-k}) / k, i.e. B / cosh(k/2).
    The table holds exp(-tau rho z) at voxel centres and interpolates it linearly: between centres
    that is a chord of the exponential, off by at most (tau rho h)^2 / 8 relative with h the
    voxel size, and held constant in the outer half voxels."""
    tau, rho, du = 2.0, 1.0, 0.02
    k = tau * rho * du
    B, _T = slab(backend, tau=tau, step=du, quadrature="exact", lights=[Light((0, 0, -1, 0))], shadows=shadows,
                 table_size=64)
    n = round(1 / du)
    discrete = rho * du * (1 - math.exp(-k)) / k * math.exp(-k / 2) * (1 - math.exp(-2 * k * n)) / (1 - math.exp(-2 * k))
    continuous = (1 - math.exp(-2 * tau * rho)) / (2 * tau)
    assert discrete == pytest.approx(continuous / math.cosh(k / 2), rel=1e-12)
    if shadows == "rays":
        np.testing.assert_allclose(B, discrete, rtol=close(backend))
    else:
        h = 1 / 64
        np.testing.assert_allclose(B, discrete, rtol=(tau * rho * h) ** 2 / 8 + tau * rho * h / 2)


@pytest.mark.parametrize("backend", BACKENDS)
def test_light_facing_the_eye_with_self_shadowing(backend):
    """The light behind the slab, shining at the eye (cos theta = 1): at depth u the light crossed
    L - u, the way to the eye u: exp(-tau rho L) everywhere, B = I rho L exp(-tau rho L).  Discretely
    the midpoint's shadow is e^{-tau rho (L - (i + 1/2) du)}: B_d = B phi(k) e^{k/2} = B 2 sinh(k/2) / k."""
    tau, rho, du = 1.0, 2.0, 0.05
    k = tau * rho * du
    B, _T = slab(backend, rho=rho, tau=tau, step=du, quadrature="exact", lights=[Light((0, 0, 1, 0), 3.0)],
                 shadows="rays")
    continuous = 3.0 * rho * math.exp(-tau * rho)
    np.testing.assert_allclose(B, continuous * 2 * math.sinh(k / 2) / k, rtol=close(backend))


@pytest.mark.parametrize("backend", BACKENDS)
def test_linear_ramp(backend):
    """rho = a z: the optical depth to z is a z^2 / 2, so T = exp(-tau a / 2); the midpoint sample
    of a linear density is its segment mean, so the discrete depth is exact, and with the exact
    quadrature (telescoping) B = (1 - T) / tau at any step."""
    a, tau = 3.0, 1.2
    ramp = GLSLDensity("float density(vec3 p) { return 3.0 * p.z; }", numpy=lambda p: a * p[:, 2])
    o, d = slab_rays()
    B, T = march(o, d, ramp, bounds=UNIT, tau=tau, step=0.07, quadrature="exact", early_stop=0, backend=backend)
    np.testing.assert_allclose(T, math.exp(-tau * a / 2), rtol=close(backend))
    np.testing.assert_allclose(B, (1 - math.exp(-tau * a / 2)) / tau, rtol=close(backend))


@pytest.mark.parametrize("backend", BACKENDS)
def test_sphere_of_constant_density(backend):
    """A ray at distance b from the centre crosses the chord c = 2 sqrt(R^2 - b^2): T = exp(-tau rho c),
    B = (1 - T) / tau.  The sphere's edge falls inside a step at entry and at exit: the discrete
    chord is off by at most du at each, so |dT| <= T tau rho 2 du."""
    R, rho, tau, du = 0.4, 2.0, 1.0, 0.002
    ball = GLSLDensity("float density(vec3 p) { return length(p - 0.5) < 0.4 ? 2.0 : 0.0; }",
                       numpy=lambda p: np.where(np.linalg.norm(p - 0.5, axis=1) < R, rho, 0.0))
    b = np.linspace(0.0, 0.39, 12)
    o = np.column_stack([0.5 + b, np.full(12, 0.5), np.full(12, -1.0)])
    d = np.tile([0.0, 0.0, 1.0], (12, 1))
    B, T = march(o, d, ball, bounds=UNIT, tau=tau, step=du, quadrature="exact", early_stop=0, backend=backend)
    expected = np.exp(-tau * rho * 2 * np.sqrt(R ** 2 - b ** 2))
    assert np.all(np.abs(T - expected) <= expected * tau * rho * 2 * du + 1e-6)
    np.testing.assert_allclose(B, (1 - T) / tau, rtol=close(backend) * 10)


# --- numerical stability ---------------------------------------------------------------------------------

@pytest.mark.parametrize("backend", BACKENDS)
def test_optical_depth_over_100000_steps_does_not_drift(backend):
    """du = 1e-5 over L = 1: T = e^{-1}.  A float32 running sum of 1e5 equal terms would drift by
    about 1e5 half-ulps of 1 (3e-3); summed in chunks of 64 the total rounds 1600 times: <= 1e-4.
    (And more than 65535 steps: llvmpipe ends a longer loop there.)"""
    _B, T = slab(backend, tau=1.0, step=1e-5)
    # float64: numpy's running sum of 1e5 terms rounds by at most 1e5 half-ulps, 1e-11
    np.testing.assert_allclose(T, math.exp(-1.0), rtol=1e-10 if backend == "numpy" else 1e-4)


@pytest.mark.parametrize("backend", BACKENDS)
def test_one_minus_exp_near_zero_has_no_cancellation(backend):
    """tau = 1e-8: B = (1 - e^{-1e-8}) / 1e-8 = 1 - 5e-9.  In float32 1 - exp(-1e-9) is 0: the naive
    segment weight would give B = 0."""
    assert one_minus_exp_over(1e-8) == pytest.approx(1 - 5e-9, abs=1e-16)
    B, T = slab(backend, tau=1e-8, step=0.1, quadrature="exact")
    np.testing.assert_allclose(B, 1 - 5e-9, rtol=1e-12 if backend == "numpy" else 1e-6)
    assert np.all(T <= 1.0)


@pytest.mark.parametrize("backend", BACKENDS)
def test_large_tau_underflows_without_nan(backend):
    for quadrature in ("riemann", "exact"):
        B, T = slab(backend, tau=1e30, step=0.1, quadrature=quadrature)
        assert np.isfinite(B).all() and np.isfinite(T).all() and (T == 0).all()
    B, _T = slab(backend, tau=1e6, step=0.1, quadrature="exact")
    np.testing.assert_allclose(B, 1e-6, rtol=close(backend))       # (1 - 0) / tau


@pytest.mark.parametrize("backend", BACKENDS)
def test_empty_segments_and_the_clamped_last_step(backend):
    """Density only in z > 1/2 (numpy twin: it fails on a sample outside the box, so the last step
    must be clamped to it): T = exp(-tau rho / 2), B = (1 - T) / tau; 0.3 steps end at 0.9 + 0.1."""
    def half(p):
        assert (p >= 0).all() and (p <= 1).all(), "a sample outside the box"
        return np.where(p[:, 2] > 0.5, 2.0, 0.0)

    dens = GLSLDensity("float density(vec3 p) { return p.z > 0.5 ? 2.0 : 0.0; }", numpy=half)
    o, d = slab_rays()
    B, T = march(o, d, dens, bounds=UNIT, tau=1.0, step=0.25, quadrature="exact", early_stop=0, backend=backend)
    np.testing.assert_allclose(T, math.exp(-1.0), rtol=close(backend))
    np.testing.assert_allclose(B, (1 - math.exp(-1.0)), rtol=close(backend))
    _B, T = march(o, d, constant(1.0), bounds=UNIT, tau=1.0, step=0.3, early_stop=0, backend=backend)
    np.testing.assert_allclose(T, math.exp(-1.0), rtol=close(backend))   # 0.3 + 0.3 + 0.3 + 0.1


@pytest.mark.parametrize("backend", BACKENDS)
def test_rays_that_graze_miss_or_start_inside(backend):
    o = np.array([[0.0, 0.5, -1.0],     # along the face x = 0: grazes it, traced over L = 1
                  [1.5, 0.5, -1.0],     # beside the box: misses
                  [0.5, 0.5, 2.0],      # behind the box looking away
                  [0.5, 0.5, 0.5],      # inside: from u = 0, L = 1/2
                  [0.5, 0.5, -1.0]])    # through the box along its axis
    d = np.array([[0, 0, 1.0], [0, 0, 1.0], [0, 0, 1.0], [0, 0, 1.0], [0, 0, 2.0]])   # lengths do not matter
    B, T = march(o, d, constant(1.0), bounds=UNIT, tau=1.0, step=0.1, quadrature="exact", early_stop=0,
                 backend=backend)
    np.testing.assert_allclose(T, [math.exp(-1), 1, 1, math.exp(-0.5), math.exp(-1)], rtol=close(backend))
    assert B[1] == 0 and B[2] == 0 and np.isfinite(B).all()


def test_the_box_clip_on_faces_and_parallel_rays():
    """volume.clip's slab method, faces included: a ray along a face (d = +-0 on that axis, the
    origin on it) is traced, one beside the box misses; a NaN direction (a light's direction can
    overflow to one) misses rather than spanning [0, inf)."""
    from glcompat.techniques.volume import clip

    o = np.array([[0.0, 0.5, -1.0], [1.0, 0.5, -1.0], [-0.0, 0.5, -1.0], [1.5, 0.5, -1.0], [0.5, 0.5, 0.5],
                  [0.5, 0.5, -1.0], [0.5, 0.5, -1.0]])
    d = np.array([[0.0, 0.0, 1.0], [-0.0, 0.0, 1.0], [0.0, -0.0, 1.0], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0],
                  [np.nan, 0.0, 1.0], [0.1, 0.0, 0.8]])
    near, far = clip(o, d, (0, 0, 0), (1, 1, 1))
    np.testing.assert_array_equal(near, [1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.25])
    np.testing.assert_array_equal(far, [2.0, 2.0, 2.0, 0.0, 0.5, 0.0, 2.5])


@pytest.mark.parametrize("backend", BACKENDS)
def test_early_termination(backend):
    """tau rho L = 10 (T = 4.5e-5 at the far side): tracing stops after the first sample whose
    transparency is below 0.01, so T lies in [0.01 e^{-k}, 0.01); the brightness left out is at most
    0.01 / tau (the self-lit rest)."""
    tau, du = 10.0, 0.01
    B, T = slab(backend, tau=tau, step=du, early_stop=0.01)
    assert np.all((T < 0.01) & (T >= 0.01 * math.exp(-tau * du) * (1 - 1e-5)))
    full, _T = slab(backend, tau=tau, step=du, early_stop=0.0)
    assert np.all((full - B >= -1e-7) & (full - B <= 0.01 / tau))


def test_turbulence_at_a_million_marches_alike():
    g = BasicGas(origin=(1e6, -1e6, 1e6), frequency=3.0)
    o, d = slab_rays(64)
    kw = dict(bounds=UNIT, tau=2.0, step=0.02)
    b_np, t_np = march(o, d, g, backend="numpy", **kw)
    b_gpu, t_gpu = march(o, d, g, backend="gpu", **kw)
    assert np.abs(b_gpu - b_np).max() <= LSB * b_np.max() and np.abs(t_gpu - t_np).max() <= LSB


# --- the GPU against the float64 reference at equal settings -------------------------------------------------

def scattered_rays(n, seed=1):
    rng = np.random.default_rng(seed)
    o = np.column_stack([rng.uniform(-1.2, 1.2, (n, 2)), np.full(n, -3.0)])
    target = np.column_stack([rng.uniform(-1, 1, (n, 2)), np.zeros(n)])
    return o, target - o


CASES = {
    "steam, rays, hg": dict(density=Steam(time=0.3), lights=[Light((0.3, 1, -0.5, 0), 2.0)], phase=("hg", 0.4),
                            shadows="rays"),
    "sphere, table, rayleigh": dict(density=SphericalGas(), lights=[Light((0, 1, 1, 0), 3.0), Light((2, 0, -2, 1), 1.0)],
                                    phase="rayleigh", shadows="table"),
    "basic, exact, jitter": dict(density=BasicGas(exponent=1.5), quadrature="exact", jitter=True),
    "point light, isotropic, early stop": dict(density=SphericalGas(max_density=1.0), lights=[Light((0, 0, 0, 1), 5.0)],
                                               phase="isotropic", early_stop=0.2, tau=8.0),
}


@pytest.mark.parametrize("case", list(CASES))
def test_gpu_agrees_with_float64_within_one_lsb_of_the_brightness_range(case):
    kw = dict(CASES[case])
    density = kw.pop("density")
    kw.setdefault("tau", 3.0)
    o, d = scattered_rays(300)
    b_np, t_np = march(o, d, density, bounds=((-1, -1, -1), (1, 1, 1)), step=0.04, backend="numpy", **kw)
    b_gpu, t_gpu = march(o, d, density, bounds=((-1, -1, -1), (1, 1, 1)), step=0.04, backend="gpu", **kw)
    assert b_np.max() > 0 and (t_np < 0.9).any()        # the rays see gas
    assert np.abs(b_gpu - b_np).max() <= LSB * (b_np.max() - b_np.min())
    assert np.abs(t_gpu - t_np).max() <= LSB


def test_shadow_table_converges_to_shadow_rays():
    """The table interpolates the shadow rays' attenuation; finer tables approach the rays."""
    o, d = scattered_rays(200)
    kw = dict(bounds=((-1, -1, -1), (1, 1, 1)), tau=3.0, step=0.04, lights=[Light((0, 1, 1, 0), 3.0)],
              backend="numpy")
    rays, _ = march(o, d, SphericalGas(), shadows="rays", **kw)
    errors = [np.abs(march(o, d, SphericalGas(), shadows="table", table_size=n, **kw)[0] - rays).max()
              for n in (8, 32)]
    assert errors[1] < errors[0] / 2 and errors[1] < 0.02 * rays.max()


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("shadows", ["rays", "table"])
def test_shadows_without_lights_change_nothing(backend, shadows):
    """Nothing to shadow: the table is not computed (nor its program, which has no light to trace)."""
    B, T = slab(backend, tau=2.0, step=0.1, shadows=shadows)
    expected_B, expected_T = slab(backend, tau=2.0, step=0.1)
    assert np.array_equal(B, expected_B) and np.array_equal(T, expected_T)


@pytest.mark.parametrize("kwargs, match", [
    (dict(tau=-1.0), "tau"), (dict(step=0.0), "step"), (dict(step=1e-9), "more than"),
    (dict(phase=("hg", 1.0)), "Henyey"), (dict(phase="mie"), "phase"), (dict(shadows="soft"), "shadows"),
    (dict(quadrature="simpson"), "quadrature"), (dict(early_stop=1.0), "early_stop"),
    (dict(backend="cuda"), "backend"), (dict(bounds=((0, 0, 0), (1, 0, 1))), "bounds"),
    (dict(lights=["sun"]), "Light"), (dict(jitter=np.full(16, 1.5)), "jitter")])
def test_bad_settings_are_value_errors(kwargs, match):
    o, d = slab_rays()
    args = dict(bounds=UNIT, tau=1.0, step=0.1, backend="numpy")
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        march(o, d, constant(1.0), **args)


def test_bad_rays_and_lights_are_value_errors():
    with pytest.raises(ValueError, match="direction 0 is zero"):
        march([[0, 0, 0]], [[0, 0, 0]], constant(1.0), bounds=UNIT, tau=1.0, step=0.1, backend="numpy")
    with pytest.raises(ValueError, match=r"\(x, y, z\) / w must be finite"):
        Light((1.0, 1.0, 1.0, 1e-310))           # its point overflows (its directions would be NaN)
    with pytest.raises(ValueError, match="zero direction"):
        Light((0, 0, 0, 0))
    with pytest.raises(ValueError, match="NaN"):
        march([[np.nan, 0, 0]], [[0, 0, 1]], constant(1.0), bounds=UNIT, tau=1.0, step=0.1, backend="numpy")
    broken = GLSLDensity("float density(vec3 p) { return 1.0; }", numpy=lambda p: np.full(len(p), np.nan))
    with pytest.raises(ValueError, match="density gave NaN"):
        march(*slab_rays(), broken, bounds=UNIT, tau=1.0, step=0.1, backend="numpy")


def test_settings_past_llvmpipes_loop_limit_are_refused_there(gpu):
    """llvmpipe stops a fragment program's loops after 65535 iterations in all, silently: shadow rays
    at du 0.003 through a unit box need up to 334 steps x 588 shadow steps (the box's diagonal) a
    ray, so the GPU backend refuses them there and says what to use; a GPU without the limit
    marches them."""
    o, d = slab_rays()
    kw = dict(bounds=UNIT, tau=1.0, step=0.003, lights=[Light((0, 0, -1, 0))], shadows="rays", backend="gpu")
    if "llvmpipe" not in gpu.mgl.info["GL_RENDERER"]:
        pytest.skip("the limit is llvmpipe's")
    with pytest.raises(ValueError, match="65535 loop iterations.*shadows='table'"):
        march(o, d, constant(1.0), **kw)
    B, _T = march(o, d, constant(1.0), **dict(kw, shadows="table"))     # the table's rays are one a voxel
    assert np.isfinite(B).all()


# --- empty space: the samples outside a gas's support ---------------------------------------------------

SUPPORTED = {"steam": Steam(time=0.3), "plume, wide": Plume(base=(0.3, 0.1, 0.6), radius=0.3, spread=2.0, height=0.7),
             "sphere": SphericalGas(center=(0.4, 0.55, 0.5), radius=0.3)}


def whole_box(density, s):
    """volume_gpu.support_uniforms as if the density named no support: the whole box."""
    return {"vol_support_lo": tuple(map(float, s.lo)), "vol_support_hi": tuple(map(float, s.hi))}


@pytest.mark.parametrize("name", sorted(SUPPORTED))
def test_a_gas_is_zero_outside_its_support(name):
    """Gas.support() bounds where the density can be above 0: random points outside the box (and
    just outside its faces) give exactly 0, points inside some gas."""
    gas = SUPPORTED[name]
    lo, hi = (np.asarray(v) for v in gas.support())
    rng = np.random.default_rng(5)
    p = rng.uniform(-0.2, 1.2, (40000, 3))
    outside = ((p < lo) | (p > hi)).any(axis=1)
    assert outside.any() and (~outside).any()
    rho = gas(p)
    assert (rho[outside] == 0).all() and (rho[~outside] > 0).any()
    near = rng.uniform(lo, hi, (2000, 3))   # just outside a face (the box is closed: a face may hold gas)
    axis, side = rng.integers(0, 3, 2000), rng.random(2000) < 0.5
    near[np.arange(2000), axis] = np.where(side, lo[axis] - 1e-9, hi[axis] + 1e-9)
    assert (gas(near) == 0).all()


@pytest.mark.parametrize("name", sorted(SUPPORTED))
@pytest.mark.parametrize("shadows, step, jitter", [("rays", 0.04, False), ("table", 0.02, True), ("none", 0.013, False)])
def test_skipping_the_empty_space_changes_no_bit(monkeypatch, name, shadows, step, jitter):
    """The GPU marcher skips the view and shadow samples that cannot reach the gas's support box
    (volume_gpu.support_uniforms): every ray's brightness and transmittance are the very float32
    values of marching the whole box (the skipped samples' densities are 0, and the chunks' sums are
    kept as from step 0) -- at odd and even first steps, with jitter and early termination."""
    gas = SUPPORTED[name]
    o, d = scattered_rays(500, seed=7)
    kw = dict(bounds=((-1, -1, -1), (1, 1, 1)), tau=3.0, step=step, lights=[Light((0.5, 1, 0.3, 0), 2.0)],
              phase=("hg", 0.3), shadows=shadows, quadrature="exact", jitter=jitter, early_stop=0.05, backend="gpu")
    skipped = march(o, d, gas, **kw)
    monkeypatch.setattr(volume_gpu, "support_uniforms", whole_box)
    volume_gpu._TABLES.clear()   # (the table made again without skipping too)
    marched = march(o, d, gas, **kw)
    assert skipped[0].max() > 0 and (skipped[1] < 0.9).any()
    assert np.array_equal(skipped[0], marched[0]) and np.array_equal(skipped[1], marched[1])


@pytest.mark.parametrize("reach", [3.0e38, 0.9])
@pytest.mark.parametrize("name", ["plume, wide", "sphere"])
def test_shadow_rays_skipping_the_empty_space_sum_the_same_chunks(name, reach):
    """The optical depth toward a light (vol_optical_depth, the shadow rays and the table's) over
    hundreds of steps, chunk by chunk: with the samples outside the support skipped, the very float32
    sums of the whole box (the chunks counted from step 0, as if none were skipped) -- toward a
    light at infinity, and one 0.9 away (a positional light's shorter reach)."""
    from glcompat.techniques.shaderpass import evaluate
    from glcompat.techniques.volume import settings

    gas = SUPPORTED[name]
    s = settings(((-1, -1, -1), (1, 1, 1)), 3.0, 0.004, [Light((0.5, 1, 0.3, 0), 2.0)], "none", "none", "exact",
                 0.0, None, 32)
    declarations, values, textures = volume_gpu._parts(gas, s)
    rng = np.random.default_rng(11)
    x = rng.uniform(-1, 1, (3000, 3))
    direction = rng.normal(size=(3000, 3))
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    body = f"result.x = vol_optical_depth(x.xyz, direction.xyz, {reach!r});"
    skipped = evaluate(body, {"x": x, "direction": direction}, declarations=declarations, uniforms=values,
                       textures=textures)[:, 0]
    values.update(whole_box(gas, s))
    whole = evaluate(body, {"x": x, "direction": direction}, declarations=declarations, uniforms=values,
                     textures=textures)[:, 0]
    assert (whole > 0).mean() > 0.2
    assert np.array_equal(skipped, whole)


def test_skipping_keeps_the_samples_at_a_support_face(monkeypatch):
    """Rays straight up through a plume's base face (the face holds gas: h = 0 there), sampled at
    the very end of each step (jitter offsets just below 1), at several steps: the padding and the
    step of margin keep every such sample -- bit for bit the whole box's sums.  (Not compared with
    the float64 reference: a sample a rounding away from the face, where the density jumps from 0
    to 1, is in one and out of the other.)"""
    plume = Plume(base=(0.5, 0.25, 0.5), radius=0.3, spread=0.0, height=0.5, max_density=1.0, exponent=1.0)
    rng = np.random.default_rng(0)
    n = 500
    o = np.column_stack([rng.uniform(-0.3, 0.3, n), np.full(n, -2.0), rng.uniform(-0.3, 0.3, n)])
    d = np.tile([0.0, 1.0, 0.0], (n, 1))
    for step in (0.1, 0.05, 0.013):
        kw = dict(bounds=((-1, -1, -1), (1, 1, 1)), tau=3.0, step=step, jitter=np.full(n, 1 - 1e-12))
        skipped = march(o, d, plume, backend="gpu", **kw)
        with monkeypatch.context() as patch:
            patch.setattr(volume_gpu, "support_uniforms", whole_box)
            marched = march(o, d, plume, backend="gpu", **kw)
        assert (skipped[1] < 0.9).all()
        assert np.array_equal(skipped[0], marched[0]) and np.array_equal(skipped[1], marched[1])


def test_a_gas_with_a_shape_of_its_own_has_no_inherited_support():
    """A subclass of Plume or SphericalGas that draws another shape does not inherit their box (it
    would cut its gas away): its support is None until it names its own, and the GPU agrees with
    the float64 reference."""
    class Column(Plume):   # a straight column from the base to the cube's top, whatever the height
        shape_glsl = "(abs(p.x - gas_base.x) < gas_radius && p.y >= gas_base.y) ? 1.0 : 0.0"

        def shape(self, p):
            return ((np.abs(p[:, 0] - self.base[0]) < self.radius) & (p[:, 1] >= self.base[1])).astype(float)

    class Round(SphericalGas):
        shape_glsl = "1.0"

        def shape(self, p):
            return np.ones(len(p))

    column = Column(height=0.1)
    assert column.support() is None and Round().support() is None
    assert Plume().support() is not None and Steam().support() is not None and SphericalGas().support() is not None
    o, d = scattered_rays(200, seed=3)
    kw = dict(bounds=((-1, -1, -1), (1, 1, 1)), tau=3.0, step=0.04)
    gpu, reference = march(o, d, column, backend="gpu", **kw), march(o, d, column, backend="numpy", **kw)
    assert (reference[1] < 0.9).any()
    assert np.abs(gpu[1] - reference[1]).max() <= LSB
