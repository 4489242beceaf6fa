"""Primitive assembly: GL 1.x primitives as the independent triangles, lines and points that a core
profile draws, split the way Mesa's draw module splits them and ordered so that GL 1.x's flat-shading
vertex is last in every primitive (the core profile's default provoking vertex).

  quads       (0,1,2) (0,2,3)          smooth, when Mesa's draw module need not clip the quad
              (0,1,3) (1,2,3)          flat (provoking vertex 3 last in both), or when it clips
                                       (its pipeline's decomposition); ``flat`` below selects this
  quad strip  (0,1,3) (0,3,2) per quad when Mesa need not clip (flat: (0,1,3) (2,0,3), the
              provoking vertex 2j+3 last), (2,0,3) (0,1,3) when it clips: the same two
              triangles, drawn in the other order, which shows where a strip folds over itself
  polygon     (i+1, i+2, 0)            provoking vertex 0: a polygon is flat-shaded by its first vertex
  line loop   strip + (n-1, 0)         the closing segment takes vertex 0's colour
"""
import numpy as np

from . import constants as c

TRIANGLE_CLASS, LINE_CLASS, POINT_CLASS = 0, 1, 2

PRIMITIVE_CLASS = {
    c.GL_POINTS: POINT_CLASS, c.GL_LINES: LINE_CLASS, c.GL_LINE_STRIP: LINE_CLASS,
    c.GL_LINE_LOOP: LINE_CLASS, c.GL_TRIANGLES: TRIANGLE_CLASS, c.GL_TRIANGLE_STRIP: TRIANGLE_CLASS,
    c.GL_TRIANGLE_FAN: TRIANGLE_CLASS, c.GL_QUADS: TRIANGLE_CLASS, c.GL_QUAD_STRIP: TRIANGLE_CLASS,
    c.GL_POLYGON: TRIANGLE_CLASS,
}

# Smallest vertex count that draws something, and the size of an independent primitive
# (so that ranges of GL_TRIANGLES, GL_QUADS, GL_LINES and GL_POINTS can be merged).
MIN_VERTICES = {c.GL_POINTS: 1, c.GL_LINES: 2, c.GL_LINE_STRIP: 2, c.GL_LINE_LOOP: 2,
                c.GL_TRIANGLES: 3, c.GL_TRIANGLE_STRIP: 3, c.GL_TRIANGLE_FAN: 3, c.GL_QUADS: 4,
                c.GL_QUAD_STRIP: 4, c.GL_POLYGON: 3}
INDEPENDENT_SIZE = {c.GL_POINTS: 1, c.GL_LINES: 2, c.GL_TRIANGLES: 3, c.GL_QUADS: 4}

_QUAD = np.array([0, 1, 2, 0, 2, 3])
_QUAD_FLAT = np.array([0, 1, 3, 1, 2, 3])
_QUAD_STRIP = np.array([0, 1, 3, 0, 3, 2])
_QUAD_STRIP_FLAT = np.array([0, 1, 3, 2, 0, 3])
_QUAD_STRIP_CLIPPED = np.array([2, 0, 3, 0, 1, 3])


def indices(mode, first, count, flat=False, elements=None, clipped=False):
    """Vertex indices (uint32, flat) of the independent primitives of one range: ``count``
    vertices from ``first``, or -- for glDrawElements -- the vertices ``elements`` lists.
    ``clipped``: per quad (or for all), whether Mesa draws it through its clipping pipeline (see
    the table above)."""
    size = INDEPENDENT_SIZE.get(mode)
    if elements is not None and size and mode != c.GL_QUADS:   # the elements as they are, whole primitives
        return np.asarray(elements, dtype=np.uint32)[:count - count % size]
    local = _cached_local_indices(mode, count, flat, clipped)
    if elements is not None:
        return np.asarray(elements, dtype=np.uint32)[local]
    return local if first == 0 else local + np.uint32(first)   # (the cached array is read-only)


_LOCAL = {}   # (mode, count, flat, clipped) -> uint32 local indices: the same strips come every frame


def _cached_local_indices(mode, count, flat, clipped):
    flags = np.asarray(clipped, dtype=bool)
    if flags.ndim and flags.size and not (flags.all() or not flags.any()):
        return _local_indices(mode, count, flat, clipped).astype(np.uint32)   # mixed per quad
    key = (mode, count, bool(flat), bool(flags.any()))
    local = _LOCAL.get(key)
    if local is None:
        if len(_LOCAL) >= 512:
            _LOCAL.clear()
        local = _LOCAL[key] = _local_indices(mode, count, flat, key[3]).astype(np.uint32)
        local.flags.writeable = False
    return local


