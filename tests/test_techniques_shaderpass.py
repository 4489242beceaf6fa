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


# 1, a partial block, one block, a block and one, rows of 64 and 65 blocks, a full row (256) and 3 more
@pytest.mark.parametrize("n", [1, 15, 16, 17, 1024, 1025, 4099])
def test_each_item_gets_its_own_result(gpu, n):
    index = np.arange(n, dtype=np.float64)          # integers below 2^24: exact in float32
    other = np.column_stack([index * 2, -index, np.full(n, 0.5)])
    got = evaluate("result = vec4(i.x + o.x, o.y, o.z, i.x);", {"i": index, "o": other})
    np.testing.assert_array_equal(got, np.column_stack([index * 3, -index, np.full(n, 0.5), index]))


def test_consecutive_items_fill_one_block(gpu):
    """Each item's pixel, as the fragment sees it: sixteen consecutive items a 4 x 4 block, the
    blocks row by row, at most ROW pixels wide."""
    n = 5000                                     # 312 blocks of 16 and 8 items
    got = evaluate("result = vec4(gl_FragCoord.xy - 0.5, 0.0, 0.0);", {"i": np.zeros(n)})
    x, y = got[:, 0].astype(int), got[:, 1].astype(int)
    block = shaderpass.BLOCK
    across = shaderpass.ROW // block
    i = np.arange(n)
    np.testing.assert_array_equal(x, (i // 16 % across) * block + i % 4)
    np.testing.assert_array_equal(y, (i // 16 // across) * block + i % 16 // 4)


def test_an_empty_input_gives_no_rows(gpu):
    assert evaluate("result = x;", {"x": np.zeros((0, 3))}).shape == (0, 4)
