"""Particle systems of 9.12 and 9.13: the chapter's active list of billboards (position,
orientation, size, opacity, time since creation) as numpy arrays in a ring buffer of fixed capacity.

    smoke = ParticleSystem(capacity=2048, lifetime=4.0, wind=(0.5, 0, 0), drag=0.8, seed=1)
    smoke.size = Keyframes([0, 4], [0.2, 1.5])            # the puff enlarges ...
    smoke.drift = lambda age: np.outer(age, [0, 0.1, 0])   # ... drifts ...
    smoke.opacity = over_life(lambda f: 1 - f)            # ... and dissipates
    smoke.emit(path=(0, 0, 0), rate=20, velocity=(0, 0.8, 0), spread=0.1)
    smoke.advance(t)                                       # each frame, t in seconds
    puffs = smoke.particles()                              # the live ones, oldest first

Frame-rate independence is by construction, not by small steps: a particle keeps its birth time,
where it was born and its velocity then, and everything about it is a closed form of its age (the
motion under wind, drag and a constant acceleration; the time functions).  Emitters compute each
particle's birth time exactly (k / rate; or where the path's arc length, measured on a fixed grid
of times, crosses k * spacing), so frames of any length give the same particles.  The random parts
of a particle (its spread, angle, spin and lifetime jitter) are one row of uniform numbers drawn in
emission order, so a seed gives the same particles at any frame rate.
"""
import math
from dataclasses import dataclass

import numpy as np

RANDOM_COLUMNS = 6   # per particle: 3 for the velocity spread, 1 angle, 1 spin, 1 lifetime jitter


def finite(values, what):
    """``values`` as a float64 array; a ValueError naming ``what`` if any is NaN or infinite."""
    a = np.asarray(values, np.float64)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{what} must be finite, got {a.tolist() if a.size <= 12 else 'NaN or infinite values'}")
    return a


def vector3(values, what):
    """``values`` as a float64 3-vector; a ValueError naming ``what`` otherwise."""
    a = finite(values, what)
    if a.shape != (3,):
        raise ValueError(f"{what} must be 3 numbers (x, y, z), got shape {a.shape}")
    return a


class Keyframes:
    """A piecewise-linear function of age in seconds (or, ``over_life=True``, of the fraction of
    its life a particle has lived), held at the first and last values outside the table.  Values
    are numbers (size, opacity, angle) or 3-vectors (a drift)."""

    def __init__(self, times, values, over_life=False):
        self.times = finite(times, "Keyframes times").ravel()
        self.values = finite(values, "Keyframes values")
        if len(self.times) < 1 or np.any(np.diff(self.times) < 0):
            raise ValueError(f"Keyframes times must be one or more, increasing; got {self.times.tolist()}")
        if self.values.shape[:1] != self.times.shape or self.values.ndim > 2:
            raise ValueError(f"Keyframes takes one value (a number or a vector) per time: "
                             f"{len(self.times)} times, values of shape {self.values.shape}")
        self.over_life = bool(over_life)

    def __call__(self, t):
        t = np.asarray(t, np.float64)
        if self.values.ndim == 1:
            return np.interp(t, self.times, self.values)
        return np.stack([np.interp(t, self.times, column) for column in self.values.T], axis=-1)

    def __repr__(self):
        return f"Keyframes({self.times.tolist()}, {self.values.tolist()}, over_life={self.over_life})"


def over_life(function):
    """Mark a callable time function as taking the fraction of life lived (0 at birth, 1 at death)
    instead of the age in seconds."""
    if not callable(function):
        raise TypeError(f"over_life takes a callable, got {type(function).__name__}")

    def of_life_fraction(f):
        return function(f)
    of_life_fraction.over_life = True
    return of_life_fraction


def _time_function(value, what):
    """A constant, Keyframes or callable as a callable; constants are checked here."""
    if callable(value):
        return value
    constant = finite(value, what)
    return lambda t: np.broadcast_to(constant, np.shape(t) + constant.shape)