def _local_indices(mode, count, flat, clipped=False):
    n = count
    if mode == c.GL_TRIANGLES:
        idx = np.arange(n - n % 3)
    elif mode == c.GL_TRIANGLE_STRIP:
        i = np.arange(n - 2)
        odd = i & 1
        idx = np.stack([i + odd, i + 1 - odd, i + 2], axis=1)
    elif mode == c.GL_TRIANGLE_FAN:
        i = np.arange(n - 2)
        idx = np.stack([np.zeros_like(i), i + 1, i + 2], axis=1)
    elif mode == c.GL_QUADS:
        quads = n // 4
        pattern = np.where(_per_quad(clipped, quads)[:, None] | flat, _QUAD_FLAT, _QUAD)
        idx = (np.arange(quads)[:, None] * 4 + pattern).ravel()
    elif mode == c.GL_QUAD_STRIP:
        quads = (n - 2) // 2
        unclipped = _QUAD_STRIP_FLAT if flat else _QUAD_STRIP
        pattern = np.where(_per_quad(clipped, quads)[:, None], _QUAD_STRIP_CLIPPED, unclipped)
        idx = (np.arange(quads)[:, None] * 2 + pattern).ravel()
    elif mode == c.GL_POLYGON:
        i = np.arange(n - 2)
        idx = np.stack([i + 1, i + 2, np.zeros_like(i)], axis=1)
    elif mode == c.GL_LINES:
        idx = np.arange(n - n % 2)
    elif mode == c.GL_LINE_STRIP:
        i = np.arange(n - 1)
        idx = np.stack([i, i + 1], axis=1)
    elif mode == c.GL_LINE_LOOP:
        i = np.arange(n)
        idx = np.stack([i, (i + 1) % n], axis=1)
    else:  # GL_POINTS
        idx = np.arange(n)
    return idx.ravel()


def runs(ranges):
    """Group consecutive ranges of one primitive class: [(class, [ranges...]), ...] in draw order."""
    out = []
    for rng in ranges:
        cls = PRIMITIVE_CLASS[rng[0]]
        if out and out[-1][0] == cls:
            out[-1][1].append(rng)
        else:
            out.append((cls, [rng]))
    return out


def _per_quad(clipped, quads):
    """``clipped`` (one flag for all, or one per quad) as a flag per quad."""
    flags = np.asarray(clipped, dtype=bool)
    return np.broadcast_to(flags, (quads,)) if flags.ndim == 0 else flags[:quads]


def range_indices(rng, flat=False, clipped=False):
    """indices() of a range [mode, first, count] or [mode, first, count, elements]."""
    return indices(rng[0], rng[1], rng[2], flat, rng[3] if len(rng) > 3 else None, clipped)


def quad_ranges_indices(ranges, clipped, flat):
    """range_indices of each GL_QUADS range [mode, first, count] (``clipped``: its flags, one for
    all its quads), concatenated: built for all ranges at once."""
    firsts = np.array([r[1] for r in ranges], np.int64)
    quads = np.array([r[2] // 4 for r in ranges], np.int64)
    split = np.array([f if type(f) is np.bool_ else f.any() for f in clipped], bool) | bool(flat)
    owner = np.repeat(np.arange(len(ranges)), quads)
    within = np.arange(int(quads.sum())) - np.repeat(np.cumsum(quads) - quads, quads)
    base = firsts[owner] + 4 * within
    pattern = np.where(split[owner][:, None], _QUAD_FLAT, _QUAD)
    return (base[:, None] + pattern).ravel().astype(np.uint32)


def run_indices(ranges, flat=False, clipped=False):
    if len(ranges) == 1:
        return range_indices(ranges[0], flat, clipped)
    return np.concatenate([range_indices(r, flat, clipped) for r in ranges])


def line_restarts(ranges):
    """Per segment of ``run_indices(ranges)``: does the stipple counter restart there?  Every
    segment of GL_LINES, the first segment of each strip or loop."""
    flags = []
    for mode, _first, count, *_ in ranges:
        if mode == c.GL_LINES:
            flags.append(np.ones(count // 2, bool))
        else:
            n = count if mode == c.GL_LINE_LOOP else count - 1
            f = np.zeros(n, bool)
            f[0] = True
            flags.append(f)
    return np.concatenate(flags)
