"""What the renderer draws from: batches of immediate-mode vertices, and geometry kept in GPU buffers.

A vertex is a row of float32s: position (4), colour (4), normal (3), fog coordinate (1), then four
texture coordinates per unit in use (see glapi.vertex).  A range is ``[mode, first vertex, count]``
(and, for vertex arrays, the rows of its vertices), one per glBegin/glEnd or array draw.
"""
import array

import numpy as np


class Batch:
    __slots__ = ("data", "ranges", "units", "fmt", "barrier", "modelviews", "textures", "texture_names", "carried_at", "drawn_at",
                 "colors", "rasters", "triangles_upto")

    def __init__(self):
        self.data = []     # flat floats, BASE_FLOATS + 4 * units per vertex
        self.ranges = []   # [mode, first vertex, vertex count] per glBegin/glEnd
        self.units = 1     # texture coordinate sets per vertex
        # Mesa's vertex format since its last flush: the size of each attribute (see
        # glapi.vertex.FORMAT_ATTRIBUTES); where one grows, Mesa ends its draw, and ``barrier`` (an
        # offset into data) keeps glcompat from merging ranges across that point.
        self.fmt = [0] * 6
        self.barrier = 0
        # Modelview changes carried across (Renderer.carry_modelview): (end vertex, matrix) -- the
        # vertices before ``end`` (from the previous end on) were given under ``matrix``; those after
        # the last end, under the current one.  Empty: every vertex under the current modelview.
        self.modelviews = []
        # Carried changes of any kind close a stretch of vertices that Mesa draws on its own:
        # (end vertex, whether the stretch's vertices have colours of their own -- fmt[1] then)
        self.colors = []
        # 2-D texture binds of unit 0 carried across (Renderer.carry_texture), as modelviews: (end
        # vertex, texture name) -- the vertices before ``end`` sampled that texture.
        self.textures = []
        self.texture_names = set()   # those names
        # Raster state changes carried across (Renderer.carry_raster), as modelviews: (end vertex, the
        # applier's raster_values the vertices before ``end`` were given under).
        self.rasters = []
        self.triangles_upto = 0   # ranges[:triangles_upto] are known to be of the triangle class
        self.carried_at = -1   # len(data) at the last carried modelview change
        self.drawn_at = 0      # len(data) at the last carried change of any kind: where Mesa drew

    def clear(self):
        self.data.clear()
        self.ranges.clear()
        self.fmt[:] = [0] * 6
        self.barrier = 0
        self.modelviews.clear()
        self.colors.clear()
        self.textures.clear()
        self.texture_names.clear()
        self.rasters.clear()
        self.triangles_upto = 0
        self.carried_at = -1
        self.drawn_at = 0

    def carry(self, width, modelview):
        """A modelview change with this batch pending: the vertices given so far keep ``modelview``
        (the one they were given under).  Mesa draws at a matrix change, so no range is merged across
        it and its vertex format starts again."""
        self._carried(self.modelviews, width, modelview)
        self.carried_at = len(self.data)

    def _carried(self, changes, width, value):
        """A carried change: (end vertex, ``value``) joins ``changes`` -- unless one was kept at this
        vertex already, whose value the vertices before it keep -- and Mesa's draw closes there.
        True if it joined."""
        end = len(self.data) // width
        joined = not changes or changes[-1][0] != end
        if joined:
            changes.append((end, value))
        self._mesa_drew(end)
        return joined

    def _mesa_drew(self, end):
        """Where Mesa draws: the stretch up to vertex ``end`` closes (with whether its vertices have
        colours of their own), no range merges across, the vertex format starts again."""
        if end > (self.colors[-1][0] if self.colors else 0):
            self.colors.append((end, self.fmt[1] != 0))
        self.barrier = self.drawn_at = len(self.data)
        self.fmt[:] = [0] * 6

    def carry_texture(self, width, name):
        """A glBindTexture with this batch pending: the vertices given so far sample texture
        ``name``.  As at a matrix change, Mesa draws there."""
        if self._carried(self.textures, width, name):
            self.texture_names.add(name)

    def carry_raster(self, width, values):
        """A raster state change with this batch pending: the vertices given so far keep ``values``
        (the state they were given under; a second change with no vertex since keeps the first's).
        Mesa draws there, as at a matrix change."""
        self._carried(self.rasters, width, values)

    def texture_choice(self, count, current):
        """(the names of the textures other than ``current`` (the one bound now, sampled by the
        vertices after the last carried bind) that some of ``count`` vertices sample, in order; the
        float32 index of each vertex's texture in [current] + those), or None if all sample one."""
        changes = self.textures + [(count, current)]
        return (_texture_choice_at_once if len(changes) > _AT_ONCE else _texture_choice)(changes, current)

    def constant_color(self):
        """No vertex has a colour of its own: none was given while vertices were pending, in the
        stretch since the last carried change and in every one before it."""
        return self.fmt[1] == 0 and not any(own for _, own in self.colors)

    def draw_runs(self, count, current):
        """[(end, matrix, per-vertex colours, raster values)]: the ``count`` vertices in runs of the
        modelview they were given under (``current`` after the last carried change), of whether
        their colours are their own (Mesa interpolates those) or the stretch's constant one, and of
        the raster state they were given under (None: the current one); each run ends at vertex
        ``end``; alike neighbours merged, empty runs dropped."""
        matrices = self.modelviews + [(count, current)]
        colors = self.colors + [(count, self.fmt[1] != 0)]
        rasters = self.rasters + [(count, None)]
        at_once = len(matrices) + len(colors) + len(rasters) > _AT_ONCE
        return (_runs_at_once if at_once else _runs_one_by_one)(matrices, colors, rasters)

    @staticmethod
    def eye_positions(vertices, runs):
        """``vertices`` with positions through the modelview of their run (float64, then float32):
        what the CPU passes (Mesa's clip test for quads) test under an identity modelview.  The GPU
        draws the vertices as given, run by run under each run's own matrix (Renderer._draw), so
        that a carried draw makes the very fragments an uncarried one does (GL's invariance)."""
        ends = [end for end, *_ in runs]
        matrices = np.array([m for _, m, *_ in runs], np.float64)
        which = np.repeat(np.arange(len(ends)), np.diff([0] + ends))
        out = vertices.copy()
        out[:, :4] = np.einsum("nij,nj->ni", matrices[which], vertices[:, :4].astype(np.float64))
        return out


