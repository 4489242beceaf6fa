"""GLUT's menus, windows and queries.  A start-up program's glutGet / glutDeviceGet answers, window
and menu ids are compared with freeglut's own (the same program on PyOpenGL + freeglut in Xvfb);
the menu state and the picking of an open menu are checked headless."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import glcompat
from glcompat import gl, glut
from test_classic_programs import display  # noqa: F401  (the Xvfb fixture)

PROGRAM = Path(__file__).parent / "programs" / "startup" / "state_queries.py"   # not a frame program


def _stdout(command, env=None):
    proc = subprocess.run(command, capture_output=True, text=True, timeout=60, cwd=PROGRAM.parent, env=env)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout.splitlines()


def test_queries_and_ids_match_freeglut(display):  # noqa: F811
    env = {k: v for k, v in os.environ.items() if k not in ("PYOPENGL_PLATFORM", "EGL_PLATFORM")}
    expected = _stdout([sys.executable, str(PROGRAM)], {**env, "DISPLAY": display})
    got = _stdout([sys.executable, "-m", "glcompat", "run", str(PROGRAM)])
    assert len(got) == 8 and got == expected


@pytest.fixture
def headless():
    glut.reset()
    glut.configure(frames=1, window=False)
    glut.glutInit()
    glut.glutInitWindowSize(96, 96)
    yield glut
    glut.reset()


def _menus(g, picked):
    top = g.glutCreateMenu(lambda v: picked.append(("top", v, g.glutGetWindow(), g.glutGetMenu())))
    g.glutAddMenuEntry("red", 1)
    g.glutAddMenuEntry(b"green", 2)
    sub = g.glutCreateMenu(lambda v: picked.append(("sub", v, g.glutGetWindow(), g.glutGetMenu())))
    g.glutAddMenuEntry("small", 10)
    g.glutAddMenuEntry("large", 11)
    g.glutSetMenu(top)
    g.glutAddSubMenu("size", sub)
    return top, sub


def test_menu_state(headless):
    g = headless
    g.glutCreateWindow(b"w")
    assert g.glutGetMenu() == 0 and g.glutGet(g.GLUT_MENU_NUM_ITEMS) == 0
    top, sub = _menus(g, [])
    assert (top, sub, g.glutGetMenu(), g.glutGet(g.GLUT_MENU_NUM_ITEMS)) == (1, 2, 1, 3)
    g.glutChangeToMenuEntry(1, "blue", 3)
    g.glutRemoveMenuItem(2)
    assert [(e.label, e.value, e.submenu) for e in glut.glut_menus.current().entries] == \
        [("blue", 3, False), ("size", sub, True)]
    g.glutChangeToSubMenu(1, "again", sub)
    g.glutAttachMenu(g.GLUT_RIGHT_BUTTON)
    assert glut._current().menus == {g.GLUT_RIGHT_BUTTON: top}
    g.glutDetachMenu(g.GLUT_RIGHT_BUTTON)
    assert glut._current().menus == {}
    g.glutDestroyMenu(top)
    assert g.glutGetMenu() == 0


@pytest.mark.parametrize("call,error,message", [
    (lambda g: g.glutAddMenuEntry("x", 1), RuntimeError, "no current GLUT menu"),
    (lambda g: g.glutSetMenu(7), ValueError, "no GLUT menu 7: the menus are none"),
    (lambda g: (g.glutCreateMenu(print), g.glutRemoveMenuItem(1)), ValueError, r"item must be 1..0 .* got 1"),
    (lambda g: (g.glutCreateMenu(print), g.glutAddMenuEntry("x", "1")), ValueError, "value must be an int"),
    (lambda g: g.glutCreateMenu(5), ValueError, "callback must be callable"),
    (lambda g: (g.glutCreateMenu(print), g.glutAttachMenu(7)), ValueError, "button must be GLUT_LEFT_BUTTON"),
    (lambda g: g.glutSetWindow(9), ValueError, r"no window 9: the windows are \[1\]"),
    (lambda g: g.glutPostWindowRedisplay(9), ValueError, r"no window 9"),
    (lambda g: g.glutGet(12345), ValueError, "12345 is not a state glutGet answers"),
    (lambda g: g.glutDeviceGet(12345), ValueError, "12345 is not a device query"),
])
def test_bad_calls_say_what_is_wrong(headless, call, error, message):
    headless.glutCreateWindow(b"w")
    with pytest.raises(error, match=message):
        call(headless)


def test_an_open_menu_picks_entries_and_submenus(headless):
    """What the glfw mouse callbacks feed a real window's menu: the attached button opens it, the
    release over an entry calls its menu's callback with that window and menu current."""
    g = headless
    picked, status = [], []
    g.glutMenuStatusFunc(lambda s, x, y: status.append((s, x, y)))
    g.glutCreateWindow(b"one")
    window = g.glutCreateWindow(b"two")
    top, sub = _menus(g, picked)
    g.glutAttachMenu(g.GLUT_RIGHT_BUTTON)
    win = glut._current()
    g.glutSetWindow(1)
    assert not glut.menu_mouse(win, g.GLUT_LEFT_BUTTON, True, 10, 10)        # no menu on this button
    assert glut.menu_mouse(win, g.GLUT_RIGHT_BUTTON, True, 10, 10)
    assert glut.menu_mouse(win, g.GLUT_RIGHT_BUTTON, False, 20, 10 + 22 + 5)  # the second entry
    assert picked == [("top", 2, window, top)] and win.open_menu is None
    assert status == [(g.GLUT_MENU_IN_USE, 10, 10), (g.GLUT_MENU_NOT_IN_USE, 20, 37)]
    glut.menu_mouse(win, g.GLUT_RIGHT_BUTTON, True, 10, 10)
    opened = win.open_menu
    opened.motion(20, 10 + 2 * 22 + 5)                                         # over "size": the submenu
    assert len(opened.levels) == 2
    sub_left = opened.levels[1][1]
    glut.menu_mouse(win, g.GLUT_RIGHT_BUTTON, False, sub_left + 5, 10 + 3 * 22 + 5)   # its second entry
    assert picked[-1] == ("sub", 11, window, sub)
    glut.menu_mouse(win, g.GLUT_RIGHT_BUTTON, True, 10, 10)
    glut.menu_mouse(win, g.GLUT_RIGHT_BUTTON, False, 90, 90)                   # outside: nothing picked
    assert len(picked) == 2 and win.open_menu is None


