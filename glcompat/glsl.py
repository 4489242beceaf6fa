"""GLSL 1.10/1.20 programs on the core profile: a user's shader source rewritten to GLSL 3.30 core.

A GL 2.0 program reads the fixed-function state through compatibility built-ins (gl_Vertex,
gl_ModelViewMatrix, gl_LightSource[i], ftransform() ...) and writes gl_FrontColor, gl_TexCoord[i],
gl_FragColor.  The core profile has none of them, so each built-in the source names becomes a
``glc_`` variable of the same type: attributes fed from glcompat's vertex layout, uniforms set from
its state at every draw (see glapi.programs), and varyings between the stages.  ``attribute`` and
``varying`` become ``in`` and ``out``, texture2D and its family the core texture functions, and
``main`` is wrapped so that what GL does around a shader still happens: the vertex colours clamped
(GL_CLAMP_VERTEX_COLOR), the fixed point size unless GL_VERTEX_PROGRAM_POINT_SIZE, gl_ClipVertex
against the enabled clip planes, the alpha test after the fragment shader.  User identifiers that
later GLSL reserved (``texture``, ``sample``, ``smooth`` ...) are renamed, and ``RENAMED`` maps the
names a program asks glGetUniformLocation for.

A ``#line`` after the inserted declarations keeps the compiler's line numbers the user's.
"""
import re
from dataclasses import dataclass

MAX_TEXTURE_COORDS = 8
MAX_LIGHTS = 8
MAX_CLIP_PLANES = 6
PREFIX = "glc_"

# Words a GLSL 1.20 program may use as names that GLSL 3.30 reserves or defines as functions we call.
_RESERVED_LATER = set("""
texture textureProj textureLod textureProjLod textureSize texelFetch textureOffset textureGrad
flat smooth noperspective layout case default switch uint uvec2 uvec3 uvec4 patch sample subroutine
common partition active resource filter coherent volatile restrict readonly writeonly buffer shared
precise isampler1D isampler2D isampler3D usampler1D usampler2D usampler3D sampler2DArray
sampler1DArray samplerBuffer isamplerCube usamplerCube
""".split())

_STRUCTS = {
    "gl_LightSourceParameters": """struct glc_LightSourceParameters {
    vec4 ambient; vec4 diffuse; vec4 specular; vec4 position; vec4 halfVector; vec3 spotDirection;
    float spotExponent; float spotCutoff; float spotCosCutoff; float constantAttenuation;
    float linearAttenuation; float quadraticAttenuation;
};""",
    "gl_MaterialParameters": """struct glc_MaterialParameters {
    vec4 emission; vec4 ambient; vec4 diffuse; vec4 specular; float shininess;
};""",
    "gl_LightModelParameters": "struct glc_LightModelParameters { vec4 ambient; };",
    "gl_LightModelProducts": "struct glc_LightModelProducts { vec4 sceneColor; };",
    "gl_LightProducts": "struct glc_LightProducts { vec4 ambient; vec4 diffuse; vec4 specular; };",
    "gl_FogParameters": """struct glc_FogParameters {
    vec4 color; float density; float start; float end; float scale;
};""",
    "gl_PointParameters": """struct glc_PointParameters {
    float size; float sizeMin; float sizeMax; float fadeThresholdSize; float distanceConstantAttenuation;
    float distanceLinearAttenuation; float distanceQuadraticAttenuation;
};""",
}

_MAT4S = ("gl_ModelViewMatrix", "gl_ProjectionMatrix", "gl_ModelViewProjectionMatrix")
# built-in uniform -> (declaration with {n} for the glc_ name, the struct type it needs)
UNIFORMS = {name + suffix: ("uniform mat4 {n};", None)
            for name in _MAT4S for suffix in ("", "Inverse", "Transpose", "InverseTranspose")}
