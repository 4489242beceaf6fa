"""Chapter-style scenes and GLU quadrics, timed on glcompat and on PyOpenGL + Mesa in the same run
(the rows of ``python -m glcompat.bench`` that issue-style goals are read from: the median ratio
of the scenes' frame times, and the time of a quadric call against libGLU's).

Each scene is written once for either GL: ``setup(g, u)`` makes its textures, ``draw(g, u, state)``
draws one frame.  A frame is glClear, the scene and glFinish; the figure is the best of several
frames after one to warm up (the first frame compiles programs: see the first-frame rows).
"""
import math
import time

import numpy as np


def _texture(g, size=128, mipmaps=False, u=None, alpha=False):
    y, x = np.mgrid[0:size, 0:size]
    checker = (((x // 16) + (y // 16)) % 2).astype(np.float64)
    rgba = np.stack([0.3 + 0.7 * checker, 0.5 + 0.5 * np.sin(x / 9.0), 0.6 * (1 - checker) + 0.2,
                     np.clip(1.0 - np.hypot(x - size / 2, y - size / 2) / (size / 2), 0, 1) if alpha
                     else np.ones_like(checker)], -1)
    texels = (rgba * 255).astype(np.uint8)
    name = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, name)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_LINEAR)
    if mipmaps:
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR_MIPMAP_LINEAR)
        u.gluBuild2DMipmaps(g.GL_TEXTURE_2D, g.GL_RGBA, size, size, g.GL_RGBA, g.GL_UNSIGNED_BYTE, texels)
    else:
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR)
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA, size, size, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, texels)
    return name