@dataclass
class Particles:
    """The live particles at one time, oldest first: position (N, 3), size (N,) (the billboard's
    edge), opacity (N,), angle (N,) (radians about the view direction), age and life (N,) seconds."""
    position: np.ndarray
    size: np.ndarray
    opacity: np.ndarray
    angle: np.ndarray
    age: np.ndarray
    life: np.ndarray

    def __len__(self):
        return len(self.age)

    def take(self, index):
        """The particles at ``index`` (an index array or a boolean mask), in that order."""
        return Particles(*(getattr(self, f)[index] for f in self.__dataclass_fields__))


def unit_ball(u):
    """Points uniform in the unit ball from (N, 3) uniform numbers in [0, 1): radius, cos(polar
    angle), azimuth."""
    r = np.cbrt(u[:, 0])[:, None]
    z = 2 * u[:, 1] - 1
    phi = 2 * math.pi * u[:, 2]
    s = np.sqrt(np.maximum(0.0, 1 - z * z))
    return r * np.stack([s * np.cos(phi), s * np.sin(phi), z], axis=1)


def motion(origin, velocity, t, wind, drag, acceleration):
    """Where a particle is after ``t`` seconds (float64, closed form): dv/dt = a + drag (wind - v).
    With drag k > 0 the velocity tends to u = wind + a / k: x = x0 + u t + (v0 - u)(1 - e^-kt) / k;
    without drag wind does not act: x = x0 + v0 t + a t^2 / 2."""
    t = np.asarray(t, np.float64)[:, None]
    if drag == 0.0:
        return origin + velocity * t + 0.5 * acceleration * t * t
    terminal = wind + acceleration / drag
    return origin + terminal * t - (velocity - terminal) * np.expm1(-drag * t) / drag


def velocity_at(velocity, t, wind, drag, acceleration):
    """The velocity of ``motion`` after ``t`` seconds."""
    t = np.asarray(t, np.float64)[:, None]
    if drag == 0.0:
        return velocity + acceleration * t
    terminal = wind + acceleration / drag
    return terminal + (velocity - terminal) * np.exp(-drag * t)


