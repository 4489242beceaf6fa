"""``python -m glcompat.bench shading``: speed against error of what GL computes per vertex --
lighting and sphere-map texgen on spheres of growing tessellation, per vertex (GL's and Mesa's way)
and per fragment (glcompat's hints) -- and of fog on a receding plane, each against its float64
reference on the exact surface (glcompat.techniques.lighting); writes shading.md and shading.png."""
import time

import numpy as np

import glcompat
from . import constants as c
from .bench import pyplot, write_report

SIZE = 64
CENTRE, RADIUS = np.array([32.0, 32.0, -60.0]), 26.0
MATERIAL = dict(ambient=(0.2, 0.2, 0.2, 1), diffuse=(0.6, 0.4, 0.3, 1), specular=(0.9, 0.9, 0.9, 1),
                emission=(0, 0, 0, 1), shininess=40.0)
LIGHT = dict(position=(-0.4, 0.5, 1.0, 0.0), ambient=(0, 0, 0, 1), diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1),
             spot_cutoff=180.0, spot_direction=(0, 0, -1), spot_cos_cutoff=-1.0, spot_exponent=0.0,
             attenuation=(1.0, 0.0, 0.0))


def _sphere_pixels(inner):
    """Eye positions and normals of the exact sphere at the pixel centres (orthographic view), and
    the mask of pixels at least ``inner`` of the radius inside its outline."""
    yy, xx = np.mgrid[0:SIZE, 0:SIZE] + 0.5
    dx, dy = xx - CENTRE[0], yy - CENTRE[1]
    r2 = RADIUS ** 2 - dx ** 2 - dy ** 2
    mask = r2 > (inner * RADIUS) ** 2
    dz = np.sqrt(np.where(mask, r2, 0.0))
    n = np.stack([dx, dy, dz], -1) / RADIUS
    eye = np.stack([xx, yy, CENTRE[2] + dz], -1)
    return eye, n, mask


def _ortho_sphere(g, glu, slices, stacks):
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0, SIZE, 0, SIZE, 1, 200)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glTranslatef(*CENTRE)
    glu.gluSphere(glu.gluNewQuadric(), RADIUS, slices, stacks)


def _timed_frames(ctx, draw, frames):
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        draw()
        image = ctx.read_pixels()
        times.append(time.perf_counter() - start)
    return min(times) * 1e3, image[::-1].astype(np.float64)


def lighting_rows(ctx, stacks_list, frames):
    from .techniques.lighting import GLScene, lit
    from . import gl, glu

    eye, n, mask = _sphere_pixels(0.2)
    scene = GLScene([LIGHT], MATERIAL, (0.2, 0.2, 0.2, 1), False, False, {"enabled": False}, np.eye(4), np.eye(4),
                    (0, 0, SIZE, SIZE))
    reference = lit(eye[mask], n[mask], scene) * 255
    rows = []
    for hint, method in ((c.GL_DONT_CARE, "per vertex"), (c.GL_NICEST, "per fragment")):
        for stacks in stacks_list:
            def draw():
                gl.glHint(glcompat.LIGHTING_HINT, hint)
                gl.glEnable(c.GL_LIGHTING)
                gl.glEnable(c.GL_LIGHT0)
                gl.glLightfv(c.GL_LIGHT0, c.GL_POSITION, LIGHT["position"])
                gl.glLightfv(c.GL_LIGHT0, c.GL_AMBIENT, LIGHT["ambient"])
                for k in ("ambient", "diffuse", "specular", "emission"):
                    gl.glMaterialfv(c.GL_FRONT, getattr(c, f"GL_{k.upper()}"), MATERIAL[k])
                gl.glMaterialf(c.GL_FRONT, c.GL_SHININESS, MATERIAL["shininess"])
                _ortho_sphere(gl, glu, 2 * stacks, stacks)
            ms, image = _timed_frames(ctx, draw, frames)
            err = np.abs(image[mask][:, :3] - reference[:, :3])
            rows.append(dict(study="lighting", method=method, setting=f"{2 * stacks}x{stacks}", ms=ms,
                             mean=float(err.mean()), p99=float(np.percentile(err, 99))))
    gl.glDisable(c.GL_LIGHTING)
    return rows


