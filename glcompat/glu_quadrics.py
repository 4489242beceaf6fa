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


def cylinder(q, base, top, height, slices, stacks):
    slices = min(slices, CACHE_SIZE - 1)
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        return q.error(GLU_INVALID_VALUE)
    delta = f(base - top)
    length = f(math.sqrt(float(delta * delta + f(height) * f(height))))
    if length == 0.0:
        return q.error(GLU_INVALID_VALUE)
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
        for j in range(stacks):
            r_lo, r_hi, z_lo, z_hi = radius(j), radius(j + 1), z_at(j), z_at(j + 1)
            v.glBegin(c.GL_QUAD_STRIP)
            for i in range(slices + 1):
                normal(i)
                order = ((j, r_lo, z_lo), (j + 1, r_hi, z_hi))
                for jj, r, z in (order if q.orientation == GLU_OUTSIDE else order[::-1]):
                    tex(i, jj)
                    _vertex(r * sin1[i], r * cos1[i], z)
            v.glEnd()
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
    slices, stacks = min(slices, CACHE_SIZE - 1), min(stacks, CACHE_SIZE - 1)
    if slices < 2 or stacks < 1 or radius < 0.0:
        return q.error(GLU_INVALID_VALUE)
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
        for j in range(start, finish):
            z_lo, z_hi, s1, s2 = cos1b[j], cos1b[j + 1], sin1b[j], sin1b[j + 1]
            if q.normals == GLU_FLAT:
                s4, c4 = sin3b[j + 1], cos3b[j + 1]
            elif outside:
                s3, c3, s4, c4 = sin2b[j + 1], cos2b[j + 1], sin2b[j], cos2b[j]
            else:
                s3, c3, s4, c4 = sin2b[j], cos2b[j], sin2b[j + 1], cos2b[j + 1]
            v.glBegin(c.GL_QUAD_STRIP)
            for i in range(slices + 1):
                if q.normals == GLU_SMOOTH:
                    _normal(sin2a[i] * s3, cos2a[i] * s3, c3)
                if outside:
                    tex(i, j + 1)
                    _vertex(s2 * sin1a[i], s2 * cos1a[i], z_hi)
                else:
                    tex(i, j)
                    _vertex(s1 * sin1a[i], s1 * cos1a[i], z_lo)
                if q.normals == GLU_SMOOTH:
                    _normal(sin2a[i] * s4, cos2a[i] * s4, c4)
                elif q.normals == GLU_FLAT:
                    _normal(sin3a[i] * s4, cos3a[i] * s4, c4)
                if outside:
                    tex(i, j)
                    _vertex(s1 * sin1a[i], s1 * cos1a[i], z_lo)
                else:
                    tex(i, j + 1)
                    _vertex(s2 * sin1a[i], s2 * cos1a[i], z_hi)
            v.glEnd()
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
    slices = min(slices, CACHE_SIZE - 1)
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        return q.error(GLU_INVALID_VALUE)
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
        for j in range(finish):
            r_lo, r_hi = radius(j), radius(j + 1)
            v.glBegin(c.GL_QUAD_STRIP)
            for i in range(slices + 1):
                for r in ((r_lo, r_hi) if outside else (r_hi, r_lo)):
                    tex(r, i)
                    _vertex(r * sin_c[i], r * cos_c[i], 0.0)
            v.glEnd()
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
