"""State key -> generated GLSL program, and the program cache.

The key holds only discrete choices; continuous values are uniforms set per draw.  ``key_for``
zeroes every field that cannot matter for the primitive being drawn (flat shading of a point, stipple
of a triangle), so scenes that differ only there share one program.  Each key field becomes a
``#define`` pasted into the templates in ``shaders/``, so the GLSL compiler folds away every
disabled feature: no runtime branching on enables.
"""
import dataclasses
from dataclasses import dataclass
from importlib import resources

from . import constants as c
from .assembly import LINE_CLASS, POINT_CLASS, TRIANGLE_CLASS

PRIM_NAMES = {TRIANGLE_CLASS: "PRIM_TRIANGLES", LINE_CLASS: "PRIM_LINES", POINT_CLASS: "PRIM_POINTS"}


@dataclass(frozen=True)
class ShaderKey:
    prim: int = TRIANGLE_CLASS    # which primitive class is drawn
    shade_flat: bool = False      # GL_FLAT: colour of the provoking vertex (not for points)
    line_stipple: bool = False    # GL_LINE_STIPPLE, only for lines


def key_for(state, prim):
    """The key for drawing primitives of class ``prim`` with ``state``, with irrelevant fields zeroed."""
    return ShaderKey(
        prim=prim,
        shade_flat=state.lighting.shade_model == c.GL_FLAT and prim != POINT_CLASS,
        line_stipple=prim == LINE_CLASS and state.enable.caps[c.GL_LINE_STIPPLE],
    )


def _template(name):
    return resources.files("glcompat").joinpath("shaders", name).read_text()


def defines(key):
    lines = [f"#define PRIM_{n} {i}" for i, n in ((0, "TRIANGLES"), (1, "LINES"), (2, "POINTS"))]
    for f in dataclasses.fields(key):
        value = getattr(key, f.name)
        value = PRIM_NAMES[value] if f.name == "prim" else int(value)
        lines.append(f"#define {f.name.upper()} {value}")
    return "\n".join(lines)


def sources(key):
    """The (vertex, fragment) GLSL for ``key``."""
    d = defines(key)
    return tuple(_template(n).replace("//@DEFINES", d) for n in ("ffp.vert", "ffp.frag"))


class ProgramCache:
    """Programs by key; the last key is checked first since consecutive draws usually share one."""

    def __init__(self, mgl, stats):
        self._mgl = mgl
        self._stats = stats
        self._programs = {}
        self._last_key = None
        self._last = None

    def get(self, key):
        if key == self._last_key:
            self._stats["cache_hits"] += 1
            return self._last
        program = self._programs.get(key)
        if program is None:
            vs, fs = sources(key)
            program = self._mgl.program(vertex_shader=vs, fragment_shader=fs)
            self._programs[key] = program
            self._stats["programs_compiled"] += 1
        else:
            self._stats["cache_hits"] += 1
        self._last_key, self._last = key, program
        return program

    def __len__(self):
        return len(self._programs)

    def release(self):
        for program in self._programs.values():
            program.release()
        self._programs.clear()
        self._last_key = self._last = None
