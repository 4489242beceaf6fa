"""Exercise 9.4: environment mapping versus ray tracing.  A mirror sphere beside three matte spheres
over a checkered floor: sphere-mapped and cube-mapped by GL (maps traced in float64 from the mirror's
centre), ray traced per pixel in float64, and where the two differ -- the parallax an environment
map cannot have, strongest for the floor and the nearby red sphere."""
import numpy as np

from glcompat.demos.framework import Demo, upload, z_up
from glcompat import gl
from glcompat.techniques import envmap
from glcompat.techniques.lighting import GLScene

ENV = envmap.Environment.default()
MIRROR = ((0.0, 0.0, 0.0), 1.0)


def setup(st):
    st["cube"] = envmap.upload_cube_map(envmap.cube_map(ENV, MIRROR[0], 128))
    st["traced"] = {}
    st["distance"] = 5.0
    st["pitch"] = 12.0


def traced(st, which):
    """The float64 picture of this panel's view (cached: the view changes only when dragged)."""
    scene = GLScene.current()
    key = (which, scene.viewport, scene.modelview.tobytes())
    if key not in st["traced"]:
        w, h = scene.viewport[2:]
        truth, _ = envmap.ray_traced(ENV, MIRROR, scene, w, h)
        if which == "parallax":
            lookup, _ = envmap.lookup_reference(ENV, MIRROR, scene, w, h)
            truth = np.repeat(np.abs(truth - lookup).max(axis=2, keepdims=True), 3, axis=2) * 2
        background = truth.copy()
        if which == "background":
            background, _ = envmap.ray_traced(ENV, ((0.0, 0.0, 1e6), 1e-9), scene, w, h)   # no mirror
        st["traced"][key] = (upload(np.round(np.clip(background[::-1], 0, 1) * 255).astype(np.uint8)),
                             scene.modelview)
    return st["traced"][key]


def _full_screen(texture):
    gl.glPushAttrib(gl.GL_ENABLE_BIT)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_2D, texture)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    for mode in (gl.GL_PROJECTION, gl.GL_MODELVIEW):
        gl.glMatrixMode(mode)
        gl.glPushMatrix()
        gl.glLoadIdentity()
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glTexCoord2f(x, y)
        gl.glVertex2f(2 * x - 1, 2 * y - 1)
    gl.glEnd()
    for mode in (gl.GL_PROJECTION, gl.GL_MODELVIEW):
        gl.glMatrixMode(mode)
        gl.glPopMatrix()
    gl.glPopAttrib()


def draw(option, st):
    gl.glEnable(gl.GL_DEPTH_TEST)
    z_up(st)
    if option >= 2:
        _full_screen(traced(st, "truth" if option == 2 else "parallax")[0])
        return
    background, modelview = traced(st, "background")
    _full_screen(background)
    if option == 0:
        key = ("sphere map", modelview.tobytes())
        if key not in st["traced"]:   # a sphere map holds one view's reflections: made per view
            st["traced"][key] = envmap.upload_sphere_map(envmap.sphere_map(ENV, MIRROR[0], modelview, 256))
        envmap.draw_mirror(MIRROR, st["traced"][key])
    else:
        envmap.draw_mirror(MIRROR, st["cube"], cube=True)


DEMO = Demo("9.4 environment map vs ray tracing", ["sphere map (GL)", "cube map (GL)", "ray traced (float64)",
                                                   "parallax the maps miss (x2)"], draw, setup)

if __name__ == "__main__":
    DEMO.run()
