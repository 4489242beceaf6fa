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


def live_objects(ctx=None, names=1 << 16):
    """How many objects a context holds, to see that nothing leaks: glcompat's own (texture objects,
    display lists, buffer objects, GLSL shader and program objects, generated programs, vertex
    arrays) and the driver's (names 1..``names`` that glIsTexture, glIsBuffer, glIsVertexArray,
    glIsProgram, glIsFramebuffer, glIsRenderbuffer accept)."""
    ctx = ctx or _context.current()
    ctx.activate()
    renderer, raw = ctx.renderer, ctx.raw
    client = getattr(ctx, "client", None)
    out = {"textures": len(ctx.textures.objects), "lists": len(ctx.lists),
           "buffers": len(client.buffers) if client is not None else 0,
           "glsl_objects": len(ctx.programs.objects) if ctx.programs is not None else 0,
           "generated_programs": len(renderer.programs),
           "vertex_arrays": len(renderer._vaos) + len(renderer._program_vaos)}
    for kind in ("Texture", "Buffer", "VertexArray", "Program", "Framebuffer", "Renderbuffer"):
        test = getattr(raw, f"glIs{kind}")
        out[f"gl_{kind[0].lower() + kind[1:]}s"] = sum(1 for n in range(1, names + 1) if test(n))
    return out


def stats():
    """The current context's counters (programs_compiled, cache_hits, draw_calls, flushes, vertices)."""
    return dict(_context.current().stats)
