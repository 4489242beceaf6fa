"""Lighting against Mesa (GL 1.5, 2.14.1) and against a float64 reference of the equation."""
import math

import numpy as np
import pytest

import glcompat
from glcompat import constants as c
from glcompat import gl
from scenes import perspective, sphere


def _material(g, face=None, ambient=(0.2, 0.25, 0.3, 1), diffuse=(0.7, 0.5, 0.3, 1), specular=(0.6, 0.6, 0.6, 1),
              emission=(0.05, 0.0, 0.1, 1), shininess=24.0):
    face = face or g.GL_FRONT_AND_BACK
    g.glMaterialfv(face, g.GL_AMBIENT, ambient)
    g.glMaterialfv(face, g.GL_DIFFUSE, diffuse)
    g.glMaterialfv(face, g.GL_SPECULAR, specular)
    g.glMaterialfv(face, g.GL_EMISSION, emission)
    g.glMaterialf(face, g.GL_SHININESS, shininess)


def _lit_scene(setup, shade="GL_SMOOTH", colors=False):
    def scene(g, u):
        perspective(g, u)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glShadeModel(getattr(g, shade))
        g.glEnable(g.GL_LIGHTING)
        setup(g, u)
        sphere(g, colors=colors)
    return scene


def _light(g, i=0, position=(1.0, 2.0, 3.0, 0.0), ambient=(0.1, 0.1, 0.1, 1), diffuse=(0.9, 0.8, 0.7, 1),
           specular=(1, 1, 1, 1)):
    light = g.GL_LIGHT0 + i
    g.glEnable(light)
    g.glLightfv(light, g.GL_POSITION, position)
    g.glLightfv(light, g.GL_AMBIENT, ambient)
    g.glLightfv(light, g.GL_DIFFUSE, diffuse)
    g.glLightfv(light, g.GL_SPECULAR, specular)


