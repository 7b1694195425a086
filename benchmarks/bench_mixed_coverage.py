"""Benchmark: do the mixed model's 95 % intervals cover 95 % of the time?

Simulates ``--studies`` (default 500, seeded) studies of the design in issue #12:
12 participants x 6 profiles x 3 trials, ``logit P(correct) = b0 + b_profile +
u_participant`` with ``u ~ N(0, 1.5^2)``, and fits each one twice in the same run:

* the reported fit, :func:`analysis.mixed.mixed_model` (maximum likelihood,
  adaptive Gauss-Hermite; Wald intervals);
* the baseline, the previous fit: ``statsmodels``' ``BinomialBayesMixedGLM.fit_vb``
  (variational Bayes; intervals posterior mean +- 1.96 posterior SD).

Printed: coverage of the intercept, each profile contrast and the participant SD,
with the Monte Carlo standard error, and the time per fit. Exit 1 when a reported
coverage of the intercept or a contrast falls outside 93-97 %.

Usage: ``python benchmarks/bench_mixed_coverage.py [--studies 500] [--seed 2026]``.
"""

from __future__ import annotations

import argparse
import sys
import time
import warnings

import numpy as np
import pandas as pd
from scipy.special import expit

PROFILES = ("low", "high", "slow", "fast", "neg", "pos")
BETA = np.array([0.5, -0.5, 0.3, 0.8, -1.0, 0.0])  # intercept (low), then contrasts
SD, PEOPLE, REPEATS = 1.5, 12, 3


def simulate(rng: np.random.Generator) -> pd.DataFrame:
    """One study's answers: participant, profile, correct."""
    group = np.repeat(np.arange(PEOPLE), len(PROFILES) * REPEATS)
    prof = np.tile(np.arange(len(PROFILES)), PEOPLE * REPEATS)
    eta = BETA[0] + np.r_[0.0, BETA[1:]][prof] + SD * rng.normal(size=PEOPLE)[group]
    correct = rng.random(len(group)) < expit(eta)
    return pd.DataFrame(
        {
            "participant": [f"p{g:02d}" for g in group],
            "profile": [PROFILES[p] for p in prof],
            "correct": correct,
        }
    )


def reported(answers: pd.DataFrame) -> tuple[np.ndarray, np.ndarray, str] | None:
    from analysis.mixed import mixed_model

    table, _ = mixed_model(answers, PROFILES)
    if table is None or table["estimate"].isna().any():
        return None  # skipped or separated: no interval to check
    return (
        table[["ci_low", "ci_high"]].to_numpy(float),
        table["estimate"].to_numpy(float),
        table["method"].iloc[0],
    )


def baseline(answers: pd.DataFrame) -> np.ndarray:
    """The previous analysis.mixed: VB posterior mean +- 1.96 SD, SD row exp(mean +- 1.96 sd)."""
    from statsmodels.genmod.bayes_mixed_glm import BinomialBayesMixedGLM

    data = answers.assign(
        correct=answers["correct"].astype(float),
        profile=pd.Categorical(answers["profile"], categories=PROFILES),
    )
    model = BinomialBayesMixedGLM.from_formula(
        "correct ~ C(profile)", {"participant": "0 + C(participant)"}, data
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fit = model.fit_vb()
    mean, sd = np.asarray(fit.fe_mean), np.asarray(fit.fe_sd)
    vm, vs = float(fit.vcp_mean[0]), float(fit.vcp_sd[0])
    rows = np.column_stack([mean - 1.96 * sd, mean + 1.96 * sd])
    return np.vstack([rows, [np.exp(vm - 1.96 * vs), np.exp(vm + 1.96 * vs)]])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--studies", type=int, default=500)
    ap.add_argument("--seed", type=int, default=2026)
    args = ap.parse_args()
    truth = np.r_[BETA, SD]
    rng = np.random.default_rng(args.seed)
    ours, base, methods, skipped = [], [], {}, 0
    t_ours = t_base = 0.0
    for _ in range(args.studies):
        answers = simulate(rng)
        t0 = time.perf_counter()
        fit = reported(answers)
        t1 = time.perf_counter()
        vb = baseline(answers)
        t_base += time.perf_counter() - t1
        t_ours += t1 - t0
        if fit is None:
            skipped += 1
            continue
        ours.append((fit[0][:, 0] <= truth) & (truth <= fit[0][:, 1]))
        methods[fit[2]] = methods.get(fit[2], 0) + 1
        base.append((vb[:, 0] <= truth) & (truth <= vb[:, 1]))
    ours_c, base_c = np.mean(ours, axis=0), np.mean(base, axis=0)
    n = len(ours)
    print(
        f"{args.studies} simulated studies (seed {args.seed}): {PEOPLE} participants x "
        f"{len(PROFILES)} profiles x {REPEATS} trials, participant SD {SD}; {n} fitted, "
        f"{skipped} left out (separation); methods: {methods}"
    )
    mc_se = np.sqrt(0.95 * 0.05 / n)
    print(f"{'term':<16} {'ML GLMM':>8} {'VB (old)':>9}   Monte Carlo SE {mc_se:.3f}")
    names = ["intercept", *[f"{p} - {PROFILES[0]}" for p in PROFILES[1:]], "participant SD"]
    for name, a, b in zip(names, ours_c, base_c, strict=True):
        print(f"{name:<16} {a:8.3f} {b:9.3f}")
    print(
        f"time per fit: ML {1e3 * t_ours / args.studies:.0f} ms, VB "
        f"{1e3 * t_base / args.studies:.0f} ms"
    )
    ok = bool(np.all((ours_c[:6] >= 0.93) & (ours_c[:6] <= 0.97)))
    print("target: 93-97 % for the intercept and the contrasts:", "pass" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
