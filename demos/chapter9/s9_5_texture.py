"""9.5 OpenGL texture mapping: a texel array on a quadrilateral, GL_LINEAR both ways."""
import glcompat
from glcompat.demos.chapter9.common import camera, context, finish, run_script, solid_space

glcompat.book_mode(True)
from glcompat.gl import *  # noqa: E402,F401,F403

# glubyte my_texels[512][512];   -- the printed array holds one byte a texel, a third of what
# GL_RGB needs (see the errata test); the snippet runs with the RGB array that would be right:
my_texels = solid_space(512)
level, components, width, height, border = 0, 3, 512, 512, 0
format, type = GL_RGB, GL_UNISIGNED_BYTE    # noqa: F405  (printed GL_UNISIGNED_BYTE: book mode)
x1, y1, z1, x2, y2, z2 = -1.0, -1.0, 0.0, 1.0, -1.0, 0.0
x3, y3, z3, x4, y4, z4 = 1.0, 1.0, 0.0, -1.0, 1.0, 0.0


def render(size=256):
    ctx = context(size)
    camera()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)  # the 3-byte RGB rows
    glTexImage2D(GL_TEXTURE_2D, level, components, width, height, border,
                 format, type, my_texels)
    glEnable(GL_TEXTURE_2D)
    # (the chapter gives the filters a paragraph later; they must be set before drawing)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glBegin(GL_QUAD)                       # noqa: F405  (printed GL_QUAD: book mode)
    glTexCoord2f(0.0, 0.0)
    # Assign the texture coordinate (0,0)
    glVertex2f(x1, y1, z1)                 # printed glVertex2f with three coordinates: book mode
    # to (x1, y1, z1) object coordinates.
    glTexCoord2f(1.0, 0.0)
    glVertex2f(x2, y2, z2)
    glTexCoord2f(1.0, 1.0)
    glVertex2f(x3, y3, z3)
    glTexCoord2f(0.0, 1.0)
    glVertex2f(x4, y4, z4)
    glEnd()
    return finish(ctx)


if __name__ == "__main__":
    run_script(render, __doc__)
