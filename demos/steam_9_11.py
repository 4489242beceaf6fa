"""9.11 steam rising from a cup: a turbulent plume (glcompat.techniques.gas.Steam) above a lit
fixed-function cup, animated with time as the fourth dimension -- the noise rises through the plume's
shape -- and ray marched into the frame with self-shadowing (9.10).  Keys: t / T optical depth,
s / S step size, h shadows."""
from glcompat import gl, glu
from glcompat.demos.framework import Demo
from glcompat.demos.gases import KEYS, cup, defaults, draw_gas, lit
from glcompat.techniques.gas import Steam

BOX = ((-0.8, -0.45, -0.8), (0.8, 1.6, 0.8))   # the steam's solid space above the cup's rim


def setup(st):
    defaults(st)
    st["quadric"] = glu.gluNewQuadric()
    st["distance"] = 5.0


def draw(option, st):
    lit()
    cup(st["quadric"])
    gl.glDisable(gl.GL_LIGHTING)
    steam = Steam(base=(0.5, 0.02, 0.5), radius=0.22, time=st["time"], exponent=2.5 if option else 3.0)
    draw_gas(st, steam, BOX)


DEMO = Demo("9.11 steam from a cup", ["steam (exponent 3)", "denser steam (exponent 2.5)"], draw, setup, keys=KEYS)

if __name__ == "__main__":
    DEMO.run()
