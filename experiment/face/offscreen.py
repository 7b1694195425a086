"""The face at a reduced internal resolution: drawn small offscreen, shown scaled up.

On a software OpenGL renderer (Mesa llvmpipe) a frame's cost is mostly the
face's fragments, in proportion to its area in pixels. :class:`ScaledFaceStim`
draws the face with the ordinary :class:`~experiment.face.renderer.FaceRenderer`
into a framebuffer of ``render_px`` x ``render_px`` pixels on the window's own
GL context, then copies it into the face's square of the window with a linear
filter (``glBlitFramebuffer``): one small draw plus one scaled copy instead of
a draw over the whole square. The framebuffer is cleared to the window's
background colour, so the square's corners match the window around it.

The OpenGL state PsychoPy relies on is saved before and restored after every
draw (:class:`~experiment.face.psychopy_stim.GLState`, which binds the window's
vertex array, program and framebuffers again: a PsychoPy window binds vertex
array 0).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from experiment.face.model import FaceModel, check_c
from experiment.face.psychopy_stim import GLState, fade_band, window_rect

#: Sides of the offscreen square accepted (pixels).
RENDER_PX_RANGE = (16, 4096)


def background_rgb(win: Any) -> tuple[float, float, float]:
    """The window's background colour in [0, 1] (PsychoPy ``rgb`` is [-1, 1])."""
    rgb = getattr(win, "color", None)
    space = getattr(win, "colorSpace", "rgb")
    if rgb is None or space not in ("rgb", "rgb1", "rgb255"):
        return (0.5, 0.5, 0.5)
    v = [float(x) for x in np.asarray(rgb, dtype=float).ravel()[:3]]
    if space == "rgb":
        v = [(x + 1.0) / 2.0 for x in v]
    elif space == "rgb255":
        v = [x / 255.0 for x in v]
    r, g, b = (min(max(x, 0.0), 1.0) for x in v)
    return (r, g, b)


