"""9.9 fog: the printed calls, GL_EXP with density 0.5, on a row of cubes going away."""
from glcompat.demos.chapter9.common import camera, context, finish, run_script

from glcompat.gl import *  # noqa: E402,F401,F403
from glcompat.glu import *  # noqa: E402,F401,F403

fcolor = (0.5, 0.55, 0.6, 1.0)     # GLfloat fcolor[4] = { ... }


def render(size=256):
    ctx = context(size)
    glClearColor(*fcolor)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    camera(eye=(0.6, 0.4, 1.8))
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_FOG)
    glFogf(GL_FOG_MODE, GL_EXP)
    glFogf(GL_FOG_DENSITY, 0.5)
    glFogfv(GL_FOG_COLOR, fcolor)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)
    glColor3f(0.9, 0.4, 0.2)
    q = gluNewQuadric()
    for i in range(6):
        glPushMatrix()
        glTranslatef(0.45 * i - 0.8, 0.0, 0.6 - 0.9 * i)
        gluSphere(q, 0.45, 24, 16)
        glPopMatrix()
    return finish(ctx)


if __name__ == "__main__":
    run_script(render, __doc__)
