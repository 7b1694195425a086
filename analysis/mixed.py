"""Mixed-effects logistic regression ``correct ~ profile [+ face ...] + (1 | participant)``.

Fitted by maximum likelihood (:mod:`analysis.glmm`: adaptive Gauss-Hermite
quadrature over the participant intercept), with Wald standard errors; 95 %
intervals and tests on the logit scale use t quantiles with between-within
degrees of freedom (:func:`between_within_df`). Each factor is treatment-coded
against its first level (the first presented profile). What the table cannot
honestly give is said instead:

* *separation*: a level whose trials were all correct (or all wrong) has an
  infinite maximum-likelihood contrast; its row says so (no number) and the
  model is fitted on the other levels;
* *participant SD at 0*: the likelihood is then maximised on the boundary, the
  model is an ordinary logistic regression, and the SD row reads 0 without an
  interval;
* *no convergence* (gradient not small, Hessian not positive definite): the
  population-averaged GEE of ``statsmodels`` (exchangeable working correlation,
  cluster-robust SEs) is reported instead, and the ``method`` column says so.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import stats
from scipy.special import expit

from analysis.glmm import fit_glmm

MIN_PARTICIPANTS = 5
BOUNDARY_SD = 0.01
COLUMNS = ["term", "estimate", "se", "ci_low", "ci_high", "p", "method", "probability"]
_Z = stats.norm.ppf(0.975)


def separated_levels(answers: pd.DataFrame, factors: tuple[str, ...]) -> list[tuple[str, str, str]]:
    """Levels whose trials were all correct or all wrong: (factor, level, "k/n correct")."""
    out = []
    for factor in factors:
        g = answers.groupby(factor, sort=False, observed=True)["correct"].agg(["sum", "size"])
        for level, (hits, n) in g.iterrows():
            if hits in (0, n):
                out.append((factor, str(level), f"{int(hits)}/{int(n)} correct"))
    return out


def design(answers: pd.DataFrame, levels: dict[str, list[str]]) -> tuple[np.ndarray, list[str]]:
    """Intercept plus treatment-coded columns (first level of each factor the reference)."""
    cols, names = [np.ones(len(answers))], []
    for factor, values in levels.items():
        column = answers[factor].astype(str).to_numpy()
        for level in values[1:]:
            cols.append((column == level).astype(float))
            names.append(f"{factor}: {level}" if factor != "profile" else level)
    ref = ", ".join(v[0] for v in levels.values())
    return np.column_stack(cols), [f"(intercept: {ref})", *names]


def between_within_df(x: np.ndarray, groups: np.ndarray) -> np.ndarray:
    """Degrees of freedom per fixed effect by the between-within rule.

    A column constant within every cluster (the intercept, a participant-level
    covariate) is a *between* term: df = clusters - between columns; any other column
    is a *within* term: df = observations - clusters - within columns (Schluchter &
    Elashoff 1990; SAS PROC GLIMMIX ``ddfm=betwithin``). With 12 participants the
    intercept's interval uses t(11) instead of the normal, which Wald intervals need:
    with the normal they cover the intercept 92 % of the time
    (``benchmarks/bench_mixed_coverage.py``).
    """
    codes = np.unique(groups, return_inverse=True)[1]
    n_groups = codes.max() + 1
    spread = [np.ptp(x[codes == g], axis=0) for g in range(n_groups)]
    between = ~np.any(np.vstack(spread) > 0, axis=0)
    df_between = max(n_groups - int(between.sum()), 1)
    df_within = max(len(x) - n_groups - int((~between).sum()), 1)
    return np.where(between, df_between, df_within).astype(float)


def _rows(
    names: list[str], est: np.ndarray, se: np.ndarray, df: np.ndarray, method: str
) -> list[tuple]:
    t = stats.t.ppf(0.975, df)
    p = 2.0 * stats.t.sf(np.abs(est / se), df)
    prob = expit(est[0] + np.r_[0.0, est[1:]])
    return [
        (n, e, s, e - q * s, e + q * s, pv, method, pr)
        for n, e, s, q, pv, pr in zip(names, est, se, t, p, prob, strict=True)
    ]


def _logistic(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Ordinary logistic regression by maximum likelihood (Newton), SEs from the inverse
    Fisher information (what ``statsmodels`` GLM Binomial gives; the tests compare)."""
    beta = np.zeros(x.shape[1])
    for _ in range(50):
        p = expit(x @ beta)
        info = x.T @ (x * (p * (1.0 - p))[:, None])
        move = np.linalg.solve(info, x.T @ (y - p))
        beta = beta + move
        if np.abs(move).max() < 1e-12:
            break
    p = expit(x @ beta)
    info = x.T @ (x * (p * (1.0 - p))[:, None])
    return beta, np.sqrt(np.diag(np.linalg.inv(info)))