class ParticleSystem:
    """A fixed-capacity ring buffer of particles with their emitters.

    ``lifetime`` (seconds, >= 0; ``lifetime_jitter`` a fraction of it, uniform +-), ``wind``,
    ``drag`` (1/s) and ``acceleration`` (m/s^2, e.g. buoyancy) move every particle; the time
    functions ``size``, ``opacity``, ``angle`` (added to a random initial angle when
    ``random_angle``) and ``drift`` (an offset added to the position) are constants, Keyframes or
    callables of age (``over_life`` for the fraction of life); each particle turns at a random rate
    in [-spin, spin] rad/s.  ``seed`` seeds the random parts.  When the buffer is full a new
    particle replaces the oldest and ``overflowed`` counts it (if that one was still alive)."""

    def __init__(self, capacity, lifetime, *, lifetime_jitter=0.0, wind=(0, 0, 0), drag=0.0,
                 acceleration=(0, 0, 0), size=1.0, opacity=1.0, angle=0.0, drift=None, spin=0.0,
                 random_angle=True, seed=0):
        if not isinstance(capacity, (int, np.integer)) or capacity < 1:
            raise ValueError(f"capacity must be a positive int, got {capacity!r}")
        self.capacity = int(capacity)
        self.lifetime = float(finite(lifetime, "lifetime"))
        self.lifetime_jitter = float(finite(lifetime_jitter, "lifetime_jitter"))
        if self.lifetime < 0 or not 0 <= self.lifetime_jitter <= 1:
            raise ValueError(f"lifetime must be >= 0 and lifetime_jitter in [0, 1], "
                             f"got {lifetime!r} and {lifetime_jitter!r}")
        self.spin = float(finite(spin, "spin"))
        self.random_angle = bool(random_angle)
        self.size, self.opacity, self.angle, self.drift = size, opacity, angle, drift
        self.rng = np.random.default_rng(seed)
        n = self.capacity
        self._birth = np.zeros(n)          # when each particle was emitted
        self._start = np.zeros(n)          # when its current motion began (a wind change restarts it)
        self._origin = np.zeros((n, 3))    # where it was then ...
        self._velocity = np.zeros((n, 3))  # ... and how fast it moved
        self._life = np.zeros(n)
        self._angle0 = np.zeros(n)
        self._spin = np.zeros(n)
        self._alive = np.zeros(n, bool)
        self._head = 0                     # the slot the next particle goes to: the oldest one
        self._wind, self._acceleration = vector3(wind, "wind"), vector3(acceleration, "acceleration")
        self._drag = self._checked_drag(drag)
        self.time = 0.0
        self.emitted = 0
        self.overflowed = 0
        self.emitters = []

    # --- the time functions and the forces ---------------------------------------------------------

    def __setattr__(self, name, value):
        if name in ("size", "opacity", "angle"):
            value = _time_function(value, name)
        elif name == "drift" and value is not None:
            value = _time_function(value, name)
        super().__setattr__(name, value)

    @staticmethod
    def _checked_drag(drag):
        drag = float(finite(drag, "drag"))
        if drag < 0:
            raise ValueError(f"drag must be >= 0 (1/s), got {drag}")
        return drag

    @property
    def wind(self):
        return self._wind

    @wind.setter
    def wind(self, value):
        self._rebase()
        self._wind = vector3(value, "wind")

    @property
    def drag(self):
        return self._drag

    @drag.setter
    def drag(self, value):
        self._rebase()
        self._drag = self._checked_drag(value)

    @property
    def acceleration(self):
        return self._acceleration

    @acceleration.setter
    def acceleration(self, value):
        self._rebase()
        self._acceleration = vector3(value, "acceleration")

    def _rebase(self):
        """New forces from now on: the live particles' motion restarts from where they are."""
        if not hasattr(self, "_alive"):
            return
        live = self._alive
        t = self.time - self._start[live]
        forces = self._wind, self._drag, self._acceleration
        self._origin[live] = motion(self._origin[live], self._velocity[live], t, *forces)
        self._velocity[live] = velocity_at(self._velocity[live], t, *forces)
        self._start[live] = self.time

    # --- emitting and advancing --------------------------------------------------------------------

    def emit(self, path, rate=None, spacing=None, velocity=(0, 0, 0), spread=0.0, start=None, resolution=1e-3):
        """Add an emitter (see Emitter) and return it."""
        emitter = Emitter(path, rate=rate, spacing=spacing, velocity=velocity, spread=spread,
                          start=self.time if start is None else start, resolution=resolution)
        self.emitters.append(emitter)
        return emitter

    def advance(self, time):
        """Run the system to ``time`` (seconds, not before the current time): each emitter's
        particles born since, then the deaths."""
        time = float(finite(time, "time"))
        if time < self.time:
            raise ValueError(f"advance: time runs forward; the system is at {self.time}, got {time}")
        if self.emitters:
            self.spawn(*self._births(time))
        self.time = time
        self._alive &= (time - self._birth) < self._life

    def _births(self, time):
        """Every emitter's births up to ``time``, in order of birth (ties: in the emitters' order),
        so that the ring and the random numbers see the same sequence at any frame rate."""
        parts = [(*emitter.births(time), k, emitter.spread) for k, emitter in enumerate(self.emitters)]
        births = np.concatenate([p[0] for p in parts])
        which = np.concatenate([np.full(len(p[0]), p[3]) for p in parts])
        order = np.lexsort((which, births))
        positions = np.concatenate([p[1] for p in parts])[order]
        velocities = np.concatenate([p[2] for p in parts])[order]
        spread = np.array([p[4] for p in parts])[which[order]]
        return births[order], positions, velocities, spread

    def step(self, dt):
        """``advance(time + dt)``."""
        self.advance(self.time + float(finite(dt, "dt")))

    def spawn(self, births, positions, velocities, spread=0.0):
        """Particles born at ``births`` (N,) seconds at ``positions`` (N, 3) with ``velocities``
        (N, 3) plus a random vector uniform in a ball of radius ``spread`` (a number or (N,)); each takes a slot of the
        ring, the oldest first (counted in ``overflowed`` when that one is still alive then)."""
        births = finite(births, "birth times").ravel()
        positions = finite(positions, "particle positions").reshape(-1, 3)
        velocities = finite(velocities, "particle velocities").reshape(-1, 3)
        if not len(births) == len(positions) == len(velocities):
            raise ValueError(f"spawn: {len(births)} birth times, {len(positions)} positions, "
                             f"{len(velocities)} velocities")
        spread = np.broadcast_to(finite(spread, "spread"), births.shape)
        for k in range(0, len(births), self.capacity):   # a batch overwrites each slot once
            part = slice(k, k + self.capacity)
            self._fill(births[part], positions[part], velocities[part], spread[part])

    def _fill(self, births, positions, velocities, spread):
        n = len(births)
        u = self.rng.random((n, RANDOM_COLUMNS))
        slots = (self._head + np.arange(n)) % self.capacity
        replaced = self._alive[slots] & (self._birth[slots] + self._life[slots] > births)
        self.overflowed += int(np.count_nonzero(replaced))
        self._head = int((self._head + n) % self.capacity)
        self.emitted += n
        self._birth[slots] = self._start[slots] = births
        self._origin[slots] = positions
        self._velocity[slots] = velocities + spread[:, None] * unit_ball(u[:, :3])
        self._angle0[slots] = 2 * math.pi * u[:, 3] if self.random_angle else 0.0
        self._spin[slots] = self.spin * (2 * u[:, 4] - 1)
        self._life[slots] = self.lifetime * (1 + self.lifetime_jitter * (2 * u[:, 5] - 1))
        self._alive[slots] = True

    # --- reading the active list -------------------------------------------------------------------

    def live_slots(self):
        """The slots of the live particles, oldest first."""
        order = (self._head + np.arange(self.capacity)) % self.capacity
        return order[self._alive[order]]

    def __len__(self):
        return int(np.count_nonzero(self._alive))

    def particles(self):
        """The live particles at the current time (see Particles)."""
        slots = self.live_slots()
        age = self.time - self._birth[slots]
        life = self._life[slots]
        fraction = np.divide(age, life, out=np.ones_like(age), where=life > 0)
        position = motion(self._origin[slots], self._velocity[slots], self.time - self._start[slots],
                          self._wind, self._drag, self._acceleration)
        if self.drift is not None:
            position = position + self._evaluate(self.drift, age, fraction, "drift", (len(slots), 3))
        angle = self._angle0[slots] + self._spin[slots] * age + self._evaluate(self.angle, age, fraction, "angle")
        size = self._evaluate(self.size, age, fraction, "size")
        opacity = self._evaluate(self.opacity, age, fraction, "opacity")
        if np.any(size < 0):
            raise ValueError(f"size(age) must be >= 0, got {size.min()}")
        return Particles(finite(position, "particle positions"), size, np.clip(opacity, 0.0, 1.0), angle, age, life)

    @staticmethod
    def _evaluate(function, age, fraction, what, shape=None):
        t = fraction if getattr(function, "over_life", False) else age
        value = np.asarray(function(t), np.float64)
        shape = shape or (len(age),)
        try:
            value = np.broadcast_to(value, shape)
        except ValueError:
            raise ValueError(f"{what}(t) must give an array of shape {shape} (or one broadcast to it) "
                             f"for {len(age)} particles, got shape {value.shape}") from None
        return finite(value, f"{what}(t)")

    def __repr__(self):
        return (f"<ParticleSystem {len(self)}/{self.capacity} live at t={self.time:g} s, emitted {self.emitted}, "
                f"overflowed {self.overflowed}>")


