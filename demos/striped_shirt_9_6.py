"""Exercise 9.6, the striped shirt: stripes 1.1 pixels apart drifting right by a quarter pixel a
frame.  Sampled at pixel centres (GL_NEAREST, and GL_LINEAR, which filters only magnification) they
show broad false stripes 11 pixels apart running left ten times as fast; the mipmap chain averages
them away.  glcompat.techniques.temporal.striped_shirt measures it."""
from glcompat.demos.framework import Demo, pixel_ortho
from glcompat import gl
from glcompat.techniques.temporal import FILTERS, draw_stripes, stripe_texture

PERIOD, VELOCITY = 1.1, 0.25


def setup(st):
    st["textures"] = [stripe_texture(name) for name in FILTERS]


def draw(option, st):
    w, h = pixel_ortho()
    gl.glBindTexture(gl.GL_TEXTURE_2D, st["textures"][option])
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    draw_stripes(VELOCITY * round(st["time"] * 30), PERIOD, w, h)


DEMO = Demo("Exercise 9.6 striped shirt", [f"{name}: {gl_name}" for name, gl_name in FILTERS.items()], draw, setup)

if __name__ == "__main__":
    DEMO.run()
