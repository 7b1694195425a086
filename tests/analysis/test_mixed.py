"""The mixed model: quadrature against scipy's quad, fits against statsmodels, honest rows."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import statsmodels.api as sm
from scipy import integrate, stats
from scipy.special import expit

import analysis
from analysis import mixed
from analysis.glmm import Clustered, GlmmFit, cluster_loglik, fit_glmm
from analysis.mixed import mixed_model


def _simulated(seed: int, people: int = 12, sd: float = 1.5):
    """12 participants x 6 profiles x 3 trials, the issue's design."""
    rng = np.random.default_rng(seed)
    group = np.repeat(np.arange(people), 18)
    prof = np.tile(np.arange(6), people * 3)
    x = np.column_stack([np.ones(len(group))] + [(prof == k).astype(float) for k in range(1, 6)])
    beta = np.array([0.5, -0.5, 0.3, 0.8, -1.0, 0.0])
    y = rng.random(len(group)) < expit(x @ beta + sd * rng.normal(size=people)[group])
    return x, y.astype(float), group, prof


def test_adaptive_quadrature_matches_scipy_quad():
    x, y, group, _ = _simulated(1)
    beta, sd = np.array([0.4, -0.3, 0.2, 0.9, -1.1, 0.1]), 1.5
    ours = cluster_loglik(beta, sd, Clustered.build(x, y, group))
    for i in range(12):
        m = group == i
        eta = x[m] @ beta

        def f(v, m=m, eta=eta):
            lin = eta + sd * v
            return np.exp(
                np.sum(y[m] * np.log(expit(lin)) + (1 - y[m]) * np.log(expit(-lin)))
            ) * stats.norm.pdf(v)

        # Reference: the same integral by adaptive Gauss-Kronrod (scipy.integrate.quad).
        ref = np.log(integrate.quad(f, -12, 12, epsabs=0, epsrel=1e-12, limit=200)[0])
        assert ours[i] == pytest.approx(ref, abs=1e-6)


def test_fit_is_stable_in_the_number_of_nodes():
    x, y, group, _ = _simulated(2)
    a, b = fit_glmm(x, y, group, nodes=15), fit_glmm(x, y, group, nodes=40)
    assert a.converged and b.converged
    assert a.beta == pytest.approx(b.beta, abs=1e-4)
    assert a.sigma == pytest.approx(b.sigma, abs=1e-4)


def test_without_a_random_effect_the_likelihood_is_the_logistic_one():
    # sigma -> 0: each cluster's integral is the plain Bernoulli likelihood, which
    # statsmodels' GLM Binomial maximises; its log likelihood at its own estimate is the
    # reference value.
    x, y, group, _ = _simulated(3)
    glm = sm.GLM(y, x, family=sm.families.Binomial()).fit()
    ours = cluster_loglik(np.asarray(glm.params), 1e-9, Clustered.build(x, y, group)).sum()
    assert ours == pytest.approx(glm.llf, abs=1e-8)


def test_standard_errors_are_the_inverse_hessian_of_quad():
    # Check one SE with an independent computation: the curvature of the quad-based log
    # likelihood along the intercept, at the fitted values, by central differences.
    x, y, group, _ = _simulated(4)
    fit = fit_glmm(x, y, group)

    def ll(b0: float) -> float:
        beta = fit.beta.copy()
        beta[0] = b0
        return cluster_loglik(beta, fit.sigma, Clustered.build(x, y, group), nodes=60).sum()

    h = 1e-3
    curv = -(ll(fit.beta[0] + h) - 2 * ll(fit.beta[0]) + ll(fit.beta[0] - h)) / h**2
    # The SE from the full inverse Hessian is at least the conditional one, 1/sqrt(curv).
    assert fit.se[0] >= 1 / np.sqrt(curv) - 1e-6
    assert fit.se[0] < 3 / np.sqrt(curv)


def _answers(x, y, group, prof) -> pd.DataFrame:
    names = ["low", "high", "slow", "fast", "neg", "pos"]
    return pd.DataFrame(
        {
            "participant": [f"p{g}" for g in group],
            "profile": [names[p] for p in prof],
            "correct": y.astype(bool),
        }
    )


def test_table_columns_and_rows():
    x, y, group, prof = _simulated(5)
    table, note = mixed_model(
        _answers(x, y, group, prof), ("low", "high", "slow", "fast", "neg", "pos")
    )
    assert list(table.columns) == [
        "term",
        "estimate",
        "se",
        "ci_low",
        "ci_high",
        "p",
        "method",
        "probability",
    ]
    assert table["term"].tolist() == [
        "(intercept: low)",
        "high",
        "slow",
        "fast",
        "neg",
        "pos",
        "participant SD",
    ]
    assert set(table["method"]) == {"ML GLMM (adaptive Gauss-Hermite)"}
    fit = fit_glmm(x, y, group)
    # Same model, clusters in another order (labels "p10" < "p2"): the optimiser ends within
    # its tolerance (gradient below 1e-3, then Newton steps) of the same maximum.
    assert table["estimate"].iloc[:6].to_numpy() == pytest.approx(fit.beta, abs=1e-5)
    assert table["estimate"].iloc[6] == pytest.approx(fit.sigma, abs=1e-5)
    assert note.startswith("mixed model fitted by maximum likelihood")


