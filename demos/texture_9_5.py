"""9.5 OpenGL texture mapping: one texture on a receding floor, with and without mipmaps and each
filter side by side (nearest, linear, nearest-mipmap-nearest, linear-mipmap-linear)."""
from glcompat.demos.framework import Demo, checker, floor, upload
from glcompat import gl

FILTERS = [("GL_NEAREST", False), ("GL_LINEAR", False), ("GL_NEAREST_MIPMAP_NEAREST", True),
           ("GL_LINEAR_MIPMAP_LINEAR", True)]


def setup(st):
    image = checker(64, 8)
    st["textures"] = [upload(image, mipmaps, min_filter=getattr(gl, name)) for name, mipmaps in FILTERS]
    st["distance"] = 2.2
    st["yaw"] = 0.0


def draw(option, st):
    gl.glBindTexture(gl.GL_TEXTURE_2D, st["textures"][option])
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glColor3f(1, 1, 1)
    floor()


DEMO = Demo("9.5 texture mapping", [name for name, _ in FILTERS], draw, setup)

if __name__ == "__main__":
    DEMO.run()
