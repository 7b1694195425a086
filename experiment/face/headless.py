"""Headless rendering (EGL): images for tests, snapshots, the contact sheet and replay."""

from __future__ import annotations

import moderngl
import numpy as np

from experiment.face.model import FaceModel
from experiment.face.renderer import FaceRenderer, restore_framebuffer

#: Background of headless images (sRGB, 0-1): a neutral mid grey.
BACKGROUND = (0.46, 0.47, 0.49)


def standalone_context() -> moderngl.Context:
    """A headless OpenGL 3.3+ context (EGL; Mesa's software renderer on a server)."""
    # moderngl's stub types **settings as Dict[str, Any]; backend is a str at run time
    return moderngl.create_standalone_context(backend="egl", require=330)  # type: ignore[arg-type]


class HeadlessRenderer:
    """Renders one face into an offscreen framebuffer of a fixed size, repeatedly."""

    def __init__(
        self,
        face: FaceModel,
        size: int | tuple[int, int] = 512,
        *,
        ctx: moderngl.Context | None = None,
        samples: int = 4,
        blend: bool = True,
    ):
        self._own_ctx = ctx is None
        self.ctx = ctx if ctx is not None else standalone_context()
        w, h = (size, size) if isinstance(size, int) else size
        self.size = (int(w), int(h))
        max_samples = self.ctx.max_samples
        self.samples = min(samples, max_samples) if samples > 1 else 0
        self._colour = self.ctx.renderbuffer(self.size, 4, samples=self.samples)
        self._depth = self.ctx.depth_renderbuffer(self.size, samples=self.samples)
        self.fbo = self.ctx.framebuffer([self._colour], self._depth)
        self._resolve_rb: moderngl.Renderbuffer | None = None
        self._resolve: moderngl.Framebuffer | None = None
        if self.samples:
            self._resolve_rb = self.ctx.renderbuffer(self.size, 4)
            self._resolve = self.ctx.framebuffer([self._resolve_rb])
        self.renderer = FaceRenderer(self.ctx, face, blend=blend)

    def render(
        self,
        c: np.ndarray,
        *,
        view: str = "front",
        pose: tuple[float, float, float] | None = None,
        background: tuple[float, float, float] = BACKGROUND,
        alpha: bool = False,
        blink: float = 0.0,
        gaze: tuple[float, float] = (0.0, 0.0),
    ) -> np.ndarray:
        """(H, W, 3) uint8 image, top row first (``blink``, ``gaze``: see ``FaceRenderer.draw``).

        With ``alpha``: (H, W, 4), the background transparent.

        The framebuffer bound before the call is bound again afterwards.
        """
        previous = self.ctx.fbo
        self.fbo.use()
        self.ctx.viewport = (0, 0, *self.size)
        self.ctx.clear(*background, 0.0 if alpha else 1.0, depth=1.0)
        self.renderer.draw(c, pose=pose, view=view, blink=blink, gaze=gaze)
        src = self.fbo
        if self._resolve is not None:
            self.ctx.copy_framebuffer(self._resolve, self.fbo)
            src = self._resolve
        k = 4 if alpha else 3
        data = src.read(components=k, alignment=1)
        if previous is not self.fbo:
            restore_framebuffer(self.ctx, previous)
        w, h = self.size
        return np.frombuffer(data, np.uint8).reshape(h, w, k)[::-1].copy()

    def release(self) -> None:
        if self.ctx.fbo is self.fbo or self.ctx.fbo is self._resolve:
            self.ctx.detect_framebuffer(0).use()
        self.renderer.release()
        for obj in (self.fbo, self._colour, self._depth, self._resolve, self._resolve_rb):
            if obj is not None:
                obj.release()
        if self._own_ctx:
            self.ctx.release()

    def __enter__(self) -> HeadlessRenderer:
        return self

    def __exit__(self, *exc) -> None:
        self.release()


def render_image(
    face: FaceModel,
    c: np.ndarray,
    *,
    size: int = 512,
    view: str = "front",
    ctx: moderngl.Context | None = None,
    pose: tuple[float, float, float] | None = None,
    samples: int = 4,
    blink: float = 0.0,
    gaze: tuple[float, float] = (0.0, 0.0),
) -> np.ndarray:
    """Render one image headlessly; deterministic for the same inputs on the same machine."""
    with HeadlessRenderer(face, size, ctx=ctx, samples=samples) as r:
        return r.render(c, view=view, pose=pose, blink=blink, gaze=gaze)
