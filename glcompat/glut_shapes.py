"""GLUT's shapes as freeglut 3.x builds and draws them (its fg_geometry.c, fg_teapot.c): the same
float32 vertices and normals, computed in the same order of float operations, and the same primitives
in the same order through client arrays, so that the rasterizer sees what it sees under freeglut.

Polyhedra: solids with triangular faces are one glDrawArrays(GL_TRIANGLES); square and pentagonal
faces are split into triangles and drawn with one glDrawElements; wire polyhedra are a GL_LINE_LOOP
per face.  Round shapes (sphere, cone, cylinder, torus): solids are a GL_TRIANGLE_STRIP per stack
(per side for the torus); wires are line strips or lines along one axis and line loops along the
other.  Where freeglut makes a draw call per strip or loop, glcompat gives GL the same triangles and
segments in one call (see draw_solid, draw_wire): the same pixels, some fifty times faster for a wire
teapot.  Like freeglut, the shapes leave the vertex and normal arrays disabled.
"""
import numpy as np

from . import gl

F32 = np.float32
_MAX_VERTICES = 65535   # freeglut indexes with GLushort


# --- drawing, as fghDrawGeometrySolid11 / fghDrawGeometryWire11 ---------------------------------------

def _arrays(vertices, normals, texcoords=None):
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
    gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
    if texcoords is not None:
        gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, texcoords)


def _done(texcoords=None):
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    if texcoords is not None:
        gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)


def _elements(mode, parts):
    for part in parts:
        gl.glDrawElements(mode, len(part), gl.GL_UNSIGNED_SHORT, part)


def draw_solid(vertices, normals, indices=None, strips=False, texcoords=None):
    """Triangles from the arrays (``indices`` None), one indexed triangle list, or ``indices`` as
    rows of triangle strips (``strips``).  The strips go to GL as one list of their triangles, each
    with its vertices in the order GL takes them from a strip (GL 2.1, 2.6.1: triangle k is k, k+1,
    k+2, its first two swapped for odd k), so the same triangles with the same winding and the same
    provoking vertex are drawn in the same order."""
    _arrays(vertices, normals, texcoords)
    if indices is None:
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(vertices))
    else:
        triangles = np.concatenate([_strip_triangles(strip) for strip in indices]) if strips else indices
        gl.glDrawElements(gl.GL_TRIANGLES, triangles.size, gl.GL_UNSIGNED_SHORT, triangles)
    _done(texcoords)


def _strip_triangles(strip):
    k = np.arange(len(strip) - 2)
    odd = k % 2
    return np.stack([strip[k + odd], strip[k + 1 - odd], strip[k + 2]], axis=1).ravel()


def draw_wire(vertices, normals, mode, parts, loops=None):
    """``parts``: an int (that many vertices a face, drawn with glDrawArrays) or rows of indices,
    each drawn in ``mode``; then ``loops``, rows of indices drawn as GL_LINE_LOOPs.  Without line
    stipple the same segments go to GL as one GL_LINES draw: a strip's or loop's segments rasterize
    as the same lines one by one (each leaves out its last pixel either way), in the same order; only
    the stipple pattern runs on along a strip, so with GL_LINE_STIPPLE on each part is its own call."""
    _arrays(vertices, normals)
    rows = np.arange(len(vertices)).reshape(-1, parts) if isinstance(parts, int) else np.asarray(parts)
    if gl.glIsEnabled(gl.GL_LINE_STIPPLE):
        if isinstance(parts, int):
            for first in range(0, len(vertices), parts):
                gl.glDrawArrays(mode, first, parts)
        else:
            _elements(mode, parts)
        if loops is not None:
            _elements(gl.GL_LINE_LOOP, loops)
    else:
        pairs = [_segments(mode, rows)] + ([] if loops is None else [_segments(gl.GL_LINE_LOOP, np.asarray(loops))])
        segments = np.concatenate(pairs).astype(np.uint16)
        gl.glDrawElements(gl.GL_LINES, len(segments), gl.GL_UNSIGNED_SHORT, segments)
    _done()


