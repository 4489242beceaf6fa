"""Exercise 9.11: the same pattern size on every face of boxes of different sizes.  Left, each face's
(s, t) spans [0, 1] (the pattern stretches with the face); right, (s, t) are world lengths over one
texel size (Box(scale="world"), glcompat.techniques.twopart), so every face of every box carries
squares of one size."""
import trimesh

from glcompat.demos.framework import Demo, checker, lit_and_textured, upload
from glcompat.techniques.twopart import Box, draw, two_part_uv

BOXES = [((-1.1, 0.0, 0.0), (0.4, 1.2, 0.6)), ((0.0, -0.3, 0.2), (1.2, 0.5, 0.5)),
         ((1.1, 0.1, -0.2), (0.6, 0.7, 1.4))]     # (centre, extents)
SCALES = [("each face [0, 1]", {}), ("world-scaled, one texel size", {"scale": "world", "texel": 0.2})]


def _mapped(options):
    out = []
    for centre, extents in BOXES:
        mesh = trimesh.creation.box(extents=extents)
        mesh.apply_translation(centre)
        out.append(two_part_uv(mesh, Box(centre=centre, half=[e / 2 for e in extents], **options)))
    return out


def setup(st):
    st["texture"] = upload(checker(64, 2, colors=((230, 230, 230), (40, 90, 200))), mipmaps=True)
    st["mapped"] = [_mapped(options) for _, options in SCALES]
    st["distance"] = 5.6


def draw_panel(option, st):
    lit_and_textured(st["texture"], (0.5, 0.9, 1.0, 0.0))
    for mapped in st["mapped"][option]:
        draw(mapped)


DEMO = Demo("Exercise 9.11 pattern size on boxes", [name for name, _ in SCALES], draw_panel, setup)

if __name__ == "__main__":
    DEMO.run()
