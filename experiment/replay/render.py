"""What draws the agent in a replay: anything with ``render(c) -> (h, w, 3) uint8``.

:class:`CachedRenderer` skips the draw when C did not change from the frame
before (an agent at rest, a held frame), which is most frames of many trials.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Protocol

import numpy as np


class FrameRenderer(Protocol):
    """Draws the face for one vector of eight displayed values C (and the logged life)."""

    def render(self, c: np.ndarray, life: np.ndarray | None = None) -> np.ndarray:
        """An (h, w, 3) uint8 image; ``life`` = (blink, gaze yaw, gaze pitch, head pitch)."""
        ...

    def close(self) -> None: ...


class CachedRenderer:
    """Wraps a renderer; returns the previous image when C and the life are unchanged."""

    def __init__(self, inner: FrameRenderer):
        self.inner = inner
        self._last_c: np.ndarray | None = None
        self._last_life: np.ndarray | None = None
        self._last_image: np.ndarray | None = None
        self.draws = 0

    def render(self, c: np.ndarray, life: np.ndarray | None = None) -> np.ndarray:
        c = np.asarray(c, dtype=np.float64)
        lv = None if life is None or not np.any(life) else np.asarray(life, dtype=np.float64)
        if (
            self._last_c is None
            or not np.array_equal(c, self._last_c)
            or not _same(lv, self._last_life)
        ):
            self._last_image = self.inner.render(c) if lv is None else self.inner.render(c, lv)
            self._last_c = c.copy()
            self._last_life = None if lv is None else lv.copy()
            self.draws += 1
        assert self._last_image is not None  # set on the first call
        return self._last_image

    def close(self) -> None:
        self.inner.close()


def _same(a: np.ndarray | None, b: np.ndarray | None) -> bool:
    return (a is None and b is None) or (a is not None and b is not None and np.array_equal(a, b))


class FaceImageRenderer:
    """The agent's face drawn offscreen by :class:`experiment.face.HeadlessRenderer`."""

    def __init__(self, face: Any, size: int, samples: int = 4, ctx: Any = None):
        from experiment.face import HeadlessRenderer

        self._inner = HeadlessRenderer(face, size, ctx=ctx, samples=samples)

    def render(self, c: np.ndarray, life: np.ndarray | None = None) -> np.ndarray:
        """The face for C; ``life`` as logged (blink, gaze yaw, pitch, head pitch in deg)."""
        if life is None:
            return self._inner.render(c)
        return self._inner.render(
            c,
            blink=float(life[0]),
            gaze=(float(life[1]), float(life[2])),
            pose=(math.radians(float(life[3])), 0.0, 0.0),
        )

    def close(self) -> None:
        # Bind the default framebuffer first: moderngl would otherwise re-bind the
        # released one (a deleted GL name) when the context's next framebuffer is made.
        self._inner.ctx.detect_framebuffer(0).use()
        self._inner.release()


class ScaledImageRenderer:
    """Renders with ``inner`` at its own (smaller) size, then resizes to ``size`` (bilinear).

    The replay's reduced internal resolution on a software renderer: the face's
    fragments cost in proportion to its area, and a bilinear resize of the
    image costs about a millisecond.
    """

    def __init__(self, inner: FrameRenderer, size: int):
        self.inner = inner
        self.size = size

    def render(self, c: np.ndarray, life: np.ndarray | None = None) -> np.ndarray:
        from PIL import Image

        image = Image.fromarray(self.inner.render(c, life))
        return np.asarray(image.resize((self.size, self.size), Image.Resampling.BILINEAR))

    def close(self) -> None:
        self.inner.close()


#: Replay on a software renderer (``auto``): the face at this fraction of the video's
#: size, without multisampling, with this mesh spacing (mm) - see docs/replay.md.
SOFTWARE_SCALE = 0.5
SOFTWARE_MESH_MM = 6.0


def software_gl(ctx: Any = None) -> bool:
    """Whether the headless context (a new one when None) renders in software."""
    from experiment.face.headless import standalone_context
    from experiment.session.display import is_software

    own = ctx is None
    ctx = ctx if ctx is not None else standalone_context()
    try:
        name = str(ctx.info.get("GL_RENDERER", ""))
    finally:
        if own:
            ctx.release()
    return is_software(name)


def face_renderer_factory(
    samples: int = 4,
    resolution_mm: float | None = None,
    ctx: Any = None,
    render_px: int | None = None,
) -> Callable[[str, int], FrameRenderer]:
    """A ``(face name, size) -> renderer`` factory for replay.

    ``samples`` is the multisampling (4 = smooth edges, 0 = off and about twice as fast
    on a software renderer); ``resolution_mm`` the face mesh spacing (None = the
    face's own); ``ctx`` a moderngl context to draw in (None = a new headless one);
    ``render_px`` the side the face is rendered at before it is resized to the
    video's size (None = the video's size).
    """

    def make(face_name: str, size: int) -> FrameRenderer:
        from experiment.face import load_face

        face = load_face(face_name, resolution_mm=resolution_mm)
        if render_px is None or render_px == size:
            return FaceImageRenderer(face, size, samples=samples, ctx=ctx)
        return ScaledImageRenderer(
            FaceImageRenderer(face, render_px, samples=samples, ctx=ctx), size
        )

    return make
