"""Texture units in the generated shaders: the per-unit key, and the GLSL it becomes.

The classic environment modes are COMBINE settings chosen by the texture's base format, as the
GL 1.5 tables 3.22 and 3.23 define them (and as Mesa derives them); COMBINE itself (GL 1.3, 3.13) is
generated once.  Texture coordinates are generated (texgen) and multiplied by the unit's texture
matrix per vertex, as GL does.
"""
from dataclasses import dataclass

from . import constants as c
from .state import TEXGEN_HINT
from .textures import INTERNAL_FORMATS

TARGET_CODES = {c.GL_TEXTURE_1D: 1, c.GL_TEXTURE_2D: 2, c.GL_TEXTURE_3D: 3, c.GL_TEXTURE_CUBE_MAP: 4}
_SAMPLERS = {1: "sampler1D", 2: "sampler2D", 3: "sampler3D", 4: "samplerCube"}
TEXGEN_CODES = {c.GL_OBJECT_LINEAR: 1, c.GL_EYE_LINEAR: 2, c.GL_SPHERE_MAP: 3, c.GL_REFLECTION_MAP: 4,
                c.GL_NORMAL_MAP: 5}
_PRIORITY = (c.GL_TEXTURE_CUBE_MAP, c.GL_TEXTURE_3D, c.GL_TEXTURE_2D, c.GL_TEXTURE_1D)

# A combiner argument: (source, operand); sources 'T' this unit, 'T3' unit 3, 'C' constant,
# 'P' primary colour, 'V' previous.
_SRC = {c.GL_TEXTURE: "T", c.GL_CONSTANT: "C", c.GL_PRIMARY_COLOR: "P", c.GL_PREVIOUS: "V"}
_PASS = ("REPLACE", (("V", "c"),), 1.0)   # keep the previous colour / alpha


@dataclass(frozen=True)
class UnitKey:
    target: int      # TARGET_CODES
    rgb: tuple       # (function, ((source, operand), ...), scale)
    alpha: tuple
    texgen: tuple    # TEXGEN_CODES for S, T, R, Q (0: the vertex's own coordinate)
    clamp: int       # bit k: axis k wraps GL_CLAMP, so the coordinate is clamped to [0, 1]
    per_fragment: bool = False  # texgen from the interpolated eye position and normal (the hint)
    # 2-D textures of one draw beyond the bound one (Renderer.carry_texture): each vertex's a_select
    # says which it samples, 0 the unit's own, k > 0 sampler u_select<i>_<k>
    select: int = 0


def _classic(mode, base):
    """The (rgb, alpha) combiner of a classic env mode for a texture of ``base`` format."""
    has_color = base != c.GL_ALPHA
    has_alpha = base in (c.GL_ALPHA, c.GL_LUMINANCE_ALPHA, c.GL_INTENSITY, c.GL_RGBA)
    tex_c, tex_a, prev_c, prev_a = ("T", "c"), ("T", "a"), ("V", "c"), ("V", "a")
    if mode == c.GL_REPLACE:
        rgb = ("REPLACE", (tex_c,), 1.0) if has_color else _PASS
        alpha = ("REPLACE", (tex_a,), 1.0) if has_alpha else ("REPLACE", (prev_a,), 1.0)
    elif mode == c.GL_MODULATE:
        rgb = ("MODULATE", (tex_c, prev_c), 1.0) if has_color else _PASS
        alpha = ("MODULATE", (tex_a, prev_a), 1.0) if has_alpha else ("REPLACE", (prev_a,), 1.0)
    elif mode == c.GL_DECAL:
        if base == c.GL_RGB:
            rgb = ("REPLACE", (tex_c,), 1.0)
        elif base == c.GL_RGBA:
            rgb = ("INTERPOLATE", (tex_c, prev_c, tex_a), 1.0)
        else:  # undefined in GL; Mesa leaves the fragment alone
            rgb = _PASS
        alpha = ("REPLACE", (prev_a,), 1.0)
    elif mode == c.GL_BLEND:
        rgb = ("INTERPOLATE", (("C", "c"), prev_c, tex_c), 1.0) if has_color else _PASS
        if base == c.GL_INTENSITY:
            alpha = ("INTERPOLATE", (("C", "a"), prev_a, tex_a), 1.0)
        else:
            alpha = ("MODULATE", (tex_a, prev_a), 1.0) if has_alpha else ("REPLACE", (prev_a,), 1.0)
    else:  # GL_ADD
        rgb = ("ADD", (tex_c, prev_c), 1.0) if has_color else _PASS
        if base == c.GL_INTENSITY:
            alpha = ("ADD", (tex_a, prev_a), 1.0)
        else:
            alpha = ("MODULATE", (tex_a, prev_a), 1.0) if has_alpha else ("REPLACE", (prev_a,), 1.0)
    return rgb, alpha


