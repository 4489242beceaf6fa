"""The Context: a headless core-profile GL context, its offscreen framebuffer and the emulated state.

``create_context`` makes one current; ``make_current`` switches; every GL call acts on the calling
thread's current one.  As in GL, a context is current per thread and in one thread at a time: its
current vertex values and open glBegin batch belong to it (``Context.immediate``), and a call from a
thread where no context is current is a ContextError.  The framebuffer is RGBA8 colour with a 24-bit depth / 8-bit stencil
texture (custom passes sample it; see renderpass).
"""
import ctypes
import threading

import moderngl
import numpy as np

from . import constants as c
from .backends import create_loader, release_current
from .errors import ContextError, NoContext
from .matrix import MatrixStack
from .rawgl import RawGL
from .pixels import UnpackState
from .state import MAX_TEXTURE_UNITS, State
from .textures import TextureStore
from .glapi.vertex import Immediate

MAX_SIZE = 16384


class _NativePool:
    """Closed headless contexts' native GL contexts (with their moderngl context), handed to the
    next create_context of the same backend.  Making a moderngl context leaks ~40 KB of its own
    each time (moderngl 5.13's create_context), and a new EGL context costs milliseconds: reusing
    them keeps a program that makes thousands of contexts flat.  A closed context has freed every
    GL object of its own first (Context.close), and a new one resets what GL state it assumes."""

    SIZE = 2   # per backend

    def __init__(self):
        self._lock = threading.Lock()
        self._free = {}

    def take(self, backend):
        names = ["egl", "osmesa"] if backend == "auto" else [backend]
        with self._lock:
            for name in names:
                if self._free.get(name):
                    return self._free[name].pop()
        return None

    def drain(self):
        """Release every kept native context (a later create_context makes a new one)."""
        with self._lock:
            entries = [e for free in self._free.values() for e in free]
            self._free.clear()
        for _backend, loader, _native, mgl, _raw in entries:
            loader.__enter__()
            mgl.release()
            loader.release()

    def give(self, entry):
        """Keep ``entry`` = (backend, loader, native query, mgl, raw) if there is room: True."""
        with self._lock:
            free = self._free.setdefault(entry[0], [])
            if len(free) >= self.SIZE:
                return False
            free.append(entry)
            return True


NATIVE_POOL = _NativePool()


class _ThreadCurrent(threading.local):
    ctx = None     # the calling thread's current Context
    guard = None   # releases it when the thread ends (see _ReleaseAtExit)


class _ReleaseAtExit:
    """Kept in the thread-local: dropped when its thread ends, in that thread, it releases the
    native context the thread left current -- EGL and OSMesa keep a context bound to a thread that
    ended, and no other thread could make it current again."""

    def __init__(self, ctx):
        self.ctx = ctx

    def __del__(self):
        ctx = self.ctx
        try:
            # the ending thread runs this as a dummy thread: compare idents, not Thread objects
            if ctx.thread is not None and ctx.thread.ident == threading.get_ident() and not ctx.closed:
                ctx.release_native()
                ctx.thread = None
        except Exception:   # interpreter shutdown: nothing left to release
            pass


_thread = _ThreadCurrent()


def no_context_message():
    return (f"no current glcompat context in this thread ({threading.current_thread().name}): call "
            "glcompat.create_context() first.  A context is current per thread, as in GL: to use one "
            "made in another thread, call glcompat.make_current(None) there and make_current(ctx) here")


def current():
    """The calling thread's current Context (a ContextError if there is none)."""
    ctx = _thread.ctx
    if ctx is None:
        from .glapi import vertex

        vertex.note_thread()   # from now on the hot path looks up this thread's context too
        raise NoContext(no_context_message())
    return ctx


def current_or_none():
    return _thread.ctx


