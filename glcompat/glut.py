"""``glcompat.glut``: the GLUT calls classic programs use, with GLUT's constants.

Headless by default: glutCreateWindow makes an offscreen glcompat context of the window's size and
glutMainLoop runs a given number of frames (``configure(frames=..., out=...)``, or the environment
variables GLCOMPAT_FRAMES / GLCOMPAT_OUT), saving each as a PNG when asked, on a virtual clock of
60 frames a second so that runs repeat exactly.  With ``configure(window=True)`` (or
GLCOMPAT_WINDOW=1) windows are real, through glfw: a core-profile context glcompat draws into,
double buffered, with keyboard, mouse and resize events delivered to the callbacks.
"""
import os
import time
from pathlib import Path

from . import gl
from .glut_constants import *  # noqa: F401,F403
from . import glut_menus
from .glut_fonts import *  # noqa: F401,F403
from .glut_menus import *  # noqa: F401,F403
from .glut_shapes import *  # noqa: F401,F403
from .glut_constants import GLUT_DOUBLE, GLUT_DOWN, GLUT_UP, GLUT_VISIBLE
from .glut_queries import device_value, state_value


class _Options:
    def __init__(self):
        self.frames = int(os.environ.get("GLCOMPAT_FRAMES", "1"))
        self.out = os.environ.get("GLCOMPAT_OUT") or None
        self.window = os.environ.get("GLCOMPAT_WINDOW", "") not in ("", "0")
        self.seconds = None


options = _Options()


def configure(frames=None, out=None, window=None, seconds=None):
    """How glutMainLoop runs: ``frames`` to draw (headless), where to save them (``out``, a folder),
    real windows (``window=True``), or a time limit in ``seconds`` (windows)."""
    if frames is not None:
        options.frames = int(frames)
    if out is not None:
        options.out = str(out)
    if window is not None:
        options.window = bool(window)
    if seconds is not None:
        options.seconds = float(seconds)


class Window:
    def __init__(self, ident, title, size, position):
        import glcompat

        self.id, self.title = ident, title
        self.width, self.height = size
        self.x, self.y = position
        self.callbacks = {}
        self.redisplay = True
        self.handle = None
        self.frame_ms = 0.0
        self.double = bool(_state["mode"] & GLUT_DOUBLE)
        self.frames = 0                  # frames shown: swaps, or single-buffered display callbacks
        self.mode = _state["mode"]
        self.menus = {}                  # mouse button -> the menu attached to it
        self.open_menu = None            # a glut_menus.OpenMenu while one is up (real windows)
        self.full_screen = False
        if options.window:
            self.handle = _glfw_window(title, size, position)
            self.context = glcompat.create_context(self.width, self.height, backend="window",
                                                   loader=_GlfwLoader(self.handle), flip_y=True)
            _wire_events(self)
        else:   # drawn as Mesa draws a window's framebuffer (see create_context)
            self.context = glcompat.create_context(self.width, self.height, flip_y=True)
        self.shown = False

    def present(self):
        """glutSwapBuffers: the frame to the window (or saved, headless)."""
        if self.handle is not None:
            if self.open_menu is not None:
                self.open_menu.draw(self.width, self.height, MENU_FONT)
            self.context.present()
            import glfw
            glfw.swap_buffers(self.handle)
        self.shown_frame()

    def shown_frame(self):
        """One more frame shown: headless, saved as frame_NNNN.png in ``options.out`` (when set)
        unless the run already has all the frames it asked for."""
        if self.handle is None and options.out is not None and self.frames < options.frames:
            suffix = f"_w{self.id}" if len(_state["windows"]) > 1 else ""
            self.context.save(Path(options.out) / f"frame{suffix}_{self.frames:04d}.png")
        self.frames += 1


_state = {"mode": 0, "size": (300, 300), "position": (-1, -1), "windows": {}, "current": None,
          "leave": False, "timers": [], "idle": None, "start": None, "clock": 0.0, "next_id": 1,
          "menu_status": None}