@pytest.mark.skipif(__import__("ctypes.util").util.find_library("glut") is None, reason="freeglut is not installed")
def test_menu_overlay_draws_and_leaves_the_state(headless):
    g = headless
    g.glutCreateWindow(b"w")
    top, _ = _menus(g, [])
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_TEXTURE)
    opened = glut.glut_menus.OpenMenu(glut.glut_menus.menu(top), 5, 5, lambda t: 8 * len(t))
    opened.motion(10, 10)
    opened.draw(96, 96, glut.MENU_FONT)
    image = glcompat.current_context().read_pixels()
    assert (image[5:60, 5:40, :3] > 100).any() and not image[80:, 80:, :3].any()
    assert gl.glIsEnabled(gl.GL_DEPTH_TEST) and gl.glGetIntegerv(gl.GL_MATRIX_MODE) == gl.GL_TEXTURE
    assert np.allclose(gl.glGetFloatv(gl.GL_PROJECTION_MATRIX), np.eye(4))


def test_post_window_redisplay_marks_that_window(headless):
    g = headless
    first, second = g.glutCreateWindow(b"a"), g.glutCreateWindow(b"b")
    for win in glut._state["windows"].values():
        win.redisplay = False
    g.glutPostWindowRedisplay(first)
    assert [w.redisplay for w in glut._state["windows"].values()] == [True, False]
    assert g.glutGetWindow() == second