def _segments(mode, rows):
    """The (start, end) index pairs, flattened, of the lines, strips or loops in ``rows``."""
    if mode == gl.GL_LINES:
        return rows.ravel()
    ends = np.roll(rows, -1, axis=1) if mode == gl.GL_LINE_LOOP else rows[:, 1:]
    starts = rows if mode == gl.GL_LINE_LOOP else rows[:, :-1]
    return np.stack([starts, ends], axis=-1).ravel()


# --- the polyhedra -------------------------------------------------------------------------------------

class Polyhedron:
    """A polyhedron as freeglut tabulates it: corner coordinates, one normal per face and each
    face's corners in order; faces of four or five corners are split into triangles for solids."""
    _SPLIT = {4: (0, 1, 2, 0, 2, 3), 5: (0, 1, 2, 0, 2, 4, 4, 2, 3)}

    def __init__(self, corners, normals, faces):
        faces = np.asarray(faces, np.int64)
        self.corners = np.asarray(corners, F32).reshape(-1, 3)
        self.edges = faces.shape[1]
        self.vertices = self.corners[faces].reshape(-1, 3)
        self.normals = np.repeat(np.asarray(normals, F32).reshape(-1, 3), self.edges, axis=0)
        split = self._SPLIT.get(self.edges)
        self.indices = None if split is None else \
            (np.arange(len(faces))[:, None] * self.edges + np.array(split)).astype(np.uint16).ravel()

    def draw(self, wire, vertices=None):
        vertices = self.vertices if vertices is None else vertices
        if wire:
            draw_wire(vertices, self.normals, gl.GL_LINE_LOOP, self.edges)
        else:
            draw_solid(vertices, self.normals, self.indices)


_P, _Q = 0.61803398875, 1.61803398875            # the golden section's 1/phi and phi
_A, _B = 0.525731112119, 0.850650808354
CUBE = Polyhedron(
    [(.5, .5, .5), (-.5, .5, .5), (-.5, -.5, .5), (.5, -.5, .5), (.5, -.5, -.5), (.5, .5, -.5), (-.5, .5, -.5),
     (-.5, -.5, -.5)],
    [(0, 0, 1), (1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0), (0, 0, -1)],
    [(0, 1, 2, 3), (0, 3, 4, 5), (0, 5, 6, 1), (1, 6, 7, 2), (7, 4, 3, 2), (4, 7, 6, 5)])
DODECAHEDRON = Polyhedron(
    [(0, _Q, _P), (-1, 1, 1), (-_P, 0, _Q), (_P, 0, _Q), (1, 1, 1), (0, _Q, -_P), (1, 1, -1), (_P, 0, -_Q),
     (-_P, 0, -_Q), (-1, 1, -1), (0, -_Q, _P), (1, -1, 1), (-1, -1, 1), (0, -_Q, -_P), (-1, -1, -1),
     (1, -1, -1), (_Q, -_P, 0), (_Q, _P, 0), (-_Q, _P, 0), (-_Q, -_P, 0)],
    [(0, _A, _B), (0, _A, -_B), (0, -_A, _B), (0, -_A, -_B), (_B, 0, _A), (-_B, 0, _A), (_B, 0, -_A),
     (-_B, 0, -_A), (_A, _B, 0), (_A, -_B, 0), (-_A, _B, 0), (-_A, -_B, 0)],
    [(0, 1, 2, 3, 4), (5, 6, 7, 8, 9), (10, 11, 3, 2, 12), (13, 14, 8, 7, 15), (3, 11, 16, 17, 4),
     (2, 1, 18, 19, 12), (7, 6, 17, 16, 15), (8, 14, 19, 18, 9), (17, 6, 5, 0, 4), (16, 11, 10, 13, 15),
     (18, 1, 0, 5, 9), (19, 14, 13, 10, 12)])
