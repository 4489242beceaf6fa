"""9.6 environment mapping: the sphere-map texgen calls as printed, on a shiny ball."""
import glcompat
from glcompat.demos.chapter9.common import camera, context, finish, run_script, solid_space

glcompat.book_mode(True)
from glcompat.gl import *  # noqa: E402,F401,F403
from glcompat.glu import *  # noqa: E402,F401,F403

environment = solid_space(128, seed=3)


def render(size=256):
    ctx = context(size)
    camera()
    glEnable(GL_DEPTH_TEST)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 128, 128, 0, GL_RGB, GL_UNSIGNED_BYTE, environment)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glEnable(GL_TEXTURE_2D)
    glTexGenfv(GL_S, GL_SPHERE_MAP, 0)     # printed form: book mode takes it as glTexGeni
    glTexGenfv(GL_T, GL_SPHERE_MAP, 0)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    gluSphere(gluNewQuadric(), 0.9, 48, 32)
    return finish(ctx)


if __name__ == "__main__":
    run_script(render, __doc__)
