# A classic program's start-up checks: glutGet and glutDeviceGet before and after windows and a menu
# are made, window ids as GLUT hands them out, glutSetWindow and glutDestroyWindow.  It prints what it
# finds (test_glut_menus compares the output on freeglut and on glcompat) and shows no frame.
import sys

from OpenGL.GLUT import *

STATE = ("GLUT_WINDOW_X GLUT_WINDOW_Y GLUT_WINDOW_WIDTH GLUT_WINDOW_HEIGHT GLUT_WINDOW_STENCIL_SIZE "
         "GLUT_WINDOW_RED_SIZE GLUT_WINDOW_GREEN_SIZE GLUT_WINDOW_BLUE_SIZE GLUT_WINDOW_ALPHA_SIZE "
         "GLUT_WINDOW_ACCUM_RED_SIZE GLUT_WINDOW_DOUBLEBUFFER GLUT_WINDOW_RGBA GLUT_WINDOW_PARENT "
         "GLUT_WINDOW_NUM_CHILDREN GLUT_WINDOW_COLORMAP_SIZE GLUT_WINDOW_NUM_SAMPLES GLUT_WINDOW_STEREO "
         "GLUT_WINDOW_CURSOR GLUT_MENU_NUM_ITEMS GLUT_DISPLAY_MODE_POSSIBLE GLUT_INIT_WINDOW_X GLUT_INIT_WINDOW_Y "
         "GLUT_INIT_WINDOW_WIDTH GLUT_INIT_WINDOW_HEIGHT GLUT_INIT_DISPLAY_MODE GLUT_INIT_STATE").split()
DEVICES = ("GLUT_HAS_KEYBOARD GLUT_HAS_MOUSE GLUT_HAS_SPACEBALL GLUT_HAS_DIAL_AND_BUTTON_BOX GLUT_HAS_TABLET "
           "GLUT_NUM_BUTTON_BOX_BUTTONS GLUT_NUM_DIALS GLUT_NUM_TABLET_BUTTONS GLUT_DEVICE_IGNORE_KEY_REPEAT "
           "GLUT_DEVICE_KEY_REPEAT GLUT_HAS_JOYSTICK").split()


def report(when):
    print(when, " ".join("%s=%d" % (name, glutGet(globals()[name])) for name in STATE))


def on_menu(value):
    pass


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL | GLUT_ALPHA)
glutInitWindowSize(120, 90)
glutInitWindowPosition(30, 40)
first = glutCreateWindow(b"first")
report("first")
menu = glutCreateMenu(on_menu)
glutAddMenuEntry(b"one", 1)
glutAddMenuEntry(b"two", 2)
sub = glutCreateMenu(on_menu)
glutAddMenuEntry(b"three", 3)
glutSetMenu(menu)
glutAddSubMenu(b"more", sub)
glutAttachMenu(GLUT_RIGHT_BUTTON)
report("menu")
print("devices", " ".join("%s=%d" % (name, glutDeviceGet(globals()[name])) for name in DEVICES))
glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE)
glutInitWindowSize(64, 48)
second = glutCreateWindow(b"second")
report("second")
print("ids", first, second, menu, sub, glutGetWindow(), glutGetMenu())
glutSetWindow(first)
print("set", glutGetWindow(), glutGet(GLUT_WINDOW_WIDTH))
glutDestroyWindow(first)
print("destroyed", glutGetWindow())
glutSetMenu(sub)
glutDestroyMenu(sub)
print("menu destroyed", glutGetMenu())
