"""Temporal aliasing, the chapter's Exercises 9.5 and 9.6, as experiments that render through the GL
layer and measure what the eye sees.

9.5, the wagon wheel: a wheel of k spokes turning by delta radians a frame looks the same after a
turn of 2 pi / k, so the eye takes the smallest equivalent turn, delta wrapped into (-pi/k, pi/k]:
a wheel turning at nearly a spoke a frame seems to crawl backwards.  Temporal supersampling (N
sub-frames blended over the frame's exposure, a box filter in time) multiplies the spokes' k-th
angular harmonic -- what carries the apparent motion -- by

    sin(k delta / 2) / (N sin(k delta / 2N))      (-> sin(x) / x with x = k delta / 2 as N grows),

so the false motion fades to the blur it should be.  ``wagon_wheel`` measures the apparent velocity
(the phase step of that harmonic between frames, on a ring of the rendered wheel) and the
visibility (its amplitude over a sharp wheel's), with both closed forms.

9.6, the striped shirt: stripes of f > 1/2 cycles a pixel moving at v pixels a frame are sampled as
stripes of the alias frequency 1 - f (for 1/2 < f < 1), moving at -f v / (1 - f) pixels a frame --
faster, and backwards.  ``striped_shirt`` renders the stripes with a GL filter and measures the
alias's amplitude and speed; mipmapping removes it (the chain's levels are averages), the area
average of a pixel (closed form: the square wave's fundamental times sinc(pi f)) leaves a trace.
"""
from dataclasses import dataclass

import numpy as np


def draw_wheel(angle, spokes=8, radius=0.9, width=0.07):
    """A wheel of ``spokes`` spokes and a hub in the plane z = 0, turned by ``angle`` radians about
    z, drawn through the GL layer as triangles in the current colour."""
    from glcompat import gl

    gl.glBegin(gl.GL_TRIANGLES)
    for i in range(spokes):
        a = angle + 2 * np.pi * i / spokes
        c, s = np.cos(a), np.sin(a)
        side = (-s * width / 2, c * width / 2)
        corners = [(side[0], side[1]), (radius * c + side[0], radius * s + side[1]),
                   (radius * c - side[0], radius * s - side[1]), (-side[0], -side[1])]
        for k in (0, 1, 2, 0, 2, 3):
            gl.glVertex2f(*corners[k])
    gl.glEnd()


def draw_exposed_wheel(angle, step, spokes=8, subframes=1):
    """The wheel as a frame exposed while it turns by ``step`` about ``angle`` (its angle at the
    frame's middle): ``subframes`` white sub-frames of 1/subframes each, added by GL blending."""
    from glcompat import gl

    gl.glPushAttrib(gl.GL_COLOR_BUFFER_BIT | gl.GL_CURRENT_BIT)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glColor3f(1.0 / subframes, 1.0 / subframes, 1.0 / subframes)
    for offset in (np.arange(subframes) + 0.5) / subframes - 0.5:
        draw_wheel(angle + offset * step, spokes)
    gl.glPopAttrib()


def render_wheel(angles, spokes=8, subframes=1, size=128):
    """One (size, size) luminance image per frame angle (radians), each the average of ``subframes``
    sub-frames over the turn to the next frame's angle, blended additively through the GL layer.
    Rows bottom first (GL's window coordinates)."""
    import glcompat
    from glcompat import gl

    angles = np.asarray(angles, float)
    steps = np.diff(angles, append=2 * angles[-1] - angles[-2] if len(angles) > 1 else angles[-1])
    frames = []
    with glcompat.create_context(size, size) as ctx:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-1, 1, -1, 1, -1, 1)
        for angle, step in zip(angles, steps):
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
            draw_exposed_wheel(angle, step, spokes, subframes)
            frames.append(ctx.read_pixels()[::-1, :, 0].astype(np.float64) / 255.0)
    return np.array(frames)


def ring_harmonic(image, k, radius=0.6, samples=1440):
    """The k-th angular Fourier coefficient of ``image`` (rows bottom first, spanning [-1, 1]^2)
    on the circle of ``radius``, by bilinear interpolation."""
    n = image.shape[0]
    phi = 2 * np.pi * np.arange(samples) / samples
    x = (radius * np.cos(phi) + 1) / 2 * n - 0.5
    y = (radius * np.sin(phi) + 1) / 2 * n - 0.5
    x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
    fx, fy = x - x0, y - y0
    values = ((1 - fx) * (1 - fy) * image[y0, x0] + fx * (1 - fy) * image[y0, x0 + 1]
              + (1 - fx) * fy * image[y0 + 1, x0] + fx * fy * image[y0 + 1, x0 + 1])
    return np.mean(values * np.exp(-1j * k * phi))


@dataclass
class WagonWheel:
    true_velocity: float          # radians a second
    apparent_velocity: float      # measured from the frames
    expected_apparent: float      # the true turn a frame wrapped into (-pi/k, pi/k]
    visibility: float             # the k-th harmonic's amplitude over a sharp wheel's
    expected_visibility: float    # sin(k delta / 2) / (N sin(k delta / 2N)), in magnitude


