"""9.5 mipmapping: gluBuild2Dmipmaps on a 64x64 texel array, GL_NEAREST_MIPMAP_NEAREST."""
import glcompat
from glcompat.demos.chapter9.common import camera, context, finish, run_script, solid_space

glcompat.book_mode(True)
from glcompat.gl import *  # noqa: E402,F401,F403
from glcompat.glu import *  # noqa: E402,F401,F403

my_texels = solid_space(64, seed=2)


def render(size=256):
    ctx = context(size)
    camera(eye=(0.0, 1.0, 2.5))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    gluBuild2Dmipmaps(GL_TEXTURE_2D, 3, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, my_texels)  # noqa: F405
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
    glEnable(GL_TEXTURE_2D)
    glBegin(GL_QUADS)   # a floor running away from the eye, so that the levels show
    glTexCoord2f(0, 0); glVertex3f(-1, 0, 1)
    glTexCoord2f(4, 0); glVertex3f(1, 0, 1)
    glTexCoord2f(4, 12); glVertex3f(1, 0, -10)
    glTexCoord2f(0, 12); glVertex3f(-1, 0, -10)
    glEnd()
    return finish(ctx)


if __name__ == "__main__":
    run_script(render, __doc__)
