"""Feedback (GL 1.5, section 5.3): glFeedbackBuffer, glRenderMode(GL_FEEDBACK), glPassThrough.

In GL_FEEDBACK mode nothing is drawn: each primitive is transformed, clipped and culled as for
selection (selection.py: Mesa's draw module's order, float32), and written as Mesa's feedback stage
writes it -- a GL_POINT_TOKEN and one vertex, a GL_LINE_TOKEN and two (Mesa writes no
GL_LINE_RESET_TOKEN, even for stippled lines), a GL_POLYGON_TOKEN, 3 and three for each
triangle (of a clipped polygon: a fan with its first vertex last) -- each vertex its
window x, y, z (and w for GL_4D_COLOR_TEXTURE), its colour and its texture coordinate as the buffer
type asks (times the texture matrix where unit 0 samples a texture, as Mesa's vertex program has it),
attributes of clipped vertices interpolated.  glRenderMode(GL_RENDER) returns PyOpenGL's
parsed records.  The colour is the vertex's own, or with GL_LIGHTING on its lit primary colour
(rasterlight's equation per vertex, the back material for the back faces of two-sided lighting,
colour material); unit 0's texture coordinates are generated where its texgen is on.
"""
from dataclasses import dataclass

import numpy as np

from .. import constants as c
from .. import state as st
from ..errors import record
from .common import checked, enum_name
from .rasterlight import generated_texcoords
from .selection import _window_z, surviving_primitives
from .vertex import BASE_FLOATS

# buffer type -> (position values, colour, texture coordinate)
TYPES = {c.GL_2D: (2, False, False), c.GL_3D: (3, False, False), c.GL_3D_COLOR: (3, True, False),
         c.GL_3D_COLOR_TEXTURE: (3, True, True), c.GL_4D_COLOR_TEXTURE: (4, True, True)}


@dataclass
class FeedbackState:
    buffer: np.ndarray = None
    type: int = c.GL_3D
    values: list = None


class Vertex:
    """A vertex of a feedback record, as PyOpenGL's: ``vertex``, ``color``, ``texture``."""
    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex, color=None, texture=None):
        self.vertex, self.color, self.texture = vertex, color, texture

    def __repr__(self):
        return f"Vertex({self.vertex!r}, {self.color!r}, {self.texture!r})"


def _state(ctx):
    if not hasattr(ctx, "feedback"):
        ctx.feedback = FeedbackState()
    return ctx.feedback


def glFeedbackBuffer(size, type, buffer=None):
    """As PyOpenGL: the buffer (float32, made when not given) is returned."""
    ctx = checked("glFeedbackBuffer")
    if not ctx:
        return None
    fb = _state(ctx)
    if ctx.render_mode == c.GL_FEEDBACK:
        return record(ctx, c.GL_INVALID_OPERATION, "glFeedbackBuffer", "glFeedbackBuffer while in GL_FEEDBACK mode")
    if type not in TYPES:
        return record(ctx, c.GL_INVALID_ENUM, "glFeedbackBuffer", f"type must be GL_2D, GL_3D, GL_3D_COLOR, "
                                                                  f"GL_3D_COLOR_TEXTURE or GL_4D_COLOR_TEXTURE, got {enum_name(type)}")
    if int(size) < 0:
        return record(ctx, c.GL_INVALID_VALUE, "glFeedbackBuffer", f"size must be >= 0, got {size}")
    fb.buffer = np.zeros(int(size), np.float32) if buffer is None else buffer
    fb.type = int(type)
    return fb.buffer


def start(ctx):
    """Entering GL_FEEDBACK: False (after GL's error) without a buffer."""
    fb = _state(ctx)
    if fb.buffer is None:
        record(ctx, c.GL_INVALID_OPERATION, "glRenderMode", "GL_FEEDBACK needs glFeedbackBuffer first")
        return False
    fb.values = []
    return True


