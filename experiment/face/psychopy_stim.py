"""``FaceStim``: the face drawn inside a PsychoPy window, between PsychoPy's own stimuli.

Direct mode (the default where the window has an OpenGL 3.3 context with a
depth buffer, e.g. every Linux and Windows driver): a moderngl context is
created on the window's own GL context and :class:`FaceRenderer` draws straight
into whatever framebuffer PsychoPy has bound, inside the face's rectangle. The
OpenGL state PsychoPy relies on is saved before and restored after every draw
(viewport, scissor, depth/blend/cull switches, depth mask and function, cull
mode and front face, the bound program, vertex array, buffers, active texture
unit and its 2D texture, framebuffers, pixel alignment), so ``TextStim`` and the
other stimuli drawn before and after, in the same frame and later ones, are
unaffected.

Offscreen mode (the fallback for legacy contexts, e.g. macOS's 2.1 context, or
windows without a depth buffer): the face is rendered in a separate headless
context, read back and shown through a PsychoPy ``ImageStim`` texture. Each
frame then costs a GPU->CPU read-back and a CPU->GPU upload of the face's
pixels (about 1 MB at 512x512, a few milliseconds), on top of the draw itself.
"""

from __future__ import annotations

import ctypes
from typing import TYPE_CHECKING, Any

import numpy as np

from experiment.face.model import FaceModel, check_c

if TYPE_CHECKING:  # imported where used: this module loads without a GL stack
    import moderngl

    from experiment.face.headless import HeadlessRenderer
    from experiment.face.renderer import FaceRenderer


def _gl():
    from pyglet import gl

    return gl


class GLState:
    """Save and restore the fixed set of OpenGL state the face renderer touches."""

    _SWITCHES = ("GL_DEPTH_TEST", "GL_BLEND", "GL_CULL_FACE", "GL_SCISSOR_TEST")

    def __init__(self) -> None:
        self.gl = _gl()

    def _int(self, name: str, n: int = 1) -> list[int]:
        gl = self.gl
        buf = (gl.GLint * n)()
        gl.glGetIntegerv(getattr(gl, name), buf)
        return list(buf)

    def save(self) -> dict[str, Any]:
        gl = self.gl
        s: dict[str, Any] = {k: bool(gl.glIsEnabled(getattr(gl, k))) for k in self._SWITCHES}
        s["viewport"] = self._int("GL_VIEWPORT", 4)
        s["scissor"] = self._int("GL_SCISSOR_BOX", 4)
        s["depth_mask"] = self._int("GL_DEPTH_WRITEMASK")[0]
        s["depth_func"] = self._int("GL_DEPTH_FUNC")[0]
        s["cull_mode"] = self._int("GL_CULL_FACE_MODE")[0]
        s["front_face"] = self._int("GL_FRONT_FACE")[0]
        s["program"] = self._int("GL_CURRENT_PROGRAM")[0]
        s["vao"] = self._int("GL_VERTEX_ARRAY_BINDING")[0]
        s["array_buffer"] = self._int("GL_ARRAY_BUFFER_BINDING")[0]
        s["active_texture"] = self._int("GL_ACTIVE_TEXTURE")[0]
        gl.glActiveTexture(gl.GL_TEXTURE0)
        s["texture0"] = self._int("GL_TEXTURE_BINDING_2D")[0]
        gl.glActiveTexture(s["active_texture"])
        s["draw_fbo"] = self._int("GL_DRAW_FRAMEBUFFER_BINDING")[0]
        s["read_fbo"] = self._int("GL_READ_FRAMEBUFFER_BINDING")[0]
        s["unpack_alignment"] = self._int("GL_UNPACK_ALIGNMENT")[0]
        s["pack_alignment"] = self._int("GL_PACK_ALIGNMENT")[0]
        return s

    def restore(self, s: dict[str, Any]) -> None:
        gl = self.gl
        gl.glBindVertexArray(s["vao"])
        gl.glUseProgram(s["program"])
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, s["array_buffer"])
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glBindTexture(gl.GL_TEXTURE_2D, s["texture0"])
        gl.glActiveTexture(s["active_texture"])
        gl.glBindFramebuffer(gl.GL_DRAW_FRAMEBUFFER, s["draw_fbo"])
        gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, s["read_fbo"])
        for k in self._SWITCHES:
            (gl.glEnable if s[k] else gl.glDisable)(getattr(gl, k))
        gl.glViewport(*s["viewport"])
        gl.glScissor(*s["scissor"])
        gl.glDepthMask(s["depth_mask"])
        gl.glDepthFunc(s["depth_func"])
        gl.glCullFace(s["cull_mode"])
        gl.glFrontFace(s["front_face"])
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, s["unpack_alignment"])
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, s["pack_alignment"])


