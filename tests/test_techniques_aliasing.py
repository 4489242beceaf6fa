"""The aliasing study (9.3, Figure 9.2), bounded for CI: the receding plane and the quarter cylinder
with a checkerboard, at 32 x 32 pixels against a 16 x 16-sample area truth."""
import numpy as np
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


def test_exercise_9_7_pre_and_post_filtering():
    """Post-filtering (k x k GL_NEAREST samples a pixel, box-averaged) converges on the area truth
    as k grows -- its error falls with every doubling of k -- but at k = 2 it still errs more than
    the area-averaged backward map, which pre-filters exactly; every filter beats no filter."""
    with glcompat.create_context(256, 256):
        rows = {r["method"]: r for r in aliasing.pre_versus_post((32, 32), factors=(2, 4, 8), truth_samples=16)}
    for r in rows.values():
        print(f"{r['method']}: mean {r['mean']:.4f}, p99 {r['p99']:.3f}")
    post = [rows[f"post: {k} x {k} gl nearest, box-averaged"]["mean"] for k in (2, 4, 8)]
    assert post[0] > post[1] > post[2]
    assert rows["pre: area backward map"]["mean"] < post[0]
    unfiltered = rows["no filter: gl nearest"]["mean"]
    assert all(r["mean"] < unfiltered for m, r in rows.items() if m != "no filter: gl nearest")


def test_exercise_9_10_aliasing_grows_with_distance_in_perspective_and_is_uniform_in_parallel():
    """Point sampling's error per row of pixels, the fine turned checkerboard on the floor: under
    perspective the error falls row by row from the horizon to the eye (correlation with the row
    below -0.9), the far third erring over twice as much as the near third; under the
    parallel view every row of pixels covers the same depth of floor, so the rows' errors agree
    (within 30% of their mean: the checker's phase against the pixel grid differs by row)."""
    rows = aliasing.error_by_row((32, 32), truth_samples=16)
    perspective = rows["perspective"][np.isfinite(rows["perspective"])]
    third = len(perspective) // 3
    print("perspective, far to near:", np.round(perspective, 3))
    print("parallel:", np.round(rows["parallel"], 3))
    assert perspective[:third].mean() > 2 * perspective[-third:].mean()
    assert np.corrcoef(np.arange(len(perspective)), perspective)[0, 1] < -0.9
    parallel = rows["parallel"]
    assert np.isfinite(parallel).all()
    assert np.abs(parallel - parallel.mean()).max() < 0.3 * parallel.mean()