def finish(ctx):
    """Leaving GL_FEEDBACK: the values into the buffer, and PyOpenGL's records of them."""
    fb = ctx.feedback
    values = fb.values or []
    n = min(len(values), len(fb.buffer))
    np.asarray(fb.buffer).reshape(-1)[:n] = np.asarray(values[:n], np.float32)
    if len(values) > len(fb.buffer):
        record(ctx, c.GL_STACK_OVERFLOW, "glRenderMode",
               f"the feedback buffer of {len(fb.buffer)} values is too small for {len(values)}")
    return _parse(np.asarray(values, np.float32), fb.type)


def _parse(values, kind):
    size, color, texture = TYPES[kind]
    per_vertex = size + 4 * color + 4 * texture
    out, i = [], 0

    def vertex(k):
        v = values[k:k + per_vertex]
        return Vertex(v[:size], v[size:size + 4] if color else None, v[size + 4 * color:] if texture else None)
    while i < len(values):
        token = int(values[i])
        if token in (c.GL_POINT_TOKEN, c.GL_BITMAP_TOKEN, c.GL_DRAW_PIXEL_TOKEN, c.GL_COPY_PIXEL_TOKEN):
            out.append((token, vertex(i + 1)))
            i += 1 + per_vertex
        elif token in (c.GL_LINE_TOKEN, c.GL_LINE_RESET_TOKEN):
            out.append((token, vertex(i + 1), vertex(i + 1 + per_vertex)))
            i += 1 + 2 * per_vertex
        elif token == c.GL_POLYGON_TOKEN:
            count = int(values[i + 1])
            out.append((token,) + tuple(vertex(i + 2 + k * per_vertex) for k in range(count)))
            i += 2 + count * per_vertex
        else:   # GL_PASS_THROUGH_TOKEN
            out.append((token, values[i + 1]))
            i += 2
    return out


def glPassThrough(token):
    ctx = checked("glPassThrough")
    if ctx and ctx.render_mode == c.GL_FEEDBACK:
        ctx.renderer.flush()
        ctx.feedback.values += [float(c.GL_PASS_THROUGH_TOKEN), float(token)]


def _eye_normals(ctx, vertices):
    """Eye-space positions and normals as the vertex stage has them (GL_NORMALIZE, GL_RESCALE_NORMAL)."""
    from ..renderpass import normal_matrix, normal_scale

    mv = ctx.stacks[c.GL_MODELVIEW].top
    eye = vertices[:, :4].astype(np.float64) @ mv.T
    inv_t = normal_matrix(mv)
    n = vertices[:, 8:11].astype(np.float64) @ inv_t.T
    caps = ctx.state.enable.caps
    if caps[c.GL_NORMALIZE]:
        length = np.linalg.norm(n, axis=1, keepdims=True)
        n = np.where(length > 0, n / np.where(length > 0, length, 1.0), n)
    elif caps[c.GL_RESCALE_NORMAL]:
        n = n * normal_scale(inv_t)
    return eye, n


def _material(ctx, face, colour):
    """The material of ``face`` (GL_FRONT or GL_BACK) at a vertex of ``colour``: colour material's
    tracked properties follow it."""
    import copy

    lm = ctx.state.lighting
    material = lm.front if face == c.GL_FRONT else lm.back
    if not ctx.state.enable.caps[c.GL_COLOR_MATERIAL] or lm.color_material_face not in (face, c.GL_FRONT_AND_BACK):
        return material
    material = copy.copy(material)
    mode = lm.color_material_mode
    for field in (("ambient", "diffuse") if mode == c.GL_AMBIENT_AND_DIFFUSE else
                  ({c.GL_AMBIENT: "ambient", c.GL_DIFFUSE: "diffuse", c.GL_SPECULAR: "specular",
                    c.GL_EMISSION: "emission"}[mode],)):
        setattr(material, field, tuple(float(v) for v in colour))
    return material


def _lit(ctx, eye, n, colours, back):
    """Per vertex, the lit primary colour of the front (or, ``back``, the back) face."""
    from .rasterlight import lit_color

    face, sign = (c.GL_BACK, -1.0) if back else (c.GL_FRONT, 1.0)
    return np.array([lit_color(ctx, eye[k], sign * n[k], _material(ctx, face, colours[k]), dim=False)
                     for k in range(len(eye))], np.float64).reshape(-1, 4)