_C, _D, _E, _G = 0.447213595500, 0.894427191000, 0.276393202252, 0.723606797748
_I1, _I2, _I3, _I4 = 0.760845213037948, 0.470228201835026, 0.341640786498800, 0.760845213036861
_I5, _I6, _I7, _I8 = 0.179611190632978, 0.552786404500000, 0.760845213033849, 0.581234022404097
_J1, _J2, _J3, _J4 = 0.179611190628666, 0.552786404498399, 0.179611190634277, 0.290617011204044
_J5, _J6, _J7 = 0.179611190633958, 0.940456403667806, 0.179611190634278
ICOSAHEDRON = Polyhedron(
    [(1, 0, 0), (_C, _D, 0), (_C, _E, _B), (_C, -_G, _A), (_C, -_G, -_A), (_C, _E, -_B), (-_C, -_D, 0),
     (-_C, -_E, _B), (-_C, _G, _A), (-_C, _G, -_A), (-_C, -_E, -_B), (-1, 0, 0)],
    [(_I1, _I2, _I3), (_I4, -_I5, _I6), (_I7, -_I8, 0), (_I4, -_I5, -_I6), (_I1, _I2, -_I3),
     (_J1, _I1, _J2), (_J3, -_J4, _D), (_J5, -_J6, 0), (_J7, -_J4, -_D), (_J1, _I1, -_J2),
     (-_J5, _J6, 0), (-_J3, _J4, _D), (-_J1, -_I1, _J2), (-_J1, -_I1, -_J2), (-_J3, _J4, -_D),
     (-_I4, _I5, -_I6), (-_I7, _I8, 0), (-_I4, _I5, _I6), (-_I1, -_I2, _I3), (-_I1, -_I2, -_I3)],
    [(0, 1, 2), (0, 2, 3), (0, 3, 4), (0, 4, 5), (0, 5, 1), (1, 8, 2), (2, 7, 3), (3, 6, 4), (4, 10, 5),
     (5, 9, 1), (1, 9, 8), (2, 8, 7), (3, 7, 6), (4, 6, 10), (5, 10, 9), (11, 9, 10), (11, 8, 9), (11, 7, 8),
     (11, 6, 7), (11, 10, 6)])
_R3 = 0.577350269189                              # sqrt(1/3)
OCTAHEDRON = Polyhedron(
    [(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1)],
    [(sx * _R3, sy * _R3, sz * _R3) for sx in (1, -1) for sy in (1, -1) for sz in (1, -1)],
    [(0, 1, 2), (0, 5, 1), (0, 2, 4), (0, 4, 5), (3, 2, 1), (3, 1, 5), (3, 4, 2), (3, 5, 4)])
_H, _K = 0.707106781187, 0.353553390594
RHOMBIC_DODECAHEDRON = Polyhedron(
    [(0, 0, 1), (_H, 0, .5), (0, _H, .5), (-_H, 0, .5), (0, -_H, .5), (_H, _H, 0), (-_H, _H, 0), (-_H, -_H, 0),
     (_H, -_H, 0), (_H, 0, -.5), (0, _H, -.5), (-_H, 0, -.5), (0, -_H, -.5), (0, 0, -1)],
    [(_K, _K, .5), (-_K, _K, .5), (-_K, -_K, .5), (_K, -_K, .5), (0, 1, 0), (-1, 0, 0), (0, -1, 0), (1, 0, 0),
     (_K, _K, -.5), (-_K, _K, -.5), (-_K, -_K, -.5), (_K, -_K, -.5)],
    [(0, 1, 5, 2), (0, 2, 6, 3), (0, 3, 7, 4), (0, 4, 8, 1), (5, 10, 6, 2), (6, 11, 7, 3), (7, 12, 8, 4),
     (8, 9, 5, 1), (5, 9, 13, 10), (6, 10, 13, 11), (7, 11, 13, 12), (8, 12, 13, 9)])