# Beyond this many carried changes, a flush's runs and texture choice are found with numpy.
_AT_ONCE = 48


def _texture_choice(changes, current):
    """Batch.texture_choice from its carried binds ``changes`` ((end vertex, name), the last one
    ``current``'s), one by one."""
    start, names, runs = 0, [], []
    for end, name in changes:
        if end > start:
            if name != current and name not in names:
                names.append(name)
            runs.append((end - start, 0 if name == current else 1 + names.index(name)))
        start = end
    if not names:
        return None
    lengths, which = zip(*runs)
    return names, np.repeat(np.array(which, np.float32), lengths)


def _runs_one_by_one(matrices, colors, rasters):
    """Batch.draw_runs from the carried changes of each kind ((end vertex, value), the last of
    each the current value's), one run at a time."""
    runs, start, i, j, k = [], 0, 0, 0, 0
    for end in sorted({e for e, _ in matrices} | {e for e, _ in colors} | {e for e, _ in rasters}):
        if end <= start:
            continue
        while matrices[i][0] < end:
            i += 1
        while colors[j][0] < end:
            j += 1
        while rasters[k][0] < end:
            k += 1
        matrix, own, raster = matrices[i][1], colors[j][1], rasters[k][1]
        if runs and runs[-1][2] == own and runs[-1][3] is raster \
                and (runs[-1][1] is matrix or runs[-1][1].tobytes() == matrix.tobytes()):   # (the same bits)
            runs[-1] = (end, runs[-1][1], own, raster)
        else:
            runs.append((end, matrix, own, raster))
        start = end
    return runs