def make_current(ctx):
    """Make ``ctx`` the context the calling thread's GL calls act on (None: none).  A context is
    current in at most one thread at a time, as in GL: a context current in another thread is a
    ContextError until that thread releases it with make_current(None)."""
    from .glapi import vertex

    if ctx is not None and not isinstance(ctx, Context):
        raise TypeError(f"make_current takes a glcompat Context or None, got {type(ctx).__name__}")
    if ctx is not None and ctx.closed:
        raise ContextError("make_current: this context was closed")
    me = threading.current_thread()
    if ctx is not None and ctx.held_elsewhere():
        raise ContextError(f"make_current: this context is current in another thread ({ctx.thread.name}); "
                           "call glcompat.make_current(None) there first")
    old = _thread.ctx
    if old is ctx and ctx is not None:
        ctx.activate()
        return ctx
    if old is not None:
        if not old.closed:
            old.renderer.flush()
            if ctx is None:
                old.release_native()
        old.thread = None
    _thread.ctx = ctx
    vertex.bind(ctx.immediate if ctx is not None else None)
    _thread.guard = _ReleaseAtExit(ctx) if ctx is not None else None
    if ctx is not None:
        ctx.thread = me
        ctx.activate()
        ctx.renderer.rebind()
    return ctx


def orient(raw, flipped):
    """Tell GL whether the bound framebuffer's rows are stored top first: clip control's origin
    (where the driver has glClipControl), and the point sprites' (gl_PointCoord's t runs from GL's
    top, whichever way the rows are kept)."""
    if raw.glClipControl is not None:
        raw.glClipControl(c.GL_UPPER_LEFT if flipped else c.GL_LOWER_LEFT, c.GL_NEGATIVE_ONE_TO_ONE)
    raw.glPointParameteri(c.GL_POINT_SPRITE_COORD_ORIGIN, c.GL_LOWER_LEFT if flipped else c.GL_UPPER_LEFT)


def create_context(width=256, height=256, backend="auto", loader=None, flip_y=False):
    """A new Context of ``width`` x ``height`` pixels, made current.  ``backend``: 'auto', 'egl'
    (moderngl on headless EGL) or 'osmesa' (Mesa's OSMesa through ctypes); 'window' with the
    ``loader`` of a window's current context (glcompat.glut makes those).

    ``flip_y``: rasterize as Mesa does into a window-system framebuffer, which it keeps upside
    down (rows top first, its FlipY).  GL's results are the same either way but where a
    primitive's edge or a texel boundary falls exactly on a pixel centre: the float arithmetic
    then rounds the other way.  glcompat's GLUT windows use it, so that programs draw what they
    draw in a freeglut window on Mesa; every read and write of pixels sees GL's orientation.  It
    needs glClipControl (GL 4.5 or ARB_clip_control); without it the context keeps GL's order
    (``ctx.flip_y`` says which it got)."""
    ctx = Context(width, height, backend, loader, flip_y)
    make_current(ctx)
    return ctx