UNIFORMS.update({
    "gl_TextureMatrix" + suffix: (f"uniform mat4 {{n}}[{MAX_TEXTURE_COORDS}];", None)
    for suffix in ("", "Inverse", "Transpose", "InverseTranspose")})
UNIFORMS.update({
    "gl_NormalMatrix": ("uniform mat3 {n};", None),
    "gl_NormalScale": ("uniform float {n};", None),
    "gl_ClipPlane": (f"uniform vec4 {{n}}[{MAX_CLIP_PLANES}];", None),
    "gl_Point": ("uniform glc_PointParameters {n};", "gl_PointParameters"),
    "gl_FrontMaterial": ("uniform glc_MaterialParameters {n};", "gl_MaterialParameters"),
    "gl_BackMaterial": ("uniform glc_MaterialParameters {n};", "gl_MaterialParameters"),
    "gl_LightSource": (f"uniform glc_LightSourceParameters {{n}}[{MAX_LIGHTS}];", "gl_LightSourceParameters"),
    "gl_LightModel": ("uniform glc_LightModelParameters {n};", "gl_LightModelParameters"),
    "gl_FrontLightModelProduct": ("uniform glc_LightModelProducts {n};", "gl_LightModelProducts"),
    "gl_BackLightModelProduct": ("uniform glc_LightModelProducts {n};", "gl_LightModelProducts"),
    "gl_FrontLightProduct": (f"uniform glc_LightProducts {{n}}[{MAX_LIGHTS}];", "gl_LightProducts"),
    "gl_BackLightProduct": (f"uniform glc_LightProducts {{n}}[{MAX_LIGHTS}];", "gl_LightProducts"),
    "gl_TextureEnvColor": (f"uniform vec4 {{n}}[{MAX_TEXTURE_COORDS}];", None),
    "gl_Fog": ("uniform glc_FogParameters {n};", "gl_FogParameters"),
})
UNIFORMS.update({f"gl_{space}Plane{c}": (f"uniform vec4 {{n}}[{MAX_TEXTURE_COORDS}];", None)
                 for space in ("Eye", "Object") for c in "STRQ"})

# vertex attributes: built-in -> GLSL type (glcompat's vertex layout has a column for each)
ATTRIBUTES = {"gl_Vertex": "vec4", "gl_Color": "vec4", "gl_Normal": "vec3", "gl_FogCoord": "float",
              **{f"gl_MultiTexCoord{i}": "vec4" for i in range(MAX_TEXTURE_COORDS)}}
# Constants GLSL 3.30 core dropped.
CONSTANTS = {"gl_MaxLights": MAX_LIGHTS, "gl_MaxClipPlanes": MAX_CLIP_PLANES, "gl_MaxTextureUnits": 8,
             "gl_MaxTextureCoords": MAX_TEXTURE_COORDS, "gl_MaxVaryingFloats": 60}
# The colour varyings the vertex stage writes (the fragment stage reads gl_Color and gl_SecondaryColor).
COLOR_OUTPUTS = ("gl_FrontColor", "gl_BackColor", "gl_FrontSecondaryColor", "gl_BackSecondaryColor")
_UNCHANGED = {"gl_Position", "gl_PointSize", "gl_FragCoord", "gl_PointCoord", "gl_FragDepth",
              "gl_DepthRange", "gl_DepthRangeParameters", "gl_MaxVertexAttribs", "gl_MaxVertexUniformComponents",
              "gl_MaxFragmentUniformComponents", "gl_MaxVertexTextureImageUnits",
              "gl_MaxCombinedTextureImageUnits", "gl_MaxTextureImageUnits", "gl_MaxDrawBuffers", "gl_VertexID",
              "gl_InstanceID", "gl_ClipDistance", "gl_PrimitiveID"}

