"""Matrix stacks and coordinate transformation: glMatrixMode ... glViewport, glDepthRange."""

from .. import constants as c
from .. import matrix as m
from ..errors import record
from .common import NOTHING, RASTER, UNIFORMS, assign, check_enum, checked, commit, finite_numbers, number_array, real

MATRIX_MODES = (c.GL_MODELVIEW, c.GL_PROJECTION, c.GL_TEXTURE)


def _stack(ctx):
    return ctx.stacks[ctx.state.transform.matrix_mode]


def _changing_matrix(name):
    """changing(name, NOTHING) for the calls that change the current matrix: a modelview change
    between immediate-mode primitives lets them wait for the next flush where the renderer can
    carry it (Renderer.carry_modelview); other matrices, or where it cannot, draw them first."""
    ctx = checked(name)
    if ctx is not None and not (ctx.state.transform.matrix_mode == c.GL_MODELVIEW and ctx.renderer.carry_modelview()):
        commit(ctx, NOTHING)
    return ctx


def glMatrixMode(mode):
    ctx = checked("glMatrixMode")   # no draw depends on it: no flush
    if ctx and check_enum(ctx, "glMatrixMode", mode, MATRIX_MODES, "mode"):
        ctx.state.transform.matrix_mode = int(mode)


def glLoadIdentity():
    ctx = _changing_matrix("glLoadIdentity")
    if ctx:
        _stack(ctx).load(m.identity())


def _matrix_arg(name, values):
    try:
        return m.from_gl(number_array(name, values))
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name}: {exc}") from None


def _matrix_call(name, op, transpose=False):
    """glLoadMatrix / glMultMatrix and their transpose forms: ``op`` is the stack's load or mult."""
    def call(matrix):
        ctx = _changing_matrix(name)
        if ctx:
            mat = _matrix_arg(name, matrix)
            getattr(_stack(ctx), op)(mat.T.copy() if transpose else mat)
    call.__name__ = call.__qualname__ = name
    return call


glLoadMatrixf, glLoadMatrixd = _matrix_call("glLoadMatrixf", "load"), _matrix_call("glLoadMatrixd", "load")
glMultMatrixf, glMultMatrixd = _matrix_call("glMultMatrixf", "mult"), _matrix_call("glMultMatrixd", "mult")
glLoadTransposeMatrixf = _matrix_call("glLoadTransposeMatrixf", "load", transpose=True)
glLoadTransposeMatrixd = _matrix_call("glLoadTransposeMatrixd", "load", transpose=True)
glMultTransposeMatrixf = _matrix_call("glMultTransposeMatrixf", "mult", transpose=True)
glMultTransposeMatrixd = _matrix_call("glMultTransposeMatrixd", "mult", transpose=True)


def _multiplier(name, build, nargs):
    def call(*args):
        if len(args) != nargs:
            raise TypeError(f"{name} takes {nargs} arguments, got {len(args)}")
        ctx = _changing_matrix(name)
        if ctx:
            mat = build(*finite_numbers(ctx, name, args))
            if mat is not None:
                _stack(ctx).mult(mat)
    call.__name__ = call.__qualname__ = name
    return call


glTranslatef = _multiplier("glTranslatef", m.translate, 3)
glTranslated = _multiplier("glTranslated", m.translate, 3)
glScalef = _multiplier("glScalef", m.scale, 3)
glScaled = _multiplier("glScaled", m.scale, 3)
glRotatef = _multiplier("glRotatef", m.rotate, 4)
glRotated = _multiplier("glRotated", m.rotate, 4)


def _volume(name, build):
    def call(left, right, bottom, top, near, far):
        ctx = checked(name)
        if not ctx:
            return
        l, r, b, t, n, f = finite_numbers(ctx, name, (left, right, bottom, top, near, far))
        if l == r or b == t or n == f or (build is m.frustum and (n <= 0 or f <= 0)):
            return record(ctx, c.GL_INVALID_VALUE, name,
                          f"needs left != right, bottom != top, near != far"
                          f"{' and near, far > 0' if build is m.frustum else ''}; got {l, r, b, t, n, f}")
        _changing_matrix(name)   # the arguments are good: the matrix changes
        _stack(ctx).mult(build(l, r, b, t, n, f))
    call.__name__ = call.__qualname__ = name
    return call


glFrustum = _volume("glFrustum", m.frustum)
glOrtho = _volume("glOrtho", m.ortho)


def glPushMatrix():
    ctx = checked("glPushMatrix")   # the current matrix stays what it is: Mesa draws nothing here
    if ctx and not _stack(ctx).push():
        record(ctx, c.GL_STACK_OVERFLOW, "glPushMatrix",
               f"the matrix stack is full ({_stack(ctx).max_depth} entries)")


def glPopMatrix():
    ctx = checked("glPopMatrix")
    if not ctx:
        return
    stack = _stack(ctx)
    if stack.depth <= 1:
        return record(ctx, c.GL_STACK_UNDERFLOW, "glPopMatrix", "the matrix stack holds only one matrix")
    if stack.touched:   # Mesa draws at a pop where a matrix call reached the top since its push
        _changing_matrix("glPopMatrix")
    stack.pop()


def glViewport(x, y, width, height):
    ctx = checked("glViewport")
    if not ctx:
        return
    x, y, width, height = (_int("glViewport", v) for v in (x, y, width, height))
    if width < 0 or height < 0:
        return record(ctx, c.GL_INVALID_VALUE, "glViewport",
                      f"width and height must be >= 0, got {width} x {height}")
    limit = 16384  # GL_MAX_VIEWPORT_DIMS: larger values are clamped, as GL says
    viewport = (x, y, min(width, limit), min(height, limit))
    assign(ctx, ctx.state.viewport, "viewport", viewport, (RASTER, UNIFORMS))   # points take its size as uniforms


def glDepthRange(near, far):
    ctx = checked("glDepthRange")
    if ctx:
        n, f = finite_numbers(ctx, "glDepthRange", (near, far))
        assign(ctx, ctx.state.viewport, "depth_range", (min(max(n, 0.0), 1.0), min(max(f, 0.0), 1.0)), RASTER)


glDepthRangef = glDepthRange


def _int(name, v):
    """GLint arguments: Python ints and numpy integers (floats truncate, as a C cast does)."""
    try:
        return int(real(v))
    except (TypeError, ValueError, OverflowError):
        raise TypeError(f"{name}: expected an integer, got {v!r}") from None


__all__ = [n for n in globals() if n.startswith("gl")]