_T1, _T2, _T3, _T4 = 0.333333333333, 0.942809041582, 0.471404520791, 0.816496580928
TETRAHEDRON = Polyhedron(
    [(1, 0, 0), (-_T1, _T2, 0), (-_T1, -_T3, _T4), (-_T1, -_T3, -_T4)],
    [(-1, 0, 0), (_T1, -_T2, 0), (_T1, _T3, -_T4), (_T1, _T3, _T4)],
    [(1, 3, 2), (0, 2, 3), (0, 3, 1), (0, 1, 2)])


def _polyhedron(shape, wire):
    def draw():
        shape.draw(wire)
    return draw


glutSolidDodecahedron, glutWireDodecahedron = _polyhedron(DODECAHEDRON, False), _polyhedron(DODECAHEDRON, True)
glutSolidIcosahedron, glutWireIcosahedron = _polyhedron(ICOSAHEDRON, False), _polyhedron(ICOSAHEDRON, True)
glutSolidOctahedron, glutWireOctahedron = _polyhedron(OCTAHEDRON, False), _polyhedron(OCTAHEDRON, True)
glutSolidTetrahedron, glutWireTetrahedron = _polyhedron(TETRAHEDRON, False), _polyhedron(TETRAHEDRON, True)
glutSolidRhombicDodecahedron = _polyhedron(RHOMBIC_DODECAHEDRON, False)
glutWireRhombicDodecahedron = _polyhedron(RHOMBIC_DODECAHEDRON, True)


def glutSolidCube(size):
    CUBE.draw(False, F32(_number("glutSolidCube", "size", size)) * CUBE.vertices)


def glutWireCube(size):
    CUBE.draw(True, F32(_number("glutWireCube", "size", size)) * CUBE.vertices)


def _sponge(levels, offset, scale):
    """The corners and normals of a Sierpinski sponge of tetrahedra, depth first as freeglut
    recurses: offsets in double, the scaled corners in float."""
    offsets, scale = np.asarray(offset, np.float64).reshape(1, 3), F32(scale)
    for _ in range(levels):
        scale = F32(scale / 2)
        offsets = (offsets[:, None, :] + (scale * TETRAHEDRON.corners)[None].astype(np.float64)).reshape(-1, 3)
    vertices = offsets.astype(F32)[:, None, :] + scale * TETRAHEDRON.vertices[None]
    return vertices.reshape(-1, 3), np.tile(TETRAHEDRON.normals, (len(offsets), 1))


def _sierpinski(wire):
    def draw(num_levels, offset, scale):
        levels = _count("glutSierpinskiSponge", "num_levels", num_levels, 0)
        vertices, normals = _sponge(levels, offset, _number("glutSierpinskiSponge", "scale", scale))
        if wire:
            draw_wire(vertices, normals, gl.GL_LINE_LOOP, 3)
        else:
            draw_solid(vertices, normals)
    draw.__name__ = "glutWireSierpinskiSponge" if wire else "glutSolidSierpinskiSponge"
    return draw


glutSolidSierpinskiSponge, glutWireSierpinskiSponge = _sierpinski(False), _sierpinski(True)


# --- argument checks -----------------------------------------------------------------------------------

def _number(name, what, value):
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: {what} must be a number, got {value!r}") from None


def _count(name, what, value, least=0):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < least:
        raise ValueError(f"{name}: {what} must be an integer >= {least}, got {value!r}")
    return int(value)


def _fits(name, count):
    if count > _MAX_VERTICES:
        raise ValueError(f"{name}: at most {_MAX_VERTICES} vertices (freeglut's 16-bit indices), "
                         f"these slices and stacks make {count}")
    return count


# --- round shapes ----------------------------------------------------------------------------------------

def circle(n, half=False):
    """fghCircleTable: sin and cos at n + 1 steps around the circle (half of it with ``half``), in
    float as freeglut computes them; the sign of n gives the direction; the last entry repeats the
    first (or is exactly cos pi)."""
    size = abs(n)
    angle = F32(1 if half else 2) * F32(np.pi) / F32(n if n else 1)
    steps = (angle * np.arange(size + 1, dtype=F32)).astype(np.float64)
    sin, cos = np.sin(steps).astype(F32), np.cos(steps).astype(F32)
    sin[0], cos[0] = 0.0, 1.0
    sin[size], cos[size] = (0.0, -1.0) if half else (0.0, 1.0)
    return sin, cos