def _gee(x: np.ndarray, y: np.ndarray, groups: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    from statsmodels.genmod import cov_struct, families
    from statsmodels.genmod.generalized_estimating_equations import GEE

    res = GEE(
        y, x, groups=groups, family=families.Binomial(), cov_struct=cov_struct.Exchangeable()
    ).fit()
    return np.asarray(res.params), np.asarray(res.bse)


def fit_table(answers: pd.DataFrame, levels: dict[str, list[str]]) -> tuple[pd.DataFrame, str]:
    """Fit on ``answers`` (no separated level left) and return the table and a note."""
    x, names = design(answers, levels)
    y = answers["correct"].astype(float).to_numpy()
    groups = answers["participant"].astype(str).to_numpy()
    fit = fit_glmm(x, y, groups)
    df = between_within_df(x, groups)
    if fit.sigma < BOUNDARY_SD or (not fit.converged and fit.sigma < 0.1):
        est, se = _logistic(x, y)
        rows = _rows(names, est, se, df, "ML logistic (participant SD at 0)")
        rows.append(
            ("participant SD", 0.0, np.nan, 0.0, np.nan, np.nan, "ML, on the boundary", np.nan)
        )
        return pd.DataFrame(rows, columns=COLUMNS), (
            "mixed model: the participant SD is estimated at 0 (no variation between "
            "participants beyond chance); fixed effects from the ordinary logistic regression"
        )
    if not fit.converged:
        est, se = _gee(x, y, groups)
        rows = _rows(names, est, se, df, "GEE (exchangeable, robust SE)")
        return pd.DataFrame(rows, columns=COLUMNS), (
            f"mixed model: the maximum-likelihood fit did not converge ({fit.message}); "
            "population-averaged GEE estimates (exchangeable, cluster-robust SEs) reported "
            "instead (smaller in magnitude than subject-specific ones)"
        )
    method = "ML GLMM (adaptive Gauss-Hermite)"
    rows = _rows(names, fit.beta, fit.se, df, method)
    half = _Z * fit.se_log_sigma
    rows.append(
        (
            "participant SD",
            fit.sigma,
            fit.sigma * fit.se_log_sigma,
            fit.sigma * np.exp(-half),
            fit.sigma * np.exp(half),
            np.nan,
            method,
            np.nan,
        )
    )
    return pd.DataFrame(rows, columns=COLUMNS), (
        f"mixed model fitted by maximum likelihood (adaptive Gauss-Hermite quadrature, "
        f"converged; log likelihood {fit.loglik:.2f})"
    )


def mixed_model(
    answers: pd.DataFrame, presented: tuple[str, ...], factors: tuple[str, ...] = ("profile",)
) -> tuple[pd.DataFrame | None, str]:
    """Fit the model; returns (table, note). The table is None when it was skipped.

    Parameters
    ----------
    answers : pandas.DataFrame
        From :func:`analysis.answer_table` (``participant, correct`` and the factor columns).
    presented : tuple of str
        Profiles in order (the first one not separated is the reference).
    factors : tuple of str
        Fixed-effect factors, ``profile`` first (e.g. ``("profile", "face")``).

    Returns
    -------
    (pandas.DataFrame or None, str)
        ``term, estimate, se, ci_low, ci_high, p, method, probability`` (logit scale;
        ``probability``: predicted P(correct) of a typical participant), the last row the
        participants' SD; separated levels get a row without numbers.
    """
    n_part = answers["participant"].nunique()
    if n_part < MIN_PARTICIPANTS:
        return None, (
            f"mixed model skipped: {n_part} participant(s), at least {MIN_PARTICIPANTS} needed"
        )
    separated = separated_levels(answers, factors)
    keep = np.ones(len(answers), dtype=bool)
    for factor, level, _ in separated:
        keep &= answers[factor].astype(str).to_numpy() != level
    sub = answers[keep]
    if sub.empty or sub["correct"].nunique() < 2:
        return None, "mixed model skipped: every answer was correct (or every one wrong)"
    levels = {
        f: [
            v
            for v in (presented if f == "profile" else sorted(set(sub[f].astype(str))))
            if v in set(sub[f].astype(str))
        ]
        for f in factors
    }
    table, note = fit_table(sub, levels)
    if separated:
        extra = [
            (
                f"{f}: {lv}" if f != "profile" else lv,
                np.nan,
                np.nan,
                np.nan,
                np.nan,
                np.nan,
                f"separation ({what}): not estimable",
                np.nan,
            )
            for f, lv, what in separated
        ]
        table = pd.concat(
            [table.iloc[:-1], pd.DataFrame(extra, columns=COLUMNS), table.iloc[-1:]],
            ignore_index=True,
        )
        note += (
            "; separation: "
            + ", ".join(f"{lv} {what}" for _, lv, what in separated)
            + " (an infinite contrast, so those levels were left out of the fit)"
        )
    return table, note
