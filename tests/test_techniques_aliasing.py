"""The aliasing study (9.3, Figure 9.2), bounded for CI: the receding plane and the quarter cylinder
with a checkerboard, at 32 x 32 pixels against a 16 x 16-sample area truth."""
import pytest

import glcompat
from glcompat.techniques import aliasing


@pytest.fixture(scope="module")
def rows():
    with glcompat.create_context(32, 32):
        found = aliasing.study((32, 32), truth_samples=16, textures=["checkerboard"])
    print("\n" + aliasing.table(found))
    return {(r["scene"], r["method"]): r for r in found}


@pytest.mark.parametrize("scene", sorted(aliasing.SCENES))
def test_point_sampling_shows_the_moire_and_area_averaging_removes_most_of_it(rows, scene):
    point, area = rows[scene, "point"], rows[scene, "area"]
    assert point["moire"] > 0.1                       # Figure 9.2: false patterns
    assert area["moire"] < point["moire"] / 5         # most of it gone ...
    assert area["mean"] < point["mean"] / 5           # ... and most of the error


@pytest.mark.parametrize("scene", sorted(aliasing.SCENES))
def test_gl_filters_against_the_truth(rows, scene):
    nearest, mipmap = rows[scene, "gl nearest"], rows[scene, "gl mipmap"]
    assert abs(nearest["mean"] - rows[scene, "point"]["mean"]) < 0.03   # GL_NEAREST is point sampling
    assert mipmap["moire"] < nearest["moire"] / 2                      # prefiltering removes the moire


@pytest.mark.parametrize("scene", sorted(aliasing.SCENES))
def test_exact_coverage_forward_mapping_beats_point_sampling(rows, scene):
    assert rows[scene, "forward"]["mean"] < rows[scene, "point"]["mean"] / 3
