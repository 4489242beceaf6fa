"""State key -> generated GLSL program, and the program cache.

The key holds only discrete choices; continuous values are uniforms set per draw.  ``key_for``
zeroes every field that cannot matter for what is drawn (flat shading of a point, stipple of a
triangle, every lighting field while lighting is off, two-sided lighting of a line, fog settings
with fog off ...), so scenes that differ only there share one program.  Each key field becomes a
``#define`` pasted into the templates in ``shaders/``, so the GLSL compiler folds away every
disabled feature: no runtime branching on enables.
"""
import re
from dataclasses import dataclass
from importlib import resources

from . import constants as c
from .assembly import LINE_CLASS, POINT_CLASS, TRIANGLE_CLASS
from .glsl import Variant
from . import texunits as tx
from .state import LIGHTING_HINT, MAX_CLIP_PLANES
from .texunits import unit_key

PRIM_NAMES = {TRIANGLE_CLASS: "PRIM_TRIANGLES", LINE_CLASS: "PRIM_LINES", POINT_CLASS: "PRIM_POINTS"}
COLOR_MATERIAL_CODES = {c.GL_AMBIENT: 1, c.GL_DIFFUSE: 2, c.GL_SPECULAR: 3, c.GL_EMISSION: 4,
                        c.GL_AMBIENT_AND_DIFFUSE: 5}
FOG_CODES = {c.GL_LINEAR: 1, c.GL_EXP: 2, c.GL_EXP2: 3}
COMPARE_CODES = {c.GL_NEVER: 1, c.GL_LESS: 2, c.GL_EQUAL: 3, c.GL_LEQUAL: 4, c.GL_GREATER: 5,
                 c.GL_NOTEQUAL: 6, c.GL_GEQUAL: 7}

_CONSTANTS = """
#define PRIM_TRIANGLES 0
#define PRIM_LINES 1
#define PRIM_POINTS 2
#define CM_AMBIENT 1
#define CM_DIFFUSE 2
#define CM_SPECULAR 3
#define CM_EMISSION 4
#define CM_AMBIENT_AND_DIFFUSE 5
#define FOG_LINEAR 1
#define FOG_EXP 2
#define FOG_EXP2 3
#define CMP_NEVER 1
#define CMP_LESS 2
#define CMP_EQUAL 3
#define CMP_LEQUAL 4
#define CMP_GREATER 5
#define CMP_NOTEQUAL 6
#define CMP_GEQUAL 7
"""


@dataclass(frozen=True)
class Snippet:
    """GLSL a technique puts at a named hook point of the fixed-function templates (see HOOKS), so
    that it reuses glcompat's lighting, texturing and fog instead of copying them.  Hashable by its
    content: a snippet is part of the shader key, and equal snippets share one program."""
    code: str                # statements pasted at the hook point
    declarations: str = ""   # file-scope GLSL of that stage: uniforms, functions
    name: str = ""           # shown in the generated source


# hook point -> (stage, what the code sees and may change there)
HOOKS = {
    "vertex_normal": ("vertex", "vec3 n: the eye-space normal GL lights and generates texture "
                                "coordinates with (after GL_NORMALIZE / GL_RESCALE_NORMAL); vec4 eye"),
    "fragment_normal": ("fragment", "vec3 n: the unit eye-space normal of per-fragment lighting; vec3 v_eye; "
                                    "setting this hook with lighting on lights per fragment"),
    "fragment_color": ("fragment", "vec4 color: the fragment's colour after texturing and the colour "
                                   "sum, before fog and the alpha test"),
}


@dataclass(frozen=True)
class ShaderKey:
    prim: int = TRIANGLE_CLASS    # which primitive class is drawn
    shade_flat: bool = False      # GL_FLAT: colour of the provoking vertex (not for points)
    # Unlit, and no vertex has a colour of its own: Mesa's fixed-function fragment program reads the
    # current colour as a constant, so the colour is not interpolated (flat), bit for bit.
    constant_color: bool = False
    line_stipple: bool = False    # GL_LINE_STIPPLE, only for lines
    lighting: bool = False
    lights: tuple = ()            # per enabled light, in order: (positional, spot, attenuated)
    local_viewer: bool = False
    two_side: bool = False        # only for polygons: points and lines are always front-facing
    facing: int = 0               # two-sided outlines of unfilled polygons: 1 front, 2 back
    separate_specular: bool = False
    shininess_zero: bool = False  # shininess 0 (and the back's, two-sided): Mesa's key field, no pow
    color_material: int = 0       # COLOR_MATERIAL_CODES of the tracked property, 0 when off
    cm_front: bool = False
    cm_back: bool = False
    normalize: bool = False
    rescale_normal: bool = False
    per_fragment_lighting: bool = False  # glcompat's lighting hint at GL_NICEST (never with GL_FLAT)
    fog_mode: int = 0             # FOG_CODES, 0 when fog is off
    fog_from_coord: bool = False  # GL_FOG_COORD_SRC == GL_FOG_COORD
    alpha_func: int = 0           # COMPARE_CODES, 0 when the test is off or GL_ALWAYS
    clip_planes: int = 0          # bit i: GL_CLIP_PLANEi enabled
    units: tuple = ()             # per texture unit up to the last one in use: a UnitKey, or None
    hooks: tuple = ()             # (hook point, Snippet) pairs that can matter, sorted by point
    # The vertices come in runs of their own modelview, drawn in one call (Renderer._render_merged):
    # each run's u_mvp read per vertex (only where no other uniform depends on the modelview).
    matrix_runs: bool = False
    # A GLSL program in use (glapi.programs.ProgramObject) and what GL does around it (glsl.Variant):
    # every field above but prim and shade_flat is then the program's business and zeroed.
    program: object = None
    variant: object = None


