"""Two-part mapping's strategies against the exact mapping of the smooth sphere (glcompat.techniques.
twopart_study): the texture coordinates the GL layer interpolates over an icosphere, read back
through a texture that stores its own coordinates, against float64 ray casting."""
import numpy as np
import pytest

import glcompat
from glcompat.techniques import twopart_study
from glcompat.techniques.twopart import STRATEGIES, Sphere


@pytest.fixture(scope="module")
def rows():
    with glcompat.create_context(64, 64):
        found = twopart_study.study((64, 64), subdivisions=(1, 3))
    print("\n" + twopart_study.table(found))
    return {(r["surface"], r["strategy"], r["subdivisions"]): r for r in found}


@pytest.mark.parametrize("surface", sorted(twopart_study.SURFACES))
@pytest.mark.parametrize("strategy", STRATEGIES)
def test_the_error_falls_as_the_mesh_approaches_the_sphere(rows, surface, strategy):
    coarse, fine = rows[surface, strategy, 1], rows[surface, strategy, 3]
    assert fine["mean"] < coarse["mean"] / 2


def test_on_a_concentric_sphere_every_strategy_is_the_spherical_map(rows):
    """All three strategies send a point of a sphere to the same point of a concentric sphere; at
    3 subdivisions the interpolated coordinates are within half a texel of the exact ones on
    average (the chords of the icosphere, and the 8-bit coordinate texture's 1/2 texel)."""
    means = [rows["sphere", strategy, 3]["mean"] for strategy in STRATEGIES]
    assert max(means) < 0.5
    assert max(means) - min(means) < 0.05


def test_the_coordinate_texture_reads_back_the_coordinates_to_half_a_texel():
    """A flat square with (s, t) = its corners drawn face-on: the coordinates read back equal the
    pixel centres' (s, t) within half a texel plus rounding."""
    from glcompat import gl

    with glcompat.create_context(32, 32) as ctx:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0, 1, 0, 1, -1, 1)
        twopart_study.coordinate_texture()
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glTexCoord2f(x, y)
            gl.glVertex2f(x, y)
        gl.glEnd()
        image = ctx.read_pixels()[::-1].astype(float)
    s = (image[..., 0] + 0.5) / twopart_study.TEXELS
    expected = (np.arange(32) + 0.5) / 32
    assert np.abs(s - expected[None, :]).max() <= 0.5 / twopart_study.TEXELS + 1e-9
    assert twopart_study.st_error(np.stack([s, s.T], -1), np.stack([s, s.T], -1), Sphere()).max() == 0