def _view(g, u, eye=(0.0, 1.0, 4.0)):
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    u.gluPerspective(45.0, 1.0, 0.5, 30.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    u.gluLookAt(*eye, 0, 0, 0, 0, 1, 0)


def _quad(g, x0, y0, x1, y1, z=0.0, s=1.0):
    g.glBegin(g.GL_QUADS)
    g.glTexCoord2f(0, 0); g.glVertex3f(x0, y0, z)
    g.glTexCoord2f(s, 0); g.glVertex3f(x1, y0, z)
    g.glTexCoord2f(s, s); g.glVertex3f(x1, y1, z)
    g.glTexCoord2f(0, s); g.glVertex3f(x0, y1, z)
    g.glEnd()


def textured_quad(g, u):
    tex = _texture(g)

    def draw():
        _view(g, u)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glBindTexture(g.GL_TEXTURE_2D, tex)
        g.glColor3f(1, 1, 1)
        _quad(g, -1, -1, 1, 1)
    return draw


def mipmapped_floor(g, u):
    tex = _texture(g, 256, True, u)

    def draw():
        _view(g, u, (0.0, 0.6, 3.0))
        g.glEnable(g.GL_TEXTURE_2D)
        g.glBindTexture(g.GL_TEXTURE_2D, tex)
        g.glColor3f(1, 1, 1)
        for i in range(8):
            for j in range(8):
                g.glBegin(g.GL_QUADS)
                for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    g.glTexCoord2f(2.0 * (i + di), 2.0 * (j + dj))
                    g.glVertex3f(-8 + 2 * (i + di), -0.5, 2 - 3 * (j + dj))
                g.glEnd()
    return draw


def sphere_map(g, u):
    tex = _texture(g)
    q = u.gluNewQuadric()

    def draw():
        _view(g, u)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glBindTexture(g.GL_TEXTURE_2D, tex)
        for coord in (g.GL_S, g.GL_T):
            g.glTexGeni(coord, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP)
        g.glEnable(g.GL_TEXTURE_GEN_S)
        g.glEnable(g.GL_TEXTURE_GEN_T)
        u.gluSphere(q, 1.2, 32, 24)
        g.glDisable(g.GL_TEXTURE_GEN_S)
        g.glDisable(g.GL_TEXTURE_GEN_T)
    return draw


def fogged_corridor(g, u):
    def draw():
        _view(g, u, (0.0, 0.0, 2.0))
        g.glEnable(g.GL_FOG)
        g.glFogi(g.GL_FOG_MODE, g.GL_EXP2)
        g.glFogf(g.GL_FOG_DENSITY, 0.15)
        g.glFogfv(g.GL_FOG_COLOR, (0.5, 0.5, 0.6, 1.0))
        for k in range(20):
            g.glColor3f(0.9, 0.3 + 0.03 * k, 0.2)
            _quad(g, -1.5 + 0.1 * k, -1, -0.5 + 0.1 * k, 1, -1.0 * k)
        g.glDisable(g.GL_FOG)
    return draw


def blend_grid(g, u):
    factors = (g.GL_ZERO, g.GL_ONE, g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA, g.GL_DST_COLOR)

    def draw():
        g.glMatrixMode(g.GL_PROJECTION)
        g.glLoadIdentity()
        g.glOrtho(0, 5, 0, 5, -1, 1)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glLoadIdentity()
        g.glColor4f(0.2, 0.4, 0.8, 1.0)
        _quad(g, 0, 0, 5, 5)
        g.glEnable(g.GL_BLEND)
        for i, src in enumerate(factors):
            for j, dst in enumerate(factors):
                g.glBlendFunc(src, dst)
                g.glColor4f(0.9, 0.6, 0.1, 0.5)
                _quad(g, i + 0.1, j + 0.1, i + 0.9, j + 0.9)
        g.glDisable(g.GL_BLEND)
    return draw


def _billboards(g, tex, points, sizes, alphas):
    g.glEnable(g.GL_TEXTURE_2D)
    g.glBindTexture(g.GL_TEXTURE_2D, tex)
    g.glEnable(g.GL_BLEND)
    g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
    g.glDepthMask(g.GL_FALSE)
    g.glBegin(g.GL_QUADS)
    for (x, y, z), s, a in zip(points, sizes, alphas):
        g.glColor4f(0.8, 0.8, 0.85, a)
        g.glTexCoord2f(0, 0); g.glVertex3f(x - s, y - s, z)
        g.glTexCoord2f(1, 0); g.glVertex3f(x + s, y - s, z)
        g.glTexCoord2f(1, 1); g.glVertex3f(x + s, y + s, z)
        g.glTexCoord2f(0, 1); g.glVertex3f(x - s, y + s, z)
    g.glEnd()
    g.glDepthMask(g.GL_TRUE)
    g.glDisable(g.GL_BLEND)


def smoke(g, u):
    tex = _texture(g, 64, alpha=True)
    rng = np.random.default_rng(4)
    points = [tuple(p) for p in rng.normal(0, 0.4, (200, 3)) + (0, 0.5, 0)]
    sizes = list(rng.uniform(0.1, 0.3, 200))
    alphas = list(rng.uniform(0.2, 0.6, 200))

    def draw():
        _view(g, u)
        _billboards(g, tex, points, sizes, alphas)
    return draw


def vapor_trail(g, u):
    tex = _texture(g, 64, alpha=True)
    t = np.linspace(0, 1, 300)
    points = [(2.5 * math.cos(3 * v) * v, 1.5 * v - 0.7, -1.5 * math.sin(3 * v)) for v in t]
    sizes = list(0.03 + 0.12 * t)
    alphas = list(0.8 * (1 - t))

    def draw():
        _view(g, u)
        _billboards(g, tex, points, sizes, alphas)
    return draw


def _lights(g):
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glEnable(g.GL_LIGHT1)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    g.glLightfv(g.GL_LIGHT1, g.GL_POSITION, (-2.0, 1.0, 1.0, 1.0))
    g.glLightfv(g.GL_LIGHT1, g.GL_DIFFUSE, (0.4, 0.4, 0.8, 1.0))
    g.glEnable(g.GL_COLOR_MATERIAL)
    g.glEnable(g.GL_DEPTH_TEST)


def lit_spheres(g, u):
    q = u.gluNewQuadric()

    def draw():
        _view(g, u, (0.0, 0.0, 6.0))
        _lights(g)
        for i in range(9):
            g.glPushMatrix()
            g.glTranslatef((i % 3 - 1) * 1.5, (i // 3 - 1) * 1.5, 0)
            g.glColor3f(0.3 + 0.07 * i, 0.5, 0.8 - 0.07 * i)
            u.gluSphere(q, 0.6, 24, 16)
            g.glPopMatrix()
        g.glDisable(g.GL_LIGHTING)
        g.glDisable(g.GL_DEPTH_TEST)
    return draw


def lit_textured_fogged_spheres(g, u):
    tex = _texture(g)
    q = u.gluNewQuadric()
    u.gluQuadricTexture(q, g.GL_TRUE)

    def draw():
        _view(g, u)
        _lights(g)
        g.glEnable(g.GL_FOG)
        g.glFogf(g.GL_FOG_DENSITY, 0.2)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glBindTexture(g.GL_TEXTURE_2D, tex)
        for i in range(3):
            g.glPushMatrix()
            g.glTranslatef(1.2 * (i - 1), 0, -1.0 * i)
            g.glColor3f(1, 1, 1)
            u.gluSphere(q, 0.5, 24, 16)
            g.glPopMatrix()
        g.glDisable(g.GL_LIGHTING)
        g.glDisable(g.GL_FOG)
        g.glDisable(g.GL_DEPTH_TEST)
    return draw


def dot3_bumps(g, u):
    tex = _texture(g)
    normals = np.zeros((64, 64, 3), np.uint8)
    y, x = np.mgrid[0:64, 0:64]
    n = np.stack([np.sin(x / 4.0) * 0.5, np.cos(y / 5.0) * 0.5, np.ones((64, 64))], -1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    normals[:] = ((n * 0.5 + 0.5) * 255).astype(np.uint8)
    g.glActiveTexture(g.GL_TEXTURE0)
    bump = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, bump)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR)
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 64, 64, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, normals)

    def draw():
        _view(g, u)
        g.glActiveTexture(g.GL_TEXTURE0)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glBindTexture(g.GL_TEXTURE_2D, bump)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_COMBINE)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_RGB, g.GL_DOT3_RGB)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE0_RGB, g.GL_TEXTURE)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE1_RGB, g.GL_PRIMARY_COLOR)
        g.glActiveTexture(g.GL_TEXTURE1)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glBindTexture(g.GL_TEXTURE_2D, tex)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_MODULATE)
        g.glColor3f(0.5 + 0.4, 0.5 + 0.2, 0.5 + 0.4)   # the light vector, range-compressed
        g.glBegin(g.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            g.glMultiTexCoord2f(g.GL_TEXTURE0, 2 * s, 2 * t)
            g.glMultiTexCoord2f(g.GL_TEXTURE1, s, t)
            g.glVertex3f(2 * s - 1, 2 * t - 1, 0)
        g.glEnd()
        g.glDisable(g.GL_TEXTURE_2D)
        g.glActiveTexture(g.GL_TEXTURE0)
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_MODULATE)
    return draw


