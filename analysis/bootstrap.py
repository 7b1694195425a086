"""Participant-cluster bootstrap of the recognition statistics.

Trials of one participant are not independent, so pooled Wilson intervals,
binomial tests and kappa's asymptotic interval are too narrow when participants
differ. This module resamples *participants* (with replacement, ``resamples``
times, seeded) and recomputes hit rates, overall accuracy, Wagner's Hu and
Cohen's kappa on each resample's pooled confusion matrix; the 95 % intervals
are the 2.5 and 97.5 percentiles of those values (the percentile bootstrap,
Efron & Tibshirani 1993, ch. 13).

It is vectorised: each participant's confusion counts are computed once
(shape participants x rows x columns); a resample is a vector of how many times
each participant was drawn, so all resampled confusion matrices are one matrix
product, ``draws @ counts`` (2,000 resamples of 100 participants in a few ms).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from analysis.question import Choice
from analysis.recognition import answer_columns, participant_counts

RESAMPLES = 2000
SEED = 20260105


@dataclass(frozen=True)
class Boot:
    """Resampled confusion matrices, (resamples, rows, columns), and how they were made."""

    tables: np.ndarray
    resamples: int
    seed: int


def resample(counts: np.ndarray, resamples: int = RESAMPLES, seed: int = SEED) -> Boot:
    """Pooled confusion matrices of ``resamples`` participant resamples.

    Parameters
    ----------
    counts : numpy.ndarray
        Per-participant confusion counts, (participants, rows, columns).
    resamples : int
        Number of bootstrap resamples (at least 2,000 for percentile intervals).
    seed : int
        Seed of ``numpy.random.default_rng``.
    """
    n = counts.shape[0]
    rng = np.random.default_rng(seed)
    drawn = rng.integers(0, n, size=(resamples, n))
    offsets = (np.arange(resamples) * n)[:, None]
    draws = np.bincount((drawn + offsets).ravel(), minlength=resamples * n)
    draws = draws.reshape(resamples, n).astype(np.float64)
    flat = draws @ counts.reshape(n, -1).astype(np.float64)
    return Boot(flat.reshape(resamples, *counts.shape[1:]), resamples, seed)


def percentile(values: np.ndarray, axis: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """2.5 and 97.5 percentiles, ignoring NaN (resamples where a statistic is undefined)."""
    with np.errstate(all="ignore"):
        ok = np.isfinite(values).any(axis=axis)
        filled = np.where(ok, values, 0.0)
        low, high = np.nanpercentile(filled, [2.5, 97.5], axis=axis)
    return np.where(ok, low, np.nan), np.where(ok, high, np.nan)


def hit_rates(tables: np.ndarray, diag: np.ndarray) -> np.ndarray:
    """Hit rate of each row, (resamples, rows); ``diag[i]`` the column of row i's answer
    (-1 when it is not an answer option: hit rate 0)."""
    hits = _hits(tables, diag)
    with np.errstate(divide="ignore", invalid="ignore"):
        return hits / tables.sum(axis=2)


def accuracy(tables: np.ndarray, diag: np.ndarray) -> np.ndarray:
    """Overall proportion correct per resample."""
    return _hits(tables, diag).sum(axis=1) / tables.sum(axis=(1, 2))


def unbiased_hit_rates(tables: np.ndarray, diag: np.ndarray) -> np.ndarray:
    """Wagner's Hu of each row per resample (0 where the answer was never given)."""
    hits = _hits(tables, diag)
    cols = np.where(diag >= 0, tables.sum(axis=1)[:, np.maximum(diag, 0)], 0.0)
    rows = tables.sum(axis=2)
    with np.errstate(divide="ignore", invalid="ignore"):
        hu = np.where(cols > 0, hits**2 / (rows * cols), 0.0)
    return np.where(rows > 0, hu, np.nan)


def kappas(tables: np.ndarray, diag: np.ndarray) -> np.ndarray:
    """Cohen's kappa per resample over the union of row and column labels.

    Rows whose label is no column (``diag`` -1) add a column of zeros; columns that are
    no row add a row of zeros: those change neither agreement nor its chance value
    beyond their margins, which the sums below already hold.
    """
    total = tables.sum(axis=(1, 2))
    observed = _hits(tables, diag).sum(axis=1) / total
    row = tables.sum(axis=2)
    col = tables.sum(axis=1)
    matched = np.where(diag >= 0, col[:, np.maximum(diag, 0)], 0.0)
    expected = (row * matched).sum(axis=1) / total**2
    with np.errstate(divide="ignore", invalid="ignore"):
        return (observed - expected) / (1.0 - expected)


def _hits(tables: np.ndarray, diag: np.ndarray) -> np.ndarray:
    rows = np.arange(tables.shape[1])
    hits = tables[:, rows, np.maximum(diag, 0)]
    return np.where(diag >= 0, hits, 0.0)


def cluster_intervals(
    answers: pd.DataFrame, choice: Choice, resamples: int = RESAMPLES, seed: int = SEED
) -> tuple[pd.DataFrame, dict]:
    """Participant-bootstrap 95 % intervals of the recognition statistics.

    Parameters
    ----------
    answers : pandas.DataFrame
        From :func:`analysis.answer_table`.
    choice : Choice
        The question analysed.
    resamples, seed : int
        Bootstrap resamples and seed.

    Returns
    -------
    (pandas.DataFrame, dict)
        Per presented profile ``profile, ci_low_participants, ci_high_participants,
        hu_ci_low_participants, hu_ci_high_participants``; and a summary with the
        intervals of overall accuracy and kappa, kappa's bootstrap SE and the settings.
    """
    cols = answer_columns(answers, choice)
    _, counts = participant_counts(answers, choice, cols)
    diag = np.array([cols.index(p) if p in cols else -1 for p in choice.presented])
    boot = resample(counts, resamples, seed)
    rate_lo, rate_hi = percentile(hit_rates(boot.tables, diag))
    hu_lo, hu_hi = percentile(unbiased_hit_rates(boot.tables, diag))
    table = pd.DataFrame(
        {
            "profile": list(choice.presented),
            "ci_low_participants": rate_lo,
            "ci_high_participants": rate_hi,
            "hu_ci_low_participants": hu_lo,
            "hu_ci_high_participants": hu_hi,
        }
    )
    acc_lo, acc_hi = percentile(accuracy(boot.tables, diag))
    kap = kappas(boot.tables, diag)
    kap_lo, kap_hi = percentile(kap)
    summary = {
        "accuracy": {"ci_low_participants": float(acc_lo), "ci_high_participants": float(acc_hi)},
        "kappa": {
            "ci_low_participants": float(kap_lo),
            "ci_high_participants": float(kap_hi),
            "se_participants": float(np.nanstd(kap, ddof=1)),
        },
        "settings": {
            "method": "percentile bootstrap over participants",
            "resamples": resamples,
            "seed": seed,
            "participants": int(counts.shape[0]),
        },
    }
    return table, summary