class Emitter:
    """Where and when particles are born: along ``path`` -- a fixed point, a callable of time
    (seconds -> a 3-vector), or sampled points ``(times, points)`` (linear between them, held
    outside) -- either ``rate`` particles a second (births at start + k / rate) or one every
    ``spacing`` metres travelled.  The distance is the arc length of the path sampled every
    ``resolution`` seconds from ``start``: a fixed grid, so every frame rate finds the same births.
    Each particle starts with ``velocity`` plus a random vector in a ball of radius ``spread``."""

    def __init__(self, path, rate=None, spacing=None, velocity=(0, 0, 0), spread=0.0, start=0.0, resolution=1e-3):
        if (rate is None) == (spacing is None):
            raise ValueError(f"an emitter takes a rate (per second) or a spacing (metres), exactly one; "
                             f"got rate={rate!r}, spacing={spacing!r}")
        self.path = path_function(path)
        self.rate = None if rate is None else float(finite(rate, "rate"))
        self.spacing = None if spacing is None else float(finite(spacing, "spacing"))
        if (self.rate is not None and self.rate <= 0) or (self.spacing is not None and self.spacing <= 0):
            raise ValueError(f"rate and spacing must be > 0, got rate={rate!r}, spacing={spacing!r}")
        self.velocity = vector3(velocity, "velocity")
        self.spread = float(finite(spread, "spread"))
        self.start = float(finite(start, "start"))
        self.resolution = float(finite(resolution, "resolution"))
        if self.spread < 0 or self.resolution <= 0:
            raise ValueError(f"spread must be >= 0 and resolution > 0, got {spread!r} and {resolution!r}")
        self._next = 0                    # the index k of the next birth
        self._grid = (0, 0.0)             # (grid index, arc length there) the distance is known to

    def births(self, time):
        """(birth times (N,), positions (N, 3), velocities (N, 3)) of the particles born after the
        previous call, up to and including ``time``."""
        times = self._rate_births(time) if self.rate is not None else self._distance_births(time)
        positions = self.path(times)
        return times, positions, np.broadcast_to(self.velocity, positions.shape)

    def _rate_births(self, time):
        last = math.floor((time - self.start) * self.rate)
        k = np.arange(self._next, max(self._next, last + 1))
        self._next += len(k)
        return self.start + k / self.rate

    def _distance_births(self, time):
        h = self.resolution
        j0, s0 = self._grid
        done = max(j0, math.floor((time - self.start) / h))       # grid points not after ``time``
        grid = self.start + np.arange(j0, done + 2) * h            # one more: the segment ``time`` is in
        steps = np.linalg.norm(np.diff(self.path(grid), axis=0), axis=1)
        arc = np.cumsum(np.concatenate([[s0], steps]))             # sequential: the same at any frame rate
        targets = self.spacing * np.arange(self._next, math.floor(arc[-1] / self.spacing) + 1)
        i = np.searchsorted(arc, targets, side="left")
        before = np.maximum(i - 1, 0)
        length = arc[i] - arc[before]
        fraction = np.divide(targets - arc[before], length, out=np.zeros_like(targets), where=length > 0)
        births = grid[before] + fraction * h
        births = births[births <= time]
        self._next += len(births)
        self._grid = (done, float(arc[done - j0]))
        return births


def path_function(path):
    """A path as a function of an array of times (N,) -> (N, 3) float64, checked finite."""
    if callable(path):
        def along(times):
            points = [np.asarray(path(float(t)), np.float64) for t in times]
            for t, p in zip(times, points):
                if p.shape != (3,) or not np.all(np.isfinite(p)):
                    raise ValueError(f"path({t:g}) must give a finite 3-vector, got {p.tolist()}")
            return np.array(points).reshape(-1, 3)
        return along
    if isinstance(path, tuple) and len(path) == 2:
        times, points = finite(path[0], "path times").ravel(), finite(path[1], "path points")
        if points.shape != (len(times), 3) or len(times) == 0 or np.any(np.diff(times) <= 0):
            raise ValueError(f"sampled path: increasing times (N,) and points (N, 3), got {times.shape} and "
                             f"{points.shape}")
        return lambda t: np.stack([np.interp(t, times, points[:, k]) for k in range(3)], axis=1).reshape(-1, 3)
    point = vector3(path, "path (a point, a callable or (times, points))")
    return lambda t: np.broadcast_to(point, (len(t), 3)).copy()
