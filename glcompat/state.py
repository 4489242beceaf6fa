"""The fixed-function state, one plain dataclass per GL attribute group.

glPushAttrib copies whole groups (``clone``: a deep copy) and glPopAttrib puts them back, so every
value that an attribute group saves lives in exactly one of these objects.  Enables are kept in
``EnableState.caps`` and each group lists the caps it saves besides (GL 1.5 spec, table 6.x).
"""
import copy
from dataclasses import dataclass, field, is_dataclass

from . import constants as c

_SHARED = (int, float, bool, str, bytes, type(None), frozenset)


def clone(value):
    """A deep copy of a state value, as copy.deepcopy makes it but without its memo and reduce
    machinery (most of glPushAttrib's cost): dataclasses, lists, dicts and tuples copied, numbers
    and strings shared; anything else goes to deepcopy."""
    kind = type(value)
    if kind in _SHARED:
        return value
    if kind is tuple:
        return value if all(type(v) in _SHARED for v in value) else tuple(clone(v) for v in value)
    if kind is list:
        return [clone(v) for v in value]
    if kind is dict:
        return {k: clone(v) for k, v in value.items()}
    if is_dataclass(value) and not isinstance(value, type):
        new = object.__new__(kind)
        new.__dict__.update({k: clone(v) for k, v in value.__dict__.items()})
        return new
    return copy.deepcopy(value)


@dataclass
class CurrentState:  # GL_CURRENT_BIT (the current vertex values live in the immediate-mode buffer)
    color: tuple = (1.0, 1.0, 1.0, 1.0)
    normal: tuple = (0.0, 0.0, 1.0)
    texcoord: tuple = (0.0, 0.0, 0.0, 1.0)
    fog_coord: float = 0.0
    multi_texcoords: tuple = ((0.0, 0.0, 0.0, 1.0),) * 7   # units 1..7
    raster_position: tuple = (0.0, 0.0, 0.0, 1.0)         # window coordinates (glRasterPos, glWindowPos)
    raster_valid: bool = True
    raster_color: tuple = (1.0, 1.0, 1.0, 1.0)
    raster_distance: float = 0.0
    raster_texcoords: tuple = ((0.0, 0.0, 0.0, 1.0),) * 8   # per unit, through its texture matrix


@dataclass
class ViewportState:  # GL_VIEWPORT_BIT
    viewport: tuple = (0, 0, 0, 0)
    depth_range: tuple = (0.0, 1.0)


@dataclass
class DepthState:  # GL_DEPTH_BUFFER_BIT
    func: int = c.GL_LESS
    mask: bool = True
    clear: float = 1.0


@dataclass
class ColorBufferState:  # GL_COLOR_BUFFER_BIT
    clear: tuple = (0.0, 0.0, 0.0, 0.0)
    mask: tuple = (True, True, True, True)


@dataclass
class PixelModeState:  # GL_PIXEL_MODE_BIT: the zoom, pixel transfer and the pixel maps
    zoom: tuple = (1.0, 1.0)
    scale: tuple = (1.0, 1.0, 1.0, 1.0)   # GL_RED_SCALE ... GL_ALPHA_SCALE
    bias: tuple = (0.0, 0.0, 0.0, 0.0)
    depth_scale: float = 1.0
    depth_bias: float = 0.0
    map_color: bool = False
    map_stencil: bool = False
    index_shift: int = 0
    index_offset: int = 0


@dataclass
class AccumState:  # GL_ACCUM_BUFFER_BIT
    clear: tuple = (0.0, 0.0, 0.0, 0.0)


@dataclass
class StencilState:  # GL_STENCIL_BUFFER_BIT
    clear: int = 0
    writemask: int = 0xFF
    func: int = c.GL_ALWAYS
    ref: int = 0
    value_mask: int = 0xFF
    fail: int = c.GL_KEEP
    zfail: int = c.GL_KEEP
    zpass: int = c.GL_KEEP


@dataclass
class PolygonState:  # GL_POLYGON_BIT
    cull_face: int = c.GL_BACK
    front_face: int = c.GL_CCW
    mode_front: int = c.GL_FILL
    mode_back: int = c.GL_FILL
    offset_factor: float = 0.0
    offset_units: float = 0.0


@dataclass
class LineState:  # GL_LINE_BIT
    width: float = 1.0
    stipple_factor: int = 1
    stipple_pattern: int = 0xFFFF


@dataclass
class PointState:  # GL_POINT_BIT
    size: float = 1.0


@dataclass
class ScissorState:  # GL_SCISSOR_BIT
    box: tuple = (0, 0, 0, 0)