MENU_FONT = GLUT_BITMAP_HELVETICA_18  # noqa: F405 (freeglut's menu font)


def _current():
    win = _state["windows"].get(_state["current"])
    if win is None:
        raise RuntimeError("no current GLUT window: call glutCreateWindow first")
    return win


# --- initialisation and windows -------------------------------------------------------------------

def glutInit(*args):
    _state["start"] = _state["start"] or time.perf_counter()
    return list(args[0]) if args and isinstance(args[0], (list, tuple)) else list(args)


def glutInitDisplayMode(mode):
    _state["mode"] = int(mode)


def glutInitWindowSize(width, height):
    _state["size"] = (int(width), int(height))


def glutInitWindowPosition(x, y):
    _state["position"] = (int(x), int(y))


def glutCreateWindow(title=b""):
    if _state["start"] is None:
        _state["start"] = time.perf_counter()
    ident = _state["next_id"]
    _state["next_id"] += 1
    title = title.decode() if isinstance(title, bytes) else str(title)
    _state["windows"][ident] = Window(ident, title, _state["size"], _state["position"])
    _state["current"] = ident
    return ident


def glutDestroyWindow(window):
    win = _state["windows"].pop(int(window), None)
    if win is not None:
        win.context.close()
        if win.handle is not None:
            import glfw
            glfw.destroy_window(win.handle)
    if _state["current"] == int(window):
        _state["current"] = None         # as in freeglut: no current window until glutSetWindow


def glutSetWindow(window):
    import glcompat

    if window not in _state["windows"]:
        raise ValueError(f"glutSetWindow: no window {window!r}: the windows are {sorted(_state['windows']) or 'none'}")
    _state["current"] = int(window)
    glcompat.make_current(_current().context)


def glutGetWindow():
    return _state["current"] or 0


def glutSetWindowTitle(title):
    win = _current()
    win.title = title.decode() if isinstance(title, bytes) else str(title)
    if win.handle is not None:
        import glfw
        glfw.set_window_title(win.handle, win.title)


def glutReshapeWindow(width, height):
    win = _current()
    _resize(win, int(width), int(height))
    if win.handle is not None:
        import glfw
        glfw.set_window_size(win.handle, win.width, win.height)


def glutFullScreen():
    win = _current()
    if win.handle is not None:
        import glfw
        monitor = glfw.get_primary_monitor()
        mode = glfw.get_video_mode(monitor)
        glfw.set_window_monitor(win.handle, monitor, 0, 0, mode.size.width, mode.size.height, mode.refresh_rate)
        win.full_screen = True
    else:  # headless: the "screen" is the window's own size
        pass


def _resize(win, width, height):
    win.width, win.height = max(width, 1), max(height, 1)
    win.context.resize(win.width, win.height)
    _reshape(win)


def _reshape(win):
    reshape = win.callbacks.get("reshape")
    if reshape is not None:
        reshape(win.width, win.height)
    else:
        gl.glViewport(0, 0, win.width, win.height)
    win.redisplay = True


# --- callbacks -------------------------------------------------------------------------------------

def _register(kind):
    def call(func):
        _current().callbacks[kind] = func
    call.__name__ = "glut" + kind[0].upper() + kind[1:] + "Func"
    return call


glutDisplayFunc = _register("display")
glutReshapeFunc = _register("reshape")
glutKeyboardFunc = _register("keyboard")
glutKeyboardUpFunc = _register("keyboardUp")
glutSpecialFunc = _register("special")
glutSpecialUpFunc = _register("specialUp")
glutMouseFunc = _register("mouse")
glutMotionFunc = _register("motion")
glutPassiveMotionFunc = _register("passiveMotion")
glutVisibilityFunc = _register("visibility")
glutEntryFunc = _register("entry")


def glutIdleFunc(func):
    _state["idle"] = func