def texgen_rows(ctx, stacks_list, frames):
    from . import gl, glu

    eye, n, mask = _sphere_pixels(0.5)   # away from the rim, where grazing reflections magnify any error
    u = eye / np.linalg.norm(eye, axis=-1, keepdims=True)
    r = u - 2 * (n * u).sum(-1, keepdims=True) * n
    m = 2 * np.sqrt(r[..., 0] ** 2 + r[..., 1] ** 2 + (r[..., 2] + 1) ** 2)
    expected = (np.stack([r[..., 0] / m + 0.5, r[..., 1] / m + 0.5], -1) * 256 - 0.5)[mask]   # in texels
    ramp = np.arange(256, dtype=np.uint8)
    gradient = np.stack([np.tile(ramp, (256, 1)), np.tile(ramp[:, None], (1, 256)), np.zeros((256, 256), np.uint8)], -1)
    texture = gl.glGenTextures(1)
    gl.glBindTexture(c.GL_TEXTURE_2D, texture)
    gl.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_RGB, 256, 256, 0, c.GL_RGB, c.GL_UNSIGNED_BYTE, gradient)
    for pname, value in ((c.GL_TEXTURE_MIN_FILTER, c.GL_LINEAR), (c.GL_TEXTURE_MAG_FILTER, c.GL_LINEAR),
                         (c.GL_TEXTURE_WRAP_S, c.GL_CLAMP_TO_EDGE), (c.GL_TEXTURE_WRAP_T, c.GL_CLAMP_TO_EDGE)):
        gl.glTexParameteri(c.GL_TEXTURE_2D, pname, value)
    gl.glTexEnvi(c.GL_TEXTURE_ENV, c.GL_TEXTURE_ENV_MODE, c.GL_REPLACE)
    rows = []
    for hint, method in ((c.GL_DONT_CARE, "per vertex"), (c.GL_NICEST, "per fragment")):
        for stacks in stacks_list:
            def draw():
                gl.glHint(glcompat.TEXGEN_HINT, hint)
                gl.glEnable(c.GL_TEXTURE_2D)
                for coord in (c.GL_S, c.GL_T):
                    gl.glTexGeni(coord, c.GL_TEXTURE_GEN_MODE, c.GL_SPHERE_MAP)
                gl.glEnable(c.GL_TEXTURE_GEN_S)
                gl.glEnable(c.GL_TEXTURE_GEN_T)
                _ortho_sphere(gl, glu, 2 * stacks, stacks)
            ms, image = _timed_frames(ctx, draw, frames)
            err = np.abs(image[mask][:, :2] - expected)
            rows.append(dict(study="sphere-map texgen", method=method, setting=f"{2 * stacks}x{stacks}", ms=ms,
                             mean=float(err.mean()), p99=float(np.percentile(err, 99))))
    for cap in (c.GL_TEXTURE_2D, c.GL_TEXTURE_GEN_S, c.GL_TEXTURE_GEN_T):
        gl.glDisable(cap)
    gl.glDeleteTextures([texture])
    return rows


