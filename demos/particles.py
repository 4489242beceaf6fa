"""Billboards for the smoke (9.12) and vapor-trail (9.13) demos: an active list of particles, each
with a position, an orientation, a size and an age, drawn as camera-facing textured quads."""
import numpy as np

from glcompat import gl


def soft_blob(n=64, alpha_only=False):
    """A round puff: luminance-alpha with some grain, or alpha alone (the vapor trail's)."""
    y, x = (np.mgrid[0:n, 0:n] + 0.5) / n * 2 - 1
    r = np.sqrt(x * x + y * y)
    rng = np.random.default_rng(4)
    alpha = np.clip(1 - r, 0, 1) ** 1.5 * (0.75 + 0.25 * rng.random((n, n)))
    a = (alpha * 255).astype(np.uint8)
    if alpha_only:
        return a[..., None]
    lum = (200 + 55 * np.clip(1 - r, 0, 1)).astype(np.uint8)
    return np.stack([lum, a], -1)


class Particle:
    __slots__ = ("position", "velocity", "angle", "size", "age", "life")

    def __init__(self, position, velocity, angle, size, life):
        self.position = np.array(position, np.float64)
        self.velocity = np.array(velocity, np.float64)
        self.angle, self.size, self.age, self.life = angle, size, 0.0, life


def step(active, dt, grow, drag=0.0):
    """Age and move every particle; the ones past their life leave the active list."""
    for p in active:
        p.age += dt
        p.position += p.velocity * dt
        p.velocity *= (1.0 - drag * dt)
        p.size += grow * dt
    active[:] = [p for p in active if p.age < p.life]


def draw_billboards(active, color, fade):
    """Camera-facing quads: the modelview's inverse rotation turns each quad towards the eye."""
    mv = np.array(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX), dtype=np.float64).T
    right, up = mv[0, :3], mv[1, :3]
    gl.glDepthMask(gl.GL_FALSE)
    gl.glBegin(gl.GL_QUADS)
    for p in sorted(active, key=lambda q: -float((mv @ np.append(q.position, 1))[2])):
        c, s = np.cos(p.angle), np.sin(p.angle)
        r, u = (right * c + up * s) * p.size, (up * c - right * s) * p.size
        gl.glColor4f(*color, max(0.0, 1.0 - p.age / p.life) * fade)
        for (tx, ty), (a, b) in zip(((0, 0), (1, 0), (1, 1), (0, 1)), ((-1, -1), (1, -1), (1, 1), (-1, 1))):
            gl.glTexCoord2f(tx, ty)
            gl.glVertex3f(*(p.position + a * r + b * u))
    gl.glEnd()
    gl.glDepthMask(gl.GL_TRUE)