def glutTimerFunc(msecs, func, value):
    _state["timers"].append((_now() + int(msecs) / 1000.0, func, value))


def glutPostRedisplay():
    _current().redisplay = True


def glutPostWindowRedisplay(window):
    if window not in _state["windows"]:
        raise ValueError(f"glutPostWindowRedisplay: no window {window!r}: the windows are {sorted(_state['windows'])}")
    _state["windows"][window].redisplay = True


def glutMenuStatusFunc(func):
    """func(status, x, y) when a menu opens (GLUT_MENU_IN_USE) and closes (GLUT_MENU_NOT_IN_USE)."""
    _state["menu_status"] = func


def glutMenuStateFunc(func):
    """GLUT 2's form of glutMenuStatusFunc: func(state) without the pointer position."""
    _state["menu_status"] = None if func is None else (lambda status, x, y: func(status))


def glutSwapBuffers():
    gl.glFlush()
    _current().present()


def glutLeaveMainLoop():
    _state["leave"] = True


def _now():
    """Seconds since glutInit: the virtual clock headless (1/60 s a frame), the real one in windows."""
    if options.window:
        return time.perf_counter() - (_state["start"] or time.perf_counter())
    return _state["clock"]


def glutGet(what):
    """GLUT's state: the current window's, the initial settings, the current menu's entries, the
    time (see glut_queries for the values and where they differ from a desktop's)."""
    return state_value(what, _state, _state["windows"].get(_state["current"]), _now())


def glutDeviceGet(what):
    return device_value(what)


def glutCreateMenu(callback):
    """A new menu (current from now on); as in freeglut, a menu takes a window id for its own window."""
    ident = glut_menus.glutCreateMenu(callback)
    _state["next_id"] += 1
    return ident


def _button(name, button):
    if button not in (GLUT_LEFT_BUTTON, GLUT_MIDDLE_BUTTON, GLUT_RIGHT_BUTTON):  # noqa: F405
        raise ValueError(f"{name}: button must be GLUT_LEFT_BUTTON, GLUT_MIDDLE_BUTTON or GLUT_RIGHT_BUTTON, "
                         f"got {button!r}")
    return button


def _menu_status(status, x, y):
    if _state["menu_status"] is not None:
        _state["menu_status"](status, x, y)


def glutAttachMenu(button):
    _current().menus[_button("glutAttachMenu", button)] = glut_menus.current().id


def glutDetachMenu(button):
    _current().menus.pop(_button("glutDetachMenu", button), None)


def menu_mouse(win, button, down, x, y):
    """A mouse button in a real window: it opens the menu attached to it (the press goes to no mouse
    callback, as in GLUT), and its release picks the entry under the pointer, calling the menu's
    callback with the window and the menu current.  True when the menu took the event."""
    if down and win.open_menu is None and win.menus.get(button) in glut_menus._state["menus"]:
        from .glut_fonts import glutBitmapLength

        top = glut_menus.menu(win.menus[button])
        win.open_menu = glut_menus.OpenMenu(top, x, y, lambda text: glutBitmapLength(MENU_FONT, text))
        win.redisplay = True
        _menu_status(GLUT_MENU_IN_USE, x, y)  # noqa: F405
        return True
    if down or win.open_menu is None:
        return False
    picked, win.open_menu = win.open_menu.release(x, y), None
    win.redisplay = True
    _menu_status(GLUT_MENU_NOT_IN_USE, x, y)  # noqa: F405
    if picked is not None:
        menu, value = picked
        glutSetWindow(win.id)
        glut_menus.glutSetMenu(menu.id)
        menu.callback(value)
    return True


# --- the main loop -----------------------------------------------------------------------------------