# texture lookups of GLSL 1.20 -> a core function (the shadow ones return a vec4, as in GL 2.x)
_LOOKUPS = {}
for _dim in ("1D", "2D", "3D", "Cube"):
    _LOOKUPS[f"texture{_dim}"] = "texture"
    _LOOKUPS[f"texture{_dim}Lod"] = "textureLod"
    if _dim != "Cube":
        _LOOKUPS[f"texture{_dim}Proj"] = "textureProj"
        _LOOKUPS[f"texture{_dim}ProjLod"] = "textureProjLod"
for _dim in ("1D", "2D"):
    for _variant in ("", "Proj", "Lod", "ProjLod"):
        _LOOKUPS[f"shadow{_dim}{_variant}"] = f"glc_shadow{_dim}{_variant}"
_SHADOW_HELPERS = """
vec4 glc_shadow1D(sampler1DShadow s, vec3 c) { return vec4(vec3(texture(s, c)), 1.0); }
vec4 glc_shadow1D(sampler1DShadow s, vec3 c, float b) { return vec4(vec3(texture(s, c, b)), 1.0); }
vec4 glc_shadow2D(sampler2DShadow s, vec3 c) { return vec4(vec3(texture(s, c)), 1.0); }
vec4 glc_shadow2D(sampler2DShadow s, vec3 c, float b) { return vec4(vec3(texture(s, c, b)), 1.0); }
vec4 glc_shadow1DProj(sampler1DShadow s, vec4 c) { return vec4(vec3(textureProj(s, c)), 1.0); }
vec4 glc_shadow2DProj(sampler2DShadow s, vec4 c) { return vec4(vec3(textureProj(s, c)), 1.0); }
vec4 glc_shadow1DLod(sampler1DShadow s, vec3 c, float l) { return vec4(vec3(textureLod(s, c, l)), 1.0); }
vec4 glc_shadow2DLod(sampler2DShadow s, vec3 c, float l) { return vec4(vec3(textureLod(s, c, l)), 1.0); }
vec4 glc_shadow1DProjLod(sampler1DShadow s, vec4 c, float l) { return vec4(vec3(textureProjLod(s, c, l)), 1.0); }
vec4 glc_shadow2DProjLod(sampler2DShadow s, vec4 c, float l) { return vec4(vec3(textureProjLod(s, c, l)), 1.0); }
"""

_VERSION = re.compile(r"^[ \t]*#[ \t]*version[ \t]+(\d+)[ \t]*(\w*)[ \t]*$", re.M)
_EXTENSION = re.compile(r"^[ \t]*#[ \t]*extension\b.*$", re.M)
_IDENT = re.compile(r"[A-Za-z_]\w*")
_TEXCOORD_DECL = re.compile(r"\b(?:varying|in|out)\s+vec4\s+gl_TexCoord\s*\[\s*(\d+)\s*\]\s*;")
_TEXCOORD_INDEX = re.compile(r"\bgl_(?:TexCoord|MultiTexCoord)\s*\[\s*(\d+)\s*\]")


class TranslationError(ValueError):
    """The source cannot be a GLSL 1.x shader of this stage; the message is the info log's line."""


@dataclass
class Stage:
    """A translated stage: its body (renamed source after ``#version``), and what it uses."""
    kind: str             # "vertex" or "fragment"
    version: int
    core: bool            # a GLSL 1.30+ source without the compatibility profile: used as written
    body: str             # the user's code, renamed (no #version, no #extension lines)
    extensions: list
    first_line: int       # the user's line number of the body's first line
    used: set             # gl_ built-ins the source names
    texcoords: int        # gl_TexCoord size / gl_MultiTexCoord count it needs
    renamed: dict         # user name -> its name in the translated source


def _strip_comments(source):
    """Comments become spaces (newlines kept, so line numbers hold)."""
    def blank(m):
        return re.sub(r"[^\n]", " ", m.group(0))
    return re.sub(r"/\*.*?\*/|//[^\n]*", blank, source, flags=re.S)


