"""Drawing the agent from its displayed values C (8 numbers): ``renderer.draw(c)``.

- :class:`FaceStimRenderer` - the animated face (``experiment.face.psychopy_stim.FaceStim``).
- :class:`ShapeRenderer` - a stand-in without the face: a disc whose size
  follows the overall activation and whose colour mixes one colour per emotion.
- :class:`NullRenderer` - draws nothing (the face is shown by an external
  engine, ``streams.external_face``, or in headless tests).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from experiment.app.facedraw import FaceDrawing

#: One colour per emotion (PsychoPy rgb, EMOTIONS order) for the stand-in disc.
EMOTION_COLOURS = np.array(
    [
        (0.2, -0.2, 0.9),  # fear: violet-blue
        (-0.3, -0.3, 0.5),  # distress: grey-blue
        (1.0, -0.6, -0.6),  # anger: red
        (0.6, -0.2, -0.5),  # reproach: brick
        (1.0, 0.9, -0.4),  # joy: yellow
        (-0.2, 0.8, 0.3),  # relief: green
        (0.9, 0.4, -0.2),  # satisfaction: orange
        (0.8, 0.2, 0.8),  # admiration: pink
    ]
)
EMOTION_COLOURS.setflags(write=False)
NEUTRAL_COLOUR = np.array((0.1, 0.1, 0.1))
NEUTRAL_COLOUR.setflags(write=False)


class NullRenderer:
    def draw(self, c: np.ndarray, life: np.ndarray | None = None) -> None:
        pass


class ShapeRenderer:
    """A disc: diameter 0.2..0.6 (height units) with the largest C, colour from C's mix.

    A masked ``GratingStim`` rather than a ``Circle``: changing its size and
    colour does not rebuild vertices, which makes it about 3x cheaper per frame.
    """

    def __init__(self, win: Any):
        from psychopy import visual

        self._disc = visual.GratingStim(
            win,
            tex=None,
            mask="circle",
            size=0.2,
            units="height",
            color=NEUTRAL_COLOUR,
            pos=(0, 0.05),
        )

    def draw(self, c: np.ndarray, life: np.ndarray | None = None) -> None:
        total = float(c.sum())
        weight = min(total, 1.0)
        mix = (c @ EMOTION_COLOURS) / total if total > 1e-9 else NEUTRAL_COLOUR
        self._disc.size = 0.2 + 0.4 * min(float(c.max()), 1.0)
        self._disc.color = NEUTRAL_COLOUR * (1 - weight) + mix * weight
        self._disc.draw()


#: Where the face goes in ``height`` units: a little smaller than the window and
#: raised, so the hint line at the bottom stays clear of the chin.
FACE_SIZE, FACE_POS = 0.86, (0.0, 0.05)


class FaceStimRenderer:
    """The face model drawn by ``FaceStim`` (direct) or ``ScaledFaceStim`` (reduced).

    Both restore PsychoPy's GL state after each draw. ``drawing`` says which,
    and with which mesh (:mod:`experiment.app.facedraw`); None: full resolution.
    """

    def __init__(self, win: Any, face_name: str, drawing: FaceDrawing | None = None):
        from experiment.face import load_face
        from experiment.face.offscreen import ScaledFaceStim
        from experiment.face.psychopy_stim import FaceStim

        drawing = drawing or FaceDrawing(None, None, "full resolution")
        face = load_face(face_name, resolution_mm=drawing.mesh_mm)
        height = getattr(win, "units", None) == "height"
        size, pos = (FACE_SIZE, FACE_POS) if height else (None, None)
        self._stim: Any
        if drawing.render_px is not None:
            self._stim = ScaledFaceStim(
                win,
                face,
                drawing.render_px,
                size=size,
                pos=pos,
                samples=drawing.samples,
                fxaa=drawing.fxaa,
            )
        else:
            self._stim = FaceStim(win, face, size=size, pos=pos)
        self.square_px = int(self._stim.rect[2])

    def draw(self, c: np.ndarray, life: np.ndarray | None = None) -> None:
        """The face for C; with ``life`` (blink, gaze yaw, pitch, head pitch) a living one."""
        if life is None:
            self._stim.draw(c)
        else:
            self._stim.draw(c, **life_arguments(life))


def life_arguments(life: np.ndarray) -> dict[str, Any]:
    """The face renderer's ``blink``, ``gaze`` and ``pose`` for one life state."""
    return {
        "blink": float(life[0]),
        "gaze": (float(life[1]), float(life[2])),
        "pose": (math.radians(float(life[3])), 0.0, 0.0),
    }


class RendererCache:
    """One renderer per face name, made on first use (``kind``: face, shape or none)."""

    def __init__(self, win: Any, kind: str, drawing: FaceDrawing | None = None):
        self.win = win
        self.kind = kind
        self.drawing = drawing
        self._made: dict[str, Any] = {}

    def __call__(self, face: str) -> Any:
        r = self._made.get(face)
        if r is None:
            if self.kind == "face":
                r = FaceStimRenderer(self.win, face, self.drawing)
            elif self.kind == "shape":
                r = ShapeRenderer(self.win)
            else:
                r = NullRenderer()
            self._made[face] = r
        return r