SCENES = (("9.5 a textured quad", textured_quad), ("9.5 a mipmapped floor of 64 quads", mipmapped_floor),
          ("9.6 a sphere-mapped sphere", sphere_map), ("9.9 20 quads in EXP2 fog", fogged_corridor),
          ("9.8 a grid of 25 blend-factor pairs", blend_grid), ("9.12 200 smoke billboards", smoke),
          ("9.13 a vapor trail of 300 billboards", vapor_trail), ("nine lit quadric spheres", lit_spheres),
          ("three lit, textured, fogged spheres", lit_textured_fogged_spheres),
          ("9.7 DOT3 bumps under a texture", dot3_bumps))


def _frame_ms(g, draw, frames):
    times = []
    for _ in range(frames + 1):
        start = time.perf_counter()
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        draw()
        g.glFinish()
        times.append(time.perf_counter() - start)
    return min(times[1:]) * 1e3


QUADRICS = (("gluSphere 24 x 16", lambda u, q: u.gluSphere(q, 1.0, 24, 16)),
            ("gluCylinder 24 x 4", lambda u, q: u.gluCylinder(q, 1.0, 0.5, 2.0, 24, 4)),
            ("gluDisk 24 x 4", lambda u, q: u.gluDisk(q, 0.2, 1.0, 24, 4)))


def _quadric_us(g, u, call, calls, frames):
    q = u.gluNewQuadric()
    u.gluQuadricNormals(q, u.GLU_SMOOTH)
    best = math.inf
    for _ in range(frames + 1):
        start = time.perf_counter()
        for _ in range(calls):
            call(u, q)
        g.glFinish()
        best = min(best, time.perf_counter() - start)
    return best / calls * 1e6


def run(baseline, GL, GLU, quick=False):
    """Rows (name, Mesa, glcompat, note) of the scenes (ms per frame) and the quadrics (us per call)."""
    import glcompat
    from glcompat import gl as cgl, glu as cglu

    frames, calls = (2, 20) if quick else (5, 200)
    rows = []
    for name, make in SCENES:
        times = []
        for g, u, session in ((GL, GLU, lambda: baseline.session(256, 256)),
                              (cgl, cglu, lambda: glcompat.create_context(256, 256))):
            with session():
                times.append(_frame_ms(g, make(g, u), frames))
        rows.append((f"chapter scene: {name}, ms per frame", times[0], times[1], ""))
    ratios = [ours / mesa for _, mesa, ours, _ in rows]
    rows.append((f"chapter scenes: the median of the {len(ratios)} ratios glcompat / Mesa", float("nan"),
                 float(np.median(ratios)), f"range {min(ratios):.2f}-{max(ratios):.2f} (the goal: a median <= 1, "
                                          "none above 2)"))
    for name, call in QUADRICS:
        times = []
        for g, u, session in ((GL, GLU, lambda: baseline.session(64, 64)),
                              (cgl, cglu, lambda: glcompat.create_context(64, 64))):
            with session():
                times.append(_quadric_us(g, u, call, calls, frames))
        rows.append((f"{name}, us per call (libGLU through PyOpenGL against glcompat's)", times[0], times[1], ""))
    return rows
