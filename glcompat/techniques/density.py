"""Densities the volume renderer marches through: anything with a float64 ``__call__`` of (N, 3)
unit-cube points (GL's coordinate order, as a SolidSpace's) and a GLSL twin, ``glsl()`` ->
(source defining ``float density(vec3 p)``, uniforms, textures as (sampler uniform, glcompat
texture name) pairs).

* a gas of glcompat.techniques.gas (BasicGas, SphericalGas, Plume, Steam): computed in GLSL;
* a ``SolidSpace`` (``SpaceDensity``, or any SolidSpace handed to ``as_density``): its first
  channel; an array space goes to the GPU as its own voxels, a function space evaluated on a
  ``size``^3 grid -- a 3-D texture through glTexImage3D of the GL layer at 16 bits, sampled with
  the space's filter and wrap;
* GLSL source of one's own (``GLSLDensity``), with a numpy twin for the float64 backend.
"""
import weakref

import numpy as np

from .noise import as_points
from .solid import SolidSpace


class GLSLDensity:
    """A density written in GLSL: ``source`` defines ``float density(vec3 p)`` (it may declare
    uniforms, set from ``uniforms``); ``numpy`` is its float64 twin of (N, 3) points, needed for
    backend="numpy"."""

    def __init__(self, source, numpy=None, uniforms=None):
        if "density(" not in source:
            raise ValueError("GLSLDensity: the source must define float density(vec3 p)")
        self.source, self.numpy, self.uniforms = source, numpy, dict(uniforms or {})

    def __call__(self, points):
        if self.numpy is None:
            raise ValueError("this GLSLDensity has no numpy twin: pass numpy=f to compute it in float64")
        return np.asarray(self.numpy(as_points(points)), np.float64).reshape(-1)

    def glsl(self):
        return self.source, self.uniforms, ()


_TEXTURE_GLSL = """uniform sampler3D density_texture;
uniform float density_scale;
float density(vec3 p) { return density_scale * texture(density_texture, p).r; }
"""


class SpaceDensity:
    """The first channel of a 3-D SolidSpace as a density.  On the GPU: a 16-bit 3-D texture of the
    space (its own voxels, or ``size``^3 samples of a function space), uploaded once per context."""

    def __init__(self, space, size=64):
        if not isinstance(space, SolidSpace) or space.dims != 3:
            raise ValueError(f"a density is a 3-D SolidSpace, got {space!r}")
        if space.timed:
            raise ValueError("a timed SolidSpace: take one time of it (from_function of p at T) as the density")
        self.space, self.size = space, size
        self._textures = weakref.WeakKeyDictionary()    # glcompat context -> (texture name, scale)

    def __call__(self, points):
        return self.space(as_points(points))[:, 0]

    def glsl(self):
        from glcompat.context import current

        ctx = current()
        if ctx not in self._textures:
            size = self.space.shape if self.space.shape is not None else self.size
            peak = self._peak(size)
            name = self.space.to_texture(size, bits=16, scale=peak)
            self._textures[ctx] = (name, peak)
        name, peak = self._textures[ctx]
        return _TEXTURE_GLSL, {"density_scale": peak}, (("density_texture", name),)

    def _peak(self, size):
        """The largest value the texture holds (values are stored as fractions of it)."""
        values = self.space(self.space.texel_centres(size)[0])[:, 0]   # an array space's own voxels
        if values.min() < 0:
            raise ValueError(f"a density is >= 0, the space holds {values.min()!r}")
        return max(float(values.max()), 1e-30)


_SPACE_DENSITIES = weakref.WeakKeyDictionary()   # SolidSpace -> its SpaceDensity (and so its textures)


def as_density(density):
    """What the renderer takes: a density (an object with ``glsl``), or a SolidSpace (the same
    SpaceDensity each time, so that its texture and shadow tables are made once)."""
    if isinstance(density, SolidSpace):
        if density not in _SPACE_DENSITIES:
            _SPACE_DENSITIES[density] = SpaceDensity(density)
        return _SPACE_DENSITIES[density]
    if callable(density) and hasattr(density, "glsl"):
        return density
    raise ValueError("density must be a gas (glcompat.techniques.gas), a 3-D SolidSpace, a SpaceDensity or a "
                     f"GLSLDensity, got {type(density).__name__}")


def density_gpu(density, points):
    """The density at (N, 3) points computed by its GLSL twin on the current context's GPU."""
    from .shaderpass import evaluate

    source, uniforms, textures = as_density(density).glsl()
    return evaluate("result.x = density(p.xyz);", {"p": as_points(points)}, declarations=source,
                    uniforms=uniforms, textures=textures)[:, 0]