def test_separation_is_reported_not_estimated():
    x, y, group, prof = _simulated(6)
    answers = _answers(x, y, group, prof)
    answers.loc[answers["profile"] == "fast", "correct"] = False  # 0/36 correct
    table, note = mixed_model(answers, ("low", "high", "slow", "fast", "neg", "pos"))
    row = table.set_index("term").loc["fast"]
    assert np.isnan(row["estimate"]) and row["method"] == (
        "separation (0/36 correct): not estimable"
    )
    assert "separation: fast 0/36 correct" in note


def test_identical_participants_put_the_sd_on_the_boundary():
    # Every participant answers alike (the same 2 of 3 right per profile), so the spread of
    # participant totals is below binomial and the ML participant SD is 0; the fixed effects
    # are then those of the ordinary logistic regression.
    answers = pd.DataFrame(
        {
            "participant": np.repeat([f"p{i}" for i in range(8)], 6),
            "profile": np.tile(["a", "a", "a", "b", "b", "b"], 8),
            "correct": np.tile([True, True, False, True, False, False], 8),
        }
    )
    table, note = mixed_model(answers, ("a", "b"))
    sd_row = table.set_index("term").loc["participant SD"]
    assert sd_row["estimate"] == 0.0 and np.isnan(sd_row["ci_high"])
    # logit(2/3) = log 2 and logit(1/3) - logit(2/3) = -2 log 2: the cell proportions.
    assert table["estimate"].iloc[:2].tolist() == pytest.approx([np.log(2), -2 * np.log(2)])
    assert "participant SD is estimated at 0" in note


def test_ordinary_logistic_matches_statsmodels():
    x, y, _, _ = _simulated(8)
    ref = sm.GLM(y, x, family=sm.families.Binomial()).fit()
    est, se = mixed._logistic(x, y)
    # statsmodels stops IRLS at a deviance change of 1e-8, which leaves ~5e-8 in the SEs.
    assert est == pytest.approx(np.asarray(ref.params), abs=1e-6)
    assert se == pytest.approx(np.asarray(ref.bse), abs=1e-6)


def test_gee_fallback_when_the_fit_does_not_converge(monkeypatch):
    x, y, group, prof = _simulated(7)
    failed = GlmmFit(np.zeros(6), np.zeros(6), 1.0, 0.1, 0.0, False, "test: no convergence")
    monkeypatch.setattr(mixed, "fit_glmm", lambda *a, **k: failed)
    table, note = mixed_model(
        _answers(x, y, group, prof), ("low", "high", "slow", "fast", "neg", "pos")
    )
    ref = sm.GEE(
        y, x, groups=group, family=sm.families.Binomial(), cov_struct=sm.cov_struct.Exchangeable()
    ).fit()
    assert table["estimate"].to_numpy() == pytest.approx(np.asarray(ref.params), abs=1e-8)
    assert table["se"].to_numpy() == pytest.approx(np.asarray(ref.bse), abs=1e-8)
    assert set(table["method"]) == {"GEE (exchangeable, robust SE)"}
    assert "did not converge (test: no convergence)" in note


def test_small_coverage_simulation():
    # A small seeded version of benchmarks/bench_mixed_coverage.py: 40 studies of the
    # issue's design. Expected coverage 0.95; with 40 studies the binomial SD is 0.034,
    # so the stated tolerance is [0.80, 1.0] (about 4 SD below).
    hits = 0
    for seed in range(40):
        x, y, group, _ = _simulated(100 + seed)
        fit = fit_glmm(x, y, group)
        hits += abs(fit.beta[0] - 0.5) <= 1.96 * fit.se[0]
    assert 0.80 <= hits / 40 <= 1.0


def test_skipped_below_five_participants():
    answers = pd.DataFrame(
        {
            "participant": ["1", "2", "3", "4"] * 4,
            "profile": ["a", "b"] * 8,
            "correct": [True, False, False, True] * 4,
        }
    )
    table, note = mixed_model(answers, ("a", "b"))
    assert table is None
    assert note == "mixed model skipped: 4 participant(s), at least 5 needed"


def test_pipeline_writes_the_ml_table(random_study):
    res = analysis.analyse(random_study, fit=False)
    table = res.tables["mixed_model"]
    assert table["term"].tolist()[0] == "(intercept: low_expressivity)"
    assert table["term"].tolist()[-1] == "participant SD"
    rec = res.tables["recognition"]
    # Random answering: no participant differences, so the typical-participant probability
    # is close to the pooled hit rate (within 0.03 for 200 trials per profile).
    assert table["probability"].iloc[:6].to_numpy() == pytest.approx(
        rec["hit_rate"].to_numpy(), abs=0.03
    )
