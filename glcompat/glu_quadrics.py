"""GLU quadrics, vertex for vertex as SGI's libGLU (quad.c) emits them: the same primitives,
vertex order, normals and texture coordinates, with its float32 arithmetic (``f`` below), so that
images match Mesa with libGLU.  The geometry goes through glcompat's own GL calls.
"""
import math

import numpy as np

from . import constants as c
from .glapi import vertex as v

GLU_SMOOTH, GLU_FLAT, GLU_NONE = 100000, 100001, 100002
GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE = 100010, 100011, 100012, 100013
GLU_OUTSIDE, GLU_INSIDE = 100020, 100021
GLU_ERROR, GLU_INVALID_ENUM, GLU_INVALID_VALUE = 100103, 100900, 100901
CACHE_SIZE = 240
f = np.float32


class Quadric:
    """A GLUquadric: normals, texture coordinates, orientation, draw style, error callback."""

    def __init__(self):
        self.normals = GLU_SMOOTH
        self.texture = False
        self.orientation = GLU_OUTSIDE
        self.draw_style = GLU_FILL
        self.error_callback = None

    def error(self, code):
        if self.error_callback is not None:
            self.error_callback(code)


def _sin(angle):
    return f(math.sin(float(angle)))


def _cos(angle):
    return f(math.cos(float(angle)))


def _normal(x, y, z):
    v.glNormal3f(float(x), float(y), float(z))


def _vertex(x, y, z):
    v.glVertex3f(float(x), float(y), float(z))


def _tex(s, t):
    v.glTexCoord2f(float(s), float(t))


def valid(draw, *args):
    """Are these arguments ones ``draw`` (cylinder, sphere or partial_disk) draws with, rather than
    reporting GLU_INVALID_VALUE as quad.c does?"""
    if draw is cylinder:
        base, top, height, slices, stacks = args
        delta = f(base - top)
        return slices >= 2 and stacks >= 1 and base >= 0.0 and top >= 0.0 and height >= 0.0 and \
            f(math.sqrt(float(delta * delta + f(height) * f(height)))) != 0.0
    if draw is sphere:
        radius, slices, stacks = args
        return slices >= 2 and stacks >= 1 and radius >= 0.0
    inner, outer, slices, loops = args[:4]
    return slices >= 2 and loops >= 1 and outer > 0.0 and 0.0 <= inner <= outer


def cylinder(q, base, top, height, slices, stacks):
    if not valid(cylinder, base, top, height, slices, stacks):
        return q.error(GLU_INVALID_VALUE)
    slices = min(slices, CACHE_SIZE - 1)
    delta = f(base - top)
    length = f(math.sqrt(float(delta * delta + f(height) * f(height))))
    z_normal = f(delta / length)
    ratio = f(f(height) / length)
    sign = f(1) if q.orientation == GLU_OUTSIDE else f(-1)
    sin1 = [_sin(f(2 * math.pi * i / slices)) for i in range(slices)]
    cos1 = [_cos(f(2 * math.pi * i / slices)) for i in range(slices)]
    angles = [f(2 * math.pi * i / slices) for i in range(slices)]
    face_angles = [f(2 * math.pi * (i - 0.5) / slices) for i in range(slices)]
    sin2 = [f(float(sign * ratio) * math.sin(float(a))) for a in angles]     # normals at the vertices
    cos2 = [f(float(sign * ratio) * math.cos(float(a))) for a in angles]
    sin3 = [f(float(sign * ratio) * math.sin(float(a))) for a in face_angles]  # normals of the faces
    cos3 = [f(float(sign * ratio) * math.cos(float(a))) for a in face_angles]
    for cache in (sin1, cos1, sin2, cos2, sin3, cos3):
        cache.append(cache[0])

    def normal(i, flat=sin3, flatc=cos3, z=z_normal):
        if q.normals == GLU_FLAT:
            _normal(flat[i], flatc[i], z)
        elif q.normals == GLU_SMOOTH:
            _normal(sin2[i], cos2[i], z)

    def radius(j):
        return f(base - float(delta * (f(j) / f(stacks))))

    def z_at(j):
        return j * height / stacks

    def tex(i, j):
        if q.texture:
            _tex(1 - f(i) / f(slices), f(j) / f(stacks))

    if q.draw_style == GLU_FILL:
        s1, c1 = np.array(sin1, f), np.array(cos1, f)
        normals = None
        if q.normals != GLU_NONE:
            ns, nc = (sin3, cos3) if q.normals == GLU_FLAT else (sin2, cos2)
            per_slice = np.stack([np.array(ns, f), np.array(nc, f), np.full(slices + 1, z_normal, f)], 1)
            normals = _pairs(per_slice, per_slice)
        s_tex = 1 - f(1) * np.arange(slices + 1).astype(f) / f(slices)
        ends, texs = ([], []), ([], [])
        for j in range(stacks):
            order = ((j, radius(j), z_at(j)), (j + 1, radius(j + 1), z_at(j + 1)))
            if q.orientation != GLU_OUTSIDE:
                order = order[::-1]
            for k, (jj, r, z) in enumerate(order):
                ends[k].append(np.stack([r * s1, r * c1, np.full(slices + 1, z)], 1))
                texs[k].append(np.stack([s_tex, np.full(slices + 1, f(jj) / f(stacks), f)], 1))
        texcoords = _pairs(np.array(texs[0]), np.array(texs[1])) if q.texture else None
        v.primitives(c.GL_QUAD_STRIP, _pairs(np.array(ends[0]), np.array(ends[1])),
                     None if normals is None else np.broadcast_to(normals, (stacks,) + normals.shape), texcoords)
    elif q.draw_style == GLU_POINT:
        v.glBegin(c.GL_POINTS)
        for i in range(slices):
            if q.normals != GLU_NONE:
                _normal(sin2[i], cos2[i], z_normal)
            for j in range(stacks + 1):
                tex(i, j)
                r = radius(j)
                _vertex(r * sin1[i], r * cos1[i], z_at(j))
        v.glEnd()
    else:
        rings = list(range(1, stacks)) if q.draw_style == GLU_LINE else []
        for j in rings + [0, stacks]:
            v.glBegin(c.GL_LINE_STRIP)
            r = radius(j)
            for i in range(slices + 1):
                normal(i)
                tex(i, j)
                _vertex(r * sin1[i], r * cos1[i], z_at(j))
            v.glEnd()
        for i in range(slices):
            if q.normals != GLU_NONE:
                _normal(sin2[i], cos2[i], 0.0)
            v.glBegin(c.GL_LINE_STRIP)
            for j in range(stacks + 1):
                tex(i, j)
                r = radius(j)
                _vertex(r * sin1[i], r * cos1[i], z_at(j))
            v.glEnd()


