"""The accumulation buffer's state and errors (its images are compared with freeglut + Mesa in
test_classic_programs, programs/glut_redbook_accum.py: Mesa's EGL framebuffer objects have none)."""
import numpy as np
import pytest

import glcompat
from glcompat import gl


def test_clear_value_is_clamped_kept_by_accum_buffer_bit_and_queried():
    with glcompat.create_context(8, 8):
        gl.glClearAccum(0.25, -2.0, 3.0, 0.5)
        assert gl.glGetFloatv(gl.GL_ACCUM_CLEAR_VALUE).tolist() == [0.25, -1.0, 1.0, 0.5]
        gl.glPushAttrib(gl.GL_ACCUM_BUFFER_BIT)
        gl.glClearAccum(0, 0, 0, 0)
        gl.glPopAttrib()
        assert gl.glGetFloatv(gl.GL_ACCUM_CLEAR_VALUE).tolist() == [0.25, -1.0, 1.0, 0.5]
        assert gl.glGetIntegerv(gl.GL_ACCUM_RED_BITS) == 16


def test_load_and_return_round_trip_through_the_srgb_colour_buffer():
    """GL_LOAD 1 then GL_RETURN 1 gives back every 8-bit colour (linear values of 1/32767 steps
    are fine enough that sRGB 8-bit codes survive), and GL_RETURN obeys the colour mask."""
    with glcompat.create_context(16, 16) as ctx:
        ramp = np.arange(256, dtype=np.uint8).reshape(16, 16)
        image = np.stack([ramp, ramp[::-1], ramp.T, np.full_like(ramp, 255)], axis=-1)
        ctx.write_raw((0, 0, 16, 16), image)
        gl.glAccum(gl.GL_LOAD, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glAccum(gl.GL_RETURN, 1.0)
        assert np.abs(ctx.read_raw(0, 0, 16, 16).astype(int) - image).max() <= 1
        gl.glClearColor(0, 0, 0, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColorMask(True, False, True, False)
        gl.glAccum(gl.GL_RETURN, 1.0)
        got = ctx.read_raw(0, 0, 16, 16).astype(int)
        assert np.abs(got[..., 0] - image[..., 0]).max() <= 1 and not got[..., 1].any() and not got[..., 3].any()


def test_errors():
    with glcompat.create_context(8, 8):
        with pytest.raises(glcompat.GLError, match="op must be GL_ACCUM"):
            gl.glAccum(gl.GL_TEXTURE_2D, 1.0)
        gl.glBegin(gl.GL_POINTS)
        gl.glAccum(gl.GL_ACCUM, 1.0)          # between glBegin and glEnd: raised at glEnd, as PyOpenGL
        with pytest.raises(glcompat.GLError, match="glAccum is not allowed between glBegin and glEnd"):
            gl.glEnd()
        with pytest.raises(ValueError, match="finite"):
            gl.glAccum(gl.GL_MULT, float("nan"))
