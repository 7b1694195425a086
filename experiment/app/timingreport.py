"""What ``padlab timing`` measured, as numbers, a verdict, ``timing.json`` and a figure.

Kept apart from the measuring (:mod:`experiment.app.timing`) so the
arithmetic and the verdict can be tested without a window.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

#: A setup passes when at most this fraction of the loop's frames came late ...
MAX_DROPPED = 0.01
#: ... and input -> flip is at most this many frame periods at the median.
MAX_LATENCY_PERIODS = 1.0


def summary(seconds: Any) -> dict[str, float | int | None]:
    """Median, spread and extremes of durations in seconds, reported in milliseconds."""
    v = np.asarray(seconds, dtype=float) * 1000.0
    if v.size == 0:
        return {"n": 0, "median_ms": None}
    q = np.percentile(v, [1, 5, 50, 95, 99])
    return {
        "n": int(v.size),
        "median_ms": round(float(q[2]), 4),
        "sd_ms": round(float(v.std()), 4),
        "p1_ms": round(float(q[0]), 4),
        "p5_ms": round(float(q[1]), 4),
        "p95_ms": round(float(q[3]), 4),
        "p99_ms": round(float(q[4]), 4),
        "min_ms": round(float(v.min()), 4),
        "max_ms": round(float(v.max()), 4),
    }


def dropped(intervals: Any, period: float) -> int:
    """Refreshes missed over flip ``intervals`` (one per interval of 1.5 periods or more)."""
    v = np.asarray(intervals, dtype=float)
    return int(np.maximum(np.rint(v / period) - 1, 0).sum()) if v.size else 0


def late_frames(intervals: Any, period: float) -> int:
    """Frames shown one refresh or more after their slot (interval of 1.5 periods or more)."""
    v = np.asarray(intervals, dtype=float)
    return int((np.rint(v / period) >= 2).sum()) if v.size else 0


@dataclass
class TimingRun:
    """The raw measurements of one self-test (seconds)."""

    period: float
    bare_intervals: list[float] = field(default_factory=list)
    loop_intervals: list[float] = field(default_factory=list)
    draw: list[float] = field(default_factory=list)
    latency: list[float] = field(default_factory=list)
    cpu: list[float] = field(default_factory=list)
    leads: list[float] = field(default_factory=list)
    hid_intervals: list[float] | None = None
    hid_note: str = ""


def report(run: TimingRun, setup: dict[str, Any]) -> dict[str, Any]:
    """The timing.json content: the setup, each measure's summary and the verdict."""
    n_loop = len(run.loop_intervals)
    lost = dropped(run.loop_intervals, run.period)
    late = late_frames(run.loop_intervals, run.period)
    out: dict[str, Any] = {
        **setup,
        "frame_period_ms": round(run.period * 1000.0, 4),
        "flip_intervals_bare": summary(run.bare_intervals),
        "flip_intervals_loop": summary(run.loop_intervals),
        "dropped_frames": {
            "refreshes_missed": lost,
            "frames": n_loop,
            "frames_late": late,
            "fraction": round(late / n_loop, 5) if n_loop else None,
        },
        "face_draw_cost": summary(run.draw),
        "input_to_flip": summary(run.latency),
        "lead": summary(run.leads),
        "cpu_per_frame": summary(run.cpu),
        "hid_polling": (summary(run.hid_intervals) if run.hid_intervals is not None else None),
        "hid_note": run.hid_note or None,
    }
    out["verdict"] = verdict(out, run.period)
    return out


def verdict(rep: dict[str, Any], period: float) -> dict[str, Any]:
    """Pass/fail against the protocol's frame period, with one line per check."""
    lines, ok = [], True
    frac = rep["dropped_frames"]["fraction"] or 0.0
    good = frac <= MAX_DROPPED
    ok &= good
    d = rep["dropped_frames"]
    lines.append(
        f"{'ok' if good else 'FAIL'}: {d['frames_late']} of {d['frames']} frames "
        f"late ({frac:.1%}; at most {MAX_DROPPED:.0%}), {d['refreshes_missed']} "
        f"refreshes missed"
    )
    loop = rep["flip_intervals_loop"]
    if loop["median_ms"] is not None:
        good = abs(loop["median_ms"] - period * 1000) <= 0.1 * period * 1000
        ok &= good
        lines.append(
            f"{'ok' if good else 'FAIL'}: median flip interval {loop['median_ms']:.2f} "
            f"ms for a frame period of {period * 1000:.2f} ms (sd "
            f"{loop['sd_ms']:.2f} ms)"
        )
    lat = rep["input_to_flip"]
    if lat["median_ms"] is not None:
        good = lat["median_ms"] <= MAX_LATENCY_PERIODS * period * 1000
        ok &= good
        lines.append(
            f"{'ok' if good else 'FAIL'}: input -> flip {lat['median_ms']:.2f} ms "
            f"median, {lat['p99_ms']:.2f} ms p99 (face drawing "
            f"{rep['face_draw_cost']['median_ms']:.2f} ms median)"
        )
    if rep["hid_polling"] is not None and rep["hid_polling"]["median_ms"] is not None:
        lines.append(
            f"info: the stick reports every {rep['hid_polling']['median_ms']:.2f} ms (median)"
        )
    elif rep["hid_note"]:
        lines.append(f"info: {rep['hid_note']}")
    return {"pass": bool(ok), "lines": lines}


def write(rep: dict[str, Any], run: TimingRun, out: Path) -> tuple[Path, Path]:
    """``timing.json`` and ``flip_intervals.png`` in ``out`` (created if needed)."""
    out.mkdir(parents=True, exist_ok=True)
    path = out / "timing.json"
    path.write_text(json.dumps(rep, indent=2) + "\n", encoding="utf-8")
    return path, figure(run, out / "flip_intervals.png")


def figure(run: TimingRun, path: Path) -> Path:
    """Histograms of flip intervals: bare flips above, the frame loop below, the period marked."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(7, 5.5), dpi=100, sharex=True)
    data = [np.asarray(v) * 1000 for v in (run.bare_intervals, run.loop_intervals)]
    both = np.concatenate(data)
    hi = max(float(np.percentile(both, 99.5)) if both.size else 0.0, run.period * 2500)
    bins = [float(b) for b in np.linspace(0, hi, 100)]
    titles = ("bare flips (win.flip() back to back)", "frame loop (face drawn, adaptive lead)")
    for ax, values, title, colour in zip(
        axes, data, titles, ("tab:blue", "tab:orange"), strict=True
    ):
        if values.size:
            ax.hist(np.clip(values, 0, hi), bins=bins, color=colour)
        ax.axvline(
            run.period * 1000,
            color="k",
            linestyle="--",
            label=f"frame period {run.period * 1000:.2f} ms",
        )
        ax.set_title(
            f"{title}: {values.size} intervals, median "
            f"{float(np.median(values)) if values.size else float('nan'):.2f} ms",
            fontsize=10,
        )
        ax.set_ylabel("flips")
        ax.legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("flip interval (ms; the last bin holds everything longer)")
    fig.suptitle("padlab timing: flip intervals")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path
