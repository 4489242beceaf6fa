"""trimesh meshes and scenes through glcompat's vertex arrays.

    mesh = trimesh.load("bunny.ply")
    glcompat.mesh.render(mesh, "bunny.png")          # a headless picture, camera and light set up

``draw(mesh)`` and ``draw_scene(scene)`` issue the GL calls into the current context, as a user's own
code would: positions, vertex normals, UVs and vertex colours when the mesh has them, one
glDrawElements per mesh, each scene node under its transform.
"""
import numpy as np

from . import gl
from . import glu


def _arrays(mesh):
    positions = np.ascontiguousarray(mesh.vertices, dtype=np.float32)
    normals = np.ascontiguousarray(mesh.vertex_normals, dtype=np.float32)
    faces = np.ascontiguousarray(mesh.faces, dtype=np.uint32).ravel()
    visual = getattr(mesh, "visual", None)
    uv = getattr(visual, "uv", None)
    colors = None
    if visual is not None and getattr(visual, "kind", None) == "vertex":
        colors = np.ascontiguousarray(visual.vertex_colors, dtype=np.uint8)
    return positions, normals, faces, (None if uv is None else np.ascontiguousarray(uv, dtype=np.float32)), colors


def draw(mesh):
    """Draw a trimesh.Trimesh with the current state (lighting, texture, material ...)."""
    positions, normals, faces, uv, colors = _arrays(mesh)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, positions)
    gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
    if uv is not None:
        gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, uv)
    if colors is not None:
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, colors)
    gl.glDrawElements(gl.GL_TRIANGLES, len(faces), gl.GL_UNSIGNED_INT, faces)
    for array in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_TEXTURE_COORD_ARRAY, gl.GL_COLOR_ARRAY):
        gl.glDisableClientState(array)


def draw_scene(scene):
    """Draw every geometry node of a trimesh.Scene under its world transform."""
    for node in scene.graph.nodes_geometry:
        transform, name = scene.graph[node]
        geometry = scene.geometry[name]
        if not hasattr(geometry, "faces"):
            continue  # paths and point clouds are not meshes
        gl.glPushMatrix()
        gl.glMultMatrixd(np.asarray(transform, dtype=np.float64).T.ravel())  # column-major, as GL takes it
        draw(geometry)
        gl.glPopMatrix()


def setup_view(bounds, width, height):
    """A perspective camera that frames ``bounds`` ((2, 3) min/max corners) from the front right."""
    lo, hi = np.asarray(bounds, dtype=np.float64)
    centre, radius = (lo + hi) / 2, float(np.linalg.norm(hi - lo)) / 2 or 1.0
    eye = centre + radius * np.array([1.2, 0.9, 2.2])
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(40.0, width / height, radius * 0.1, radius * 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(*eye, *centre, 0, 1, 0)


def render(mesh_or_scene, path, width=512, height=512, backend="auto"):
    """Render a trimesh.Trimesh or trimesh.Scene headless to a PNG at ``path``; returns the image."""
    import glcompat

    with glcompat.create_context(width, height, backend=backend) as ctx:
        gl.glClearColor(0.12, 0.12, 0.15, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.4, 0.8, 1.0, 0.0))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glEnable(gl.GL_NORMALIZE)
        gl.glColor3f(0.75, 0.72, 0.68)
        setup_view(mesh_or_scene.bounds, width, height)
        if hasattr(mesh_or_scene, "graph"):
            draw_scene(mesh_or_scene)
        else:
            draw(mesh_or_scene)
        ctx.save(path)
        return ctx.read_pixels()