def _rows(*rows):
    """Index rows, each closed by repeating its first index (a strip or loop around the axis)."""
    return [np.append(row, row[0]) for row in rows]


def _strips(rows, pairs, flip=False):
    """Triangle strips between consecutive rows: strip k interleaves rows[k] and rows[k + 1] (rows[k + 1]
    first with ``flip``)."""
    order = (1, 0) if flip else (0, 1)
    return [np.stack([rows[k + order[0]], rows[k + order[1]]], axis=1).ravel().astype(np.uint16) for k in pairs]


def _ring(first, slices):
    return first + np.arange(slices)


def sphere(radius, slices, stacks):
    """fghGenerateSphere: the top, stacks - 1 rings of ``slices`` vertices, the bottom."""
    sin1, cos1 = circle(-slices)
    sin2, cos2 = circle(stacks, half=True)
    x = cos1[None, :slices] * sin2[1:stacks, None]
    y = sin1[None, :slices] * sin2[1:stacks, None]
    z = np.broadcast_to(cos2[1:stacks, None], x.shape)
    ring = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    normals = np.concatenate([[(0, 0, 1)], ring, [(0, 0, -1)]]).astype(F32)
    vertices = np.concatenate([[(0, 0, radius)], ring * radius, [(0, 0, -radius)]]).astype(F32)
    return vertices, normals


def _sphere(name, radius, slices, stacks, wire):
    radius, slices, stacks = F32(_number(name, "radius", radius)), _count(name, "slices", slices), \
        _count(name, "stacks", stacks)
    if slices == 0 or stacks < 2:
        return                                   # freeglut draws nothing
    count = _fits(name, slices * (stacks - 1) + 2)
    vertices, normals = sphere(radius, slices, stacks)
    rings = [_ring(1 + i * slices, slices) for i in range(stacks - 1)]
    if wire:
        meridians = np.concatenate([[[0]] * slices, np.array(rings).T, [[count - 1]] * slices], axis=1)
        draw_wire(vertices, normals, gl.GL_LINE_STRIP, meridians.astype(np.uint16),
                  np.array(rings, np.uint16))
    else:
        rows = [np.zeros(slices + 1, int)] + _rows(*rings) + [np.full(slices + 1, count - 1)]
        draw_solid(vertices, normals, _strips(rows, range(stacks), flip=True), strips=True)


def glutSolidSphere(radius, slices, stacks):
    _sphere("glutSolidSphere", radius, slices, stacks, False)


def glutWireSphere(radius, slices, stacks):
    _sphere("glutWireSphere", radius, slices, stacks, True)


def _side(slices, stacks, radius, z_step, r_step, normal):
    """The side's stacks + 1 rings, z and the radius stepped in float as freeglut accumulates them."""
    sin, cos = circle(-slices)
    z = np.add.accumulate(np.concatenate([np.zeros(1, F32), np.full(stacks, z_step, F32)]))
    r = np.subtract.accumulate(np.concatenate([np.full(1, radius, F32), np.full(stacks, r_step, F32)]))
    xy = np.stack([cos[:slices], sin[:slices]], axis=-1)
    vertices = np.concatenate([xy[None] * r[:, None, None], np.broadcast_to(z[:, None, None], (stacks + 1, slices, 1))],
                              axis=-1)
    normals = np.broadcast_to(normal(cos[:slices], sin[:slices]), (stacks + 1, slices, 3))
    return vertices.reshape(-1, 3), normals.reshape(-1, 3), z[-1] + z_step, xy


def _cap(xy, radius, z, nz):
    """A cap's ring: the circle at ``z``, normals (0, 0, nz)."""
    vertices = np.concatenate([xy * radius, np.full((len(xy), 1), z, F32)], axis=1)
    return vertices, np.broadcast_to(np.array([0, 0, nz], F32), vertices.shape)