def sphere(q, radius, slices, stacks):
    if not valid(sphere, radius, slices, stacks):
        return q.error(GLU_INVALID_VALUE)
    slices, stacks = min(slices, CACHE_SIZE - 1), min(stacks, CACHE_SIZE - 1)
    outside = q.orientation == GLU_OUTSIDE
    sign = f(1) if outside else f(-1)
    sin1a = [_sin(f(2 * math.pi * i / slices)) for i in range(slices)]
    cos1a = [_cos(f(2 * math.pi * i / slices)) for i in range(slices)]
    sin2a, cos2a = list(sin1a), list(cos1a)
    b_angles = [f(math.pi * j / stacks) for j in range(stacks + 1)]
    sin2b = [sign * _sin(a) for a in b_angles]
    cos2b = [sign * _cos(a) for a in b_angles]
    sin1b = [f(radius * math.sin(float(a))) for a in b_angles]
    cos1b = [f(radius * math.cos(float(a))) for a in b_angles]
    sin1b[0] = sin1b[stacks] = f(0)  # "make sure it comes to a point"
    sin3a = [_sin(f(2 * math.pi * (i - 0.5) / slices)) for i in range(slices)]
    cos3a = [_cos(f(2 * math.pi * (i - 0.5) / slices)) for i in range(slices)]
    sin3b = [sign * _sin(f(math.pi * (j - 0.5) / stacks)) for j in range(stacks + 1)]
    cos3b = [sign * _cos(f(math.pi * (j - 0.5) / stacks)) for j in range(stacks + 1)]
    for cache in (sin1a, cos1a, sin2a, cos2a, sin3a, cos3a):
        cache.append(cache[0])

    def tex(i, j):
        if q.texture:
            _tex(1 - f(i) / f(slices), 1 - f(j) / f(stacks))

    if q.draw_style == GLU_FILL:
        start, finish = 0, stacks
        if not q.texture:
            start, finish = 1, stacks - 1
            _pole_fans(q, slices, stacks, radius, sin1a, cos1a, sin2a, cos2a, sin3a, cos3a,
                        sin1b, cos1b, sin2b, cos2b, sin3b, cos3b)
        s1a, c1a, s2a, c2a, s3a, c3a = (np.array(a, f)[None, :] for a in (sin1a, cos1a, sin2a, cos2a, sin3a, cos3a))
        js = np.arange(start, finish)
        if len(js):
            column = lambda values: np.array(values, f)[js][:, None]   # noqa: E731 (a stack's value)
            z_lo, z_hi, s1, s2 = column(cos1b), column(cos1b[1:] + [0]), column(sin1b), column(sin1b[1:] + [0])
            ones = np.ones((len(js), slices + 1), f)
            # each slice's two vertices: the one at z_hi first outside, z_lo first inside
            hi = np.stack([s2 * s1a, s2 * c1a, z_hi * ones], -1)
            lo = np.stack([s1 * s1a, s1 * c1a, z_lo * ones], -1)
            first, second = (hi, lo) if outside else (lo, hi)
            normals, normals_from = None, 0
            if q.normals == GLU_SMOOTH:
                b_next, b_this = (column(sin2b[1:] + [0]), column(cos2b[1:] + [0])), (column(sin2b), column(cos2b))
                (s3, c3), (s4, c4) = (b_next, b_this) if outside else (b_this, b_next)
                normals = _pairs(np.stack([s2a * s3, c2a * s3, c3 * ones], -1), np.stack([s2a * s4, c2a * s4, c4 * ones], -1))
            elif q.normals == GLU_FLAT:   # set before the second vertex of each slice, kept for the next first
                s4, c4 = column(sin3b[1:] + [0]), column(cos3b[1:] + [0])
                flat = np.stack([s3a * s4, c3a * s4, c4 * ones], -1)
                normals, normals_from = _pairs(np.roll(flat, 1, axis=1), flat), 1
            texcoords = None
            if q.texture:
                s_tex = (1 - f(1) * np.arange(slices + 1).astype(f) / f(slices))[None, :] * ones
                t_hi = (1 - (js + 1).astype(f) / f(stacks))[:, None] * ones
                t_lo = (1 - js.astype(f) / f(stacks))[:, None] * ones
                t_first, t_second = (t_hi, t_lo) if outside else (t_lo, t_hi)
                texcoords = _pairs(np.stack([s_tex, t_first], -1), np.stack([s_tex, t_second], -1))
            v.primitives(c.GL_QUAD_STRIP, _pairs(first, second), normals, texcoords, normals_from)
    elif q.draw_style == GLU_POINT:
        v.glBegin(c.GL_POINTS)
        for j in range(stacks + 1):
            for i in range(slices):
                if q.normals != GLU_NONE:
                    _normal(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j])
                tex(i, j)
                _vertex(sin1b[j] * sin1a[i], sin1b[j] * cos1a[i], cos1b[j])
        v.glEnd()
    else:  # GLU_LINE and GLU_SILHOUETTE draw the same for a sphere
        for j in range(1, stacks):
            v.glBegin(c.GL_LINE_STRIP)
            for i in range(slices + 1):
                if q.normals == GLU_FLAT:
                    _normal(sin3a[i] * sin2b[j], cos3a[i] * sin2b[j], cos2b[j])
                elif q.normals == GLU_SMOOTH:
                    _normal(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j])
                tex(i, j)
                _vertex(sin1b[j] * sin1a[i], sin1b[j] * cos1a[i], cos1b[j])
            v.glEnd()
        for i in range(slices):
            v.glBegin(c.GL_LINE_STRIP)
            for j in range(stacks + 1):
                if q.normals == GLU_FLAT:
                    _normal(sin2a[i] * sin3b[j], cos2a[i] * sin3b[j], cos3b[j])
                elif q.normals == GLU_SMOOTH:
                    _normal(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j])
                tex(i, j)
                _vertex(sin1a[i] * sin1b[j], cos1a[i] * sin1b[j], cos1b[j])
            v.glEnd()


