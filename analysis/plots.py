"""Figures for the report, drawn on ``matplotlib.figure.Figure`` objects.

No pyplot and no global backend switch: each function returns a Figure that
renders with the Agg canvas (``save`` writes a PNG), so the package is safe to
use from scripts, servers and notebooks alike.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from analysis.contract import AXES, EMOTIONS

_EMOTION_COLOURS = (
    "#6a3d9a",
    "#1f78b4",
    "#e31a1c",
    "#fb9a99",
    "#ff7f00",
    "#33a02c",
    "#b2df8a",
    "#a6cee3",
)


def label(name: str) -> str:
    """A readable label for an id: ``high_expressivity`` -> ``high expressivity``."""
    return str(name).replace("_", " ")


def save(fig: Figure, path: str | Path, dpi: int = 150) -> Path:
    """Write ``fig`` as a PNG and return the path."""
    path = Path(path)
    fig.savefig(path, dpi=dpi, format="png")
    return path


def error_bars(centre: npt.ArrayLike, low: npt.ArrayLike, high: npt.ArrayLike) -> np.ndarray:
    """``yerr`` for matplotlib: (2, n) distances below and above, never negative.

    NaN limits (an interval that does not exist) draw no bar instead of failing.
    """
    c = np.asarray(centre, dtype=float)
    below = np.nan_to_num(c - np.asarray(low, dtype=float), nan=0.0)
    above = np.nan_to_num(np.asarray(high, dtype=float) - c, nan=0.0)
    return np.clip(np.vstack([below, above]), 0.0, None)


def confusion_heatmap(counts: pd.DataFrame, title: str = "") -> Figure:
    """Row percentages on a fixed 0-100 % scale, each cell annotated with % and count."""
    pct = counts.div(counts.sum(axis=1).replace(0, np.nan), axis=0).to_numpy(float) * 100
    n_rows, n_cols = pct.shape
    fig = Figure(figsize=(1.1 * n_cols + 3.2, 0.75 * n_rows + 2.2), layout="constrained")
    ax = fig.subplots()
    im = ax.imshow(pct, cmap="Blues", vmin=0, vmax=100, aspect="auto")
    for i in range(n_rows):
        for j in range(n_cols):
            v = pct[i, j]
            text = "–" if np.isnan(v) else f"{v:.0f}%\n({counts.iat[i, j]})"
            ax.text(
                j,
                i,
                text,
                ha="center",
                va="center",
                fontsize=8,
                color="white" if (not np.isnan(v) and v > 55) else "black",
            )
    ax.set_xticks(range(n_cols), [label(c) for c in counts.columns], rotation=35, ha="right")
    ax.set_yticks(range(n_rows), [label(r) for r in counts.index])
    ax.set_xlabel("answer")
    ax.set_ylabel("profile presented")
    ax.set_title(title or "Confusion matrix (row %)")
    fig.colorbar(im, ax=ax, label="% of presentations", shrink=0.8)
    return fig


def hit_rates(table: pd.DataFrame, k: int) -> Figure:
    """Raw hit rate per profile with its Wilson 95 % interval and the chance line 1/k."""
    fig = Figure(figsize=(1.0 * len(table) + 2.5, 4.0), layout="constrained")
    ax = fig.subplots()
    x = np.arange(len(table))
    rate = table["hit_rate"].to_numpy(float)
    err = error_bars(rate, table["ci_low"], table["ci_high"])
    ax.bar(x, rate, color="#9ecae1", edgecolor="#3182bd", label="hit rate")
    ax.errorbar(x, rate, yerr=err, fmt="none", ecolor="black", capsize=4, label="Wilson 95 % CI")
    ax.axhline(1.0 / k, color="#e6550d", linestyle="--", label=f"chance (1/{k})")
    ax.set_xticks(x, [label(p) for p in table["profile"]], rotation=30, ha="right")
    ax.set_ylim(0, 1)
    ax.set_ylabel("proportion correct")
    ax.set_title("Hit rate per profile")
    fig.legend(loc="outside lower center", ncol=3, fontsize=8, frameon=False)
    return fig


def hu_plot(table: pd.DataFrame, per_participant: pd.DataFrame) -> Figure:
    """Pooled Hu per profile (bars), each participant's Hu (points) and the chance pc (ticks)."""
    fig = Figure(figsize=(1.0 * len(table) + 2.5, 4.0), layout="constrained")
    ax = fig.subplots()
    rng = np.random.default_rng(0)
    x = np.arange(len(table))
    ax.bar(x, table["hu"].fillna(0), color="#c7e9c0", edgecolor="#31a354", label="Hu (pooled)")
    for i, prof in enumerate(table["profile"]):
        pts = per_participant.loc[per_participant["profile"] == prof, "hu"].dropna()
        ax.scatter(
            i + rng.uniform(-0.18, 0.18, len(pts)),
            pts,
            s=12,
            color="#006d2c",
            alpha=0.6,
            label="participants" if i == 0 else None,
            zorder=3,
        )
    ax.scatter(
        x, table["pc"], marker="_", s=400, color="#e6550d", label="chance pc (pooled)", zorder=4
    )
    ax.set_xticks(x, [label(p) for p in table["profile"]], rotation=30, ha="right")
    ax.set_ylim(0, 1)
    ax.set_ylim(-0.02, 1.04)
    ax.set_ylabel("unbiased hit rate Hu")
    ax.set_title("Wagner's unbiased hit rate")
    fig.legend(loc="outside lower center", ncol=3, fontsize=8, frameon=False)
    return fig