def cone(base, height, slices, stacks):
    """fghGenerateCone: the base's centre and ring (normals down), then stacks + 1 rings of the side."""
    cosn = F32(np.float64(height) / np.sqrt(np.float64(F32(height * height) + F32(base * base))))
    sinn = F32(np.float64(base) / np.sqrt(np.float64(F32(height * height) + F32(base * base))))
    side, side_normals, _, xy = _side(slices, stacks, base, F32(height / F32(stacks)), F32(base / F32(stacks)),
                                      lambda cos, sin: np.stack([cos * cosn, sin * cosn, np.full_like(cos, sinn)], -1))
    ring, ring_normals = _cap(xy, base, F32(0), -1)
    vertices = np.concatenate([[(0, 0, 0)], ring, side]).astype(F32)
    return vertices, np.concatenate([[(0, 0, -1)], ring_normals, side_normals]).astype(F32)


def cylinder(radius, height, slices, stacks):
    """fghGenerateCylinder: the bottom's centre and ring, stacks + 1 rings of the side, the top's ring
    and centre."""
    z_step = F32(height / F32(stacks))
    side, side_normals, z_end, xy = _side(slices, stacks, radius, z_step, F32(0),
                                          lambda cos, sin: np.stack([cos, sin, np.zeros_like(cos)], -1))
    bottom, bottom_normals = _cap(xy, radius, F32(0), -1)
    top, top_normals = _cap(xy, radius, F32(F32(z_end) - z_step), 1)
    vertices = np.concatenate([[(0, 0, 0)], bottom, side, top, [(0, 0, height)]]).astype(F32)
    normals = np.concatenate([[(0, 0, -1)], bottom_normals, side_normals, top_normals, [(0, 0, 1)]]).astype(F32)
    return vertices, normals


def _round(name, generate, a, b, slices, stacks, wire, caps):
    """Cone (one cap) and cylinder (two): solid strips cap, side rings, cap; wire lines along the
    side and loops around it."""
    a, b = F32(_number(name, "the first size", a)), F32(_number(name, "the second size", b))
    slices, stacks = _count(name, "slices", slices), _count(name, "stacks", stacks)
    if slices == 0 or stacks < 1:
        return                                   # freeglut draws nothing
    count = _fits(name, slices * (stacks + 1 + caps) + caps)
    vertices, normals = generate(a, b, slices, stacks)
    side = [_ring(1 + (i + 1) * slices, slices) for i in range(stacks + 1)]
    if wire:
        lines = np.stack([side[0], side[-1]], axis=1).reshape(1, -1).astype(np.uint16)
        loops = side if caps == 2 else side[:-1]
        draw_wire(vertices, normals, gl.GL_LINES, lines, np.array(loops, np.uint16))
        return
    rows = [np.zeros(slices + 1, int)] + _rows(_ring(1, slices), *side)
    pairs = [0] + list(range(2, stacks + 2))
    if caps == 2:
        rows += _rows(_ring(1 + (stacks + 2) * slices, slices)) + [np.full(slices + 1, count - 1)]
        pairs.append(stacks + 3)
    draw_solid(vertices, normals, _strips(rows, pairs), strips=True)


def glutSolidCone(base, height, slices, stacks):
    _round("glutSolidCone", cone, base, height, slices, stacks, False, 1)


def glutWireCone(base, height, slices, stacks):
    _round("glutWireCone", cone, base, height, slices, stacks, True, 1)


def glutSolidCylinder(radius, height, slices, stacks):
    _round("glutSolidCylinder", cylinder, radius, height, slices, stacks, False, 2)


def glutWireCylinder(radius, height, slices, stacks):
    _round("glutWireCylinder", cylinder, radius, height, slices, stacks, True, 2)


