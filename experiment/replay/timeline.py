"""Resample recorded frames onto a fixed video rate, as they were on screen.

Video frame ``k`` shows the recorded frame that was on screen at
``t_k = t_0 + k / fps``: the last one flipped at or before ``t_k`` (a dropped
frame is therefore held, as the participant saw it). The video lasts until the
last recorded frame has been shown for one display interval, so a trial of
``F`` evenly spaced frames replayed at the display rate has exactly ``F``
video frames, and ``ceil(F * fps / rate)`` at another rate.
"""

from __future__ import annotations

import math

import numpy as np

#: Float slack on times (s): far below any frame interval, above rounding of %.10g times.
EPS = 1e-6


def display_interval(time: np.ndarray, dt: np.ndarray) -> float:
    """The typical frame interval (s): median of flip-time steps, else of ``dt``, else 1/60."""
    steps = np.diff(time)
    steps = steps[steps > 0]
    if len(steps):
        return float(np.median(steps))
    dt = dt[np.isfinite(dt) & (dt > 0)]
    return float(np.median(dt)) if len(dt) else 1 / 60


def video_indices(time: np.ndarray, interval: float, fps: float) -> np.ndarray:
    """For each video frame, the index of the recorded frame on screen at its time."""
    if len(time) == 0:
        return np.zeros(0, dtype=np.int64)
    span = float(time[-1] - time[0]) + interval
    count = max(1, math.ceil(span * fps - EPS * fps))
    t = time[0] + np.arange(count) / fps
    idx = np.searchsorted(time, t + EPS, side="right") - 1
    return np.clip(idx, 0, len(time) - 1)


def default_fps(interval: float, suffix: str) -> float:
    """The display rate rounded to whole Hz; GIFs at 25 fps (their delays are in 1/100 s)."""
    if suffix == ".gif":
        return 25.0
    return float(max(1, round(1.0 / interval)))