def ratings_plot(
    summary: pd.DataFrame,
    means: dict[str, pd.DataFrame],
    scales: dict[str, tuple[float | None, float | None]] | None = None,
    prompts: dict[str, str] | None = None,
    kinds: dict[str, str] | None = None,
) -> Figure:
    """One panel per rating question: participant means (points) and mean ± 95 % CI.

    ``scales`` maps a question to its (min, max), used as the y range when known (a
    Likert scale gets one tick per point); ``prompts`` to the question text, used as
    the axis label (the id when there is none); ``kinds`` to ``slider`` or ``likert``.
    """
    qids = list(dict.fromkeys(summary["question"]))
    fig = Figure(figsize=(5.0 * len(qids), 4.0), layout="constrained")
    axes = np.atleast_1d(fig.subplots(1, len(qids)))
    rng = np.random.default_rng(1)
    for ax, qid in zip(axes, qids, strict=True):
        sub = summary[summary["question"] == qid].reset_index(drop=True)
        for i, prof in enumerate(sub["profile"]):
            pts = means[qid].loc[means[qid]["profile"] == prof, "mean"]
            ax.scatter(
                i + rng.uniform(-0.15, 0.15, len(pts)),
                pts,
                s=10,
                color="#9e9ac8",
                alpha=0.6,
                zorder=2,
            )
        err = error_bars(sub["mean"], sub["ci_low"], sub["ci_high"])
        ax.errorbar(
            range(len(sub)), sub["mean"], yerr=err, fmt="o", color="#54278f", capsize=4, zorder=3
        )
        ax.set_xticks(range(len(sub)), [label(p) for p in sub["profile"]], rotation=30, ha="right")
        _scale_axis(ax, (scales or {}).get(qid, (None, None)), (kinds or {}).get(qid, ""))
        prompt = (prompts or {}).get(qid) or qid
        ax.set_ylabel(textwrap.fill(prompt, 40), fontsize=9)
        ax.set_title(f"{qid}: mean of participant means ± 95 % CI", fontsize=10)
    return fig


def _scale_axis(ax: Axes, scale: tuple[float | None, float | None], kind: str) -> None:
    low, high = scale
    if low is None or high is None:
        return
    pad = 0.03 * (high - low)
    ax.set_ylim(low - pad, high + pad)
    if kind == "likert" and high - low <= 20:
        ax.set_yticks(np.arange(low, high + 1))


def trajectory_plot(trial: pd.DataFrame, title: str = "") -> Figure:
    """The PAD path of one trial in three projections, coloured by time."""
    fig = Figure(figsize=(11.0, 3.9), layout="constrained")
    axes = fig.subplots(1, 3)
    t = trial["time"].to_numpy() - trial["time"].iloc[0]
    for ax, (i, j) in zip(axes, ((0, 1), (0, 2), (1, 2)), strict=True):
        a, b = trial[AXES[i]].to_numpy(), trial[AXES[j]].to_numpy()
        ax.plot(a, b, color="0.8", linewidth=0.8, zorder=1)
        sc = ax.scatter(a, b, c=t, s=4, cmap="viridis", zorder=2)
        ax.set_xlim(-1.05, 1.05)
        ax.set_ylim(-1.05, 1.05)
        ax.set_aspect("equal")
        ax.axhline(0, color="0.6", linewidth=0.5)
        ax.axvline(0, color="0.6", linewidth=0.5)
        ax.set_xlabel(AXES[i])
        ax.set_ylabel(AXES[j])
    fig.colorbar(sc, ax=axes, label="time in trial (s)", shrink=0.8)
    fig.suptitle(title or "PAD trajectory")
    return fig


def timecourse_plot(trial: pd.DataFrame, title: str = "") -> Figure:
    """N(t) (dashed) and C(t) (solid) of the eight emotions during one trial."""
    fig = Figure(figsize=(10.0, 4.2), layout="constrained")
    ax = fig.subplots()
    t = trial["time"].to_numpy() - trial["time"].iloc[0]
    for colour, e in zip(_EMOTION_COLOURS, EMOTIONS, strict=True):
        ax.plot(t, trial[f"n_{e}"], color=colour, linestyle="--", linewidth=0.9, alpha=0.8)
        ax.plot(t, trial[f"c_{e}"], color=colour, linewidth=1.6, label=e)
    ax.set_xlabel("time in trial (s)")
    ax.set_ylabel("value")
    ax.set_ylim(-0.02, 1.02)
    fig.legend(
        ncol=8,
        fontsize=8,
        frameon=False,
        loc="outside lower center",
        title="solid: displayed C, dashed: activation N",
        title_fontsize=8,
    )
    ax.set_title(title or "Activation and displayed expression")
    return fig


def amplitude_plot(table: pd.DataFrame) -> Figure:
    """Accuracy (Wilson 95 % CI) per bin of gesture amplitude."""
    fig = Figure(figsize=(5.5, 4.0), layout="constrained")
    ax = fig.subplots()
    mid = (table["low"].to_numpy(float) + table["high"].to_numpy(float)) / 2
    err = error_bars(table["accuracy"], table["ci_low"], table["ci_high"])
    ax.errorbar(mid, table["accuracy"], yerr=err, fmt="o-", color="#3182bd", capsize=4)
    ax.set_xlabel("mean distance of the PAD point from the centre (bin centre)")
    ax.set_ylabel("proportion correct")
    ax.set_ylim(0, 1)
    ax.set_title("Recognition against gesture amplitude")
    return fig