def torus(inner, outer, sides, rings):
    """fghGenerateTorus: ring j, side i at j * sides + i."""
    spsi, cpsi = circle(rings)
    sphi, cphi = circle(-sides)
    across = outer + cphi[None, :sides] * inner                       # (1, sides), float
    x, y = cpsi[:rings, None] * across, spsi[:rings, None] * across
    z = np.broadcast_to(sphi[None, :sides] * inner, x.shape)
    vertices = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    normals = np.stack([cpsi[:rings, None] * cphi[None, :sides], spsi[:rings, None] * cphi[None, :sides],
                        np.broadcast_to(sphi[None, :sides], x.shape)], axis=-1).reshape(-1, 3)
    return vertices.astype(F32), normals.astype(F32)


def _torus(name, inner, outer, sides, rings, wire):
    inner, outer = F32(_number(name, "innerRadius", inner)), F32(_number(name, "outerRadius", outer))
    sides, rings = _count(name, "nsides", sides), _count(name, "rings", rings)
    if sides < 2 or rings < 2:
        return                                   # freeglut draws nothing
    _fits(name, sides * rings)
    vertices, normals = torus(inner, outer, sides, rings)
    grid = np.arange(rings * sides).reshape(rings, sides)
    if wire:
        draw_wire(vertices, normals, gl.GL_LINE_LOOP, grid.astype(np.uint16), grid.T.astype(np.uint16))
        return
    nxt = np.roll(grid, -1, axis=1)                                   # side i + 1, the last side wraps to 0
    strips = [np.stack([np.append(grid[:, i], i), np.append(nxt[:, i], nxt[0, i])], axis=1).ravel().astype(np.uint16)
              for i in range(sides)]
    draw_solid(vertices, normals, strips, strips=True)


def glutSolidTorus(innerRadius, outerRadius, nsides, rings):
    _torus("glutSolidTorus", innerRadius, outerRadius, nsides, rings, False)


def glutWireTorus(innerRadius, outerRadius, nsides, rings):
    _torus("glutWireTorus", innerRadius, outerRadius, nsides, rings, True)


# --- the teapot (fg_teapot.c) --------------------------------------------------------------------------------

_TEAPOT_GRID = {False: 8, True: 10}      # points per patch side: solid, wire
_teapot_normals = {}                     # freeglut computes the normals once, at the first call's size


def bernstein(n):
    """The cubic Bernstein polynomials and their derivatives at n steps over [0, 1], (n, 4) each, in
    float as freeglut's bernstein3 computes them."""
    x = np.arange(n, dtype=F32) / F32(n - 1)
    inv = F32(1) - x
    inv2, x2 = inv * inv, x * x
    b0 = np.stack([inv * inv2, F32(3) * x * inv2, F32(3) * x2 * inv, x * x2], axis=1)
    b1 = np.stack([F32(-3) * inv2, F32(3) * inv2 - F32(6) * x * inv, F32(6) * x * inv - F32(3) * x2, F32(3) * x2], axis=1)
    return b0, b1


def _control_points(scale):
    """The patches' control points (10, 4, 4, 3), turned to y up, scaled by ``scale`` / 2 and centred,
    as freeglut folds its old glRotate / glScale / glTranslate into them."""
    from .glut_teapot_data import CONTROL_POINTS, PATCHES, Z_OFFSET

    cp = np.asarray(CONTROL_POINTS, F32)[np.asarray(PATCHES)]
    half = F32(2)
    return np.stack([cp[..., 0] * scale / half, (cp[..., 2] - F32(Z_OFFSET)) * scale / half,
                     -cp[..., 1] * scale / half], axis=-1).reshape(-1, 4, 4, 3)


