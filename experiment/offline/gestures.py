"""Stick trajectories for offline simulation: ``t (s) -> (x, y, z)`` in [-1, 1].

``parse_gesture(spec)`` understands ``corner:<emotion>`` (held at that corner
from t = 0), ``center``, ``sweep`` (a smooth tour of all eight corners in
canonical order) and a CSV file with columns ``time,x,y,z`` read by the
scripted input source (linear interpolation, first/last sample held outside
the recorded span).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from experiment.devices import scripted
from experiment.files.errors import UsageError, suggest
from experiment.model.pad import EMOTIONS, Corners, load_corners

Trajectory = Callable[[float], np.ndarray]
KINDS = ("corner:<emotion>", "center", "sweep", "FILE.csv")


@dataclass(frozen=True)
class Constant:
    """The stick held still at ``point``."""

    point: tuple[float, float, float]

    def __call__(self, t: float) -> np.ndarray:
        return np.array(self.point, dtype=np.float64)


@dataclass(frozen=True)
class Sweep:
    """Out to each corner and back, one corner per ``duration / 8`` seconds.

    Within a corner's slot the amplitude is ``sin^2(pi s)`` (s from 0 to 1),
    so the stick leaves and returns to the centre with zero velocity.
    """

    corners: Corners
    duration: float

    def __call__(self, t: float) -> np.ndarray:
        slot = self.duration / 8.0
        if t <= 0.0 or t >= self.duration:
            return np.zeros(3)
        i = min(int(t // slot), 7)
        s = (t - i * slot) / slot
        return self.corners.vectors[i] * math.sin(math.pi * s) ** 2


@dataclass(frozen=True)
class Recorded:
    """A recorded trajectory (the scripted input source's CSV), linearly interpolated."""

    trajectory: scripted.Trajectory

    def __call__(self, t: float) -> np.ndarray:
        return self.trajectory.at(t)[0]


def parse_gesture(spec: str, duration: float, corners: Corners | None = None) -> Trajectory:
    """The trajectory for a ``--gesture`` spec (see the module docstring)."""
    corners = corners if corners is not None else load_corners()
    if spec == "center":
        return Constant((0.0, 0.0, 0.0))
    if spec == "sweep":
        return Sweep(corners, duration)
    if spec.startswith("corner:"):
        emotion = spec.split(":", 1)[1]
        if emotion not in EMOTIONS:
            raise UsageError(
                f"unknown emotion '{emotion}' in --gesture{suggest(emotion, EMOTIONS)}"
                f"; expected one of: {', '.join(EMOTIONS)}"
            )
        return Constant(tuple(corners.vectors[EMOTIONS.index(emotion)]))
    if spec.lower().endswith(".csv"):
        return Recorded(scripted.load_trajectory(spec))
    raise UsageError(
        f"unknown gesture '{spec}'{suggest(spec, ('center', 'sweep'))}; "
        f"expected one of: {', '.join(KINDS)}"
    )
