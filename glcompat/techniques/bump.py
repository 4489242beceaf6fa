"""Bump mapping (section 9.7): Blinn's perturbed normal in float64, parametric surfaces and bump
functions (analytic, numeric, or height maps sampled as GL samples a texture).

    sphere = ParametricSurface.sphere(1.0)
    bump = BumpFunction(lambda u, v: 0.02 * np.sin(40 * u) * np.sin(20 * v))   # numeric derivatives
    n = sphere.bumped_normal(bump, u, v)              # (N, 3) unit normals, first order
    n = sphere.bumped_normal(bump, u, v, exact=True)  # the displaced surface's own normal

Parameters (u, v) run over the unit square for every surface here, as texture coordinates (s, t)
do, so a height map lies on a surface as its texture would.  The rendering halves (per fragment on
the GPU, the float64 ray-cast reference) are in bump_render, DOT3 in bump_dot3.
"""
import numpy as np

from glcompat import errata
from glcompat.techniques import twopart

# cbrt(machine epsilon): the central-difference step that balances truncation (h^2) against
# rounding (eps / h) for a function whose values and parameters are of order 1.
CENTRAL_STEP = np.finfo(np.float64).eps ** (1 / 3)
# Below this share of the surface's scale, |P_u x P_v| is a degenerate point of the
# parametrization (a sphere's pole), not a normal: the limit from the interior is taken there.
DEGENERATE = 1e-9
FLIPS = ("clamp", "raise")
HORIZON = 1e-3   # a clamped normal's least component along the unbumped normal (cos 89.94 deg)


def _rows(name, a, cols=3):
    a = np.asarray(a, np.float64)
    if a.ndim != 2 or a.shape[1] != cols:
        raise ValueError(f"{name} must be (N, {cols}) values, got shape {a.shape}")
    if not np.isfinite(a).all():
        raise ValueError(f"{name} holds NaN or infinite values")
    return a


def _column(name, a, n):
    a = np.asarray(a, np.float64).reshape(-1) if np.ndim(a) else np.full(n, float(a))
    if a.shape != (n,):
        raise ValueError(f"{name} must be ({n},) values, one per normal, got shape {a.shape}")
    if not np.isfinite(a).all():
        raise ValueError(f"{name} holds NaN or infinite values")
    return a