def _runs_at_once(matrices, colors, rasters):
    """_runs_one_by_one of many carried changes, with numpy: each run's (matrix, colours, raster)
    index found by a search, alike neighbours (the same matrix bits and colours, the very same
    raster values) merged."""
    ends = [np.array([e for e, _ in changes], np.int64) for changes in (matrices, colors, rasters)]
    cuts = np.unique(np.concatenate(ends))
    cuts = cuts[cuts > 0]
    i, j, k = (np.searchsorted(e, cuts, side="left") for e in ends)   # the first change ending at or after
    bits = np.array([m for _, m in matrices], np.float64).reshape(len(matrices), 16).view(np.uint64)
    own = np.array([o for _, o in colors], bool)[j]
    same = np.ones(len(cuts), bool)
    same[0] = False
    raster = np.array([id(v) for _, v in rasters], np.int64)[k]   # (merged where the very same values)
    same[1:] = (own[1:] == own[:-1]) & (raster[1:] == raster[:-1]) & (bits[i[1:]] == bits[i[:-1]]).all(axis=1)
    # a merged run keeps its first part's matrix and ends where its last part ends
    starts = np.flatnonzero(~same)
    last = np.append(starts[1:], len(cuts)) - 1
    return [(end, matrices[a][1], bool(o), rasters[r][1]) for end, a, o, r in
            zip(cuts[last].tolist(), i[starts].tolist(), own[starts].tolist(), k[starts].tolist())]


def _texture_choice_at_once(changes, current):
    """_texture_choice of many carried binds, with numpy: the names in order of first use, each
    vertex's index from its stretch's name."""
    ends = np.array([e for e, _ in changes], np.int64)
    names = np.array([n for _, n in changes], np.int64)
    lengths = np.diff(np.concatenate(([0], ends)))
    keep = lengths > 0
    lengths, names = lengths[keep], names[keep]
    others = names != current
    if not others.any():
        return None
    unique, first = np.unique(names[others], return_index=True)   # (sorted, where each is first used)
    by_use = np.argsort(first)
    position = np.empty(len(unique), np.int64)
    position[by_use] = np.arange(len(unique))                      # each sorted name's place by first use
    which = np.zeros(len(names), np.float32)
    which[others] = 1 + position[np.searchsorted(unique, names[others])]
    return unique[by_use].tolist(), np.repeat(which, lengths)


class Geometry:
    """Vertices and ranges kept in GPU buffers, drawn again and again (a display list's geometry)."""

    def __init__(self, vertices, ranges):
        self.vertices = vertices
        self.ranges = ranges
        self._vbo = None
        self._ibos = {}
        self.pieces = {}   # quad layout (flat, clipped) -> what MesaPasses.pieces made of the ranges
        # MesaPasses.clip_key -> (its clipped flags, their bytes): the positions never change
        # (a call's current values fill colours, normals and coordinates alone)
        self.clip_flags = {}

    def buffers(self, mgl, vertices, indices, layout):
        """The vertex buffer, and the index buffer for filled polygons in ``layout`` (how quads are
        split: it depends on flat shading and on clipping)."""
        if self._vbo is None:
            self._vbo = mgl.buffer(np.ascontiguousarray(vertices).tobytes())
        ibo = self._ibos.get(layout)
        if ibo is None:
            ibo = self._ibos[layout] = mgl.buffer(np.ascontiguousarray(indices).tobytes())
        return self._vbo, ibo

    def rewrite(self, vertices):
        """New values in the same rows (a display list's current values at a call): the buffer
        is written over, the pieces and index buffers stay."""
        self.vertices = vertices
        if self._vbo is not None:
            self._vbo.write(np.ascontiguousarray(vertices).tobytes())

    def release(self, renderer):
        buffers = [b for b in [self._vbo, *self._ibos.values()] if b is not None]
        renderer.forget(*buffers)
        for b in buffers:
            b.release()
        self._vbo, self._ibos = None, {}


def as_vertices(data, width):
    """The flat floats of a batch as a (n, width) float32 array; TypeError naming a non-number."""
    try:  # array.array: as fast as np.fromiter, and no strings or None slip through as numbers
        return np.frombuffer(array.array("f", data), np.float32).reshape(-1, width)
    except (TypeError, ValueError):
        bad = next((v for v in data if not isinstance(v, (int, float, np.number))), None)
        raise TypeError(f"glVertex/glColor/glNormal/glTexCoord need numbers, got {bad!r} "
                        f"({type(bad).__name__}); the primitives since the last flush were dropped") from None
