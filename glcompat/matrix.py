"""Matrix arithmetic in float64 and the GL matrix stacks.

Matrices are numpy (4, 4) float64 arrays in mathematical (row-major) layout, M @ v with column
vectors.  GL hands matrices around column-major, so loading a GL array is ``reshape(4, 4).T``.
The formulas are those of the GL 2.1 man pages (glRotate, glFrustum, glOrtho) and of SGI's GLU.
"""
import math

import numpy as np

IDENTITY = np.eye(4)


def from_gl(values):
    """A 16-element column-major GL matrix (flat or 4x4 in PyOpenGL's layout) as a 4x4 float64."""
    a = np.asarray(values, dtype=np.float64)
    if a.size != 16:
        raise ValueError(f"a matrix needs 16 values, got {a.size} (shape {a.shape})")
    return a.reshape(4, 4).T.copy()


def to_gl(m):
    """The matrix as PyOpenGL returns it from glGet: row i of the result is column i of M."""
    return np.ascontiguousarray(m.T)


_EYE = np.eye(4)


def translate(x, y, z):
    m = _EYE.copy()
    m[0, 3], m[1, 3], m[2, 3] = x, y, z
    return m


def scale(x, y, z):
    return np.diag((float(x), float(y), float(z), 1.0))


def rotate(angle_deg, x, y, z):
    """glRotate as Mesa computes it: an axis with two coordinates exactly 0 is that coordinate axis,
    whatever the third (infinite or NaN too: Mesa tests only its sign); any other axis is normalized,
    and one shorter than 1e-4 leaves the matrix alone (returns None).  A NaN there, or a NaN or
    infinite angle, makes a NaN matrix: nothing is drawn."""
    nonzero = [v for v in (x, y, z) if v != 0.0]
    if len(nonzero) == 1:
        x, y, z = (0.0 if v == 0.0 else (-1.0 if v < 0.0 else 1.0) for v in (x, y, z))
    else:
        norm = math.sqrt(x * x + y * y + z * z)
        if norm <= 1.0e-4:
            return None
        x, y, z = x / norm, y / norm, z / norm
    a = math.radians(angle_deg)
    c, s = (math.cos(a), math.sin(a)) if math.isfinite(a) else (math.nan, math.nan)
    t = 1.0 - c
    m = np.eye(4)
    m[:3, :3] = (
        (x * x * t + c, x * y * t - z * s, x * z * t + y * s),
        (y * x * t + z * s, y * y * t + c, y * z * t - x * s),
        (x * z * t - y * s, y * z * t + x * s, z * z * t + c),
    )
    return m


def frustum(l, r, b, t, n, f):
    m = np.zeros((4, 4))
    m[0, 0] = 2.0 * n / (r - l)
    m[0, 2] = (r + l) / (r - l)
    m[1, 1] = 2.0 * n / (t - b)
    m[1, 2] = (t + b) / (t - b)
    m[2, 2] = -(f + n) / (f - n)
    m[2, 3] = -2.0 * f * n / (f - n)
    m[3, 2] = -1.0
    return m


def ortho(l, r, b, t, n, f):
    m = np.eye(4)
    m[0, 0] = 2.0 / (r - l)
    m[1, 1] = 2.0 / (t - b)
    m[2, 2] = -2.0 / (f - n)
    m[0, 3] = -(r + l) / (r - l)
    m[1, 3] = -(t + b) / (t - b)
    m[2, 3] = -(f + n) / (f - n)
    return m


def perspective(fovy, aspect, n, f):
    """gluPerspective as SGI's libGLU computes it (degenerate input leaves the matrix alone: None)."""
    half = math.radians(fovy / 2.0)
    dz = f - n
    s = math.sin(half)
    if dz == 0 or s == 0 or aspect == 0:
        return None
    cot = math.cos(half) / s
    m = np.zeros((4, 4))
    m[0, 0] = cot / aspect
    m[1, 1] = cot
    m[2, 2] = -(f + n) / dz
    m[3, 2] = -1.0
    m[2, 3] = -2.0 * n * f / dz
    return m