@dataclass
class Light:
    ambient: tuple = (0.0, 0.0, 0.0, 1.0)
    diffuse: tuple = (0.0, 0.0, 0.0, 1.0)
    specular: tuple = (0.0, 0.0, 0.0, 1.0)
    position: tuple = (0.0, 0.0, 1.0, 0.0)        # in eye coordinates (transformed at the call)
    spot_direction: tuple = (0.0, 0.0, -1.0)      # in eye coordinates
    spot_exponent: float = 0.0
    spot_cutoff: float = 180.0
    attenuation: tuple = (1.0, 0.0, 0.0)          # constant, linear, quadratic


def _light0():
    return Light(diffuse=(1.0, 1.0, 1.0, 1.0), specular=(1.0, 1.0, 1.0, 1.0))


@dataclass
class Material:
    ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    diffuse: tuple = (0.8, 0.8, 0.8, 1.0)
    specular: tuple = (0.0, 0.0, 0.0, 1.0)
    emission: tuple = (0.0, 0.0, 0.0, 1.0)
    shininess: float = 0.0


MAX_LIGHTS = 8


@dataclass
class LightingState:  # GL_LIGHTING_BIT
    shade_model: int = c.GL_SMOOTH
    lights: list = field(default_factory=lambda: [_light0()] + [Light() for _ in range(MAX_LIGHTS - 1)])
    model_ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    local_viewer: bool = False
    two_side: bool = False
    color_control: int = c.GL_SINGLE_COLOR
    front: Material = field(default_factory=Material)
    back: Material = field(default_factory=Material)
    color_material_face: int = c.GL_FRONT_AND_BACK
    color_material_mode: int = c.GL_AMBIENT_AND_DIFFUSE


@dataclass
class FogState:  # GL_FOG_BIT
    mode: int = c.GL_EXP
    density: float = 1.0
    start: float = 0.0
    end: float = 1.0
    color: tuple = (0.0, 0.0, 0.0, 0.0)
    coord_src: int = c.GL_FRAGMENT_DEPTH


@dataclass
class BlendState:  # part of GL_COLOR_BUFFER_BIT
    src_rgb: int = c.GL_ONE
    dst_rgb: int = c.GL_ZERO
    src_alpha: int = c.GL_ONE
    dst_alpha: int = c.GL_ZERO
    eq_rgb: int = c.GL_FUNC_ADD
    eq_alpha: int = c.GL_FUNC_ADD
    color: tuple = (0.0, 0.0, 0.0, 0.0)
    alpha_func: int = c.GL_ALWAYS
    alpha_ref: float = 0.0
    logic_op: int = c.GL_COPY


MAX_CLIP_PLANES = 6


@dataclass
class TransformState:  # GL_TRANSFORM_BIT
    matrix_mode: int = c.GL_MODELVIEW
    clip_planes: list = field(default_factory=lambda: [(0.0, 0.0, 0.0, 0.0)] * MAX_CLIP_PLANES)  # eye space


# glcompat's own hint targets (outside every registered GL enum range): GL_NICEST asks for the
# per-fragment variant of a computation GL does per vertex; the default matches GL (and Mesa).
LIGHTING_HINT = 0x7F0001
TEXGEN_HINT = 0x7F0002


@dataclass
class EvalState:  # GL_EVAL_BIT, besides the map enables: the grids of glMapGrid, (n, u1, u2) per axis
    grid1: tuple = ((1, 0.0, 1.0),)
    grid2: tuple = ((1, 0.0, 1.0), (1, 0.0, 1.0))


@dataclass
class HintState:  # GL_HINT_BIT
    hints: dict = field(default_factory=lambda: {
        c.GL_PERSPECTIVE_CORRECTION_HINT: c.GL_DONT_CARE, c.GL_POINT_SMOOTH_HINT: c.GL_DONT_CARE,
        c.GL_LINE_SMOOTH_HINT: c.GL_DONT_CARE, c.GL_POLYGON_SMOOTH_HINT: c.GL_DONT_CARE,
        c.GL_FOG_HINT: c.GL_DONT_CARE, LIGHTING_HINT: c.GL_DONT_CARE, TEXGEN_HINT: c.GL_DONT_CARE,
        # hints that change nothing glcompat does (gluBuild2DMipmaps and GL_GENERATE_MIPMAP filter one
        # way; nothing is compressed), kept for glGet
        c.GL_GENERATE_MIPMAP_HINT: c.GL_DONT_CARE, c.GL_TEXTURE_COMPRESSION_HINT: c.GL_DONT_CARE,
        c.GL_FRAGMENT_SHADER_DERIVATIVE_HINT: c.GL_DONT_CARE})


MAX_TEXTURE_UNITS = 8
TEXTURE_TARGET_CAPS = (c.GL_TEXTURE_1D, c.GL_TEXTURE_2D, c.GL_TEXTURE_3D, c.GL_TEXTURE_CUBE_MAP)
TEXGEN_CAPS = (c.GL_TEXTURE_GEN_S, c.GL_TEXTURE_GEN_T, c.GL_TEXTURE_GEN_R, c.GL_TEXTURE_GEN_Q)
TEXGEN_COORDS = (c.GL_S, c.GL_T, c.GL_R, c.GL_Q)