def _unit(v):
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def perturbed_normal(P_u, P_v, d_u, d_v, *, d=None, n_u=None, n_v=None, flip="clamp", normal=None):
    """Blinn's perturbed unit normal of P' = P + d(u, v) n, for (N, 3) partials and (N,) bump
    derivatives.  With P'_u = P_u + d_u n + d n_u and P'_v = P_v + d_v n + d n_v (n the unit
    normal), n x n = 0 leaves
        P'_u x P'_v = P_u x P_v + d_u (n x P_v) - d_v (n x P_u)      [+ terms in d n_u, d n_v]
    because d_v (P_u x n) = -d_v (n x P_u).  The first-order normal drops the bracket (d small);
    passing d, n_u and n_v keeps it: the exact normal of the displaced surface.

    The chapter prints n + d_u (n x P_v) + d_v (n x P_u): the second sign is wrong, and n stands
    where P_u x P_v belongs (they agree only where |P_u x P_v| = 1).  ``glcompat.book_mode()``
    computes the printed form, with a BookModeWarning.

    ``normal``: the surface's outward unit normals where they need not point along P_u x P_v, as on
    a mesh whose UV layout is mirrored (there P_u x P_v points inwards): n is then ``normal`` and the
    result is oriented with it, s (P'_u x P'_v) for s = sign((P_u x P_v) . n).

    ``flip``: where N' reaches the horizon or turns past it (N' . n <= HORIZON |N'|), "clamp" bends
    it back to just above the horizon (N' . n = HORIZON |N'|), "raise" raises ValueError.  The
    first-order normal keeps |P_u x P_v| along n and never turns past it, but steep bumps bring it
    to the clamp; the exact normal of a surface displaced by more than its curvature radius (and
    the printed form) can really turn over."""
    if flip not in FLIPS:
        raise ValueError(f"flip must be one of {FLIPS}, got {flip!r}")
    P_u, P_v = _rows("P_u", P_u), _rows("P_v", P_v)
    if P_u.shape != P_v.shape:
        raise ValueError(f"P_u and P_v must have the same shape, got {P_u.shape} and {P_v.shape}")
    count = len(P_u)
    d_u, d_v = _column("d_u", d_u, count), _column("d_v", d_v, count)
    base = np.cross(P_u, P_v)
    length = np.linalg.norm(base, axis=1, keepdims=True)
    scale = np.maximum(np.linalg.norm(P_u, axis=1), np.linalg.norm(P_v, axis=1))[:, None]
    flat = (length <= DEGENERATE * np.maximum(scale, 1e-300) ** 2).ravel()
    if flat.any():
        raise ValueError(f"P_u x P_v has zero length at {int(flat.sum())} of {count} points (first: "
                         f"index {int(np.flatnonzero(flat)[0])}): the parametrization is degenerate there; "
                         "ParametricSurface.bumped_normal takes the limit from the surface's interior")
    n, hand = base / length, np.ones((count, 1))
    if normal is not None:
        n = _unit(_rows("normal", normal))
        if n.shape != base.shape:
            raise ValueError(f"normal must be one per point, {base.shape}; got shape {n.shape}")
        hand = np.where(np.einsum("ij,ij->i", base, n) < 0, -1.0, 1.0)[:, None]
    if errata.enabled():
        errata.warn_once("n' = n + d_u (n x P_v) + d_v (n x P_u)",
                         "P_u x P_v + d_u (n x P_v) - d_v (n x P_u) (the sign of the d_v term, and P_u x P_v for n)")
        return _finish(n + d_u[:, None] * np.cross(n, P_v) + d_v[:, None] * np.cross(n, P_u), n, flip)
    exact = (d, n_u, n_v)
    if any(x is not None for x in exact):
        if any(x is None for x in exact):
            raise ValueError("the exact normal needs all of d, n_u and n_v (the terms d n_u and d n_v)")
        d = _column("d", d, count)
        pu = P_u + d_u[:, None] * n + d[:, None] * _rows("n_u", n_u)
        pv = P_v + d_v[:, None] * n + d[:, None] * _rows("n_v", n_v)
        return _finish(hand * np.cross(pu, pv), n, flip)
    return _finish(hand * (base + d_u[:, None] * np.cross(n, P_v) - d_v[:, None] * np.cross(n, P_u)), n, flip)


def _finish(normal, n, flip):
    """Unit length, with flipped normals (facing away from n) clamped or reported."""
    length = np.linalg.norm(normal, axis=1)
    along = np.einsum("ij,ij->i", normal, n)
    bad = along <= HORIZON * length
    if bad.any():
        if flip == "raise":
            raise ValueError(f"the bump turns {int(bad.sum())} of {len(n)} normals to the back of the surface "
                             f"(N' . n <= 0, first at index {int(np.flatnonzero(bad)[0])}): lower the amplitude, "
                             "or pass flip='clamp'")
        tangent = normal[bad] - along[bad, None] * n[bad]
        t_len = np.linalg.norm(tangent, axis=1, keepdims=True)
        # a normal that vanished (or points straight back) has no direction to keep: n itself, as
        # HORIZON * n normalizes to n
        t_dir = np.where(t_len > 0, tangent / np.where(t_len > 0, t_len, 1.0), 0.0)
        normal = normal.copy()
        normal[bad] = HORIZON * n[bad] + np.sqrt(1 - HORIZON ** 2) * t_dir
    return _unit(normal)


def _uv(u, v):
    u = np.asarray(u, np.float64).reshape(-1)
    v = np.asarray(v, np.float64).reshape(-1)
    if u.shape != v.shape:
        raise ValueError(f"u and v must be the same number of values, got {u.shape} and {v.shape}")
    if not (np.isfinite(u).all() and np.isfinite(v).all()):
        raise ValueError("u and v hold NaN or infinite values")
    return u, v