def window_rect(
    win: Any, size: float | None, pos: tuple[float, float] | None
) -> tuple[int, int, int, int]:
    """The face's square (x, y, w, h) in framebuffer pixels, from window units."""
    from psychopy.tools.monitorunittools import convertToPix

    fw, fh = (int(v) for v in win.size)
    if size is None:
        side = float(fh)
    else:
        side = float(abs(convertToPix(np.array([[0.0, size]]), np.zeros(2), win.units, win)[0][1]))
    centre = (
        np.zeros(2)
        if pos is None
        else convertToPix(np.zeros((1, 2)), np.asarray(pos, float), win.units, win)[0]
    )
    cx, cy = fw / 2.0 + centre[0], fh / 2.0 + centre[1]
    side_px = max(int(round(side)), 1)
    return int(round(cx - side_px / 2)), int(round(cy - side_px / 2)), side_px, side_px


def fade_band(win: Any, rect: tuple[int, int, int, int], fraction: float) -> Any:
    """A band over the bottom of ``rect`` (x, y, w, h in framebuffer pixels), from
    transparent to the window's background, ``fraction`` of its height (at least 2 px).

    Drawn by PsychoPy in the window's own colour and colour space (a plain
    texture whose mask ramps the opacity), so it matches the background exactly.
    Used by :class:`FaceStim` and :class:`~experiment.face.offscreen.ScaledFaceStim`.
    """
    from psychopy import visual

    x, y, w, h = rect
    band = max(int(round(h * fraction)), 2)
    s = np.linspace(0.0, 1.0, 64)  # texture rows (a power of two) run bottom -> top
    opacity = 1.0 - s * s * (3.0 - 2.0 * s)  # smoothstep: 1 at the edge, 0 at the top
    mask = np.repeat((opacity * 2.0 - 1.0)[:, None], 64, axis=1)  # PsychoPy masks: [-1, 1]
    fw, fh = (int(v) for v in win.size)
    return visual.ImageStim(
        win,
        image=np.ones((64, 64)),
        mask=mask,
        units="pix",
        size=(w, band),
        pos=(x + w / 2 - fw / 2, y + band / 2 - fh / 2),
        color=win.color,
        colorSpace=win.colorSpace,
        interpolate=False,
    )