def _pairs(a, b):
    """a0, b0, a1, b1, ... along the second-to-last axis of two (..., n, k) arrays: quad strips'
    vertices, slice by slice."""
    return np.stack([a, b], -2).reshape(a.shape[:-2] + (2 * a.shape[-2], a.shape[-1]))


def _pole_fans(q, slices, stacks, radius, sin1a, cos1a, sin2a, cos2a, sin3a, cos3a,
               sin1b, cos1b, sin2b, cos2b, sin3b, cos3b):
    """The two end caps of an untextured filled sphere, as triangle fans around the poles."""
    outside = q.orientation == GLU_OUTSIDE
    for top in (True, False):
        j = 1 if top else stacks - 1
        s2, z_hi = sin1b[j], cos1b[j]
        if q.normals == GLU_FLAT:
            s3, c3 = (sin3b[1], cos3b[1]) if top else (sin3b[stacks], cos3b[stacks])
        else:
            s3, c3 = sin2b[j], cos2b[j]
        if q.normals == GLU_SMOOTH:
            pole = 0 if top else stacks
            k = min(pole, slices)  # quad.c indexes the slice cache by the stack here
            _normal(sin2a[k] * sin2b[pole], cos2a[k] * sin2b[pole], cos2b[pole])
        v.glBegin(c.GL_TRIANGLE_FAN)
        _vertex(0.0, 0.0, radius if top else -radius)
        reverse = outside if top else not outside
        for i in (range(slices, -1, -1) if reverse else range(slices + 1)):
            if q.normals == GLU_SMOOTH:
                _normal(sin2a[i] * s3, cos2a[i] * s3, c3)
            elif q.normals == GLU_FLAT:
                if reverse:
                    if i != slices:
                        _normal(sin3a[i + 1] * s3, cos3a[i + 1] * s3, c3)
                else:
                    _normal(sin3a[i] * s3, cos3a[i] * s3, c3)
            _vertex(s2 * sin1a[i], s2 * cos1a[i], z_hi)
        v.glEnd()


