"""The README's example: a smooth-shaded triangle and a flat-shaded quad, rendered headless."""
import argparse

import glcompat
from glcompat.gl import *
from glcompat.glu import *


def draw():
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, 1.0, 0.1, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 0, 3, 0, 0, 0, 0, 1, 0)
    glEnable(GL_DEPTH_TEST)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0); glVertex3f(-1, -0.8, 0)
    glColor3f(0, 1, 0); glVertex3f(1, -0.8, 0)
    glColor3f(0, 0, 1); glVertex3f(0, 0.9, 0)
    glEnd()
    glShadeModel(GL_FLAT)
    glRotatef(30, 0, 0, 1)
    glBegin(GL_QUADS)
    glColor3f(1, 1, 0)
    glVertex3f(-0.3, -0.3, 0.2); glVertex3f(0.3, -0.3, 0.2); glVertex3f(0.3, 0.3, 0.2); glVertex3f(-0.3, 0.3, 0.2)
    glEnd()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", default="quickstart.png")
    parser.add_argument("--size", type=int, default=256)
    args = parser.parse_args(argv)
    with glcompat.create_context(args.size, args.size) as ctx:
        draw()
        ctx.save(args.out)
        print(f"wrote {args.out} ({ctx.backend}; {ctx.stats['draw_calls']} draw calls, "
              f"{ctx.stats['programs_compiled']} programs)")


if __name__ == "__main__":
    main()
