"""What the volume demos share: the marcher's settings in the demo's state, the keys that change
them (t / T: optical depth up / down, s / S: finer / coarser steps, h: shadows none -> table -> rays),
and a lit fixed-function cup for the steam to rise from."""
from glcompat import gl, glu
from glcompat.techniques.volume import Light, draw_volume

SHADOWS = ("none", "table", "rays")
LIGHT = Light((0.5, 1.0, 0.6, 0.0), 25.0)       # in the gas box's coordinates, like the GL light below


def defaults(st, tau=4.0, step=0.04, shadows="table"):
    st.setdefault("tau", tau)
    st.setdefault("step", step)
    st.setdefault("shadows", shadows)


def _scale(name, factor):
    def change(st):
        st[name] *= factor
        print(f"{name} = {st[name]:.3g}")
    return change


def _next_shadows(st):
    st["shadows"] = SHADOWS[(SHADOWS.index(st["shadows"]) + 1) % len(SHADOWS)]
    print(f"shadows = {st['shadows']}")


KEYS = {b"t": _scale("tau", 1.5), b"T": _scale("tau", 1 / 1.5), b"s": _scale("step", 1 / 1.5),
        b"S": _scale("step", 1.5), b"h": _next_shadows}


def draw_gas(st, density, bounds, color=(0.95, 0.95, 1.0), shadows=None, **kw):
    """draw_volume with the state's tau, step and shadows (or ``shadows``), one light and ambient light."""
    draw_volume(density, bounds=bounds, tau=st["tau"], step=st["step"], shadows=shadows or st["shadows"],
                lights=[LIGHT], phase=("hg", 0.3), ambient=1.2, color=color, **kw)


def lit(position=(0.5, 1.0, 0.6, 0.0)):
    """Fixed-function lighting with one light where the gas's light is."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, position)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glEnable(gl.GL_DEPTH_TEST)


def cup(quadric, y=-1.0, radius=0.45, height=0.55):
    """A lit cup (GLU cylinder and disk) standing on y, open at the top."""
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.8, 0.35, 0.2, 1.0))
    gl.glPushMatrix()
    gl.glTranslatef(0.0, y, 0.0)
    gl.glRotatef(-90.0, 1.0, 0.0, 0.0)
    glu.gluCylinder(quadric, radius * 0.8, radius, height, 32, 4)
    glu.gluDisk(quadric, 0.0, radius * 0.8, 32, 1)
    gl.glPopMatrix()
