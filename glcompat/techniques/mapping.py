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

    def intersect(self, origin, direction, accept=None):
        """(points, hit) where the rays origin + t direction (t > 0) first meet the quarter
        (0 <= u <= pi/2) of the cylinder x^2 + y^2 = r^2 at a point ``accept`` takes (default:
        any); hit is False where they miss."""
        o, d = np.asarray(origin, np.float64), np.asarray(direction, np.float64)
        roots = quadratic_roots(d[:, 0] ** 2 + d[:, 1] ** 2, 2 * (o[:, 0] * d[:, 0] + o[:, 1] * d[:, 1]),
                                o[:, 0] ** 2 + o[:, 1] ** 2 - self.r ** 2)
        best = np.full(len(o), np.inf)
        with np.errstate(invalid="ignore"):
            for t in roots.T:   # the nearer root first: it wins where both are on the quarter
                p = o + t[:, None] * d
                u = np.arctan2(p[:, 1], p[:, 0])
                ok = (t > 0) & (u >= 0) & (u <= np.pi / 2) & (t < best)
                if accept is not None:
                    ok &= accept(p)
                best = np.where(ok, t, best)
        hit = np.isfinite(best)
        return o + np.where(hit, best, 0.0)[:, None] * d, hit


def quadratic_roots(a, b, c):
    """The roots (nearer, farther) of a t^2 + b t + c = 0 per row, (n, 2); NaN where there is no real
    root: where a ray o + t d meets a quadric."""
    with np.errstate(invalid="ignore", divide="ignore"):
        root = np.sqrt(b * b - 4 * a * c)
        return np.stack([(-b - root) / (2 * a), (-b + root) / (2 * a)], axis=1)


class Plane(Map):
    """F for a plane: (u, v) -> origin + u e1 + v e2 (e1, e2 independent), and back."""

    def __init__(self, origin, e1, e2):
        self.origin, self.e1, self.e2 = (np.array(v, np.float64).reshape(3) for v in (origin, e1, e2))
        self.normal = np.cross(self.e1, self.e2)
        if not np.linalg.norm(self.normal) > 1e-12 * np.linalg.norm(self.e1) * np.linalg.norm(self.e2):
            raise ValueError(f"Plane: e1 = {self.e1} and e2 = {self.e2} do not span a plane")
        self._basis = np.stack([self.e1, self.e2], axis=1)
        self.name = "Plane"

    def forward(self, uv):
        uv = _columns(uv, 2, "Plane.forward")
        return self.origin + uv @ self._basis.T

    def inverse(self, xyz):
        xyz = _columns(xyz, 3, "Plane.inverse")
        return np.linalg.lstsq(self._basis, (xyz - self.origin).T, rcond=None)[0].T

    def intersect(self, origin, direction, accept=None):
        """(points, hit) where the rays origin + t direction (t > 0) meet the plane at a point
        ``accept`` takes (default: any)."""
        o, d = np.asarray(origin, np.float64), np.asarray(direction, np.float64)
        with np.errstate(invalid="ignore", divide="ignore"):
            t = ((self.origin - o) @ self.normal) / (d @ self.normal)
        hit = np.isfinite(t) & (t > 0)
        points = o + np.where(hit, t, 0.0)[:, None] * d
        if accept is not None:
            hit &= accept(points)
        return points, hit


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


