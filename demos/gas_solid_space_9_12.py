"""Exercise 9.12, end to end: generate the gas solid space, then render it by volume visualization.

1. Noise (9.11): random values at the points of a periodic 64^3 lattice (an integer hash of the
   lattice point and a seed), trilinearly interpolated (glcompat.techniques.noise.lattice_noise).
2. Turbulence: the sum of octaves noise(2^k p) / 2^k while the scale 2^-k exceeds the pixel size
   (1/64 here: six octaves), the chapter's loop with its cumulative division corrected.
3. Shaping (the chapter's basic_gas): density = (turbulence * 0.9)^2, then a spherical attenuation
   1 - d^2 / R^2 so that the gas forms a ball.  The left panel samples this at the centres of a
   48^3 grid -- the generated solid space, an array -- and hands it to the renderer as a 3-D texture
   (glTexImage3D through the GL layer); the right panel evaluates the same gas procedurally per
   sample on the GPU.
4. Marching (9.10): one ray per pixel through the box, samples u0 + (i + 1/2) du, opacity
   1 - exp(-tau sum rho du), brightness sum exp(-tau sum_{u' < u} rho du') I rho du with
   I = ambient + a light's intensity x Henyey-Greenstein phase x its attenuation from a 32^3 solid
   shadow table; tracing stops when the transparency falls below 0.01; the result is blended over
   the frame, stopped at the depth buffer.  Keys: t / T optical depth, s / S step size, h shadows."""
from glcompat import gl
from glcompat.demos.framework import Demo
from glcompat.demos.gases import KEYS, defaults, draw_gas
from glcompat.techniques.gas import SphericalGas
from glcompat.techniques.solid import SolidSpace
from glcompat.techniques.volume import voxel_centres

BOX = ((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0))
GAS = SphericalGas(max_density=0.9, exponent=2.0, pixel_size=1 / 64, frequency=4.0, radius=0.48)


def generate_solid_space(size=48):
    """The gas evaluated at the centres of a size^3 grid: a SolidSpace made from the array."""
    voxels = GAS(voxel_centres(size)).reshape(size, size, size)   # (depth, height, width), as glTexImage3D
    return SolidSpace.from_array(voxels, dims=3, wrap="clamp")


def setup(st):
    defaults(st)
    st["space"] = generate_solid_space()
    st["distance"] = 4.5


def draw(option, st):
    gl.glEnable(gl.GL_DEPTH_TEST)
    draw_gas(st, st["space"] if option == 0 else GAS, BOX)


DEMO = Demo("9.12 the gas solid space, generated and rendered", ["generated 48^3 solid space", "procedural gas"],
            draw, setup, keys=KEYS)

if __name__ == "__main__":
    DEMO.run()