def central(f, u, v, step=None):
    """Central differences (f_u, f_v) of f(u, v) (values (N,) or (N, k)), with step ``step`` or
    CENTRAL_STEP times the parameters' scale (at least 1)."""
    h_u = np.full(len(u), float(step)) if step else CENTRAL_STEP * np.maximum(1.0, np.abs(u))
    h_v = np.full(len(v), float(step)) if step else CENTRAL_STEP * np.maximum(1.0, np.abs(v))
    f_u = np.asarray(f(u + h_u, v)) - np.asarray(f(u - h_u, v))
    f_v = np.asarray(f(u, v + h_v)) - np.asarray(f(u, v - h_v))
    shape = (-1,) + (1,) * (f_u.ndim - 1)
    return f_u / (2 * h_u.reshape(shape)), f_v / (2 * h_v.reshape(shape))


class ParametricSurface:
    """P(u, v) over the unit square: a callable (u, v) -> (N, 3), with analytic partials P_u, P_v
    or central differences, and optionally the analytic unit normal (where P_u x P_v vanishes,
    as at a sphere's poles, the limit from the interior is taken without one).  ``ray``: what the
    float64 ray caster needs, an object with ``ray(origins, directions)`` (the first t >= 0, inf
    for a miss) and ``st(points)`` (their (u, v)), as glcompat.techniques.twopart's surfaces have;
    the sphere, plane and cylinder have one."""

    def __init__(self, P, P_u=None, P_v=None, normal=None, name="surface", ray=None):
        if not callable(P) or any(f is not None and not callable(f) for f in (P_u, P_v, normal)):
            raise TypeError("ParametricSurface takes callables P(u, v) -> (N, 3) and optional P_u, P_v, normal")
        if (P_u is None) != (P_v is None):
            raise ValueError("give both analytic partials P_u and P_v, or neither (central differences)")
        self._P, self._P_u, self._P_v, self._normal = P, P_u, P_v, normal
        self.name, self.ray = name, ray

    def __repr__(self):
        return f"<ParametricSurface {self.name}>"

    def __call__(self, u, v):
        u, v = _uv(u, v)
        return _rows(f"{self.name}(u, v)", self._P(u, v))

    def partials(self, u, v):
        u, v = _uv(u, v)
        if self._P_u is not None:
            return _rows("P_u", self._P_u(u, v)), _rows("P_v", self._P_v(u, v))
        return central(self._P, u, v)

    def interior(self, u, v):
        """(u, v) with degenerate points moved a little into the square, towards its centre: where
        the partials and bump derivatives are taken for the limit normal there."""
        P_u, P_v = self.partials(u, v)
        length = np.linalg.norm(np.cross(P_u, P_v), axis=1)
        scale = np.maximum(np.linalg.norm(P_u, axis=1), np.linalg.norm(P_v, axis=1))
        flat = length <= DEGENERATE * np.maximum(scale, 1.0) ** 2
        if flat.any():
            u, v = u.copy(), v.copy()
            nudge = 10 * CENTRAL_STEP   # above the differences' step, far below any feature
            v[flat] += np.where(v[flat] < 0.5, nudge, -nudge)
            u[flat] += np.where(u[flat] < 0.5, nudge, -nudge)
        return u, v

    def normal(self, u, v):
        """The unit normal P_u x P_v / |P_u x P_v| (its limit at degenerate points)."""
        u, v = _uv(u, v)
        if self._normal is not None:
            return _unit(_rows("normal", self._normal(u, v)))
        u, v = self.interior(u, v)
        P_u, P_v = self.partials(u, v)
        return _unit(np.cross(P_u, P_v))

    def bumped_normal(self, bump, u, v, exact=False, flip="clamp"):
        """The normal of P + d n for a BumpFunction or HeightMap ``bump``: first order (Blinn), or
        ``exact`` (with the d n_u, d n_v terms, n_u and n_v by central differences).  At degenerate
        points the frame and the bump's derivatives are taken a little inside the square: the
        limit, for a bump that is smooth on the surface."""
        u, v = self.interior(*_uv(u, v))
        P_u, P_v = self.partials(u, v)
        d, d_u, d_v = bump.derivatives(u, v)
        if not exact:
            return perturbed_normal(P_u, P_v, d_u, d_v, flip=flip)
        n_u, n_v = central(self.normal, u, v)
        return perturbed_normal(P_u, P_v, d_u, d_v, d=d, n_u=n_u, n_v=n_v, flip=flip)

    def displaced(self, bump):
        """The really displaced surface P' = P + d(u, v) n (numeric partials), the truth the
        perturbed normal approximates."""
        return ParametricSurface(lambda u, v: self._P(u, v) + bump(u, v)[:, None] * self.normal(u, v),
                                 name=f"{self.name} displaced")

    # --- the built-in surfaces ---------------------------------------------------------------------

    @classmethod
    def sphere(cls, radius=1.0, center=(0.0, 0.0, 0.0)):
        """u: longitude 2 pi u from +x towards +y; v: from the -z pole (v = 0) to the +z pole, as
        gluSphere lays out texture coordinates; outward.  P_u vanishes at the poles."""
        r, c = float(radius), np.asarray(center, np.float64)

        def angles(u, v):
            return 2 * np.pi * u, np.pi * (1.0 - v)   # longitude, colatitude

        def P(u, v):
            p, t = angles(u, v)
            return c + r * np.stack([np.cos(p) * np.sin(t), np.sin(p) * np.sin(t), np.cos(t)], axis=1)

        def P_u(u, v):
            p, t = angles(u, v)
            return 2 * np.pi * r * np.stack([-np.sin(p) * np.sin(t), np.cos(p) * np.sin(t), 0 * t], axis=1)

        def P_v(u, v):
            p, t = angles(u, v)
            return -np.pi * r * np.stack([np.cos(p) * np.cos(t), np.sin(p) * np.cos(t), -np.sin(t)], axis=1)

        return cls(P, P_u, P_v, normal=lambda u, v: (P(u, v) - c) / r, name=f"sphere r={r}",
                   ray=twopart.Sphere(c, r))

    @classmethod
    def plane(cls, size=1.0):
        """The square [-size/2, size/2]^2 in z = 0, facing +z."""
        s = float(size)
        return cls(lambda u, v: np.stack([(u - 0.5) * s, (v - 0.5) * s, 0 * u], axis=1),
                   lambda u, v: np.tile([s, 0.0, 0.0], (len(u), 1)),
                   lambda u, v: np.tile([0.0, s, 0.0], (len(u), 1)), name=f"plane {s}", ray=_SquareRay(s))

    @classmethod
    def cylinder(cls, radius=1.0, height=2.0):
        """About the z axis, z from -height/2 to height/2; u around from +x, v along z; outward."""
        r, h = float(radius), float(height)

        def P(u, v):
            p = 2 * np.pi * u
            return np.stack([r * np.cos(p), r * np.sin(p), (v - 0.5) * h], axis=1)

        return cls(P, lambda u, v: 2 * np.pi * r * np.stack([-np.sin(2 * np.pi * u), np.cos(2 * np.pi * u), 0 * u], axis=1),
                   lambda u, v: np.tile([0.0, 0.0, h], (len(u), 1)), name=f"cylinder r={r} h={h}",
                   ray=_CappedRay(twopart.Cylinder((0, 0, 0), r, h)))

    @classmethod
    def torus(cls, R=1.0, r=0.35):
        """About the z axis: u around the axis, v around the tube (v = 0 outermost); outward."""
        R, r = float(R), float(r)

        def P(u, v):
            p, t = 2 * np.pi * u, 2 * np.pi * v
            ring = R + r * np.cos(t)
            return np.stack([ring * np.cos(p), ring * np.sin(p), r * np.sin(t)], axis=1)

        def normal(u, v):
            p, t = 2 * np.pi * u, 2 * np.pi * v
            return np.stack([np.cos(t) * np.cos(p), np.cos(t) * np.sin(p), np.sin(t)], axis=1)

        return cls(P, normal=normal, name=f"torus R={R} r={r}")