@dataclass
class TexEnv:
    mode: int = c.GL_MODULATE
    color: tuple = (0.0, 0.0, 0.0, 0.0)
    combine_rgb: int = c.GL_MODULATE
    combine_alpha: int = c.GL_MODULATE
    source_rgb: tuple = (c.GL_TEXTURE, c.GL_PREVIOUS, c.GL_CONSTANT)
    source_alpha: tuple = (c.GL_TEXTURE, c.GL_PREVIOUS, c.GL_CONSTANT)
    operand_rgb: tuple = (c.GL_SRC_COLOR, c.GL_SRC_COLOR, c.GL_SRC_ALPHA)
    operand_alpha: tuple = (c.GL_SRC_ALPHA, c.GL_SRC_ALPHA, c.GL_SRC_ALPHA)
    rgb_scale: float = 1.0
    alpha_scale: float = 1.0


def _unit_planes():
    return [(1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0)]


@dataclass
class TextureUnit:
    bindings: dict = field(default_factory=lambda: {t: 0 for t in TEXTURE_TARGET_CAPS})
    env: TexEnv = field(default_factory=TexEnv)
    texgen_mode: list = field(default_factory=lambda: [c.GL_EYE_LINEAR] * 4)
    object_plane: list = field(default_factory=_unit_planes)
    eye_plane: list = field(default_factory=_unit_planes)   # eye space (transformed at the call)


@dataclass
class TextureState:  # GL_TEXTURE_BIT (with the enables below)
    units: list = field(default_factory=lambda: [TextureUnit() for _ in range(MAX_TEXTURE_UNITS)])
    active: int = 0
    client_active: int = 0


@dataclass
class TextureEnables:  # saved by both GL_TEXTURE_BIT and GL_ENABLE_BIT
    units: list = field(default_factory=lambda: [{cap: False for cap in TEXTURE_TARGET_CAPS + TEXGEN_CAPS}
                                                 for _ in range(MAX_TEXTURE_UNITS)])


LIGHT_CAPS = tuple(c.GL_LIGHT0 + i for i in range(MAX_LIGHTS))
CLIP_CAPS = tuple(c.GL_CLIP_PLANE0 + i for i in range(MAX_CLIP_PLANES))

# The capabilities glEnable accepts; later features add theirs here.
CAPS = (c.GL_DEPTH_TEST, c.GL_CULL_FACE, c.GL_SCISSOR_TEST, c.GL_LINE_STIPPLE, c.GL_BLEND,
        c.GL_DITHER, c.GL_POINT_SMOOTH, c.GL_LINE_SMOOTH, c.GL_POLYGON_SMOOTH, c.GL_NORMALIZE,
        c.GL_RESCALE_NORMAL, c.GL_POLYGON_OFFSET_FILL, c.GL_POLYGON_OFFSET_LINE,
        c.GL_POLYGON_OFFSET_POINT, c.GL_LIGHTING, c.GL_FOG, c.GL_ALPHA_TEST,
        c.GL_STENCIL_TEST, c.GL_COLOR_LOGIC_OP, c.GL_POLYGON_STIPPLE, c.GL_COLOR_MATERIAL) + LIGHT_CAPS + CLIP_CAPS
# Multisampling's capabilities: state only, as GL says they are when the framebuffer has no sample
# buffers (GL_SAMPLE_BUFFERS is 0 in glcompat's).
MULTISAMPLE_CAPS = (c.GL_MULTISAMPLE, c.GL_SAMPLE_ALPHA_TO_COVERAGE, c.GL_SAMPLE_ALPHA_TO_ONE, c.GL_SAMPLE_COVERAGE)
# The evaluators' maps and GL_AUTO_NORMAL.
EVAL_CAPS = tuple(getattr(c, f"GL_MAP{d}_{kind}") for d in (1, 2) for kind in (
    "VERTEX_3", "VERTEX_4", "INDEX", "COLOR_4", "NORMAL", "TEXTURE_COORD_1", "TEXTURE_COORD_2", "TEXTURE_COORD_3",
    "TEXTURE_COORD_4")) + (c.GL_AUTO_NORMAL,)
# What GL does around a GLSL program's shaders: the shader's point size, back colours for back faces.
PROGRAM_CAPS = (c.GL_VERTEX_PROGRAM_POINT_SIZE, c.GL_VERTEX_PROGRAM_TWO_SIDE)
CAPS += MULTISAMPLE_CAPS + EVAL_CAPS + PROGRAM_CAPS

# Caps that default to on.
_DEFAULT_ON = {c.GL_DITHER, c.GL_MULTISAMPLE}