class ScreenMap(Map):
    """M = MVP . F . MP as a map of the texture square onto the window: (s, t) -> (xs, ys).  Its
    inverse is the backward mapping of 9.3.2: the ray through a window point (gluUnProject at depths
    0 and 1) meets the surface F where F^-1 and MP^-1 give (s, t) in the texture square -- the first
    such point: the patch is the image of the square, and a ray may pass its edge to meet it farther
    on -- and NaN where the ray misses the patch."""

    def __init__(self, view_projection, surface, mp):
        if not hasattr(surface, "intersect"):
            raise TypeError(f"ScreenMap needs a surface with intersect (Plane, QuarterCylinder), got {surface.name}")
        if view_projection.inverse is None:
            raise ValueError("ScreenMap: the view projection is not invertible")
        self.view_projection, self.surface, self.mp = view_projection, surface, mp
        self.name = f"ScreenMap({view_projection.name} . {surface.name} . {mp.name})"

    def forward(self, st):
        """Window (xs, ys) of texture points; NaN for points on or behind the eye plane, which have
        none (their clip w is not positive)."""
        xyz = self.surface.forward(self.mp.forward(st))
        vp = self.view_projection
        w = np.concatenate([xyz, np.ones((len(xyz), 1))], axis=1) @ vp.matrix[3]
        window = vp.forward(xyz)[:, :2]
        window[~(w > 0)] = np.nan
        return window

    def inverse(self, xy):
        xy = _columns(xy, 2, "ScreenMap.inverse")
        vp = self.view_projection
        near = vp.inverse(np.concatenate([xy, np.zeros((len(xy), 1))], axis=1))
        far = vp.inverse(np.concatenate([xy, np.ones((len(xy), 1))], axis=1))
        points, hit = self.surface.intersect(near, far - near, accept=self._in_square)
        st = self.mp.inverse(self.surface.inverse(points))
        st[~hit] = np.nan
        return st

    def _in_square(self, points):
        with np.errstate(invalid="ignore"):
            st = self.mp.inverse(self.surface.inverse(points))
            return ((st >= 0.0) & (st <= 1.0)).all(axis=1)


def _pixel_points(size, n):
    """Window coordinates of n x n samples in each pixel of a (width, height) window, shaped
    (height, width, n * n, 2), rows top first (as read_pixels gives images).  One sample is the
    pixel centre; more are jittered stratified (one uniform sample in each of n x n strata, seeded
    by n): a regular grid would alias with a regular texture -- where a pixel covers a whole
    checkerboard, every grid point can fall on squares of one colour and the average converges to
    0 or 1 instead of the mean."""
    w, h = size
    base = np.arange(n)
    jitter = 0.5 if n == 1 else np.random.default_rng(n).random((h, w, n * n, 2))
    ox, oy = (np.stack(np.meshgrid(base, base), axis=-1).reshape(-1, 2)[None, None] + jitter).transpose(3, 0, 1, 2) / n
    xs = np.arange(w)[None, :, None] + ox
    ys = (h - 1 - np.arange(h))[:, None, None] + oy
    xs, ys = np.broadcast_arrays(xs, ys)
    return np.stack([xs, ys], axis=-1)


def _sampled(texture, M, size, n):
    """(mean texture value over each pixel's n x n samples that hit, share of samples that hit)."""
    points = _pixel_points(size, n)
    st = M.inverse(points.reshape(-1, 2))
    hit = np.isfinite(st).all(axis=1)
    values = np.zeros((len(st), texture.channels))
    if hit.any():
        values[hit] = texture(st[hit])
    h, w = size[1], size[0]
    values = values.reshape(h, w, n * n, -1)
    hits = hit.reshape(h, w, n * n)
    count = hits.sum(axis=2)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(count[..., None] > 0, values.sum(axis=2) / count[..., None], 0.0)
    return mean, count / (n * n)


def backward_map(texture, M, size, filter="point", tolerance=1.0 / 1024, max_samples=32):
    """Backward texture mapping (9.3.2) of the solid space ``texture`` through the ScreenMap ``M`` into
    a (width, height) window: the (H, W, C) image (top row first) and each pixel's coverage.

    ``"point"``: the texture at the inverse image of each pixel centre -- the aliasing of Figure 9.2.
    ``"area"``: the average of the texture over the pixel's inverse-mapped footprint, by n x n
    jittered stratified samples per pixel, n doubling from 2 until no pixel changes by more than ``tolerance``
    (or n reaches ``max_samples``).  The GL filters draw through the GL layer: see ``gl_map``."""
    if filter == "point":
        return _sampled(texture, M, size, 1)
    if filter != "area":
        raise ValueError(f"backward_map: filter must be 'point' or 'area' (the GL filters: gl_map), got {filter!r}")
    n = 2
    image, coverage = _sampled(texture, M, size, n)
    while n < max_samples:
        n *= 2
        finer, coverage = _sampled(texture, M, size, n)
        change = np.abs(finer - image).max(initial=0.0)
        image = finer
        if change <= tolerance:
            break
    return image, coverage


