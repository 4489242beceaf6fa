"""Exercise 9.7, pre-filtering against post-filtering on the receding checkerboard: no filter
(GL_NEAREST), the texture pre-filtered (the mipmap chain, and anisotropic filtering along the
footprint), and the image post-filtered (16 jittered sub-pixel renderings of GL_NEAREST averaged
by blending: supersampling, 16 times the work).  glcompat.techniques.aliasing.pre_versus_post
measures the error and cost of each against the area-averaged truth."""
from glcompat.demos.framework import Demo, checker, floor, upload
from glcompat import gl

PANELS = ["GL_NEAREST (no filter)", "pre: GL_LINEAR_MIPMAP_LINEAR", "pre: anisotropic x16",
          "post: 4 x 4 sub-pixel samples"]
JITTER = [((i + 0.5) / 4 - 0.5, (j + 0.5) / 4 - 0.5) for i in range(4) for j in range(4)]


def setup(st):
    image = checker(64, 8)
    nearest = upload(image, mipmaps=False, min_filter=gl.GL_NEAREST, mag_filter=gl.GL_NEAREST)
    mipmap = upload(image, mipmaps=True)
    anisotropic = upload(image, mipmaps=True)
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_ANISOTROPY, 16.0)
    st["textures"] = [nearest, mipmap, anisotropic, nearest]
    st["distance"], st["yaw"] = 2.2, 0.0


def _jittered(draw_scene):
    """The scene drawn at each sub-pixel offset of JITTER, each adding 1/16 of itself."""
    x, y, w, h = gl.glGetIntegerv(gl.GL_VIEWPORT)
    projection = gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glColor3f(1 / len(JITTER), 1 / len(JITTER), 1 / len(JITTER))
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    for dx, dy in JITTER:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glTranslatef(2 * dx / w, 2 * dy / h, 0)
        gl.glMultMatrixf(projection)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        draw_scene()


def draw(option, st):
    gl.glBindTexture(gl.GL_TEXTURE_2D, st["textures"][option])
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glColor3f(1, 1, 1)
    if PANELS[option].startswith("post"):
        _jittered(floor)
    else:
        floor()


DEMO = Demo("Exercise 9.7 pre- and post-filtering", PANELS, draw, setup)

if __name__ == "__main__":
    DEMO.run()
