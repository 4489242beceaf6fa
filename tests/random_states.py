"""Seeded random fixed-function states and the geometry drawn in them, as a list of GL calls that
runs unchanged on Mesa (PyOpenGL) and on glcompat.  See test_random_states."""
import numpy as np

# A state is a list of steps: ("gl" or "glu", function name, arguments), ("quadric", kind, arguments),
# ("list", steps) for steps compiled into a display list and called, ("arrays", ...) for an array draw.


class StateBuilder:
    def __init__(self, seed):
        self.rng = np.random.default_rng(seed)
        self.steps = []
        self.features = set()

    def gl(self, name, *args):
        self.steps.append(("gl", name, args))

    def glu(self, name, *args):
        self.steps.append(("glu", name, args))

    def pick(self, *options):
        return options[int(self.rng.integers(len(options)))]

    def chance(self, p):
        return bool(self.rng.random() < p)

    def color(self, alpha=1.0):
        return tuple(float(x) for x in np.round(self.rng.random(3), 3)) + (alpha,)


def _view(b):
    b.gl("glMatrixMode", "GL_PROJECTION")
    b.gl("glLoadIdentity")
    if b.chance(0.7):
        b.glu("gluPerspective", float(b.pick(30, 45, 60)), 1.0, 1.0, 12.0)
    else:
        b.gl("glOrtho", -1.6, 1.6, -1.6, 1.6, 1.0, 12.0)
    b.gl("glMatrixMode", "GL_MODELVIEW")
    b.gl("glLoadIdentity")
    b.glu("gluLookAt", 0.3, 0.5, 4.0, 0, 0, 0, 0, 1, 0)


def _lighting(b):
    if not b.chance(0.6):
        return
    b.features.add("lighting")
    b.gl("glEnable", "GL_LIGHTING")
    for i in range(int(b.rng.integers(1, 4))):
        light = f"GL_LIGHT{int(b.rng.integers(0, 8))}"
        b.gl("glEnable", light)
        kind = b.pick("directional", "positional", "spot", "attenuated")
        w = 0.0 if kind == "directional" else 1.0
        b.gl("glLightfv", light, "GL_POSITION", (float(b.rng.uniform(-2, 2)), float(b.rng.uniform(-1, 3)), 3.0, w))
        b.gl("glLightfv", light, "GL_DIFFUSE", b.color())
        b.gl("glLightfv", light, "GL_SPECULAR", b.color())
        b.gl("glLightfv", light, "GL_AMBIENT", b.color())
        if kind == "spot":
            b.gl("glLightfv", light, "GL_SPOT_DIRECTION", (0.1, -0.2, -1.0))
            b.gl("glLightf", light, "GL_SPOT_CUTOFF", float(b.pick(20, 35, 60)))
            b.gl("glLightf", light, "GL_SPOT_EXPONENT", float(b.pick(0, 4, 16)))
        if kind == "attenuated":
            b.gl("glLightf", light, "GL_LINEAR_ATTENUATION", 0.2)
            b.gl("glLightf", light, "GL_QUADRATIC_ATTENUATION", 0.05)
    face = b.pick("GL_FRONT", "GL_FRONT_AND_BACK")
    b.gl("glMaterialfv", face, "GL_DIFFUSE", b.color())
    b.gl("glMaterialfv", face, "GL_SPECULAR", b.color())
    b.gl("glMaterialf", face, "GL_SHININESS", float(b.pick(0, 8, 30, 100)))
    b.gl("glMaterialfv", face, "GL_EMISSION", b.color())
    if b.chance(0.3):
        b.gl("glLightModeli", "GL_LIGHT_MODEL_TWO_SIDE", 1)
    if b.chance(0.3):
        b.gl("glLightModeli", "GL_LIGHT_MODEL_LOCAL_VIEWER", 1)
    if b.chance(0.3):
        b.gl("glLightModeli", "GL_LIGHT_MODEL_COLOR_CONTROL", "GL_SEPARATE_SPECULAR_COLOR")
    if b.chance(0.3):
        b.gl("glColorMaterial", b.pick("GL_FRONT", "GL_FRONT_AND_BACK"),
             b.pick("GL_AMBIENT_AND_DIFFUSE", "GL_DIFFUSE", "GL_EMISSION", "GL_SPECULAR"))
        b.gl("glEnable", "GL_COLOR_MATERIAL")
    if b.chance(0.5):
        b.gl("glEnable", b.pick("GL_NORMALIZE", "GL_RESCALE_NORMAL"))


