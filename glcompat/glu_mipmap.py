"""gluScaleImage, gluBuild1DMipmaps and gluBuild2DMipmaps as SGI's libGLU (the one Mesa ships)
computes them, in numpy.

* gluScaleImage widens every component to 16 bits (a byte b becomes b * 257), box-filters with
  fractional coverage (``scale_internal``), and narrows back (>> 8 for bytes).
* gluBuild2DMipmaps rounds each size to libGLU's "nearest power" of two, scales a non-power-of-two
  image in its own type with a coverage box filter, then makes each level the 2x2 box filter of the
  one above: (a + b + c + d + 2) / 4 in integers, (a + b + c + d) / 4 for floats; a 1-texel-wide
  level averages pairs.
* gluBuild1DMipmaps works on the 16-bit widened image and rescales each level from the one above.
"""
import numpy as np

from . import constants as c
from . import pixels as px

GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_INVALID_OPERATION = 100900, 100901, 100904


def nearest_power(value):
    """libGLU's nearestPower: 3 -> 4, 5 -> 4, 6 -> 8, 100 -> 64."""
    if value <= 0:
        return -1
    i = 1
    while True:
        if value == 1:
            return i
        if value == 3:
            return i * 4
        value >>= 1
        i *= 2


def compute_log(value):
    n = 0
    while value > 1:
        value >>= 1
        n += 1
    return n


def _sgi_coverage(n_in, n_out, clamp):
    """The weights libGLU's scale_internal_<type> gives each input texel, as its bookkeeping makes
    them: box edges stepped in float32 (integer part and fraction apart), and -- along y only --
    the last edge clamped to the last row.  That clamp is why libGLU's scaling drops the last row's
    share when the height keeps or divides evenly (a one-row image comes out black); glcompat does
    the same, so that its mipmaps are libGLU's."""
    conv = np.float32(n_in) / np.float32(n_out)
    conv_int = int(np.floor(conv))
    conv_frac = np.float32(conv - np.float32(conv_int))
    lo_i, lo_f, hi_i, hi_f = 0, np.float32(0), conv_int, conv_frac
    weights = np.zeros((n_out, n_in), np.float32)
    for i in range(n_out):
        if clamp and hi_i >= n_in:
            hi_i = n_in - 1
        if hi_i > lo_i:
            weights[i, lo_i] += np.float32(1) - lo_f
            weights[i, lo_i + 1:hi_i] += 1
            if hi_i < n_in:
                weights[i, hi_i] += hi_f
        else:
            weights[i, lo_i] += hi_f - lo_f
        lo_i, lo_f = hi_i, hi_f
        hi_i += conv_int
        hi_f = np.float32(hi_f + conv_frac)
        if hi_f > 1:
            hi_f = np.float32(hi_f - np.float32(1))
            hi_i += 1
    return weights, conv


def scale_in_type(image, w_out, h_out):
    """libGLU's scale_internal_<type>: (h, w, comps) in the client's type -> (h_out, w_out, comps)."""
    h_in, w_in = image.shape[:2]
    if w_in == 2 * w_out and h_in == 2 * h_out:
        return halve(image)
    wy, convy = _sgi_coverage(h_in, h_out, clamp=True)
    wx, convx = _sgi_coverage(w_in, w_out, clamp=False)
    totals = np.einsum("ij,jkc,lk->ilc", wy, image.astype(np.float32), wx, dtype=np.float32)
    out = totals / np.float32(convx * convy)
    if np.issubdtype(image.dtype, np.integer):
        info = np.iinfo(image.dtype)
        out = np.clip(np.trunc(out), info.min, info.max)  # C's float -> integer conversion
    return out.astype(image.dtype)