def parse(source, kind):
    """Translate one shader's source (a str) of ``kind`` ("vertex" or "fragment")."""
    text = _strip_comments(source.replace("\r\n", "\n"))
    m = _VERSION.search(text)
    version, profile = (int(m.group(1)), m.group(2)) if m else (110, "")
    if version not in (100, 110, 120, 130, 140, 150) and version < 330:
        raise TranslationError(f"0:1(10): error: GLSL {version} is not supported (1.10 to 4.50 are)")
    core = version >= 130 and profile != "compatibility"
    first_line = 1
    body = text
    if m:
        first_line = text[:m.end()].count("\n") + 2
        body = text[m.end() + 1:] if m.end() < len(text) else ""
        if text[:m.start()].strip():
            raise TranslationError(f"0:{first_line - 1}(1): error: #version must be the first directive")
    extensions = [e.group(0).strip() for e in _EXTENSION.finditer(body)]
    body = _EXTENSION.sub("", body)
    used, renamed = set(), {}
    if core:
        return Stage(kind, version, True, body, extensions, first_line, used, 0, renamed)
    legacy = version < 130

    def rename(match):
        word = match.group(0)
        if word == "__VERSION__":   # the user's version, not the translation's
            return str(version)
        if word.startswith("gl_"):
            if word in _UNCHANGED:
                return word
            used.add(word)
            if word in _LOOKUPS:
                return _LOOKUPS[word]
            return PREFIX + word[3:]
        if word in _LOOKUPS:
            return _LOOKUPS[word]
        if word == "ftransform":
            used.add("gl_Vertex")
            used.add("gl_ModelViewProjectionMatrix")
            return "glc_ftransform"
        if word == "main":
            return "glc_user_main"
        if word.startswith(PREFIX):
            raise TranslationError(f"error: identifier {word} is reserved (names starting with {PREFIX} are glcompat's)")
        if legacy and word in ("attribute", "varying"):
            return "in" if word == "attribute" or kind == "fragment" else "out"
        if word in _RESERVED_LATER:
            renamed[word] = PREFIX + "id_" + word
            return renamed[word]
        return word

    texcoords = _texcoord_size(source)
    declared = _TEXCOORD_DECL.search(body)
    if declared:   # GLSL 1.10 lets a shader size gl_TexCoord itself
        texcoords = int(declared.group(1))
        body = body[:declared.start()] + " " * (declared.end() - declared.start()) + body[declared.end():]
    if legacy:
        body = _ATTRIBUTE_LIST.sub(_one_per_attribute, body)
    body = _IDENT.sub(rename, body)
    if not body.strip():
        raise TranslationError("0:1(1): error: syntax error, unexpected end of file")
    if declared:
        used.add("gl_TexCoord")
    return Stage(kind, version, False, body, extensions, first_line, used, texcoords, renamed)


# `attribute vec3 a, b;` -> `attribute vec3 a; attribute vec3 b;` (same line), so that each attribute
# has a declaration of its own for glBindAttribLocation's layout qualifier.
_ATTRIBUTE_LIST = re.compile(r"\battribute\s+((?:(?:lowp|mediump|highp)\s+)?\w+)\s+(\w+(?:\s*,\s*\w+)+)\s*;")


def _one_per_attribute(match):
    kind = match.group(1)
    return " ".join(f"attribute {kind} {name.strip()};" for name in match.group(2).split(","))


def is_builtin(name):
    """Is ``name`` (of the translated source) one of glcompat's stand-ins for a gl_ built-in?"""
    return name.startswith(PREFIX) and not name.startswith(PREFIX + "id_")


def _texcoord_size(source):
    """The gl_TexCoord / gl_MultiTexCoord entries used: up to the highest constant index, or all
    of them if one is indexed by a variable."""
    if re.search(r"\bgl_TexCoord\s*\[\s*[^\d\s]", source):
        return MAX_TEXTURE_COORDS
    indices = [int(i) for i in _TEXCOORD_INDEX.findall(source)]
    indices += [int(i) for i in re.findall(r"\bgl_MultiTexCoord(\d)\b", source)]
    if not indices:
        return 1 if re.search(r"\bgl_TexCoord\b", source) else 0
    return min(MAX_TEXTURE_COORDS, max(indices) + 1)


