"""GLUT's fonts read from freeglut's library: metrics as freeglut's tables give them (the values in
its fg_font_data.c and fg_stroke_*.c), the raster position glutBitmapString leaves, argument errors and
the error without the library.  What the fonts draw is compared with freeglut in
tests/programs/glut_text.py (test_classic_programs)."""
import ctypes.util

import numpy as np
import pytest

import glcompat
from glcompat import gl, glut, glut_fonts

pytestmark = pytest.mark.skipif(ctypes.util.find_library("glut") is None,
                                reason="freeglut is not installed (.ci/run installs libglut3.12)")


def test_metrics_are_freeglut_tables():
    assert [glut.glutBitmapHeight(f) for f in (glut.GLUT_BITMAP_8_BY_13, glut.GLUT_BITMAP_9_BY_15,
                                               glut.GLUT_BITMAP_TIMES_ROMAN_24)] == [14, 16, 29]
    assert {glut.glutBitmapWidth(glut.GLUT_BITMAP_9_BY_15, c) for c in range(32, 127)} == {9}
    assert glut.glutBitmapLength(glut.GLUT_BITMAP_8_BY_13, b"ab\nlonger") == 6 * 8   # the longest line
    assert glut.glutStrokeHeight(glut.GLUT_STROKE_ROMAN) == pytest.approx(152.381, abs=1e-3)
    assert glut.glutStrokeWidthf(glut.GLUT_STROKE_MONO_ROMAN, ord("A")) == pytest.approx(104.762, abs=1e-3)
    assert glut.glutStrokeWidth(glut.GLUT_STROKE_MONO_ROMAN, "A") == 105
    assert glut.glutStrokeLength(glut.GLUT_STROKE_MONO_ROMAN, "AB\nC") == 210


def test_bitmap_string_moves_the_raster_position_as_freeglut():
    with glcompat.create_context(64, 64):
        gl.glWindowPos2i(5, 40)
        glut.glutBitmapString(glut.GLUT_BITMAP_8_BY_13, b"ab\ncde")
        assert list(gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION))[:2] == [5 + 3 * 8, 40 - 14]
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 8)
        glut.glutBitmapCharacter(glut.GLUT_BITMAP_8_BY_13, ord("x"))
        assert gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT) == 8             # the pixel store is the program's
        assert np.asarray(glcompat.current_context().read_pixels())[..., :3].any()


@pytest.mark.parametrize("call,message", [
    (lambda: glut.glutBitmapCharacter(glut.GLUT_STROKE_ROMAN, 65), "must be a bitmap font"),
    (lambda: glut.glutStrokeCharacter(glut.GLUT_BITMAP_9_BY_15, 65), "must be a stroke font"),
    (lambda: glut.glutStrokeWidth(glut.GLUT_STROKE_ROMAN, 6.5), "character must be an int"),
    (lambda: glut.glutBitmapLength(glut.GLUT_BITMAP_9_BY_15, 12), "string must be bytes or str, got 12"),
])
def test_bad_arguments(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_without_freeglut_the_error_names_the_package(monkeypatch):
    monkeypatch.setattr(glut_fonts, "_LIBRARIES", ("libglut-missing.so.9",))
    font = glut_fonts.BitmapFont("GLUT_BITMAP_TEST", "fgFontFixed8x13")
    with pytest.raises(RuntimeError, match="install libglut3.12"):
        font.load()