def _frame(windows):
    now = _now()
    due = [t for t in _state["timers"] if t[0] <= now]
    _state["timers"] = [t for t in _state["timers"] if t[0] > now]
    for _, func, value in sorted(due, key=lambda t: t[0]):
        func(value)
    for win in windows:
        glutSetWindow(win.id)
        if not win.shown:
            win.shown = True
            _reshape(win)
            visibility = win.callbacks.get("visibility")
            if visibility is not None:
                visibility(GLUT_VISIBLE)
        if win.redisplay and "display" in win.callbacks:
            win.redisplay = False
            t = time.perf_counter()
            win.callbacks["display"]()
            win.frame_ms = (time.perf_counter() - t) * 1000
            if not win.double and win.id in _state["windows"]:
                win.shown_frame()        # a single-buffered window shows what its display drew
    if _state["idle"] is not None:
        _state["idle"]()


def _pending():
    """Whether the loop has anything left to do: a redisplay, an idle function or a timer."""
    return (_state["idle"] is not None or bool(_state["timers"])
            or any(win.redisplay and "display" in win.callbacks for win in _state["windows"].values()))


def _frames_left():
    shown = [win.frames for win in _state["windows"].values() if "display" in win.callbacks]
    return bool(shown) and min(shown) < options.frames


def glutMainLoop():
    """Headless: run until every window has shown ``options.frames`` frames -- frame i is the image
    at its i-th glutSwapBuffers (for a GLUT_SINGLE window, at the end of its i-th display callback),
    saved to ``options.out`` -- or until nothing is left to do (no redisplay, idle function or timer
    pending: a static program shows its one frame).  With windows, run until they close,
    glutLeaveMainLoop is called or ``options.seconds`` pass.  Headless time is virtual: 1/60 s an
    iteration of the loop, so that runs repeat exactly."""
    _state["leave"] = False
    if any(win.handle is not None for win in _state["windows"].values()):
        return _window_loop()
    if options.out is not None:
        Path(options.out).mkdir(parents=True, exist_ok=True)
    idle_iterations = 0
    while _state["windows"] and not _state["leave"] and _frames_left() and idle_iterations < MAX_IDLE_ITERATIONS:
        if not _pending() and all(win.shown for win in _state["windows"].values()):
            break
        before = sum(win.frames for win in _state["windows"].values())
        _frame(list(_state["windows"].values()))
        _state["clock"] += 1.0 / 60.0
        idle_iterations = 0 if sum(win.frames for win in _state["windows"].values()) > before else idle_iterations + 1


MAX_IDLE_ITERATIONS = 60 * 60 * 10   # ten minutes of virtual time without a frame: the program shows none


def _window_loop():
    import glfw

    start = time.perf_counter()
    while _state["windows"] and not _state["leave"]:
        glfw.poll_events()
        for win in list(_state["windows"].values()):
            if win.handle is not None and glfw.window_should_close(win.handle):
                glutDestroyWindow(win.id)
        _frame(list(_state["windows"].values()))
        if options.seconds is not None and time.perf_counter() - start > options.seconds:
            break


def reset():
    """Forget every window and callback (between programs run in one process)."""
    for ident in list(_state["windows"]):
        glutDestroyWindow(ident)
    _state.update({"mode": 0, "size": (300, 300), "position": (-1, -1), "current": None, "leave": False,
                   "timers": [], "idle": None, "start": None, "clock": 0.0, "next_id": 1, "menu_status": None})
    glut_menus.reset()


# --- real windows (glfw) ---------------------------------------------------------------------------

def _glfw_window(title, size, position):
    import glfw

    if not glfw.init():
        raise RuntimeError("glfw could not start: is there a display (DISPLAY, or Xvfb)?")
    glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
    glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
    glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
    handle = glfw.create_window(size[0], size[1], title, None, None)
    if not handle:
        raise RuntimeError("glfw could not open a 3.3 core-profile window")
    if position[0] >= 0:
        glfw.set_window_pos(handle, *position)
    glfw.make_context_current(handle)
    return handle


