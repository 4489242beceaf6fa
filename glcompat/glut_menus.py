"""GLUT's pop-up menus: the menu state GLUT keeps (menus by id, the current menu, entries and
submenus, item numbers from 1), and a menu open in a real window -- drawn over the frame through the
GL layer at glutSwapBuffers, its entries picked with the mouse, submenus opening beside their entry.

Headless, menus are state only: they exist, number their items and answer glutGet, but no mouse opens
them.  Attaching a menu to a button is the window's business (glcompat.glut).
"""
from dataclasses import dataclass, field

from . import gl

ENTRY_HEIGHT = 22          # pixels an entry takes (freeglut: its menu font, 18 pixels, and a border)
_PAD = 8


@dataclass
class Entry:
    label: str
    value: int                  # the callback's value, or the submenu's id
    submenu: bool = False


@dataclass
class Menu:
    id: int
    callback: object
    entries: list = field(default_factory=list)


_state = {"menus": {}, "current": 0, "next_id": 1}


def reset():
    _state.update({"menus": {}, "current": 0, "next_id": 1})


def menu(ident):
    """The menu with id ``ident`` (ValueError naming the ids there are)."""
    found = _state["menus"].get(ident) if isinstance(ident, int) else None
    if found is None:
        raise ValueError(f"no GLUT menu {ident!r}: the menus are {sorted(_state['menus']) or 'none'}")
    return found


def current():
    if not _state["current"]:
        raise RuntimeError("no current GLUT menu: call glutCreateMenu (or glutSetMenu) first")
    return _state["menus"][_state["current"]]


def _label(name, label):
    if isinstance(label, bytes):
        return label.decode("latin-1")
    if not isinstance(label, str):
        raise ValueError(f"{name}: label must be str or bytes, got {label!r}")
    return label


def _value(name, value):
    if isinstance(value, bool) or not isinstance(value, int):
        raise ValueError(f"{name}: value must be an int, got {value!r}")
    return value


def _item(name, item):
    entries = current().entries
    if isinstance(item, bool) or not isinstance(item, int) or not 1 <= item <= len(entries):
        raise ValueError(f"{name}: item must be 1..{len(entries)} (the current menu's entries), got {item!r}")
    return item - 1


def glutCreateMenu(callback):
    if not callable(callback):
        raise ValueError(f"glutCreateMenu: callback must be callable, got {callback!r}")
    ident = _state["next_id"]
    _state["next_id"] += 1
    _state["menus"][ident] = Menu(ident, callback)
    _state["current"] = ident
    return ident


def glutDestroyMenu(ident):
    menu(ident)
    del _state["menus"][ident]
    if _state["current"] == ident:
        _state["current"] = 0


def glutGetMenu():
    return _state["current"]


def glutSetMenu(ident):
    _state["current"] = menu(ident).id


def glutAddMenuEntry(label, value):
    current().entries.append(Entry(_label("glutAddMenuEntry", label), _value("glutAddMenuEntry", value)))


def glutAddSubMenu(label, submenu):
    current().entries.append(Entry(_label("glutAddSubMenu", label), menu(submenu).id, True))


def glutChangeToMenuEntry(item, label, value):
    i = _item("glutChangeToMenuEntry", item)
    current().entries[i] = Entry(_label("glutChangeToMenuEntry", label), _value("glutChangeToMenuEntry", value))


def glutChangeToSubMenu(item, label, submenu):
    i = _item("glutChangeToSubMenu", item)
    current().entries[i] = Entry(_label("glutChangeToSubMenu", label), menu(submenu).id, True)


def glutRemoveMenuItem(item):
    del current().entries[_item("glutRemoveMenuItem", item)]


def item_count():
    """glutGet(GLUT_MENU_NUM_ITEMS): the current menu's entries, 0 without one."""
    return len(_state["menus"][_state["current"]].entries) if _state["current"] else 0


# --- a menu open in a window ---------------------------------------------------------------------------

class OpenMenu:
    """A menu popped up at (x, y) (window pixels, top left origin): a column of levels, the top menu
    and each submenu opened from it, and the entry under the pointer."""

    def __init__(self, top, x, y, text_width):
        self.text_width = text_width          # label -> pixels
        self.levels = [(top, x, y)]
        self.hover = None                     # (level, index)

    def _width(self, m):
        return max([self.text_width(e.label + (" >" if e.submenu else "")) for e in m.entries] + [40]) + 2 * _PAD

    def hit(self, x, y):
        """(level, index) of the entry at (x, y), or None."""
        for level in range(len(self.levels) - 1, -1, -1):
            m, left, top = self.levels[level]
            index = (y - top) // ENTRY_HEIGHT
            if left <= x < left + self._width(m) and 0 <= index < len(m.entries) and y >= top:
                return level, index
        return None

    def motion(self, x, y):
        """The pointer moved: highlight its entry, open the submenu under it, close deeper levels."""
        self.hover = self.hit(x, y)
        if self.hover is None:
            return
        level, index = self.hover
        m, left, top = self.levels[level]
        del self.levels[level + 1:]
        entry = m.entries[index]
        if entry.submenu and entry.value in _state["menus"]:
            self.levels.append((_state["menus"][entry.value], left + self._width(m), top + index * ENTRY_HEIGHT))

    def release(self, x, y):
        """The button came up at (x, y): (menu, value) of the entry picked, or None."""
        self.motion(x, y)
        if self.hover is None:
            return None
        level, index = self.hover
        m = self.levels[level][0]
        entry = m.entries[index]
        return None if entry.submenu else (m, entry.value)

    def draw(self, width, height, font):
        """Over the frame: each level's box and labels, the hovered entry highlighted."""
        from .glut_fonts import glutBitmapString

        gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
        for cap in (gl.GL_DEPTH_TEST, gl.GL_LIGHTING, gl.GL_TEXTURE_2D, gl.GL_BLEND, gl.GL_FOG, gl.GL_CULL_FACE):
            gl.glDisable(cap)
        gl.glViewport(0, 0, width, height)
        for mode in (gl.GL_PROJECTION, gl.GL_MODELVIEW):
            gl.glMatrixMode(mode)
            gl.glPushMatrix()
            gl.glLoadIdentity()
        gl.glOrtho(0, width, height, 0, -1, 1)          # window pixels, y down as the mouse gives them
        for level, (m, left, top) in enumerate(self.levels):
            right = left + self._width(m)
            gl.glColor3f(0.85, 0.85, 0.85)
            gl.glRecti(left, top, right, top + ENTRY_HEIGHT * len(m.entries))
            for index, entry in enumerate(m.entries):
                y = top + index * ENTRY_HEIGHT
                if self.hover == (level, index):
                    gl.glColor3f(0.25, 0.4, 0.8)
                    gl.glRecti(left, y, right, y + ENTRY_HEIGHT)
                gl.glColor3f(*((1.0, 1.0, 1.0) if self.hover == (level, index) else (0.0, 0.0, 0.0)))
                gl.glRasterPos2i(left + _PAD, y + ENTRY_HEIGHT - 6)
                glutBitmapString(font, entry.label + (" >" if entry.submenu else ""))
        gl.glPopMatrix()
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glPopMatrix()
        gl.glPopAttrib()


__all__ = sorted(name for name in dir() if name.startswith("glut"))
