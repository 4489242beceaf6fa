"""GLUT's bitmap and stroke fonts, drawn as freeglut 3.x draws them (its fg_font.c), with freeglut's
own glyph tables: read at run time, through ctypes, from the data symbols the installed freeglut
library exports (fgFontFixed8x13 ... fgStrokeMonoRoman; the structures are fg_internal.h's).

A bitmap character is one glBitmap at the raster position (pixel store: rows byte aligned, most
significant bit first), which moves it on by the glyph's width; a stroke character is a
GL_LINE_STRIP per stroke in font units (about 120 high for Roman) and a glTranslatef by its width.
"""
import ctypes
import ctypes.util

import numpy as np

from . import context as _context
from . import gl
from .pixels import UnpackState

PACKAGE = "libglut3.12"      # Debian's freeglut 3.x runtime
_LIBRARIES = ("libglut.so.3", "libglut.so.3.12", "glut")


class _Font(ctypes.Structure):
    _fields_ = [("name", ctypes.c_char_p), ("quantity", ctypes.c_int), ("height", ctypes.c_int),
                ("characters", ctypes.POINTER(ctypes.POINTER(ctypes.c_ubyte))),
                ("xorig", ctypes.c_float), ("yorig", ctypes.c_float)]


class _StrokeVertex(ctypes.Structure):
    _fields_ = [("x", ctypes.c_float), ("y", ctypes.c_float)]


class _StrokeStrip(ctypes.Structure):
    _fields_ = [("number", ctypes.c_int), ("vertices", ctypes.POINTER(_StrokeVertex))]


class _StrokeChar(ctypes.Structure):
    _fields_ = [("right", ctypes.c_float), ("number", ctypes.c_int), ("strips", ctypes.POINTER(_StrokeStrip))]


class _StrokeFont(ctypes.Structure):
    _fields_ = [("name", ctypes.c_char_p), ("quantity", ctypes.c_int), ("height", ctypes.c_float),
                ("characters", ctypes.POINTER(ctypes.POINTER(_StrokeChar)))]


def _library():
    for name in _LIBRARIES:
        path = ctypes.util.find_library(name) if name == "glut" else name
        try:
            if path:
                return ctypes.CDLL(path)
        except OSError:
            continue
    raise RuntimeError(f"GLUT's fonts are read from the freeglut library, which is not installed: "
                       f"install {PACKAGE} (apt-get install {PACKAGE})")


class _FontHandle:
    """A GLUT font handle: its glyphs are read from freeglut's library on first use."""

    def __init__(self, handle, symbol):
        self.handle, self.symbol, self._glyphs = handle, symbol, None

    def __repr__(self):
        return self.handle

    def load(self):
        if self._glyphs is None:
            self._glyphs = self._read(_library())
        return self._glyphs


