"""Run the model offline on a trajectory and produce ``frames.csv`` rows."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from experiment.datalog.csvfiles import append_frames, create_csv
from experiment.model.step import ExpressiveModel
from experiment.offline.gestures import Trajectory
from experiment.record import FRAME_COLUMNS


def simulate(
    model: ExpressiveModel, gesture: Trajectory, duration: float, rate: float = 60.0
) -> np.ndarray:
    """Frames at ``t = k / rate`` for ``0 <= t < duration``: an (n, len(FRAME_COLUMNS)) array.

    The stick axes map identically to P, A, D; every frame uses ``dt = 1 / rate``
    (the first frame too, as if the previous frame had been shown); the agent-life
    columns are 0 (no face is shown).
    """
    n_frames = max(1, int(round(duration * rate)))
    dt = 1.0 / rate
    out = np.zeros((n_frames, len(FRAME_COLUMNS)))
    state = np.empty((3, 8))
    model.reset()
    for k in range(n_frames):
        t = k / rate
        xyz = np.clip(gesture(t), -1.0, 1.0)
        model.step_into(xyz, dt, state)
        out[k, :12] = (1, k, t, dt, t, *xyz, 0, *xyz)
        out[k, 12:36] = state.ravel()
    return out


def write_frames_csv(rows: np.ndarray, path: str | Path) -> None:
    """Write frames exactly as a session's frames.csv (same header and number format)."""
    path = Path(path)
    create_csv(path, FRAME_COLUMNS)
    append_frames(path, rows)
