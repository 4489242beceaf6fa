"""9.6 environment mapping: a sphere-mapped ball, and the box environment as a cube map looked up
with GL_REFLECTION_MAP texgen."""
import numpy as np

from glcompat.demos.framework import Demo, upload
from glcompat import gl, glu


def _room(face, n=64):
    """One wall of a room: a window of sky in a coloured wall, a different colour per wall."""
    colours = [(200, 80, 60), (60, 160, 90), (80, 90, 200), (200, 180, 70), (150, 80, 170), (70, 170, 180)]
    img = np.empty((n, n, 3), np.uint8)
    img[:] = colours[face]
    img[n // 4:3 * n // 4, n // 4:3 * n // 4] = (235, 240, 255)
    img[::8, :] //= 2
    return img


def setup(st):
    y, x = np.mgrid[0:128, 0:128] / 128.0
    sphere_map = np.stack([x * 255, y * 255, np.full_like(x, 160)], -1).astype(np.uint8)
    sphere_map[((x - 0.5) ** 2 + (y - 0.5) ** 2) > 0.25] = (30, 30, 50)
    st["sphere_tex"] = upload(sphere_map)
    st["cube_tex"] = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, st["cube_tex"])
    for i in range(6):
        gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, 0, gl.GL_RGB, 64, 64, 0, gl.GL_RGB,
                        gl.GL_UNSIGNED_BYTE, _room(i))
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    st["quadric"] = glu.gluNewQuadric()
    st["distance"] = 3.0


def draw(option, st):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glRotatef(st["time"] * 20, 0, 1, 0)
    if option == 0:
        gl.glBindTexture(gl.GL_TEXTURE_2D, st["sphere_tex"])
        gl.glEnable(gl.GL_TEXTURE_2D)
        for coord in (gl.GL_S, gl.GL_T):
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
    else:
        gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, st["cube_tex"])
        gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
        for coord, cap in ((gl.GL_S, gl.GL_TEXTURE_GEN_S), (gl.GL_T, gl.GL_TEXTURE_GEN_T), (gl.GL_R, gl.GL_TEXTURE_GEN_R)):
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_REFLECTION_MAP)
            gl.glEnable(cap)
    glu.gluSphere(st["quadric"], 1.0, 48, 32)


DEMO = Demo("9.6 environment mapping", ["sphere map", "cube map (box environment)"], draw, setup)

if __name__ == "__main__":
    DEMO.run()