@dataclass(frozen=True)
class Variant:
    """What GL does around the shaders that changes their code: one compiled program per variant."""
    points: bool = False            # drawing points: the fixed size and Mesa's point placement
    program_point_size: bool = False  # GL_VERTEX_PROGRAM_POINT_SIZE: the shader's gl_PointSize is used
    flat: bool = False              # GL_FLAT: the colour varyings are not interpolated
    two_side: bool = False          # GL_VERTEX_PROGRAM_TWO_SIDE: back faces read gl_BackColor
    alpha_func: int = 0             # shadergen.COMPARE_CODES of the alpha test, 0 when off
    clip_planes: int = 0            # bit i: GL_CLIP_PLANEi enabled (applies with gl_ClipVertex)
    facing: int = 0                 # outlines and vertices of unfilled polygons: 1 front, 2 back


_ALPHA_TESTS = {1: "false", 2: "a < glc_AlphaRef", 3: "a == glc_AlphaRef", 4: "a <= glc_AlphaRef",
                5: "a > glc_AlphaRef", 6: "a != glc_AlphaRef", 7: "a >= glc_AlphaRef"}


def _declare(stage_used):
    """Struct types and uniform declarations of the built-ins a stage uses."""
    lines, structs = [], []
    for name in sorted(stage_used):
        if name in UNIFORMS:
            decl, struct = UNIFORMS[name]
            if struct and struct not in structs:
                structs.append(struct)
            lines.append(decl.format(n=PREFIX + name[3:]))
        elif name in CONSTANTS:
            lines.append(f"const int {PREFIX}{name[3:]} = {CONSTANTS[name]};")
        elif name in _STRUCTS and name not in structs:
            structs.append(name)
    return [_STRUCTS[s] for s in structs] + lines


def _version_lines(stage):
    return ["#version 330 core"] + stage.extensions


def _finish(header, stage, epilogue_decl, main):
    """The source: declarations, the user's code at its own line numbers, and the wrapping main --
    if the user's code has a main (a shader of functions only, linked with others, has none)."""
    has_main = re.search(r"\bglc_user_main\s*\(", stage.body) is not None
    return "\n".join(header + epilogue_decl + [f"#line {stage.first_line}", stage.body] + ([main] if has_main else []))


def _as_written(stage):
    """A GLSL 1.30+ core stage: its own source, comments blanked."""
    return "\n".join([f"#version {stage.version}"] + stage.extensions + [f"#line {stage.first_line}", stage.body])


