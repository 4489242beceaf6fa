"""trimesh meshes and scenes: through glcompat's arrays the same pixels as immediate mode and Mesa."""
import numpy as np
import pytest
import trimesh

import glcompat
import glcompat.mesh
from glcompat import gl
from oracle import agreement
from conftest import BAR
from scenes import perspective


def _lit(g, u):
    perspective(g, u, eye=(1.2, 1.5, 3.5))
    g.glEnable(g.GL_DEPTH_TEST)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glEnable(g.GL_COLOR_MATERIAL)


def _immediate(g, mesh):
    colors = mesh.visual.vertex_colors if mesh.visual.kind == "vertex" else None
    g.glBegin(g.GL_TRIANGLES)
    for face in mesh.faces:
        for i in face:
            if colors is not None:
                g.glColor4ub(*[int(x) for x in colors[i]])
            g.glNormal3f(*[float(x) for x in mesh.vertex_normals[i]])
            g.glVertex3f(*[float(x) for x in mesh.vertices[i]])
    g.glEnd()


def test_trimesh_matches_immediate_mode_on_mesa(mesa):
    mesh = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
    mesh.visual.vertex_colors = (np.abs(mesh.vertices) * 255).astype(np.uint8)
    expected, _ = mesa.render(lambda g, u: (_lit(g, u), _immediate(g, mesh)), 80, 80)
    with glcompat.create_context(80, 80) as ctx:
        _lit(glcompat.gl, glcompat.glu)
        glcompat.mesh.draw(mesh)
        got = ctx.read_pixels()
    share, worst = agreement(got, expected)
    print(f"icosphere via arrays vs Mesa immediate: {share:.5f}, max diff {worst}")
    assert share >= BAR


def test_scene_transforms(mesa):
    scene = trimesh.Scene()
    box = trimesh.creation.box(extents=(0.6, 0.6, 0.6))
    cyl = trimesh.creation.cylinder(radius=0.3, height=0.8, sections=12)
    scene.add_geometry(box, transform=trimesh.transformations.translation_matrix((-0.7, 0, 0)))
    scene.add_geometry(cyl, transform=trimesh.transformations.rotation_matrix(0.7, (1, 0, 0), (0.7, 0, 0)))

    def reference(g, u):
        _lit(g, u)
        for node in scene.graph.nodes_geometry:
            transform, name = scene.graph[node]
            g.glPushMatrix()
            g.glMultMatrixd(np.asarray(transform).T.ravel())
            _immediate(g, scene.geometry[name])
            g.glPopMatrix()
    expected, _ = mesa.render(reference, 80, 80)
    with glcompat.create_context(80, 80) as ctx:
        _lit(glcompat.gl, glcompat.glu)
        glcompat.mesh.draw_scene(scene)
        got = ctx.read_pixels()
    share, worst = agreement(got, expected)
    assert share >= BAR, (share, worst)


@pytest.mark.parametrize("ext", ["obj", "ply", "stl", "glb"])
def test_render_file_headless(tmp_path, ext):
    """The README's two lines: load a file with trimesh, render it to a PNG."""
    path = tmp_path / f"model.{ext}"
    trimesh.creation.torus(major_radius=1.0, minor_radius=0.35).export(path)
    loaded = trimesh.load(path)
    img = glcompat.mesh.render(loaded, tmp_path / "out.png", width=96, height=96)
    assert (tmp_path / "out.png").exists()
    lit = img[..., :3].astype(int).sum(axis=2)
    assert (lit > 200).mean() > 0.1           # the torus is there and lit
    assert (np.abs(img[0, 0, :3].astype(int) - (31, 31, 38)) <= 1).all()   # the background clear colour
