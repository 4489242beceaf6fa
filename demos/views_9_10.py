"""Exercise 9.10, parallel against perspective views of a fine checkerboard floor sampled with
GL_NEAREST: in perspective the squares shrink with distance and the aliasing grows toward the
horizon; in the parallel view every row of pixels covers the same depth of floor and the aliasing
is the same everywhere.  glcompat.techniques.aliasing.error_by_row measures it per row."""
from glcompat.demos.framework import Demo, checker, floor, upload
from glcompat import gl

PANELS = ["perspective", "parallel (glOrtho)"]


def setup(st):
    st["texture"] = upload(checker(64, 8), min_filter=gl.GL_NEAREST, mag_filter=gl.GL_NEAREST)
    st["distance"], st["yaw"], st["pitch"] = 2.2, 0.0, 20.0


def draw(option, st):
    if option == 1:
        x, y, w, h = gl.glGetIntegerv(gl.GL_VIEWPORT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(-1.2 * w / h, 1.2 * w / h, -1.2, 1.2, -30, 30)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glRotatef(35, 1, 0, 0)
        gl.glTranslatef(0, 0, 6)
    gl.glBindTexture(gl.GL_TEXTURE_2D, st["texture"])
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glColor3f(1, 1, 1)
    floor(repeats=(12, 80))


DEMO = Demo("Exercise 9.10 parallel and perspective views", PANELS, draw, setup)

if __name__ == "__main__":
    DEMO.run()