_FUNC = {c.GL_REPLACE: "REPLACE", c.GL_MODULATE: "MODULATE", c.GL_ADD: "ADD", c.GL_ADD_SIGNED: "ADD_SIGNED",
         c.GL_INTERPOLATE: "INTERPOLATE", c.GL_SUBTRACT: "SUBTRACT", c.GL_DOT3_RGB: "DOT3_RGB",
         c.GL_DOT3_RGBA: "DOT3_RGBA"}
_NARGS = {"REPLACE": 1, "MODULATE": 2, "ADD": 2, "ADD_SIGNED": 2, "INTERPOLATE": 3, "SUBTRACT": 2,
          "DOT3_RGB": 2, "DOT3_RGBA": 2}
_OPERAND = {c.GL_SRC_COLOR: "c", c.GL_ONE_MINUS_SRC_COLOR: "1-c", c.GL_SRC_ALPHA: "a",
            c.GL_ONE_MINUS_SRC_ALPHA: "1-a"}


def _source(src):
    if src in _SRC:
        return _SRC[src]
    return f"T{src - c.GL_TEXTURE0}"


def _combine(env):
    f_rgb, f_alpha = _FUNC[env.combine_rgb], _FUNC[env.combine_alpha]
    rgb_args = tuple((_source(s), _OPERAND[o]) for s, o in zip(env.source_rgb, env.operand_rgb))[:_NARGS[f_rgb]]
    alpha_args = tuple((_source(s), _OPERAND[o]) for s, o in zip(env.source_alpha, env.operand_alpha))
    if f_rgb == "DOT3_RGBA":  # the dot product goes to alpha too, the alpha combiner is ignored but
        return (f_rgb, rgb_args, env.rgb_scale), ("DOT3_RGBA", (), env.alpha_scale)   # not its scale (Mesa)
    return (f_rgb, rgb_args, env.rgb_scale), (f_alpha, alpha_args[:_NARGS[f_alpha]], env.alpha_scale)


def unit_texture(ctx, i):
    """The texture object unit ``i`` samples (highest-priority enabled target), or None when the
    unit is off or its texture is incomplete (then GL disables the unit)."""
    from .glapi.texture import bound

    enables = ctx.state.texture_enables.units[i]
    if not (enables[c.GL_TEXTURE_2D] or enables[c.GL_TEXTURE_1D] or enables[c.GL_TEXTURE_3D]
            or enables[c.GL_TEXTURE_CUBE_MAP]):
        return None
    for target in _PRIORITY:
        if enables[target]:
            tex = bound(ctx, target, i)
            return tex if tex.complete() else None
    return None


def unit_key(ctx, i, tex):
    state = ctx.state
    unit = state.texture.units[i]
    enables = state.texture_enables.units[i]
    base = INTERNAL_FORMATS[tex.base().internal][0]
    env = unit.env
    rgb, alpha = _combine(env) if env.mode == c.GL_COMBINE else _classic(env.mode, base)
    texgen = tuple(TEXGEN_CODES[unit.texgen_mode[k]] if enables[cap] else 0
                   for k, cap in enumerate((c.GL_TEXTURE_GEN_S, c.GL_TEXTURE_GEN_T, c.GL_TEXTURE_GEN_R,
                                            c.GL_TEXTURE_GEN_Q)))
    s = tex.sampler
    wraps = (s.wrap_s, s.wrap_t, s.wrap_r) if tex.target != c.GL_TEXTURE_CUBE_MAP else ()
    clamp = sum(1 << k for k, w in enumerate(wraps) if w == c.GL_CLAMP)
    per_fragment = state.hint.hints[TEXGEN_HINT] == c.GL_NICEST and any(g in (3, 4, 5) for g in texgen)
    return UnitKey(TARGET_CODES[tex.target], rgb, alpha, texgen, clamp, per_fragment)


