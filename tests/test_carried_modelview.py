"""Modelview changes between immediate-mode primitives are carried, not drawn at (see
Renderer.carry_modelview): the pending primitives are drawn together at the next flush, from one
vertex buffer, each under its own modelview.  Each case is drawn on Mesa (which draws at every matrix change) and on
glcompat; the images must agree as any differential test's (BAR of the pixels within 1/255), the
GL errors and the queried matrices must be the same, and the draw count says whether the change
was carried."""
import numpy as np
import pytest

import glcompat
from conftest import BAR
from error_sequences import run_sequence
from oracle import agreement
from scenes import perspective


def _run(mesa, scene, size=64):
    """(glcompat image, Mesa image, glcompat's value, Mesa's value, how many times glcompat drew
    its pending primitives -- its flushes; a carried flush makes a draw call per modelview)."""
    expected, mesa_value = mesa.render(scene, size, size)
    with glcompat.create_context(size, size) as context:
        value = scene(glcompat.gl, glcompat.glu)
        got = context.read_pixels()
        draws = context.stats["flushes"]
    share, worst = agreement(got, expected, 1)
    assert expected.any(), "the Mesa image is blank: the scene draws nothing"
    assert share >= BAR, f"only {share:.4%} of pixels within 1/255 of Mesa (max diff {worst})"
    return got, expected, value, mesa_value, draws


def _perspective(g, u, blend=False):
    perspective(g, u, eye=(0.3, 0.5, 7.0))
    if blend:
        g.glEnable(g.GL_BLEND)
        g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)


def _ortho(g, lit=False):
    """The unit view volume (glOrtho(-1, 1, ...)), modelview mode; ``lit``: one directional light."""
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(-1, 1, -1, 1, -1, 1)
    g.glMatrixMode(g.GL_MODELVIEW)
    if lit:
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0.3, 0.5, 1.0, 0.0))


def _quad(g, size=0.6):
    g.glBegin(g.GL_QUADS)
    g.glNormal3f(0.2, 0.3, 1.0)
    g.glTexCoord2f(0, 0); g.glVertex3f(-size, -size, 0)
    g.glNormal3f(-0.2, 0.3, 1.0)
    g.glTexCoord2f(1, 0); g.glVertex3f(size, -size, 0.1)
    g.glNormal3f(0.0, -0.4, 1.0)
    g.glTexCoord2f(1, 1); g.glVertex3f(size, size, 0)
    g.glNormal3f(0.3, 0.0, 1.0)
    g.glTexCoord2f(0, 1); g.glVertex3f(-size, size, -0.1)
    g.glEnd()