SETUPS = {
    "default_light0": lambda g, u: g.glEnable(g.GL_LIGHT0),
    "directional": lambda g, u: (_material(g), _light(g)),
    "positional_attenuated": lambda g, u: (_material(g), _light(g, position=(1.5, 1.0, 2.0, 1.0)),
                                           g.glLightf(g.GL_LIGHT0, g.GL_CONSTANT_ATTENUATION, 0.5),
                                           g.glLightf(g.GL_LIGHT0, g.GL_LINEAR_ATTENUATION, 0.2),
                                           g.glLightf(g.GL_LIGHT0, g.GL_QUADRATIC_ATTENUATION, 0.05)),
    "spot": lambda g, u: (_material(g), _light(g, position=(0.0, 0.0, 3.0, 1.0)),
                          g.glLightfv(g.GL_LIGHT0, g.GL_SPOT_DIRECTION, (0.1, 0.2, -1.0)),
                          g.glLightf(g.GL_LIGHT0, g.GL_SPOT_CUTOFF, 25.0),
                          g.glLightf(g.GL_LIGHT0, g.GL_SPOT_EXPONENT, 8.0)),
    "three_lights": lambda g, u: (_material(g), _light(g, 0, (1, 0, 1, 0), diffuse=(0.8, 0.1, 0.1, 1)),
                                  _light(g, 2, (-1, 1, 1, 1), diffuse=(0.1, 0.8, 0.1, 1)),
                                  _light(g, 5, (0, -1, 2, 0), diffuse=(0.1, 0.1, 0.8, 1))),
    "local_viewer": lambda g, u: (_material(g, shininess=60.0), _light(g),
                                  g.glLightModeli(g.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)),
    "separate_specular": lambda g, u: (_material(g), _light(g),
                                       g.glLightModeli(g.GL_LIGHT_MODEL_COLOR_CONTROL, g.GL_SEPARATE_SPECULAR_COLOR)),
    # Mesa sums the colours unclamped and fogs the sum: a highlight over 1 stays bright through fog.
    "separate_specular_fogged": lambda g, u: (_material(g, specular=(1, 1, 1, 1), shininess=12.0), _light(g),
                                              g.glLightModeli(g.GL_LIGHT_MODEL_COLOR_CONTROL,
                                                              g.GL_SEPARATE_SPECULAR_COLOR),
                                              g.glEnable(g.GL_FOG), g.glFogi(g.GL_FOG_MODE, g.GL_LINEAR),
                                              g.glFogf(g.GL_FOG_START, 2.0), g.glFogf(g.GL_FOG_END, 6.0),
                                              g.glFogfv(g.GL_FOG_COLOR, (0.5, 0.1, 0.1, 1))),
    # Shininess 0 with a spot cone or distance attenuation: Mesa's specular factor is (n.l)^(n.l).
    "shininess_zero_spot": lambda g, u: (_material(g, shininess=0.0), _light(g, position=(0.3, 0.2, 3.0, 1.0)),
                                         g.glLightf(g.GL_LIGHT0, g.GL_SPOT_CUTOFF, 40.0)),
    "shininess_zero_attenuated": lambda g, u: (_material(g, shininess=0.0), _light(g, position=(1.5, 1.0, 2.0, 1.0)),
                                               g.glLightf(g.GL_LIGHT0, g.GL_LINEAR_ATTENUATION, 0.3)),
    # One-sided: the back material's shininess is not in Mesa's key, so (n.l)^(n.l) stands.
    "shininess_zero_spot_back_shiny": lambda g, u: (_material(g, shininess=0.0), _light(g, position=(0.3, 0.2, 3.0, 1.0)),
                                                    g.glMaterialf(g.GL_BACK, g.GL_SHININESS, 30.0),
                                                    g.glLightf(g.GL_LIGHT0, g.GL_SPOT_CUTOFF, 40.0)),
    "shininess_zero_directional_spot": lambda g, u: (_material(g, shininess=0.0), _light(g),
                                                     g.glLightf(g.GL_LIGHT0, g.GL_SPOT_CUTOFF, 60.0)),
    "model_ambient": lambda g, u: (_material(g), _light(g),
                                   g.glLightModelfv(g.GL_LIGHT_MODEL_AMBIENT, (0.4, 0.1, 0.3, 1.0))),
    "shininess_zero": lambda g, u: (_material(g, shininess=0.0), _light(g)),
    "normalize_scaled": lambda g, u: (_material(g), _light(g), g.glEnable(g.GL_NORMALIZE), g.glScalef(1.2, 0.8, 1.0)),
    "rescale_uniform": lambda g, u: (_material(g), _light(g), g.glEnable(g.GL_RESCALE_NORMAL), g.glScalef(0.7, 0.7, 0.7)),
    "unnormalized_scaled": lambda g, u: (_material(g), _light(g), g.glScalef(0.9, 0.9, 0.9)),
    "light_moves_with_modelview": lambda g, u: (_material(g), g.glPushMatrix(), g.glRotatef(70, 0, 1, 0),
                                                _light(g, position=(0, 0, 3, 1)), g.glPopMatrix()),
    "light_integer_forms": lambda g, u: (g.glEnable(g.GL_LIGHT1),
                                         g.glLightiv(g.GL_LIGHT1, g.GL_DIFFUSE, (2000000000, 1000000000, 500000000, 2147483647)),
                                         g.glLightiv(g.GL_LIGHT1, g.GL_POSITION, (1, 2, 3, 0)),
                                         g.glMaterialiv(g.GL_FRONT, g.GL_DIFFUSE, (2147483647, 2147483647, 1000000000, 2147483647))),
    "alpha_from_diffuse": lambda g, u: (_material(g, diffuse=(0.7, 0.5, 0.3, 0.25)), _light(g)),
}


@pytest.mark.parametrize("name", sorted(SETUPS))
def test_lighting_matches_mesa(differential, name):
    differential(_lit_scene(SETUPS[name]), width=72, height=72)


@pytest.mark.parametrize("shininess", [0.0, 20.0])
@pytest.mark.parametrize("direction", [(1.0, 1.0, 0.0), (2e19, 2e19, 0.0), (1e-30, 0.0, 0.0), (0.0, 0.0, -5.0)],
                         ids=["unit scale", "squared length overflows float32", "tiny", "behind"])
def test_directional_light_directions_normalized_as_mesa(differential, direction, shininess):
    """Mesa normalizes a directional light's direction and half vector once, in float32: a
    direction whose squared length overflows float32 becomes zero (no diffuse, no highlight), a
    tiny one still normalizes.  glcompat does the same on the CPU."""
    def setup(g, u):
        _light(g, position=direction + (0.0,))
        _material(g, shininess=shininess)
    differential(_lit_scene(setup))