# --- GLSL --------------------------------------------------------------------------------------------

def needs_normal(units):
    return any(g in (3, 4, 5) for u in units if u for g in u.texgen)


def needs_eye(units):
    return any(g in (2, 3, 4) for u in units if u for g in u.texgen)


def _per_fragment(units):
    return any(u.per_fragment for u in units if u)


def vertex_declarations(units):
    out = ["out vec3 v_tg_eye;\nout vec3 v_tg_normal;"] if _per_fragment(units) else []
    for i, u in enumerate(units):
        if u is None:
            continue
        out.append(f"in vec4 a_texcoord{i};\nout vec4 v_tex{i};\nuniform mat4 u_texmat{i};")
        if u.select:
            out.append(f"in float a_select{i};\nflat out int v_select{i};")
        if any(g == 1 for g in u.texgen):
            out.append(f"uniform vec4 u_object_plane{i}[4];")
        if any(g == 2 for g in u.texgen):
            out.append(f"uniform vec4 u_eye_plane{i}[4];")
    return "\n".join(out)


_REFLECTION = """    vec3 u_hat = normalize(EYE);
    vec3 refl = u_hat - 2.0 * dot(tn, u_hat) * tn;
    // sphere map: m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2); m = 0 (r = (0, 0, -1)) gives s = t = 1/2
    float m2 = dot(refl + vec3(0.0, 0.0, 1.0), refl + vec3(0.0, 0.0, 1.0));
    float inv_m = m2 > 0.0 ? 0.5 * inversesqrt(m2) : 0.0;"""


def _texgen(i, u, coords, eye):
    """Statements that overwrite the generated components of ``coords``."""
    out = []
    for k, g in enumerate(u.texgen):
        expr = {1: f"dot(u_object_plane{i}[{k}], a_position)", 2: f"dot(u_eye_plane{i}[{k}], {eye})",
                3: f"refl.{'xy'[min(k, 1)]} * inv_m + 0.5", 4: f"refl.{'xyz'[min(k, 2)]}",
                5: f"tn.{'xyz'[min(k, 2)]}"}.get(g)
        if expr:
            out.append(f"    {coords}.{'stpq'[k]} = {expr};")
    return out


def vertex_main(units):
    """GLSL run after ``eye`` (eye position) and ``tn`` (eye normal) are known."""
    out = []
    if any(g in (3, 4) for u in units if u and not u.per_fragment for g in u.texgen):
        out.append(_REFLECTION.replace("EYE", "eye.xyz"))
    if _per_fragment(units):
        out.append("    v_tg_eye = eye.xyz;\n    v_tg_normal = tn;")
    for i, u in enumerate(units):
        if u is None:
            continue
        out.append(f"    vec4 tc{i} = a_texcoord{i};")
        if u.select:
            out.append(f"    v_select{i} = int(a_select{i} + 0.5);")
        if u.per_fragment:   # object-linear coordinates are linear: exact when interpolated
            out += [line for line in _texgen(i, u, f"tc{i}", "eye") if "u_object_plane" in line]
            out.append(f"    v_tex{i} = tc{i};")
        else:
            out += _texgen(i, u, f"tc{i}", "eye")
            out.append(f"    v_tex{i} = u_texmat{i} * tc{i};")
    return "\n".join(out)


def fragment_declarations(units):
    out = ["in vec3 v_tg_eye;\nin vec3 v_tg_normal;"] if _per_fragment(units) else []
    for i, u in enumerate(units):
        if u is not None:
            out.append(f"in vec4 v_tex{i};\nuniform {_SAMPLERS[u.target]} u_sampler{i};\nuniform vec4 u_env_color{i};")
            if u.select:
                out.append(_selected(i, u.select))
            if u.per_fragment:
                out.append(f"uniform mat4 u_texmat{i};")
                if any(g == 2 for g in u.texgen):
                    out.append(f"uniform vec4 u_eye_plane{i}[4];")
    return "\n".join(out)


def _selected(i, count):
    """The declarations of a unit whose triangles sample one of 1 + ``count`` 2-D textures: the
    choice is one per primitive (a flat input), so a quad of fragments never straddles two."""
    lines = [f"flat in int v_select{i};"]
    lines += [f"uniform sampler2D u_select{i}_{k};" for k in range(1, count + 1)]
    lines.append(f"vec4 glc_select{i}(vec2 st) {{")
    lines += [f"    if (v_select{i} == {k}) return texture(u_select{i}_{k}, st);" for k in range(1, count + 1)]
    lines += [f"    return texture(u_sampler{i}, st);", "}"]
    return "\n".join(lines)


