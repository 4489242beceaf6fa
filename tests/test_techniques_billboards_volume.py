"""Billboards against volume rendering: the puff cloud of a uniform medium has the marcher's closed
form at the cells' centres, and on a gas the puffs approach the ray-marched image as the grid
refines."""
import numpy as np
import pytest

import glcompat
from glcompat import gl
from glcompat.techniques import puffcloud
from glcompat.techniques.puffcloud import BOUNDS, camera_rays, draw_puff_cloud, puff_cloud, volume_opacity
from glcompat.techniques.puffs import puff_texture, tent_puff
from glcompat.techniques.solid import SolidSpace

RHO, TAU = 0.5, 1.2


def _uniform():
    return SolidSpace.from_array(np.full((2, 2, 2), RHO), dims=3)


def test_uniform_cloud_has_the_closed_form_transmittance_at_the_cell_centres():
    """Looking down -z orthographically over the box, a ray through a cell centre crosses one tent
    at its peak in each of the 4 layers: T = (1 - alpha)^4 = exp(-tau rho 2), the marcher's closed
    form; 4 blends, each rounding to 8 bits, are within 2 levels of it."""
    cells, size = 4, 64                          # cell centres at pixel centres 8, 24, 40, 56 (+0.5)
    cloud = puff_cloud(_uniform(), BOUNDS, cells, TAU)
    assert len(cloud) == cells ** 3
    np.testing.assert_allclose(cloud.opacity, 1 - np.exp(-TAU * RHO * 0.5), atol=1e-12)
    with glcompat.create_context(size, size) as ctx:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-1 - 1 / 64, 1 - 1 / 64, -1 - 1 / 64, 1 - 1 / 64, 1, 20)   # half a pixel: centres on centres
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0, 0, -10)
        draw_puff_cloud(cloud, puff_texture(tent_puff(65)))
        image = ctx.read_pixels()[::-1, :, 0].astype(float)          # white over black: 1 - T
    centres = image[np.ix_([8, 24, 40, 56], [8, 24, 40, 56])]
    expected = (1 - np.exp(-TAU * RHO * 2.0)) * 255
    assert np.abs(centres - expected).max() <= 2.0, (centres, expected)


def test_the_marcher_gives_the_same_closed_form():
    """The same box seen through glOrtho(-1, 1, -1, 1, 1, 20) from z = 10: every pixel's ray runs
    down -z and crosses 2 units of the medium, 1 - exp(-tau rho 2) to the float64 marcher's
    rounding."""
    view = np.eye(4)
    view[2, 3] = -10.0
    ortho = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -2 / 19, -21 / 19], [0, 0, 0, 1]], float)
    origins, directions = camera_rays(view, ortho, (8, 8))
    np.testing.assert_allclose(origins[:, 2], 9.0, atol=1e-12)                # the near plane
    np.testing.assert_allclose(directions, np.tile([0, 0, -19.0], (64, 1)), atol=1e-12)
    opacity = volume_opacity(_uniform(), BOUNDS, TAU, 0.05, view, ortho, (8, 8), backend="numpy")
    np.testing.assert_allclose(opacity, 1 - np.exp(-TAU * RHO * 2.0), atol=1e-9)


def test_puffs_approach_the_ray_marched_gas_as_the_grid_refines():
    with glcompat.create_context(48, 48):
        rows = puffcloud.study(size=(48, 48), cells=(6, 16), steps=(0.1,), repeat=1)
    print("\n" + puffcloud.table(rows))
    by = {r["setting"]: r for r in rows}
    assert by["16^3 grid"]["mean"] < by["6^3 grid"]["mean"]
    assert by["16^3 grid"]["mean"] < 4.0          # levels of 255: near the volume's image
    assert by["step 0.1"]["mean"] < 1.0           # the marcher at a coarse step is close to its fine step


def test_puff_cloud_refuses_bad_grids():
    with pytest.raises(ValueError, match="cells an int >= 1 over a cubic box"):
        puff_cloud(_uniform(), ((0, 0, 0), (1, 2, 1)), 4, 1.0)
    with pytest.raises(ValueError, match="bounds is"):
        puff_cloud(_uniform(), ((0, 0, 0), (0, 1, 1)), 4, 1.0)