def _light_descriptor(light):
    positional = light.position[3] != 0.0
    return (positional, light.spot_cutoff != 180.0, positional and tuple(light.attenuation) != (1.0, 0.0, 0.0))


def texture_units(ctx):
    """The UnitKey (or None) of each texture unit up to the last one that samples a texture."""
    units = [None] * len(ctx.state.texture.units)
    for i in range(len(units)):
        tex = ctx.renderer.unit_texture(i)
        if tex is not None:
            units[i] = unit_key(ctx, i, tex)
    while units and units[-1] is None:
        units.pop()
    return tuple(units)


def key_for(ctx, prim, facing=None, constant_color=False):
    """The key for drawing primitives of class ``prim`` with the state of ``ctx``, with irrelevant
    fields zeroed.  ``facing`` (True front, False back) marks the outlines and vertices of unfilled
    polygons, whose face was decided on the CPU; ``constant_color``: every vertex has the current
    colour (Mesa's vertex format has no colour)."""
    if ctx.program is not None:
        return _program_key(ctx, prim, facing)
    state = ctx.state
    caps = state.enable.caps
    lm = state.lighting
    lighting = caps[c.GL_LIGHTING]
    fields = {}
    if lighting:
        two_side = lm.two_side and (prim == TRIANGLE_CLASS or facing is not None)
        cm = COLOR_MATERIAL_CODES[lm.color_material_mode] if caps[c.GL_COLOR_MATERIAL] else 0
        fields = dict(
            lighting=True,
            lights=tuple(_light_descriptor(lm.lights[i]) for i in range(len(lm.lights)) if caps[c.GL_LIGHT0 + i]),
            local_viewer=lm.local_viewer, two_side=two_side,
            facing=0 if not two_side or facing is None else (1 if facing else 2),
            separate_specular=lm.color_control == c.GL_SEPARATE_SPECULAR_COLOR,
            shininess_zero=lm.front.shininess == 0.0 and (not two_side or lm.back.shininess == 0.0),
            color_material=cm,
            cm_front=bool(cm) and lm.color_material_face in (c.GL_FRONT, c.GL_FRONT_AND_BACK),
            cm_back=bool(cm) and two_side and lm.color_material_face in (c.GL_BACK, c.GL_FRONT_AND_BACK),
            per_fragment_lighting=state.hint.hints[LIGHTING_HINT] == c.GL_NICEST and lm.shade_model != c.GL_FLAT,
        )
    units = texture_units(ctx)
    if lighting or tx.needs_normal(units):
        fields["normalize"] = caps[c.GL_NORMALIZE]
        fields["rescale_normal"] = caps[c.GL_RESCALE_NORMAL] and not caps[c.GL_NORMALIZE]
    if caps[c.GL_FOG]:
        fields["fog_mode"] = FOG_CODES[state.fog.mode]
        fields["fog_from_coord"] = state.fog.coord_src == c.GL_FOG_COORD
    if caps[c.GL_ALPHA_TEST]:
        fields["alpha_func"] = COMPARE_CODES.get(state.blend.alpha_func, 0)
    fields["clip_planes"] = sum(1 << i for i in range(MAX_CLIP_PLANES) if caps[c.GL_CLIP_PLANE0 + i])
    fields["units"] = units
    fields["hooks"] = _hooks(ctx, lighting and lm.shade_model != c.GL_FLAT, lighting or tx.needs_normal(units))
    if any(point == "fragment_normal" for point, _ in fields["hooks"]):
        fields["per_fragment_lighting"] = True
    shade_flat = state.lighting.shade_model == c.GL_FLAT and prim != POINT_CLASS
    return ShaderKey(
        prim=prim,
        shade_flat=shade_flat,
        constant_color=constant_color and not lighting and not shade_flat,
        line_stipple=prim == LINE_CLASS and caps[c.GL_LINE_STIPPLE],
        **fields,
    )