def partial_disk(q, inner, outer, slices, loops, start, sweep):
    if not valid(partial_disk, inner, outer, slices, loops):
        return q.error(GLU_INVALID_VALUE)
    slices = min(slices, CACHE_SIZE - 1)
    if sweep < -360.0 or sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start, sweep = start + sweep, -sweep
    slices2 = slices if sweep == 360.0 else slices + 1
    delta = f(outer - inner)
    offset = f(start / 180.0 * math.pi)
    angles = [f(float(offset) + ((math.pi * sweep) / 180.0) * i / slices) for i in range(slices + 1)]
    sin_c = [_sin(a) for a in angles]
    cos_c = [_cos(a) for a in angles]
    if sweep == 360.0:
        sin_c[slices], cos_c[slices] = sin_c[0], cos_c[0]
    outside = q.orientation == GLU_OUTSIDE
    if q.normals != GLU_NONE:
        _normal(0.0, 0.0, 1.0 if outside else -1.0)

    def radius(j):
        return f(outer - float(delta * (f(j) / f(loops))))

    def tex(r, i):
        if q.texture:
            t = f(float(r) / outer / 2)
            _tex(float(t * sin_c[i]) + 0.5, float(t * cos_c[i]) + 0.5)

    def ring(r):
        v.glBegin(c.GL_LINE_STRIP)
        for i in range(slices + 1):
            tex(r, i)
            _vertex(r * sin_c[i], r * cos_c[i], 0.0)
        v.glEnd()

    def spoke(i):
        v.glBegin(c.GL_LINE_STRIP)
        for j in range(loops + 1):
            r = radius(j)
            tex(r, i)
            _vertex(r * sin_c[i], r * cos_c[i], 0.0)
        v.glEnd()

    if q.draw_style == GLU_FILL:
        finish = loops
        if inner == 0.0:
            finish = loops - 1
            v.glBegin(c.GL_TRIANGLE_FAN)
            if q.texture:
                _tex(0.5, 0.5)
            _vertex(0.0, 0.0, 0.0)
            r_lo = radius(loops - 1)
            for i in (range(slices, -1, -1) if outside else range(slices + 1)):
                tex(r_lo, i)
                _vertex(r_lo * sin_c[i], r_lo * cos_c[i], 0.0)
            v.glEnd()
        sc, cc = np.array(sin_c, f), np.array(cos_c, f)
        if finish > 0:
            ends, texs = ([], []), ([], [])
            for j in range(finish):
                rs = (radius(j), radius(j + 1)) if outside else (radius(j + 1), radius(j))
                for k, r in enumerate(rs):
                    ends[k].append(np.stack([r * sc, r * cc, np.zeros(slices + 1)], 1))
                    t = f(float(r) / outer / 2)
                    texs[k].append(np.stack([(t * sc).astype(np.float64) + 0.5, (t * cc).astype(np.float64) + 0.5], 1))
            texcoords = _pairs(np.array(texs[0]), np.array(texs[1])) if q.texture else None
            v.primitives(c.GL_QUAD_STRIP, _pairs(np.array(ends[0]), np.array(ends[1])), None, texcoords)
    elif q.draw_style == GLU_POINT:
        v.glBegin(c.GL_POINTS)
        for i in range(slices2):
            for j in range(loops + 1):
                r = radius(j)
                tex(r, i)
                _vertex(r * sin_c[i], r * cos_c[i], 0.0)
        v.glEnd()
    elif q.draw_style == GLU_LINE:
        if inner == outer:
            v.glBegin(c.GL_LINE_STRIP)
            for i in range(slices + 1):
                if q.texture:
                    _tex(float(sin_c[i]) / 2 + 0.5, float(cos_c[i]) / 2 + 0.5)
                _vertex(inner * sin_c[i], inner * cos_c[i], 0.0)
            v.glEnd()
            return
        for j in range(loops + 1):
            ring(radius(j))
        for i in range(slices2):
            spoke(i)
    else:  # GLU_SILHOUETTE
        if sweep < 360.0:
            for i in (0, slices):
                spoke(i)
        for j in (0, loops):
            ring(radius(j))
            if inner == outer:
                break
