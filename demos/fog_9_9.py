"""9.9 fog: the three fog modes (GL_LINEAR, GL_EXP with the chapter's density 0.5, GL_EXP2) and depth
cueing (linear fog to black) on a row of spheres going away."""
from glcompat.demos.framework import Demo
from glcompat import gl, glu

MODES = [("GL_LINEAR", None), ("GL_EXP", 0.5), ("GL_EXP2", 0.35), ("depth cueing", None)]


def setup(st):
    st["quadric"] = glu.gluNewQuadric()
    st["distance"] = 3.0


def draw(option, st):
    name, density = MODES[option]
    fog_color = (0.0, 0.0, 0.0, 1.0) if name == "depth cueing" else (0.6, 0.65, 0.7, 1.0)
    gl.glClearColor(*fog_color)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glEnable(gl.GL_FOG)
    gl.glFogfv(gl.GL_FOG_COLOR, fog_color)
    if density is None:
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
        gl.glFogf(gl.GL_FOG_START, 1.5)
        gl.glFogf(gl.GL_FOG_END, 9.0)
    else:
        gl.glFogi(gl.GL_FOG_MODE, getattr(gl, name))
        gl.glFogf(gl.GL_FOG_DENSITY, density)
    gl.glColor3f(0.9, 0.45, 0.2)
    for i in range(7):
        gl.glPushMatrix()
        gl.glTranslatef(0.5 * (i % 2) - 0.25, -0.2, 1.0 - 1.2 * i)
        glu.gluSphere(st["quadric"], 0.3, 24, 16)
        gl.glPopMatrix()


DEMO = Demo("9.9 fog", [name for name, _ in MODES], draw, setup)

if __name__ == "__main__":
    DEMO.run()
