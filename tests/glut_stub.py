"""A GLUT for the Mesa side of the GLUT-program tests: it records the callbacks and runs frames on
the same virtual clock as glcompat.glut's headless loop (60 frames a second), drawing with the real
PyOpenGL into the oracle's framebuffer."""
import types

from glcompat import glut_constants


def make(frames, size_hint):
    from OpenGL import GL

    st = {"callbacks": {}, "timers": [], "idle": None, "clock": 0.0, "redisplay": True, "size": size_hint}
    m = types.ModuleType("OpenGL.GLUT")
    for name in dir(glut_constants):
        if name.startswith("GLUT_"):
            setattr(m, name, getattr(glut_constants, name))

    def register(kind):
        return lambda func: st["callbacks"].__setitem__(kind, func)

    m.glutInit = lambda *a: list(a)
    m.glutInitDisplayMode = lambda mode: None
    m.glutInitWindowSize = lambda w, h: st.__setitem__("size", (w, h))
    m.glutInitWindowPosition = lambda x, y: None
    m.glutCreateWindow = lambda title=b"": 1
    for kind in ("display", "reshape", "keyboard", "special", "mouse", "motion", "visibility"):
        setattr(m, f"glut{kind[0].upper()}{kind[1:]}Func", register(kind))
    m.glutIdleFunc = lambda func: st.__setitem__("idle", func)
    m.glutTimerFunc = lambda ms, func, value: st["timers"].append((st["clock"] + ms / 1000.0, func, value))
    m.glutPostRedisplay = lambda: st.__setitem__("redisplay", True)
    m.glutSwapBuffers = lambda: GL.glFlush()
    m.glutGet = lambda what: int(st["clock"] * 1000) if what == glut_constants.GLUT_ELAPSED_TIME else 0

    def main_loop():
        for frame in range(frames):
            due = [t for t in st["timers"] if t[0] <= st["clock"]]
            st["timers"] = [t for t in st["timers"] if t[0] > st["clock"]]
            for _, func, value in sorted(due, key=lambda t: t[0]):
                func(value)
            if frame == 0:
                if "reshape" in st["callbacks"]:
                    st["callbacks"]["reshape"](*st["size"])
                else:
                    GL.glViewport(0, 0, *st["size"])
            if st["redisplay"] and "display" in st["callbacks"]:
                st["redisplay"] = False
                st["callbacks"]["display"]()
            if st["idle"]:
                st["idle"]()
            st["clock"] += 1.0 / 60.0
    m.glutMainLoop = main_loop
    return m


def render_on(mesa, program, frames, size):
    """The image Mesa draws into the oracle's framebuffer object after ``frames`` frames of the
    unchanged ``program`` run on this GLUT (top row first)."""
    import runpy
    import sys

    saved = sys.modules.get("OpenGL.GLUT")
    sys.modules["OpenGL.GLUT"] = make(frames, size)
    try:
        def scene(g, u):
            try:
                runpy.run_path(str(program), run_name="__main__")
            except SystemExit:
                pass
        return mesa.render(scene, *size)[0]
    finally:
        if saved is None:
            sys.modules.pop("OpenGL.GLUT", None)
        else:
            sys.modules["OpenGL.GLUT"] = saved
