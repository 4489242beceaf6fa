"""Gases (section 9.11): turbulent density functions shaped by simple functions, after Ebert and
Parent; float64 here, GLSL twins in shaders/gas.glsl.

    rho = basic_gas(points, max_density=0.8, exponent=2.0, pixel_size=1 / 64)   # (N,) float64
    steam = Steam(time=0.5)            # steam rising from a cup, a density of the unit cube
    rho = steam(points)                # (N, 3) points at its time, or (N, 4) points (r, s, t, T)
    rho = steam.at(1.0)(points)        # the same gas a second later

The chapter's basic gas is density = (turbulence * parms[1]) ^ parms[2]: parms[1] the maximum
density in (0, 1), parms[2] the exponent of the power function, which thins the gas out (a large
exponent leaves wisps).  A shaped gas multiplies that density by a shape: a sphere's attenuation
(1 - d^2 / R^2 inside it), or a plume rising from a disc whose radius grows with the height and
whose density fades to the top -- steam is a plume from the top of a cup.  Time is the fourth
dimension S(r, s, t, T): the turbulence is sampled at p * frequency - velocity * T, so the gas
moves through its shape.  Points are in the unit cube, in GL's coordinate order (a SolidSpace's),
the second coordinate up.
"""
import dataclasses
from dataclasses import dataclass

import numpy as np

from .noise import (NOISE_UNIFORMS, as_points, glsl_library, glsl_noise, lattice_noise, noise_uniforms, split,
                    turbulence, turbulence_glsl)


def power_density(base, exponent):
    """base ^ exponent where base > 0, else 0 (a turbulence of 0 or below gives no gas, never NaN)."""
    base = np.asarray(base, np.float64)
    positive = base > 0.0
    return np.where(positive, np.power(np.where(positive, base, 1.0), exponent), 0.0)


def check_gas(max_density, exponent, pixel_size):
    if not (np.isfinite(max_density) and 0.0 <= max_density <= 1.0):
        raise ValueError(f"max_density (the chapter's parms[1]) is a density in [0, 1], got {max_density!r}")
    if not (np.isfinite(exponent) and exponent > 0.0):
        raise ValueError(f"exponent (the chapter's parms[2]) must be finite and > 0, got {exponent!r}")
    if not pixel_size > 0.0:
        raise ValueError(f"turbulence needs pixel_size > 0, got {pixel_size!r}")


def basic_gas(points, max_density, exponent, pixel_size, noise=lattice_noise):
    """The chapter's basic_gas: (turbulence(p, pixel_size) * max_density) ^ exponent at (N, 3)
    points, (N,) float64; a zero or negative base (Perlin noise's turbulence can be) gives 0."""
    check_gas(max_density, exponent, pixel_size)
    return power_density(turbulence(points, pixel_size, noise) * max_density, exponent)


def _vector(v, what):
    a = np.asarray(v, np.float64).ravel()
    if a.shape != (3,) or not np.isfinite(a).all():
        raise ValueError(f"{what} must be 3 finite numbers, got {v!r}")
    return tuple(float(x) for x in a)


@dataclass(frozen=True)
class BasicGas:
    """basic_gas as a density of the unit cube: the turbulence at p * frequency + origin -
    velocity * time (the gas drifts with ``velocity``, in noise cells per unit of time)."""
    max_density: float = 0.8
    exponent: float = 2.0
    pixel_size: float = 1.0 / 64
    frequency: float = 4.0
    origin: tuple = (0.0, 0.0, 0.0)
    velocity: tuple = (0.0, 0.0, 0.0)
    time: float = 0.0
    noise: object = lattice_noise
    printed: bool = False         # the printed turbulence loop (see noise.turbulence)

    shape_glsl = "1.0"   # the GLSL expression of the shape at p

    def support(self):
        """(lo, hi): a box of the unit cube outside which the density is 0, or None (anywhere).
        The GPU marcher skips the samples that cannot reach it."""
        return None

    def _own_shape(self, cls):
        """Is the shape this gas draws ``cls``'s (a subclass with a shape of its own must say its
        own support: the inherited box would cut its gas away)?"""
        kind = type(self)
        return kind.shape is cls.shape and kind.shape_glsl == cls.shape_glsl

    def __post_init__(self):
        check_gas(self.max_density, self.exponent, self.pixel_size)
        if not (np.isfinite(self.frequency) and self.frequency > 0):
            raise ValueError(f"frequency must be finite and > 0, got {self.frequency!r}")
        if not np.isfinite(self.time):
            raise ValueError(f"time must be finite, got {self.time!r}")
        object.__setattr__(self, "origin", _vector(self.origin, "origin"))
        object.__setattr__(self, "velocity", _vector(self.velocity, "velocity"))
        glsl_noise(self.noise)        # a noise with no GLSL twin is refused here, not at render time

    def at(self, time):
        """The same gas at another time."""
        return dataclasses.replace(self, time=float(time))

    def offset(self, time):
        return np.array(self.origin) - np.array(self.velocity) * time

    def __call__(self, points):
        """Densities at (N, 3) points at this gas's time, or at (N, 4) points (r, s, t, T)."""
        p = np.asarray(points, np.float64)
        columns = p.shape[-1] if p.ndim == 2 else 3
        p = as_points(p, "gas points", columns if columns in (3, 4) else 3)
        shape = self.shape(p[:, :3])
        inside = shape > 0          # the turbulence is computed only where the shape leaves gas
        time = p[inside, 3:4] if columns == 4 else self.time
        q = p[inside, :3] * self.frequency + self.offset(time)
        turb = turbulence(q, self.pixel_size, self.noise, printed=self.printed)
        density = np.zeros(len(p))
        density[inside] = power_density(turb * self.max_density, self.exponent) * shape[inside]
        return density

    def shape(self, p):
        return np.ones(len(p))

    # --- the GLSL twin -----------------------------------------------------------------------------

    def glsl(self):
        """(GLSL source defining ``float density(vec3 p)`` on the unit cube, its uniforms, its
        textures): noise.glsl, gas.glsl and this gas's shape."""
        from .shaderpass import shader_source

        source = (glsl_library() + NOISE_UNIFORMS + turbulence_glsl(self.pixel_size, self.printed, self.noise) +
                  shader_source("gas.glsl") +
                  f"float density(vec3 p) {{ float shape = {self.shape_glsl}; "
                  "return shape > 0.0 ? gas_basic(p) * shape : 0.0; }\n")
        return source, self.uniforms(), ()

    def uniforms(self):
        _kind, _seed, period = glsl_noise(self.noise)
        cell, frac = split(self.offset(self.time)[None], period)
        values = noise_uniforms(self.noise)
        values.update({"gas_max_density": self.max_density, "gas_exponent": self.exponent,
                       "gas_frequency": self.frequency, "gas_offset_cell": tuple(int(v) for v in cell[0]),
                       "gas_offset_frac": tuple(frac[0])})
        return values