def _fog(b):
    if not b.chance(0.35):
        return
    b.features.add("fog")
    b.gl("glEnable", "GL_FOG")
    mode = b.pick("GL_LINEAR", "GL_EXP", "GL_EXP2")
    b.gl("glFogi", "GL_FOG_MODE", mode)
    b.gl("glFogf", "GL_FOG_DENSITY", float(b.pick(0.1, 0.3, 0.7)))
    b.gl("glFogf", "GL_FOG_START", 2.5)
    b.gl("glFogf", "GL_FOG_END", 6.0)
    b.gl("glFogfv", "GL_FOG_COLOR", b.color())


TEXTURE_FORMATS = {"GL_RGB": 3, "GL_RGBA": 4, "GL_LUMINANCE": 1, "GL_ALPHA": 1, "GL_LUMINANCE_ALPHA": 2,
                   "GL_INTENSITY": 1}
CLIENT_FORMATS = {1: "GL_LUMINANCE", 2: "GL_LUMINANCE_ALPHA", 3: "GL_RGB", 4: "GL_RGBA"}


def _texture_image(b, target, internal, size):
    comps = TEXTURE_FORMATS[internal]
    client = CLIENT_FORMATS[comps] if internal != "GL_ALPHA" else "GL_ALPHA"
    shape = {"GL_TEXTURE_1D": (size,), "GL_TEXTURE_2D": (size, size), "GL_TEXTURE_3D": (4, size, size)}
    if target == "GL_TEXTURE_CUBE_MAP":
        for face in ("POSITIVE_X", "NEGATIVE_X", "POSITIVE_Y", "NEGATIVE_Y", "POSITIVE_Z", "NEGATIVE_Z"):
            data = b.rng.integers(0, 256, (size, size, comps), dtype=np.uint8)
            b.gl("glTexImage2D", f"GL_TEXTURE_CUBE_MAP_{face}", 0, internal, size, size, 0, client,
                 "GL_UNSIGNED_BYTE", data)
        return
    data = b.rng.integers(0, 256, shape[target] + (comps,), dtype=np.uint8)
    if target == "GL_TEXTURE_1D":
        b.gl("glTexImage1D", target, 0, internal, size, 0, client, "GL_UNSIGNED_BYTE", data)
    elif target == "GL_TEXTURE_2D":
        b.gl("glTexImage2D", target, 0, internal, size, size, 0, client, "GL_UNSIGNED_BYTE", data)
    else:
        b.gl("glTexImage3D", target, 0, internal, size, size, 4, 0, client, "GL_UNSIGNED_BYTE", data)


def _texture_unit(b, unit):
    b.gl("glActiveTexture", f"GL_TEXTURE{unit}")
    target = b.pick("GL_TEXTURE_2D", "GL_TEXTURE_2D", "GL_TEXTURE_1D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP")
    b.features.add(target)
    name = ("texture", unit)
    b.steps.append(("texture", name, target))
    b.gl("glPixelStorei", "GL_UNPACK_ALIGNMENT", 1)
    _texture_image(b, target, b.pick(*TEXTURE_FORMATS), 8)
    b.gl("glTexParameteri", target, "GL_TEXTURE_MIN_FILTER", b.pick("GL_NEAREST", "GL_LINEAR"))
    b.gl("glTexParameteri", target, "GL_TEXTURE_MAG_FILTER", b.pick("GL_NEAREST", "GL_LINEAR"))
    for wrap in ("GL_TEXTURE_WRAP_S", "GL_TEXTURE_WRAP_T"):
        b.gl("glTexParameteri", target, wrap, b.pick("GL_REPEAT", "GL_CLAMP_TO_EDGE", "GL_MIRRORED_REPEAT"))
    b.gl("glEnable", target)
    env = b.pick("GL_MODULATE", "GL_REPLACE", "GL_DECAL", "GL_BLEND", "GL_ADD", "GL_COMBINE")
    b.gl("glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", env)
    b.gl("glTexEnvfv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR", b.color(0.5))
    if env == "GL_COMBINE":
        b.features.add("combine")
        b.gl("glTexEnvi", "GL_TEXTURE_ENV", "GL_COMBINE_RGB",
             b.pick("GL_REPLACE", "GL_MODULATE", "GL_ADD", "GL_ADD_SIGNED", "GL_INTERPOLATE", "GL_SUBTRACT",
                    "GL_DOT3_RGB"))
        b.gl("glTexEnvi", "GL_TEXTURE_ENV", "GL_COMBINE_ALPHA", b.pick("GL_REPLACE", "GL_MODULATE", "GL_ADD"))
        b.gl("glTexEnvi", "GL_TEXTURE_ENV", "GL_SOURCE1_RGB", b.pick("GL_PREVIOUS", "GL_CONSTANT", "GL_PRIMARY_COLOR"))
        b.gl("glTexEnvi", "GL_TEXTURE_ENV", "GL_OPERAND0_RGB", b.pick("GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR"))
        b.gl("glTexEnvf", "GL_TEXTURE_ENV", "GL_RGB_SCALE", float(b.pick(1, 2)))
    if b.chance(0.35):
        b.features.add("texgen")
        mode = b.pick("GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP", "GL_REFLECTION_MAP", "GL_NORMAL_MAP")
        coords = ("S", "T") if mode == "GL_SPHERE_MAP" else ("S", "T", "R")
        for coord in coords:
            b.gl("glTexGeni", f"GL_{coord}", "GL_TEXTURE_GEN_MODE", mode)
            b.gl("glEnable", f"GL_TEXTURE_GEN_{coord}")
    if b.chance(0.3):
        b.gl("glMatrixMode", "GL_TEXTURE")
        b.gl("glRotatef", 30.0, 0.0, 0.0, 1.0)
        b.gl("glScalef", 1.5, 1.5, 1.0)
        b.gl("glMatrixMode", "GL_MODELVIEW")


