"""The fixed-function state, one plain dataclass per GL attribute group.

glPushAttrib copies whole groups (``copy.deepcopy``) and glPopAttrib puts them back, so every value
that an attribute group saves lives in exactly one of these objects.  Enables are kept in
``EnableState.caps`` and each group lists the caps it saves besides (GL 1.5 spec, table 6.x).
"""
import copy
from dataclasses import dataclass, field

from . import constants as c


@dataclass
class CurrentState:  # GL_CURRENT_BIT (the current vertex values live in the immediate-mode buffer)
    color: tuple = (1.0, 1.0, 1.0, 1.0)
    normal: tuple = (0.0, 0.0, 1.0)
    texcoord: tuple = (0.0, 0.0, 0.0, 1.0)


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
class StencilState:  # GL_STENCIL_BUFFER_BIT
    clear: int = 0
    writemask: int = 0xFF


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
class LightingState:  # GL_LIGHTING_BIT (the lighting issue fills in the rest)
    shade_model: int = c.GL_SMOOTH


@dataclass
class TransformState:  # GL_TRANSFORM_BIT
    matrix_mode: int = c.GL_MODELVIEW


@dataclass
class HintState:  # GL_HINT_BIT
    hints: dict = field(default_factory=lambda: {
        c.GL_PERSPECTIVE_CORRECTION_HINT: c.GL_DONT_CARE, c.GL_POINT_SMOOTH_HINT: c.GL_DONT_CARE,
        c.GL_LINE_SMOOTH_HINT: c.GL_DONT_CARE, c.GL_POLYGON_SMOOTH_HINT: c.GL_DONT_CARE,
        c.GL_FOG_HINT: c.GL_DONT_CARE})


# The capabilities glEnable accepts today; later features add theirs here.
CAPS = (c.GL_DEPTH_TEST, c.GL_CULL_FACE, c.GL_SCISSOR_TEST, c.GL_LINE_STIPPLE, c.GL_BLEND,
        c.GL_DITHER, c.GL_POINT_SMOOTH, c.GL_LINE_SMOOTH, c.GL_POLYGON_SMOOTH, c.GL_NORMALIZE,
        c.GL_POLYGON_OFFSET_FILL, c.GL_POLYGON_OFFSET_LINE, c.GL_POLYGON_OFFSET_POINT,
        c.GL_LIGHTING, c.GL_TEXTURE_2D, c.GL_FOG, c.GL_ALPHA_TEST, c.GL_STENCIL_TEST,
        c.GL_COLOR_LOGIC_OP, c.GL_POLYGON_STIPPLE, c.GL_COLOR_MATERIAL)

# Caps that default to on.
_DEFAULT_ON = {c.GL_DITHER}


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
    transform: TransformState = field(default_factory=TransformState)
    hint: HintState = field(default_factory=HintState)
    enable: EnableState = field(default_factory=EnableState)

    def enabled(self, cap):
        return self.enable.caps[cap]


# attribute bit -> (State fields it saves, caps it saves besides ENABLE_BIT's copy of all)
ATTRIB_GROUPS = {
    c.GL_CURRENT_BIT: (("current",), ()),
    c.GL_VIEWPORT_BIT: (("viewport",), ()),
    c.GL_DEPTH_BUFFER_BIT: (("depth",), (c.GL_DEPTH_TEST,)),
    c.GL_COLOR_BUFFER_BIT: (("color",), (c.GL_BLEND, c.GL_DITHER, c.GL_ALPHA_TEST, c.GL_COLOR_LOGIC_OP)),
    c.GL_STENCIL_BUFFER_BIT: (("stencil",), (c.GL_STENCIL_TEST,)),
    c.GL_POLYGON_BIT: (("polygon",), (c.GL_CULL_FACE, c.GL_POLYGON_SMOOTH, c.GL_POLYGON_STIPPLE,
                                      c.GL_POLYGON_OFFSET_FILL, c.GL_POLYGON_OFFSET_LINE,
                                      c.GL_POLYGON_OFFSET_POINT)),
    c.GL_LINE_BIT: (("line",), (c.GL_LINE_SMOOTH, c.GL_LINE_STIPPLE)),
    c.GL_POINT_BIT: (("point",), (c.GL_POINT_SMOOTH,)),
    c.GL_SCISSOR_BIT: (("scissor",), (c.GL_SCISSOR_TEST,)),
    c.GL_LIGHTING_BIT: (("lighting",), (c.GL_LIGHTING, c.GL_COLOR_MATERIAL)),
    c.GL_TRANSFORM_BIT: (("transform",), (c.GL_NORMALIZE,)),
    c.GL_HINT_BIT: (("hint",), ()),
    c.GL_ENABLE_BIT: (("enable",), ()),
    c.GL_FOG_BIT: ((), (c.GL_FOG,)),
    c.GL_TEXTURE_BIT: ((), (c.GL_TEXTURE_2D,)),
}


def push_groups(state, mask):
    """What glPushAttrib(mask) saves: (mask, {field: copy}, {cap: enabled})."""
    fields, caps = {}, {}
    for bit, (names, group_caps) in ATTRIB_GROUPS.items():
        if mask & bit:
            for name in names:
                fields[name] = copy.deepcopy(getattr(state, name))
            for cap in group_caps:
                caps[cap] = state.enable.caps[cap]
    return mask, fields, caps


def pop_groups(state, saved):
    _mask, fields, caps = saved
    for name, value in fields.items():
        setattr(state, name, value)
    state.enable.caps.update(caps)
