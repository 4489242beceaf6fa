"""glcompat.techniques.shaderpass.evaluate: each item's result comes from its own inputs at any
count (the block layout's partial blocks and rows included), and consecutive items share a block."""
import numpy as np
import pytest

import glcompat
from glcompat.techniques import shaderpass
from glcompat.techniques.shaderpass import evaluate


@pytest.fixture(scope="module")
def gpu():
    with glcompat.create_context(8, 8) as context:
        yield context


# 1, a partial block, one block, a block and one, a full row of blocks and partial rows after it
@pytest.mark.parametrize("n", [1, 15, 16, 17, 1024, 1025, 4099])
def test_each_item_gets_its_own_result(gpu, n):
    index = np.arange(n, dtype=np.float64)          # integers below 2^24: exact in float32
    other = np.column_stack([index * 2, -index, np.full(n, 0.5)])
    got = evaluate("result = vec4(i.x + o.x, o.y, o.z, i.x);", {"i": index, "o": other})
    np.testing.assert_array_equal(got, np.column_stack([index * 3, -index, np.full(n, 0.5), index]))


def test_consecutive_items_fill_one_block():
    width, height, pixels = shaderpass._layout(5000)
    block = shaderpass.BLOCK
    assert width <= shaderpass.ROW and width % block == 0 and height % block == 0
    assert len(np.unique(pixels)) == 5000 and pixels.max() < width * height
    y, x = np.divmod(pixels, width)
    squares = (y // block) * (width // block) + x // block
    whole = squares[:312 * 16].reshape(312, block * block)          # 5000 = 312 blocks of 16 and 8
    assert (whole == whole[:, :1]).all() and len(np.unique(whole[:, 0])) == 312
    assert (squares[312 * 16:] == squares[312 * 16]).all() and squares[312 * 16] not in whole


def test_an_empty_input_gives_no_rows(gpu):
    assert evaluate("result = x;", {"x": np.zeros((0, 3))}).shape == (0, 4)
