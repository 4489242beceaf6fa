"""How Mesa's display lists draw the primitives they were compiled from.

Mesa's compile (vbo_save) keeps the primitives between two list commands as one vertex list and
draws it as merged primitives, which glCallList shows: consecutive primitives of one independent
mode (GL_LINES, GL_TRIANGLES, GL_QUADS) become one, with no vertex of an incomplete primitive
dropped -- a glBegin(GL_TRIANGLES) of 4 vertices followed by one of 3 draws the triangles (0 1 2)
and (3 0' 1'), where immediate mode draws (0 1 2) and (0' 1' 2') --; and a GL_LINE_STRIP next to
another strip or to GL_LINES becomes GL_LINES, segment by segment, so that line stipple starts
again at every segment.  Where its vertex lists start is the compile's business (glapi.lists
DisplayList.vertex_format: a list command, a vertex call outside glBegin/glEnd, a growing vertex
format).  GL_COMPILE_AND_EXECUTE's own execution is immediate mode in Mesa, which merges nothing
of this kind.

Not modelled: a primitive too short for its mode, which glcompat drops at glEnd and Mesa sometimes
keeps, padded with copies of its last vertex (between two others it shifts the next one; after a
complete one it does not: the rule was not pinned down); a glDrawArrays or glDrawElements compiled
into a list, which joins the vertex list of the primitives around it in Mesa (glcompat keeps it as
geometry of its own); triangle strips joined by degenerate triangles (their edges show in GL_LINE
polygon mode); a redundant glMaterial, which Mesa's compile drops (glcompat records it, ending the
vertex list).
"""
import numpy as np

from . import constants as c

_MERGED = (c.GL_LINES, c.GL_TRIANGLES, c.GL_QUADS)   # (GL_POINTS merge too, with no visible effect)


def called_ranges(ranges, cuts=()):
    """The ranges ([mode, first, count(, elements)]) a glCallList of the list's ``ranges`` draws,
    as Mesa merged them, with new vertex lists starting at the vertices ``cuts``; ``ranges`` itself
    where nothing merges."""
    if len(ranges) < 2:
        return ranges
    ranges = _split(ranges, cuts)
    groups = []   # [ranges drawn as one] in order
    for i, rng in enumerate(ranges):
        joins = bool(groups) and rng[1] not in cuts
        following = ranges[i + 1][0] if i + 1 < len(ranges) and ranges[i + 1][1] not in cuts else None
        if rng[0] == c.GL_LINE_STRIP and ((joins and groups[-1][0][0] == c.GL_LINES)
                                          or following in (c.GL_LINE_STRIP, c.GL_LINES)):
            rng = _strip_as_lines(rng)
        if joins and rng[0] == groups[-1][0][0] and rng[0] in _MERGED:
            groups[-1].append(rng)
        else:
            groups.append([rng])
    out = [group[0] if len(group) == 1 else _joined(group) for group in groups]
    unchanged = len(out) == len(ranges) and all(a is b for a, b in zip(out, ranges))
    return ranges if unchanged else out


def _split(ranges, cuts):
    """Ranges [mode, first, count] that a cut falls inside (consecutive whole primitives that
    glcompat kept as one range) cut in two there; the others as they are."""
    if not cuts:
        return ranges
    out = []
    for rng in ranges:
        inside = sorted(p for p in cuts if len(rng) == 3 and rng[1] < p < rng[1] + rng[2])
        for p in inside:
            out.append([rng[0], rng[1], p - rng[1]])
            rng = [rng[0], p, rng[1] + rng[2] - p]
        out.append(rng)
    return out if len(out) != len(ranges) else ranges


def _sequence(rng):
    """The vertices of a range in order (its elements, or first .. first + count - 1)."""
    if len(rng) > 3:
        return np.asarray(rng[3], np.int64)[: rng[2]]
    return np.arange(rng[1], rng[1] + rng[2])


def _strip_as_lines(rng):
    seq = _sequence(rng)
    pairs = np.repeat(seq, 2)[1:-1] if len(seq) >= 2 else seq[:0]
    return [c.GL_LINES, 0, len(pairs), pairs.astype(np.uint32)]


def _joined(group):
    """One range of the group's vertices in order, none dropped (an incomplete primitive takes the
    next range's first vertices)."""
    if all(len(r) == 3 for r in group) and all(a[1] + a[2] == b[1] for a, b in zip(group, group[1:])):
        return [group[0][0], group[0][1], sum(r[2] for r in group)]
    seq = np.concatenate([_sequence(r) for r in group]).astype(np.uint32)
    return [group[0][0], 0, len(seq), seq]
