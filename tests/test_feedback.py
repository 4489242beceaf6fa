"""Feedback (glFeedbackBuffer, glRenderMode(GL_FEEDBACK), glPassThrough) against Mesa's records, in
the style of the Red Book's feedback.c."""
import numpy as np
import pytest

import glcompat
from glcompat import gl, glu


def _records(result):
    """Both sides' glRenderMode(GL_RENDER) result as plain lists of token and float values."""
    out = []
    for rec in result:
        row = [int(rec[0])]
        for item in rec[1:]:
            if hasattr(item, "vertex"):
                row.append([np.asarray(part, np.float32).tolist() for part in (item.vertex, item.color, item.texture)
                            if part is not None])
            else:
                row.append(float(item))
        out.append(row)
    return out


def scene(g, u, kind="GL_3D_COLOR", textured=True):
    g.glFeedbackBuffer(1024, getattr(g, kind))
    g.glRenderMode(g.GL_FEEDBACK)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0.0, 100.0, 0.0, 100.0, 0.0, 1.0)
    g.glMatrixMode(g.GL_TEXTURE)
    g.glLoadIdentity()
    g.glScalef(2.0, 0.5, 1.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    if kind.endswith("TEXTURE") and textured:   # the texture matrix applies where unit 0 samples a texture
        g.glBindTexture(g.GL_TEXTURE_2D, g.glGenTextures(1))
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 1, 1, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, b"\xff\xff\xff")
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
        g.glEnable(g.GL_TEXTURE_2D)
    g.glBegin(g.GL_LINE_STRIP)                 # the Red Book's drawGeometry
    for i in range(3):
        g.glColor3f(0.1 * i, 0.5, 1.0 - 0.3 * i)
        g.glTexCoord2f(0.2 * i, 0.7)
        g.glVertex3f(30.0 + 20.0 * i, 30.0 + 20.0 * (i % 2), 0.0)
    g.glEnd()
    g.glPassThrough(1.0)
    g.glBegin(g.GL_POINTS)
    g.glVertex3f(-100.0, -100.0, -1.0)         # clipped away: nothing
    g.glVertex3f(50.0, 50.0, -0.25)
    g.glEnd()
    g.glBegin(g.GL_LINES)
    g.glVertex3f(10.0, 10.0, 0.0)
    g.glVertex3f(20.0, 90.0, -0.5)
    g.glVertex3f(60.0, 10.0, 0.0)
    g.glVertex3f(70.0, 80.0, -0.5)
    g.glEnd()
    g.glColor4f(0.9, 0.2, 0.3, 0.5)
    g.glBegin(g.GL_QUADS)                      # one corner outside the view: clipped
    g.glVertex3f(70.0, 70.0, -0.25)
    g.glVertex3f(130.0, 70.0, -0.25)
    g.glVertex3f(130.0, 95.0, -0.75)
    g.glVertex3f(70.0, 95.0, -0.75)
    g.glEnd()
    g.glPassThrough(2.0)
    return _records(g.glRenderMode(g.GL_RENDER))


@pytest.mark.parametrize("kind,textured", [("GL_2D", False), ("GL_3D", False), ("GL_3D_COLOR", False),
                                           ("GL_3D_COLOR_TEXTURE", True), ("GL_4D_COLOR_TEXTURE", True),
                                           ("GL_4D_COLOR_TEXTURE", False)])
def test_feedback_records_are_mesas(mesa, kind, textured):
    """Equal to Mesa's, vertex for vertex (float32: within 1e-5 of the window's 100 units, the
    clipper's interpolation), the texture coordinates through the texture matrix where unit 0
    samples a texture and as given where it does not."""
    _, theirs = mesa.render(lambda g, u: scene(g, u, kind, textured), 100, 100)
    with glcompat.create_context(100, 100):
        ours = scene(gl, glu, kind, textured)
    assert [r[0] for r in ours] == [r[0] for r in theirs]
    assert len(ours) == len(theirs) and any(r[0] == gl.GL_POLYGON_TOKEN for r in ours)
    for a, b in zip(ours, theirs):
        np.testing.assert_allclose(_flat(a), _flat(b), atol=1e-5 * 100, rtol=1e-6)


def _flat(row):
    return np.array([v for item in row for v in (np.hstack([np.ravel(p) for p in item]) if isinstance(item, list)
                                                 else [item])], np.float64)


