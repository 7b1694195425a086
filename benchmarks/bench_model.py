"""One model step (Act + curves + dynamics, 8 emotions): PADlab's kernel vs plain numpy.

Goal (issue 2): median <= 5 us per step and >= 5x faster than a straightforward
numpy implementation of the same step, measured here in the same run. Each step
is timed individually with perf_counter_ns (the timer's own cost, ~0.1 us, is
included in both). Prints a Markdown block for benchmarks/RESULTS.md.
"""

from __future__ import annotations

import platform
import time
from datetime import datetime, timezone
from math import comb

import numpy as np

from experiment.model.curves import power_coefficients
from experiment.model.pad import load_corners
from experiment.model.profiles import load_profile
from experiment.model.step import ExpressiveModel

STEPS = 100_000


class NumpyStep:
    """The same step written directly in numpy, vectorised over the 8 emotions.

    Curves are raised to a common degree (exact degree elevation) so that the
    eight x(t) = N equations are solved together: safeguarded Newton on the
    power form, as in the kernel, until every step or residual is below 1e-15.
    """

    def __init__(self, profile, corners):
        settings = profile.ordered()
        self.a = corners.vectors
        self.norm2 = corners.norms2
        self.inc = np.array([s.inc for s in settings])
        self.dec = np.array([s.dec for s in settings])
        deg = max(s.curve.degree for s in settings)
        xs = np.array([_elevate(s.curve.xs, deg) for s in settings])
        self.ys = np.array([_elevate(s.curve.ys, deg) for s in settings])
        self.ax = np.array([power_coefficients(x) for x in xs])  # (8, deg+1)
        self.dax = self.ax[:, 1:] * np.arange(1, deg + 1)  # derivative coefficients
        self.powers = np.arange(deg + 1)
        self.binom = np.array([comb(deg, j) for j in range(deg + 1)], dtype=float)
        self.c = np.zeros(8)

    def target(self, n):
        t, lo, hi = n.copy(), np.zeros(8), np.ones(8)
        active = (n > 0) & (n < 1)
        for _ in range(60):
            x = (self.ax * t[:, None] ** self.powers).sum(axis=1)
            slope = (self.dax * t[:, None] ** self.powers[:-1]).sum(axis=1)
            f = x - n
            active &= np.abs(f) > 2e-16  # converged where x(t) = N to rounding: keep t
            lo = np.where(f < 0, t, lo)
            hi = np.where(f > 0, t, hi)
            with np.errstate(divide="ignore", invalid="ignore"):
                cand = t - f / slope
            cand = np.where((cand > lo) & (cand < hi), cand, 0.5 * (lo + hi))
            converged = np.abs(cand - t) <= 1e-15
            t = np.where(active, cand, t)
            active &= ~converged
            if not active.any():
                break
        t = np.where(n <= 0, 0.0, np.where(n >= 1, 1.0, t))
        k = len(self.powers) - 1
        basis = self.binom * t[:, None] ** self.powers * (1 - t[:, None]) ** (k - self.powers)
        return np.clip((basis * self.ys).sum(axis=1), 0, 1)

    def step(self, m, dt):
        m = np.clip(np.asarray(m, dtype=float), -1, 1)
        n = np.clip((self.a @ m) / self.norm2, 0, 1)
        t = self.target(n)
        k = dt * 60
        self.c = self.c + np.clip(t - self.c, -self.dec / 10 * k, self.inc / 10 * k)
        return n, t, self.c


def _elevate(coef, degree):
    """Bernstein coefficients raised to ``degree`` (the same polynomial)."""
    b = np.asarray(coef, dtype=float)
    while len(b) - 1 < degree:
        k = len(b) - 1
        i = np.arange(1, k + 1)
        b = np.concatenate([[b[0]], i / (k + 1) * b[:-1] + (1 - i / (k + 1)) * b[1:], [b[-1]]])
    return b


def time_steps(step, points, dt):
    times = np.empty(len(points), dtype=np.int64)
    clock = time.perf_counter_ns
    for i, m in enumerate(points):
        t0 = clock()
        step(m, dt)
        times[i] = clock() - t0
    return times / 1000.0  # microseconds


def main() -> None:
    corners = load_corners()
    profile = load_profile("high_expressivity")  # degree-2 curves: Newton does real work
    rng = np.random.default_rng(0)
    walk = np.clip(np.cumsum(rng.normal(0, 0.05, size=(STEPS, 3)), axis=0), -1, 1)
    model = ExpressiveModel(profile, corners)
    model.step(walk[0], 1 / 60)  # compile / load the cached kernel outside the timing
    ours = time_steps(model.step, walk, 1 / 60)
    out = np.empty((3, 8))
    ours_into = time_steps(lambda m, dt: model.step_into(m, dt, out), walk, 1 / 60)
    base_model = NumpyStep(profile, corners)
    n_base = STEPS
    base = time_steps(base_model.step, walk[:n_base], 1 / 60)
    # Cross-check: both implementations give the same C on the baseline's steps.
    check = ExpressiveModel(profile, corners)
    ref = NumpyStep(profile, corners)
    worst = max(
        np.max(np.abs(check.step(m, 1 / 60).c - ref.step(m, 1 / 60)[2])) for m in walk[:2000]
    )
    med, p99 = np.median(ours), np.percentile(ours, 99)
    med_i, p99_i = np.median(ours_into), np.percentile(ours_into, 99)
    bmed, bp99 = np.median(base), np.percentile(base, 99)
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    print(f"""## Model step (benchmarks/bench_model.py)

{stamp}; {platform.machine()} {platform.processor() or ""}, {_cpus()} cores, Python
{platform.python_version()}, numpy {np.__version__}; profile `high_expressivity`
(degree-2 curves), a random walk of {STEPS:,} PAD points at dt = 1/60.

| implementation | steps | median (us) | p99 (us) | speed-up vs numpy (median) |
|---|---:|---:|---:|---:|
{_row("`ExpressiveModel.step` (returns copies)", STEPS, med, p99, bmed / med)}
{_row("`ExpressiveModel.step_into` (no allocation)", STEPS, med_i, p99_i, bmed / med_i)}
{_row("plain numpy (vectorised over emotions, safeguarded Newton)", n_base, bmed, bp99, 1.0)}

Largest |C| difference between the two on 2,000 steps: {worst:.1e}.
Goal: median <= 5 us and >= 5x faster than numpy.
""")


def _row(name: str, steps: int, median: float, p99: float, speedup: float) -> str:
    return f"| {name} | {steps:,} | {median:.2f} | {p99:.2f} | {speedup:.1f}x |"


def _cpus() -> int:
    import os

    return os.cpu_count() or 0


if __name__ == "__main__":
    main()