def test_flat_lit_sphere(differential):
    differential(_lit_scene(SETUPS["directional"], shade="GL_FLAT"), width=72, height=72)


@pytest.mark.parametrize("mode", ["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_AMBIENT_AND_DIFFUSE"])
@pytest.mark.parametrize("face", ["GL_FRONT", "GL_FRONT_AND_BACK"])
def test_color_material(differential, mode, face):
    def setup(g, u):
        _material(g)
        _light(g)
        g.glColorMaterial(getattr(g, face), getattr(g, mode))
        g.glEnable(g.GL_COLOR_MATERIAL)
    differential(_lit_scene(setup, colors=True), width=72, height=72)


def _open_cylinder(g):
    g.glBegin(g.GL_QUAD_STRIP)
    for j in range(25):
        a = math.pi * 1.3 * j / 24
        x, z = math.cos(a), math.sin(a)
        g.glNormal3f(x, 0, z)
        g.glVertex3f(x, 0.9, z)
        g.glVertex3f(x, -0.9, z)
    g.glEnd()


@pytest.mark.parametrize("two_side", [0, 1])
def test_two_sided_lighting(differential, two_side):
    def scene(g, u):
        perspective(g, u, eye=(0.5, 2.0, 3.5))
        g.glEnable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_LIGHTING)
        _light(g)
        _material(g, face=g.GL_FRONT)
        _material(g, face=g.GL_BACK, diffuse=(0.1, 0.6, 0.9, 1), emission=(0, 0.1, 0, 1))
        g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, two_side)
        g.glRotatef(150, 0, 1, 0)
        _open_cylinder(g)
    differential(scene, width=72, height=72)


def test_two_sided_color_material_back(differential):
    def scene(g, u):
        perspective(g, u, eye=(0.5, 2.0, 3.5))
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_DEPTH_TEST)
        _light(g)
        g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, 1)
        g.glColorMaterial(g.GL_BACK, g.GL_DIFFUSE)
        g.glEnable(g.GL_COLOR_MATERIAL)
        g.glColor3f(0.9, 0.2, 0.6)
        g.glRotatef(150, 0, 1, 0)
        _open_cylinder(g)
    differential(scene, width=72, height=72)


def test_lit_lines_and_points(differential):
    def scene(g, u):
        perspective(g, u)
        g.glEnable(g.GL_LIGHTING)
        _light(g)
        _material(g)
        g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, 1)
        g.glPolygonMode(g.GL_FRONT_AND_BACK, g.GL_LINE)
        sphere(g, slices=12, stacks=8, cap=0.9)
        g.glPointSize(3)
        g.glBegin(g.GL_POINTS)
        for i in range(10):
            g.glNormal3f(math.cos(i), math.sin(i), 0.5)
            g.glVertex3f(-1.2 + 0.25 * i, -1.3, 0.2)
        g.glEnd()
    differential(scene, width=72, height=72)


