"""Plots researchers design profiles with: each curve and its step response."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from experiment.model.pad import EMOTIONS, Corners, load_corners
from experiment.model.profiles import Profile
from experiment.model.step import ExpressiveModel

COLOURS = ("#7b2cbf", "#3a0ca3", "#d00000", "#9d4edd", "#f48c06", "#2a9d8f", "#52b788", "#e9c46a")


def step_response(
    profile: Profile,
    emotion: str,
    hold: float,
    release: float,
    rate: float = 60.0,
    corners: Corners | None = None,
) -> tuple[np.ndarray, ...]:
    """Stick pushed to ``emotion``'s corner at t = 0, held ``hold`` s, released.

    Returns (times, C of that emotion) sampled at ``rate``.
    """
    corners = corners if corners is not None else load_corners()
    model = ExpressiveModel(profile, corners)
    corner = corners.vectors[EMOTIONS.index(emotion)]
    n = int(round((hold + release) * rate))
    times = np.arange(n) / rate
    c = np.empty(n)
    i = EMOTIONS.index(emotion)
    for k, t in enumerate(times):
        m = corner if t < hold else np.zeros(3)
        c[k] = model.step(m, 1.0 / rate).c[i]
    return times, c


def response_window(profile: Profile) -> float:
    """Long enough for the slowest emotion to rise fully (or decay), at least 1 s."""
    slowest = min(min(s.inc, s.dec) for s in profile.ordered())
    return max(1.0, 1.2 * (10.0 / slowest) / 60.0)


def plot_profile(profile: Profile, out: str | Path) -> Path:
    """Write a PNG: curves B_i(N) on the left, step responses C_i(t) on the right."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_curve, ax_step) = plt.subplots(1, 2, figsize=(11, 4.4), dpi=110)
    n = np.linspace(0.0, 1.0, 201)
    window = response_window(profile)
    for i, e in enumerate(EMOTIONS):
        s = profile.emotions[e]
        style = "-" if i < 4 else "--"
        ax_curve.plot(n, s.curve(n), style, color=COLOURS[i], lw=1.8, label=e)
        t, c = step_response(profile, e, window, window)
        ax_step.plot(
            t, c, style, color=COLOURS[i], lw=1.8, label=f"{e} (inc {s.inc:g}, dec {s.dec:g})"
        )
    ax_curve.plot([0, 1], [0, 1], ":", color="0.6", lw=1)
    ax_curve.set(
        xlim=(0, 1),
        ylim=(-0.02, 1.02),
        xlabel="activation N",
        ylabel="target T = B(N)",
        title="Curves",
    )
    ax_step.axvline(window, color="0.6", lw=1, ls=":")
    ax_step.set(
        xlim=(0, 2 * window),
        ylim=(-0.02, 1.02),
        xlabel="time (s)",
        ylabel="displayed C",
        title=f"Step response: corner held {window:.2g} s, released",
    )
    ax_curve.legend(fontsize=7, loc="upper left")
    ax_step.legend(fontsize=7, loc="upper right")
    fig.suptitle(f"Profile '{profile.name}': {profile.description}", fontsize=10)
    fig.tight_layout()
    out = Path(out)
    fig.savefig(out)
    plt.close(fig)
    return out