class FaceStim:
    """A PsychoPy stimulus drawing ``face`` for activations C (and an optional head pose).

    ``size`` is the side of the face's square in the window's units (default: the
    window height); ``pos`` its centre (default: the window centre). ``mode`` is
    ``"auto"`` (direct when possible), ``"direct"`` or ``"offscreen"``. ``fade``
    is the fraction of the square, at its bottom, over which the neck fades into
    the window's background colour (0: the neck ends at a hard edge).
    """

    def __init__(
        self,
        win: Any,
        face: FaceModel,
        *,
        size: float | None = None,
        pos: tuple[float, float] | None = None,
        mode: str = "auto",
        fade: float = 0.15,
    ):
        if mode not in ("auto", "direct", "offscreen"):
            raise ValueError(f"mode must be auto, direct or offscreen, found {mode!r}")
        if not 0.0 <= fade <= 0.5:
            raise ValueError(f"fade must be in [0, 0.5], found {fade!r}")
        self.win = win
        self.face = face
        self.size = size
        self.pos = pos
        self.rect = window_rect(win, size, pos)
        self._state: GLState | None = None
        self._image: Any = None  # a psychopy.visual.ImageStim (offscreen mode)
        self._offscreen: HeadlessRenderer | None = None
        self.ctx: moderngl.Context | None = None
        self.renderer: FaceRenderer | None = None
        reason = ""
        if mode in ("auto", "direct"):
            reason = self._try_direct()
            if reason and mode == "direct":
                raise RuntimeError(f"cannot draw the face in this window directly: {reason}")
        if self.renderer is None:
            self.reason = reason
            self._open_offscreen()
        self.mode = "direct" if self._offscreen is None else "offscreen"
        self._fade = fade_band(win, self.rect, fade) if fade > 0 else None

    # -- setup -------------------------------------------------------------
    def _try_direct(self) -> str:
        import moderngl

        from experiment.face.renderer import FaceRenderer

        self._activate_window()
        try:
            ctx = moderngl.create_context(require=330)
        except Exception as exc:  # noqa: BLE001 - legacy contexts raise various errors
            return f"no OpenGL 3.3 context ({exc})"
        state = GLState()
        if state._int("GL_DEPTH_BITS")[0] < 16 and not self._fbo_has_depth(state):
            ctx.release()
            return "the window has no depth buffer of 16 bits or more"
        saved = state.save()
        try:
            self.renderer = FaceRenderer(ctx, self.face)
        finally:
            state.restore(saved)
        self.ctx = ctx
        self._state = state
        return ""

    def _activate_window(self) -> None:
        """Make the window's GL context current again (after the headless context was used)."""
        handle = getattr(self.win, "winHandle", None)
        if handle is not None and hasattr(handle, "switch_to"):
            handle.switch_to()

    @staticmethod
    def _fbo_has_depth(state: GLState) -> bool:
        gl = state.gl
        fbo = state._int("GL_DRAW_FRAMEBUFFER_BINDING")[0]
        if fbo == 0:
            return False
        kind = gl.GLint()
        gl.glGetFramebufferAttachmentParameteriv(
            gl.GL_DRAW_FRAMEBUFFER,
            gl.GL_DEPTH_ATTACHMENT,
            gl.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE,
            ctypes.byref(kind),
        )
        return kind.value != gl.GL_NONE

    def _open_offscreen(self) -> None:
        import moderngl
        from psychopy import visual

        from experiment.face.headless import HeadlessRenderer

        x, y, w, h = self.rect
        # the platform's own kind of context (GLX under X11, CGL on macOS, WGL on
        # Windows): switching between it and the window's context is reliable, while
        # an EGL context would confuse libglvnd's bookkeeping of the GLX one
        self._offscreen_ctx = moderngl.create_standalone_context(require=330)
        self._offscreen = HeadlessRenderer(self.face, (w, h), ctx=self._offscreen_ctx)
        self._activate_window()
        fw, fh = (int(v) for v in self.win.size)
        self._image = visual.ImageStim(
            self.win,
            image=None,
            units="pix",
            size=(w, h),
            pos=(x + w / 2 - fw / 2, y + h / 2 - fh / 2),
            interpolate=False,
        )

    # -- drawing -------------------------------------------------------------
    def draw(
        self,
        c: np.ndarray,
        pose: tuple[float, float, float] | None = None,
        view: str = "front",
        *,
        blink: float = 0.0,
        gaze: tuple[float, float] = (0.0, 0.0),
    ) -> None:
        """Draw the face now, in the window's current frame (``blink``, ``gaze``: see
        ``FaceRenderer.draw``; the defaults are the face without them)."""
        c = check_c(c)
        if self._offscreen is not None:
            with self._offscreen.ctx:
                rgba = self._offscreen.render(
                    c, view=view, pose=pose, alpha=True, blink=blink, gaze=gaze
                )
            self._activate_window()
            from PIL import Image

            self._image.image = Image.fromarray(rgba)
            self._image.draw()
            if self._fade is not None:
                self._fade.draw()
            return
        state, ctx, renderer = self._state, self.ctx, self.renderer
        if state is None or ctx is None or renderer is None:
            raise RuntimeError("FaceStim.draw after release()")
        gl = state.gl
        saved = state.save()
        try:
            x, y, w, h = self.rect
            gl.glEnable(gl.GL_SCISSOR_TEST)
            gl.glScissor(x, y, w, h)
            gl.glDepthMask(gl.GL_TRUE)
            gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
            gl.glDisable(gl.GL_SCISSOR_TEST)
            gl.glDisable(gl.GL_BLEND)
            gl.glDepthFunc(gl.GL_LESS)
            ctx.viewport = (x, y, w, h)
            renderer.draw(c, pose=pose, view=view, blink=blink, gaze=gaze)
        finally:
            state.restore(saved)
        if self._fade is not None:
            self._fade.draw()

    def release(self) -> None:
        if self.renderer is not None and self._state is not None:  # set together
            saved = self._state.save()
            self.renderer.release()
            self._state.restore(saved)
            self.renderer = None
        if self._offscreen is not None:
            with self._offscreen.ctx:
                self._offscreen.release()
            self._offscreen_ctx.release()
            self._activate_window()
            self._offscreen = None