def vertex_source(stage, fragment, variant):
    """The core GLSL of vertex ``stage`` linked with ``fragment`` (a Stage or None) for ``variant``."""
    if stage.core:
        return _as_written(stage)
    used = set(stage.used)
    lines = _version_lines(stage)
    for name, glsl_type in ATTRIBUTES.items():
        if name in used:
            layout = "layout(location = 0) " if name == "gl_Vertex" else ""
            lines.append(f"{layout}in {glsl_type} {PREFIX}{name[3:]};")
    if "gl_SecondaryColor" in used:
        lines.append("const vec4 glc_SecondaryColor = vec4(0.0, 0.0, 0.0, 1.0);   // glSecondaryColor: not emulated")
    lines += _declare(used)
    needs = fragment.used if fragment is not None and not fragment.core else set()
    texcoords = max(stage.texcoords if "gl_TexCoord" in used else 0,
                    fragment.texcoords if fragment is not None and "gl_TexCoord" in needs else 0)
    qualifier = "flat out" if variant.flat else "out"
    outputs = []
    for name in COLOR_OUTPUTS:
        back = "Back" in name
        secondary = "Secondary" in name
        read = ("gl_SecondaryColor" if secondary else "gl_Color") in needs
        if name in used or (read and (not back or variant.two_side)):
            outputs.append(name)
            lines.append(f"{qualifier} vec4 {PREFIX}{name[3:]};")
    if texcoords:
        lines.append(f"out vec4 glc_TexCoord[{texcoords}];")
    if "gl_FogFragCoord" in used or "gl_FogFragCoord" in needs:
        lines.append("out float glc_FogFragCoord;")
    if "gl_ClipVertex" in used:
        lines.append("vec4 glc_ClipVertex;")
    if "gl_ModelViewProjectionMatrix" in used:
        lines.append("vec4 glc_ftransform() { return glc_ModelViewProjectionMatrix * glc_Vertex; }")
    decl = ["uniform float glc_PointSizeFixed;", "uniform vec2 glc_ViewportSize;", "uniform float glc_ViewportMargin;"] \
        if variant.points else []
    if variant.clip_planes and "gl_ClipVertex" in used and "gl_ClipPlane" not in used:
        decl.append(f"uniform vec4 glc_ClipPlane[{MAX_CLIP_PLANES}];")
    body = ["void main() {"]
    body += [f"    {PREFIX}{n[3:]} = vec4(0.0, 0.0, 0.0, 1.0);" for n in outputs]
    body += [f"    glc_TexCoord[{i}] = vec4(0.0, 0.0, 0.0, 1.0);" for i in range(texcoords)]
    if "gl_ClipVertex" in used:
        body.append("    glc_ClipVertex = vec4(0.0);")
    body.append("    glc_user_main();")
    # GL_CLAMP_VERTEX_COLOR is TRUE in GL 2.x: the colours the vertex stage writes are clamped
    body += [f"    {PREFIX}{n[3:]} = clamp({PREFIX}{n[3:]}, 0.0, 1.0);" for n in outputs]
    if variant.clip_planes and "gl_ClipVertex" in used:
        body += [f"    gl_ClipDistance[{i}] = dot(glc_ClipPlane[{i}], glc_ClipVertex);"
                 for i in range(MAX_CLIP_PLANES) if variant.clip_planes >> i & 1]
    if variant.points:
        if not (variant.program_point_size and "gl_PointSize" in stage.body):
            body.append("    gl_PointSize = glc_PointSizeFixed;")
        body.append(_POINT_PLACEMENT)
    body.append("}")
    return _finish(lines, stage, decl, "\n".join(body))


# Mesa's placement of aliased points, as in ffp.vert (GL's viewport is wider by a margin there).
_POINT_PLACEMENT = """    if (any(greaterThan(abs(gl_Position.xyz), vec3(gl_Position.w)))) {
        gl_Position = vec4(0.0, 0.0, 2.0, 1.0);
    } else {
        float size = max(1.0, floor(gl_PointSize + 0.5));
        vec2 win = (gl_Position.xy / gl_Position.w * 0.5 + 0.5) * glc_ViewportSize;
        win = floor(win * 256.0 + 0.5) / 256.0;
        win = mod(size, 2.0) == 1.0 ? floor(win) + 0.5 : floor(win + 0.5);
        vec2 wide = glc_ViewportSize + 2.0 * glc_ViewportMargin;
        gl_Position.xy = ((win + glc_ViewportMargin) / wide * 2.0 - 1.0) * gl_Position.w;
        gl_PointSize = size;
    }"""


