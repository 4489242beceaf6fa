"""9.8 blending and compositing: glass panes blended with alpha and 1 - alpha, drawn back to front
and front to back -- the order changes the picture."""
from glcompat.demos.framework import Demo
from glcompat import gl

PANES = [(-0.2, (0.9, 0.15, 0.1, 0.55)), (0.0, (0.1, 0.5, 0.9, 0.55)), (0.2, (0.2, 0.85, 0.3, 0.45))]


def draw(option, st):
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    order = PANES if option == 0 else PANES[::-1]
    for z, rgba in order:
        gl.glColor4f(*rgba)
        gl.glBegin(gl.GL_QUADS)
        off = z * 2
        gl.glVertex3f(-0.8 + off, -0.7 + off, z); gl.glVertex3f(0.5 + off, -0.7 + off, z)
        gl.glVertex3f(0.5 + off, 0.6 + off, z); gl.glVertex3f(-0.8 + off, 0.6 + off, z)
        gl.glEnd()


DEMO = Demo("9.8 blending", ["back to front", "front to back"], draw)

if __name__ == "__main__":
    DEMO.run()
