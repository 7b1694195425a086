"""How the face is drawn in this window: full resolution, or reduced on software OpenGL.

On a GPU the face is drawn straight into the window at its own pixels with
the face's own mesh. On a software renderer (Mesa llvmpipe, softpipe, swrast)
that costs 60-180 ms a frame, so by default the face is drawn into a small
offscreen square (:data:`SOFTWARE_RENDER_PX`) with a coarser mesh
(:data:`SOFTWARE_MESH_MM`) and scaled up
(:class:`experiment.face.offscreen.ScaledFaceStim`). The protocol's
``display.face_resolution`` and ``display.face_mesh`` override either choice;
what was chosen goes to session.json (``face_drawing``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from experiment.protocol.schema import DisplaySettings
from experiment.session.display import is_software

#: Side of the offscreen square on a software renderer (pixels): 11-20 ms a frame
#: with the coarse mesh on the 2-core benchmark machine (benchmarks/RESULTS.md, Session).
#: The largest side that keeps the demo at >= 50 frames/s there: 160 px already
#: gives 39-49 (benchmarks/RESULTS.md, "Software face resolution", 2026-12-18).
SOFTWARE_RENDER_PX = 128
#: Mesh spacing on a software renderer (mm): 11.6k vertices instead of 32.7k.
SOFTWARE_MESH_MM = 6.0
#: Samples per pixel of a scaled face's square with ``display.face_smoothing: msaa4``.
#: Not the default: 4x costs the 128 px demo on llvmpipe ~58 % of its frame rate, and
#: ``fxaa`` 5 % (55 frames/s, a thin margin; same section).
MSAA_SAMPLES = 4


@dataclass(frozen=True)
class FaceDrawing:
    """``render_px`` None: full resolution; ``mesh_mm`` None: the face's own mesh;
    ``samples``: multisampling of the offscreen square (0: none; unused unscaled)."""

    render_px: int | None
    mesh_mm: float | None
    reason: str
    samples: int = 0
    fxaa: bool = False

    def describe(self, square_px: int | None = None) -> dict[str, Any]:
        """The session.json entry."""
        return {
            "render_px": self.render_px or square_px,
            "square_px": square_px,
            "scaled": self.render_px is not None,
            "mesh_mm": self.mesh_mm,
            "samples": self.samples if self.render_px is not None else 0,
            "fxaa": self.fxaa and self.render_px is not None,
            "reason": self.reason,
        }


def choose(renderer: str, display: DisplaySettings) -> FaceDrawing:
    """The drawing for a window whose GL renderer is ``renderer``, as the protocol asks."""
    soft = is_software(renderer)
    res, mesh = display.face_resolution, display.face_mesh
    render_px = (
        int(res)
        if not isinstance(res, str)
        else (SOFTWARE_RENDER_PX if soft and res == "auto" else None)
    )
    mesh_mm = (
        float(mesh)
        if not isinstance(mesh, str)
        else (SOFTWARE_MESH_MM if soft and mesh == "auto" else None)
    )
    if not isinstance(res, str) or not isinstance(mesh, str) or "full" in (res, mesh):
        reason = "set in the protocol (display.face_resolution, display.face_mesh)"
        if soft and "auto" in (res, mesh):
            reason += "; the rest reduced for software OpenGL"
    elif soft:
        reason = f"software OpenGL ({renderer.split('(')[0].strip()}): reduced"
    else:
        reason = "hardware OpenGL: full resolution"
    smoothing = display.face_smoothing
    samples = MSAA_SAMPLES if smoothing == "msaa4" else 0
    return FaceDrawing(render_px, mesh_mm, reason, samples, smoothing == "fxaa")