def fragment_source(stage, vertex, variant):
    """The core GLSL of fragment ``stage`` linked with ``vertex`` for ``variant``."""
    if stage.core:
        return _as_written(stage)
    used = set(stage.used)
    lines = _version_lines(stage)
    qualifier = "flat in" if variant.flat else "in"
    # outlines and vertices of unfilled polygons are lines and points: their face was decided on the CPU
    lines.append("#define glc_FrontFacing " + {0: "gl_FrontFacing", 1: "true", 2: "false"}[variant.facing])
    for read, front, back in (("gl_Color", "FrontColor", "BackColor"),
                              ("gl_SecondaryColor", "FrontSecondaryColor", "BackSecondaryColor")):
        if read not in used:
            continue
        lines.append(f"{qualifier} vec4 {PREFIX}{front};")
        if variant.two_side:
            lines.append(f"{qualifier} vec4 {PREFIX}{back};")
            lines.append(f"#define {PREFIX}{read[3:]} (glc_FrontFacing ? {PREFIX}{front} : {PREFIX}{back})")
        else:
            lines.append(f"#define {PREFIX}{read[3:]} {PREFIX}{front}")
    texcoords = max(stage.texcoords if "gl_TexCoord" in used else 0,
                    vertex.texcoords if vertex is not None and not vertex.core and "gl_TexCoord" in vertex.used else 0)
    if "gl_TexCoord" in used:
        lines.append(f"in vec4 glc_TexCoord[{texcoords}];")
    if "gl_FogFragCoord" in used:
        lines.append("in float glc_FogFragCoord;")
    lines += _declare(used)
    lines.append(_SHADOW_HELPERS.strip())
    if "gl_FragData" in used:
        lines.append("layout(location = 0) out vec4 glc_FragData[8];")
    output = "glc_FragData[0]" if "gl_FragData" in used else "glc_FragColor"
    if "gl_FragData" not in used:
        lines.append("layout(location = 0) out vec4 glc_FragColor;")
    decl = ["uniform float glc_AlphaRef;"] if variant.alpha_func else []
    body = ["void main() {", "    glc_user_main();"]
    if variant.alpha_func:
        # Mesa lowers the test into the program in floating point (the fixed-function path
        # compares 8-bit steps)
        body.append(f"    float a = clamp({output}.a, 0.0, 1.0);")
        body.append(f"    if (!({_ALPHA_TESTS[variant.alpha_func]})) discard;")
    body.append("}")
    return _finish(lines, stage, decl, "\n".join(body))


def fixed_vertex_stage(texcoords):
    """GL's fixed-function vertex processing, as far as a program without a vertex shader can use
    it here: the transformed position, the unlit colour, the texture coordinates through their
    matrices and the eye distance fog uses (draws with lighting or texgen on are refused, see
    shadergen)."""
    lines = ["void main() {", "    gl_Position = ftransform();", "    gl_FrontColor = gl_Color;",
             "    gl_BackColor = gl_Color;", "    gl_FogFragCoord = abs((gl_ModelViewMatrix * gl_Vertex).z);"]
    lines += [f"    gl_TexCoord[{i}] = gl_TextureMatrix[{i}] * gl_MultiTexCoord{i};" for i in range(texcoords)]
    return parse("\n".join(lines + ["}"]), "vertex")


def fixed_fragment_stage():
    """GL's fixed-function fragment processing without texturing or fog: the colour."""
    return parse("void main() { gl_FragColor = gl_Color; }", "fragment")


def user_log(log):
    """A driver's info log about translated source in the user's names."""
    return log.replace(PREFIX + "id_", "").replace(PREFIX + "user_main", "main").replace(PREFIX, "gl_")


def merged(stages):
    """Several shader objects of one stage linked together: one translation unit."""
    if len(stages) == 1:
        return stages[0]
    first = stages[0]
    body = "\n".join(f"#line {s.first_line} {k}\n{s.body}" for k, s in enumerate(stages))
    return Stage(first.kind, max(s.version for s in stages), all(s.core for s in stages), body,
                 sorted({e for s in stages for e in s.extensions}), first.first_line,
                 set().union(*(s.used for s in stages)), max(s.texcoords for s in stages),
                 {k: v for s in stages for k, v in s.renamed.items()})


def standalone(stage):
    """The source glCompileShader compiles to report errors: the stage on its own."""
    if stage.kind == "vertex":
        return vertex_source(stage, None, Variant())
    return fragment_source(stage, None, Variant())
