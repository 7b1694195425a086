"""The agent's face: a generated head, MPEG-4 facial animation, GPU blending and skin.

Public entry points::

    face = load_face("default")                 # stimuli/faces/default.yaml
    img = render_image(face, c, size=512)       # headless, (H, W, 3) uint8
    r = FaceRenderer(ctx, face); r.draw(c, pose, view="front")

``c`` is the (8,) activation vector in :data:`experiment.vocabulary.EMOTIONS` order.
Heavy modules (moderngl) load on first use, so importing this package is cheap.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from experiment.face.model import FaceModel, load_face

if TYPE_CHECKING:  # pragma: no cover
    from experiment.face.headless import HeadlessRenderer, render_image
    from experiment.face.renderer import FaceRenderer

__all__ = ["FaceModel", "load_face", "FaceRenderer", "render_image", "HeadlessRenderer"]


def __getattr__(name: str) -> Any:
    if name == "FaceRenderer":
        from experiment.face.renderer import FaceRenderer

        return FaceRenderer
    if name in ("render_image", "HeadlessRenderer"):
        from experiment.face import headless

        return getattr(headless, name)
    raise AttributeError(name)
