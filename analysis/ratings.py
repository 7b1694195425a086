"""Slider and Likert answers per profile, and pole comparisons per dimension.

Trials of one participant are not independent, so every statistic here is
computed on participant means: each participant's mean rating of a profile,
then the mean of those across participants with a Student t 95 % interval. A
dimension's two poles are compared with a paired t-test (``scipy.stats.ttest_rel``)
and a Wilcoxon signed-rank test (``scipy.stats.wilcoxon``) across the participants
who rated both.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import stats

from analysis.contract import DIMENSIONS
from analysis.readers import Question


def rating_questions(questions: tuple[Question, ...], trials: pd.DataFrame) -> list[str]:
    """Ids of the slider and Likert questions that have a column in ``trials``."""
    return [q.id for q in questions if q.type in ("slider", "likert") and q.id in trials]


def participant_means(trials: pd.DataFrame, qid: str) -> pd.DataFrame:
    """``participant, profile, mean`` of the answers to ``qid`` (answers that are NaN skipped)."""
    sub = trials[["participant", "profile", qid]].dropna(subset=[qid])
    out = sub.groupby(["participant", "profile"], sort=True)[qid].mean()
    return out.rename("mean").reset_index()


def _t_interval(values: np.ndarray) -> tuple[float, float, float, float]:
    n = len(values)
    mean = float(values.mean()) if n else np.nan
    if n < 2:
        return mean, np.nan, np.nan, np.nan
    sd = float(values.std(ddof=1))
    half = stats.t.ppf(0.975, n - 1) * sd / np.sqrt(n)
    return mean, sd, mean - half, mean + half


def _clip(
    interval: tuple[float, float, float, float], scale: tuple[float | None, float | None]
) -> tuple[float, float, float, float]:
    mean, sd, low, high = interval
    lo, hi = scale
    return (mean, sd, low if lo is None else max(low, lo), high if hi is None else min(high, hi))


def rating_summary(
    trials: pd.DataFrame,
    qids: list[str],
    profiles: tuple[str, ...],
    scales: dict[str, tuple[float | None, float | None]] | None = None,
) -> pd.DataFrame:
    """Per question and profile: ``question, profile, n_trials, n_participants, mean, sd,
    ci_low, ci_high`` (mean, sd and interval over participant means).

    ``scales`` maps a question to its (min, max): the t interval is clipped to the
    scale (a mean of 0-100 ratings cannot lie outside [0, 100]); NaN limits stay NaN.
    """
    rows = []
    for qid in qids:
        means = participant_means(trials, qid)
        scale = (scales or {}).get(qid, (None, None))
        for prof in profiles:
            vals = means.loc[means["profile"] == prof, "mean"].to_numpy(float)
            n_trials = int(trials.loc[trials["profile"] == prof, qid].notna().sum())
            rows.append((qid, prof, n_trials, len(vals), *_clip(_t_interval(vals), scale)))
    cols = ["question", "profile", "n_trials", "n_participants", "mean", "sd", "ci_low", "ci_high"]
    return pd.DataFrame(rows, columns=cols)


def _paired(a: np.ndarray, b: np.ndarray) -> tuple[float, float, float, float]:
    if len(a) < 2 or np.all(a == b):
        return np.nan, np.nan, np.nan, np.nan
    t = stats.ttest_rel(a, b)
    w = stats.wilcoxon(a, b)
    return float(t.statistic), float(t.pvalue), float(w.statistic), float(w.pvalue)


def pole_comparisons(trials: pd.DataFrame, qids: list[str]) -> pd.DataFrame:
    """Per question and dimension present: ``question, dimension, pole_a, pole_b, n,
    mean_a, mean_b, t, p_t, w, p_wilcoxon`` (two-sided, across participants)."""
    rows = []
    for qid in qids:
        wide = participant_means(trials, qid).pivot(
            index="participant", columns="profile", values="mean"
        )
        for dim, (a, b) in DIMENSIONS.items():
            if a not in wide or b not in wide:
                continue
            pair = wide[[a, b]].dropna()
            va, vb = pair[a].to_numpy(float), pair[b].to_numpy(float)
            rows.append(
                (
                    qid,
                    dim,
                    a,
                    b,
                    len(pair),
                    va.mean() if len(va) else np.nan,
                    vb.mean() if len(vb) else np.nan,
                    *_paired(va, vb),
                )
            )
    cols = [
        "question",
        "dimension",
        "pole_a",
        "pole_b",
        "n",
        "mean_a",
        "mean_b",
        "t",
        "p_t",
        "w",
        "p_wilcoxon",
    ]
    return pd.DataFrame(rows, columns=cols)