def _objects(g, count=9, scale=(1.0, 1.0, 1.0)):
    """``count`` quads, each under its own pushed, rotated, scaled and translated modelview."""
    for i in range(count):
        g.glPushMatrix()
        g.glTranslatef((i % 3) * 1.6 - 1.6, (i // 3) * 1.6 - 1.6, -0.3 * i)
        g.glRotatef(25.0 * i, 0.3, 1.0, 0.2)
        g.glScalef(*scale)
        g.glColor3f(0.3 + 0.07 * i, 0.8 - 0.05 * i, 0.5)
        _quad(g)
        g.glPopMatrix()


def _lights(g):
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    g.glEnable(g.GL_LIGHT1)
    g.glLightfv(g.GL_LIGHT1, g.GL_POSITION, (-2.0, 1.0, 1.0, 1.0))
    g.glLightfv(g.GL_LIGHT1, g.GL_DIFFUSE, (0.4, 0.3, 0.9, 1.0))
    g.glLightf(g.GL_LIGHT1, g.GL_LINEAR_ATTENUATION, 0.2)
    g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    g.glMaterialf(g.GL_FRONT_AND_BACK, g.GL_SHININESS, 20.0)
    g.glEnable(g.GL_COLOR_MATERIAL)


def test_unlit_objects_each_with_its_own_matrix_are_one_draw(mesa):
    def scene(g, u):
        _perspective(g, u)
        _objects(g)
    *_, draws = _run(mesa, scene)
    assert draws == 1


@pytest.mark.parametrize("normalize", [False, True])
def test_lit_objects_take_their_normals_through_their_own_matrix(mesa, normalize):
    """Per-vertex lighting in eye space, under rotations and a non-uniform scale (the normal matrix
    is the inverse transpose); with and without GL_NORMALIZE, two-sided, a local viewer."""
    def scene(g, u):
        _perspective(g, u)
        _lights(g)
        g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, 1)
        g.glLightModeli(g.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
        if normalize:
            g.glEnable(g.GL_NORMALIZE)
        _objects(g, scale=(1.3, 0.7, 2.0))
    *_, draws = _run(mesa, scene)
    assert draws == 1


def test_fog_clip_planes_and_eye_space_texture_generation(mesa):
    """What works in eye space sees the same values: EXP fog, a user clip plane, eye-linear and
    sphere-map texture coordinates on a checker texture."""
    def scene(g, u):
        _perspective(g, u)
        g.glClipPlane(g.GL_CLIP_PLANE0, (1.0, 0.3, 0.0, 1.2))   # eye space: given under the view
        g.glEnable(g.GL_CLIP_PLANE0)
        g.glEnable(g.GL_FOG)
        g.glFogi(g.GL_FOG_MODE, g.GL_EXP)
        g.glFogf(g.GL_FOG_DENSITY, 0.12)
        g.glFogfv(g.GL_FOG_COLOR, (0.2, 0.3, 0.6, 1.0))
        checker = ((np.indices((8, 8)).sum(axis=0) % 2) * 200 + 40).astype(np.uint8)
        name = g.glGenTextures(1)
        g.glBindTexture(g.GL_TEXTURE_2D, name)
        for pname in (g.GL_TEXTURE_MIN_FILTER, g.GL_TEXTURE_MAG_FILTER):
            g.glTexParameteri(g.GL_TEXTURE_2D, pname, g.GL_NEAREST)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_LUMINANCE, 8, 8, 0, g.GL_LUMINANCE, g.GL_UNSIGNED_BYTE, checker)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glTexGeni(g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_EYE_LINEAR)
        g.glTexGenfv(g.GL_S, g.GL_EYE_PLANE, (0.5, 0.2, 0.0, 0.1))
        g.glTexGeni(g.GL_T, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP)
        g.glEnable(g.GL_TEXTURE_GEN_S)
        g.glEnable(g.GL_TEXTURE_GEN_T)
        _objects(g)
    *_, draws = _run(mesa, scene)
    assert draws == 1


@pytest.mark.parametrize("case", ["object-linear texgen", "rescale normal"])
def test_object_space_state_is_carried_too(mesa, case):
    """Object-linear texture generation reads object coordinates, GL_RESCALE_NORMAL's factor comes
    from the modelview: each run of a carried draw has its own uniforms and the vertices as given,
    so those are carried too, and equal to Mesa."""
    def scene(g, u):
        _perspective(g, u)
        if case == "object-linear texgen":
            name = g.glGenTextures(1)
            g.glBindTexture(g.GL_TEXTURE_2D, name)
            g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
            stripes = np.array([[30, 220] * 4] * 8, np.uint8)
            g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
            g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_LUMINANCE, 8, 8, 0, g.GL_LUMINANCE, g.GL_UNSIGNED_BYTE, stripes)
            g.glEnable(g.GL_TEXTURE_2D)
            g.glTexGeni(g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_OBJECT_LINEAR)
            g.glTexGenfv(g.GL_S, g.GL_OBJECT_PLANE, (0.8, 0.3, 0.0, 0.0))
            g.glEnable(g.GL_TEXTURE_GEN_S)
        else:
            _lights(g)
            g.glEnable(g.GL_RESCALE_NORMAL)
        _objects(g, scale=(0.7, 0.7, 0.7))
    *_, draws = _run(mesa, scene)
    assert draws == 1


@pytest.mark.parametrize("count", [6, 14])
def test_quads_partly_outside_the_view_split_per_primitive_as_mesa(mesa, count):
    """Mesa decides how to cut quads per draw (one per matrix change); some of these cross the view
    volume's edge, others do not, lit from normals that differ per vertex, so the cut shows (14:
    past the many-ranges assembly of mesacompat)."""
    def scene(g, u):
        _ortho(g, lit=True)
        for i in range(count):
            g.glLoadIdentity()
            g.glTranslatef(-1.05 + 2.1 * i / (count - 1), 0.55 * (i % 2) - 0.3 + 0.1 * (i % 3), 0)
            _quad(g, 0.3)
    *_, draws = _run(mesa, scene)
    assert draws == 1


