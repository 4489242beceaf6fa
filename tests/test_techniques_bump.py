"""Bump mapping (9.7), the float64 math: Blinn's perturbed normal against the normal of the really
displaced surface (central differences of P + d n), the chapter's printed formula in book mode,
bump functions and height maps, and the hard cases (poles, flips, zero normals, seams, NaN)."""
import warnings

import numpy as np
import pytest

import glcompat
from glcompat.errata import BookModeWarning
from glcompat.techniques.bump import BumpFunction, HeightMap, ParametricSurface, perturbed_normal
from glcompat.techniques.solid import SolidSpace

RNG = np.random.default_rng(97)
# points away from the sphere's poles and the seams (the hard cases have their own tests)
U, V = RNG.uniform(0.05, 0.95, 400), RNG.uniform(0.15, 0.85, 400)


def _ripples():
    """A bump with both derivatives non-zero almost everywhere, analytic partials."""
    return BumpFunction(lambda u, v: np.sin(6 * np.pi * u) * np.sin(4 * np.pi * v),
                        lambda u, v: 6 * np.pi * np.cos(6 * np.pi * u) * np.sin(4 * np.pi * v),
                        lambda u, v: 4 * np.pi * np.sin(6 * np.pi * u) * np.cos(4 * np.pi * v), name="ripples")


def _angle(a, b):
    return np.arccos(np.clip(np.einsum("ij,ij->i", a, b), -1, 1))


SURFACES = [ParametricSurface.sphere(1.3), ParametricSurface.torus(1.0, 0.4), ParametricSurface.cylinder(0.8, 2.0)]


@pytest.mark.parametrize("surface", SURFACES, ids=lambda s: s.name)
def test_first_order_error_falls_with_the_amplitude_and_the_exact_normal_is_exact(surface):
    """Against the displaced surface's own normal (central differences of P + d n, error ~1e-10):
    the neglected terms d n_u, d n_v change the normal by d times the curvature times the tilt, so
    the first-order normal's error relative to the tilt the bump gives falls linearly with the
    amplitude (log-log slope 1), its angle quadratically (slope 2); the exact variant matches to 1e-6."""
    amplitudes = np.array([1e-2, 3e-3, 1e-3, 3e-4])
    angle, relative = [], []
    for a in amplitudes:
        bump = _ripples().scaled(a)
        truth = surface.displaced(bump).normal(U, V)
        first = surface.bumped_normal(bump, U, V)
        exact = surface.bumped_normal(bump, U, V, exact=True)
        assert np.abs(exact - truth).max() < 1e-6
        tilt = _angle(truth, surface.normal(U, V))
        err = _angle(first, truth)
        angle.append(err.max())
        relative.append((err / tilt).max())
    slope_relative = np.polyfit(np.log(amplitudes), np.log(relative), 1)[0]
    slope_angle = np.polyfit(np.log(amplitudes), np.log(angle), 1)[0]
    print(f"{surface.name}: worst first-order error {angle[0]:.2e} rad at amplitude 1e-2; "
          f"slopes {slope_relative:.3f} (relative to the tilt), {slope_angle:.3f} (angle)")
    assert slope_relative == pytest.approx(1.0, abs=0.05)
    assert slope_angle == pytest.approx(2.0, abs=0.05)


def test_on_a_plane_the_first_order_normal_is_exact():
    """n_u = n_v = 0 on a plane: the neglected terms are zero whatever the amplitude."""
    plane, bump = ParametricSurface.plane(2.0), _ripples().scaled(0.05)
    np.testing.assert_allclose(plane.bumped_normal(bump, U, V), plane.displaced(bump).normal(U, V), atol=1e-8)


def test_the_printed_formula_is_wrong_where_both_derivatives_are_nonzero():
    """The chapter's n + d_u (n x P_v) + d_v (n x P_u), in book mode with a warning: on a sphere of
    radius 1.3 with ripples of amplitude 0.01 it misses the displaced surface's normal by far more than
    the first-order error (the sign of the d_v term, and n for P_u x P_v, whose length is
    2 pi^2 r^2 sin(theta) here, not 1)."""
    sphere, bump = SURFACES[0], _ripples().scaled(0.01)
    truth = sphere.displaced(bump).normal(U, V)
    correct = _angle(sphere.bumped_normal(bump, U, V), truth).max()
    glcompat.book_mode()
    try:
        with pytest.warns(BookModeWarning, match="sign of the d_v term"):
            printed = _angle(sphere.bumped_normal(bump, U, V), truth).max()
    finally:
        glcompat.book_mode(False)
    print(f"printed formula: worst error {np.degrees(printed):.1f} deg; corrected first order {np.degrees(correct):.4f} deg")
    assert correct < 1e-3 and printed > 0.1


