"""9.13 vapor trails: a jet on a curved path leaves a trail from each wingtip: white billboards
modulated by an alpha-only texture, one every few centimetres flown (the same trail at any frame
rate), enlarging and fading with age; seen in clear air and in haze."""
import math

import numpy as np

from glcompat.demos.framework import Demo
from glcompat import gl, glu
from glcompat.techniques.billboards import vapor_trail
from glcompat.techniques.particles import Keyframes, ParticleSystem, over_life
from glcompat.techniques.puffs import puff_texture, radial_puff

OPTIONS = ["clear air", "in haze"]
LIFETIME = 3.5
WINGSPAN = 0.32
HAZE = (0.62, 0.7, 0.8, 1.0)
SKY = (0.3, 0.5, 0.78, 1.0)


def flight(t):
    """The jet's path: a climbing, banking figure of eight."""
    return np.array([1.5 * math.sin(0.8 * t), 0.3 * math.sin(1.6 * t), 1.3 * math.sin(1.6 * t)])


def heading(t, dt=1e-3):
    d = flight(t + dt) - flight(t - dt)
    return d / np.linalg.norm(d)


def wingtip(side):
    """The path of one wingtip: WINGSPAN / 2 to the side of the flight path, level."""
    def tip(t):
        forward = heading(t)
        span = np.cross(forward, (0.0, 1.0, 0.0))
        return flight(t) + side * 0.5 * WINGSPAN * span / np.linalg.norm(span)
    return tip


def setup(st):
    st["style"] = vapor_trail(puff_texture(radial_puff(32, falloff=2.0, alpha_only=True)), opacity=0.85)
    trail = ParticleSystem(4096, LIFETIME, wind=(0.15, 0, 0), drag=0.6, spin=0.5, seed=7)
    trail.size = Keyframes([0, LIFETIME], [0.06, 0.5])
    trail.opacity = over_life(lambda f: (1 - f) ** 2)
    for side in (-1, 1):
        trail.emit(path=wingtip(side), spacing=0.04, spread=0.02, start=-LIFETIME)
    st["trail"] = trail
    st["quadric"] = glu.gluNewQuadric()
    st["distance"] = 6.0
    st["pitch"] = 35.0


def _jet(t, quadric):
    """A cone along the heading, lit."""
    forward = heading(t)
    axis = np.cross((0.0, 0.0, 1.0), forward)
    angle = math.degrees(math.acos(float(np.clip(forward[2], -1, 1))))
    gl.glPushMatrix()
    gl.glTranslatef(*flight(t))
    if np.linalg.norm(axis) > 1e-9:
        gl.glRotatef(angle, *axis)
    gl.glTranslatef(0, 0, -0.2)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.75, 0.78, 0.85)
    glu.gluCylinder(quadric, 0.06, 0.0, 0.4, 12, 1)
    gl.glScalef(1.0, 0.12, 0.35)
    glu.gluSphere(quadric, WINGSPAN / 2, 12, 6)        # the wings, a flattened sphere
    gl.glDisable(gl.GL_LIGHTING)
    gl.glPopMatrix()


def draw(option, st):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glClearColor(*(HAZE if option == 1 else SKY))
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    if option == 1:
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
        gl.glFogf(gl.GL_FOG_START, 4.0)
        gl.glFogf(gl.GL_FOG_END, 11.0)
        gl.glFogfv(gl.GL_FOG_COLOR, HAZE)
    _jet(st["time"], st["quadric"])
    st["trail"].advance(st["time"])
    st["style"].draw(st["trail"])


DEMO = Demo("9.13 a jet's vapor trails", OPTIONS, draw, setup)

if __name__ == "__main__":
    DEMO.run()