def _attributes(ctx, vertices):
    """(N, 12) colour, texture coordinate and back colour of each vertex as feedback reports them:
    lit (the primary colour: Mesa's feedback has no secondary one) where GL_LIGHTING is on, and
    unit 0's coordinates generated and transformed where it samples a texture (elsewhere Mesa
    reports them as given)."""
    s = ctx.state
    colours = np.clip(vertices[:, 4:8].astype(np.float64), 0.0, 1.0)
    tex = vertices[:, BASE_FLOATS:BASE_FLOATS + 4].astype(np.float64)
    back = colours
    sampling = ctx.renderer.unit_texture(0) is not None   # Mesa's vertex program computes only a sampling unit's
    texgen = sampling and any(s.texture_enables.units[0][cap] for cap in st.TEXGEN_CAPS)
    if s.enable.caps[c.GL_LIGHTING] or texgen:
        eye, n = _eye_normals(ctx, vertices)
        if texgen:
            tex = generated_texcoords(ctx, 0, vertices[:, :4].astype(np.float64), eye, n, tex)
        if s.enable.caps[c.GL_LIGHTING]:
            raw = vertices[:, 4:8].astype(np.float64)
            front = _lit(ctx, eye, n, raw, back=False)
            back = _lit(ctx, eye, n, raw, back=True) if s.lighting.two_side else front
            colours = front
    if sampling:
        tex = tex @ ctx.texture_stacks[0].top.T
    return np.concatenate([colours, tex, back], axis=1)


def _back_facing(ctx, clip):
    xy = clip[:3, :2] / clip[:3, 3:4]
    (ax, ay), (bx, by) = xy[1] - xy[0], xy[2] - xy[0]
    return ((ax * by - ay * bx) > 0) != (ctx.state.polygon.front_face == c.GL_CCW)


def feedback_primitives(ctx, vertices, groups):
    """The renderer's draw in GL_FEEDBACK mode: records instead of pixels."""
    attributes = _attributes(ctx, np.asarray(vertices))
    two_sided = ctx.state.enable.caps[c.GL_LIGHTING] and ctx.state.lighting.two_side
    for size, points, clipped in surviving_primitives(ctx, vertices, groups, attributes):
        if size == 3 and two_sided and _back_facing(ctx, points[:, :4]):
            points = points.copy()
            points[:, 4:8] = points[:, 12:16]
        if size == 3 and not clipped:
            _write(ctx, [float(c.GL_POLYGON_TOKEN), 3.0], points)
        elif size == 3:     # Mesa's clipper: a fan about the first vertex, put last (the provoking one)
            for k in range(1, len(points) - 1):
                _write(ctx, [float(c.GL_POLYGON_TOKEN), 3.0], points[[k, k + 1, 0]])
        elif size == 2:
            _write(ctx, [float(c.GL_LINE_TOKEN)], points[:2])   # Mesa writes no GL_LINE_RESET_TOKEN
        else:
            _write(ctx, [float(c.GL_POINT_TOKEN)], points[:1])


def _write(ctx, head, points):
    size, color, texture = TYPES[ctx.feedback.type]
    clip = points[:, :4].astype(np.float32)
    z = _window_z(ctx, clip)
    x, y = _window_xy(ctx, clip)
    out = list(head)
    for k in range(len(points)):
        out += [float(x[k]), float(y[k])][:size] + ([float(z[k])] if size >= 3 else []) + \
               ([float(clip[k, 3])] if size == 4 else [])
        if color:
            out += [float(v) for v in points[k, 4:8]]
        if texture:
            out += [float(v) for v in points[k, 8:12]]
    ctx.feedback.values += out


def _window_xy(ctx, clip):
    """Window x and y as the draw module's viewport transform computes them, in float32."""
    vx, vy, vw, vh = (np.float32(v) for v in ctx.state.viewport.viewport)
    inv_w = np.float32(1.0) / clip[:, 3]
    x = clip[:, 0] * inv_w * (vw * np.float32(0.5)) + (vx + vw * np.float32(0.5))
    y = clip[:, 1] * inv_w * (vh * np.float32(0.5)) + (vy + vh * np.float32(0.5))
    return x, y


__all__ = [n for n in globals() if n.startswith("gl")]
