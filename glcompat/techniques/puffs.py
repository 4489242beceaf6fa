"""Puff images for billboards (9.12): the cross section of a puff of smoke with luminance and
alpha, or alpha alone for a vapor trail (9.13) -- round (radial_puff), from a file (load_puff), or
rendered from a gas of the solid space (gas_puff: the chapter's volume integral of a basic_gas
inside a sphere, self-shadowed by a light from above) -- and their upload (puff_texture).
"""
import numpy as np


def radial_puff(size=64, falloff=1.5, alpha_only=False):
    """A round puff (size, size, 2) uint8 luminance-alpha (or (size, size, 1) alpha alone): alpha
    (1 - r)^falloff, luminance from 200 at the rim to 255 at the centre, r the distance from the
    centre in units of the half-width."""
    if not isinstance(size, (int, np.integer)) or size < 2 or not falloff > 0:
        raise ValueError(f"radial_puff: size an int >= 2 and falloff > 0, got {size!r} and {falloff!r}")
    y, x = (np.mgrid[0:size, 0:size] + 0.5) / size * 2 - 1
    inside = np.clip(1 - np.hypot(x, y), 0.0, 1.0)
    alpha = np.round(inside ** falloff * 255).astype(np.uint8)
    if alpha_only:
        return alpha[..., None]
    return np.stack([np.round(200 + 55 * inside).astype(np.uint8), alpha], axis=-1)


def load_puff(path, alpha_only=False):
    """A puff image from a file (Pillow), rows bottom first as glTexImage2D takes them: luminance and
    alpha (h, w, 2), or with ``alpha_only`` the alpha (h, w, 1) -- an image without an alpha
    channel gives its luminance as the alpha."""
    from PIL import Image

    with Image.open(path) as image:
        bands = image.getbands()
        la = np.asarray(image.convert("LA"))
        if alpha_only:
            channel = la[..., 1] if "A" in bands or "transparency" in image.info else la[..., 0]
            la = channel[..., None]
    return np.ascontiguousarray(la[::-1])


def puff_texture(image, gl=None):
    """Upload a puff image as a 2-D texture of the current context: (h, w, 2) uint8 as
    GL_LUMINANCE_ALPHA, (h, w) or (h, w, 1) as GL_ALPHA; linear filtering, clamped to the edge
    (the rim must stay transparent).  Returns the texture's name."""
    if gl is None:
        from glcompat import gl
    g = gl
    image = np.asarray(image)
    if image.ndim == 2:
        image = image[..., None]
    if image.dtype != np.uint8 or image.ndim != 3 or image.shape[2] not in (1, 2) or min(image.shape[:2]) < 1:
        raise ValueError(f"a puff image is uint8 (h, w, 2) luminance-alpha or (h, w, 1) alpha, got "
                         f"{image.dtype} {image.shape}")
    fmt = g.GL_LUMINANCE_ALPHA if image.shape[2] == 2 else g.GL_ALPHA
    name = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, name)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, fmt, image.shape[1], image.shape[0], 0, fmt, g.GL_UNSIGNED_BYTE,
                   np.ascontiguousarray(image))
    for pname, value in ((g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR), (g.GL_TEXTURE_MAG_FILTER, g.GL_LINEAR),
                         (g.GL_TEXTURE_WRAP_S, g.GL_CLAMP_TO_EDGE), (g.GL_TEXTURE_WRAP_T, g.GL_CLAMP_TO_EDGE)):
        g.glTexParameteri(g.GL_TEXTURE_2D, pname, value)
    return int(name)


def gas_puff(gas=None, size=48, depth=None, extinction=6.0, ambient=0.45, alpha_only=False, backend="gpu"):
    """A puff rendered from a gas of the unit cube (default: glcompat.techniques.gas.SphericalGas)
    by the volume renderer (glcompat.techniques.volume.march), looking down -z through the cube:
    ``depth`` samples a ray (default ``size``), the exact quadrature (a sample's opacity
    1 - exp(-extinction rho dz)), each sample lit by ``ambient`` plus a light straight above
    attenuated by the gas between (shadow rays: self-shadowing).  The alpha is 1 - T and the
    luminance the light the gas sends, over its alpha.  Returns (size, size, 2) uint8
    luminance-alpha (rows bottom first), or the alpha alone; ``backend`` "gpu" (the current
    context) or "numpy" (the float64 reference)."""
    from .gas import SphericalGas
    from .volume import Light, march

    gas = SphericalGas() if gas is None else gas
    depth = size if depth is None else depth
    if not isinstance(size, (int, np.integer)) or size < 2 or not isinstance(depth, (int, np.integer)) or depth < 1:
        raise ValueError(f"gas_puff: size an int >= 2 and depth an int >= 1, got {size!r} and {depth!r}")
    if not (extinction > 0 and 0 <= ambient <= 1):
        raise ValueError(f"gas_puff: extinction > 0 and ambient in [0, 1], got {extinction!r} and {ambient!r}")
    across = (np.arange(size) + 0.5) / size
    y, x = np.meshgrid(across, across, indexing="ij")                 # rows bottom first
    origins = np.stack([x.ravel(), y.ravel(), np.full(x.size, 2.0)], axis=1)
    directions = np.broadcast_to((0.0, 0.0, -1.0), origins.shape)
    brightness, transmittance = march(origins, directions, gas, bounds=((0, 0, 0), (1, 1, 1)), tau=extinction,
                                      step=1.0 / depth, lights=[Light((0, 1, 0, 0), 1.0 - ambient)], ambient=ambient,
                                      shadows="rays", quadrature="exact", early_stop=0.0, backend=backend)
    alpha = (1.0 - transmittance).reshape(size, size)
    # extinction * B is the light sent, premultiplied by the alpha
    luminance = np.divide(extinction * brightness.reshape(size, size), alpha, out=np.ones_like(alpha),
                          where=alpha > 1e-9)
    a = np.round(np.clip(alpha, 0, 1) * 255).astype(np.uint8)
    if alpha_only:
        return a[..., None]
    return np.stack([np.round(np.clip(luminance, 0, 1) * 255).astype(np.uint8), a], axis=-1)


def tent_puff(size=65):
    """Alpha (size, size, 1) uint8, a tent (1 - |x|)(1 - |y|) on [-1, 1]^2 as GL_LINEAR samples it:
    billboards of edge 2h at the points of a grid of spacing h then sum to about 1 everywhere
    between them (a partition of unity), so a cloud of them interpolates a density across the view
    (see puffcloud).  The texel centres lie at x = (k + 1/2) / size * 2 - 1; each holds
    1 - |x| size / (size - 1), so that the outermost texels are 0 (the clamped border adds nothing)
    and, for an odd size, the middle one is 1 (the peak is exact; halfway between two centres the
    tents sum to 1 - 1 / (2 (size - 1)))."""
    if not isinstance(size, (int, np.integer)) or size < 3:
        raise ValueError(f"tent_puff: size an int >= 3, got {size!r}")
    x = (np.arange(size) + 0.5) / size * 2 - 1
    tent = np.clip(1 - np.abs(x) * size / (size - 1), 0.0, 1.0)
    return np.round(np.outer(tent, tent) * 255).astype(np.uint8)[..., None]
