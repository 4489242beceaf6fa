"""The mapping compositions of section 9.2 (Figure 9.1, Examples 9.1 and 9.2), in float64.

A texture map is M = MVP . MT with MT = F . MP: MP takes texture coordinates (s, t) to a surface's
parameters (u, v), F takes those to object coordinates (x, y, z), MVP takes object coordinates to the
screen.  Each map here has ``forward`` and ``inverse`` over (N, k) arrays; ``compose(MVP, F, MP)``
is applied right to left, as the chapter writes it, and its inverse is the inverses in reverse order.

    M = compose(ViewProjection(modelview, projection, viewport), QuarterCylinder(1.0, 2.0), QuarterCylinder.MP)
    screen = M.forward(st)            # (N, 2) texture coordinates -> (N, 3) window coordinates
    st_again = M.inverse(screen)
"""
import math

import numpy as np


class Map:
    """A map of (N, k) points; ``inverse`` is None when it has none."""
    name = "map"

    def forward(self, x):
        raise NotImplementedError

    inverse = None

    def __call__(self, x):
        return self.forward(x)


def _columns(x, k, what):
    a = np.asarray(x, dtype=np.float64)
    if a.ndim == 1 and a.size == k:
        a = a[None]
    if a.ndim != 2 or a.shape[1] != k:
        raise ValueError(f"{what} takes an (N, {k}) array, got shape {a.shape}")
    return a


class Composition(Map):
    """maps[0] . maps[1] . ... : the last is applied first."""

    def __init__(self, maps):
        self.maps = tuple(maps)
        self.name = " . ".join(m.name for m in self.maps)

    def forward(self, x):
        for m in reversed(self.maps):
            x = m.forward(x)
        return x

    def inverse(self, y):
        for m in self.maps:
            if m.inverse is None:
                raise ValueError(f"{self.name} has no inverse: {m.name} is not invertible")
            y = m.inverse(y)
        return y


def compose(*maps):
    """M = compose(A, B, C): M(x) = A(B(C(x))), and M.inverse(y) = C^-1(B^-1(A^-1(y)))."""
    if not maps or not all(isinstance(m, Map) for m in maps):
        raise TypeError("compose takes one or more glcompat.techniques.mapping maps")
    return Composition(maps)


class LinearMP(Map):
    """Examples 9.1.1: u = a s + b t + c, v = d s + e t + f, invertible where ae != bd."""

    def __init__(self, a, b, c, d, e, f):
        self.coefficients = tuple(float(k) for k in (a, b, c, d, e, f))
        if not all(math.isfinite(k) for k in self.coefficients):
            raise ValueError(f"LinearMP coefficients must be finite, got {self.coefficients}")
        a, b, c, d, e, f = self.coefficients
        self.determinant = a * e - b * d
        scale = max(abs(a), abs(b)) * max(abs(d), abs(e))
        # ae - bd at the rounding error of the products: the inverse would only amplify noise
        if scale == 0.0 or abs(self.determinant) <= 64 * np.finfo(float).eps * scale:
            raise ValueError(f"LinearMP is not invertible: ae - bd = {self.determinant!r} "
                             f"(a={a}, b={b}, d={d}, e={e})")
        self.name = "LinearMP"

    def forward(self, st):
        st = _columns(st, 2, "LinearMP.forward")
        a, b, c, d, e, f = self.coefficients
        s, t = st[:, 0], st[:, 1]
        return np.stack([a * s + b * t + c, d * s + e * t + f], axis=1)

    def inverse(self, uv):
        uv = _columns(uv, 2, "LinearMP.inverse")
        a, b, c, d, e, f = self.coefficients
        u, v = uv[:, 0] - c, uv[:, 1] - f
        return np.stack([(e * u - b * v) / self.determinant, (a * v - d * u) / self.determinant], axis=1)


def PatchMP(s_range, t_range, u_range, v_range):
    """Examples 9.1.2 (Figure 9.3): the texture rectangle's corners (smin, tmin), (smax, tmax) onto
    the patch's (umin, vmin), (umax, vmax): u = umin + (s - smin) / (smax - smin) (umax - umin), and
    v likewise."""
    (s0, s1), (t0, t1), (u0, u1), (v0, v1) = (tuple(map(float, r)) for r in (s_range, t_range, u_range, v_range))
    if s1 == s0 or t1 == t0:
        raise ValueError(f"PatchMP: the texture rectangle is degenerate (s {s0}..{s1}, t {t0}..{t1})")
    ku, kv = (u1 - u0) / (s1 - s0), (v1 - v0) / (t1 - t0)
    m = LinearMP(ku, 0.0, u0 - ku * s0, 0.0, kv, v0 - kv * t0)
    m.name = "PatchMP"
    return m