class ScaledFaceStim:
    """Draws ``face`` into a ``render_px`` square offscreen, then scaled into its window square.

    ``size`` and ``pos`` as for :class:`FaceStim` (window units); ``fade`` the
    fraction of the square over which the neck fades into the background;
    ``samples`` > 0 renders the square multisampled (edges smoothed before the
    scaling; resolved into a plain square, which is what is copied); ``fxaa``
    runs :class:`~experiment.face.fxaa.Fxaa` over the square before it is copied.
    """

    mode = "scaled"

    def __init__(
        self,
        win: Any,
        face: FaceModel,
        render_px: int,
        *,
        size: float | None = None,
        pos: tuple[float, float] | None = None,
        fade: float = 0.15,
        samples: int = 0,
        fxaa: bool = False,
    ):
        import moderngl

        from experiment.face.renderer import FaceRenderer

        low, high = RENDER_PX_RANGE
        if not low <= int(render_px) <= high:
            raise ValueError(f"render_px must be in [{low}, {high}], found {render_px!r}")
        self.win = win
        self.face = face
        self.rect = window_rect(win, size, pos)
        side = int(render_px)
        self.render_size = (side, side)
        handle = getattr(win, "winHandle", None)
        if handle is not None and hasattr(handle, "switch_to"):
            handle.switch_to()
        self.ctx = moderngl.create_context(require=330)
        self._state = GLState()
        saved = self._state.save()
        try:
            self.samples, self.fxaa = int(samples), bool(fxaa)
            make = self.ctx.texture if self.fxaa else self.ctx.renderbuffer
            self._colour = make(self.render_size, 4)
            self._depth = self.ctx.depth_renderbuffer(self.render_size)
            self.fbo = self.ctx.framebuffer([self._colour], self._depth)
            self._shown, self._smooth = self.fbo, None
            if self.fxaa:
                from experiment.face.fxaa import Fxaa

                self._shown = self.ctx.framebuffer([self.ctx.renderbuffer(self.render_size, 4)])
                self._smooth = Fxaa(self.ctx)
            self._ms: tuple[Any, ...] = ()
            if self.samples > 0:
                ms = self.samples
                colour = self.ctx.renderbuffer(self.render_size, 4, samples=ms)
                depth = self.ctx.depth_renderbuffer(self.render_size, samples=ms)
                self._ms = (self.ctx.framebuffer([colour], depth), colour, depth)
            self.renderer = FaceRenderer(self.ctx, face)
        finally:
            self._state.restore(saved)
        self._clear = background_rgb(win)
        self._drawn: tuple[Any, ...] | None = None  # the arguments the square now shows
        self.renders = 0  # offscreen renders so far (a repeated draw only copies the square)
        self._fade = fade_band(win, self.rect, fade) if fade > 0 else None

    def draw(
        self,
        c: np.ndarray,
        pose: tuple[float, float, float] | None = None,
        view: str = "front",
        *,
        blink: float = 0.0,
        gaze: tuple[float, float] = (0.0, 0.0),
    ) -> None:
        """Draw the face now, in the window's current frame (the arguments as
        :meth:`FaceStim.draw`'s).

        The offscreen square is rendered again only when an argument differs from
        the last draw's (C, pose, view, blink, gaze: everything the image depends
        on); otherwise the square kept from that draw is copied again, pixel for
        pixel the same image. :attr:`renders` counts the renders.
        """
        c = check_c(c)
        key = (
            c.tobytes(),
            None if pose is None else tuple(float(a) for a in pose),
            view,
            float(blink),
            tuple(float(a) for a in gaze),
        )
        gl = self._state.gl
        saved = self._state.save()
        try:
            w, h = self.render_size
            if key != self._drawn:
                self._render(c, pose, view, blink, gaze)
                self._drawn = key
            x, y, sw, sh = self.rect
            gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, self._shown.glo)
            gl.glBindFramebuffer(gl.GL_DRAW_FRAMEBUFFER, saved["draw_fbo"])
            gl.glBlitFramebuffer(
                0, 0, w, h, x, y, x + sw, y + sh, gl.GL_COLOR_BUFFER_BIT, gl.GL_LINEAR
            )
        finally:
            self._state.restore(saved)
        if self._fade is not None:
            self._fade.draw()

    def _render(
        self,
        c: np.ndarray,
        pose: tuple[float, float, float] | None,
        view: str,
        blink: float,
        gaze: tuple[float, float],
    ) -> None:
        """The face into the offscreen square (the window's state is saved by the caller)."""
        gl = self._state.gl
        w, h = self.render_size
        target = self._ms[0] if self._ms else self.fbo
        target.use()
        self.ctx.viewport = (0, 0, w, h)
        gl.glDisable(gl.GL_SCISSOR_TEST)
        gl.glDisable(gl.GL_BLEND)
        gl.glDepthMask(gl.GL_TRUE)
        gl.glDepthFunc(gl.GL_LESS)
        self.ctx.clear(*self._clear, 1.0, depth=1.0)
        self.renderer.draw(c, pose=pose, view=view, blink=blink, gaze=gaze)
        if self._ms:  # resolve the samples into the plain square
            gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, target.glo)
            gl.glBindFramebuffer(gl.GL_DRAW_FRAMEBUFFER, self.fbo.glo)
            gl.glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, gl.GL_COLOR_BUFFER_BIT, gl.GL_NEAREST)
        if self._smooth is not None:  # the edge-smoothing pass into the square shown
            self._shown.use()
            gl.glDisable(gl.GL_DEPTH_TEST)
            self._smooth.apply(self._colour)
        self.renders += 1

    def release(self) -> None:
        saved = self._state.save()
        try:
            self.renderer.release()
            for obj in (self.fbo, self._colour, self._depth, *self._ms):
                obj.release()
            if self._smooth is not None:
                self._smooth.release()
                for obj in (*self._shown.color_attachments, self._shown):
                    obj.release()
        finally:
            self._state.restore(saved)