class _SquareRay:
    """Rays against the plane's square [-size/2, size/2]^2 in z = 0."""

    def __init__(self, size):
        self.size = size

    def ray(self, o, d):
        with np.errstate(divide="ignore", invalid="ignore"):
            t = -o[:, 2] / d[:, 2]
        p = o + np.nan_to_num(t)[:, None] * d
        inside = (np.abs(p[:, :2]) <= self.size / 2).all(axis=1) & (t >= 0)
        return np.where(inside, t, np.inf)

    def st(self, p):
        return p[:, :2] / self.size + 0.5


class _CappedRay:
    """An open surface's rays kept where (u, v) falls in the unit square (a cylinder's length)."""

    def __init__(self, surface):
        self.surface = surface

    def ray(self, o, d):
        t = self.surface.ray(o, d)
        p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
        v = self.st(p)[:, 1]
        return np.where((v >= 0) & (v <= 1), t, np.inf)

    def st(self, p):
        return self.surface.st(p)


class BumpFunction:
    """A bump function d(u, v) (vectorized over (N,) arrays) with analytic partials d_u, d_v, or
    central differences when none are given."""

    def __init__(self, d, d_u=None, d_v=None, name="bump", step=None):
        if not callable(d) or any(f is not None and not callable(f) for f in (d_u, d_v)):
            raise TypeError("BumpFunction takes callables d(u, v) and optional d_u(u, v), d_v(u, v)")
        if (d_u is None) != (d_v is None):
            raise ValueError("give both analytic derivatives d_u and d_v, or neither (central differences)")
        self._d, self._d_u, self._d_v, self.name, self.step = d, d_u, d_v, name, step

    def __repr__(self):
        return f"<BumpFunction {self.name}{'' if self._d_u else ' (numeric derivatives)'}>"

    def _values(self, f, what, u, v):
        out = np.asarray(f(u, v), np.float64)
        out = np.broadcast_to(out, u.shape) if out.ndim == 0 else out.reshape(-1)
        if out.shape != u.shape:
            raise ValueError(f"the bump's {what} returned {out.shape[0]} values for {len(u)} points")
        if not np.isfinite(out).all():
            raise ValueError(f"the bump's {what} is NaN or infinite at {int((~np.isfinite(out)).sum())} of {len(u)} points")
        return out

    def __call__(self, u, v):
        u, v = _uv(u, v)
        return self._values(self._d, "d(u, v)", u, v)

    def derivatives(self, u, v):
        """(d, d_u, d_v) at the points, each (N,)."""
        u, v = _uv(u, v)
        d = self._values(self._d, "d(u, v)", u, v)
        if self._d_u is not None:
            return d, self._values(self._d_u, "d_u", u, v), self._values(self._d_v, "d_v", u, v)
        d_u, d_v = central(lambda a, b: self._values(self._d, "d(u, v)", a, b), u, v, self.step)
        return d, d_u, d_v

    def scaled(self, amplitude):
        """The same bump, heights times ``amplitude``."""
        a = float(amplitude)
        if self._d_u is None:
            return BumpFunction(lambda u, v: a * self._d(u, v), name=f"{a} {self.name}", step=self.step)
        return BumpFunction(lambda u, v: a * self._d(u, v), lambda u, v: a * self._d_u(u, v),
                            lambda u, v: a * self._d_v(u, v), name=f"{a} {self.name}")