def _evaluate(cp, b0, b1):
    """Points and the two tangents of each patch at the grid (P, n, n, 3), summed in freeglut's order."""
    n = len(b0)
    shape = (cp.shape[0], n, n, 3)
    point, tan1, tan2 = np.zeros(shape, F32), np.zeros(shape, F32), np.zeros(shape, F32)
    for i in range(4):
        row0, row1 = np.zeros((cp.shape[0], n, 3), F32), np.zeros((cp.shape[0], n, 3), F32)
        for j in range(4):
            row0 += b0[None, :, j, None] * cp[:, None, i, j, :]
            row1 += b1[None, :, j, None] * cp[:, None, i, j, :]
        point += b0[None, :, i, None, None] * row0[:, None]
        tan1 += b0[None, :, i, None, None] * row1[:, None]
        tan2 += b1[None, :, i, None, None] * row0[:, None]
    return point, tan1, tan2


def _unit_normals(tan1, tan2):
    n = np.stack([tan1[..., 1] * tan2[..., 2] - tan1[..., 2] * tan2[..., 1],
                  tan1[..., 2] * tan2[..., 0] - tan1[..., 0] * tan2[..., 2],
                  tan1[..., 0] * tan2[..., 1] - tan1[..., 1] * tan2[..., 0]], axis=-1)
    length = np.sqrt(n[..., 0] * n[..., 0] + n[..., 1] * n[..., 1] + n[..., 2] * n[..., 2])
    with np.errstate(invalid="ignore", divide="ignore"):
        n = n / length[..., None]
    n[3, 0] = (0, 1, 0)                  # the lid's tip and the bottom's centre are degenerate:
    n[5, 0] = (0, -1, 0)                 # freeglut sets their first rows straight up and down
    return n


def _copies(values):
    """The 32 patches from the 10: patches 0-5 followed each by its turns through 90, 180 and 270
    degrees about y; patches 6-9 each by its mirror image in z (rows reversed to keep the winding)."""
    x, y, z = values[..., 0], values[..., 1], values[..., 2]
    turned = np.stack([values, np.stack([z, y, -x], -1), np.stack([-x, y, -z], -1), np.stack([-z, y, x], -1)], 1)[:6]
    mirrored = np.stack([values, np.stack([x, y, -z], -1)[:, ::-1]], 1)[6:]
    return np.concatenate([turned.reshape(-1, *values.shape[1:]), mirrored.reshape(-1, *values.shape[1:])])


def teapot(size, wire):
    """Vertices and normals, (32 * n * n, 3) each, n = 10 for the wire teapot and 8 for the solid."""
    b0, b1 = bernstein(_TEAPOT_GRID[wire])
    point, tan1, tan2 = _evaluate(_control_points(F32(size)), b0, b1)
    if wire not in _teapot_normals:
        _teapot_normals[wire] = _copies(_unit_normals(tan1, tan2)).reshape(-1, 3)
    return _copies(point).reshape(-1, 3), _teapot_normals[wire]


def _teapot_indices(n, wire, patches=32):
    grid = np.arange(patches * n * n).reshape(patches, n, n)          # patch, row (u), column (v)
    if wire:   # line strips along u at each v, then along v at each u
        return np.concatenate([grid.transpose(0, 2, 1).reshape(-1, n), grid.reshape(-1, n)]).astype(np.uint16)
    a, b = grid[:, :-1, :-1], grid[:, 1:, :-1]                        # a row and the one below it
    return np.stack([a, b, b + 1, a, b + 1, a + 1], axis=-1).astype(np.uint16).ravel()


def _teapot_texcoords(n, patches=32):
    u = np.arange(n, dtype=F32) / F32(n - 1)
    one = np.stack(np.meshgrid(u, u, indexing="ij"), axis=-1).reshape(-1, 2)
    return np.tile(one, (patches, 1))


def glutSolidTeapot(size):
    vertices, normals = teapot(_number("glutSolidTeapot", "size", size), False)
    n = _TEAPOT_GRID[False]
    draw_solid(vertices, normals, _teapot_indices(n, False), texcoords=_teapot_texcoords(n))


def glutWireTeapot(size):
    vertices, normals = teapot(_number("glutWireTeapot", "size", size), True)
    draw_wire(vertices, normals, gl.GL_LINE_STRIP, _teapot_indices(_TEAPOT_GRID[True], True))


__all__ = sorted(name for name in dir() if name.startswith("glut"))
