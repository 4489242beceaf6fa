"""Exercise 9.9, texture mapping for voxel data: the volume drawn as view-aligned slices of a 3-D
texture, blended back to front with glcompat's own fixed-function blending -- no program of its own.

    draw_slices(Steam(), bounds=((-1, -1, -1), (1, 1, 1)), tau=4.0, count=64)

Each slice stands for a slab of the volume ``spacing`` thick along the viewing axis.  A voxel of
density rho lets exp(-tau rho spacing) through and gives the slab's own light, I (1 - exp(-tau
rho spacing)) / tau (march()'s exact quadrature over one slab), so the texture holds (colour x that
light, opacity 1 - exp(-tau rho spacing)), premultiplied, at 16 bits (glTexImage3D through the GL
layer), and GL_REPLACE with glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA) composites the slices as
the marcher sums its steps.  What it gives up: I is taken at the voxel centres (lights' phase for
the viewing axis, shadows from the table), each blend rounds the frame to 8 bits, and a ray that is
not parallel to the axis crosses a slab over spacing / cos(angle), not spacing.
"""
import dataclasses

import numpy as np

from .density import as_density
from .solid import SolidSpace
from .volume import illumination, settings, shadow_tables, voxel_centres


def view_axis(modelview):
    """The viewing direction (the eye's -z) and the eye, in the modelview's object coordinates."""
    inverse = np.linalg.inv(np.asarray(modelview, np.float64))
    axis = inverse[:3, :3] @ np.array([0.0, 0.0, -1.0])
    return axis / np.linalg.norm(axis), inverse[:3, 3]


_EDGES = [(a, b) for a in range(8) for b in range(a + 1, 8) if bin(a ^ b).count("1") == 1]


def slice_polygons(lo, hi, axis, count):
    """The box cut by ``count`` planes perpendicular to ``axis``, evenly spaced over the box's extent
    along it, farthest first: a list of (k, 3) convex polygons (vertices in order) and the spacing."""
    lo, hi = np.asarray(lo, np.float64), np.asarray(hi, np.float64)
    corners = np.array([[(hi if (c >> k) & 1 else lo)[k] for k in range(3)] for c in range(8)])
    heights = corners @ axis
    spacing = (heights.max() - heights.min()) / count
    polygons = []
    for level in heights.max() - (np.arange(count) + 0.5) * spacing:
        points = [corners[a] + (level - heights[a]) / (heights[b] - heights[a]) * (corners[b] - corners[a])
                  for a, b in _EDGES if (heights[a] - level) * (heights[b] - level) < 0]
        if len(points) >= 3:
            polygons.append(_ordered(np.array(points), axis))
    return polygons, spacing


def _ordered(points, axis):
    """The points of a convex plane polygon in order around their centre."""
    centre = points.mean(axis=0)
    u = points[0] - centre
    u /= np.linalg.norm(u)
    v = np.cross(axis, u)
    rel = points - centre
    return points[np.argsort(np.arctan2(rel @ v, rel @ u))]


def slab_texels(density, s, axis, spacing, size, color):
    """(size^3, 4) premultiplied RGBA of the slabs: colour x I (1 - e^{-tau rho spacing}) / tau and
    opacity 1 - e^{-tau rho spacing}, at the voxel centres (rows in glTexImage3D's order)."""
    centres = voxel_centres(size)
    world = voxel_centres(size, s.lo, s.hi)
    rho = np.maximum(density(centres), 0.0)
    tables = shadow_tables(density, s) if s.shadows == "table" else None
    lit = illumination(density, s, world, np.broadcast_to(axis, world.shape), tables)
    x = s.tau * rho * spacing
    opacity = -np.expm1(-x)
    light = lit * (opacity / s.tau if s.tau > 0 else rho * spacing)
    return np.column_stack([light[:, None] * np.asarray(color)[None, :], opacity])


def slice_texture(density, s, axis, spacing, size, color):
    """The slabs as a glcompat RGBA16 3-D texture (linear, clamped): its name."""
    texels = slab_texels(density, s, axis, spacing, size, color).reshape((size,) * 3 + (4,))
    return SolidSpace.from_array(texels, dims=3, wrap="clamp").to_texture(bits=16)


def draw_slices(density, *, bounds, tau, count=64, size=64, lights=(), phase="none", shadows="none", ambient=None,
                table_size=32, color=(1.0, 1.0, 1.0), texture=None):
    """Draw ``density`` filling the box ``bounds`` (current object coordinates) as ``count``
    view-aligned slices of a ``size``^3 texture through the GL layer, after the geometry: the depth
    test (as the scene set it) hides slices behind geometry, depth writes are off.  Shadow rays are
    not offered (shadows "none" or "table").  Returns the texture's name (the caller deletes it);
    ``texture``: one returned before for the same view and settings, drawn again without rebuilding."""
    from glcompat import gl

    if shadows == "rays":
        raise ValueError("draw_slices lights the voxels once: shadows='table' or 'none', not 'rays'")
    if not (isinstance(count, (int, np.integer)) and 1 <= count <= 4096):
        raise ValueError(f"count (slices) is an int in [1, 4096], got {count!r}")
    if not (isinstance(size, (int, np.integer)) and 2 <= size <= 256):
        raise ValueError(f"size (voxels an axis) is an int in [2, 256], got {size!r}")
    density = as_density(density)
    s = settings(bounds, tau, 1.0, lights, phase, shadows, "exact", 0.0, ambient, table_size)
    s = dataclasses.replace(s, step=float(np.linalg.norm(np.subtract(s.hi, s.lo))) / count)   # the table's rays
    axis, _eye = view_axis(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX).T)
    polygons, spacing = slice_polygons(s.lo, s.hi, axis, count)
    name = slice_texture(density, s, axis, spacing, size, color) if texture is None else texture
    _draw(polygons, s, name)
    return name


def _draw(polygons, s, name):
    from glcompat import gl

    lo, extent = np.array(s.lo), np.array(s.hi) - np.array(s.lo)
    gl.glPushAttrib(gl.GL_ENABLE_BIT | gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_TEXTURE_BIT)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_TEXTURE_3D)
    gl.glBindTexture(gl.GL_TEXTURE_3D, name)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glDepthMask(gl.GL_FALSE)
    for polygon in polygons:
        gl.glBegin(gl.GL_POLYGON)
        for vertex in polygon:
            gl.glTexCoord3f(*((vertex - lo) / extent))
            gl.glVertex3f(*vertex)
        gl.glEnd()
    gl.glPopAttrib()
