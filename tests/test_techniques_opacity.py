"""Exercise 9.8: opacities in series.  Two panes of opacity a1 and a2 let (1 - a1)(1 - a2) of what is
behind them through, so together they are one pane of opacity a1 + a2 - a1 a2, whichever is drawn
first.  Verified through GL blending in both orders, on glcompat and on Mesa, against that closed
form; the chapter's alpha blend (source factor alpha on the alpha channel too) does not accumulate
opacity."""
import numpy as np
import pytest


GRID = 8
ALPHAS = np.linspace(0.05, 0.95, GRID)
CELL = 4   # pixels per cell


def panes(g, first_then_second, separate=True):
    """Over a white, fully transparent background (alpha 0), a black pane of a1 then one of a2 in each
    cell (a1 along x, a2 along y), or the other order; the alpha channel accumulates opacity
    (glBlendFuncSeparate: alpha' = a_s + (1 - a_s) alpha_d) or takes the chapter's formula
    (alpha' = a_s a_s + (1 - a_s) alpha_d)."""
    g.glClearColor(1, 1, 1, 0)
    g.glClear(g.GL_COLOR_BUFFER_BIT)
    g.glEnable(g.GL_BLEND)
    if separate:
        g.glBlendFuncSeparate(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA, g.GL_ONE, g.GL_ONE_MINUS_SRC_ALPHA)
    else:
        g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0, GRID, 0, GRID, -1, 1)
    for layer in (0, 1) if first_then_second else (1, 0):
        for i, a1 in enumerate(ALPHAS):
            for j, a2 in enumerate(ALPHAS):
                g.glColor4f(0, 0, 0, (a1, a2)[layer])
                g.glRectf(i, j, i + 1, j + 1)


def _cells(image):
    """The (a1 index, a2 index) cell values, rows bottom first, in [0, 1]."""
    img = image[::-1].astype(float) / 255
    return img[CELL // 2::CELL, CELL // 2::CELL].transpose(1, 0, 2)


@pytest.mark.parametrize("order", [True, False], ids=["a1 first", "a2 first"])
def test_opacities_in_series_through_gl_blending(differential, order):
    """Each blend rounds to 8 bits (within 1/255 each, two blends): the bound is 2/255."""
    got, _, _, _, _ = differential(lambda g, glu: panes(g, order), GRID * CELL, GRID * CELL)
    cells = _cells(got)
    a1, a2 = np.meshgrid(ALPHAS, ALPHAS, indexing="ij")
    np.testing.assert_allclose(cells[..., 0], (1 - a1) * (1 - a2), atol=2 / 255)   # transparency
    np.testing.assert_allclose(cells[..., 3], a1 + a2 - a1 * a2, atol=2 / 255)     # opacity


def test_the_chapters_alpha_blend_is_not_the_series_opacity(differential):
    """With glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) alpha becomes a_s^2 + (1 - a_s) alpha_d:
    the colour still lets (1 - a1)(1 - a2) through, but the stored alpha is neither the panes'
    opacity nor the same in both orders."""
    images = [differential(lambda g, glu, o=o: panes(g, o, separate=False), GRID * CELL, GRID * CELL)[0]
              for o in (True, False)]
    a1, a2 = np.meshgrid(ALPHAS, ALPHAS, indexing="ij")
    first, second = (_cells(im)[..., 3] for im in images)
    np.testing.assert_allclose(first, a2 * a2 + (1 - a2) * a1 * a1, atol=2 / 255)
    assert np.abs(first - (a1 + a2 - a1 * a2)).max() > 0.3
    assert np.abs(first - second).max() > 0.2