def test_get_light_and_material_round_trip(ctx):
    gl.glMatrixMode(c.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(1, 2, 3)
    gl.glLightfv(c.GL_LIGHT3, c.GL_POSITION, (1, 0, 0, 1))
    assert list(gl.glGetLightfv(c.GL_LIGHT3, c.GL_POSITION)) == [2, 2, 3, 1]   # transformed at the call
    gl.glLightfv(c.GL_LIGHT3, c.GL_SPOT_DIRECTION, (0, 0, -1))
    assert list(gl.glGetLightfv(c.GL_LIGHT3, c.GL_SPOT_DIRECTION)) == [0, 0, -1]  # directions: no translation
    assert gl.glGetLightfv(c.GL_LIGHT0, c.GL_DIFFUSE).tolist() == [1, 1, 1, 1]
    assert gl.glGetLightfv(c.GL_LIGHT1, c.GL_DIFFUSE).tolist() == [0, 0, 0, 1]
    gl.glMaterialf(c.GL_BACK, c.GL_SHININESS, 17)
    assert gl.glGetMaterialfv(c.GL_BACK, c.GL_SHININESS) == 17 and gl.glGetMaterialfv(c.GL_FRONT, c.GL_SHININESS) == 0
    gl.glColorMaterial(c.GL_FRONT, c.GL_DIFFUSE)
    gl.glEnable(c.GL_COLOR_MATERIAL)
    gl.glColor3f(0.25, 0.5, 1.0)
    assert gl.glGetMaterialfv(c.GL_FRONT, c.GL_DIFFUSE).tolist() == [0.25, 0.5, 1.0, 1.0]
    gl.glDisable(c.GL_COLOR_MATERIAL)
    gl.glColor3f(1, 1, 1)
    assert gl.glGetMaterialfv(c.GL_FRONT, c.GL_DIFFUSE).tolist() == [0.25, 0.5, 1.0, 1.0]  # kept when tracking stops


LIGHT_ERRORS = [
    (lambda: gl.glLightf(c.GL_LIGHT0 + 8, c.GL_SPOT_EXPONENT, 1), c.GL_INVALID_ENUM),
    (lambda: gl.glLightf(c.GL_LIGHT0, c.GL_AMBIENT, 1), c.GL_INVALID_ENUM),
    (lambda: gl.glLightf(c.GL_LIGHT0, c.GL_SPOT_EXPONENT, 129), c.GL_INVALID_VALUE),
    (lambda: gl.glLightf(c.GL_LIGHT0, c.GL_SPOT_CUTOFF, 91), c.GL_INVALID_VALUE),
    (lambda: gl.glLightf(c.GL_LIGHT0, c.GL_LINEAR_ATTENUATION, -1), c.GL_INVALID_VALUE),
    (lambda: gl.glMaterialf(c.GL_FRONT, c.GL_SHININESS, 200), c.GL_INVALID_VALUE),
    (lambda: gl.glMaterialfv(c.GL_LEFT, c.GL_AMBIENT, (1, 1, 1, 1)), c.GL_INVALID_ENUM),
    (lambda: gl.glMaterialf(c.GL_FRONT, c.GL_POSITION, 1), c.GL_INVALID_ENUM),
    (lambda: gl.glLightModeli(c.GL_LIGHT_MODEL_COLOR_CONTROL, c.GL_FRONT), c.GL_INVALID_ENUM),
    (lambda: gl.glColorMaterial(c.GL_FRONT, c.GL_SHININESS), c.GL_INVALID_ENUM),
]


@pytest.mark.parametrize("call,err", LIGHT_ERRORS)
def test_lighting_errors(ctx, call, err):
    with pytest.raises(glcompat.GLError) as info:
        call()
    assert info.value.err == err


# --- float64 reference of the lighting equation -----------------------------------------------------

def reference_lit(eye, n, material, lights, model_ambient, local_viewer=False):
    """The GL 1.5 lighting equation (2.14.1) in float64 for one vertex: eye position and unit normal
    in eye coordinates; lights as dicts with eye-space positions.  Returns the clamped RGBA."""
    ma, md, ms, me, shin = (np.array(material[k], float) for k in ("ambient", "diffuse", "specular", "emission", "shininess"))
    color = me[:3] + ma[:3] * np.array(model_ambient[:3])
    for lt in lights:
        p = np.array(lt["position"], float)
        if p[3] != 0:
            d = p[:3] / p[3] - eye
            dist = np.linalg.norm(d)
            vp = d / dist
            k0, k1, k2 = lt.get("attenuation", (1, 0, 0))
            att = 1 / (k0 + k1 * dist + k2 * dist * dist)
        else:
            vp = p[:3] / np.linalg.norm(p[:3])
            att = 1.0
        cutoff = lt.get("cutoff", 180.0)
        if cutoff != 180.0:
            s_dir = np.array(lt["spot_direction"], float)
            s = float(-vp @ (s_dir / np.linalg.norm(s_dir)))
            att *= s ** lt.get("exponent", 0.0) if s >= math.cos(math.radians(cutoff)) else 0.0
        color = color + att * ma[:3] * np.array(lt["ambient"][:3])
        ndotl = float(n @ vp)
        if ndotl > 0:
            color = color + att * ndotl * md[:3] * np.array(lt["diffuse"][:3])
            h = vp + (-eye / np.linalg.norm(eye) if local_viewer else np.array([0, 0, 1.0]))
            h /= np.linalg.norm(h)
            f = 1.0 if shin == 0 else max(float(n @ h), 0.0) ** shin
            color = color + att * f * ms[:3] * np.array(lt["specular"][:3])
    return np.clip(np.append(color, md[3]), 0, 1)


@pytest.mark.parametrize("local_viewer", [False, True])
def test_vertex_colours_match_float64_reference(ctx, local_viewer):
    """Single points, each lit at its vertex: the colour read back is the reference to within the
    8-bit quantization (1/255), so any larger error is the lighting, not the rasterizer."""
    material = dict(ambient=(0.2, 0.25, 0.3, 1), diffuse=(0.7, 0.5, 0.3, 0.8), specular=(0.6, 0.6, 0.6, 1),
                    emission=(0.05, 0.0, 0.1, 1), shininess=24.0)
    lights = [dict(position=(1.0, 2.0, 3.0, 0.0), ambient=(0.1, 0.1, 0.1, 1), diffuse=(0.9, 0.8, 0.7, 1),
                   specular=(1, 1, 1, 1)),
              dict(position=(0.0, 0.5, 1.0, 1.0), ambient=(0.0, 0.05, 0.0, 1), diffuse=(0.3, 0.6, 0.9, 1),
                   specular=(0.5, 0.5, 0.2, 1), attenuation=(0.8, 0.3, 0.1), spot_direction=(0, -0.2, -1),
                   cutoff=60.0, exponent=4.0)]
    glcompat.ERROR_CHECKING = True
    ctx.resize(16, 16)
    gl.glMatrixMode(c.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 16, 0, 16, 0.5, 10)  # eye space: x, y in [0, 16], z in [-10, -0.5]
    gl.glMatrixMode(c.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(c.GL_LIGHTING)
    for k in ("ambient", "diffuse", "specular", "emission"):
        gl.glMaterialfv(c.GL_FRONT, getattr(c, f"GL_{k.upper()}"), material[k])
    gl.glMaterialf(c.GL_FRONT, c.GL_SHININESS, material["shininess"])
    gl.glLightModelfv(c.GL_LIGHT_MODEL_AMBIENT, (0.2, 0.2, 0.2, 1))
    gl.glLightModeli(c.GL_LIGHT_MODEL_LOCAL_VIEWER, int(local_viewer))
    for i, lt in enumerate(lights):
        light = c.GL_LIGHT0 + i
        gl.glEnable(light)
        for k in ("ambient", "diffuse", "specular", "position"):
            gl.glLightfv(light, getattr(c, f"GL_{k.upper()}"), lt[k])
        if "attenuation" in lt:
            for k, v in zip(("CONSTANT", "LINEAR", "QUADRATIC"), lt["attenuation"]):
                gl.glLightf(light, getattr(c, f"GL_{k}_ATTENUATION"), v)
            gl.glLightfv(light, c.GL_SPOT_DIRECTION, lt["spot_direction"])
            gl.glLightf(light, c.GL_SPOT_CUTOFF, lt["cutoff"])
            gl.glLightf(light, c.GL_SPOT_EXPONENT, lt["exponent"])
    rng = np.random.default_rng(7)
    expected = {}
    gl.glBegin(c.GL_POINTS)
    for px in range(16):
        for py in range(16):
            n = rng.normal(size=3)
            n /= np.linalg.norm(n)
            eye = np.array([px + 0.5, py + 0.5, -rng.uniform(1, 8)])
            gl.glNormal3f(*n)
            gl.glVertex3f(*eye)
            expected[px, py] = reference_lit(eye, n, material, lights, (0.2, 0.2, 0.2, 1), local_viewer)
    gl.glEnd()
    img = ctx.read_pixels()[::-1].astype(float) / 255  # rows bottom first
    worst = max(float(np.abs(img[py, px] - expected[px, py]).max()) for px, py in expected)
    assert worst <= 1.0 / 255 + 1e-6, worst


def _sphere_reference(size, center, radius, material, lights):
    """Per pixel, the float64 lighting of the exact sphere seen through an orthographic camera."""
    out = np.zeros((size, size, 4))
    mask = np.zeros((size, size), bool)
    for py in range(size):
        for px in range(size):
            dx, dy = px + 0.5 - center[0], py + 0.5 - center[1]
            r2 = radius * radius - dx * dx - dy * dy
            if r2 <= radius * radius * 0.04:  # leave out the silhouette, where the mesh and sphere differ most
                continue
            dz = math.sqrt(r2)
            n = np.array([dx, dy, dz]) / radius
            eye = np.array([center[0] + dx, center[1] + dy, center[2] + dz])
            out[py, px] = reference_lit(eye, n, material, lights, (0.2, 0.2, 0.2, 1))
            mask[py, px] = True
    return out, mask


@pytest.mark.parametrize("stacks", [8, 16])
def test_per_fragment_lighting_removes_most_error(ctx, stacks):
    """The same coarse sphere lit per vertex (GL's and Mesa's way) and per fragment (glcompat's
    lighting hint), each compared per pixel with the float64 lighting of the exact sphere."""
    size, center, radius = 64, (32.0, 32.0, -40.0), 26.0
    material = dict(ambient=(0.2, 0.2, 0.2, 1), diffuse=(0.6, 0.4, 0.3, 1), specular=(0.9, 0.9, 0.9, 1),
                    emission=(0, 0, 0, 1), shininess=40.0)
    lights = [dict(position=(-0.4, 0.5, 1.0, 0.0), ambient=(0, 0, 0, 1), diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1))]
    reference, mask = _sphere_reference(size, center, radius, material, lights)
    errors = {}
    for hint in (c.GL_DONT_CARE, c.GL_NICEST):
        gl.glHint(glcompat.LIGHTING_HINT, hint)
        gl.glMatrixMode(c.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, size, 0, size, 1, 100)
        gl.glMatrixMode(c.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glClear(c.GL_COLOR_BUFFER_BIT | c.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(c.GL_DEPTH_TEST)
        gl.glEnable(c.GL_LIGHTING)
        _light(gl, position=lights[0]["position"], ambient=(0, 0, 0, 1), diffuse=(1, 1, 1, 1))
        for k in ("ambient", "diffuse", "specular", "emission"):
            gl.glMaterialfv(c.GL_FRONT, getattr(c, f"GL_{k.upper()}"), material[k])
        gl.glMaterialf(c.GL_FRONT, c.GL_SHININESS, material["shininess"])
        gl.glTranslatef(*center)
        sphere(gl, radius=radius, slices=2 * stacks, stacks=stacks)
        img = ctx.read_pixels()[::-1].astype(float) / 255
        diff = np.abs(img - reference)[mask][:, :3]
        errors[hint] = (float(diff.mean()), float(diff.max()))
    per_vertex, per_fragment = errors[c.GL_DONT_CARE], errors[c.GL_NICEST]
    print(f"stacks={stacks}: per-vertex mean {per_vertex[0] * 255:.2f}/255 max {per_vertex[1] * 255:.1f}/255; "
          f"per-fragment mean {per_fragment[0] * 255:.2f}/255 max {per_fragment[1] * 255:.1f}/255")
    assert per_fragment[0] < per_vertex[0] / 3
    assert per_fragment[1] < per_vertex[1] / 2


def _lit_frame(setup):
    def scene(g, u):
        perspective(g, u)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_LIGHTING)
        setup(g, u)
    return scene


def _three_spheres(g, shininess_between):
    """Three lit spheres in one frame, the material's shininess changed before each (to and from
    0: ShaderKey.shininess_zero changes with it)."""
    for k, step in enumerate(shininess_between):
        step(g)
        g.glPushMatrix()
        g.glTranslatef(-1.1 + 1.1 * k, 0.0, 0.0)
        g.glScalef(0.5, 0.5, 0.5)
        sphere(g)
        g.glPopMatrix()


@pytest.mark.parametrize("order", [(0.0, 30.0, 0.0), (30.0, 0.0, 0.0)], ids=["zero first", "zero last"])
def test_shininess_to_and_from_zero_between_primitives(differential, order):
    def setup(g, u):
        _material(g)
        _light(g)
        _three_spheres(g, [lambda g, s=s: g.glMaterialf(g.GL_FRONT_AND_BACK, g.GL_SHININESS, s) for s in order])
    differential(_lit_frame(setup), width=96, height=48)


@pytest.mark.parametrize("front, back", [(0.0, 30.0), (30.0, 0.0), (0.0, 0.0)])
def test_shininess_zero_on_one_face_only(differential, front, back):
    """Two-sided lighting with one face's shininess 0: Mesa's key calls it zero only when both are,
    and otherwise runs LIT with each face's own exponent (0 included).  Turned so that lit back
    faces show (unturned, the back shininess changes none of Mesa's pixels)."""
    def scene(g, u):
        perspective(g, u, eye=(0.5, 2.0, 3.5))
        g.glEnable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_LIGHTING)
        g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, 1)
        _light(g)
        _material(g, face=g.GL_FRONT, shininess=front)
        _material(g, face=g.GL_BACK, diffuse=(0.2, 0.6, 0.8, 1), shininess=back)
        g.glRotatef(250, 0, 1, 0)
        _open_cylinder(g)
    differential(scene, width=72, height=72)