@dataclass
class EnableState:  # GL_ENABLE_BIT
    caps: dict = field(default_factory=lambda: {cap: cap in _DEFAULT_ON for cap in CAPS})


@dataclass
class State:
    current: CurrentState = field(default_factory=CurrentState)
    viewport: ViewportState = field(default_factory=ViewportState)
    depth: DepthState = field(default_factory=DepthState)
    color: ColorBufferState = field(default_factory=ColorBufferState)
    stencil: StencilState = field(default_factory=StencilState)
    polygon: PolygonState = field(default_factory=PolygonState)
    line: LineState = field(default_factory=LineState)
    point: PointState = field(default_factory=PointState)
    scissor: ScissorState = field(default_factory=ScissorState)
    lighting: LightingState = field(default_factory=LightingState)
    fog: FogState = field(default_factory=FogState)
    blend: BlendState = field(default_factory=BlendState)
    texture: TextureState = field(default_factory=TextureState)
    texture_enables: TextureEnables = field(default_factory=TextureEnables)
    transform: TransformState = field(default_factory=TransformState)
    hint: HintState = field(default_factory=HintState)
    eval: EvalState = field(default_factory=EvalState)
    accum: AccumState = field(default_factory=AccumState)
    pixel_mode: PixelModeState = field(default_factory=PixelModeState)
    # glPixelMap's GL_PIXEL_MAP_I_TO_I ... GL_PIXEL_MAP_A_TO_A (0x0C70-0x0C79), one entry, 0, at first:
    # in no attribute group (glPopAttrib leaves them)
    pixel_maps: dict = field(default_factory=lambda: {m: (0.0,) for m in range(0x0C70, 0x0C7A)})
    enable: EnableState = field(default_factory=EnableState)

    def enabled(self, cap):
        return self.enable.caps[cap]


# attribute bit -> (State fields it saves, caps it saves besides ENABLE_BIT's copy of all)
ATTRIB_GROUPS = {
    c.GL_CURRENT_BIT: (("current",), ()),
    c.GL_VIEWPORT_BIT: (("viewport",), ()),
    c.GL_DEPTH_BUFFER_BIT: (("depth",), (c.GL_DEPTH_TEST,)),
    c.GL_COLOR_BUFFER_BIT: (("color", "blend"), (c.GL_BLEND, c.GL_DITHER, c.GL_ALPHA_TEST, c.GL_COLOR_LOGIC_OP)),
    c.GL_STENCIL_BUFFER_BIT: (("stencil",), (c.GL_STENCIL_TEST,)),
    c.GL_POLYGON_BIT: (("polygon",), (c.GL_CULL_FACE, c.GL_POLYGON_SMOOTH, c.GL_POLYGON_STIPPLE,
                                      c.GL_POLYGON_OFFSET_FILL, c.GL_POLYGON_OFFSET_LINE,
                                      c.GL_POLYGON_OFFSET_POINT)),
    c.GL_LINE_BIT: (("line",), (c.GL_LINE_SMOOTH, c.GL_LINE_STIPPLE)),
    c.GL_POINT_BIT: (("point",), (c.GL_POINT_SMOOTH,)),
    c.GL_SCISSOR_BIT: (("scissor",), (c.GL_SCISSOR_TEST,)),
    c.GL_LIGHTING_BIT: (("lighting",), (c.GL_LIGHTING, c.GL_COLOR_MATERIAL) + LIGHT_CAPS),
    c.GL_TRANSFORM_BIT: (("transform",), (c.GL_NORMALIZE, c.GL_RESCALE_NORMAL) + CLIP_CAPS),
    c.GL_HINT_BIT: (("hint",), ()),
    c.GL_EVAL_BIT: (("eval",), EVAL_CAPS),
    c.GL_ACCUM_BUFFER_BIT: (("accum",), ()),
    c.GL_PIXEL_MODE_BIT: (("pixel_mode",), ()),
    c.GL_ENABLE_BIT: (("enable", "texture_enables"), ()),
    c.GL_FOG_BIT: (("fog",), (c.GL_FOG,)),
    c.GL_TEXTURE_BIT: (("texture", "texture_enables"), ()),
}


def push_groups(state, mask):
    """What glPushAttrib(mask) saves: (mask, {field: copy}, {cap: enabled})."""
    fields, caps = {}, {}
    for bit, (names, group_caps) in ATTRIB_GROUPS.items():
        if mask & bit:
            for name in names:
                fields[name] = clone(getattr(state, name))
            for cap in group_caps:
                caps[cap] = state.enable.caps[cap]
    return mask, fields, caps


def pop_groups(state, saved):
    _mask, fields, caps = saved
    for name, value in fields.items():
        setattr(state, name, value)
    state.enable.caps.update(caps)