class HeightMap:
    """Heights on a texel grid, a bump function as GL samples a GL_LINEAR texture: texel (i, j) sits
    at ((i + 0.5) / W, (j + 0.5) / H), the value between centres is the bilinear interpolant, and
    coordinates outside [0, 1) wrap ("repeat") or hold the edge ("clamp"), as GL_REPEAT and
    GL_CLAMP_TO_EDGE do.  The derivatives are the interpolant's own (piecewise linear; on a cell
    edge the cell above is taken), so the float64 reference and the GPU see the same surface."""

    def __init__(self, heights, scale=1.0, wrap="repeat"):
        h = np.asarray(heights, np.float64)
        if h.ndim != 2 or min(h.shape) < 2:
            raise ValueError(f"a height map is an (H, W) array of at least 2 x 2 texels, got shape {h.shape}")
        bad = ~np.isfinite(h)
        if bad.any():
            j, i = np.argwhere(bad)[0]
            raise ValueError(f"the height map holds {int(bad.sum())} NaN or infinite heights (first at row {j}, "
                             f"column {i}): heights must be finite")
        if wrap not in ("repeat", "clamp"):
            raise ValueError(f"wrap must be 'repeat' or 'clamp', got {wrap!r}")
        self.heights, self.scale, self.wrap = h, float(scale), wrap

    @classmethod
    def from_space(cls, space, size=None, scale=1.0):
        """The heights of a 2-D SolidSpace (channel 0) at its own texels, or at the centres of a
        ``size`` grid (needed for a space made from a function); it wraps as the space does."""
        if space.dims != 2:
            raise ValueError(f"a height map comes from a 2-D solid space, got a {space.dims}-D one")
        size = size if size is not None else space.shape
        if size is None:
            raise ValueError("from_space: a space made from a function needs a size")
        points, (w, h) = space.texel_centres(size)
        return cls(space(points)[:, 0].reshape(h, w), scale, space.wrap)

    @classmethod
    def from_function(cls, bump, size):
        """``bump`` (a BumpFunction or a callable d(u, v)) sampled at the centres of size x size
        texels, the way a height texture is baked."""
        w, h = (size, size) if np.isscalar(size) else size
        s, t = np.meshgrid((np.arange(w) + 0.5) / w, (np.arange(h) + 0.5) / h)
        return cls(np.asarray(bump(s.ravel(), t.ravel()), np.float64).reshape(h, w))

    def scaled(self, amplitude):
        """The same texels, heights times ``amplitude`` (the scale multiplied)."""
        return HeightMap(self.heights, self.scale * float(amplitude), self.wrap)

    def __repr__(self):
        h, w = self.heights.shape
        return f"<HeightMap {w} x {h} {self.wrap} scale={self.scale}>"

    def _axis(self, x, n):
        """Texel indices (i0, i1), the weight of i1, and d(weight)/dx along one axis."""
        f = x * n - 0.5
        i0 = np.floor(f).astype(np.int64)
        w = f - i0
        i1 = i0 + 1
        if self.wrap == "repeat":
            return i0 % n, i1 % n, w, np.full_like(w, float(n))
        inside = (f >= 0) & (f <= n - 1)   # GL_CLAMP_TO_EDGE: constant beyond the edge centres
        return np.clip(i0, 0, n - 1), np.clip(i1, 0, n - 1), np.clip(w, 0, 1), np.where(inside, float(n), 0.0)

    def derivatives(self, u, v):
        """(d, d_u, d_v) of the bilinear interpolant, each (N,)."""
        u, v = _uv(u, v)
        rows, cols = self.heights.shape
        i0, i1, wu, su = self._axis(u, cols)
        j0, j1, wv, sv = self._axis(v, rows)
        h = self.heights
        h00, h10, h01, h11 = h[j0, i0], h[j0, i1], h[j1, i0], h[j1, i1]
        bottom, top = h00 + (h10 - h00) * wu, h01 + (h11 - h01) * wu
        d = bottom + (top - bottom) * wv
        d_u = ((h10 - h00) * (1 - wv) + (h11 - h01) * wv) * su
        d_v = (top - bottom) * sv
        return self.scale * d, self.scale * d_u, self.scale * d_v

    def __call__(self, u, v):
        return self.derivatives(u, v)[0]