GL_FILTERS = ("nearest", "linear", "mipmap", "anisotropic")


def gl_map(texture, M, size, filter="linear", texels=256, grid=64):
    """The GPU path of backward mapping: the surface of ``M`` drawn through glcompat's GL layer as a
    (grid x grid) mesh with texture coordinates (s, t), the texture uploaded at ``texels`` per side
    and filtered by GL (``"nearest"``, ``"linear"``, ``"mipmap"``: GL_LINEAR_MIPMAP_LINEAR over
    gluBuild2DMipmaps' chain; ``"anisotropic"``: the same chain at the context's greatest
    GL_TEXTURE_MAX_ANISOTROPY, where the context has the extension).  Needs a current glcompat context of at least ``size``; returns the
    (H, W, C) image as floats, top row first, and the coverage (1 where the surface was drawn)."""
    from glcompat import gl, glu
    import glcompat

    if filter not in GL_FILTERS:
        raise ValueError(f"gl_map: filter must be one of {GL_FILTERS}, got {filter!r}")
    ctx = glcompat.current_context()
    if filter == "anisotropic" and b"texture_filter_anisotropic" not in gl.glGetString(gl.GL_EXTENSIONS):
        raise ValueError("gl_map: this context has no anisotropic filtering "
                         "(GL_EXT_texture_filter_anisotropic); use 'mipmap'")
    vp = M.view_projection
    gl.glViewport(*(int(v) for v in vp.viewport))
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadMatrixd(vp.projection.T)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadMatrixd(vp.modelview.T)
    name = _upload_for(texture, texels, filter, gl, glu)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    s = np.linspace(0.0, 1.0, grid + 1)
    for i in range(grid):
        st = np.array([(a, b) for a in (s[i], s[i + 1]) for b in s]).reshape(2, -1, 2)
        xyz = [M.surface.forward(M.mp.forward(row)) for row in st]
        gl.glBegin(gl.GL_QUAD_STRIP)
        for k in range(grid + 1):
            for j in (0, 1):
                gl.glTexCoord2f(*st[j, k])
                gl.glVertex3f(*xyz[j][k])
        gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glDeleteTextures([name])
    w, h = size
    image = ctx.read_pixels()[ctx.height - h:, :w].astype(np.float64) / 255.0
    return image[..., : texture.channels], (image[..., 3] > 0).astype(np.float64)


def _upload_for(texture, texels, filter, gl, glu):
    if texture.dims != 2:
        raise ValueError("gl_map maps 2-D solid spaces")
    if filter not in ("mipmap", "anisotropic"):
        name = texture.to_texture(texels)
        mode = gl.GL_NEAREST if filter == "nearest" else gl.GL_LINEAR
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, mode)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, mode)
        return name
    points, sizes = texture.texel_centres(texels)
    values = np.round(np.clip(texture(points), 0, 1) * 255).astype(np.uint8).reshape(texels, texels, -1)
    fmt = {1: gl.GL_LUMINANCE, 2: gl.GL_LUMINANCE_ALPHA, 3: gl.GL_RGB, 4: gl.GL_RGBA}[texture.channels]
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, fmt, texels, texels, fmt, gl.GL_UNSIGNED_BYTE, values)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    if filter == "anisotropic":
        gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_ANISOTROPY,
                           gl.glGetFloatv(gl.GL_MAX_TEXTURE_MAX_ANISOTROPY))
    wrap = gl.GL_REPEAT if texture.wrap == "repeat" else gl.GL_CLAMP_TO_EDGE
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, wrap)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, wrap)
    return name


