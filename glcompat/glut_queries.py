"""glutGet and glutDeviceGet: the answers freeglut 3.x gives, from glcompat's GLUT state.

The window's buffers are what the display mode asked for at glutCreateWindow, at glcompat's sizes
(8 bits a colour channel, a 24-bit depth and an 8-bit stencil buffer; no accumulation buffer, no
multisampling); freeglut reports its X visual, which may hold more (a 32-bit depth buffer where 24
bits were asked, on Mesa's GLX).  Headless there is no screen: its size is 1920 x 1080 pixels at
96 dots an inch; the devices are a keyboard and a three-button mouse.
"""
from . import glut_menus
from .glut_constants import *  # noqa: F401,F403
from .glut_constants import (GLUT_ALPHA, GLUT_CURSOR_INHERIT, GLUT_DEPTH, GLUT_DOUBLE, GLUT_ELAPSED_TIME,
                             GLUT_HAS_KEYBOARD, GLUT_HAS_MOUSE, GLUT_INIT_DISPLAY_MODE, GLUT_INIT_STATE,
                             GLUT_INIT_WINDOW_HEIGHT, GLUT_INIT_WINDOW_WIDTH, GLUT_INIT_WINDOW_X, GLUT_INIT_WINDOW_Y,
                             GLUT_KEY_REPEAT_ON, GLUT_MENU_NUM_ITEMS, GLUT_NUM_MOUSE_BUTTONS, GLUT_SCREEN_HEIGHT,
                             GLUT_SCREEN_HEIGHT_MM, GLUT_SCREEN_WIDTH, GLUT_SCREEN_WIDTH_MM, GLUT_STENCIL)

SCREEN = (1920, 1080)
_MM_PER_PIXEL = 25.4 / 96

# GLUT_WINDOW_... that are 0 for every glcompat window: no parent or children, no colour map (RGBA
# only), no accumulation buffer, no multisampling, no stereo, no window-manager border headless.
_ZERO_WINDOW = ("GLUT_WINDOW_PARENT", "GLUT_WINDOW_NUM_CHILDREN", "GLUT_WINDOW_COLORMAP_SIZE",
                "GLUT_WINDOW_ACCUM_RED_SIZE", "GLUT_WINDOW_ACCUM_GREEN_SIZE", "GLUT_WINDOW_ACCUM_BLUE_SIZE",
                "GLUT_WINDOW_ACCUM_ALPHA_SIZE", "GLUT_WINDOW_NUM_SAMPLES", "GLUT_WINDOW_STEREO",
                "GLUT_WINDOW_BORDER_WIDTH", "GLUT_WINDOW_BORDER_HEIGHT", "GLUT_WINDOW_SRGB")
# glutDeviceGet names that are 0: no spaceball, dials, tablet or joystick, key repeat not ignored.
_ZERO_DEVICE = ("GLUT_HAS_SPACEBALL", "GLUT_HAS_DIAL_AND_BUTTON_BOX", "GLUT_HAS_TABLET", "GLUT_NUM_SPACEBALL_BUTTONS",
                "GLUT_NUM_BUTTON_BOX_BUTTONS", "GLUT_NUM_DIALS", "GLUT_NUM_TABLET_BUTTONS",
                "GLUT_DEVICE_IGNORE_KEY_REPEAT", "GLUT_HAS_JOYSTICK", "GLUT_OWNS_JOYSTICK", "GLUT_JOYSTICK_BUTTONS",
                "GLUT_JOYSTICK_AXES", "GLUT_JOYSTICK_POLL_RATE")


class _NoWindow:   # freeglut answers 0 for the window's state without a current window
    x = y = width = height = mode = full_screen = 0


def _window_values(win):
    mode = win.mode
    alpha = 8 if mode & GLUT_ALPHA else 0
    values = {f"GLUT_WINDOW_{k}": v for k, v in {
        "X": win.x, "Y": win.y, "WIDTH": win.width, "HEIGHT": win.height, "RED_SIZE": 8, "GREEN_SIZE": 8,
        "BLUE_SIZE": 8, "ALPHA_SIZE": alpha, "BUFFER_SIZE": 24 + alpha, "DEPTH_SIZE": 24 if mode & GLUT_DEPTH else 0,
        "STENCIL_SIZE": 8 if mode & GLUT_STENCIL else 0, "DOUBLEBUFFER": int(bool(mode & GLUT_DOUBLE)),
        "RGBA": 1, "CURSOR": GLUT_CURSOR_INHERIT}.items()}
    values["GLUT_FULL_SCREEN"] = int(win.full_screen)
    values.update(dict.fromkeys(_ZERO_WINDOW, 0))
    return {globals()[name]: v for name, v in values.items()}


def state_value(what, state, win, now):
    """glutGet(what) from glut's ``state``, the current window ``win`` (or None) and the time ``now``."""
    values = {
        GLUT_ELAPSED_TIME: int(now * 1000), GLUT_INIT_STATE: int(state["start"] is not None),
        GLUT_SCREEN_WIDTH: SCREEN[0], GLUT_SCREEN_HEIGHT: SCREEN[1],
        GLUT_SCREEN_WIDTH_MM: round(SCREEN[0] * _MM_PER_PIXEL), GLUT_SCREEN_HEIGHT_MM: round(SCREEN[1] * _MM_PER_PIXEL),
        GLUT_INIT_WINDOW_WIDTH: state["size"][0], GLUT_INIT_WINDOW_HEIGHT: state["size"][1],
        GLUT_INIT_WINDOW_X: state["position"][0], GLUT_INIT_WINDOW_Y: state["position"][1],
        GLUT_INIT_DISPLAY_MODE: state["mode"], GLUT_MENU_NUM_ITEMS: glut_menus.item_count(),
        GLUT_DISPLAY_MODE_POSSIBLE: 1,  # noqa: F405
    }
    values.update(_window_values(win) if win is not None else dict.fromkeys(_window_values(_NoWindow), 0))
    if what not in values:
        raise ValueError(f"glutGet: {what!r} is not a state glutGet answers")
    return values[what]


def device_value(what):
    values = {GLUT_HAS_KEYBOARD: 1, GLUT_HAS_MOUSE: 1, GLUT_NUM_MOUSE_BUTTONS: 3,
              GLUT_DEVICE_KEY_REPEAT: GLUT_KEY_REPEAT_ON}  # noqa: F405
    values.update({globals()[name]: 0 for name in _ZERO_DEVICE})
    if what not in values:
        raise ValueError(f"glutDeviceGet: {what!r} is not a device query glutDeviceGet answers")
    return values[what]
