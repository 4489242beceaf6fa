"""Running the techniques' GLSL twins over arrays: one item per pixel of an offscreen float target.

    values = evaluate("result.x = lattice_noise(p.xyz, 0u, 64);", {"p": points},
                      declarations=noise.glsl_library())

Each input is an (N, k) array (k <= 4) uploaded as an RGBA32F texture; item i sits at the same
pixel of every input and of the output, so the fragment reads its inputs with texelFetch and writes
``vec4 result``.  Items go to the pixels in blocks of 4 x 4, sixteen consecutive items a block:
a GPU shades a block's pixels together, in lockstep, and consecutive items (neighbouring rays of
an image, neighbouring points of a grid) take the same branches and loop counts.  (In rows 1024
wide, a 4 x 4 block held items 1024 apart, and llvmpipe ran each ray marcher's block as long as its
longest ray: 1.5x the time.)  The pass runs inside the current glcompat context's
``custom_pass()`` (the render-pass seam), on a framebuffer of its own, and reads back float32.
Programs are compiled once per context and source.
"""
import functools
import weakref
from importlib import resources

import numpy as np

ROW = 1024                       # pixels per row of the offscreen target
BLOCK = 4                        # items fill BLOCK x BLOCK squares of it, consecutive items a square
_PROGRAMS = weakref.WeakKeyDictionary()   # glcompat context -> {source: moderngl program}

FULLSCREEN_VERTEX = """#version 330
in vec2 pos;
void main() { gl_Position = vec4(pos, 0.0, 1.0); }
"""
_FULLSCREEN_TRIANGLE = np.array([-1, -1, 3, -1, -1, 3], "f4")


@functools.lru_cache(maxsize=None)
def shader_source(name):
    """A GLSL file of the top-level shaders/ folder (installed as glcompat.shaders), read once."""
    return resources.files("glcompat.shaders").joinpath(name).read_text()


def program_source(body, inputs, declarations=""):
    """The fragment shader that runs ``body`` for one item: the declarations, one ``vec4 <name>``
    per input fetched at the item's pixel, and ``vec4 result`` written out."""
    samplers = "".join(f"uniform sampler2D in_{n};\n" for n in inputs)
    fetches = "".join(f"    vec4 {n} = texelFetch(in_{n}, pixel, 0);\n" for n in inputs)
    return (f"#version 330\n{declarations}\n{samplers}out vec4 frag_result;\n"
            f"void main() {{\n    ivec2 pixel = ivec2(gl_FragCoord.xy);\n{fetches}    vec4 result = vec4(0.0);\n"
            f"    {body}\n    frag_result = result;\n}}\n")


def program(p, fragment_source, vertex_source=FULLSCREEN_VERTEX):
    """The moderngl program of these sources on the pass's context, compiled once per context."""
    from glcompat.context import current

    ctx = current()
    cache = _PROGRAMS.get(ctx)
    if cache is None:
        cache = _PROGRAMS[ctx] = {}
        ctx.at_close(lambda: [prog.release() for prog in _PROGRAMS.pop(ctx, {}).values()])
    key = (vertex_source, fragment_source)
    if key not in cache:
        cache[key] = p.mgl.program(vertex_shader=vertex_source, fragment_shader=fragment_source)
    return cache[key]


def set_uniforms(prog, uniforms):
    """Set the uniforms the compiler kept (an unused one is optimized away and not there).  A list
    sets an array; moderngl takes an array of one element as a plain value."""
    for name, value in uniforms.items():
        if name in prog:
            uniform = prog[name]
            uniform.value = value[0] if isinstance(value, list) and uniform.array_length == 1 else value


def bind_textures(p, prog, textures, first_unit=0):
    """Bind (sampler uniform, glcompat texture name) pairs to units from ``first_unit`` on; returns
    the next free unit.  ``p.texture`` binds each texture to the active unit while it applies its
    sampler state, so all of them are fetched before any is bound to its own unit."""
    handed = [p.texture(name) for _uniform, name in textures]
    for unit, ((uniform, _name), tex) in enumerate(zip(textures, handed), start=first_unit):
        tex.use(unit)
        set_uniforms(prog, {uniform: unit})
    return first_unit + len(textures)