def halve(image):
    """One mipmap step: the 2x2 box filter, or the pair average of a one-texel-wide image."""
    h, w = image.shape[:2]
    integer = np.issubdtype(image.dtype, np.integer)
    v = image.astype(np.int64 if integer else np.float32)
    if w == 1 or h == 1:
        line = v.reshape(-1, v.shape[-1])
        pairs = line[0:len(line) // 2 * 2:2] + line[1:len(line) // 2 * 2:2]
        out = pairs // 2 if integer else pairs / np.float32(2)
        return out.reshape((h // 2 or 1), (w // 2 or 1), -1).astype(image.dtype)
    v = v[: h // 2 * 2, : w // 2 * 2]
    s = v[0::2, 0::2] + v[0::2, 1::2] + v[1::2, 0::2] + v[1::2, 1::2]
    out = (s + 2) // 4 if integer else s / np.float32(4)
    return out.astype(image.dtype)


# --- gluScaleImage's 16-bit path ------------------------------------------------------------------------

def to_ushort(components, gl_type):
    """libGLU's fill_image: components widened to 16 bits (its 'rough approximations' included)."""
    v = components.astype(np.int64)
    if gl_type == c.GL_UNSIGNED_BYTE:
        return (v * 257).astype(np.uint16)
    if gl_type == c.GL_BYTE:
        return (v * 516).astype(np.uint16)
    if gl_type == c.GL_UNSIGNED_SHORT:
        return v.astype(np.uint16)
    if gl_type == c.GL_SHORT:
        return (v * 2).astype(np.uint16)
    if gl_type == c.GL_UNSIGNED_INT:
        return (v >> 16).astype(np.uint16)
    if gl_type == c.GL_INT:
        return (v >> 15).astype(np.uint16)
    return (np.float32(65535) * components.astype(np.float32)).astype(np.int64).astype(np.uint16)


def from_ushort(values, gl_type):
    """libGLU's empty_image."""
    v = values.astype(np.int64)
    if gl_type == c.GL_UNSIGNED_BYTE:
        return (v >> 8).astype(np.uint8)
    if gl_type == c.GL_BYTE:
        return (v >> 9).astype(np.int8)
    if gl_type == c.GL_UNSIGNED_SHORT:
        return v.astype(np.uint16)
    if gl_type == c.GL_SHORT:
        return (v >> 1).astype(np.int16)
    if gl_type == c.GL_UNSIGNED_INT:
        return (v * 65537).astype(np.uint32)
    if gl_type == c.GL_INT:
        return ((v * 65537) >> 1).astype(np.int32)
    return (v.astype(np.float32) / np.float32(65535)).astype(np.float32)


def scale_ushort(image, w_out, h_out):
    """libGLU's scale_internal on 16-bit components, with wrap-around footprints, +0.5 rounding."""
    h_in, w_in = image.shape[:2]
    if w_in == 2 * w_out and h_in == 2 * h_out:
        return halve(image)
    wy = _centered_coverage(h_in, h_out)
    wx = _centered_coverage(w_in, w_out)
    totals = np.einsum("ij,jkc,lk->ilc", wy, image.astype(np.float32), wx, dtype=np.float32)
    area = np.outer(wy.sum(axis=1), wx.sum(axis=1)).astype(np.float32)[..., None]
    return np.trunc((totals + np.float32(0.5)) / area).astype(np.uint16)


def _centered_coverage(n_in, n_out):
    """scale_internal's box: centred on (j + 0.5) * conv, conv wide when shrinking, one texel wide
    when enlarging, indices wrapping around the image."""
    conv = np.float32(n_in) / np.float32(n_out)
    half = conv / np.float32(2) if n_in > n_out else np.float32(0.5)
    weights = np.zeros((n_out, n_in), np.float32)
    for j in range(n_out):
        centre = conv * np.float32(j + 0.5)
        lo, hi = centre - half, centre + half
        x = lo
        xi = int(np.floor(x))
        while x < hi:
            part = (hi - x) if hi < xi + 1 else (np.float32(xi + 1) - x)
            weights[j, (xi + n_in) % n_in] += part
            xi += 1
            x = np.float32(xi)
    return weights


def scale_image(fmt, w_in, h_in, type_in, data, w_out, h_out, type_out, unpack):
    """gluScaleImage: (return code, output bytes tightly packed)."""
    if 0 in (w_in, h_in, w_out, h_out):
        return 0, b""
    if min(w_in, h_in, w_out, h_out) < 0:
        return GLU_INVALID_VALUE, None
    if fmt not in px.FORMAT_LAYOUT or type_in not in px.TYPE_DTYPES or type_out not in px.TYPE_DTYPES:
        return GLU_INVALID_ENUM, None
    comps = px.unpack_image(px.as_buffer(data, type_in), unpack, w_in, h_in, 1, fmt, type_in)[0]
    wide = scale_ushort(to_ushort(comps, type_in), w_out, h_out)
    return 0, from_ushort(wide, type_out).tobytes()


def mipmap_levels_2d(image, width, height):
    """The levels gluBuild2DMipmaps makes from ``image`` (h, w, comps) in the client's type."""
    new_w, new_h = nearest_power(width), nearest_power(height)
    levels = max(compute_log(new_w), compute_log(new_h))
    current = image if (new_w, new_h) == (width, height) else scale_in_type(image, new_w, new_h)
    out = [current]
    for _ in range(levels):
        current = halve(current)
        out.append(current)
    return out


def mipmap_levels_1d(components, gl_type, width):
    """The levels gluBuild1DMipmaps makes: 16-bit widened, each rescaled from the one above."""
    new_w = nearest_power(width)
    levels = compute_log(new_w)
    current = to_ushort(components, gl_type)
    out = []
    for _ in range(levels + 1):
        if current.shape[1] != new_w:
            current = scale_ushort(current, new_w, 1)
        out.append(current)
        new_w = max(new_w // 2, 1)
    return out
