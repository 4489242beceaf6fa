"""Particle systems (9.12-9.13): the ring buffer, the emitters, frame-rate independence, the motion
against a float64 integration of its differential equation, and the hard cases."""
import math

import numpy as np
import pytest

from glcompat.techniques.particles import Emitter, Keyframes, ParticleSystem, motion, over_life

RADIUS, CLIMB = 2.0, 0.5      # a helix: speed sqrt((R w)^2 + c^2) with w = 1 rad/s, arc length = speed * t
SPEED = math.hypot(RADIUS, CLIMB)


def helix(t):
    return (RADIUS * math.cos(t), RADIUS * math.sin(t), CLIMB * t)


def _trail(fps, seconds=2.0, **system):
    s = ParticleSystem(4096, 1.5, seed=3, wind=(0.5, 0, 0), drag=0.7, lifetime_jitter=0.2, spin=1.0, **system)
    s.size = Keyframes([0, 1], [0.1, 1.0])
    s.opacity = over_life(lambda f: 1 - f)
    s.drift = lambda age: np.outer(age ** 2, [0, 0.1, 0])
    s.emit(path=helix, spacing=0.05, spread=0.1)
    s.emit(path=(0, 0, 0), rate=17, spread=0.2)
    s.emit(path=helix, rate=11, velocity=(0, 0.3, 0))        # a rate along a moving path
    frames = round(seconds * fps)
    for k in range(1, frames + 1):
        s.advance(k / fps)
    return s


def test_the_same_trail_at_30_47_and_120_frames_a_second():
    """Same particles, same ages, same everything at the same time: every quantity is a closed form
    of the birth time, and births are found on a grid that does not depend on the frames."""
    reference = _trail(30).particles()
    for fps in (47, 120):
        other = _trail(fps).particles()
        assert len(other) == len(reference) > 40
        for field in ("position", "age", "life", "size", "opacity", "angle"):
            # 1e-12: only the rounding of k / fps against 2.0 can differ, and it does not here
            np.testing.assert_allclose(getattr(other, field), getattr(reference, field), atol=1e-12, err_msg=field)


def test_distance_emitter_count_per_metre_on_the_helix():
    """One particle every 0.05 m of arc: over t seconds the helix runs SPEED * t metres.  The arc is
    measured on chords 1 ms apart, which shortens it by (w dt)^2 / 24 relative: 4e-8, far below one
    particle."""
    for fps in (30, 120):
        s = ParticleSystem(100_000, 100.0)
        s.emit(path=helix, spacing=0.05)
        for k in range(1, 3 * fps + 1):
            s.advance(k / fps)
        assert s.emitted == math.floor(SPEED * 3.0 / 0.05) + 1      # the first at the start
        births = s.time - s.particles().age
        # each birth sits where the arc length is k * spacing: t_k = 0.05 k / SPEED (to the chord error)
        np.testing.assert_allclose(births, 0.05 * np.arange(s.emitted) / SPEED, atol=1e-6)


def test_sampled_points_path_emits_per_metre_of_the_polyline():
    times = np.array([0.0, 1.0, 2.0])
    points = np.array([(0, 0, 0), (3, 0, 0), (3, 4, 0)], float)   # 3 m then 4 m
    s = ParticleSystem(1000, 10.0)
    s.emit(path=(times, points), spacing=0.5)
    for k in range(1, 91):
        s.advance(k / 30)                           # to 3 s: the path holds its end after 2 s
    assert s.emitted == 15                          # 0, 0.5, ..., 7.0 m
    p = s.particles()
    assert np.allclose(p.position[6], (3, 0, 0)) and np.allclose(p.position[-1], (3, 4, 0))


def test_rate_emitter_births_and_ages_are_exact():
    s = ParticleSystem(1000, 10.0)
    s.emit(path=(1, 2, 3), rate=20)
    for k in range(1, 31):
        s.advance(k / 30)                           # 1 s: births at 0, 0.05, ..., 1.0
    ages = s.particles().age
    np.testing.assert_allclose(ages, 1.0 - np.arange(21) / 20, atol=1e-12)


