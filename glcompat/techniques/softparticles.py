"""Soft particles: billboards that fade where they come near the opaque geometry behind them, instead
of cutting a hard line through it -- the depth read that the fixed-function pipeline cannot do.

    with soft_particles(0.4):          # fade over the last 0.4 units in front of the scene
        style.draw(smoke_system)       # or: smoke(puff, soft=0.4).draw(smoke_system)

On entry, a custom pass (ctx.custom_pass()) copies the depth drawn so far and writes each pixel's
eye-space distance into a 16-bit texture (shaders/soft_depth.frag); inside the block, glcompat's own
fixed-function fragment shader -- texturing, fog, blending and all -- gets one line at its
``fragment_color`` hook, ``color.a *= soft_fade()`` (shaders/soft_particles.glsl): the fragment's
alpha times clamp((scene distance - fragment distance) / distance, 0, 1).  On exit the hook is what
it was before.
"""
import math
import weakref
from contextlib import contextmanager

import numpy as np

import glcompat
from glcompat.shadergen import Snippet

from .shaderpass import fullscreen, program, set_uniforms, shader_source

LIBRARY = shader_source("soft_particles.glsl")
HOOK = Snippet("color.a *= soft_fade();", LIBRARY, "soft particles")


def projection_uniforms(projection, viewport, depth_range):
    """The library's uniforms for a projection: the inverse's z and w rows, the viewport, the depth
    range, and soft_range, the distance of the far plane (the 16-bit texture's full scale)."""
    inverse = np.linalg.inv(np.asarray(projection, np.float64))
    far_point = inverse @ (0.0, 0.0, 1.0, 1.0)
    far = -far_point[2] / far_point[3] if far_point[3] != 0 else math.inf
    if not (math.isfinite(far) and far > 0):
        raise ValueError(f"soft particles need a projection with a far plane in front of the eye; "
                         f"its far plane is at distance {far}")
    return {"soft_inverse_z": tuple(inverse[2]), "soft_inverse_w": tuple(inverse[3]),
            "soft_viewport": tuple(float(v) for v in viewport), "soft_depth_range": tuple(depth_range),
            "soft_range": float(far)}


class _DepthPass:
    """Per context: the distance texture (a glcompat GL_LUMINANCE16 texture, so the hook can name
    it), and the framebuffer that writes it, made at first use."""

    def __init__(self, ctx):
        from glcompat import gl

        self.size = (ctx.width, ctx.height)
        self.texture = int(gl.glGenTextures(1))
        gl.glBindTexture(gl.GL_TEXTURE_2D, self.texture)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE16, *self.size, 0, gl.GL_LUMINANCE, gl.GL_UNSIGNED_SHORT,
                        None)
        for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_NEAREST)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 0)
        self.framebuffer = None

    def release(self):
        from glcompat import gl

        if self.framebuffer is not None:
            self.framebuffer.release()
        gl.glDeleteTextures([self.texture])

    def _target(self, p):
        if self.framebuffer is None:
            target = p.mgl.external_texture(p.texture(self.texture).glo, self.size, 1, 0, "nu2")
            self.framebuffer = p.mgl.framebuffer(color_attachments=[target])
        return self.framebuffer

    def capture(self, ctx):
        """Write the scene's distances now; returns the hook's uniforms."""
        import moderngl

        with ctx.custom_pass() as p:
            uniforms = projection_uniforms(p.projection, p.viewport, p.depth_range)
            depth = p.depth_texture()
            prog = program(p, "#version 330\n" + LIBRARY + shader_source("soft_depth.frag"))
            self._target(p).use()                # glcompat hands the texture over: its GL object is written
            set_uniforms(prog, dict(uniforms, soft_depth=0))
            depth.use(0)
            p.mgl.viewport = (0, 0, *self.size)
            p.mgl.disable(moderngl.DEPTH_TEST | moderngl.BLEND | moderngl.CULL_FACE)
            fullscreen(p, prog)
        return uniforms


_PASSES = weakref.WeakKeyDictionary()


def _depth_pass(ctx):
    found = _PASSES.get(ctx)
    if found is not None and found.size != (ctx.width, ctx.height):   # resized: a new texture
        found.release()
        found = None
    if found is None:
        found = _PASSES[ctx] = _DepthPass(ctx)
    return found


@contextmanager
def soft_particles(distance, ctx=None):
    """Inside the block, what glcompat draws fades out over ``distance`` (eye-space units) in front
    of the depth drawn before the block (of the current context, or ``ctx``)."""
    distance = float(distance)
    if not (math.isfinite(distance) and distance > 0):
        raise ValueError(f"soft particles fade over a distance > 0, got {distance!r}")
    ctx = ctx or glcompat.current_context()
    depth_pass = _depth_pass(ctx)
    uniforms = dict(depth_pass.capture(ctx), soft_distance=distance)
    before = ctx.hooks.get("fragment_color")
    ctx.set_shader_hook("fragment_color", HOOK, uniforms=uniforms, textures={"soft_scene": depth_pass.texture})
    try:
        yield
    finally:
        ctx.set_shader_hook("fragment_color", before)