def _clip_polygon(poly, x0, y0, x1, y1):
    """Sutherland-Hodgman: the part of the polygon ``poly`` (k, 2) inside [x0, x1] x [y0, y1]."""
    for axis, bound, keep_above in ((0, x0, True), (0, x1, False), (1, y0, True), (1, y1, False)):
        if len(poly) == 0:
            return poly
        inside = poly[:, axis] >= bound if keep_above else poly[:, axis] <= bound
        out = []
        for k in range(len(poly)):
            a, b = poly[k - 1], poly[k]
            ina, inb = inside[k - 1], inside[k]
            if ina != inb:
                t = (bound - a[axis]) / (b[axis] - a[axis])
                out.append(a + t * (b - a))
            if inb:
                out.append(b)
        poly = np.array(out).reshape(-1, 2)
    return poly


def _area(poly):
    if len(poly) < 3:
        return 0.0
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def _texel_outline(M, s0, s1, t0, t1, tolerance, max_pieces=16):
    """The window-space outline of the texel rectangle [s0, s1] x [t0, t1] under M: each edge cut
    into n pieces, n doubling until every piece's mapped midpoint lies within ``tolerance`` pixels
    of its chord (or n reaches max_pieces)."""
    n = 1
    while True:
        u = np.linspace(0.0, 1.0, 2 * n + 1)          # the ends and the midpoints of n pieces
        edges = [np.stack([s0 + (s1 - s0) * u, np.full_like(u, t0)], 1),
                 np.stack([np.full_like(u, s1), t0 + (t1 - t0) * u], 1),
                 np.stack([s1 - (s1 - s0) * u, np.full_like(u, t1)], 1),
                 np.stack([np.full_like(u, s0), t1 - (t1 - t0) * u], 1)]
        mapped = M.forward(np.concatenate(edges))
        pts = mapped.reshape(4, 2 * n + 1, 2)
        chord_mid = 0.5 * (pts[:, 0:-1:2] + pts[:, 2::2])
        deviation = np.linalg.norm(pts[:, 1::2] - chord_mid, axis=2).max()
        if deviation <= tolerance or n >= max_pieces:
            return pts[:, 0:-1:2].reshape(-1, 2)   # each edge's piece starts: a closed polygon
        n *= 2


def forward_map(texture, M, size, texels=64, tolerance=0.05):
    """Forward texture mapping (9.3.1): each texel of ``texture`` (sampled at its centre on a grid of
    ``texels`` per side) is splatted through the map ``M`` ((s, t) -> window) into the pixels of a
    (width, height) window it covers, with the exact fractional area of coverage (the texel's image,
    a quad with curved edges flattened to ``tolerance`` pixels, clipped against each pixel).
    Returns the (H, W, C) image -- each pixel the area-weighted mean of the texels on it -- and the
    coverage (the area covered, 1 for a pixel covered once), rows top first."""
    w, h = size
    n = int(texels)
    points, _ = texture.texel_centres(n)
    values = texture(points)
    total = np.zeros((h, w, texture.channels))
    coverage = np.zeros((h, w))
    for k, value in enumerate(values):
        i, j = k % n, k // n
        poly = _texel_outline(M, i / n, (i + 1) / n, j / n, (j + 1) / n, tolerance)
        if not np.isfinite(poly).all():
            continue   # a texel behind the eye has no image
        lo = np.maximum(np.floor(poly.min(axis=0)).astype(int), 0)
        hi = np.minimum(np.ceil(poly.max(axis=0)).astype(int), (w, h))
        for px in range(lo[0], hi[0]):
            for py in range(lo[1], hi[1]):
                a = _area(_clip_polygon(poly, px, py, px + 1, py + 1))
                if a > 0:
                    row = h - 1 - py
                    total[row, px] += a * value
                    coverage[row, px] += a
    with np.errstate(invalid="ignore", divide="ignore"):
        image = np.where(coverage[..., None] > 0, total / coverage[..., None], 0.0)
    return image, coverage
