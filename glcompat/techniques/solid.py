"""Solid spaces (section 9.1, Definition 9.1): functions from the unit square or cube, optionally with
time as one more dimension, to R^n -- the texture a mapping carries onto an object.

    wood = SolidSpace.from_function(lambda p: np.sin(40 * np.hypot(p[:, 0] - 0.5, p[:, 1] - 0.5))[:, None] * 0.5 + 0.5,
                                    dims=3, channels=1)
    values = wood(points)            # (N, 3) -> (N, 1), float64
    name = wood.to_texture(64)       # a glcompat 3-D texture of 64^3 texels

Coordinates are in GL's order -- s along an image's width, t along its height, r along a volume's
depth (the chapter writes S(r, s, t)) -- then time.  A space made from an array samples it as GL
samples a texture: texel i covers [i/size, (i+1)/size), its value sits at the centre, ``"nearest"``
takes the texel a coordinate falls in and ``"linear"`` interpolates between the centres; outside
[0, 1) ``"repeat"`` wraps and ``"clamp"`` holds the edge texels (GL_CLAMP_TO_EDGE).
"""
import numpy as np

SAMPLINGS = ("nearest", "linear")
WRAPS = ("repeat", "clamp")


class SolidSpace:
    """S: (0, 1)^m (x time) -> R^n, evaluated on (N, m) or (N, m + 1) float arrays (Definition 9.1)."""

    def __init__(self, evaluate, dims, channels, timed=False, sampling=None, wrap="repeat", shape=None):
        if dims not in (2, 3):
            raise ValueError(f"a solid space has 2 or 3 dimensions (Definition 9.1), got dims={dims!r}")
        if sampling is not None and sampling not in SAMPLINGS:
            raise ValueError(f"sampling must be one of {SAMPLINGS}, got {sampling!r}")
        if wrap not in WRAPS:
            raise ValueError(f"wrap must be one of {WRAPS}, got {wrap!r}")
        self._evaluate = evaluate
        self.dims, self.channels, self.timed = dims, int(channels), timed
        self.sampling, self.wrap = sampling, wrap
        self.shape = shape        # the texel grid (width, height[, depth]) of an array, else None

    # --- construction ------------------------------------------------------------------------------

    @classmethod
    def from_array(cls, array, dims=None, sampling="linear", wrap="repeat", timed=False):
        """A space sampled from texels or voxels: (H, W[, C]) for dims=2, (D, H, W[, C]) for dims=3,
        with a leading time axis when ``timed`` (interpolated linearly between samples, clamped at
        the ends).  A 3-axis array is an (H, W, C) image or a (D, H, W) volume: say which with dims."""
        a = np.asarray(array, dtype=np.float64)
        lead = 1 if timed else 0
        spatial = a.ndim - lead
        if dims is None:
            if spatial == 3:
                raise ValueError(f"an array of shape {a.shape} is an image with channels or a volume: "
                                 "pass dims=2 or dims=3")
            dims = {2: 2, 4: 3}.get(spatial)
        if dims not in (2, 3) or spatial not in (dims, dims + 1):
            raise ValueError(f"from_array(dims={dims}, timed={timed}) needs {'(T, ' if timed else '('}"
                             f"{'H, W' if dims == 2 else 'D, H, W'}[, C]) texels, got shape {a.shape}")
        if spatial == dims:
            a = a[..., None]
        if not np.isfinite(a).all():
            raise ValueError("from_array: the texels hold NaN or infinite values")
        if min(a.shape[:-1]) < 1:
            raise ValueError(f"from_array: an empty texel grid, shape {a.shape}")
        grid = a.shape[lead:-1][::-1]   # (width, height[, depth]): the order of the coordinates
        space = cls(None, dims, a.shape[-1], timed, sampling, wrap, grid)
        space._texels = a
        space._evaluate = space._sample
        return space

    @classmethod
    def from_function(cls, f, dims=3, channels=1, timed=False):
        """A space defined by a vectorized Python function of an (N, m[+1]) array returning (N, n)
        (or (N,) for one channel)."""
        if not callable(f):
            raise TypeError(f"from_function needs a callable, got {type(f).__name__}")
        return cls(f, dims, channels, timed)

    # --- evaluation --------------------------------------------------------------------------------

    @property
    def arity(self):
        """Columns a point has: the spatial dimensions, plus time for a timed space."""
        return self.dims + (1 if self.timed else 0)

    def __call__(self, points):
        p = np.asarray(points, dtype=np.float64)
        if p.ndim == 1 and p.size == self.arity:
            p = p[None]
        if p.ndim != 2 or p.shape[1] != self.arity:
            raise ValueError(f"points must be an (N, {self.arity}) array for this "
                             f"{self.dims}-D{' timed' if self.timed else ''} space, got shape {p.shape}")
        if np.isnan(p).any():
            raise ValueError(f"points hold NaN coordinates (row {int(np.isnan(p).any(axis=1).argmax())})")
        out = np.asarray(self._evaluate(p), dtype=np.float64)
        if out.ndim == 1:
            out = out[:, None]
        if out.shape != (len(p), self.channels):
            raise ValueError(f"the space's function returned shape {out.shape}, expected ({len(p)}, {self.channels})")
        return out

    def _wrapped(self, x):
        return x - np.floor(x) if self.wrap == "repeat" else np.clip(x, 0.0, 1.0)

    def _sample(self, p):
        """GL's sampling of the texel grid at the points (float64): per axis the texel index (nearest)
        or the two neighbouring centres and the weight between them (linear), wrapped."""
        a = self._texels
        spatial = p[:, : self.dims]
        axes = []
        for k, size in enumerate(self.shape):   # k-th coordinate runs along the k-th grid size
            x = self._wrapped(spatial[:, k]) * size
            if self.sampling == "nearest":
                i = np.minimum(np.floor(x).astype(np.int64), size - 1)
                axes.append([(i, np.ones(len(p)))])
            else:
                x = x - 0.5
                i0 = np.floor(x).astype(np.int64)
                w = x - i0
                axes.append([(self._index(i0, size), 1.0 - w), (self._index(i0 + 1, size), w)])
        if self.timed:
            axes.append(self._time_axis(p[:, -1], a.shape[0]))
        out = np.zeros((len(p), self.channels))
        for combo in np.ndindex(*(len(ax) for ax in axes)):
            weight = np.ones(len(p))
            index = []
            for ax, j in zip(axes, combo):
                i, w = ax[j]
                weight = weight * w
                index.append(i)
            spatial_index = index[: self.dims][::-1]        # arrays are (..., H, W): reversed order
            lead = (index[self.dims],) if self.timed else ()
            out += weight[:, None] * a[lead + tuple(spatial_index)]
        return out

    def _index(self, i, size):
        return np.mod(i, size) if self.wrap == "repeat" else np.clip(i, 0, size - 1)

    @staticmethod
    def _time_axis(t, samples):
        """Linear interpolation between the time samples at t = 0, 1/(T-1), ..., 1, held at the ends."""
        if samples == 1:
            return [(np.zeros(len(t), np.int64), np.ones(len(t)))]
        x = np.clip(t, 0.0, 1.0) * (samples - 1)
        i0 = np.minimum(np.floor(x).astype(np.int64), samples - 2)
        w = x - i0
        return [(i0, 1.0 - w), (i0 + 1, w)]

    # --- the GPU path --------------------------------------------------------------------------------

    def texel_centres(self, size):
        """The (N, dims) coordinates of the centres of a grid of ``size`` texels per axis (an int, or
        one per axis in coordinate order), rows in the order glTexImage takes them."""
        sizes = (size,) * self.dims if np.isscalar(size) else tuple(size)
        if len(sizes) != self.dims or min(sizes) < 1:
            raise ValueError(f"size must be a positive int or {self.dims} of them, got {size!r}")
        axes = [(np.arange(n) + 0.5) / n for n in sizes]
        grid = np.meshgrid(*axes[::-1], indexing="ij")[::-1]   # the last coordinate varies slowest
        return np.stack([g.ravel() for g in grid], axis=1), sizes

    def to_texture(self, size=None, time=0.0, bits=8, scale=1.0):
        """Upload the space, evaluated at the texel centres of a ``size`` grid (default: an array's
        own), as a glcompat 2-D or 3-D texture of the current context (glTexImage2D / glTexImage3D
        through the public GL namespace); returns its name.  Values are divided by ``scale``, clamped
        to [0, 1] and kept at 8 bits as GL keeps GL_LUMINANCE / GL_LUMINANCE_ALPHA / GL_RGB / GL_RGBA
        (1-4 channels), or with ``bits=16`` at 16 (GL_LUMINANCE16 ... GL_RGBA16, from
        GL_UNSIGNED_SHORT texels)."""
        from glcompat import gl

        if self.channels not in (1, 2, 3, 4):
            raise ValueError(f"a texture holds 1 to 4 channels, this space has {self.channels}")
        if size is None:
            if self.shape is None:
                raise ValueError("to_texture: a space made from a function needs a size")
            size = self.shape
        points, sizes = self.texel_centres(size)
        if self.timed:
            points = np.concatenate([points, np.full((len(points), 1), float(time))], axis=1)
        if bits not in (8, 16):
            raise ValueError(f"to_texture keeps 8 or 16 bits a component, got bits={bits!r}")
        if not (np.isfinite(scale) and scale > 0):
            raise ValueError(f"to_texture: scale must be finite and > 0, got {scale!r}")
        values = self(points).reshape(tuple(sizes[::-1]) + (self.channels,)) / scale
        top, dtype, gl_type = (255.0, np.uint8, gl.GL_UNSIGNED_BYTE) if bits == 8 else \
            (65535.0, np.uint16, gl.GL_UNSIGNED_SHORT)
        texels = np.round(np.clip(values, 0.0, 1.0) * top).astype(dtype)
        fmt = {1: gl.GL_LUMINANCE, 2: gl.GL_LUMINANCE_ALPHA, 3: gl.GL_RGB, 4: gl.GL_RGBA}[self.channels]
        internal = fmt if bits == 8 else {1: gl.GL_LUMINANCE16, 2: gl.GL_LUMINANCE16_ALPHA16, 3: gl.GL_RGB16,
                                          4: gl.GL_RGBA16}[self.channels]
        target = gl.GL_TEXTURE_2D if self.dims == 2 else gl.GL_TEXTURE_3D
        name = gl.glGenTextures(1)
        gl.glBindTexture(target, name)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        if self.dims == 2:
            gl.glTexImage2D(target, 0, internal, sizes[0], sizes[1], 0, fmt, gl_type, texels)
        else:
            gl.glTexImage3D(target, 0, internal, sizes[0], sizes[1], sizes[2], 0, fmt, gl_type, texels)
        gl_filter = gl.GL_NEAREST if self.sampling == "nearest" else gl.GL_LINEAR
        gl_wrap = gl.GL_REPEAT if self.wrap == "repeat" else gl.GL_CLAMP_TO_EDGE
        gl.glTexParameteri(target, gl.GL_TEXTURE_MIN_FILTER, gl_filter)
        gl.glTexParameteri(target, gl.GL_TEXTURE_MAG_FILTER, gl_filter)
        for pname in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T, gl.GL_TEXTURE_WRAP_R):
            gl.glTexParameteri(target, pname, gl_wrap)
        return name

    def __repr__(self):
        kind = f"array {self.shape} {self.sampling}/{self.wrap}" if self.shape else "function"
        return f"<SolidSpace {self.dims}-D{' timed' if self.timed else ''} -> R^{self.channels}, {kind}>"
