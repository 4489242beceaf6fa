"""Temporal aliasing (Exercises 9.5 and 9.6), rendered through the GL layer and held to the closed
forms of glcompat.techniques.temporal's docstring."""
import numpy as np
import pytest

from glcompat.techniques.temporal import striped_shirt, wagon_wheel

SPOKE = 2 * np.pi / 8      # an 8-spoke wheel looks the same after this turn


def test_a_slow_wheel_turns_forwards_at_its_true_speed():
    wheel = wagon_wheel(0.2 * SPOKE * 30, fps=30)
    # 1%: the phase of the 8th harmonic on a rasterized 128 x 128 wheel
    assert wheel.apparent_velocity == pytest.approx(wheel.true_velocity, rel=0.01)


def test_a_wheel_at_nearly_a_spoke_a_frame_turns_backwards():
    """0.9 spokes a frame at 30 frames a second: 21.2 rad/s forwards is seen as 2.36 rad/s
    backwards (the turn a frame wrapped into (-pi/8, pi/8]), at full contrast."""
    wheel = wagon_wheel(0.9 * SPOKE * 30, fps=30, subframes=1)
    assert wheel.expected_apparent == pytest.approx(-0.1 * SPOKE * 30)
    assert wheel.apparent_velocity == pytest.approx(wheel.expected_apparent, rel=0.05)
    assert wheel.visibility == pytest.approx(1.0)


@pytest.mark.parametrize("subframes", [4, 16])
def test_temporal_supersampling_fades_the_backward_motion_as_the_box_filter_says(subframes):
    """The 8th harmonic's amplitude falls to sin(k delta / 2) / (N sin(k delta / 2N)) of the sharp
    wheel's (0.119 for N = 4, 0.110 for N = 16): within 0.03, the rasterized spokes' edges and the
    8-bit sum of N sub-frames of 1/N each."""
    wheel = wagon_wheel(0.9 * SPOKE * 30, fps=30, subframes=subframes)
    print(f"{subframes} sub-frames: visibility {wheel.visibility:.3f}, closed form {wheel.expected_visibility:.3f}")
    assert wheel.visibility == pytest.approx(wheel.expected_visibility, abs=0.03)
    assert wheel.visibility < 0.16


def test_striped_shirt_moire_moves_ten_times_faster_backwards():
    """Stripes of 1.1 pixels moving 0.25 pixels a frame, sampled at pixel centres (GL_NEAREST):
    the alias of 1/11 cycles a pixel at the square wave's full fundamental amplitude 2/pi, moving
    -2.5 pixels a frame (within 3%: the square wave's higher harmonics alias near it too)."""
    shirt = striped_shirt(1.1, 0.25, "nearest")
    assert shirt.expected_speed == pytest.approx(-2.5)
    assert shirt.speed == pytest.approx(-2.5, rel=0.03)
    assert shirt.amplitude == pytest.approx(2 / np.pi, rel=0.05)


def test_mipmapping_removes_most_of_the_moving_moire():
    """GL_LINEAR_MIPMAP_LINEAR averages the stripes: the alias keeps about a tenth of its amplitude,
    close to a pixel's exact area average (2/pi sinc(pi f) = 0.063: the box filter's side lobe), and
    GL_LINEAR (magnification filtering only) removes nothing."""
    nearest, linear, mipmap = (striped_shirt(1.1, 0.25, f) for f in ("nearest", "linear", "mipmap"))
    print(f"alias amplitude: nearest {nearest.amplitude:.3f}, linear {linear.amplitude:.3f}, "
          f"mipmap {mipmap.amplitude:.3f}, area (closed form) {mipmap.area_amplitude:.3f}")
    assert mipmap.amplitude < 0.15 * nearest.amplitude
    assert mipmap.amplitude == pytest.approx(mipmap.area_amplitude, abs=0.02)
    assert linear.amplitude > 0.9 * nearest.amplitude


def test_bad_input():
    with pytest.raises(ValueError, match="1 < period < 2, got 3"):
        striped_shirt(3, 0.25)
    with pytest.raises(ValueError, match="filter must be one of"):
        striped_shirt(1.1, 0.25, "bicubic")