class Context:
    def __init__(self, width, height, backend="auto", loader=None, flip_y=False):
        from .renderer import Renderer

        _check_size(width, height)
        self.flip_y = bool(flip_y)
        self.rows_flipped = False   # the framebuffer's rows are top first now (flip_y, outside custom passes)
        pooled = NATIVE_POOL.take(backend) if loader is None else None
        if pooled is not None:
            self.backend, self.loader, self._native_current, self.mgl, self.raw = pooled
        else:
            if loader is not None:  # a window's context, made by its toolkit
                self.backend, self.loader, self._native_current = backend, loader, loader.current_native
            else:
                self.backend, self.loader, self._native_current = create_loader(backend)
            self.mgl = moderngl.create_context(standalone=True, context=self.loader, require=330)
            self.raw = RawGL(self.loader)
        if self.raw.glClipControl is None:   # GL before 4.5 without ARB_clip_control: rows bottom first
            self.flip_y = False
        self._pooled = loader is None   # headless: its native context may serve the next one
        self._at_close = []
        self.closed = False
        self._native = None
        self.activate()
        self.width, self.height = int(width), int(height)
        self.state = State()
        self.state.viewport.viewport = (0, 0, self.width, self.height)
        self.state.scissor.box = (0, 0, self.width, self.height)
        # Mesa's depths (GL asks for at least 32, 2 and 2), so that overflow happens where it does there.
        self.texture_stacks = [MatrixStack(10) for _ in range(MAX_TEXTURE_UNITS)]  # one per unit
        self.stacks = {c.GL_MODELVIEW: MatrixStack(32), c.GL_PROJECTION: MatrixStack(32),
                       c.GL_TEXTURE: self.texture_stacks[0]}  # GL_TEXTURE: the active unit's
        self.unpack, self.pack = UnpackState(), UnpackState()
        self.textures = TextureStore(self.raw)
        self.attrib_stack = []
        self.error = c.GL_NO_ERROR
        self.error_message = ("", "")
        self.in_begin = False
        self.begin_batch = None
        self.compiling = None      # the DisplayList being compiled by glNewList, if any
        self.render_mode = c.GL_RENDER   # glRenderMode: GL_SELECT draws hits instead of pixels
        self.lists = {}            # display list name -> DisplayList
        self.recorded = {}         # shapes drawn as recorded lists (see glapi.lists.replay_recorded)
        self.recorded_seen = set()  # ... and the keys drawn once so far
        self.list_base = 0
        self.list_depth = 0
        self.begin_mode = None
        self.begin_start = 0
        self.immediate = Immediate(self)   # current vertex values, and where glVertex puts vertices
        self.hooks = {}            # shader hook point -> Snippet (see set_shader_hook)
        self.hook_uniforms = {}    # uniform name -> value, for the hook snippets
        self.hook_textures = {}    # sampler uniform name -> glcompat texture name
        self.thread = None         # the threading.Thread this context is current in
        self.in_pass = False       # inside custom_pass(): glcompat's own GL calls are refused
        self.programs = None       # GLSL shader and program objects (glapi.programs), made at first use
        self.program = None        # the ProgramObject in use (glUseProgram), None: fixed function
        self._fbo = None
        self._make_framebuffer()
        self.renderer = Renderer(self)
        if pooled is not None:   # GL state the last user of the native context may have left
            from .renderpass import _reset_foreign_state

            _reset_foreign_state(self)

    def activate(self):
        """Make our native context current again if other code (another GL library in the same
        process) made its own current; cheap enough for every flush."""
        native = self._native_current()
        if native != self._native or native is None:
            self.loader.__enter__()
            self._native = self._native_current()

    def held_elsewhere(self):
        """Is this context current in another thread that still runs?  (A thread that ended without
        make_current(None) released it by ending, as a GL context goes with its thread.)"""
        t = self.thread
        return t is not None and t is not threading.current_thread() and t.is_alive()

    def release_native(self):
        """No native context current in the calling thread (make_current(None))."""
        release_current(self.loader)
        self._native = None

    # --- framebuffer -------------------------------------------------------------------------

    def _framebuffer_objects(self):
        """(framebuffer, colour renderbuffer, depth texture) of a new framebuffer of this size: RGBA8
        colour in a renderbuffer, depth and stencil in a GL_DEPTH24_STENCIL8 texture; left bound."""
        raw = self.raw
        color = ctypes.c_uint()
        raw.glGenRenderbuffers(1, ctypes.byref(color))
        raw.glBindRenderbuffer(c.GL_RENDERBUFFER, color.value)
        raw.glRenderbufferStorage(c.GL_RENDERBUFFER, c.GL_RGBA8, self.width, self.height)
        depth = self._depth_stencil_texture()
        fbo = ctypes.c_uint()
        raw.glGenFramebuffers(1, ctypes.byref(fbo))
        raw.glBindFramebuffer(c.GL_FRAMEBUFFER, fbo.value)
        raw.glFramebufferRenderbuffer(c.GL_FRAMEBUFFER, c.GL_COLOR_ATTACHMENT0, c.GL_RENDERBUFFER, color.value)
        raw.glFramebufferTexture2D(c.GL_FRAMEBUFFER, c.GL_DEPTH_STENCIL_ATTACHMENT, c.GL_TEXTURE_2D, depth, 0)
        return fbo.value, color.value, depth

    def _make_framebuffer(self):
        """glcompat's framebuffer (see _framebuffer_objects): its depth texture is what custom passes
        can sample (see renderpass)."""
        raw = self.raw
        self._fbo, self._color_rbo, self.depth_texture_glo = self._framebuffer_objects()
        status = raw.glCheckFramebufferStatus(c.GL_FRAMEBUFFER)
        if status != c.GL_FRAMEBUFFER_COMPLETE:
            raise ContextError(f"the offscreen framebuffer is incomplete (status 0x{status:04X})")
        self.rows_flipped = self.flip_y
        self._snapshot = None          # (framebuffer, depth texture) of depth_snapshot, made on demand
        self._flip_scratch = None      # (framebuffer, colour renderbuffer, depth texture) of flip_rows
        self._mgl_framebuffer = None
        # Cleared as a new window's buffers are: colour 0, depth 1, stencil 0.
        raw.glColorMask(1, 1, 1, 1); raw.glDepthMask(1); raw.glStencilMask(0xFF)
        raw.glDisable(c.GL_SCISSOR_TEST)
        raw.glClearColor(0, 0, 0, 0); raw.glClearDepth(1.0); raw.glClearStencil(0)
        raw.glClear(c.GL_COLOR_BUFFER_BIT | c.GL_DEPTH_BUFFER_BIT | c.GL_STENCIL_BUFFER_BIT)

    def _depth_stencil_texture(self):
        raw = self.raw
        name = ctypes.c_uint()
        raw.glGenTextures(1, ctypes.byref(name))
        raw.glBindTexture(c.GL_TEXTURE_2D, name.value)
        raw.glTexImage2D(c.GL_TEXTURE_2D, 0, c.GL_DEPTH24_STENCIL8, self.width, self.height, 0,
                         c.GL_DEPTH_STENCIL, c.GL_UNSIGNED_INT_24_8, None)
        for pname, value in ((c.GL_TEXTURE_MIN_FILTER, c.GL_NEAREST), (c.GL_TEXTURE_MAG_FILTER, c.GL_NEAREST),
                             (c.GL_TEXTURE_WRAP_S, c.GL_CLAMP_TO_EDGE), (c.GL_TEXTURE_WRAP_T, c.GL_CLAMP_TO_EDGE),
                             (c.GL_TEXTURE_MAX_LEVEL, 0)):
            raw.glTexParameteri(c.GL_TEXTURE_2D, pname, value)
        raw.glBindTexture(c.GL_TEXTURE_2D, 0)
        return name.value

    def depth_snapshot(self):
        """A copy of the depth-stencil buffer as it is now, in a texture of its own (its GL name)."""
        raw = self.raw
        if self._snapshot is None:
            tex = self._depth_stencil_texture()
            fbo = ctypes.c_uint()
            raw.glGenFramebuffers(1, ctypes.byref(fbo))
            raw.glBindFramebuffer(c.GL_FRAMEBUFFER, fbo.value)
            raw.glFramebufferTexture2D(c.GL_FRAMEBUFFER, c.GL_DEPTH_STENCIL_ATTACHMENT, c.GL_TEXTURE_2D, tex, 0)
            self._snapshot = (fbo.value, tex)
        fbo, tex = self._snapshot
        raw.glBindFramebuffer(c.GL_READ_FRAMEBUFFER, self._fbo)
        raw.glBindFramebuffer(c.GL_DRAW_FRAMEBUFFER, fbo)
        scissor = raw.glIsEnabled(c.GL_SCISSOR_TEST)   # the blit obeys the scissor: off for it
        raw.glDisable(c.GL_SCISSOR_TEST)
        raw.glBlitFramebuffer(0, 0, self.width, self.height, 0, 0, self.width, self.height,
                              c.GL_DEPTH_BUFFER_BIT | c.GL_STENCIL_BUFFER_BIT, c.GL_NEAREST)
        if scissor:
            raw.glEnable(c.GL_SCISSOR_TEST)
        self.bind_framebuffer()
        return tex

    @property
    def framebuffer_glo(self):
        """The GL name of the framebuffer object glcompat draws into (in a flip_y context its rows
        are stored top first outside custom passes: see create_context)."""
        return self._fbo

    def moderngl_framebuffer(self):
        """Our framebuffer as a moderngl Framebuffer (not to be released: glcompat owns it)."""
        if self._mgl_framebuffer is None:
            self._mgl_framebuffer = self.mgl.detect_framebuffer(self._fbo)
            self.bind_framebuffer()
        return self._mgl_framebuffer

    def _free_framebuffer(self):
        if self._fbo:
            raw = self.raw
            raw.glBindFramebuffer(c.GL_FRAMEBUFFER, 0)
            scratch = self._flip_scratch
            fbos = [self._fbo] + ([self._snapshot[0]] if self._snapshot else []) + ([scratch[0]] if scratch else [])
            textures = [self.depth_texture_glo] + ([self._snapshot[1]] if self._snapshot else []) + \
                ([scratch[2]] if scratch else [])
            rbos = [self._color_rbo] + ([scratch[1]] if scratch else [])
            raw.glDeleteFramebuffers(len(fbos), (ctypes.c_uint * len(fbos))(*fbos))
            raw.glDeleteTextures(len(textures), (ctypes.c_uint * len(textures))(*textures))
            raw.glDeleteRenderbuffers(len(rbos), (ctypes.c_uint * len(rbos))(*rbos))
            self._flip_scratch = None
            self._fbo = None

    def bind_framebuffer(self):
        self.raw.glBindFramebuffer(c.GL_FRAMEBUFFER, self._fbo)

    def flush(self):
        """Draw everything glcompat has buffered (immediate-mode batches), as a state change does."""
        self._check_open("flush")
        self.renderer.flush()

    def set_shader_hook(self, point, snippet=None, uniforms=None, textures=None):
        """Put ``snippet`` (a glcompat.shadergen.Snippet) at hook ``point`` of the fixed-function
        shaders (see shadergen.HOOKS), or take it away (None).  ``uniforms``: values for the
        snippet's uniforms (floats, tuples, matrices; ints for int uniforms); ``textures``: sampler
        uniform name -> glcompat texture name, bound with its GL 1.x sampler state.  The snippet is
        part of the shader key, so drawing with and without it are two programs, both cached."""
        from .glapi.common import commit
        from .shadergen import HOOKS, Snippet

        self._check_open("set_shader_hook")
        if point not in HOOKS:
            raise ValueError(f"set_shader_hook: point must be one of {', '.join(HOOKS)}; got {point!r}")
        if snippet is not None and not isinstance(snippet, Snippet):
            raise TypeError(f"set_shader_hook: snippet must be a glcompat.shadergen.Snippet or None, "
                            f"got {type(snippet).__name__}")
        if self.in_begin:
            raise ContextError("set_shader_hook: not allowed between glBegin and glEnd")
        commit(self)
        if snippet is None:
            self.hooks.pop(point, None)
            return
        self._compile_check(point, snippet)
        self.hooks[point] = snippet
        self.hook_uniforms.update(uniforms or {})
        self.hook_textures.update({k: int(v) for k, v in (textures or {}).items()})

    def _compile_check(self, point, snippet):
        """Compile the fixed-function shaders with ``snippet`` at ``point`` (lit, so that a normal
        hook is in), so that GLSL errors show here, naming the hook, and not at some later flush."""
        import dataclasses

        from .assembly import TRIANGLE_CLASS
        from .shadergen import key_for, sources

        key = key_for(self, TRIANGLE_CLASS)
        key = dataclasses.replace(key, lighting=True, lights=key.lights or ((False, False, False),),
                                  per_fragment_lighting=key.per_fragment_lighting or point == "fragment_normal",
                                  hooks=((point, snippet),))
        vs, fs = sources(key)
        try:
            self.mgl.program(vertex_shader=vs, fragment_shader=fs).release()
        except moderngl.Error as exc:
            raise ValueError(f"set_shader_hook({point!r}): the snippet{' ' + repr(snippet.name) if snippet.name else ''} "
                             f"does not compile: {exc}") from None

    def set_hook_uniforms(self, **values):
        """New values for hook snippets' uniforms (the next draw writes them; the key stands)."""
        from .glapi.common import UNIFORMS, commit

        self._check_open("set_hook_uniforms")
        if self.in_begin:
            raise ContextError("set_hook_uniforms: not allowed between glBegin and glEnd")
        commit(self, UNIFORMS)
        self.hook_uniforms.update(values)

    def custom_pass(self):
        """``with ctx.custom_pass() as p:`` run moderngl programs of one's own on this context's
        framebuffer, depth and stencil, between fixed-function draws (see glcompat.renderpass)."""
        from contextlib import contextmanager
        from .renderpass import open_pass

        self._check_open("custom_pass")

        @contextmanager
        def scope():
            p = open_pass(self)
            try:
                yield p
            finally:
                p.close()
        return scope()

    # --- public API ---------------------------------------------------------------------------

    def _check_open(self, what):
        if self.closed:
            raise ContextError(f"{what}: this context was closed")
        if _thread.ctx is not self:
            make_current(self)

    def read_pixels(self):
        """The framebuffer as an (H, W, 4) uint8 array, top row first."""
        self._check_open("read_pixels")
        self.renderer.flush()
        return self.read_raw(0, 0, self.width, self.height)[::-1].copy()

    def read_raw(self, x, y, w, h, fmt=c.GL_RGBA, dtype=np.uint8, comps=None, gl_type=None):
        """Rows bottom first, as glReadPixels gives them (the driver's glReadPixels of ``fmt`` into
        ``dtype``: GL_UNSIGNED_BYTE or GL_FLOAT unless ``gl_type`` says)."""
        comps = comps or {c.GL_RGBA: 4, c.GL_RGB: 3}[fmt]
        out = np.zeros((h, w, comps), dtype=dtype)   # outside the framebuffer: 0, as Mesa gives
        gl_type = gl_type or (c.GL_UNSIGNED_BYTE if dtype == np.uint8 else c.GL_FLOAT)
        x0, y0, x1, y1 = max(x, 0), max(y, 0), min(x + w, self.width), min(y + h, self.height)
        if x1 <= x0 or y1 <= y0:
            return out
        inside = np.empty((y1 - y0, x1 - x0, comps), dtype=dtype)
        self.activate()
        self.bind_framebuffer()
        self.raw.glPixelStorei(c.GL_PACK_ALIGNMENT, 1)
        if self.rows_flipped:   # GL's rows y0..y1 are the stored rows H - y1 .. H - y0, top first
            self.raw.glReadPixels(x0, self.height - y1, x1 - x0, y1 - y0, fmt, gl_type, inside.ctypes.data)
            inside = inside[::-1]
        else:
            self.raw.glReadPixels(x0, y0, x1 - x0, y1 - y0, fmt, gl_type, inside.ctypes.data)
        out[y0 - y:y1 - y, x0 - x:x1 - x] = inside
        return out

    def orient(self):
        """Tell GL how the rows are stored now (see orient)."""
        orient(self.raw, self.rows_flipped)

    def flip_rows(self):
        """Turn the framebuffer's colour, depth and stencil upside down (through a scratch
        framebuffer of the same formats): custom passes see GL's orientation in a flip_y context."""
        raw = self.raw
        if self._flip_scratch is None:
            self._flip_scratch = self._framebuffer_objects()
        scratch = self._flip_scratch[0]
        w, h = self.width, self.height
        everything = c.GL_COLOR_BUFFER_BIT | c.GL_DEPTH_BUFFER_BIT | c.GL_STENCIL_BUFFER_BIT
        raw.glDisable(c.GL_SCISSOR_TEST)   # blits obey the scissor; colour writes obey the mask
        raw.glColorMask(1, 1, 1, 1); raw.glDepthMask(1); raw.glStencilMask(0xFF)
        for source, target, rows in ((self._fbo, scratch, (h, 0)), (scratch, self._fbo, (0, h))):
            raw.glBindFramebuffer(c.GL_READ_FRAMEBUFFER, source)
            raw.glBindFramebuffer(c.GL_DRAW_FRAMEBUFFER, target)
            raw.glBlitFramebuffer(0, 0, w, h, 0, rows[0], w, rows[1], everything, c.GL_NEAREST)
        self.bind_framebuffer()
        self.rows_flipped = not self.rows_flipped
        self.renderer.applier.forget()

    def write_raw(self, region, rgba):
        """Put (h, w, 4) uint8 pixels, rows bottom first, into the framebuffer at region (x, y, w, h),
        as they are: no per-fragment operation, the scissor box and the colour mask not applied
        (the caller has)."""
        x, y, w, h = region
        with self.custom_pass() as p:
            tex = p.mgl.texture((w, h), 4, np.ascontiguousarray(rgba).tobytes())
            source = p.mgl.framebuffer(color_attachments=[tex])
            raw = self.raw
            raw.glBindFramebuffer(c.GL_READ_FRAMEBUFFER, source.glo)
            raw.glBindFramebuffer(c.GL_DRAW_FRAMEBUFFER, self._fbo)
            raw.glDisable(c.GL_SCISSOR_TEST)
            raw.glBlitFramebuffer(0, 0, w, h, x, y, x + w, y + h, c.GL_COLOR_BUFFER_BIT, c.GL_NEAREST)
            self.bind_framebuffer()
            source.release()
            tex.release()

    def present(self):
        """Copy the framebuffer to the window's own (its back buffer), for a swap to show."""
        self._check_open("present")
        self.renderer.flush()
        raw = self.raw
        raw.glBindFramebuffer(c.GL_READ_FRAMEBUFFER, self._fbo)
        raw.glBindFramebuffer(c.GL_DRAW_FRAMEBUFFER, 0)
        raw.glDisable(c.GL_SCISSOR_TEST)
        top, bottom = (0, self.height) if self.rows_flipped else (self.height, 0)   # GL's top row up
        raw.glBlitFramebuffer(0, 0, self.width, self.height, 0, bottom, self.width, top,
                              c.GL_COLOR_BUFFER_BIT, c.GL_NEAREST)
        self.renderer.rebind()

    def read_window(self):
        """The window's back buffer as an (H, W, 4) uint8 array, top row first."""
        self._check_open("read_window")
        out = np.empty((self.height, self.width, 4), np.uint8)
        self.raw.glBindFramebuffer(c.GL_READ_FRAMEBUFFER, 0)
        self.raw.glPixelStorei(c.GL_PACK_ALIGNMENT, 1)
        self.raw.glReadPixels(0, 0, self.width, self.height, c.GL_RGBA, c.GL_UNSIGNED_BYTE, out.ctypes.data)
        self.renderer.rebind()
        return out[::-1].copy()

    def save(self, path):
        """Write the framebuffer to ``path`` as a PNG."""
        from PIL import Image

        Image.fromarray(self.read_pixels(), "RGBA").save(path)

    def resize(self, width, height):
        """New framebuffer size (contents cleared).  The viewport follows if it covered the old one."""
        self._check_open("resize")
        _check_size(width, height)
        self.renderer.flush()
        old = (0, 0, self.width, self.height)
        self._free_framebuffer()
        self.width, self.height = int(width), int(height)
        self._make_framebuffer()
        if self.state.viewport.viewport == old:
            self.state.viewport.viewport = (0, 0, self.width, self.height)
        self.renderer.rebind()

    @property
    def stats(self):
        """Counters: programs_compiled, cache_hits, draw_calls, flushes, vertices, keys_computed (shader
        keys built from the state: state changes that no key depends on build none)."""
        return self.renderer.stats

    def close(self):
        """Free the context's GL objects.  From the thread it is current in, or from any thread when
        it is current in none."""
        if self.closed:
            return
        if self.held_elsewhere():
            raise ContextError(f"close: this context is current in another thread ({self.thread.name})")
        mine = _thread.ctx is self
        self.renderer.batch.clear()
        self.loader.__enter__()
        for release in reversed(self._at_close):
            release()
        self._free_framebuffer()
        self.renderer.release()
        self._release_objects()
        self.closed = True
        if mine:
            make_current(None)
        if self._pooled:   # not current in this thread any more, then offered to the next context
            release_current(self.loader)
            if NATIVE_POOL.give((self.backend, self.loader, self._native_current, self.mgl, self.raw)):
                return
            self.loader.__enter__()
        self.mgl.release()
        self.loader.release()

    def at_close(self, release):
        """Call ``release()`` when the context closes, with it current: for GL objects made on
        ``ctx.mgl`` that belong to the context (caches of compiled passes)."""
        self._at_close.append(release)

    def _release_objects(self):
        """The GL objects the emulated state made: texture objects' GL textures, display lists'
        geometry, GLSL programs."""
        names = [t.gl_name for t in list(self.textures.objects.values()) + list(self.textures.defaults.values())
                 if t.gl_name]
        if names:
            self.raw.glDeleteTextures(len(names), (ctypes.c_uint * len(names))(*names))
        for lst in [*self.lists.values(), *self.recorded.values()]:
            lst.release(self.renderer)
        if self.programs is not None:
            for obj in self.programs.objects.values():
                release = getattr(obj, "release", None)
                if release is not None:
                    release()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        state = "closed" if self.closed else f"{self.width}x{self.height}"
        return f"<glcompat.Context {self.backend} {state}>"


def _check_size(width, height):
    for name, v in (("width", width), ("height", height)):
        if not isinstance(v, (int, np.integer)) or isinstance(v, bool):
            raise TypeError(f"{name} must be an int, got {type(v).__name__}")
        if not 1 <= v <= MAX_SIZE:
            raise ValueError(f"{name} must be in 1..{MAX_SIZE}, got {v}")
