"""What a scene costs: the generated GLSL for the current state, and the context's counters."""
from . import context as _context
from .assembly import LINE_CLASS, POINT_CLASS, TRIANGLE_CLASS
from .shadergen import key_for, sources

_CLASSES = {"triangles": TRIANGLE_CLASS, "lines": LINE_CLASS, "points": POINT_CLASS}


def shader_key(primitive="triangles"):
    """The state key a draw of ``primitive`` ('triangles', 'lines', 'points') would use now."""
    return key_for(_context.current(), _CLASSES[primitive])


def shader_source(primitive="triangles"):
    """{'key': ..., 'vertex': GLSL, 'fragment': GLSL} for drawing ``primitive`` with the current state."""
    key = shader_key(primitive)
    vs, fs = sources(key)
    return {"key": key, "vertex": vs, "fragment": fs}


def stats():
    """The current context's counters (programs_compiled, cache_hits, draw_calls, flushes, vertices)."""
    return dict(_context.current().stats)
