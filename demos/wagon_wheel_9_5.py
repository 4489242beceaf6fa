"""Exercise 9.5, the wagon wheel: a wheel of eight spokes turning 0.9 of a spoke every frame (30
frames a second) seems to turn slowly backwards -- the eye takes the smallest turn that matches.
Blending sub-frames over each frame's exposure (temporal supersampling, a box filter in time) turns
the false motion into the blur it should be; the last panel turns slowly and looks right at any
sampling.  glcompat.techniques.temporal.wagon_wheel measures it."""
import math

from glcompat.demos.framework import Demo
from glcompat import gl
from glcompat.techniques.temporal import draw_exposed_wheel

SPOKES, FPS = 8, 30.0
SPOKE = 2 * math.pi / SPOKES
PANELS = [("0.9 spokes a frame, 1 sample", 0.9, 1), ("0.9 spokes a frame, 4 sub-frames", 0.9, 4),
          ("0.9 spokes a frame, 16 sub-frames", 0.9, 16), ("0.2 spokes a frame, 1 sample", 0.2, 1)]


def draw(option, st):
    _, spokes_a_frame, subframes = PANELS[option]
    x, y, w, h = gl.glGetIntegerv(gl.GL_VIEWPORT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-w / h, w / h, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    step = spokes_a_frame * SPOKE
    draw_exposed_wheel(step * round(st["time"] * FPS), step, SPOKES, subframes)


DEMO = Demo("Exercise 9.5 wagon wheel", [p[0] for p in PANELS], draw)

if __name__ == "__main__":
    DEMO.run()
