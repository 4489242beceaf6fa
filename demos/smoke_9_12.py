"""9.12 smoke: a chimney in still air, in the wind, and in the wind seen through fog.  Puffs of a
luminance-alpha image rendered from the gas solid space grow, drift and fade; a particle system
(glcompat.techniques.particles) draws them as soft billboards, one vertex-array draw a frame, with
the scene's depth test and fog."""
from glcompat.demos.framework import Demo
from glcompat import gl, glut
from glcompat.techniques.billboards import smoke
from glcompat.techniques.particles import Keyframes, ParticleSystem, over_life
from glcompat.techniques.puffs import gas_puff, puff_texture

OPTIONS = ["still air", "wind", "wind, in fog"]
TOP = (0.0, 0.25, 0.0)          # the chimney's mouth
LIFETIME = 4.0
FOG = (0.55, 0.6, 0.68, 1.0)


def chimney_smoke(wind, seed):
    """Smoke from the chimney's mouth, already running for a lifetime at t = 0 (the emitter starts
    then), rising with buoyancy and carried by ``wind`` through drag."""
    s = ParticleSystem(512, LIFETIME, lifetime_jitter=0.2, wind=wind, drag=0.9, acceleration=(0, 0.25, 0),
                       spin=0.4, seed=seed)
    s.size = Keyframes([0, LIFETIME], [0.2, 1.3])
    s.opacity = over_life(lambda f: (1 - f) ** 1.5)
    s.emit(path=TOP, rate=14, velocity=(0, 0.5, 0), spread=0.12, start=-LIFETIME)
    return s


def setup(st):
    # soft: no hard line where the first puffs cut through the chimney's top
    st["style"] = smoke(puff_texture(gas_puff(size=40)), color=(0.62, 0.62, 0.66), opacity=0.75, soft=0.15)
    st["systems"] = [chimney_smoke((0, 0, 0), 1), chimney_smoke((1.1, 0, 0.2), 2), chimney_smoke((1.1, 0, 0.2), 3)]
    st["distance"] = 5.0
    st["pitch"] = 12.0


def _scene():
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.35, 0.45, 0.3)             # the ground
    gl.glNormal3f(0, 1, 0)
    gl.glBegin(gl.GL_QUADS)
    for x, z in ((-4, 4), (4, 4), (4, -4), (-4, -4)):
        gl.glVertex3f(x, -1.0, z)
    gl.glEnd()
    gl.glColor3f(0.55, 0.25, 0.2)             # the chimney: from the ground to TOP
    gl.glPushMatrix()
    gl.glTranslatef(0.0, -0.375, 0.0)
    gl.glScalef(0.3, 1.25, 0.3)
    glut.glutSolidCube(1.0)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_LIGHTING)


def draw(option, st):
    gl.glEnable(gl.GL_DEPTH_TEST)
    if option == 2:                            # the panel's sky is the fog
        gl.glClearColor(*FOG)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_EXP2)
        gl.glFogf(gl.GL_FOG_DENSITY, 0.22)
        gl.glFogfv(gl.GL_FOG_COLOR, FOG)
    gl.glTranslatef(-0.8 if option else 0.0, -0.3, 0.0)
    _scene()
    system = st["systems"][option]
    system.advance(st["time"])
    st["style"].draw(system)


DEMO = Demo("9.12 smoke from a chimney", OPTIONS, draw, setup)

if __name__ == "__main__":
    DEMO.run()