def test_shininess_restored_by_pop_attrib(differential):
    def setup(g, u):
        _material(g, shininess=24.0)
        _light(g)
        _three_spheres(g, [lambda g: g.glPushAttrib(g.GL_LIGHTING_BIT),
                           lambda g: g.glMaterialf(g.GL_FRONT_AND_BACK, g.GL_SHININESS, 0.0),
                           lambda g: g.glPopAttrib()])
    differential(_lit_frame(setup), width=96, height=48)


def _random_lit_scene(seed):
    """Materials whose shininess is 0 or not on each face, one or two lights of every kind,
    two-sided or not, a local viewer, separate specular, and a shininess change in mid-frame."""
    import random

    def scene(g, u):
        rng = random.Random(seed)
        perspective(g, u, eye=(0.5, 2.0, 3.5))
        g.glEnable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_LIGHTING)
        for flag, pname, value in ((0.5, g.GL_LIGHT_MODEL_TWO_SIDE, 1), (0.3, g.GL_LIGHT_MODEL_LOCAL_VIEWER, 1),
                                   (0.3, g.GL_LIGHT_MODEL_COLOR_CONTROL, g.GL_SEPARATE_SPECULAR_COLOR)):
            if rng.random() < flag:
                g.glLightModeli(pname, value)
        for face in (g.GL_FRONT, g.GL_BACK):
            g.glMaterialfv(face, g.GL_DIFFUSE, (rng.random(), rng.random(), rng.random(), 1))
            g.glMaterialfv(face, g.GL_SPECULAR, (rng.random(), rng.random(), rng.random(), 1))
            g.glMaterialf(face, g.GL_SHININESS, rng.choice([0.0, 0.0, 5.0, 30.0, 128.0]))
        for i in range(rng.choice([1, 2])):
            w = rng.choice([0.0, 1.0])
            _light(g, i, (rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(0.5, 3), w))
            if rng.random() < 0.3:
                g.glLightf(g.GL_LIGHT0 + i, g.GL_SPOT_CUTOFF, rng.choice([20.0, 45.0, 80.0]))
            if w and rng.random() < 0.4:
                g.glLightf(g.GL_LIGHT0 + i, g.GL_LINEAR_ATTENUATION, 0.3)
        g.glRotatef(rng.uniform(0, 360), 0, 1, 0)
        if rng.random() < 0.5:
            _open_cylinder(g)
        else:
            g.glScalef(0.8, 0.8, 0.8)
            sphere(g)
        if rng.random() < 0.5:
            g.glMaterialf(g.GL_FRONT_AND_BACK, g.GL_SHININESS, rng.choice([0.0, 20.0]))
            g.glTranslatef(0.3, 0.0, 0.8)
            g.glScalef(0.4, 0.4, 0.4)
            sphere(g)
    return scene


# (a sweep of 300 seeds agreed everywhere; before Mesa's rule for shininess 0 -- the front's, and the
# back's only when two-sided -- 30 of them did not, seeds 18, 40, 43, 45, 50 and 55 among these)
@pytest.mark.parametrize("seed", range(60))
def test_random_lit_scenes_match_mesa(differential, seed):
    differential(_random_lit_scene(seed))