class _GlfwLoader:
    """The moderngl loader of a glfw window's context."""

    def __init__(self, handle):
        import glfw

        self.handle = handle
        self._glfw = glfw

    def load_opengl_function(self, name):
        return self._glfw.get_proc_address(name) or 0

    def __enter__(self):
        self._glfw.make_context_current(self.handle)

    def __exit__(self, *exc):
        return None

    def release_current(self):
        self._glfw.make_context_current(None)

    def release(self):
        return None

    def current_native(self):
        import ctypes
        current = self._glfw.get_current_context()
        return ctypes.cast(current, ctypes.c_void_p).value if current else None


def _wire_events(win):
    import glfw

    def special_or_key(key):
        mapping = {glfw.KEY_LEFT: GLUT_KEY_LEFT, glfw.KEY_RIGHT: GLUT_KEY_RIGHT, glfw.KEY_UP: GLUT_KEY_UP,  # noqa: F405
                   glfw.KEY_DOWN: GLUT_KEY_DOWN, glfw.KEY_PAGE_UP: GLUT_KEY_PAGE_UP,  # noqa: F405
                   glfw.KEY_PAGE_DOWN: GLUT_KEY_PAGE_DOWN, glfw.KEY_HOME: GLUT_KEY_HOME,  # noqa: F405
                   glfw.KEY_END: GLUT_KEY_END, glfw.KEY_INSERT: GLUT_KEY_INSERT}  # noqa: F405
        mapping.update({glfw.KEY_F1 + i: GLUT_KEY_F1 + i for i in range(12)})  # noqa: F405
        return mapping.get(key)

    def on_key(handle, key, scancode, action, mods):
        x, y = (int(v) for v in glfw.get_cursor_pos(handle))
        special = special_or_key(key)
        if action not in (glfw.PRESS, glfw.REPEAT):
            return
        if special is not None and "special" in win.callbacks:
            win.callbacks["special"](special, x, y)
        elif key == glfw.KEY_ESCAPE and "keyboard" in win.callbacks:
            win.callbacks["keyboard"](b"\x1b", x, y)
        elif key in (glfw.KEY_ENTER, glfw.KEY_TAB, glfw.KEY_BACKSPACE) and "keyboard" in win.callbacks:
            win.callbacks["keyboard"]({glfw.KEY_ENTER: b"\r", glfw.KEY_TAB: b"\t", glfw.KEY_BACKSPACE: b"\b"}[key], x, y)

    def on_char(handle, codepoint):
        if "keyboard" in win.callbacks:
            x, y = (int(v) for v in glfw.get_cursor_pos(handle))
            win.callbacks["keyboard"](chr(codepoint).encode("utf-8", "replace"), x, y)

    def on_mouse(handle, button, action, mods):
        x, y = (int(v) for v in glfw.get_cursor_pos(handle))
        glut_button = {glfw.MOUSE_BUTTON_LEFT: 0, glfw.MOUSE_BUTTON_MIDDLE: 1, glfw.MOUSE_BUTTON_RIGHT: 2}.get(button, button)
        if menu_mouse(win, glut_button, action == glfw.PRESS, x, y):
            return
        if "mouse" in win.callbacks:
            win.callbacks["mouse"](glut_button, GLUT_DOWN if action == glfw.PRESS else GLUT_UP, x, y)

    def on_motion(handle, x, y):
        if win.open_menu is not None:
            win.open_menu.motion(int(x), int(y))
            win.redisplay = True
            return
        pressed = any(glfw.get_mouse_button(handle, b) == glfw.PRESS for b in range(3))
        func = win.callbacks.get("motion" if pressed else "passiveMotion")
        if func is not None:
            func(int(x), int(y))

    def on_resize(handle, width, height):
        glutSetWindow(win.id)
        _resize(win, width, height)

    glfw.set_key_callback(win.handle, on_key)
    glfw.set_char_callback(win.handle, on_char)
    glfw.set_mouse_button_callback(win.handle, on_mouse)
    glfw.set_cursor_pos_callback(win.handle, on_motion)
    glfw.set_framebuffer_size_callback(win.handle, on_resize)