def _textures(b):
    for unit in range(int(b.pick(0, 0, 1, 1, 2))):
        _texture_unit(b, unit)
    b.gl("glActiveTexture", "GL_TEXTURE0")


# Depth tests that pass somewhere against the cleared depth of 1 (GL_GREATER would draw nothing).
DEPTH_FUNCS = ("GL_LESS", "GL_LEQUAL", "GL_ALWAYS", "GL_NOTEQUAL")
# Alpha tests against a reference of 0.5 that the alphas drawn (0.3 to 1) pass in part.
ALPHA_FUNCS = ("GL_LESS", "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL")
FACTORS = ("GL_ZERO", "GL_ONE", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_COLOR", "GL_SRC_COLOR",
           "GL_ONE_MINUS_DST_ALPHA", "GL_CONSTANT_COLOR")


def _fragment_ops(b):
    if b.chance(0.7):
        b.gl("glEnable", "GL_DEPTH_TEST")
        b.gl("glDepthFunc", b.pick(*DEPTH_FUNCS))
    if b.chance(0.4):
        b.features.add("blend")
        b.gl("glEnable", "GL_BLEND")
        b.gl("glBlendFunc", b.pick(*FACTORS), b.pick(*FACTORS))
        b.gl("glBlendColor", *b.color(0.4))
    if b.chance(0.25):
        b.gl("glEnable", "GL_ALPHA_TEST")
        b.gl("glAlphaFunc", b.pick(*ALPHA_FUNCS), 0.5)
    if b.chance(0.25):
        b.features.add("stencil")
        b.gl("glEnable", "GL_STENCIL_TEST")
        func = b.pick("GL_ALWAYS", "GL_EQUAL", "GL_NOTEQUAL")
        b.gl("glStencilFunc", func, 1 if func == "GL_NOTEQUAL" else 0, 0xFF)   # the cleared 0 passes
        b.gl("glStencilOp", "GL_KEEP", b.pick("GL_KEEP", "GL_INCR"), b.pick("GL_INCR", "GL_INVERT", "GL_REPLACE"))
    if b.chance(0.2):
        b.features.add("clip planes")
        for i in range(int(b.rng.integers(1, 3))):
            plane = tuple(float(x) for x in np.round(b.rng.uniform(-1, 1, 3), 2)) + (0.3,)
            b.gl("glClipPlane", f"GL_CLIP_PLANE{i}", plane)
            b.gl("glEnable", f"GL_CLIP_PLANE{i}")


def _raster(b):
    if b.chance(0.3):
        b.gl("glShadeModel", "GL_FLAT")
    if b.chance(0.25):
        b.gl("glEnable", "GL_CULL_FACE")
        b.gl("glCullFace", b.pick("GL_FRONT", "GL_BACK"))
    if b.chance(0.25):
        b.features.add("polygon mode")
        b.gl("glPolygonMode", b.pick("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"), b.pick("GL_LINE", "GL_POINT"))
        if b.chance(0.5):
            b.gl("glEnable", b.pick("GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT", "GL_POLYGON_OFFSET_FILL"))
            b.gl("glPolygonOffset", 1.0, 2.0)
    if b.chance(0.2):
        b.gl("glEnable", "GL_LINE_STIPPLE")
        b.gl("glLineStipple", int(b.pick(1, 2, 3)), int(b.pick(0x00FF, 0x0F0F, 0xAAAA)))
    b.gl("glPointSize", float(b.pick(1, 2, 3)))
    b.gl("glLineWidth", float(b.pick(1, 2)))


