"""Volumes in the frame: draw_volume composited against the fixed-function depth buffer, and
exercise 9.9's view-aligned texture slices, both against the float64 marcher."""
import numpy as np
import pytest

import glcompat
from glcompat import gl, glu
from glcompat.techniques.gas import SphericalGas
from glcompat.techniques.slices import draw_slices, slice_polygons
from glcompat.techniques.solid import SolidSpace
from glcompat.techniques.volume import draw_volume, march, pixel_rays, voxel_centres

W, H = 48, 40
BOX = ((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0))
GAS = SphericalGas(max_density=1.0)
SETTINGS = dict(bounds=BOX, tau=3.0, step=0.04)
GREEN, RED, BLUE = (0.0, 1.0, 0.0), (1.0, 0.0, 0.0), (0.0, 0.0, 0.5)


def camera(ortho=False):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if ortho:
        gl.glOrtho(-1.3, 1.3, -1.1, 1.1, 1, 10)
    else:
        glu.gluPerspective(45, W / H, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0, 0, -4)


def quad(x0, x1, z, color):
    gl.glColor3f(*color)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, -2), (x1, -2), (x1, 2), (x0, 2)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def scene():
    """A red wall in front of the box (x < 0, z = 1.5) and a green one behind it (x > 0, z = -1.5)."""
    gl.glClearColor(*BLUE, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    camera()
    quad(-2, 0, 1.5, RED)
    quad(0, 2, -1.5, GREEN)


def frame_rays(ctx):
    with ctx.custom_pass() as p:
        return pixel_rays(p.mvp, p.viewport)


def test_geometry_in_front_hides_the_gas_and_gas_in_front_tints_it():
    with glcompat.create_context(W, H) as ctx:
        scene()
        before = ctx.read_pixels().astype(float) / 255
        draw_volume(GAS, **SETTINGS)
        after = ctx.read_pixels().astype(float) / 255
        o, d = frame_rays(ctx)
    # float64: where each pixel's ray meets a wall (the red one for x < 0 at z = 1.5, else the green)
    def hits(z, x0, x1):
        t = (z - o[:, 2]) / d[:, 2]
        x, y = o[:, 0] + t * d[:, 0], o[:, 1] + t * d[:, 1]
        return t, (x >= x0) & (x <= x1) & (np.abs(y) <= 2)

    (t_red, red), (t_green, green) = hits(1.5, -2, 0), hits(-1.5, 0, 2)
    far = np.where(red, t_red, np.where(green, t_green, np.inf))
    B, T = march(o, d, GAS, backend="numpy", far=far, **SETTINGS)
    wall = np.where(red[:, None], RED, np.where(green[:, None], GREEN, BLUE))
    expected = np.flipud((B[:, None] + T[:, None] * wall).reshape(H, W, 3))
    top_down_red = np.flipud(red.reshape(H, W))
    # the red wall's pixels are untouched: the rays end before the box
    assert np.array_equal(after[top_down_red], before[top_down_red])
    # behind the gas the green wall is tinted: B + T green, within the frame's 8-bit rounding and
    # the marcher's 1/255 (one pixel column at the walls' common edge is left out: rasterization)
    inside = ~top_down_red & (np.abs(np.arange(W) - W / 2 + 0.5) > 1.5)[None, :]
    assert np.abs(after[inside][:, :3] - expected[inside]).max() <= 2 / 255
    tinted = inside & (np.abs(after[..., 1] - before[..., 1]) > 10 / 255)
    assert tinted.sum() > 50                         # the gas shows over the green wall


def voxel_gas(size=16):
    """The gas sampled on a size^3 grid: an array SolidSpace, a 3-D texture on the GPU."""
    return SolidSpace.from_array(GAS(voxel_centres(size)).reshape(size, size, size), dims=3, wrap="clamp")


@pytest.mark.parametrize("density, jitter, step", [(GAS, False, 0.04), (voxel_gas(), False, 0.04), (GAS, True, 0.25)],
                         ids=["procedural", "voxels", "jittered"])
def test_draw_volume_with_shadows_and_a_light_matches_the_reference(density, jitter, step):
    """A table and (voxels) a density texture, two 3-D textures in one pass; jittered, the pixels
    take the offsets march gives the same rays (at du 0.25 the jitter moves B by up to 12/255, so
    other offsets would fail the 2/255 below)."""
    from glcompat.techniques.volume import Light

    light = [Light((0.5, 1.0, 0.5, 0.0), 30.0)]
    with glcompat.create_context(W, H) as ctx:
        gl.glClearColor(0, 0, 0, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        camera()
        draw_volume(density, lights=light, phase=("hg", 0.2), shadows="table", color=(1, 0.5, 0.25), jitter=jitter,
                    **dict(SETTINGS, step=step))
        got = ctx.read_pixels().astype(float) / 255
        o, d = frame_rays(ctx)
    B, _T = march(o, d, density, backend="numpy", lights=light, phase=("hg", 0.2), shadows="table", jitter=jitter,
                  **dict(SETTINGS, step=step))
    expected = np.flipud(B.reshape(H, W))[..., None] * [1, 0.5, 0.25]
    assert B.max() > 0.1
    assert np.abs(got[..., :3] - np.clip(expected, 0, 1)).max() <= 2 / 255   # 8-bit frame + the marcher's 1/255


def test_slice_polygons_cut_the_box():
    """Cuts perpendicular to the z axis of the unit cube are unit squares, spacing 1 / count."""
    polygons, spacing = slice_polygons((0, 0, 0), (1, 1, 1), np.array([0.0, 0.0, 1.0]), 4)
    assert spacing == pytest.approx(0.25) and len(polygons) == 4
    assert [p[0, 2] for p in polygons] == pytest.approx([0.875, 0.625, 0.375, 0.125])   # farthest first
    axis = np.array([1.0, 1.0, 1.0]) / np.sqrt(3)
    hexagon = slice_polygons((0, 0, 0), (1, 1, 1), axis, 1)[0][0]      # the middle cut of a cube
    assert len(hexagon) == 6 and np.allclose(hexagon @ axis, np.sqrt(3) / 2)
    edges = np.linalg.norm(np.roll(hexagon, 1, axis=0) - hexagon, axis=1)
    assert np.allclose(edges, np.sqrt(2) / 2)                           # in order around it: a regular hexagon


def test_slices_approximate_the_marcher():
    """Orthographic view, 96 slices of a 64^3 texture: the slabs are the marcher's exact quadrature
    at the slices' spacing, so the error is the texture's resampling of the gas (its finest octaves
    are below a voxel) and each blend's 8-bit rounding (+-0.5/255, 96 times): a mean of about 1/255."""
    with glcompat.create_context(W, H) as ctx:
        gl.glClearColor(0, 0, 0, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        camera(ortho=True)
        gl.glRotatef(30, 1, 1, 0)
        draw_slices(GAS, bounds=BOX, tau=3.0, count=96, size=64)
        got = ctx.read_pixels()[..., 0].astype(float) / 255
        o, d = frame_rays(ctx)
    B, _T = march(o, d, GAS, bounds=BOX, tau=3.0, step=0.02, quadrature="exact", early_stop=0.0, backend="numpy")
    error = np.abs(got - np.flipud(np.clip(B, 0, 1).reshape(H, W)))
    assert B.max() > 0.2
    assert error.mean() <= 1.5 / 255 and error.max() <= 16 / 255


def test_slices_refuse_what_they_cannot_do():
    with glcompat.create_context(8, 8):
        with pytest.raises(ValueError, match="shadows"):
            draw_slices(GAS, bounds=BOX, tau=1.0, shadows="rays")
        with pytest.raises(ValueError, match="count"):
            draw_slices(GAS, bounds=BOX, tau=1.0, count=0)


def test_the_volume_demos_keys_change_tau_step_and_shadows():
    from glcompat.demos.gases import KEYS, defaults

    st = {}
    defaults(st, tau=4.0, step=0.04, shadows="none")
    for key in (b"t", b"s", b"h", b"h"):
        KEYS[key](st)
    assert st["tau"] == pytest.approx(6.0) and st["step"] == pytest.approx(0.04 / 1.5) and st["shadows"] == "rays"
    KEYS[b"T"](st)
    KEYS[b"S"](st)
    assert st["tau"] == pytest.approx(4.0) and st["step"] == pytest.approx(0.04)


def test_draw_volume_skipping_the_empty_space_draws_the_same_frame(monkeypatch):
    """draw_volume's fragment rays skip the samples outside a plume's support too: with the walls'
    depth in the way, jitter, a point light and shadow rays, the frame is the one of marching the
    whole box, byte for byte."""
    from glcompat.techniques import volume_gpu
    from glcompat.techniques.gas import Plume
    from glcompat.techniques.volume import Light
    from test_techniques_volume import whole_box

    plume = Plume(base=(0.45, 0.1, 0.5), radius=0.25, spread=1.0, height=0.8, max_density=1.0)
    kw = dict(bounds=BOX, tau=3.0, step=0.05, jitter=True, lights=[Light((0.3, 0.9, 0.2, 1.0), 3.0)],
              shadows="rays", quadrature="exact")
    frames = []
    for whole in (False, True):
        if whole:
            monkeypatch.setattr(volume_gpu, "support_uniforms", whole_box)
        with glcompat.create_context(W, H) as ctx:
            scene()
            before = ctx.read_pixels()
            draw_volume(plume, **kw)
            frames.append(ctx.read_pixels())
    assert (frames[0] != before).any(axis=-1).mean() > 0.05   # the gas shows
    assert np.array_equal(frames[0], frames[1])