def test_colours_of_their_own_and_constant_ones_in_one_flush(mesa):
    """A colour given per vertex is interpolated by Mesa's draw, a constant one (given between
    primitives) is not: the carried runs of each kind get the program of their kind, all at one
    flush (with the constant colours on .5 boundaries under blending, as Mesa's)."""
    def scene(g, u):
        _perspective(g, u, blend=True)
        for i in range(6):
            g.glPushMatrix()
            g.glTranslatef((i % 3) * 1.5 - 1.5, (i // 3) * 1.5 - 0.75, 0.0)
            if i % 3 == 2:   # per vertex, inside the primitive
                g.glBegin(g.GL_TRIANGLES)
                g.glColor4f(0.9, 0.5, 0.3, 0.7); g.glVertex2f(-0.5, -0.5)
                g.glColor4f(0.3, 0.9, 0.5, 0.9); g.glVertex2f(0.5, -0.5)
                g.glColor4f(0.5, 0.3, 0.9, 0.7); g.glVertex2f(0.0, 0.5)
                g.glEnd()
            else:            # one colour between primitives, on .5 boundaries (178.5, 229.5)
                g.glColor4f(1.0, 0.7, 0.9, 0.7)
                _quad(g, 0.5)
            g.glPopMatrix()
    *_, draws = _run(mesa, scene)
    assert draws == 1


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_unfilled_and_stippled_primitives_across_matrix_changes(mesa, mode):
    def scene(g, u):
        _perspective(g, u)
        g.glPolygonMode(g.GL_FRONT_AND_BACK, getattr(g, mode))
        g.glPointSize(2.0)
        _objects(g, count=4)
        g.glPolygonMode(g.GL_FRONT_AND_BACK, g.GL_FILL)
        g.glEnable(g.GL_LINE_STIPPLE)
        g.glLineStipple(2, 0x3F0F)
        for i in range(3):
            g.glRotatef(30.0, 0, 0, 1)
            g.glBegin(g.GL_LINE_STRIP)
            g.glVertex2f(-2.0, -0.5); g.glVertex2f(0.5, 0.2); g.glVertex2f(2.0, 1.5)
            g.glEnd()
    _run(mesa, scene)


def test_a_mirroring_matrix_keeps_culling_and_facing(mesa):
    """A negative scale turns the winding on the screen: culled and lit back faces as in Mesa."""
    def scene(g, u):
        _perspective(g, u)
        _lights(g)
        g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, 1)
        g.glMaterialfv(g.GL_BACK, g.GL_DIFFUSE, (0.9, 0.2, 0.1, 1.0))
        _objects(g, count=4, scale=(-1.0, 1.0, 1.0))
        g.glEnable(g.GL_CULL_FACE)
        g.glTranslatef(0.0, 0.0, 0.5)
        _objects(g, count=6, scale=(1.0, -1.0, 1.0))
    *_, draws = _run(mesa, scene)
    assert draws <= 2   # the glEnable(GL_CULL_FACE) draws what came before it


def test_errors_and_queries_inside_a_carried_batch_are_gl_s(mesa):
    """A pop of an empty stack, an overflowing push and a matrix query between carried changes:
    the same errors, the same matrices, the same image."""
    def scene(g, u):
        _perspective(g, u)
        out = []
        _objects(g, count=2)
        out += run_sequence(g, u, [("glPopMatrix", ())])   # only the view on the stack: underflow
        _quad(g, 0.3)
        out.append(run_sequence(g, u, [("glPushMatrix", ())] * 40))   # beyond the stack's 32
        g.glTranslatef(0.5, 0.5, 0.0)
        _quad(g, 0.2)
        out.append(np.round(np.array(g.glGetFloatv(g.GL_MODELVIEW_MATRIX), np.float64).ravel(), 5).tolist())
        out.append(run_sequence(g, u, [("glPopMatrix", ())] * 40))
        _quad(g, 0.25)
        out.append(np.round(np.array(g.glGetFloatv(g.GL_MODELVIEW_MATRIX), np.float64).ravel(), 5).tolist())
        return out
    _got, _expected, value, mesa_value, _draws = _run(mesa, scene)
    assert value == mesa_value
    assert value[0] == 0x0504 and 0x0503 in value[1] and 0x0504 in value[3]   # underflow, overflow


def test_reading_pixels_mid_batch_draws_what_is_pending(mesa):
    """glReadPixels between carried changes sees every primitive given so far; the frame goes on."""
    def scene(g, u):
        _perspective(g, u)
        _objects(g, count=3)
        first = np.frombuffer(bytes(g.glReadPixels(0, 0, 64, 64, g.GL_RGBA, g.GL_UNSIGNED_BYTE)), np.uint8).reshape(64, 64, 4)
        _objects(g, count=5)
        return int(np.count_nonzero(first[..., :3].any(axis=-1)))
    _got, _expected, value, mesa_value, _draws = _run(mesa, scene)
    assert value > 0 and abs(value - mesa_value) <= 0.001 * 64 * 64


# --- glBindTexture between primitives (Renderer.carry_texture) -------------------------------------

def _textures(g, count, size=4, fmt="GL_RGB", min_filter="GL_LINEAR", mag_filter="GL_LINEAR", wrap="GL_REPEAT",
              mipmaps=False):
    """``count`` small textures of distinct patterns (a gradient and a checker, per texture)."""
    names = [int(n) for n in np.atleast_1d(g.glGenTextures(count))]
    comps = {"GL_RGB": 3, "GL_RGBA": 4, "GL_LUMINANCE": 1}[fmt]
    for k, name in enumerate(names):
        g.glBindTexture(g.GL_TEXTURE_2D, name)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, getattr(g, min_filter))
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, getattr(g, mag_filter))
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_WRAP_S, getattr(g, wrap))
        y, x = np.indices((size, size))
        texels = np.stack([(x * 255 // max(size - 1, 1) + 40 * k) % 256, ((x + y + k) % 2) * 200 + 30,
                           (y * 60 + 90 * k) % 256, np.full_like(x, 255 - 20 * k)], -1)[..., :comps]
        texels = np.ascontiguousarray(texels.astype(np.uint8))
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, getattr(g, fmt), size, size, 0, getattr(g, fmt), g.GL_UNSIGNED_BYTE, texels)
        if mipmaps:
            level, s = 1, size // 2
            while s >= 1:
                g.glTexImage2D(g.GL_TEXTURE_2D, level, getattr(g, fmt), s, s, 0, getattr(g, fmt), g.GL_UNSIGNED_BYTE,
                               np.ascontiguousarray(texels[:s, :s]))
                level, s = level + 1, s // 2
    return names


