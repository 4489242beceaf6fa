"""Exercise 9.1, two-part mapping (9.4): one texture on a sphere and on polyhedrons, through an
intermediate sphere, cylinder or box, by the strategies of Figure 9.4 (glcompat.techniques.twopart).
Each panel names the object, the intermediate surface and the strategy; the seams are split, so no
triangle smears the whole texture across the wrap."""
import trimesh

from glcompat.demos.framework import Demo, checker, lit_and_textured, upload
from glcompat import gl
from glcompat.techniques.twopart import Box, Cylinder, Sphere, draw, two_part_uv

PANELS = [
    ("sphere / sphere, centroid", lambda: trimesh.creation.icosphere(3, 0.9), Sphere(), "centroid"),
    ("icosahedron / sphere, centroid", lambda: trimesh.creation.icosahedron().apply_scale(0.9), Sphere(),
     "centroid"),
    ("icosahedron / sphere, object normal", lambda: trimesh.creation.icosahedron().apply_scale(0.9), Sphere(),
     "object normal"),
    ("cube / box", lambda: trimesh.creation.box((1.2,) * 3), Box(half=(0.6,) * 3), "centroid"),
    ("cylinder / cylinder, object normal", lambda: trimesh.creation.cylinder(0.6, 1.4, sections=24),
     Cylinder(radius=1.0, height=1.4), "object normal"),
    ("capsule / sphere, surface normal", lambda: trimesh.creation.capsule(0.9, 0.5), Sphere(radius=1.2),
     "surface normal"),
]


def setup(st):
    st["texture"] = upload(checker(64, 8, colors=((235, 225, 200), (190, 60, 40))), mipmaps=True)
    st["mapped"] = [two_part_uv(make(), surface, strategy) for _, make, surface, strategy in PANELS]
    st["distance"] = 3.4


def draw_panel(option, st):
    lit_and_textured(st["texture"], (0.4, 0.8, 1.0, 0.0))
    gl.glRotatef(-90 + 10 * st["time"], 1, 0, 0)      # the surfaces' axis (z) upright
    draw(st["mapped"][option])


DEMO = Demo("Exercise 9.1 two-part mapping", [p[0] for p in PANELS], draw_panel, setup)

if __name__ == "__main__":
    DEMO.run()