class BitmapFont(_FontHandle):
    """GLUT_BITMAP_8_BY_13 ...: (height, xorig, yorig, glyphs), glyphs[c] = (width, bytes of height
    rows, bottom row first)."""

    def _read(self, library):
        font = _Font.in_dll(library, self.symbol)
        glyphs = []
        for code in range(font.quantity):
            face = font.characters[code]
            glyphs.append((face[0], bytes(face[1:1 + font.height * -(-face[0] // 8)])))
        return font.height, font.xorig, font.yorig, glyphs


class StrokeFont(_FontHandle):
    """GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN: (height, glyphs), glyphs[c] = (width, strokes as
    lists of (x, y)) or None."""

    def _read(self, library):
        font = _StrokeFont.in_dll(library, self.symbol)
        return font.height, [_stroke_char(font.characters[code]) for code in range(font.quantity)]


def _stroke_char(pointer):
    if not pointer:
        return None
    char = pointer[0]
    strips = [[(char.strips[i].vertices[j].x, char.strips[i].vertices[j].y) for j in range(char.strips[i].number)]
              for i in range(char.number)]
    return char.right, strips


GLUT_BITMAP_8_BY_13 = BitmapFont("GLUT_BITMAP_8_BY_13", "fgFontFixed8x13")
GLUT_BITMAP_9_BY_15 = BitmapFont("GLUT_BITMAP_9_BY_15", "fgFontFixed9x15")
GLUT_BITMAP_TIMES_ROMAN_10 = BitmapFont("GLUT_BITMAP_TIMES_ROMAN_10", "fgFontTimesRoman10")
GLUT_BITMAP_TIMES_ROMAN_24 = BitmapFont("GLUT_BITMAP_TIMES_ROMAN_24", "fgFontTimesRoman24")
GLUT_BITMAP_HELVETICA_10 = BitmapFont("GLUT_BITMAP_HELVETICA_10", "fgFontHelvetica10")
GLUT_BITMAP_HELVETICA_12 = BitmapFont("GLUT_BITMAP_HELVETICA_12", "fgFontHelvetica12")
GLUT_BITMAP_HELVETICA_18 = BitmapFont("GLUT_BITMAP_HELVETICA_18", "fgFontHelvetica18")
GLUT_STROKE_ROMAN = StrokeFont("GLUT_STROKE_ROMAN", "fgStrokeRoman")
GLUT_STROKE_MONO_ROMAN = StrokeFont("GLUT_STROKE_MONO_ROMAN", "fgStrokeMonoRoman")


def _font(name, font, kind):
    if not isinstance(font, kind):
        wanted = "a bitmap font (GLUT_BITMAP_...)" if kind is BitmapFont else "a stroke font (GLUT_STROKE_...)"
        raise ValueError(f"{name}: font must be {wanted}, got {font!r}")
    return font.load()


def _code(name, character):
    if isinstance(character, (str, bytes)) and len(character) == 1:
        return ord(character)
    if isinstance(character, bool) or not isinstance(character, int):
        raise ValueError(f"{name}: character must be an int (a character code), got {character!r}")
    return character


def _text(name, string):
    if isinstance(string, str):
        return string.encode("latin-1", "replace")
    if isinstance(string, (bytes, bytearray)):
        return bytes(string)
    raise ValueError(f"{name}: string must be bytes or str, got {string!r}")


# --- bitmap fonts -------------------------------------------------------------------------------------

class _BytePacked:
    """freeglut's pixel store around its glBitmap calls (it pushes and pops the client pixel-store
    state): rows byte aligned, no skips, most significant bit first."""

    def __enter__(self):
        ctx = _context.current()
        self.ctx, self.saved = ctx, ctx.unpack
        ctx.unpack = UnpackState()
        ctx.unpack.alignment = 1

    def __exit__(self, *exc):
        self.ctx.unpack = self.saved


def _glyph(height, xorig, yorig, glyph):
    width, rows = glyph
    gl.glBitmap(width, height, xorig, yorig, float(width), 0.0, rows)


def glutBitmapCharacter(font, character):
    height, xorig, yorig, glyphs = _font("glutBitmapCharacter", font, BitmapFont)
    code = _code("glutBitmapCharacter", character)
    if 1 <= code < 256:                       # freeglut ignores other codes
        with _BytePacked():
            _glyph(height, xorig, yorig, glyphs[code])


def _line_bitmap(height, glyphs, codes):
    """(width, bytes): one bitmap of a line's glyphs side by side.  freeglut's glyphs are exactly as
    wide as they advance, so this one glBitmap draws the pixels the glyph-by-glyph calls draw."""
    drawn = [glyphs[code] for code in codes if glyphs[code][0]]
    if not drawn:
        return 0, b""
    bits = np.concatenate([np.unpackbits(np.frombuffer(rows, np.uint8).reshape(height, -1), axis=1)[:, :width]
                           for width, rows in drawn], axis=1)
    return bits.shape[1], np.packbits(bits, axis=1).tobytes()


def glutBitmapString(font, string):
    """freeglut's loop: each glyph with glBitmap, a newline back to the line's start and one line
    down; a line's glyphs are one glBitmap here (see _line_bitmap)."""
    height, xorig, yorig, glyphs = _font("glutBitmapString", font, BitmapFont)
    lines = _text("glutBitmapString", string).split(b"\n")
    with _BytePacked():
        for i, line in enumerate(lines):
            width, rows = _line_bitmap(height, glyphs, line)
            gl.glBitmap(width, height, xorig, yorig, float(width), 0.0, rows)
            if i < len(lines) - 1:
                gl.glBitmap(0, 0, 0.0, 0.0, -float(width), -float(height), b"")


def glutBitmapWidth(font, character):
    _, _, _, glyphs = _font("glutBitmapWidth", font, BitmapFont)
    code = _code("glutBitmapWidth", character)
    return glyphs[code][0] if 0 < code < 256 else 0


def glutBitmapLength(font, string):
    _, _, _, glyphs = _font("glutBitmapLength", font, BitmapFont)
    return max(sum(glyphs[c][0] for c in line) for line in _text("glutBitmapLength", string).split(b"\n"))


def glutBitmapHeight(font):
    return _font("glutBitmapHeight", font, BitmapFont)[0]


# --- stroke fonts -------------------------------------------------------------------------------------

def _strokes(strips):
    for strip in strips:
        gl.glBegin(gl.GL_LINE_STRIP)
        for x, y in strip:
            gl.glVertex2f(x, y)
        gl.glEnd()


def glutStrokeCharacter(font, character):
    _, glyphs = _font("glutStrokeCharacter", font, StrokeFont)
    code = _code("glutStrokeCharacter", character)
    glyph = glyphs[code] if 0 <= code < len(glyphs) else None
    if glyph is not None:                     # freeglut ignores codes the font lacks
        _strokes(glyph[1])
        gl.glTranslatef(glyph[0], 0.0, 0.0)


def glutStrokeString(font, string):
    height, glyphs = _font("glutStrokeString", font, StrokeFont)
    length = np.float32(0)                    # freeglut sums the widths in float
    for code in _text("glutStrokeString", string):
        if code >= len(glyphs):
            continue
        if code == 0x0A:
            gl.glTranslatef(-length, -height, 0.0)
            length = np.float32(0)
        elif glyphs[code] is not None:
            _strokes(glyphs[code][1])
            length = np.float32(length + np.float32(glyphs[code][0]))
            gl.glTranslatef(glyphs[code][0], 0.0, 0.0)


def glutStrokeWidthf(font, character):
    _, glyphs = _font("glutStrokeWidth", font, StrokeFont)
    code = _code("glutStrokeWidth", character)
    glyph = glyphs[code] if 0 <= code < len(glyphs) else None
    return glyph[0] if glyph is not None else 0.0


def glutStrokeWidth(font, character):
    return int(glutStrokeWidthf(font, character) + 0.5)


def glutStrokeLengthf(font, string):
    _, glyphs = _font("glutStrokeLength", font, StrokeFont)
    lines = _text("glutStrokeLength", string).split(b"\n")
    widths = [[np.float32(glyphs[c][0]) for c in line if c < len(glyphs) and glyphs[c] is not None] for line in lines]
    return float(max(np.add.accumulate([np.float32(0)] + w, dtype=np.float32)[-1] for w in widths))


def glutStrokeLength(font, string):
    return int(glutStrokeLengthf(font, string) + 0.5)


def glutStrokeHeight(font):
    return _font("glutStrokeHeight", font, StrokeFont)[0]


__all__ = sorted(name for name in dir() if name.startswith(("glut", "GLUT_")))
