"""A flush of many carried changes finds its runs, texture choice and quad clip flags with numpy
(glcompat.batch._runs_at_once, _texture_choice_at_once, MesaPasses.clipped): the same answers as
the one-by-one loops that serve small batches, on random change lists (hypothesis), edge cases
included -- changes at vertex 0, two kinds ending at one vertex, equal matrices of other objects,
NaN matrices, the very same raster values carried twice."""
import numpy as np
from hypothesis import given, settings, strategies as st

from glcompat import batch as B
from glcompat import constants as c

_MATRICES = [np.eye(4), np.eye(4) * 2.0, np.eye(4), np.full((4, 4), np.nan), -np.eye(4) * 0.0]
_RASTERS = [("blend", 1), ("blend", 2)]


def _changes(draw, count, values):
    """An increasing list of (end vertex, value), ends in [0, count), then (count, last value)."""
    ends = sorted(set(draw(st.lists(st.integers(0, max(count - 1, 0)), max_size=40))))
    picks = draw(st.lists(st.sampled_from(values), min_size=len(ends) + 1, max_size=len(ends) + 1))
    return list(zip(ends, picks[:-1])) + [(count, picks[-1])]


@st.composite
def _carried(draw):
    count = draw(st.integers(1, 120))
    matrices = _changes(draw, count, _MATRICES)
    colors = _changes(draw, count, [False, True])
    rasters = _changes(draw, count, _RASTERS)
    rasters[-1] = (count, None)   # the current raster state
    return matrices, colors, rasters


def _same_runs(a, b):
    return len(a) == len(b) and all(x[0] == y[0] and x[1] is y[1] and x[2] == y[2] and x[3] is y[3]
                                    for x, y in zip(a, b))


@settings(max_examples=300, deadline=None)
@given(_carried())
def test_runs_at_once_are_the_runs_one_by_one(changes):
    assert _same_runs(B._runs_at_once(*changes), B._runs_one_by_one(*changes))


@st.composite
def _binds(draw):
    count = draw(st.integers(1, 150))
    current = draw(st.integers(1, 6))
    return _changes(draw, count, list(range(1, 7)))[:-1] + [(count, current)], current


@settings(max_examples=300, deadline=None)
@given(_binds())
def test_texture_choice_at_once_is_the_choice_one_by_one(binds):
    changes, current = binds
    got, expected = B._texture_choice_at_once(changes, current), B._texture_choice(changes, current)
    if expected is None:
        assert got is None
    else:
        assert got[0] == expected[0] and got[1].dtype == np.float32 and np.array_equal(got[1], expected[1])


def test_many_quad_ranges_take_their_clip_flags_at_once():
    """MesaPasses.clipped over a flush of many glBegin/glEnd ranges: the flags from the running sums
    at once equal quads_clipped's range by range (quads inside, across and outside the view
    volume; strips; ranges of other modes get no split)."""
    import glcompat

    rng = np.random.default_rng(4)
    with glcompat.create_context(16, 16) as ctx:
        passes = ctx.renderer.passes
        ranges, first, spans = [], 0, []
        modes = [c.GL_QUADS, c.GL_QUAD_STRIP, c.GL_TRIANGLES, c.GL_QUADS, c.GL_TRIANGLE_FAN]
        for i in range(60):
            mode = modes[i % len(modes)]
            count = int(rng.integers(3, 11))
            ranges.append([mode, first, count])
            spans.append(np.full(count, (0.9, 1.02, 3.0)[i % 3]))   # inside, grazing, across the view volume
            first += count
        vertices = np.zeros((first, 12), np.float32)
        vertices[:, :3] = rng.uniform(-1, 1, (first, 3)) * np.concatenate(spans)[:, None]
        vertices[:, 3] = 1.0
        groups = [(0, ranges)]
        flags = passes.clipped(vertices, groups)[0]
        one_by_one = [bool(passes.quads_clipped(vertices, r)) for r in ranges]
        assert [bool(f) for f in flags] == one_by_one
        quads = [f for r, f in zip(ranges, one_by_one) if r[0] in (c.GL_QUADS, c.GL_QUAD_STRIP)]
        assert any(quads) and not all(quads)