def _vertex(b, steps, x, y, z, n, color, tex):
    steps.append(("gl", "glColor4f", color))
    steps.append(("gl", "glNormal3f", n))
    steps.append(("gl", "glTexCoord2f", tex))
    steps.append(("gl", "glVertex3f", (x, y, z)))


def _primitives(b, steps):
    """Geometry away from the pixel centres' ties: irregular coordinates, smooth normals."""
    kind = b.pick("quadric", "strip", "quads", "lines", "points", "fan")
    b.features.add(kind)
    if kind == "quadric":
        steps.append(("quadric", b.pick("sphere", "cylinder", "disk"), b.pick("GL_FILL", "GL_LINE")))
        return
    mode = {"strip": "GL_TRIANGLE_STRIP", "quads": "GL_QUADS", "lines": "GL_LINE_STRIP", "points": "GL_POINTS",
            "fan": "GL_TRIANGLE_FAN"}[kind]
    steps.append(("gl", "glBegin", (mode,)))
    count = int(b.rng.integers(6, 14)) // 2 * 2 if kind != "quads" else 8
    for k in range(count):
        a = 2 * np.pi * k / count
        x = round(float(np.cos(a) * 1.1 + b.rng.uniform(-0.13, 0.13)), 3)
        y = round(float(np.sin(a) * 1.1 + b.rng.uniform(-0.13, 0.13)), 3) if kind != "strip" else \
            round(-1.0 + 2.0 * (k // 2) / (count // 2) + 0.037, 3)
        if kind == "strip":
            x = -0.9 + 1.8 * (k % 2) + 0.031
        z = round(float(b.rng.uniform(-0.6, 0.6)), 3)
        n = tuple(float(v) for v in np.round(np.array([x, y, 1.5]) / np.linalg.norm([x, y, 1.5]), 4))
        _vertex(b, steps, x, y, z, n, b.color(float(np.round(b.rng.uniform(0.3, 1.0), 3))),
                (round(0.5 + 0.6 * x, 3), round(0.5 + 0.6 * y, 3)))
    steps.append(("gl", "glEnd", ()))


def random_state(seed):
    """(steps, features) of seed ``seed``: a view, a random fixed-function state, geometry drawn
    directly or through a display list."""
    b = StateBuilder(seed)
    b.gl("glClearColor", 0.1, 0.15, 0.2, 1.0)
    b.gl("glClear", "GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT|GL_STENCIL_BUFFER_BIT")
    _view(b)
    _lighting(b)
    _fog(b)
    _textures(b)
    _fragment_ops(b)
    _raster(b)
    geometry = []
    for _ in range(int(b.rng.integers(1, 3))):
        _primitives(b, geometry)
    if b.chance(0.3):
        b.features.add("display list")
        b.steps.append(("list", geometry))
    else:
        b.steps.extend(geometry)
    return b.steps, b.features


def _value(g, arg):
    """Enum names are resolved in the GL module that runs the steps (both define the same values)."""
    if isinstance(arg, str) and arg.startswith("GL_"):
        value = 0
        for part in arg.split("|"):
            value |= getattr(g, part)
        return value
    return arg


def run(steps, g, glu):
    """Run ``steps`` with the GL module ``g`` and GLU module ``glu`` (PyOpenGL's or glcompat's)."""
    textures = {}
    for step in steps:
        kind = step[0]
        if kind == "gl":
            getattr(g, step[1])(*[_value(g, a) for a in step[2]])
        elif kind == "glu":
            getattr(glu, step[1])(*[_value(g, a) for a in step[2]])
        elif kind == "texture":
            textures[step[1]] = g.glGenTextures(1)
            g.glBindTexture(_value(g, step[2]), textures[step[1]])
        elif kind == "quadric":
            q = glu.gluNewQuadric()
            glu.gluQuadricNormals(q, glu.GLU_SMOOTH)
            glu.gluQuadricTexture(q, 1)
            glu.gluQuadricDrawStyle(q, {"GL_FILL": glu.GLU_FILL, "GL_LINE": glu.GLU_LINE}[step[2]])
            g.glColor4f(0.8, 0.6, 0.3, 0.9)
            if step[1] == "sphere":
                glu.gluSphere(q, 1.05, 13, 9)
            elif step[1] == "cylinder":
                glu.gluCylinder(q, 0.9, 0.4, 1.3, 11, 3)
            else:
                glu.gluDisk(q, 0.2, 1.2, 12, 2)
            glu.gluDeleteQuadric(q)
        elif kind == "list":
            name = g.glGenLists(1)
            g.glNewList(name, g.GL_COMPILE)
            run(step[1], g, glu)
            g.glEndList()
            g.glCallList(name)
