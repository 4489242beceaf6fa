"""The reference for ``python -m glcompat run``: an unchanged PyOpenGL + GLUT program on the real
PyOpenGL, freeglut and Mesa's GLX in an X display (Xvfb in the tests), saving its frames.

    python tests/freeglut_reference.py PROGRAM.py --frames N --out DIR [program arguments]

Frame i is the image at the i-th glutSwapBuffers (read from the back buffer just before the swap);
for a GLUT_SINGLE window, at the end of the i-th display callback (read from the front buffer, after
the program's own glFlush/glFinish).  Frames go to DIR/frame_0000.png ...; after the N-th the process
ends, and so it does when no frame has come for ``--quiet`` seconds (a static program shows one
frame and then waits for events that never come).  Python's and numpy's random generators are
seeded with 0, as ``glcompat run`` seeds them.
"""
import argparse
import os
import random
import runpy
import sys
import threading

import numpy as np


class _Watchdog:
    """Ends the process when no frame has come for ``seconds``."""

    def __init__(self, seconds):
        self.seconds, self.timer = seconds, None
        self.kick()

    def kick(self):
        if self.timer is not None:
            self.timer.cancel()
        self.timer = threading.Timer(self.seconds, lambda: (sys.stdout.flush(), os._exit(0)))
        self.timer.daemon = True
        self.timer.start()


def _saver(out, frames, watchdog):
    from OpenGL import GL, GLUT
    from PIL import Image

    count = [0]

    def save(buffer):
        width, height = GLUT.glutGet(GLUT.GLUT_WINDOW_WIDTH), GLUT.glutGet(GLUT.GLUT_WINDOW_HEIGHT)
        GL.glReadBuffer(buffer)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        data = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        image = np.frombuffer(data, np.uint8).reshape(height, width, 4)[::-1]
        Image.fromarray(image).save(os.path.join(out, f"frame_{count[0]:04d}.png"))
        count[0] += 1
        watchdog.kick()
        if count[0] >= frames:
            sys.stdout.flush()
            os._exit(0)
    return save


def install(out, frames, quiet=3.0):
    """Wrap freeglut's glutSwapBuffers and display callbacks so that each frame is saved.  A display
    the window system asked for alone (an Expose of a mapped window, which comes when it comes on a
    loaded machine) is not run at all -- it would show nothing new, and a display that moves the
    program on would put the next frame a step ahead: a window's frames are its
    first display, those after the program asked for one (glutPostRedisplay, glutPostWindowRedisplay,
    or a call that changes the window, glutReshapeWindow ...) and swaps outside display callbacks --
    as glcompat's GLUT, which has no window-system events headless, shows them."""
    from OpenGL import GL, GLUT

    save = _saver(out, frames, _Watchdog(quiet))
    state = {"double": False, "asked": set()}
    real = {name: getattr(GLUT, name) for name in ("glutSwapBuffers", "glutInitDisplayMode", "glutDisplayFunc",
                                                    "glutCreateWindow", "glutCreateSubWindow", "glutPostRedisplay",
                                                    "glutPostWindowRedisplay",
                                                    "glutReshapeWindow", "glutPositionWindow", "glutFullScreen",
                                                    "glutShowWindow")}

    def glutSwapBuffers():
        save(GL.GL_BACK)   # in a display the program asked for, or a swap from elsewhere
        real["glutSwapBuffers"]()

    def glutInitDisplayMode(flags):
        state["double"] = bool(flags & GLUT.GLUT_DOUBLE)
        real["glutInitDisplayMode"](flags)

    def creating(name):
        def call(*args):
            window = real[name](*args)
            state["asked"].add(window)
            return window
        return call

    def asking(name, window=None):
        def call(*args):
            state["asked"].add(int(args[0]) if window else GLUT.glutGetWindow())
            return real[name](*args)
        return call

    def glutDisplayFunc(func):
        def display():
            window = GLUT.glutGetWindow()
            if window not in state["asked"]:   # (NeHe's lesson 4 turns its shapes in its display)
                return
            state["asked"].discard(window)
            func()
            if not state["double"]:
                save(GL.GL_FRONT)
        real["glutDisplayFunc"](display)

    GLUT.glutSwapBuffers, GLUT.glutInitDisplayMode, GLUT.glutDisplayFunc = glutSwapBuffers, glutInitDisplayMode, glutDisplayFunc
    GLUT.glutCreateWindow, GLUT.glutCreateSubWindow = creating("glutCreateWindow"), creating("glutCreateSubWindow")
    GLUT.glutPostWindowRedisplay = asking("glutPostWindowRedisplay", window=True)
    for name in ("glutPostRedisplay", "glutReshapeWindow", "glutPositionWindow", "glutFullScreen", "glutShowWindow"):
        setattr(GLUT, name, asking(name))


def main(argv=None):
    parser = argparse.ArgumentParser()
    parser.add_argument("program")
    parser.add_argument("--frames", type=int, default=1)
    parser.add_argument("--out", required=True)
    parser.add_argument("--quiet", type=float, default=3.0)
    args, rest = parser.parse_known_args(argv)
    os.makedirs(args.out, exist_ok=True)
    random.seed(0)
    np.random.seed(0)
    install(args.out, args.frames, args.quiet)
    sys.argv = [args.program] + rest
    sys.path.insert(0, os.path.dirname(os.path.abspath(args.program)))
    runpy.run_path(args.program, run_name="__main__")
    return 0


if __name__ == "__main__":
    sys.exit(main())
