"""How Mesa's display lists draw the primitives they were compiled from.

Mesa's compile (vbo_save) keeps a list's primitives between two state calls as one vertex list and
draws it as merged primitives, which glCallList shows: consecutive primitives of one independent
mode (GL_LINES, GL_TRIANGLES, GL_QUADS) become one, with no vertex of an incomplete primitive
dropped -- a glBegin(GL_TRIANGLES) of 4 vertices followed by one of 3 draws the triangles (0 1 2)
and (3 0' 1'), where immediate mode draws (0 1 2) and (0' 1' 2') --; and a GL_LINE_STRIP next to
another strip or to GL_LINES becomes GL_LINES, segment by segment, so that line stipple starts
again at every segment.  A vertex list ends where the vertex format grows: an attribute that no
vertex of it had so far (a colour first given after vertices without one) starts another, so
nothing merges across it.  GL_COMPILE_AND_EXECUTE's own execution is immediate mode in Mesa, which
merges nothing of this kind (glcompat's immediate mode keeps the ranges as they are).

Primitives too short for their mode are dropped when they end, in glcompat; Mesa pads them with
copies of their last vertex into one degenerate primitive, which draws nothing and shifts nothing.
"""
import numpy as np

from . import constants as c

_MERGED = (c.GL_LINES, c.GL_TRIANGLES, c.GL_QUADS)   # (GL_POINTS merge too, with no visible effect)
_BLOCKS = [(4, 8), (8, 11), (11, 12)]                 # colour, normal, fog coordinate; then the units'


def called_ranges(vertices, ranges):
    """The ranges ([mode, first, count(, elements)]) a glCallList of a list compiled from
    ``ranges`` over ``vertices`` (NaN where the list left a value unset) draws, as Mesa merged them;
    ``ranges`` itself where nothing merges."""
    if len(ranges) < 2:
        return ranges
    starts = _vertex_list_starts(vertices, ranges)
    out = []
    for i, rng in enumerate(ranges):
        joins = bool(out) and i not in starts
        following = ranges[i + 1][0] if i + 1 < len(ranges) and i + 1 not in starts else None
        if rng[0] == c.GL_LINE_STRIP and ((joins and out[-1][0] == c.GL_LINES)
                                          or following in (c.GL_LINE_STRIP, c.GL_LINES)):
            rng = _strip_as_lines(rng)
        if joins and rng[0] == out[-1][0] and rng[0] in _MERGED:
            out[-1] = _joined(out[-1], rng)
        else:
            out.append(rng)
    return out if len(out) != len(ranges) or any(a is not b for a, b in zip(out, ranges)) else ranges


def _vertex_list_starts(vertices, ranges):
    """The indices of the ranges that start a vertex list of their own: where some attribute block
    is set in a range's vertices and in none of the vertex list's so far."""
    blocks = _BLOCKS + [(12 + 4 * i, 16 + 4 * i) for i in range((vertices.shape[1] - 12) // 4)]
    starts, seen = set(), None
    for i, rng in enumerate(ranges):
        rows = vertices[_sequence(rng)]
        given = frozenset(a for a, _ in blocks if len(rows) and not np.isnan(rows[:, a]).all())
        if seen is not None and not given <= seen:
            starts.add(i)
            seen = given
        else:
            seen = given if seen is None else seen | given
    return starts


def _sequence(rng):
    """The vertices of a range in order (its elements, or first .. first + count - 1)."""
    if len(rng) > 3:
        return np.asarray(rng[3], np.int64)[: rng[2]]
    return np.arange(rng[1], rng[1] + rng[2])


def _strip_as_lines(rng):
    seq = _sequence(rng)
    pairs = np.repeat(seq, 2)[1:-1] if len(seq) >= 2 else seq[:0]
    return [c.GL_LINES, 0, len(pairs), pairs.astype(np.uint32)]


def _joined(a, b):
    """One range of a's vertices then b's, none dropped (a's incomplete primitive takes b's first)."""
    if len(a) == 3 and len(b) == 3 and a[1] + a[2] == b[1]:
        return [a[0], a[1], a[2] + b[2]]
    seq = np.concatenate([_sequence(a), _sequence(b)]).astype(np.uint32)
    return [a[0], 0, len(seq), seq]

