"""Per-trial exploration and dynamics metrics: computed on frames, finished on trials.

:func:`raw_metrics` needs only the frames (of one session or of all), so the streamed
path computes it one session at a time; :func:`finish_metrics` adds what needs the
trials table and the answers (profile, per-trial summaries, correct).
"""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd

from analysis.contract import AXES, EMOTIONS
from analysis.dynamics import dynamics_from_arrays
from analysis.exploration import gesture_from_arrays
from analysis.segments import Segments

KEYS = ["participant", "session", "trial"]


def frame_arrays(frames: pd.DataFrame) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """N and C (rows, 8) as float32 and dt as float64."""
    n = frames[[f"n_{e}" for e in EMOTIONS]].to_numpy(np.float32)
    c = frames[[f"c_{e}" for e in EMOTIONS]].to_numpy(np.float32)
    return n, c, frames["dt"].to_numpy(np.float64)


def raw_metrics(frames: pd.DataFrame, seg: Segments) -> pd.DataFrame:
    """Gesture and dynamics metrics, one row per trial of ``seg`` (keys first)."""
    n, c, dt = frame_arrays(frames)
    return metrics_from_arrays(frames[list(AXES)].to_numpy(np.float64), n, c, dt, seg)


def metrics_from_arrays(
    m: np.ndarray, n: np.ndarray, c: np.ndarray, dt: np.ndarray, seg: Segments
) -> pd.DataFrame:
    """:func:`raw_metrics` on arrays: the PAD point ``m`` (rows, 3, float64), N and C
    (rows, 8) and ``dt``. Both halves have one row per trial of ``seg`` in its order, so
    they are put side by side."""
    gesture = gesture_from_arrays(m, dt, seg)
    dynamics = dynamics_from_arrays(n, c, dt, seg).drop(columns=KEYS)
    return pd.concat([gesture, dynamics], axis=1)


def _per_emotion(metrics: pd.DataFrame, prefix: str) -> np.ndarray:
    return metrics[[f"{prefix}_{e}" for e in EMOTIONS]].to_numpy(np.float64)


def trial_profiles(keys: pd.DataFrame, trials: pd.DataFrame) -> np.ndarray:
    """The profile of each trial in ``keys`` (participant, session, trial)."""
    table = trials[[*KEYS, "profile"]]
    return keys[KEYS].merge(table, how="left", on=KEYS)["profile"].to_numpy()


def finish_metrics(
    metrics: pd.DataFrame, trials: pd.DataFrame, answers: pd.DataFrame
) -> pd.DataFrame:
    """``metrics`` with ``profile``, the per-trial summaries and ``correct`` added."""
    metrics = metrics.reset_index(drop=True)
    metrics.insert(3, "profile", trial_profiles(metrics, trials))
    metrics["peak_c_max"] = _per_emotion(metrics, "peak_c").max(axis=1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN rows give NaN
        metrics["lag_median"] = np.nanmedian(_per_emotion(metrics, "lag"), axis=1)
    metrics["attack_max"] = _per_emotion(metrics, "attack").max(axis=1)
    metrics["decay_max"] = _per_emotion(metrics, "decay").max(axis=1)
    return metrics.merge(answers[[*KEYS, "correct"]], how="left", on=KEYS)


def typical_trial(metrics: pd.DataFrame) -> int:
    """Row of the trial whose path length is closest to the median (the example figure)."""
    return int((metrics["path_length"] - metrics["path_length"].median()).abs().idxmin())


def example_title(metrics: pd.DataFrame, row: int) -> str:
    """The caption of the example trial's figures."""
    return (
        f"participant {metrics.at[row, 'participant']}, trial "
        f"{metrics.at[row, 'trial']} ({metrics.at[row, 'profile']};"
        " the trial of median path length)"
    )