class QuarterCylinder(Map):
    """Example 9.2's F: a quarter of a cylinder of radius r, x = r cos u, y = r sin u, z = v / h for
    0 <= u <= pi/2, as printed (so v = z h), with the inverse u = atan2(y, x), v = z h.  The chapter
    prints u = tan^-1(y / x), which loses the quadrant (and divides by zero at x = 0): atan2 keeps
    both.  ``QuarterCylinder.MP`` is the example's MP, u = s pi/2, v = t (s = 2u/pi, t = v)."""

    def __init__(self, r, h):
        self.r, self.h = float(r), float(h)
        if not (self.r > 0 and self.h > 0 and math.isfinite(self.r) and math.isfinite(self.h)):
            raise ValueError(f"QuarterCylinder needs a finite r > 0 and h > 0, got r={r!r}, h={h!r}")
        self.name = f"QuarterCylinder(r={self.r:g}, h={self.h:g})"

    def forward(self, uv):
        uv = _columns(uv, 2, "QuarterCylinder.forward")
        u, v = uv[:, 0], uv[:, 1]
        return np.stack([self.r * np.cos(u), self.r * np.sin(u), v / self.h], axis=1)

    def inverse(self, xyz):
        xyz = _columns(xyz, 3, "QuarterCylinder.inverse")
        return np.stack([np.arctan2(xyz[:, 1], xyz[:, 0]), xyz[:, 2] * self.h], axis=1)


QuarterCylinder.MP = LinearMP(math.pi / 2, 0.0, 0.0, 0.0, 1.0, 0.0)
QuarterCylinder.MP.name = "QuarterCylinder.MP"


class ViewProjection(Map):
    """MVP: object coordinates (x, y, z) to window coordinates (xs, ys, depth), and back, with the
    arithmetic of gluProject and gluUnProject (float64; the window depth in [0, 1])."""

    def __init__(self, modelview, projection, viewport):
        self.modelview = np.array(modelview, dtype=np.float64).reshape(4, 4)
        self.projection = np.array(projection, dtype=np.float64).reshape(4, 4)
        self.viewport = tuple(float(x) for x in viewport)
        if len(self.viewport) != 4 or self.viewport[2] <= 0 or self.viewport[3] <= 0:
            raise ValueError(f"viewport must be (x, y, width > 0, height > 0), got {viewport!r}")
        self.matrix = self.projection @ self.modelview
        try:
            self._inverse_matrix = np.linalg.inv(self.matrix)
        except np.linalg.LinAlgError:
            self._inverse_matrix = None
        if self._inverse_matrix is None or not np.isfinite(self._inverse_matrix).all():
            self._inverse_matrix = None
            self.inverse = None
        self.name = "ViewProjection"

    @classmethod
    def current(cls):
        """The current context's modelview, projection and viewport (as glGet returns them)."""
        from glcompat import gl

        return cls(np.asarray(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)).T,
                   np.asarray(gl.glGetDoublev(gl.GL_PROJECTION_MATRIX)).T, gl.glGetIntegerv(gl.GL_VIEWPORT))

    def forward(self, xyz):
        xyz = _columns(xyz, 3, "ViewProjection.forward")
        clip = np.concatenate([xyz, np.ones((len(xyz), 1))], axis=1) @ self.matrix.T
        with np.errstate(divide="ignore", invalid="ignore"):
            ndc = clip[:, :3] / clip[:, 3:4]   # w = 0 (on the eye plane): no window point, inf/NaN
        x, y, w, h = self.viewport
        return np.stack([x + (ndc[:, 0] + 1) * w / 2, y + (ndc[:, 1] + 1) * h / 2, (ndc[:, 2] + 1) / 2], axis=1)

    def inverse(self, window):
        window = _columns(window, 3, "ViewProjection.inverse")
        x, y, w, h = self.viewport
        ndc = np.stack([(window[:, 0] - x) / w * 2 - 1, (window[:, 1] - y) / h * 2 - 1, window[:, 2] * 2 - 1,
                        np.ones(len(window))], axis=1)
        obj = ndc @ self._inverse_matrix.T
        with np.errstate(divide="ignore", invalid="ignore"):
            return obj[:, :3] / obj[:, 3:4]