def _sample(i, u):
    """Unit i's texel lookup.  A GL_CLAMP axis samples at its coordinate clamped to [0, 1], with the
    level of detail of the unclamped coordinate (GL 1.5, 3.8.8: it is computed before wrapping),
    so the derivatives are the unclamped ones."""
    tc = f"tcf{i}" if u.per_fragment else f"v_tex{i}"
    if u.target == 4:
        return f"texture(u_sampler{i}, {tc}.stp)"
    swz = {1: "s", 2: "st", 3: "stp"}[u.target]
    coord = f"({tc}.{swz} / {tc}.q)"
    if u.select:
        return f"glc_select{i}({coord})"
    if not u.clamp:
        return f"texture(u_sampler{i}, {coord})"
    n = len(swz)
    lo = ", ".join("0.0" if u.clamp >> k & 1 else "-1e30" for k in range(n))
    # just below 1, so that GL_NEAREST never reaches the border texel a GL_CLAMP axis lacks
    hi = ", ".join("0.99999994" if u.clamp >> k & 1 else "1e30" for k in range(n))
    ty = "float" if n == 1 else f"vec{n}"
    return f"textureGrad(u_sampler{i}, clamp({coord}, {ty}({lo}), {ty}({hi})), dFdx({coord}), dFdy({coord}))"


def _arg(i, arg, alpha):
    src, op = arg
    value = {"T": f"tex{i}", "C": f"u_env_color{i}", "P": "primary", "V": "color"}.get(src) or f"tex{src[1:]}"
    if alpha:
        return f"{value}.a" if op == "a" else f"(1.0 - {value}.a)"
    return {"c": f"{value}.rgb", "1-c": f"(1.0 - {value}.rgb)", "a": f"vec3({value}.a)",
            "1-a": f"vec3(1.0 - {value}.a)"}[op]


def _function(func, args):
    a = args
    return {"REPLACE": lambda: a[0], "MODULATE": lambda: f"{a[0]} * {a[1]}", "ADD": lambda: f"{a[0]} + {a[1]}",
            "ADD_SIGNED": lambda: f"{a[0]} + {a[1]} - 0.5",
            "INTERPOLATE": lambda: f"{a[0]} * {a[2]} + {a[1]} * (1.0 - {a[2]})",
            "SUBTRACT": lambda: f"{a[0]} - {a[1]}"}[func]()


def fragment_main(units):
    """GLSL that turns ``color`` (the primary colour, also in ``primary``) into the textured colour."""
    out = []
    if _per_fragment(units):
        out.append("    vec3 tn = normalize(v_tg_normal);\n    vec4 tg_eye = vec4(v_tg_eye, 1.0);")
        out.append(_REFLECTION.replace("EYE", "v_tg_eye"))
    for i, u in enumerate(units):
        if u is not None and u.per_fragment:
            out.append(f"    vec4 tcf{i} = v_tex{i};")
            out += [line for line in _texgen(i, u, f"tcf{i}", "tg_eye") if "u_object_plane" not in line]
            out.append(f"    tcf{i} = u_texmat{i} * tcf{i};")
    for i, u in enumerate(units):
        if u is not None:
            out.append(f"    vec4 tex{i} = {_sample(i, u)};")
    for i, u in enumerate(units):
        if u is None:
            continue
        func, args, scale = u.rgb
        if func.startswith("DOT3"):
            a0, a1 = (_arg(i, x, False) for x in args)
            rgb = f"vec3(4.0 * dot({a0} - 0.5, {a1} - 0.5))"
        else:
            rgb = _function(func, [_arg(i, x, False) for x in args])
        afunc, aargs, ascale = u.alpha
        alpha = "rgb.r" if afunc == "DOT3_RGBA" else _function(afunc, [_arg(i, x, True) for x in aargs])
        out.append(f"    {{ vec3 rgb = {rgb}; // unit {i}\n"
                   f"      color = clamp(vec4(rgb * {float(scale)}, ({alpha}) * {float(ascale)}), 0.0, 1.0); }}")
    return "\n".join(out)
