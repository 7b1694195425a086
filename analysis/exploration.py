"""How participants explored the PAD cube: per-trial gesture metrics from frames.csv.

* ``path_length``: summed Euclidean distance between successive PAD points;
* ``mean_distance`` / ``max_distance``: mean and largest distance of the PAD
  point from the centre (0, 0, 0) — the gesture amplitude;
* ``time_centre`` and ``time_<emotion>``: seconds (sum of ``dt``) spent within
  ``centre_radius`` of the centre, and in each octant outside it, the octant named
  after the corner emotion of the default corner table with the same signs.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.contract import AXES, CORNER_SIGNS, EMOTIONS
from analysis.recognition import wilson
from analysis.segments import Segments

CENTRE_RADIUS = 0.1


def _octant_index() -> np.ndarray:
    """Map the sign code ``4*(P>0) + 2*(A>0) + (D>0)`` to the emotion index."""
    table = np.zeros(8, dtype=np.int64)
    for i, (p, a, d) in enumerate(CORNER_SIGNS):
        table[4 * (p > 0) + 2 * (a > 0) + (d > 0)] = i
    return table


def _sum_of_squares(v: np.ndarray) -> np.ndarray:
    """Row sums of ``v ** 2`` for (rows, 3): ``(x² + y²) + z²``, which is what
    ``(v ** 2).sum(axis=1)`` computes, without its slow per-row reduction loop."""
    return v[:, 0] ** 2 + v[:, 1] ** 2 + v[:, 2] ** 2


def gesture_metrics(
    frames: pd.DataFrame, seg: Segments, centre_radius: float = CENTRE_RADIUS
) -> pd.DataFrame:
    """Path length, distances and time per octant, one row per trial of ``seg``."""
    m = frames[list(AXES)].to_numpy(np.float64)
    return gesture_from_arrays(m, frames["dt"].to_numpy(np.float64), seg, centre_radius)


def gesture_from_arrays(
    m: np.ndarray, dt: np.ndarray, seg: Segments, centre_radius: float = CENTRE_RADIUS
) -> pd.DataFrame:
    """:func:`gesture_metrics` on arrays: the PAD point ``m`` (rows, 3) and ``dt`` (rows,)."""
    step = np.zeros(len(m))
    step[1:] = np.sqrt(_sum_of_squares(np.diff(m, axis=0)))
    step[seg.starts] = 0.0
    dist = np.sqrt(_sum_of_squares(m))
    code = 4 * (m[:, 0] > 0) + 2 * (m[:, 1] > 0) + (m[:, 2] > 0)
    octant = np.where(dist < centre_radius, 8, _octant_index()[code])
    idx = seg.row_ids() * 9 + octant
    time = np.bincount(idx, weights=dt, minlength=9 * len(seg.starts)).reshape(-1, 9)
    cols = {
        "n_frames": seg.lengths,
        "duration": np.add.reduceat(dt, seg.starts),
        "path_length": np.add.reduceat(step, seg.starts),
        "mean_distance": np.add.reduceat(dist, seg.starts) / seg.lengths,
        "max_distance": np.maximum.reduceat(dist, seg.starts),
        "time_centre": time[:, 8],
        **{f"time_{e}": time[:, i] for i, e in enumerate(EMOTIONS)},
    }
    return pd.concat([seg.keys, pd.DataFrame(cols, index=seg.keys.index)], axis=1)


def summary_by_profile(metrics: pd.DataFrame, columns: list[str]) -> pd.DataFrame:
    """Mean and SD over trials of each of ``columns``, per profile (``n`` trials)."""
    grouped = metrics.groupby("profile", sort=False)[columns]
    mean = grouped.mean().add_suffix("_mean")
    sd = grouped.std().add_suffix("_sd")
    out = pd.concat([grouped.size().rename("n"), mean, sd], axis=1)
    order = [c for pair in zip(mean.columns, sd.columns, strict=True) for c in pair]
    return out[["n", *order]].reset_index()


def amplitude_vs_accuracy(metrics: pd.DataFrame, bins: int = 4) -> pd.DataFrame:
    """Accuracy per quantile bin of gesture amplitude (``mean_distance``).

    ``metrics`` needs ``mean_distance`` and ``correct``. Returns ``bin, low, high,
    n, hits, accuracy, ci_low, ci_high`` (Wilson 95 %; trials pooled, so the
    intervals ignore that trials are nested in participants).
    """
    df = metrics.dropna(subset=["mean_distance", "correct"])
    q = pd.qcut(df["mean_distance"], bins, duplicates="drop")
    rows = []
    for i, (interval, g) in enumerate(df.groupby(q, observed=True, sort=True)):
        hits, n = int(g["correct"].sum()), len(g)
        low, high = wilson(hits, n)
        rows.append((i + 1, interval.left, interval.right, n, hits, hits / n, low, high))
    cols = ["bin", "low", "high", "n", "hits", "accuracy", "ci_low", "ci_high"]
    return pd.DataFrame(rows, columns=cols)


def amplitude_correlation(metrics: pd.DataFrame) -> dict:
    """Spearman correlation, across participants, of mean amplitude and accuracy.

    One point per participant (their mean ``mean_distance`` and their share
    of correct answers), so participants, not trials, are the independent units.
    """
    from scipy import stats

    per = (
        metrics.dropna(subset=["mean_distance", "correct"])
        .groupby("participant")
        .agg(amplitude=("mean_distance", "mean"), accuracy=("correct", "mean"))
    )
    if len(per) < 3 or per["amplitude"].nunique() < 2 or per["accuracy"].nunique() < 2:
        return {"n": len(per), "rho": None, "p": None}
    res = stats.spearmanr(per["amplitude"], per["accuracy"])
    return {"n": len(per), "rho": float(res.statistic), "p": float(res.pvalue)}
