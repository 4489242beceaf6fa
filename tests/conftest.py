import os

import pytest

from oracle import MesaOracle, agreement

import glcompat
import glcompat.gl
import glcompat.glu

# Every differential test must agree with Mesa on this share of pixels within 1/255.  The core
# pipeline is the same llvmpipe rasterizer on both sides, so anything less is a real divergence.
BAR = 0.999


@pytest.fixture(scope="session")
def mesa():
    return MesaOracle()


@pytest.fixture
def ctx():
    context = glcompat.create_context(64, 64)
    yield context
    context.close()


@pytest.fixture
def differential(mesa):
    """``differential(scene, w, h)`` draws ``scene(gl, glu)`` on Mesa and on glcompat and asserts the
    bar; returns (glcompat image, mesa image, agreement, max difference, glcompat context stats)."""
    def run(scene, width=64, height=64, bar=BAR, tol=1):
        expected, _ = mesa.render(scene, width, height)
        with glcompat.create_context(width, height) as context:
            scene(glcompat.gl, glcompat.glu)
            got = context.read_pixels()
            stats = dict(context.stats)
        share, worst = agreement(got, expected, tol)
        test = os.environ.get("PYTEST_CURRENT_TEST", "").split(" ")[0]
        print(f"{test}: {share:.5f} of pixels within {tol}/255, max diff {worst}")
        assert expected.any(), "the Mesa image is blank: the scene draws nothing"
        assert share >= bar, f"only {share:.4%} of pixels within {tol}/255 of Mesa (max diff {worst})"
        return got, expected, share, worst, stats
    return run