def test_motion_is_the_closed_form_of_wind_drag_and_acceleration():
    """Against a float64 RK4 integration of dv/dt = a + k (w - v) with 20,000 steps (its error,
    ~h^4, is below 1e-12 here)."""
    x0, v0 = np.array([[0.1, 0.2, 0.3]]), np.array([[1.0, -2.0, 0.5]])
    w, k, a = np.array([0.5, 0.0, -0.3]), 0.8, np.array([0.0, 0.4, 0.0])
    t_end, n = 3.0, 20_000
    h = t_end / n
    y = np.concatenate([x0[0], v0[0]])

    def f(y):
        return np.concatenate([y[3:], a + k * (w - y[3:])])
    for _ in range(n):
        k1 = f(y); k2 = f(y + h / 2 * k1); k3 = f(y + h / 2 * k2); k4 = f(y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    np.testing.assert_allclose(motion(x0, v0, [t_end], w, k, a)[0], y[:3], atol=1e-10)
    # without drag the wind does not act: ballistic
    np.testing.assert_allclose(motion(x0, v0, [2.0], w, 0.0, a)[0], x0[0] + 2 * v0[0] + 2 * a, atol=1e-12)


def test_a_wind_change_restarts_the_motion_where_the_particles_are():
    """Wind from (1, 0, 0) to (0, 0, -1) at t = 1: the same as the closed form run in two pieces."""
    s = ParticleSystem(10, 10.0, wind=(1, 0, 0), drag=2.0, random_angle=False)
    s.spawn([0.0], [(0, 0, 0)], [(0, 1, 0)])
    s.advance(1.0)
    s.wind = (0, 0, -1)
    s.advance(2.5)
    x1 = motion(np.zeros((1, 3)), np.array([[0, 1.0, 0]]), [1.0], np.array([1.0, 0, 0]), 2.0, np.zeros(3))
    v1 = np.array([[1.0, 0, 0]]) + (np.array([[0, 1.0, 0]]) - [1.0, 0, 0]) * math.exp(-2.0)
    x2 = motion(x1, v1, [1.5], np.array([0, 0, -1.0]), 2.0, np.zeros(3))
    np.testing.assert_allclose(s.particles().position, x2, atol=1e-12)


def test_time_functions_keyframes_callables_and_life_fractions():
    s = ParticleSystem(10, 4.0, random_angle=False)
    s.size = Keyframes([0, 2], [0.2, 1.0])                  # grows over 2 s, then holds
    s.opacity = over_life(Keyframes([0, 1], [1.0, 0.0]))    # fades over its whole life
    s.angle = lambda age: 0.5 * age
    s.drift = Keyframes([0, 4], [(0, 0, 0), (4, 0, 0)])
    s.spawn([0.0, 2.0], np.zeros((2, 3)), np.zeros((2, 3)))
    s.advance(3.0)                                           # ages 3 and 1
    p = s.particles()
    np.testing.assert_allclose(p.size, [1.0, 0.6], atol=1e-12)
    np.testing.assert_allclose(p.opacity, [0.25, 0.75], atol=1e-12)
    np.testing.assert_allclose(p.angle, [1.5, 0.5], atol=1e-12)
    np.testing.assert_allclose(p.position[:, 0], [3.0, 1.0], atol=1e-12)
    assert Keyframes([0, 1], [0, 1], over_life=True).over_life


def test_advancing_to_the_same_time_changes_nothing():
    """Demos draw one system in several panels of a frame: advance(t) twice is advance(t) once."""
    once, twice = _trail(30), _trail(30)
    twice.advance(2.0)
    assert twice.emitted == once.emitted
    np.testing.assert_array_equal(twice.particles().position, once.particles().position)


def test_a_seed_gives_the_same_particles_and_another_seed_others():
    def positions(seed):
        s = ParticleSystem(100, 2.0, seed=seed)
        s.emit(path=(0, 0, 0), rate=10, velocity=(0, 1, 0), spread=0.5)
        s.advance(1.0)
        return s.particles().position
    assert np.array_equal(positions(5), positions(5))
    assert not np.allclose(positions(5), positions(6))


# --- the hard cases -----------------------------------------------------------------------------------

def test_zero_lifetime_particles_are_counted_and_never_live():
    s = ParticleSystem(16, 0.0)
    s.opacity = over_life(lambda f: 1 - f)       # age / life with life 0: no division by zero
    s.emit(path=(0, 0, 0), rate=100)
    s.advance(0.5)
    assert s.emitted == 51 and len(s) == 0 and s.overflowed == 0
    p = s.particles()
    assert len(p) == 0 and p.position.shape == (0, 3)


def test_capacity_overflow_replaces_the_oldest_and_counts_it():
    s = ParticleSystem(10, 5.0)
    s.emit(path=(0, 0, 0), rate=10)
    for k in range(1, 31):
        s.advance(k / 10)                        # 3 s: 31 born, all still within their 5 s
    assert (s.emitted, len(s), s.overflowed) == (31, 10, 21)
    np.testing.assert_allclose(s.particles().age, np.arange(9, -1, -1) / 10, atol=1e-12)   # the newest ten
    # dead particles are not counted when replaced
    quiet = ParticleSystem(10, 0.5)
    quiet.emit(path=(0, 0, 0), rate=10)
    quiet.advance(3.0)
    assert quiet.overflowed == 0 and len(quiet) == 5
    # more births in one step than the capacity: still the newest ten, every replacement counted
    burst = ParticleSystem(10, 5.0)
    burst.emit(path=(0, 0, 0), rate=10)
    burst.advance(3.0)
    assert (burst.emitted, len(burst), burst.overflowed) == (31, 10, 21)


def test_nan_positions_are_a_clear_error():
    s = ParticleSystem(10, 1.0)
    s.emit(path=lambda t: (t, math.nan, 0.0), rate=10)
    with pytest.raises(ValueError, match=r"path\(0\) must give a finite 3-vector"):
        s.advance(0.5)
    with pytest.raises(ValueError, match="particle positions must be finite"):
        ParticleSystem(10, 1.0).spawn([0.0], [(0, np.inf, 0)], [(0, 0, 0)])
    drifting = ParticleSystem(10, 1.0)
    drifting.drift = lambda age: np.full((len(age), 3), np.nan)
    drifting.spawn([0.0], [(0, 0, 0)], [(0, 0, 0)])
    with pytest.raises(ValueError, match=r"drift\(t\) must be finite"):
        drifting.particles()
    with pytest.raises(ValueError, match="time must be finite"):
        drifting.advance(math.nan)


def test_bad_arguments_say_what_was_expected():
    with pytest.raises(ValueError, match="capacity must be a positive int"):
        ParticleSystem(0, 1.0)
    with pytest.raises(ValueError, match="exactly one"):
        Emitter((0, 0, 0), rate=1, spacing=1)
    with pytest.raises(ValueError, match="time runs forward"):
        s = ParticleSystem(4, 1.0)
        s.advance(1.0)
        s.advance(0.5)
    with pytest.raises(ValueError, match="wind must be 3 numbers"):
        ParticleSystem(4, 1.0, wind=(1, 2))
    with pytest.raises(ValueError, match="increasing"):
        Keyframes([1, 0], [0, 1])
    with pytest.raises(ValueError, match=r"size\(age\) must be >= 0"):
        s = ParticleSystem(4, 1.0)
        s.size = lambda age: age - 1.0
        s.spawn([0.0], [(0, 0, 0)], [(0, 0, 0)])
        s.particles()
    with pytest.raises(ValueError, match=r"size\(t\) must give an array of shape \(1,\)"):
        s = ParticleSystem(4, 1.0)
        s.size = lambda age: np.zeros(5)
        s.spawn([0.0], [(0, 0, 0)], [(0, 0, 0)])
        s.particles()