def fullscreen(p, prog):
    """Draw one triangle over the whole bound framebuffer with ``prog``."""
    vbo = p.mgl.buffer(_FULLSCREEN_TRIANGLE.tobytes())
    vao = p.mgl.vertex_array(prog, [(vbo, "2f", "pos")])
    vao.render()
    vao.release()
    vbo.release()


def _layout(n):
    """(across, down): the blocks of the target that hold n items, row by row of blocks."""
    blocks = -(-n // (BLOCK * BLOCK))
    across = max(1, min(blocks, ROW // BLOCK))
    return across, max(1, -(-blocks // across))


def _to_pixels(items, across, down):
    """(N, k) items as the target's (height, width, 4) float32 texels: item i in block i // 16 (row
    by row of blocks), at (i % 16) // 4, i % 4 inside it; zeros past the last item."""
    texels = np.zeros((down * across * BLOCK * BLOCK, 4), np.float32)
    texels[: len(items), : items.shape[1]] = items
    shape = (down, across, BLOCK, BLOCK, 4)
    return np.ascontiguousarray(texels.reshape(shape).transpose(0, 2, 1, 3, 4)).reshape(down * BLOCK, across * BLOCK, 4)


def _from_pixels(texels, across, down, n):
    """The inverse of _to_pixels: the (n, 4) items of (height, width, 4) texels."""
    blocks = texels.reshape(down, BLOCK, across, BLOCK, 4).transpose(0, 2, 1, 3, 4)
    return blocks.reshape(-1, 4)[:n]


def _input_texture(mgl, array, across, down):
    a = np.asarray(array, np.float64)
    if a.ndim == 1:
        a = a[:, None]
    if a.ndim != 2 or not 1 <= a.shape[1] <= 4:
        raise ValueError(f"an input to evaluate is an (N, 1..4) array, got shape {a.shape}")
    tex = mgl.texture((across * BLOCK, down * BLOCK), 4, _to_pixels(a, across, down), dtype="f4")
    tex.filter = (mgl.NEAREST, mgl.NEAREST)
    return tex


def evaluate(body, inputs, declarations="", uniforms=None, textures=(), channels=4):
    """Run ``body`` once per item of the equally long arrays ``inputs`` (name -> (N, k)) on the GPU of
    the current glcompat context; returns the (N, channels) float32 ``result`` values as float64.
    ``textures``: (uniform name, glcompat texture name) pairs of the context's own textures."""
    n = len(next(iter(inputs.values())))
    if any(len(a) != n for a in inputs.values()):
        raise ValueError(f"evaluate: the inputs differ in length {[len(a) for a in inputs.values()]}")
    from glcompat.context import current

    across, down = _layout(n)
    width, height = across * BLOCK, down * BLOCK
    with current().custom_pass() as p:
        prog = program(p, program_source(body, inputs, declarations))
        owned = [_input_texture(p.mgl, a, across, down) for a in inputs.values()]
        target = p.mgl.texture((width, height), 4, dtype="f4")
        fbo = p.mgl.framebuffer(color_attachments=[target])
        try:
            for unit, (name, tex) in enumerate(zip(inputs, owned)):
                tex.use(unit)
                set_uniforms(prog, {f"in_{name}": unit})
            bind_textures(p, prog, textures, len(owned))
            set_uniforms(prog, uniforms or {})
            fbo.use()
            p.mgl.disable(p.mgl.BLEND | p.mgl.DEPTH_TEST)
            p.mgl.viewport = (0, 0, width, height)
            fullscreen(p, prog)
            out = np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32).reshape(height, width, 4)
        finally:
            for obj in owned + [fbo, target]:
                obj.release()
    return _from_pixels(out, across, down, n)[:, :channels].astype(np.float64)
