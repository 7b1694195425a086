"""session.json's account of the frame loop: who drew the face, how, at what rate.

Written once when a session starts (a resumed session keeps its own); the
keys are listed in ``docs/data-format.md`` and ``docs/timing.md``.
"""

from __future__ import annotations

from typing import Any

from experiment.app.facedraw import FaceDrawing
from experiment.app.options import RunOptions
from experiment.app.renderers import FACE_POS, FACE_SIZE, RendererCache
from experiment.session.display import gl_renderer
from experiment.session.lead import MARGIN


def frame_loop_info(
    opts: RunOptions, display: Any, renderers: RendererCache, drawing: FaceDrawing, win: Any
) -> dict[str, Any]:
    """``gl_renderer``, ``renderer``, ``face_drawing``, ``nominal_rate``, ``sampling``,
    ``virtual_display``."""
    refresh = display.refresh
    real_time = not opts.fast_forward
    return {
        "gl_renderer": gl_renderer() or None,
        "renderer": renderers.kind,
        "face_drawing": (drawing.describe(_square_px(win)) if renderers.kind == "face" else None),
        "nominal_rate": round(1.0 / refresh.period, 6),
        "sampling": (
            {"lead": "adaptive", "quantile": 0.95, "margin": MARGIN}
            if real_time
            else {"lead": "none (fast-forward)"}
        ),
        "virtual_display": bool(opts.virtual_display),
    }


def _square_px(win: Any) -> int | None:
    """The side of the face's square in the window (pixels), as FaceStimRenderer places it."""
    try:
        from experiment.face.psychopy_stim import window_rect

        if getattr(win, "units", None) == "height":
            return int(window_rect(win, FACE_SIZE, FACE_POS)[2])
        return int(window_rect(win, None, None)[2])
    except Exception:  # noqa: BLE001 - informative only
        return None