def _program_key(ctx, prim, facing):
    state = ctx.state
    caps = state.enable.caps
    _check_fixed_stage(ctx, ctx.program)
    if prim == LINE_CLASS and caps[c.GL_LINE_STIPPLE]:
        raise NotImplementedError("line stipple with a GLSL program is not emulated (glDisable(GL_LINE_STIPPLE) "
                                  "or draw the lines with the fixed-function pipeline)")
    shade_flat = state.lighting.shade_model == c.GL_FLAT and prim != POINT_CLASS
    variant = Variant(points=prim == POINT_CLASS,
                      program_point_size=prim == POINT_CLASS and caps[c.GL_VERTEX_PROGRAM_POINT_SIZE],
                      flat=shade_flat, two_side=(prim == TRIANGLE_CLASS or facing is not None)
                      and caps[c.GL_VERTEX_PROGRAM_TWO_SIDE],
                      alpha_func=COMPARE_CODES.get(state.blend.alpha_func, 0) if caps[c.GL_ALPHA_TEST] else 0,
                      clip_planes=sum(1 << i for i in range(MAX_CLIP_PLANES) if caps[c.GL_CLIP_PLANE0 + i]),
                      facing=0 if facing is None else (1 if facing else 2))
    return ShaderKey(prim=prim, shade_flat=shade_flat, program=ctx.program, variant=variant)


def _check_fixed_stage(ctx, program):
    """A program without a vertex (fragment) shader gets GL's fixed-function vertex (fragment)
    processing; glcompat's stands in for the state it models and refuses the rest."""
    caps, enables = ctx.state.enable.caps, ctx.state.texture_enables.units
    if program.fixed == "vertex":
        needs = [what for what, on in (("lighting", caps[c.GL_LIGHTING]),
                                       ("texture coordinate generation", any(u[k] for u in enables for k in (
                                           c.GL_TEXTURE_GEN_S, c.GL_TEXTURE_GEN_T, c.GL_TEXTURE_GEN_R,
                                           c.GL_TEXTURE_GEN_Q))),
                                       ("fog coordinates", ctx.state.fog.coord_src == c.GL_FOG_COORD)) if on]
    elif program.fixed == "fragment":
        needs = [what for what, on in (("texturing", any(texture_units(ctx))), ("fog", caps[c.GL_FOG])) if on]
    else:
        return
    if needs:
        raise NotImplementedError(
            f"program {program.name} has no {program.fixed} shader: fixed-function {program.fixed} processing with "
            f"{' and '.join(needs)} alongside a shader is not emulated (attach a {program.fixed} shader)")


def _hooks(ctx, can_light_per_fragment, needs_normal_):
    """The context's hook snippets that can change what is drawn: a normal hook only where the
    normal is used (fragment_normal only with lighting, and not with GL_FLAT, which lights per
    vertex)."""
    out = []
    for point, snippet in sorted(ctx.hooks.items()):
        if point == "vertex_normal" and not needs_normal_:
            continue
        if point == "fragment_normal" and not can_light_per_fragment:
            continue
        out.append((point, snippet))
    return tuple(out)


def needs_eye(key):
    """Does the vertex stage need the eye-space position?"""
    return (key.lighting or (key.fog_mode and not key.fog_from_coord) or key.clip_planes != 0
            or tx.needs_eye(key.units))


def needs_normal(key):
    return key.lighting or tx.needs_normal(key.units)


def defines(key):
    lines = [_CONSTANTS.strip()]
    for name, value in vars(key).items():
        if name == "prim":
            value = PRIM_NAMES[value]
        elif name == "lights":
            lines.append(f"#define NUM_LIGHTS {max(1, len(value))}")
            calls = " ".join(f"light({i}, {str(p).lower()}, {str(s).lower()}, {str(a).lower()}, eye, n, m, color, specular);"
                             for i, (p, s, a) in enumerate(value))
            lines.append(f"#define APPLY_LIGHTS {calls}")
            continue
        elif name in ("units", "hooks", "program", "variant"):
            continue
        elif name == "clip_planes":
            distances = " ".join(f"gl_ClipDistance[{i}] = dot(u_clip_plane[{i}], eye);"
                                 for i in range(MAX_CLIP_PLANES) if value >> i & 1)
            lines.append(f"#define CLIP_DISTANCES {distances}")
            value = int(value != 0)
        lines.append(f"#define {name.upper()} {int(value) if not isinstance(value, str) else value}")
    lines.append(f"#define NEEDS_EYE {int(bool(needs_eye(key)))}")
    lines.append(f"#define NEEDS_NORMAL {int(bool(needs_normal(key)))}")
    return "\n".join(lines)


