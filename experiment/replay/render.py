"""What draws the agent in a replay: anything with ``render(c) -> (h, w, 3) uint8``.

:class:`CachedRenderer` skips the draw when C did not change from the frame
before (an agent at rest, a held frame), which is most frames of many trials.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np


class FrameRenderer(Protocol):
    """Draws the face for one vector of eight displayed values C."""

    def render(self, c: np.ndarray) -> np.ndarray:
        """An (h, w, 3) uint8 image."""
        ...

    def close(self) -> None:
        ...


class CachedRenderer:
    """Wraps a renderer; returns the previous image when C is unchanged."""

    def __init__(self, inner: FrameRenderer):
        self.inner = inner
        self._last_c: np.ndarray | None = None
        self._last_image: np.ndarray | None = None
        self.draws = 0

    def render(self, c: np.ndarray) -> np.ndarray:
        c = np.asarray(c, dtype=np.float64)
        if self._last_c is None or not np.array_equal(c, self._last_c):
            self._last_image = self.inner.render(c)
            self._last_c = c.copy()
            self.draws += 1
        return self._last_image

    def close(self) -> None:
        self.inner.close()


class FaceImageRenderer:
    """The agent's face through ``experiment.face.render_image`` (a square image)."""

    def __init__(self, face, size: int):
        from experiment.face import render_image

        self._render_image = render_image
        self.face = face
        self.size = size

    def render(self, c: np.ndarray) -> np.ndarray:
        return self._render_image(self.face, c, size=self.size)

    def close(self) -> None:
        pass


def face_renderer(face_name: str, size: int) -> FrameRenderer:
    """The renderer factory ``padlab replay`` uses: the named face, ``size`` pixels square."""
    from experiment import face as faces
    from experiment.errors import UsageError

    if not hasattr(faces, "load_face"):
        raise UsageError("this PADlab build has no face renderer (experiment.face.load_face)")
    return FaceImageRenderer(faces.load_face(face_name), size)
