"""The bump-mapping and environment-map demos render headless, and each panel shows what it says."""
import importlib

import numpy as np


def _render(name, size):
    return importlib.import_module(f"glcompat.demos.{name}").DEMO.render(size, frames=1)[..., :3].astype(int)


def _panels(img, count, cols=3):
    h, w = img.shape[0] // ((count + cols - 1) // cols), img.shape[1] // min(count, cols)
    return [img[(k // cols) * h:(k // cols + 1) * h, (k % cols) * w:(k % cols + 1) * w] for k in range(count)]


def test_strawberry_demo_shows_seeds_and_dimples():
    seeds, dimples, smooth = _panels(_render("bump_9_7", (288, 96)), 3)
    yellow = lambda p: ((p[..., 0] > 150) & (p[..., 1] > 120) & (p[..., 2] < 0.6 * p[..., 1])).mean()   # not the white highlight
    assert yellow(seeds) > 0.005 and yellow(dimples) == 0
    # the dimples make the lit sphere's shading rough: far more local variation than the smooth one
    rough = lambda p: np.abs(np.diff(p[..., 0], axis=1)).mean()
    assert rough(dimples) > 1.5 * rough(smooth)


def test_bump_function_demo_draws_three_different_bumps():
    panels = _panels(_render("bump_functions_9_7", (288, 96)), 3)
    for a, b in ((0, 1), (1, 2), (0, 2)):
        assert np.abs(panels[a] - panels[b]).max() > 30, (a, b)


def test_dot3_demo_misses_the_highlight_and_per_vertex_the_fine_bumps():
    per_fragment, dot3, per_vertex = _panels(_render("bump_dot3_9_7", (288, 96)), 3)
    assert per_fragment.sum(axis=2).max() > dot3.sum(axis=2).max() + 100   # DOT3: diffuse only
    assert np.abs(per_fragment - per_vertex).max() > 10                    # the mesh's vertices only


def test_environment_demo_shows_the_parallax():
    gl_sphere, gl_cube, traced, parallax = _panels(_render("environment_raytrace_9_4", (288, 192)), 4)
    assert (parallax.max(axis=2) > 60).mean() > 0.01      # where the maps miss
    assert np.abs(gl_sphere - traced).max() > 60 and np.abs(gl_cube - traced).max() > 60