def look_at(eye, center, up):
    """gluLookAt: forward and side normalized, up recomputed, then a translation by -eye (in Python
    floats: a 4 x 4 of numpy calls costs several times more here)."""
    ex, ey, ez = (float(v) for v in eye)
    fx, fy, fz = _normalized((float(center[0]) - ex, float(center[1]) - ey, float(center[2]) - ez))
    ux, uy, uz = (float(v) for v in up)
    sx, sy, sz = _normalized((fy * uz - fz * uy, fz * ux - fx * uz, fx * uy - fy * ux))
    vx, vy, vz = sy * fz - sz * fy, sz * fx - sx * fz, sx * fy - sy * fx
    return np.array(((sx, sy, sz, -sx * ex - sy * ey - sz * ez),
                     (vx, vy, vz, -vx * ex - vy * ey - vz * ez),
                     (-fx, -fy, -fz, fx * ex + fy * ey + fz * ez),
                     (0.0, 0.0, 0.0, 1.0)))


def _normalized(v):
    """A 3-vector (a tuple) over its length; the zero vector as it is."""
    n = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return (v[0] / n, v[1] / n, v[2] / n) if n else tuple(v)


def identity():
    """A new 4 x 4 identity (a copy: cheaper than np.eye)."""
    return _EYE.copy()


def gl_bytes(m):
    """A matrix as GLSL takes it: float32, column-major bytes."""
    return m.T.astype(np.float32).tobytes()


def is_identity(m):
    return bool(np.array_equal(m, _EYE))


def project(obj, model, proj, viewport):
    """gluProject; None where the point is at w == 0 (GLU returns GL_FALSE)."""
    v = proj @ (model @ np.array([obj[0], obj[1], obj[2], 1.0]))
    if v[3] == 0.0:
        return None
    v = v[:3] / v[3] * 0.5 + 0.5
    return (viewport[0] + v[0] * viewport[2], viewport[1] + v[1] * viewport[3], v[2])


def unproject(win, model, proj, viewport):
    """gluUnProject; None where the matrix is singular or the result has w == 0."""
    m = proj @ model
    if abs(np.linalg.det(m)) < 1e-300:
        return None
    v = np.array([(win[0] - viewport[0]) / viewport[2], (win[1] - viewport[1]) / viewport[3], win[2], 1.0])
    v[:3] = v[:3] * 2.0 - 1.0
    out = np.linalg.inv(m) @ v
    if out[3] == 0.0:
        return None
    return tuple(float(x) for x in out[:3] / out[3])


class MatrixStack:
    """One GL matrix stack; ``top`` is the current matrix.  Push/pop return False on over/underflow."""

    def __init__(self, depth):
        self.max_depth = depth
        self._stack = [np.eye(4)]
        self._touched = [False]   # per entry: has a load or mult reached it since its push?
        self.serial = 0  # bumped on every change, so renderers can cache derived matrices
        self._derived = {}   # name -> (serial, what derived() made of the top then)

    @property
    def top(self):
        return self._stack[-1]

    @property
    def depth(self):
        return len(self._stack)

    @property
    def touched(self):
        """Has a matrix call reached the top since it was pushed (even one that left it equal)?"""
        return self._touched[-1]

    def derived(self, name, make):
        """``make(top)``, made once per change of the top (a uniform's bytes, a test of the matrix)."""
        entry = self._derived.get(name)
        if entry is None or entry[0] != self.serial:
            entry = self._derived[name] = (self.serial, make(self._stack[-1]))
        return entry[1]

    def load(self, m):
        self._stack[-1] = m
        self._touched[-1] = True
        self.serial += 1

    def stand_in(self, m):
        """Put ``m`` on top for a while (a renderer drawing under another matrix, then putting the
        top back): as load, but no matrix call has reached the top."""
        self._stack[-1] = m
        self.serial += 1

    def mult(self, m):
        self._stack[-1] = np.dot(self._stack[-1], m)   # (np.dot: a third of @'s overhead on 4 x 4)
        self._touched[-1] = True
        self.serial += 1

    def push(self):
        if len(self._stack) >= self.max_depth:
            return False
        self._stack.append(self._stack[-1].copy())
        self._touched.append(False)
        return True

    def pop(self):
        if len(self._stack) <= 1:
            return False
        self._stack.pop()
        self._touched.pop()
        self.serial += 1
        return True
