"""The demos' common frame: panels of a technique's options side by side, headless or in a window.

Every demo runs interactively (mouse drag rotates, keys 1-9 show one option large and 0 all of them,
space pauses, Esc quits, and a demo's own ``keys``; the title shows the frame time and the number of
shader variants) and headless (``--out file.png --frames N``, with a progress bar when the frames
take more than a second).  The gallery calls ``render``.
"""
import argparse
import math

import glcompat
from glcompat import gl, glu, glut


def z_up(st):
    """For scenes whose z axis is up: undo the frame's yaw about y, stand z up the screen, and yaw
    about z instead (the drag still turns the scene about its vertical)."""
    gl.glRotatef(-st.get("yaw", 0.0), 0, 1, 0)
    gl.glRotatef(-90, 1, 0, 0)
    gl.glRotatef(st.get("yaw", 0.0), 0, 0, 1)


class Demo:
    def __init__(self, name, options, draw, setup=None, title=None, keys=None):
        self.name = name
        self.options = options          # the panels' labels
        self.draw_option = draw         # draw(option index, state) with the panel's viewport set
        self.setup = setup              # setup(state): textures and lists, once per context
        self.title = title or name
        self.keys = keys or {}          # a key (bytes) -> change(state): the demo's own settings
        self.state = {}

    def _panels(self, width, height, focus):
        shown = [focus] if focus is not None else list(range(len(self.options)))
        cols = min(len(shown), 3)
        rows = math.ceil(len(shown) / cols)
        w, h = width // cols, height // rows
        for k, option in enumerate(shown):
            yield option, (k % cols) * w, height - (k // cols + 1) * h, w, h

    def frame(self, width, height, focus=None):
        st = self.state
        gl.glViewport(0, 0, width, height)
        gl.glDisable(gl.GL_SCISSOR_TEST)
        gl.glClearColor(0.1, 0.1, 0.12, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        for option, x, y, w, h in self._panels(width, height, focus):
            gl.glViewport(x, y, w, h)
            gl.glScissor(x, y, w, h)
            gl.glEnable(gl.GL_SCISSOR_TEST)
            gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            glu.gluPerspective(40.0, w / max(h, 1), 0.3, 60.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glLoadIdentity()
            gl.glTranslatef(0.0, 0.0, -st.get("distance", 4.0))
            gl.glRotatef(st.get("pitch", 20.0), 1, 0, 0)
            gl.glRotatef(st.get("yaw", 0.0), 0, 1, 0)
            self.draw_option(option, st)
            gl.glPopAttrib()
        gl.glDisable(gl.GL_SCISSOR_TEST)

    def render(self, size=(480, 320), frames=1):
        """Headless: ``frames`` frames (animations advance 1/30 s each), the last as an image."""
        (image,) = self.frames(size, max(frames, 1), every=False, progress=True)
        return image

    def frames(self, size=(480, 320), count=1, dt=1 / 30, every=True, progress=False, start=0):
        """Headless: draw ``count`` frames ``dt`` seconds apart (frame k at time k dt) and yield each
        one's image, or with ``every=False`` only the last one's; ``progress``: a progress bar.
        ``start``: frames before it are drawn (a demo's state may build up frame by frame) but not
        read back or yielded -- a worker rendering frames start..count-1 of an animation."""
        width, height = size
        with glcompat.create_context(width, height) as ctx:
            self.state = {"time": 0.0, "yaw": 25.0}
            if self.setup:
                self.setup(self.state)
            steps = range(count)
            if progress:   # a bar when the frames take more than a second
                from tqdm import tqdm

                steps = tqdm(steps, desc=self.name, unit="frame", delay=1.0, leave=False)
            for k in steps:
                self.state["time"] = k * dt
                self.frame(width, height)
                if k >= start and (every or k == count - 1):
                    image = ctx.read_pixels()
                    self.stats = dict(ctx.stats)
                    yield image

    def run(self, argv=None):
        parser = argparse.ArgumentParser(description=self.title)
        parser.add_argument("--out", help="headless: write the last frame to this PNG")
        parser.add_argument("--frames", type=int, default=1)
        parser.add_argument("--window", action="store_true", help="a real window (needs a display)")
        parser.add_argument("--size", default="480x320")
        args = parser.parse_args(argv)
        width, height = (int(v) for v in args.size.split("x"))
        if not args.window:
            image = self.render((width, height), args.frames)
            if args.out:
                from PIL import Image
                Image.fromarray(image).save(args.out)
                print(f"wrote {args.out}")
            return image
        return self._interactive(width, height, args.frames)

    def _interactive(self, width, height, frames):
        glut.configure(window=True)
        glut.glutInit()
        glut.glutInitDisplayMode(glut.GLUT_RGBA | glut.GLUT_DOUBLE | glut.GLUT_DEPTH)
        glut.glutInitWindowSize(width, height)
        window = glut.glutCreateWindow(self.title)
        st = self.state = {"time": 0.0, "yaw": 25.0, "focus": None, "paused": False, "size": (width, height)}
        if self.setup:
            self.setup(st)

        def display():
            self.frame(*st["size"], focus=st["focus"])
            glut.glutSwapBuffers()
            win = glut._state["windows"][window]
            stats = glcompat.current_context().stats
            glut.glutSetWindowTitle(f"{self.title} -- {win.frame_ms:.1f} ms, "
                                    f"{stats['programs_compiled']} shader variants")

        def idle():
            if not st["paused"]:
                st["time"] += 1 / 60
            glut.glutPostRedisplay()

        def keyboard(key, x, y):
            if key == b"\x1b":
                glut.glutLeaveMainLoop()
            elif key == b" ":
                st["paused"] = not st["paused"]
            elif key.isdigit():
                n = int(key)
                st["focus"] = n - 1 if 0 < n <= len(self.options) else None
            elif key in self.keys:
                self.keys[key](st)

        def mouse(button, state, x, y):
            st["drag"] = (x, y) if state == glut.GLUT_DOWN else None

        def motion(x, y):
            if st.get("drag"):
                x0, y0 = st["drag"]
                st["yaw"] += (x - x0) * 0.5
                st["pitch"] = st.get("pitch", 20.0) + (y - y0) * 0.5
                st["drag"] = (x, y)

        def reshape(w, h):
            st["size"] = (w, h)

        glut.glutDisplayFunc(display)
        glut.glutIdleFunc(idle)
        glut.glutKeyboardFunc(keyboard)
        glut.glutMouseFunc(mouse)
        glut.glutMotionFunc(motion)
        glut.glutReshapeFunc(reshape)
        glut.glutMainLoop()


def checker(n=64, squares=8, colors=((230, 230, 230), (40, 90, 200))):
    import numpy as np

    idx = (np.indices((n, n)) // (n // squares)).sum(axis=0) % 2
    return np.array(colors, np.uint8)[idx]


def upload(image, mipmaps=False, min_filter=None, mag_filter=None, internal=None, fmt=None):
    """A 2D texture from a (h, w, c) uint8 image, bound; returns its name."""
    h, w = image.shape[:2]
    comps = image.shape[2] if image.ndim == 3 else 1
    fmt = fmt or {1: gl.GL_LUMINANCE, 2: gl.GL_LUMINANCE_ALPHA, 3: gl.GL_RGB, 4: gl.GL_RGBA}[comps]
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    if mipmaps:
        glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, internal or fmt, w, h, fmt, gl.GL_UNSIGNED_BYTE, image)
    else:
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal or fmt, w, h, 0, fmt, gl.GL_UNSIGNED_BYTE, image)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER,
                       min_filter or (gl.GL_LINEAR_MIPMAP_LINEAR if mipmaps else gl.GL_LINEAR))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, mag_filter or gl.GL_LINEAR)
    return name


def floor(repeats=(6, 40), z=(1.0, -14.0), y=-0.4, half_width=1.0):
    """The receding textured floor of the chapter's figures, the bound texture repeated ``repeats``
    times across and along it."""
    gl.glBegin(gl.GL_QUADS)
    for (s, t), (x, zz) in zip(((0, 0), (repeats[0], 0), (repeats[0], repeats[1]), (0, repeats[1])),
                               ((-half_width, z[0]), (half_width, z[0]), (half_width, z[1]), (-half_width, z[1]))):
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, y, zz)
    gl.glEnd()


def pixel_ortho():
    """Projection and modelview in the panel's pixels (origin bottom left); returns (width, height)."""
    x, y, w, h = gl.glGetIntegerv(gl.GL_VIEWPORT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, w, 0, h, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    return w, h


def lit_and_textured(texture, light=(0.4, 0.8, 1.0, 0.0)):
    """Depth test, one directional light with colour material in white, and ``texture`` bound and on:
    the state the two-part mapping demos draw their meshes in."""
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, light)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(1, 1, 1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, texture)
    gl.glEnable(gl.GL_TEXTURE_2D)