def test_only_the_sign_is_wrong_where_the_partials_are_orthonormal():
    """On a plane of size 1 (|P_u x P_v| = 1) the printed formula differs only by the d_v term's
    sign: flipping d_v gives the correct normal, and with d_v = 0 the two agree."""
    P_u, P_v = np.tile([1.0, 0, 0], (50, 1)), np.tile([0, 1.0, 0], (50, 1))
    d_u, d_v = RNG.normal(0, 0.3, 50), RNG.normal(0, 0.3, 50)
    correct = perturbed_normal(P_u, P_v, d_u, d_v)
    glcompat.book_mode()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", BookModeWarning)
            printed = perturbed_normal(P_u, P_v, d_u, -d_v)
            same = perturbed_normal(P_u, P_v, d_u, 0 * d_v)
    finally:
        glcompat.book_mode(False)
    np.testing.assert_allclose(printed, correct, atol=1e-14)
    np.testing.assert_allclose(same, perturbed_normal(P_u, P_v, d_u, 0 * d_v), atol=1e-14)
    # the closed form on the plane: N' = (-d_u, -d_v, 1) / |.|
    closed = np.stack([-d_u, -d_v, np.ones(50)], axis=1)
    np.testing.assert_allclose(correct, closed / np.linalg.norm(closed, axis=1, keepdims=True), atol=1e-14)


def test_numeric_derivatives_match_the_analytic_ones():
    """Central differences with the cbrt(eps) step: truncation ~h^2 f''' ~ 1e-9 for these ripples."""
    analytic = _ripples()
    numeric = BumpFunction(lambda u, v: np.sin(6 * np.pi * u) * np.sin(4 * np.pi * v))
    for a, b in zip(analytic.derivatives(U, V), numeric.derivatives(U, V)):
        np.testing.assert_allclose(b, a, atol=1e-7)
    sphere = SURFACES[0]
    numeric_surface = ParametricSurface(lambda u, v: sphere(u, v))
    for a, b in zip(sphere.partials(U, V), numeric_surface.partials(U, V)):
        np.testing.assert_allclose(b, a, atol=1e-7)


def test_height_map_is_the_bilinear_interpolant_and_its_derivatives():
    """Texel centres give the texels; the derivative is the interpolant's slope, texels per unit
    times the height step; a SolidSpace gives the same map."""
    h = RNG.random((6, 8))
    hm = HeightMap(h)
    s, t = (np.arange(8) + 0.5) / 8, (np.arange(6) + 0.5) / 6
    su, tv = np.meshgrid(s, t)
    np.testing.assert_allclose(hm(su.ravel(), tv.ravel()), h.ravel(), atol=1e-12)
    d, d_u, d_v = hm.derivatives([0.3 / 8 + 2.5 / 8], [3.5 / 6 + 0.2 / 6])   # inside cell (2, 3)
    assert d_u[0] == pytest.approx(((h[3, 3] - h[3, 2]) * 0.8 + (h[4, 3] - h[4, 2]) * 0.2) * 8)
    assert d_v[0] == pytest.approx(((h[4, 2] - h[3, 2]) * 0.7 + (h[4, 3] - h[3, 3]) * 0.3) * 6)
    from_space = HeightMap.from_space(SolidSpace.from_array(h))
    np.testing.assert_allclose(from_space.derivatives(U, V), hm.derivatives(U, V), atol=1e-12)
    np.testing.assert_allclose(HeightMap(h, scale=0.1).derivatives(U, V), np.array(hm.derivatives(U, V)) * 0.1)


def test_height_map_numeric_derivatives_agree_inside_cells():
    """Away from cell edges the interpolant is smooth: central differences equal its derivatives."""
    hm = HeightMap(RNG.random((16, 16)))
    u = (np.floor(U * 16) + 0.5 + RNG.uniform(-0.3, 0.3, len(U))) / 16 + 0.5 / 16   # inside cells
    v = (np.floor(V * 16) + 0.5 + RNG.uniform(-0.3, 0.3, len(V))) / 16 + 0.5 / 16
    numeric = BumpFunction(hm).derivatives(u, v)
    for a, b in zip(hm.derivatives(u, v), numeric):
        np.testing.assert_allclose(b, a, atol=1e-6)


# --- hard cases -------------------------------------------------------------------------------------