def _textured_objects(g, names, count=12, env="GL_MODULATE", between=None):
    g.glEnable(g.GL_TEXTURE_2D)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, getattr(g, env))
    for i in range(count):
        g.glPushMatrix()
        g.glTranslatef((i % 4) * 1.1 - 1.65, (i // 4) * 1.1 - 1.1, 0.0)
        g.glRotatef(15.0 * i, 0.2, 0.4, 1.0)
        g.glBindTexture(g.GL_TEXTURE_2D, names[i % len(names)])
        g.glColor4f(1.0, 0.6 + 0.03 * i, 0.8, 0.9)
        _quad(g, 0.45)
        g.glPopMatrix()
        if between:
            between(g, i)


@pytest.mark.parametrize("fmt,env", [("GL_RGB", "GL_MODULATE"), ("GL_RGBA", "GL_DECAL"), ("GL_LUMINANCE", "GL_REPLACE")])
@pytest.mark.parametrize("filtering", ["GL_LINEAR", "GL_NEAREST"])
def test_objects_with_textures_of_their_own_are_one_draw(mesa, fmt, env, filtering):
    def scene(g, u):
        _perspective(g, u)
        names = _textures(g, 5, fmt=fmt, min_filter=filtering, mag_filter=filtering)
        _textured_objects(g, names, env=env)
    *_, draws = _run(mesa, scene)
    assert draws == 1


def test_textured_objects_lit_and_fogged(mesa):
    def scene(g, u):
        _perspective(g, u)
        _lights(g)
        g.glEnable(g.GL_FOG)
        g.glFogi(g.GL_FOG_MODE, g.GL_LINEAR)
        g.glFogf(g.GL_FOG_START, 3.0)
        g.glFogf(g.GL_FOG_END, 9.0)
        names = _textures(g, 3, size=8)
        _textured_objects(g, names)
    *_, draws = _run(mesa, scene)
    assert draws == 1


@pytest.mark.parametrize("case", ["mipmapped", "minified unlike magnified", "wrapped unlike", "RGB and RGBA",
                                  "second unit", "default texture"])
def test_textures_unalike_for_a_draw_are_drawn_apart(mesa, case):
    """Where the level of detail matters (mipmaps, GL_NEAREST minification under GL_LINEAR
    magnification), the wrap modes or formats differ, a second unit is in use, or the default
    texture takes part: a draw at each bind between unalike textures, as Mesa's images (with two
    alike and one unalike texture in turn, a b c a b c: ab, c, ab, c)."""
    def scene(g, u):
        _perspective(g, u)
        if case == "mipmapped":
            names = _textures(g, 3, size=8, min_filter="GL_LINEAR_MIPMAP_LINEAR", mipmaps=True)
        elif case == "minified unlike magnified":
            names = _textures(g, 3, size=16, min_filter="GL_NEAREST")
        elif case == "wrapped unlike":
            names = _textures(g, 2) + _textures(g, 1, wrap="GL_CLAMP_TO_EDGE")
        elif case == "RGB and RGBA":
            names = _textures(g, 2) + _textures(g, 1, fmt="GL_RGBA")
        elif case == "second unit":
            names = _textures(g, 3)
            g.glActiveTexture(g.GL_TEXTURE1)
            g.glBindTexture(g.GL_TEXTURE_2D, _textures(g, 1, size=2)[0])
            g.glEnable(g.GL_TEXTURE_2D)
            g.glActiveTexture(g.GL_TEXTURE0)
        else:
            names = _textures(g, 2) + [0]
        _textured_objects(g, names, count=6)
    *_, draws = _run(mesa, scene)
    assert draws == (4 if case in ("wrapped unlike", "RGB and RGBA", "default texture") else 6)


def test_more_textures_than_a_draw_samples_start_a_new_draw(mesa):
    from glcompat.renderer import Renderer

    def scene(g, u):
        _perspective(g, u)
        _textured_objects(g, _textures(g, 12), count=12)
    *_, draws = _run(mesa, scene)
    assert draws == -(-12 // (1 + Renderer.MAX_SELECTED))


@pytest.mark.parametrize("change", ["glTexSubImage2D", "glTexParameteri", "glDeleteTextures", "glCopyTexSubImage2D"])
def test_a_texture_changed_while_its_primitives_are_pending(mesa, change):
    """A texture the pending primitives sample changes after they were given (not bound at the
    time): they are drawn with its old contents, as GL orders it."""
    def between(g, i):
        if i != 3:
            return
        if change == "glTexSubImage2D":
            g.glBindTexture(g.GL_TEXTURE_2D, names[0])   # names[0] was sampled by objects 0 and 3
            g.glTexSubImage2D(g.GL_TEXTURE_2D, 0, 0, 0, 2, 2, g.GL_RGB, g.GL_UNSIGNED_BYTE,
                              np.full((2, 2, 3), 255, np.uint8))
        elif change == "glTexParameteri":
            g.glBindTexture(g.GL_TEXTURE_2D, names[1])
            g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_NEAREST)
            g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
        elif change == "glDeleteTextures":
            g.glDeleteTextures([names[2]])
        else:
            g.glBindTexture(g.GL_TEXTURE_2D, names[0])
            g.glCopyTexSubImage2D(g.GL_TEXTURE_2D, 0, 0, 0, 10, 10, 4, 4)

    def scene(g, u):
        nonlocal names
        _perspective(g, u)
        names = _textures(g, 3)
        _textured_objects(g, names, count=9, between=between)
    names = None
    _run(mesa, scene)


def test_a_bind_then_a_matrix_change_keeps_each_primitive_under_its_own_matrix(mesa):
    """Primitives, then a carried glBindTexture, then glTranslatef with no glPushMatrix: the
    primitives before the bind keep the matrix they were given under."""
    def scene(g, u):
        _perspective(g, u)
        names = _textures(g, 3)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glTranslatef(-2.0, -1.2, 0.0)
        for i in range(9):
            g.glBindTexture(g.GL_TEXTURE_2D, names[i % 3])
            g.glTranslatef(0.45, 0.3, -0.1)
            _quad(g, 0.3)
    *_, draws = _run(mesa, scene)
    assert draws == 1


# --- what an independent review found -----------------------------------------------------------

def _place(g, i):
    g.glTranslatef((i % 3) * 1.6 - 1.6, (i // 3) * 1.6 - 1.6, -0.3 * i)
    g.glRotatef(25.0 * i, 0.3, 1.0, 0.2)


def test_a_carried_draw_makes_the_fragments_an_uncarried_one_does(mesa):
    """GL's invariance, which multipass rendering relies on: a depth pre-pass drawn at one flush
    (carried changes) and a shading pass drawn object by object (a glMaterial between objects)
    under GL_EQUAL -- every fragment of the second pass passes, as in Mesa."""
    def scene(g, u):
        _perspective(g, u)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glColorMask(False, False, False, False)
        for i in range(9):
            g.glPushMatrix(); _place(g, i); _quad(g); g.glPopMatrix()
        g.glColorMask(True, True, True, True)
        g.glDepthFunc(g.GL_EQUAL)
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        for i in range(9):
            g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_DIFFUSE, (0.2 + 0.08 * i, 0.9 - 0.08 * i, 0.5, 1.0))
            g.glPushMatrix(); _place(g, i); _quad(g); g.glPopMatrix()
    got, expected, *_ = _run(mesa, scene)
    lit = got[..., :3].any(axis=-1).sum()
    assert lit == expected[..., :3].any(axis=-1).sum() and lit > 500


def test_huge_coordinates_under_carried_changes_are_float32_as_mesa(mesa):
    """Vertices near -1e6 under glTranslatef(1e6 ...): the vertex stage's float32 product, as
    Mesa's, not a more exact float64 one (thin shapes would move)."""
    def scene(g, u):
        _ortho(g)
        for i in range(6):
            g.glLoadIdentity()
            g.glTranslatef(1e6 + 0.3 * i, 1e6, 0)
            g.glColor3f(1, 0.2 * i, 0)
            g.glBegin(g.GL_TRIANGLES)
            g.glVertex2f(-1e6 - 0.9, -1e6 - 0.9); g.glVertex2f(-1e6 - 0.75, -1e6 - 0.9); g.glVertex2f(-1e6 - 0.8, -1e6 + 0.9)
            g.glEnd()
    *_, draws = _run(mesa, scene)
    assert draws == 1


def test_a_colour_per_object_stays_a_constant_under_blending(mesa):
    """One glColor4f per object with alpha 0.7 (178.5 in 8 bits), blended: Mesa draws each colour
    as a constant, and so must the carried draw (an interpolated one is off by one there)."""
    def scene(g, u):
        _perspective(g, u, blend=True)
        for i in range(12):
            g.glPushMatrix()
            g.glTranslatef((i % 4) * 1.1 - 1.65, (i // 4) * 1.1 - 1.1, 0.0)
            g.glRotatef(15.0 * i, 0.2, 0.4, 1.0)
            g.glColor4f(1.0, 0.6 + 0.03 * i, 0.8, 0.7)
            _quad(g, 0.45)
            g.glPopMatrix()
    got, expected, *_, draws = _run(mesa, scene)
    assert draws == 1 and np.array_equal(got, expected)


def test_a_custom_pass_sampler_object_does_not_reach_carried_textures(mesa):
    import moderngl

    def scene(g, u):
        _perspective(g, u)
        _textured_objects(g, _textures(g, 2), count=8)
    expected, _ = mesa.render(scene, 64, 64)
    with glcompat.create_context(64, 64) as ctx:
        with ctx.custom_pass() as p:   # leaves a GL_NEAREST sampler object on a unit of the carry's
            p.mgl.sampler(filter=(moderngl.NEAREST, moderngl.NEAREST)).use(location=ctx.renderer._select_units[0])
        scene(glcompat.gl, glcompat.glu)
        got = ctx.read_pixels()
    assert agreement(got, expected, 1)[0] >= BAR


@pytest.mark.parametrize("between", ["push", "push and pop", "underflowing pop"])
def test_a_push_or_a_pop_that_changes_nothing_keeps_mesa_s_draw(mesa, between):
    """Mesa draws at a pop only where the matrix changes: quads on both sides of a glPushMatrix, of
    a push and a pop, or of a pop of an empty stack are one draw, cut as one (one of them lies
    partly outside the view)."""
    def quad(g, x, y):
        g.glBegin(g.GL_QUADS)
        g.glColor3f(1, 0, 0); g.glVertex2f(x - 0.3, y - 0.3)
        g.glColor3f(0, 1, 0); g.glVertex2f(x + 0.3, y - 0.35)
        g.glColor3f(0, 0, 1); g.glVertex2f(x + 0.25, y + 0.3)
        g.glColor3f(1, 1, 1); g.glVertex2f(x - 0.35, y + 0.25)
        g.glEnd()

    def scene(g, u):
        _ortho(g)
        errors = []
        for x, y in ((-0.9, 0.0), (0.0, 0.3), (0.5, -0.4)):
            quad(g, x, y)
            if between == "push":
                g.glPushMatrix()
            elif between == "push and pop":
                g.glPushMatrix()
                g.glPopMatrix()
            else:
                errors += run_sequence(g, u, [("glPopMatrix", ())])
        return errors
    _got, _expected, value, mesa_value, draws = _run(mesa, scene)
    assert value == mesa_value and draws == 1


def test_a_colour_inside_a_quad_strip_cut_where_its_format_grew(mesa):
    """A glNormal after the strip's first quad cuts it (Mesa draws there, the last edge going on);
    a glColor later in the strip draws the quads before it: the cut quad still has its edge."""
    def scene(g, u):
        _ortho(g)
        g.glLoadIdentity()
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        g.glEnable(g.GL_COLOR_MATERIAL)
        g.glColor3f(0.5, 0.6, 0.9)
        g.glBegin(g.GL_QUAD_STRIP)
        g.glVertex2f(-0.8, -0.3); g.glVertex2f(-0.8, 0.3)
        g.glVertex2f(-0.4, -0.3); g.glVertex2f(-0.4, 0.3)
        g.glNormal3f(0.3, 0.2, 1)
        g.glColor3f(0.9, 0.2, 0.3)
        g.glVertex2f(0.0, -0.3); g.glVertex2f(0.0, 0.3)
        g.glVertex2f(0.4, -0.3); g.glVertex2f(0.4, 0.3)
        g.glEnd()
    got, expected, *_ = _run(mesa, scene)
    assert np.array_equal(got, expected)


@pytest.mark.parametrize("calls", ["translate by 0", "scale by 1", "projection reloaded alike", "texture matrix",
                                   "nothing"])
def test_a_pop_draws_where_a_matrix_call_reached_the_top(mesa, calls):
    """Mesa draws at glPopMatrix where a call reached the top since its push, even one that left it
    as it was (its matrices carry flags); not where none did.  A quad partly outside the view
    before the pop and a lit one inside after it: their cut shows which.  (Two cases still differ:
    a translation too small for float32, and T(x); push; T(0); pop -- Mesa's flags equal there.)"""
    def setup(g):
        if calls == "translate by 0":
            g.glPushMatrix(); g.glTranslatef(0, 0, 0)
        elif calls == "scale by 1":
            g.glPushMatrix(); g.glScalef(1, 1, 1)
        elif calls == "projection reloaded alike":
            g.glMatrixMode(g.GL_PROJECTION); g.glPushMatrix(); g.glLoadIdentity(); g.glOrtho(-1, 1, -1, 1, -1, 1)
        elif calls == "texture matrix":
            g.glMatrixMode(g.GL_TEXTURE); g.glPushMatrix(); g.glTranslatef(0, 0, 0)
        else:
            g.glPushMatrix()

    def scene(g, u):
        _ortho(g, lit=True)
        setup(g)
        _lit_quad_at(g, -0.85, -0.5)   # partly outside the view: Mesa cuts all of its draw's quads so
        g.glPopMatrix()
        g.glMatrixMode(g.GL_MODELVIEW)
        _lit_quad_at(g, 0.0, 0.1)
    _run(mesa, scene)


def _lit_quad_at(g, x, y, size=0.3):
    """A non-planar quad about (x, y) with a normal per vertex (given as vertices, no matrix call)."""
    g.glBegin(g.GL_QUADS)
    for (a, b, z), n in zip(((-1, -1, 0.0), (1, -1, 0.1), (1, 1, 0.0), (-1, 1, -0.1)),
                            ((0.2, 0.3, 1.0), (-0.2, 0.3, 1.0), (0.0, -0.4, 1.0), (0.3, 0.0, 1.0))):
        g.glNormal3f(*n)
        g.glVertex3f(x + a * size, y + b * size, z)
    g.glEnd()


def test_colours_between_primitives_of_one_state_are_two_draws_as_mesa(mesa):
    """glColor between primitives with nothing else changing: Mesa draws the first primitive with a
    constant colour where the colour joins its vertex format, and the rest in one draw with colours
    of their own (its format keeps the colour).  (Blended, eight such quads over each other differ
    from Mesa by up to 3 levels on 4% of the pixels whichever way glcompat draws them -- one draw, two,
    or one per quad: a divergence of its own, left.)"""
    def scene(g, u):
        _perspective(g, u)
        for k in range(8):
            g.glColor4f(0.9, 0.3 + 0.05 * k, 0.2, 0.7)
            g.glBegin(g.GL_QUADS)
            for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                g.glVertex3f(0.4 * x - 1.4 + 0.4 * k, 0.6 * y, -0.3 * k)
            g.glEnd()
    *_, draws = _run(mesa, scene)
    assert draws == 2


def test_a_colour_inside_a_primitive_right_after_a_carried_change_draws_nothing_more(mesa):
    """Objects whose colour is given inside their glBegin, each under its own matrix: Mesa drew at
    each change, so the colour joining the format draws nothing more -- one flush here, a draw call
    per object, interpolated colours (and equal to the same scene with the changes drawn at)."""
    def scene(g, u):
        _perspective(g, u)
        _lights(g)
        for i in range(9):
            g.glPushMatrix()
            _place(g, i)
            g.glBegin(g.GL_QUADS)
            g.glColor3f(0.3 + 0.07 * i, 0.8, 0.5)
            for (a, b), n in zip(((-1, -1), (1, -1), (1, 1), (-1, 1)), ((0.2, 0.3, 1), (-0.2, 0.3, 1), (0, -0.4, 1), (0.3, 0, 1))):
                g.glNormal3f(*n)
                g.glVertex3f(0.6 * a, 0.6 * b, 0.05 * a)
            g.glEnd()
            g.glPopMatrix()
    got, _expected, _v, _mv, draws = _run(mesa, scene)
    assert draws == 1
    from glcompat.renderer import Renderer
    carry = Renderer.carry_modelview
    Renderer.carry_modelview = lambda self: False
    try:
        with glcompat.create_context(64, 64) as context:
            scene(glcompat.gl, glcompat.glu)
            uncarried = context.read_pixels()
    finally:
        Renderer.carry_modelview = carry
    assert np.array_equal(got, uncarried)


# --- the runs of a flush in one draw call (ShaderKey.matrix_runs) ------------------------------------

def _merged_and_apart(scene, size=64):
    """[(image, draw calls)] of ``scene`` with a flush's runs drawn in one call (each vertex reading
    its run's u_mvp) and with a call per run (Renderer._runs_unit None turns the first off)."""
    out = []
    for merge in (True, False):
        with glcompat.create_context(size, size) as context:
            if not merge:
                context.renderer._runs_unit = None
            scene(glcompat.gl, glcompat.glu)
            out.append((context.read_pixels(), context.stats["draw_calls"]))
    return out


def _primitive_objects(g, mode, count=9):
    """``count`` objects of ``mode`` (lines, points, triangles) under their own matrices."""
    g.glPointSize(3.0)
    g.glLineWidth(2.0)
    for i in range(count):
        g.glPushMatrix()
        _place(g, i)
        g.glColor3f(0.3 + 0.07 * i, 0.8 - 0.05 * i, 0.5)
        g.glBegin(getattr(g, mode))
        for x, y in ((-0.6, -0.5), (0.6, -0.4), (0.5, 0.6), (-0.4, 0.5)):
            g.glVertex3f(x, y, 0.1 * x)
        g.glEnd()
        g.glPopMatrix()


def _raster_objects(g):
    """Blend functions and depth masks changing between objects under their own matrices: the
    runs' raster states cut the call into stretches."""
    g.glEnable(g.GL_BLEND)
    for i in range(12):
        g.glPushMatrix()
        _place(g, i % 9)
        if i % 4 == 0:
            g.glBlendFunc(g.GL_SRC_ALPHA, (g.GL_ONE_MINUS_SRC_ALPHA, g.GL_ONE)[i // 4 % 2])
        g.glDepthMask(i % 3 != 0)
        g.glColor4f(0.9, 0.3 + 0.05 * i, 0.2, 0.6)
        _quad(g, 0.5)
        g.glPopMatrix()


def _own_and_constant_colours(g):
    """An object with colours of its own, then eight of the current colour: a flush of two
    stretches (a colour given inside a later primitive would make Mesa draw there, and glcompat)."""
    for i in range(9):
        g.glPushMatrix()
        _place(g, i)
        if i:
            g.glColor3f(0.3 + 0.07 * i, 0.8 - 0.05 * i, 0.5)
            _quad(g, 0.5)   # the current colour: constant
        else:
            g.glBegin(g.GL_TRIANGLES)
            for k, (x, y) in enumerate(((-0.6, -0.5), (0.6, -0.4), (0.0, 0.6))):
                g.glColor3f(0.2 + 0.3 * k, 0.9 - 0.3 * k, 0.1 * i)
                g.glVertex3f(x, y, 0.0)
            g.glEnd()
        g.glPopMatrix()


_MERGED_CASES = {
    "objects": lambda g: _objects(g),
    "outside the view": lambda g: _objects(g, scale=(2.2, 2.2, 1.0)),
    "textured": lambda g: _textured_objects(g, _textures(g, 6)),
    "colours": _own_and_constant_colours,
    "raster": _raster_objects,
    "lines": lambda g: _primitive_objects(g, "GL_LINE_LOOP"),
    "points": lambda g: _primitive_objects(g, "GL_POINTS"),
    "many": lambda g: (_objects(g, count=5), g.glFinish(), _objects(g, count=300, scale=(0.3, 0.3, 0.3))),
}


@pytest.mark.parametrize("case", sorted(_MERGED_CASES))
def test_runs_drawn_in_one_call_make_the_fragments_of_a_call_each(mesa, case):
    """A flush of primitives given under many modelviews, unlit and unfogged (u_mvp all that the
    matrix gives the shader): one draw call per stretch of runs alike in colours and raster state,
    each vertex reading its run's float32 u_mvp from a texture row -- pixel for pixel the image of a
    draw call per run (the same products, so GL's invariance holds between the two), equal to
    Mesa's; a flush of 5 runs, then one of 300 that outgrows the texture's first 64 rows."""
    def scene(g, u):
        _perspective(g, u)
        g.glEnable(g.GL_DEPTH_TEST)
        _MERGED_CASES[case](g)
    (merged, merged_calls), (apart, apart_calls) = _merged_and_apart(scene)
    _run(mesa, scene)
    assert np.array_equal(merged, apart), f"{(merged != apart).any(axis=-1).sum()} pixels differ"
    assert merged_calls < apart_calls, (merged_calls, apart_calls)
    if case != "raster":   # (there: a call per stretch of one raster state)
        assert merged_calls == (2 if case in ("colours", "many") else 1), merged_calls


def test_more_runs_than_the_texture_has_rows_are_drawn_a_call_each(mesa, monkeypatch):
    """A flush of more runs than GL_MAX_TEXTURE_SIZE rows (16384 on llvmpipe; carried texture binds
    have no cap of their own) draws a call per run; here the limit is made 8 to see it with 9 runs."""
    from glcompat.renderer import Renderer

    original = Renderer.__init__

    def small(self, ctx):
        original(self, ctx)
        self._max_runs = 8
    monkeypatch.setattr(Renderer, "__init__", small)

    def scene(g, u):
        _perspective(g, u)
        _objects(g)
    (merged, merged_calls), (apart, apart_calls) = _merged_and_apart(scene)
    _run(mesa, scene)
    assert np.array_equal(merged, apart) and merged_calls == apart_calls == 9


def test_a_sampler_object_a_pass_leaves_on_the_runs_unit_is_not_used(mesa):
    """A custom pass that leaves a mipmapping sampler object bound on the unit the runs' matrices
    are read from (and so, through the pooled native context, in the next context too): the merged
    draw binds no sampler there, its texture stays complete, the image is Mesa's."""
    import moderngl

    def scene(g, u):
        _perspective(g, u)
        g.glEnable(g.GL_DEPTH_TEST)
        _objects(g)
    expected, _ = mesa.render(scene, 64, 64)
    for with_pass in (True, False):
        with glcompat.create_context(64, 64) as context:
            unit = context.renderer._runs_unit
            if with_pass:
                with context.custom_pass() as p:
                    p.mgl.sampler(filter=(moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)).use(unit)
            scene(glcompat.gl, glcompat.glu)
            got = context.read_pixels()
            assert context.stats["draw_calls"] == 1
        share, worst = agreement(got, expected, 1)
        assert share >= BAR, (with_pass, share, worst)