def _template(name):
    return resources.files("glcompat.shaders").joinpath(name).read_text()


def _fill_hooks(source, stage, hooks):
    """Paste each hook's snippet at its ``//@HOOK point`` line and its declarations at //@HOOK_DECL;
    points with no snippet vanish."""
    decls = []
    for point, snippet in hooks:
        if HOOKS[point][0] != stage:
            continue
        label = f" ({snippet.name})" if snippet.name else ""
        source = source.replace(f"//@HOOK {point}", f"    // hook {point}{label}\n    {{\n{snippet.code}\n    }}")
        decls.append(f"// hook {point}{label}\n{snippet.declarations}")
    source = re.sub(r"//@HOOK \w+", "", source)
    return source.replace("//@HOOK_DECL", "\n".join(decls))


def sources(key):
    """The (vertex, fragment) GLSL for ``key``."""
    d = defines(key)
    lighting = _template("lighting.glsl")
    vs = (_template("ffp.vert").replace("//@DEFINES", d).replace("//@LIGHTING", lighting)
          .replace("//@TEXTURE_DECL", tx.vertex_declarations(key.units))
          .replace("//@TEXTURE_MAIN", tx.vertex_main(key.units)))
    fs = (_template("ffp.frag").replace("//@DEFINES", d).replace("//@LIGHTING", lighting)
          .replace("//@TEXTURE_DECL", tx.fragment_declarations(key.units))
          .replace("//@TEXTURE_MAIN", tx.fragment_main(key.units)))
    return _fill_hooks(vs, "vertex", key.hooks), _fill_hooks(fs, "fragment", key.hooks)


def rows_top_first(source, points=False):
    """A fragment shader for a framebuffer kept top row first (Context.flip_y) that sees window
    coordinates as GL's: gl_FragCoord counted from the top, which is GL's bottom-up y there (a
    redeclaration of the shader's own has its origin turned), and dFdy negated.  ``points``: the
    scissor box tested per fragment too (``glc_point_scissor``: x0, y0, x1, y1), where llvmpipe's
    point rasterization lets the row below the box through with clip control's upper-left origin."""
    if points:
        source = re.sub(r"(\bvoid\s+main\s*\(\s*(?:void)?\s*\)\s*\{)",
                        "uniform vec4 glc_point_scissor;\n\\1\n    if (any(lessThan(gl_FragCoord.xy, glc_point_scissor.xy)) || "
                        "any(greaterThanEqual(gl_FragCoord.xy, glc_point_scissor.zw)))\n        discard;",
                        source, count=1)
    extra, layout = [], False
    redeclared = re.search(r"(?:\blayout\s*\(([^)]*)\)\s*)?\bin\s+vec4\s+gl_FragCoord\s*;", source)
    if redeclared:
        qualifiers = [q.strip() for q in (redeclared.group(1) or "").split(",") if q.strip()]
        if "origin_upper_left" in qualifiers:
            qualifiers.remove("origin_upper_left")
        else:
            qualifiers.append("origin_upper_left")
            layout = not redeclared.group(1)
        declaration = (f"layout({', '.join(qualifiers)}) " if qualifiers else "") + "in vec4 gl_FragCoord;"
        source = source[:redeclared.start()] + declaration + source[redeclared.end():]
    elif re.search(r"\bgl_FragCoord\b", source):
        extra.append("layout(origin_upper_left) in vec4 gl_FragCoord;")
        layout = True
    if re.search(r"\bdFdy\b", source):
        extra.append("#define dFdy(x) (-dFdy(x))")
    if not extra and not layout:
        return source
    lines = source.split("\n")
    at = 1 + max((i for i, line in enumerate(lines) if line.lstrip().startswith(("#version", "#extension"))),
                 default=-1)
    version = re.match(r"\s*#version\s+(\d+)", source)
    if layout and (not version or int(version.group(1)) < 150):
        extra.insert(0, "#extension GL_ARB_fragment_coord_conventions : require")
    return "\n".join(lines[:at] + extra + lines[at:])


class ProgramCache:
    """Programs by key; the last key is checked first since consecutive draws usually share one."""

    def __init__(self, mgl, stats, flip_y=False):
        self._mgl = mgl
        self._stats = stats
        self._flip_y = flip_y
        self._programs = {}
        self._last_key = None
        self._last = None

    def get(self, key):
        if key is self._last_key or key == self._last_key:   # (the renderer's keys are cached: mostly the same object)
            self._stats["cache_hits"] += 1
            return self._last
        program = self._programs.get(key)
        if program is None:
            vs, fs = sources(key)
            if self._flip_y:
                fs = rows_top_first(fs, key.prim == POINT_CLASS)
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
