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
        start, names, runs = 0, [], []
        for end, name in self.textures + [(count, current)]:
            if end > start:
                if name != current and name not in names:
                    names.append(name)
                runs.append((end - start, 0 if name == current else 1 + names.index(name)))
            start = end
        if not names:
            return None
        lengths, which = zip(*runs)
        return names, np.repeat(np.array(which, np.float32), lengths)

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
