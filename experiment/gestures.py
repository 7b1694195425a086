"""Stick trajectories for offline simulation: ``t (s) -> (x, y, z)`` in [-1, 1].

``parse_gesture(spec)`` understands ``corner:<emotion>`` (held at that corner
from t = 0), ``center``, ``sweep`` (a smooth tour of all eight corners in
canonical order) and a CSV file with columns ``time,x,y,z`` (linear
interpolation, first/last sample held outside the recorded span).
"""

from __future__ import annotations

import csv
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from experiment.errors import InputError, Problem, UsageError, suggest
from experiment.pad import EMOTIONS, Corners, load_corners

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
    """A recorded trajectory, linearly interpolated."""

    times: np.ndarray
    points: np.ndarray  # (n, 3)

    def __call__(self, t: float) -> np.ndarray:
        return np.array([np.interp(t, self.times, self.points[:, k]) for k in range(3)])


def read_trajectory_csv(path: str | Path) -> Recorded:
    """Read ``time,x,y,z`` (header required; time strictly increasing; values in [-1, 1])."""
    path = Path(path)
    name = str(path)
    try:
        with path.open(newline="", encoding="utf-8") as fh:
            rows = list(csv.reader(fh))
    except OSError as exc:
        raise InputError([Problem(name, 0, 0, f"cannot read the file: {exc}")]) from None
    need = ["time", "x", "y", "z"]
    if not rows or [h.strip() for h in rows[0][:4]] != need:
        found = ",".join(rows[0]) if rows else "an empty file"
        raise InputError([Problem(name, 1, 1, f"expected the header time,x,y,z; found {found}")])
    times, points, problems = [], [], []
    for line_no, row in enumerate(rows[1:], start=2):
        if not row or not "".join(row).strip():
            continue
        try:
            values = [float(v) for v in row[:4]]
            if len(values) < 4:
                raise ValueError
        except ValueError:
            problems.append(Problem(name, line_no, 1, f"expected 4 numbers, found {row!r}"))
            continue
        if times and values[0] <= times[-1]:
            problems.append(Problem(name, line_no, 1, f"time must increase: {values[0]:g} "
                                                      f"after {times[-1]:g}"))
        col = 1 + len(row[0]) + 1
        for k, v in enumerate(values[1:]):
            if not -1.0 <= v <= 1.0:
                problems.append(Problem(name, line_no, col, f"{need[k + 1]}: expected a value "
                                                            f"in [-1, 1], found {v:g}"))
            col += len(row[k + 1]) + 1
        times.append(values[0])
        points.append(values[1:])
    if not times and not problems:
        problems.append(Problem(name, 2, 1, "expected at least one sample after the header"))
    if problems:
        raise InputError(problems)
    return Recorded(np.array(times), np.array(points))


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
            raise UsageError(f"unknown emotion '{emotion}' in --gesture{suggest(emotion, EMOTIONS)}"
                             f"; expected one of: {', '.join(EMOTIONS)}")
        return Constant(tuple(corners.vectors[EMOTIONS.index(emotion)]))
    if spec.lower().endswith(".csv"):
        return read_trajectory_csv(spec)
    raise UsageError(f"unknown gesture '{spec}'{suggest(spec, ('center', 'sweep'))}; "
                     f"expected one of: {', '.join(KINDS)}")