def sphere_attenuation(p, center, radius):
    """1 - |p - c|^2 / R^2 inside the sphere, 0 outside (Ebert's spherical attenuation)."""
    d2 = np.sum((p - np.asarray(center)) ** 2, axis=1)
    return np.clip(1.0 - d2 / radius ** 2, 0.0, 1.0)


@dataclass(frozen=True)
class SphericalGas(BasicGas):
    """A basic gas inside a sphere, attenuated toward its surface."""
    center: tuple = (0.5, 0.5, 0.5)
    radius: float = 0.45

    shape_glsl = "gas_sphere(p, gas_center, gas_radius)"

    def __post_init__(self):
        super().__post_init__()
        object.__setattr__(self, "center", _vector(self.center, "center"))
        if not (np.isfinite(self.radius) and self.radius > 0):
            raise ValueError(f"radius must be finite and > 0, got {self.radius!r}")

    def shape(self, p):
        return sphere_attenuation(p, self.center, self.radius)

    def support(self):
        if not self._own_shape(SphericalGas):
            return None
        c, r = np.array(self.center), self.radius
        return c - r, c + r

    def uniforms(self):
        return dict(super().uniforms(), gas_center=self.center, gas_radius=self.radius)


@dataclass(frozen=True)
class Plume(BasicGas):
    """A basic gas rising from a disc at ``base`` (its centre; the second coordinate is up): at
    height h above it the plume's radius is radius * (1 + spread * h / height), the density across
    it falls as 1 - d^2 / r(h)^2 and along it as 1 - h / height (nothing below the base or above
    ``height``).  The turbulence rises through it with ``velocity``."""
    base: tuple = (0.5, 0.05, 0.5)
    radius: float = 0.15
    height: float = 0.9
    spread: float = 1.5
    velocity: tuple = (0.0, 1.5, 0.0)

    shape_glsl = "gas_plume(p, gas_base, gas_radius, gas_height, gas_spread)"

    def __post_init__(self):
        super().__post_init__()
        object.__setattr__(self, "base", _vector(self.base, "base"))
        for name in ("radius", "height"):
            if not (np.isfinite(getattr(self, name)) and getattr(self, name) > 0):
                raise ValueError(f"{name} must be finite and > 0, got {getattr(self, name)!r}")
        if not (np.isfinite(self.spread) and self.spread >= 0):
            raise ValueError(f"spread must be finite and >= 0, got {self.spread!r}")

    def support(self):
        """The plume's bounding box: from the base's height up by ``height``, as wide as its
        radius at the top."""
        if not self._own_shape(Plume):
            return None
        b, top = np.array(self.base), self.radius * (1.0 + self.spread)
        return b - (top, 0.0, top), b + (top, self.height, top)

    def shape(self, p):
        h = (p[:, 1] - self.base[1]) / self.height
        r = self.radius * (1.0 + self.spread * np.clip(h, 0.0, 1.0))
        d2 = (p[:, 0] - self.base[0]) ** 2 + (p[:, 2] - self.base[2]) ** 2
        across = np.clip(1.0 - d2 / r ** 2, 0.0, 1.0)
        along = np.where((h >= 0.0) & (h <= 1.0), 1.0 - h, 0.0)
        return across * along

    def uniforms(self):
        return dict(super().uniforms(), gas_base=self.base, gas_radius=self.radius, gas_height=self.height,
                    gas_spread=self.spread)


@dataclass(frozen=True)
class Steam(Plume):
    """Steam rising from a cup (Ebert's example): a thin, wispy plume (exponent 3) from the cup's
    rim near the bottom of the cube, rising and widening; animate it with ``at(time)``."""
    max_density: float = 0.9
    exponent: float = 3.0
    radius: float = 0.2
    height: float = 0.85
    spread: float = 0.8
    frequency: float = 5.0
    velocity: tuple = (0.0, 2.0, 0.0)