def test_the_sphere_poles_give_the_limit_normal_without_nan():
    """At v = 0 and v = 1, P_u = 0: the frame and the bump's derivatives come from just inside, and
    the normal is the limit reached from the interior (to the nudge, 6e-5 of the parameter)."""
    sphere, bump = SURFACES[0], _ripples().scaled(0.01)
    u = np.linspace(0, 1, 9)
    for pole in (0.0, 1.0):
        at = sphere.bumped_normal(bump, u, np.full(9, pole))
        assert np.isfinite(at).all()
        near = sphere.bumped_normal(bump, u, np.full(9, abs(pole - 1e-4)))
        assert _angle(at, near).max() < 5e-3
        assert np.isfinite(sphere.normal(u, np.full(9, pole))).all()
    numeric = ParametricSurface(lambda u, v: sphere(u, v))   # no analytic normal: the limit too
    # the nudge is 6e-5 of v, pi * 6e-5 = 1.9e-4 rad of colatitude
    np.testing.assert_allclose(numeric.normal([0.3], [1.0]), [[0, 0, 1]], atol=3e-4)


def test_zero_length_base_normal_is_a_clear_error():
    P_u = np.array([[0.0, 0, 0], [1.0, 0, 0]])
    P_v = np.array([[0.0, 1, 0], [2.0, 0, 0]])     # zero, and parallel
    with pytest.raises(ValueError, match="zero length at 2 of 2 points"):
        perturbed_normal(P_u, P_v, [0.1, 0.1], [0.0, 0.0])


def test_large_amplitudes_flip_normals_which_are_clamped_or_reported():
    """A bump tilting the normal past the horizon: clamped just above it (never facing away, unit
    length), or ValueError with flip='raise'."""
    P_u, P_v = np.tile([1.0, 0, 0], (3, 1)), np.tile([0, 1.0, 0], (3, 1))
    n = np.array([0.0, 0, 1])
    # the exact normal of a steep displaced surface can point backwards: d n_u large
    out = perturbed_normal(P_u, P_v, [0.5, 2.0, 0.0], [0.0, 0.0, 0.0], d=[0.0, 2.0, 1.0],
                           n_u=[[0, 0, 0], [-1.0, 0, 0], [-1.0, 0, 0]], n_v=np.zeros((3, 3)))
    assert np.isfinite(out).all()
    np.testing.assert_allclose(np.linalg.norm(out, axis=1), 1.0)
    assert (out @ n > 0).all()
    assert out[1] @ n == pytest.approx(1e-3)       # clamped to the horizon, keeping its direction
    assert out[1][0] < 0                           # ... the bump's (-d_u) side
    np.testing.assert_allclose(out[2], n)         # P'_u = 0: a vanished normal has no direction; n
    with pytest.raises(ValueError, match="turns 2 of 3 normals to the back"):
        perturbed_normal(P_u, P_v, [0.5, 2.0, 0.0], [0.0, 0.0, 0.0], d=[0.0, 2.0, 1.0],
                         n_u=[[0, 0, 0], [-1.0, 0, 0], [-1.0, 0, 0]], n_v=np.zeros((3, 3)), flip="raise")


def test_height_map_seam_has_no_crack():
    """GL_REPEAT: the interpolant and its derivatives are continuous across u = 0 = 1, so the
    lighting normal on a cylinder is too (no crack at the wrap)."""
    hm = HeightMap(RNG.random((8, 8)) * 0.02)
    cyl = ParametricSurface.cylinder()
    v = np.linspace(0.1, 0.9, 7)
    left = cyl.bumped_normal(hm, np.full(7, 1 - 1e-9), v)
    right = cyl.bumped_normal(hm, np.full(7, 1e-9), v)
    assert _angle(left, right).max() < 1e-6
    np.testing.assert_allclose(hm(np.full(7, 1.0), v), hm(np.zeros(7), v), atol=1e-12)


def test_non_finite_heights_and_inputs_are_clear_errors():
    h = np.zeros((4, 4))
    h[2, 1] = np.nan
    with pytest.raises(ValueError, match="row 2, column 1"):
        HeightMap(h)
    bump = BumpFunction(lambda u, v: np.where(u > 0.5, np.inf, 0.0))
    with pytest.raises(ValueError, match="NaN or infinite"):
        bump.derivatives([0.2, 0.7], [0.5, 0.5])
    with pytest.raises(ValueError, match="NaN or infinite"):
        perturbed_normal([[1.0, 0, 0]], [[0, 1.0, 0]], [np.nan], [0.0])
    with pytest.raises(ValueError, match=r"\(N, 3\)"):
        perturbed_normal([1.0, 0, 0], [[0, 1.0, 0]], [0.0], [0.0])
    with pytest.raises(ValueError, match="all of d, n_u and n_v"):
        perturbed_normal([[1.0, 0, 0]], [[0, 1.0, 0]], [0.0], [0.0], d=[0.1])