def fog_rows(ctx, grids, frames):
    """A white plane receding from z -1 to -9 in fog of each mode, drawn as n x n quads, against
    GL's fog factor at each pixel's exact eye depth (errors in 1/255)."""
    from . import gl

    near, far = 1.0, 10.0
    yy, xx = np.mgrid[0:SIZE, 0:SIZE] + 0.5
    ndc_y = yy / SIZE * 2 - 1
    # the plane y = -1 seen through glFrustum(-1, 1, -1, 1, near, far): eye z from the pixel row
    z = np.where(ndc_y < 0, near / np.where(ndc_y < 0, ndc_y, -1.0), np.nan)   # y_eye / z_eye = -ndc_y / near
    inside = np.isfinite(z) & (z > -9.0) & (z < -1.0)
    rows = []
    for mode, name in ((c.GL_LINEAR, "linear"), (c.GL_EXP, "exp"), (c.GL_EXP2, "exp2")):
        d = np.abs(z[inside])
        f = (6.0 - d) / 5.0 if mode == c.GL_LINEAR else np.exp(-0.3 * d) if mode == c.GL_EXP else np.exp(-(0.3 * d) ** 2)
        expected = np.clip(f, 0, 1) * 255 + (1 - np.clip(f, 0, 1)) * 0.25 * 255
        for grid in grids:
            def draw():
                gl.glMatrixMode(c.GL_PROJECTION)
                gl.glLoadIdentity()
                gl.glFrustum(-1, 1, -1, 1, near, far)
                gl.glMatrixMode(c.GL_MODELVIEW)
                gl.glLoadIdentity()
                gl.glClear(c.GL_COLOR_BUFFER_BIT)
                gl.glDisable(c.GL_DEPTH_TEST)
                gl.glEnable(c.GL_FOG)
                gl.glFogi(c.GL_FOG_MODE, mode)
                gl.glFogf(c.GL_FOG_DENSITY, 0.3)
                gl.glFogf(c.GL_FOG_START, 1.0)
                gl.glFogf(c.GL_FOG_END, 6.0)
                gl.glFogfv(c.GL_FOG_COLOR, (0.25, 0.25, 0.25, 1.0))
                gl.glColor3f(1, 1, 1)
                zs = np.linspace(-1.0, -9.0, grid + 1)
                xs = np.linspace(-9.0, 9.0, grid + 1)
                gl.glBegin(c.GL_QUADS)
                for i in range(grid):
                    for j in range(grid):
                        for x, zz in ((xs[j], zs[i]), (xs[j + 1], zs[i]), (xs[j + 1], zs[i + 1]), (xs[j], zs[i + 1])):
                            gl.glVertex3f(x, -1.0, zz)
                gl.glEnd()
            ms, image = _timed_frames(ctx, draw, frames)
            err = np.abs(image[inside][:, 0] - expected)
            rows.append(dict(study=f"fog ({name})", method="per vertex coordinate, per fragment factor",
                             setting=f"{grid}x{grid} quads", ms=ms, mean=float(err.mean()),
                             p99=float(np.percentile(err, 99))))
    gl.glDisable(c.GL_FOG)
    return rows


def study(quick=False):
    stacks = (8, 16) if quick else (8, 16, 32, 64)
    frames = 2 if quick else 7
    with glcompat.create_context(SIZE, SIZE) as ctx:
        rows = lighting_rows(ctx, stacks, frames) + texgen_rows(ctx, stacks, frames)
        rows += fog_rows(ctx, (1, 4) if quick else (1, 4, 16), frames)
    return rows


def table(rows):
    lines = ["| study | method | setting | ms per frame | mean error | p99 error |", "|---|---|---|---:|---:|---:|"]
    lines += [f"| {r['study']} | {r['method']} | {r['setting']} | {r['ms']:.2f} | {r['mean']:.3f} | {r['p99']:.2f} |"
              for r in rows]
    return "\n".join(lines)


def run(out, quick=False):
    rows = study(quick)
    text = (f"Per-vertex against per-fragment computation at {SIZE} x {SIZE} pixels, against float64 references on "
            "the exact surface: lighting (error in 1/255 of the colour, outside the outer fifth of the radius), "
            "sphere-map texgen (error in texels of a 256-texel map, inside half the radius) and fog on a "
            "receding plane (1/255):\n\n" + table(rows))
    write_report(out, "shading", text, plot, rows)
    return rows


def plot(rows, path):
    plt = pyplot()
    if plt is None:
        return False
    studies = list(dict.fromkeys(r["study"].split(" (")[0] for r in rows))
    fig, axes = plt.subplots(1, len(studies), figsize=(5 * len(studies), 4), squeeze=False)
    for ax, name in zip(axes[0], studies):
        mine = [r for r in rows if r["study"].split(" (")[0] == name]
        for label in dict.fromkeys(f"{r['study']}: {r['method']}" for r in mine):
            line = [r for r in mine if f"{r['study']}: {r['method']}" == label]
            ax.plot([r["ms"] for r in line], [max(r["mean"], 1e-3) for r in line], marker="o", label=label)
            for r in line:
                ax.annotate(r["setting"], (r["ms"], max(r["mean"], 1e-3)), fontsize=6)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("time per frame, ms")
        ax.set_ylabel("mean error")
        ax.set_title(name)
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return True
