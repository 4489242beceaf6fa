"""Bump mapping (9.7), rendering: the per-fragment program at the fragment_normal hook against the
float64 ray-cast reference (same GL lights, material and fog), against glcompat's own per-fragment
lighting with a flat bump, and tangent frames from a mesh's UV layout (mirrored UVs included)."""
import numpy as np
import pytest
import trimesh

import glcompat
from glcompat import gl, glu
from glcompat.techniques import bump_render as br
from glcompat.techniques.bump import HeightMap, ParametricSurface
from glcompat.techniques.lighting import camera
from glcompat.techniques.twopart import Sphere, two_part_uv

SIZE = 96
SPHERE = ParametricSurface.sphere(1.0)


def ripples(amplitude, texels=128):
    return HeightMap.from_function(lambda u, v: np.sin(12 * np.pi * u) * np.sin(6 * np.pi * v), texels).scaled(amplitude)


def lit_scene(fog=False, eye=(0, -4, 1.2)):
    """A perspective view of the unit sphere, two lights (one positional, attenuated, a spotlight),
    specular material, optional linear fog: GL state the bumped sphere must be lit with."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.3, 0.4, 0.9, 1))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, 0.3)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, (-0.6, 0.3, -0.7))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 50)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, 3)
    camera(gl, glu, eye, lights=[(gl.GL_LIGHT0, (-0.5, 0.6, 1, 0)),       # eye space, directional
                                 (gl.GL_LIGHT1, (2.0, -1.0, -1.0, 1))])   # eye space, positional
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.8, 0.3, 0.2, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 24)
    if fog:
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
        gl.glFogf(gl.GL_FOG_START, 3.0)
        gl.glFogf(gl.GL_FOG_END, 6.0)
        gl.glFogfv(gl.GL_FOG_COLOR, (0.2, 0.3, 0.5, 1))
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


def interior(hit, width=2):
    """The hit pixels at least ``width`` pixels inside the silhouette: there the tessellated mesh
    and the exact sphere cover the same pixels (at the silhouette a 128 x 64 mesh's edge is up to a
    pixel inside the sphere's)."""
    inner = hit.copy()
    for _ in range(width):
        inner[1:-1, 1:-1] &= inner[:-2, 1:-1] & inner[2:, 1:-1] & inner[1:-1, :-2] & inner[1:-1, 2:]
        inner[[0, -1], :] = inner[:, [0, -1]] = False
    return inner


def errors(image, expected, mask):
    e = np.abs(image[..., :3].astype(float) / 255 - expected[..., :3]).max(axis=2)[mask] * 255
    return e.mean(), np.percentile(e, 99), e.max()


@pytest.mark.parametrize("fog", [False, True])
def test_per_fragment_bump_matches_the_float64_ray_cast(fog):
    """Bound: mean < 0.75/255 and 99th percentile < 3/255 inside the silhouette.  The GPU computes in
    float32 on a 128 x 64 mesh whose interpolated (u, v) and partials differ from the exact sphere's
    by the chord error (~1e-4); the 8-bit framebuffer rounds (0.5/255).  The worst pixels are at the
    poles, where the mesh's fan of thin triangles carries (u, v) least accurately."""
    with glcompat.create_context(SIZE, SIZE):
        lit_scene(fog)
        height = br.HeightTexture(ripples(0.03))
        br.draw_bumped(br.tessellate(SPHERE, 128, 64), height)
        image = glcompat.current_context().read_pixels()
        expected, hit = br.reference_image(SPHERE, height.quantized, SIZE, SIZE)
        flat, _ = br.reference_image(SPHERE, ripples(0.0), SIZE, SIZE)
    mean, p99, worst = errors(image, expected, interior(hit))
    print(f"fog={fog}: per-fragment bump vs float64 ray cast: mean {mean:.2f}/255, p99 {p99:.2f}/255, max {worst:.0f}/255")
    assert mean < 0.75 and p99 < 3.0
    assert errors(image, flat, interior(hit))[0] > 3 * mean   # the bumps are really there


def test_no_crack_at_the_height_maps_wrap():
    """Looking at the seam (u = 0 = 1, the +x meridian), where the mesh's doubled vertices meet and
    the height texture wraps (GL_REPEAT): the pixels along the seam agree with the float64 reference
    as well as the rest do (mean within 0.75/255 of the seam's 3-pixel band; no crack)."""
    with glcompat.create_context(SIZE, SIZE):
        lit_scene(eye=(4, 0.0, 0.6))
        height = br.HeightTexture(ripples(0.03))
        br.draw_bumped(br.tessellate(SPHERE, 128, 64), height)
        image = glcompat.current_context().read_pixels()
        expected, hit = br.reference_image(SPHERE, height.quantized, SIZE, SIZE)
    inner = interior(hit)
    seam = np.zeros_like(inner)
    seam[:, SIZE // 2 - 1:SIZE // 2 + 2] = True   # the +x meridian projects to the middle column
    at_seam, elsewhere = errors(image, expected, inner & seam), errors(image, expected, inner & ~seam)
    print(f"seam band: mean {at_seam[0]:.2f}/255, max {at_seam[2]:.0f}/255; elsewhere mean {elsewhere[0]:.2f}/255")
    assert at_seam[0] < elsewhere[0] + 0.75 and at_seam[1] < 3.0


def test_a_flat_bump_is_glcompats_own_per_fragment_lighting():
    """Height 0: the hook's normal is the interpolated one, so the image is the fixed-function
    per-fragment lighting (LIGHTING_HINT GL_NICEST) of the same mesh, to rounding (1/255)."""
    mesh = br.tessellate(SPHERE, 48, 24)
    images = []
    for bumped in (True, False):
        with glcompat.create_context(SIZE, SIZE) as ctx:
            lit_scene(fog=True)
            if bumped:
                br.draw_bumped(mesh, br.HeightTexture(ripples(0.0, 8)))
            else:
                gl.glHint(glcompat.LIGHTING_HINT, gl.GL_NICEST)
                br.draw_vertex_bumped(mesh, mesh.normals)
            images.append(ctx.read_pixels().astype(int))
    assert images[1][..., :3].any()
    assert np.abs(images[0] - images[1]).max() <= 1


def test_per_vertex_bumps_are_as_coarse_as_the_mesh():
    """GL's own way, normals bumped on the CPU at the vertices and lit per vertex: on a 64 x 32 mesh
    the ripples (6 x 3 periods) are resolved only roughly, so the error from the float64 reference is
    several times the per-fragment program's."""
    bump = ripples(0.03)
    mesh = br.tessellate(SPHERE, 64, 32)
    with glcompat.create_context(SIZE, SIZE) as ctx:
        lit_scene()
        br.draw_vertex_bumped(mesh, SPHERE.bumped_normal(bump, *mesh.uv.T))
        per_vertex = ctx.read_pixels()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        height = br.HeightTexture(bump)
        br.draw_bumped(mesh, height)
        per_fragment = ctx.read_pixels()
        expected, hit = br.reference_image(SPHERE, height.quantized, SIZE, SIZE)
    inner = interior(hit)
    v, f = errors(per_vertex, expected, inner), errors(per_fragment, expected, inner)
    print(f"per vertex mean {v[0]:.2f}/255 p99 {v[1]:.1f}; per fragment mean {f[0]:.2f}/255 p99 {f[1]:.1f}")
    assert v[0] > 2 * f[0]


def test_mesh_tangents_from_the_uv_layout_match_the_surface_partials():
    """An icosphere with two-part sphere UVs (seams split): per-vertex P_u, P_v from the UV layout
    point along the sphere's own partials; the direction error is the mesh's facet error (~0.1 rad on a
    subdivision-3 icosphere, away from the poles where P_u vanishes)."""
    uvmesh = two_part_uv(trimesh.creation.icosphere(3), Sphere(), "surface normal").mesh
    mesh = br.from_trimesh(uvmesh)
    keep = (mesh.uv[:, 1] > 0.15) & (mesh.uv[:, 1] < 0.85)
    P_u, P_v = SPHERE.partials(*mesh.uv[keep].T)
    for got, want in ((mesh.P_u[keep], P_u), (mesh.P_v[keep], P_v)):
        cos = np.einsum("ij,ij->i", got, want) / np.linalg.norm(got, axis=1) / np.linalg.norm(want, axis=1)
        assert np.percentile(np.arccos(np.clip(cos, -1, 1)), 95) < 0.15
    with pytest.raises(ValueError, match="no texture coordinates"):
        br.from_trimesh(trimesh.creation.icosphere(1))


def mirrored_plane(n=8):
    """A plane in z = 0 over [-1, 1]^2 whose right half reuses the left half's texture mirrored:
    (positions, faces, the mirrored layout u = 1 - |x|, the straight layout u = (x + 1) / 2), with
    v = (y + 1) / 2 in both."""
    x, y = np.meshgrid(np.linspace(-1, 1, n + 1), np.linspace(-1, 1, n + 1))
    positions = np.stack([x.ravel(), y.ravel(), 0 * x.ravel()], 1)
    a = (np.arange(n)[:, None] * (n + 1) + np.arange(n)[None, :]).ravel()
    faces = np.concatenate([np.stack([a, a + 1, a + n + 2], 1), np.stack([a, a + n + 2, a + n + 1], 1)])
    v = (y.ravel() + 1) / 2
    return positions, faces, np.stack([1 - np.abs(x.ravel()), v], 1), np.stack([(x.ravel() + 1) / 2, v], 1)


HEIGHTS = np.random.default_rng(3).random((16, 16)) * 0.05
MIRRORED = HeightMap(HEIGHTS, wrap="clamp")                                             # on u = 1 - |x|
STRAIGHT = HeightMap(np.concatenate([HEIGHTS, HEIGHTS[:, ::-1]], axis=1), wrap="clamp")   # the same, on u = (x + 1) / 2


def test_mirrored_uvs_split_vertices_and_bump_the_same():
    """The shared column of vertices on the mirror line is split (each copy averages only faces of
    its own handedness), P_u flips on the mirrored half, and with the mesh's normals given the
    bumped normals equal those of the straight layout with the height map laid out straight."""
    n = 8
    positions, faces, uv, straight_uv = mirrored_plane(n)
    mesh = br.mesh_tangents(positions, faces, uv)
    assert len(mesh.positions) == len(positions) + (n + 1)   # the mirror line's column, doubled
    right = mesh.positions[:, 0] > 1e-9
    left = mesh.positions[:, 0] < -1e-9
    assert (mesh.P_u[right, 0] < 0).all() and (mesh.P_u[left, 0] > 0).all()
    np.testing.assert_allclose(np.abs(mesh.P_u[:, 0]), 1.0, atol=1e-12)   # the layout's 1 unit of u per unit x
    from glcompat.techniques.bump import perturbed_normal

    d, d_u, d_v = MIRRORED.derivatives(*mesh.uv.T)
    assert (perturbed_normal(mesh.P_u, mesh.P_v, d_u, d_v)[right, 2] < 0).all()   # P_u x P_v: inwards there
    mirrored = perturbed_normal(mesh.P_u, mesh.P_v, d_u, d_v, normal=mesh.normals)
    _, du2, dv2 = STRAIGHT.derivatives((mesh.positions[:, 0] + 1) / 2, mesh.uv[:, 1])
    straight = perturbed_normal(np.tile([2.0, 0, 0], (len(mesh.uv), 1)), mesh.P_v, du2, dv2)
    inner = np.abs(mesh.positions[:, 0]) < 0.9   # away from the clamped edges
    np.testing.assert_allclose(mirrored[inner], straight[inner], atol=1e-12)


def test_the_per_fragment_program_follows_a_mirrored_layout():
    """The same plane drawn bumped through the fragment_normal hook with the mirrored layout and with
    the straight one: the program flips the bump's tangent terms where P_u x P_v points against the
    normal, so the two images agree (1/255: float32 interpolation of different (u, v))."""
    positions, faces, uv, straight_uv = mirrored_plane(16)
    images = []
    for layout, heights in ((uv, MIRRORED), (straight_uv, STRAIGHT)):
        with glcompat.create_context(SIZE, SIZE) as ctx:
            lit_scene(eye=(0.3, -1.6, 2.2))
            br.draw_bumped(br.mesh_tangents(positions, faces, layout), br.HeightTexture(heights.scaled(0.4)))
            images.append(ctx.read_pixels().astype(int))
    flat = images[1][..., :3]
    assert flat.std() > 5   # the bumps show
    assert np.abs(images[0] - images[1]).max() <= 1


def test_huge_bumps_are_clamped_on_the_gpu_as_in_float64():
    """The first-order normal keeps |P_u x P_v| along n, so it tilts towards the horizon but never
    past it; with slopes of thousands (amplitude 300 on the unit sphere) many reach the clamp at
    HORIZON, on the GPU as in float64, and the images still agree (mean < 2/255; no NaN speckle).
    The exact normal of so displaced a surface really turns over (d < -1 inverts the sphere's
    tangents): flip='raise' reports it."""
    with glcompat.create_context(SIZE, SIZE) as ctx:
        lit_scene()
        height = br.HeightTexture(ripples(300.0))
        br.draw_bumped(br.tessellate(SPHERE, 128, 64), height)
        image = ctx.read_pixels()
        expected, hit = br.reference_image(SPHERE, height.quantized, SIZE, SIZE)
    mean, p99, _ = errors(image, expected, interior(hit))
    print(f"amplitude 300: mean {mean:.2f}/255, p99 {p99:.1f}/255")
    assert mean < 2.0
    u, v = (np.random.default_rng(1).uniform(0.1, 0.9, 2000) for _ in range(2))
    along = np.einsum("ij,ij->i", SPHERE.bumped_normal(height.quantized, u, v), SPHERE.normal(u, v))
    assert (along <= 1.0001e-3).mean() > 0.5   # most normals sit at the clamp
    with pytest.raises(ValueError, match="to the back of the surface"):
        SPHERE.bumped_normal(ripples(1.5), u, v, exact=True, flip="raise")


def test_draw_bumped_needs_lighting_and_the_reference_a_ray():
    with glcompat.create_context(8, 8):
        with pytest.raises(ValueError, match="enable GL_LIGHTING"):
            br.draw_bumped(br.tessellate(SPHERE, 4, 2), br.HeightTexture(ripples(0.01, 4)))
        with pytest.raises(ValueError, match="no ray intersection"):
            br.reference_image(ParametricSurface.torus(), ripples(0.01, 4), 8, 8)
    with pytest.raises(ValueError, match="at least 1 x 1"):
        br.tessellate(SPHERE, 0, 4)
