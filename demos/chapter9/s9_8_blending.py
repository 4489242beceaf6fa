"""9.8 blending: glass panes with source factor alpha and destination factor 1 - alpha."""
from glcompat.demos.chapter9.common import context, finish, run_script

from glcompat.gl import *  # noqa: E402,F401,F403

source_factor, destination_factor = GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA
PANES = [((-0.8, -0.7, 0.3, 0.4), (0.9, 0.1, 0.1, 0.5)), ((-0.3, -0.3, 0.8, 0.8), (0.1, 0.3, 0.9, 0.5)),
         ((-0.6, 0.0, 0.5, 0.9), (0.1, 0.8, 0.2, 0.4))]


def render(size=256, order=(0, 1, 2)):
    ctx = context(size)
    glEnable(GL_BLEND)
    glBlendFunc(source_factor, destination_factor)
    for i in order:    # the order in which the panes are drawn changes the image
        (x0, y0, x1, y1), rgba = PANES[i]
        glColor4f(*rgba)
        glRectf(x0, y0, x1, y1)
    return finish(ctx)


if __name__ == "__main__":
    run_script(render, __doc__)