def lit_scene(g, u, two_side=False, colour_material=False, texgen=None, textured=False):
    """A lit sphere and a lit quad, some of it facing away, recorded as GL_3D_COLOR_TEXTURE."""
    g.glFeedbackBuffer(200000, g.GL_3D_COLOR_TEXTURE)
    g.glRenderMode(g.GL_FEEDBACK)
    g.glMatrixMode(g.GL_PROJECTION)
    u.gluPerspective(40, 1, 1, 10)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
    g.glLightf(g.GL_LIGHT0, g.GL_LINEAR_ATTENUATION, 0.1)
    g.glEnable(g.GL_LIGHT1)
    g.glLightfv(g.GL_LIGHT1, g.GL_POSITION, (-1.0, 0.5, 1.0, 0.0))
    g.glLightfv(g.GL_LIGHT1, g.GL_DIFFUSE, (0.3, 0.3, 0.8, 1.0))
    g.glLightfv(g.GL_LIGHT1, g.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    g.glMaterialfv(g.GL_FRONT, g.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 20.0)
    g.glMaterialfv(g.GL_BACK, g.GL_DIFFUSE, (0.1, 0.7, 0.2, 0.6))
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glEnable(g.GL_NORMALIZE)
    if two_side:
        g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, 1)
    if colour_material:
        g.glColorMaterial(g.GL_FRONT_AND_BACK, g.GL_AMBIENT_AND_DIFFUSE)
        g.glEnable(g.GL_COLOR_MATERIAL)
    if texgen:
        for coord, cap in ((g.GL_S, g.GL_TEXTURE_GEN_S), (g.GL_T, g.GL_TEXTURE_GEN_T)):
            g.glTexGeni(coord, g.GL_TEXTURE_GEN_MODE, getattr(g, texgen))
            g.glEnable(cap)
        g.glTexGenfv(g.GL_S, g.GL_OBJECT_PLANE, (0.5, 0.2, 0.0, 0.1))
        g.glTexGenfv(g.GL_T, g.GL_EYE_PLANE, (0.0, 0.4, 0.3, 0.2))
    if textured:
        g.glBindTexture(g.GL_TEXTURE_2D, g.glGenTextures(1))
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 1, 1, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, b"\xff\xff\xff")
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glMatrixMode(g.GL_TEXTURE)
        g.glScalef(2.0, 0.5, 1.0)
        g.glMatrixMode(g.GL_MODELVIEW)
    u.gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0)
    g.glColor3f(0.9, 0.4, 0.2)
    u.gluSphere(u.gluNewQuadric(), 1.0, 8, 6)
    g.glColor3f(0.2, 0.5, 0.9)
    g.glBegin(g.GL_QUADS)
    g.glNormal3f(0.0, 0.3, 1.0)
    for x, y in ((-1.8, -1.5), (-1.0, -1.5), (-1.0, -0.5), (-1.8, -0.5)):   # counter-clockwise: front
        g.glVertex3f(x, y, 0.5)
    for x, y in ((1.0, -1.5), (1.0, -0.5), (1.8, -0.5), (1.8, -1.5)):        # clockwise: back
        g.glVertex3f(x, y, 0.5)
    g.glEnd()
    return _records(g.glRenderMode(g.GL_RENDER))


@pytest.mark.parametrize("options", [{}, {"two_side": True}, {"colour_material": True, "two_side": True},
                                     {"texgen": "GL_OBJECT_LINEAR"}, {"texgen": "GL_EYE_LINEAR", "textured": True},
                                     {"texgen": "GL_SPHERE_MAP", "textured": True}])
def test_feedback_of_lit_and_texgen_vertices_is_mesas(mesa, options):
    """Lit colours (two-sided: the back faces' from the back material, and colour material) and
    generated texture coordinates, as Mesa's vertex program gives them to its feedback stage:
    equal within 2e-5 (glcompat lights in float64, Mesa in float32)."""
    _, theirs = mesa.render(lambda g, u: lit_scene(g, u, **options), 100, 100)
    with glcompat.create_context(100, 100):
        ours = lit_scene(gl, glu, **options)
    assert [r[0] for r in ours] == [r[0] for r in theirs] and len(ours) > 50
    for a, b in zip(ours, theirs):
        np.testing.assert_allclose(_flat(a), _flat(b), atol=2e-5 * 100, rtol=2e-5)


def test_stippled_lines_get_line_tokens_as_on_mesa(mesa):
    """Mesa's feedback stage writes GL_LINE_TOKEN for every segment, stipple on or off."""
    def scene(g, u):
        g.glFeedbackBuffer(256, g.GL_2D)
        g.glRenderMode(g.GL_FEEDBACK)
        g.glEnable(g.GL_LINE_STIPPLE)
        g.glLineStipple(1, 0xF0F0)
        for mode, points in ((g.GL_LINE_STRIP, 3), (g.GL_LINES, 4), (g.GL_LINE_LOOP, 3)):
            g.glBegin(mode)
            for k in range(points):
                g.glVertex2f(0.1 * k, 0.2 * (k % 2))
            g.glEnd()
        return [int(r[0]) for r in g.glRenderMode(g.GL_RENDER)]
    _, theirs = mesa.render(scene, 8, 8)
    with glcompat.create_context(8, 8):
        assert scene(gl, glu) == theirs == [gl.GL_LINE_TOKEN] * 7


def test_a_primitive_with_a_non_finite_vertex_gives_no_record(mesa):
    def scene(g, u):
        g.glFeedbackBuffer(64, g.GL_3D)
        g.glRenderMode(g.GL_FEEDBACK)
        g.glBegin(g.GL_TRIANGLES)
        for x, y in ((0.0, 0.0), (float("nan"), 0.5), (0.5, 0.5), (0.1, 0.1), (0.4, 0.1), (0.2, 0.4)):
            g.glVertex2f(x, y)
        g.glEnd()
        return [int(r[0]) for r in g.glRenderMode(g.GL_RENDER)]
    _, theirs = mesa.render(scene, 8, 8)
    with glcompat.create_context(8, 8):
        assert scene(gl, glu) == theirs == [gl.GL_POLYGON_TOKEN]