def wagon_wheel(omega, fps=30.0, spokes=8, subframes=1, frames=8, size=128):
    """Exercise 9.5 measured: the wheel turning at ``omega`` radians a second filmed at ``fps``."""
    delta = omega / fps
    period = 2 * np.pi / spokes
    angles = delta * np.arange(frames)
    coefficients = np.array([ring_harmonic(image, spokes) for image in render_wheel(angles, spokes, subframes, size)])
    # the sharp wheel at the same angles: its rasterized edges vary the harmonic by ~5% with angle
    sharp = np.mean([abs(ring_harmonic(image, spokes)) for image in render_wheel(angles, spokes, 1, size)])
    # turning by theta multiplies the k-th coefficient by exp(-i k theta)
    steps = -np.angle(coefficients[1:] / coefficients[:-1]) / spokes
    wrapped = (delta + period / 2) % period - period / 2
    half = spokes * delta / 2
    expected = 1.0 if half == 0 else abs(np.sin(half) / (subframes * np.sin(half / subframes)))
    return WagonWheel(omega, float(np.mean(steps) * fps), float(wrapped * fps),
                      float(np.mean(np.abs(coefficients)) / sharp), float(expected))


FILTERS = {"nearest": "GL_NEAREST", "linear": "GL_LINEAR", "mipmap": "GL_LINEAR_MIPMAP_LINEAR"}


def stripe_texture(filter="nearest", texels=64):
    """A repeating square wave: one cycle of ``texels`` texels, half white and half black, with its
    mipmap chain (gluBuild2DMipmaps), filtered by the named filter of FILTERS, bound; returns its name."""
    from glcompat import gl, glu

    if filter not in FILTERS:
        raise ValueError(f"filter must be one of {tuple(FILTERS)}, got {filter!r}")

    row = (np.arange(texels) < texels // 2).astype(np.uint8) * 255
    image = np.ascontiguousarray(np.tile(row, (2, 1)))
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_LUMINANCE, texels, 2, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, image)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, FILTERS[filter]))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST if filter == "nearest" else gl.GL_LINEAR)
    return name


def draw_stripes(offset, period, width, height):
    """A (width, height) rectangle at the origin textured with the bound stripes, one cycle every
    ``period`` units, shifted right by ``offset``."""
    from glcompat import gl

    s0 = (-offset / period) % 1.0    # reduced by whole cycles in float64 (GL_REPEAT) before float32
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0, 0), (width, 0), (width, height), (0, height)):
        gl.glTexCoord2f(s0 + x / period, y / height)
        gl.glVertex2f(x, y)
    gl.glEnd()


def render_stripes(offsets, period, filter="nearest", width=132, height=8):
    """Rows of the stripes (one cycle every ``period`` pixels, shifted right by each offset in
    pixels) drawn across a (width, height) window through the GL layer with the named filter."""
    import glcompat
    from glcompat import gl

    rows = []
    with glcompat.create_context(width, height) as ctx:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0, width, 0, height, -1, 1)
        name = stripe_texture(filter)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        for offset in offsets:
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
            draw_stripes(offset, period, width, height)
            rows.append(ctx.read_pixels()[height // 2, :, 0].astype(np.float64) / 255.0)
        gl.glDeleteTextures([name])
    return np.array(rows)


@dataclass
class StripedShirt:
    frequency: float              # of the stripes, cycles a pixel
    alias_frequency: float        # where the sampled stripes appear
    amplitude: float              # the alias's amplitude in the rendered rows (0 .. 1)
    area_amplitude: float         # a pixel's area average's, closed form: (2 / pi) |sinc(pi f)|
    speed: float                  # the alias's measured speed, pixels a frame
    expected_speed: float         # -f v / (1 - f)


def striped_shirt(period=1.1, velocity=0.25, filter="nearest", frames=8, width=132):
    """Exercise 9.6 measured: stripes of ``period`` pixels moving ``velocity`` pixels a frame."""
    f = 1.0 / period
    if not 0.5 < f < 1.0:
        raise ValueError(f"striped_shirt measures stripes above the pixel Nyquist limit: 1 < period < 2, got {period}")
    rows = render_stripes(velocity * np.arange(frames), period, filter, width)
    alias = 1.0 - f
    x = np.arange(width) + 0.5
    # the alias's coefficient in each row; the row is cos(2 pi (alias x + f v t)) at the alias
    coefficients = 2 * np.mean((rows - rows.mean(axis=1, keepdims=True)) * np.exp(-2j * np.pi * alias * x), axis=1)
    phase_steps = np.angle(coefficients[1:] / coefficients[:-1])
    speed = -np.mean(phase_steps) / (2 * np.pi * alias)
    area = 2 / np.pi * abs(np.sinc(f))       # numpy's sinc(x) is sin(pi x) / (pi x)
    return StripedShirt(f, alias, float(np.mean(np.abs(coefficients))), float(area), float(speed),
                        -f * velocity / alias)
