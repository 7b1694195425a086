"""Recognition by dimension (expressivity, speed, valence) and yes/no d'.

Each of the paper's six profiles is one pole of a dimension
(:data:`analysis.contract.DIMENSIONS`). For each dimension whose two poles were
both presented:

* *dimension recognised regardless of pole*: of the trials presenting either
  pole, the share answered with either pole; chance is (options in the
  dimension) / k = 2/k; Wilson interval and exact binomial test as for profiles;
* *pole d'*: among those trials answered with one of the two poles, a yes/no
  task with the second pole (high expressivity, fast, positive) as the signal:
  ``H`` = P(answer b | b shown), ``F`` = P(answer b | a shown), with the
  log-linear correction (Hautus 1995: add 0.5 to each count and 1 to each total)
  so that d' = z(H) - z(F) is finite; pooled, and per participant with a
  one-sample t-test of the participants' d' against 0.

When one pole was never answered (every answer within the dimension is the same
pole) the yes/no task has no second response: H and F are both 1 (or both 0), so
there is no discrimination, yet the log-linear correction with unequal signal
and noise counts gives a non-zero d' (H = 14/14, F = 2/2 gives 0.87). Such a d'
is NaN, pooled and per participant, and the ``note`` column says why.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import stats

from analysis.contract import DIMENSIONS
from analysis.recognition import wilson


def d_prime(hits: int, n_signal: int, false_alarms: int, n_noise: int) -> float:
    """Yes/no d' with the log-linear correction (Hautus 1995).

    Parameters
    ----------
    hits, n_signal : int
        "Yes" answers on signal trials, and the number of signal trials.
    false_alarms, n_noise : int
        "Yes" answers on noise trials, and the number of noise trials.

    Returns
    -------
    float
        ``Phi^-1(H) - Phi^-1(F)`` with ``H = (hits + 0.5) / (n_signal + 1)`` and
        ``F = (false_alarms + 0.5) / (n_noise + 1)`` (finite even at 0 or 100 %).
    """
    h = (hits + 0.5) / (n_signal + 1.0)
    f = (false_alarms + 0.5) / (n_noise + 1.0)
    return float(stats.norm.ppf(h) - stats.norm.ppf(f))


def _sdt_counts(sub: pd.DataFrame, a: str, b: str) -> tuple[int, int, int, int]:
    both = sub[sub["answer"].isin([a, b])]
    sig = both[both["profile"] == b]
    noise = both[both["profile"] == a]
    return (
        int((sig["answer"] == b).sum()),
        len(sig),
        int((noise["answer"] == b).sum()),
        len(noise),
    )


def _participant_dprimes(sub: pd.DataFrame, a: str, b: str) -> np.ndarray:
    """d' of each participant who saw both poles answered within the dimension."""
    both = sub[sub["answer"].isin([a, b])]
    sig = (both["profile"] == b).to_numpy()
    yes = (both["answer"] == b).to_numpy()
    g = (
        pd.DataFrame(
            {
                "participant": both["participant"].to_numpy(),
                "h": sig & yes,
                "ns": sig,
                "f": ~sig & yes,
                "nn": ~sig,
            }
        )
        .groupby("participant")
        .sum()
    )
    n_yes = g["h"] + g["f"]
    g = g[(g["ns"] > 0) & (g["nn"] > 0) & (n_yes > 0) & (n_yes < g["ns"] + g["nn"])]
    h = (g["h"].to_numpy() + 0.5) / (g["ns"].to_numpy() + 1.0)
    f = (g["f"].to_numpy() + 0.5) / (g["nn"].to_numpy() + 1.0)
    return stats.norm.ppf(h) - stats.norm.ppf(f)


def dimension_table(
    answers: pd.DataFrame, options: tuple[str, ...], alternative: str = "two-sided"
) -> pd.DataFrame:
    """Recognition by dimension and pole d', one row per dimension with both poles shown.

    Parameters
    ----------
    answers : pandas.DataFrame
        From :func:`analysis.answer_table`.
    options : tuple of str
        The answer options (k = their number; chance of a dimension is 2/k).
    alternative : {'two-sided', 'greater'}
        For the binomial test and the t-test of the participants' d'.

    Returns
    -------
    pandas.DataFrame
        Columns: ``dimension, pole_a, pole_b, n, within, within_rate, ci_low, ci_high,
    chance, p_binom, hits, signal_n, false_alarms, noise_n, d_prime, n_participants,
    mean_d_prime, t, p_t, note`` (``n_participants``: those who saw and answered both
        poles; ``note``: why d' is NaN, else empty).
    """
    k = len(options)
    shown = set(answers["profile"])
    rows = []
    for dim, (a, b) in DIMENSIONS.items():
        if a not in shown or b not in shown:
            continue
        sub = answers[answers["profile"].isin([a, b])]
        n = len(sub)
        within = int(sub["answer"].isin([a, b]).sum())
        chance = sum(o in (a, b) for o in options) / k
        low, high = wilson(within, n)
        p = stats.binomtest(within, n, chance, alternative=alternative).pvalue
        h, ns, f, nn = _sdt_counts(sub, a, b)
        one_pole = ns and nn and (h + f == 0 or h + f == ns + nn)
        note = (
            f"d' not computed: {b if h + f else a} was the only pole answered" if one_pole else ""
        )
        per = _participant_dprimes(sub, a, b)
        if len(per) >= 2 and np.ptp(per) > 0:
            res = stats.ttest_1samp(per, 0.0, alternative=alternative)
            t, pt = float(res.statistic), float(res.pvalue)
        else:
            t, pt = np.nan, np.nan
        rows.append(
            (
                dim,
                a,
                b,
                n,
                within,
                within / n,
                low,
                high,
                chance,
                p,
                h,
                ns,
                f,
                nn,
                d_prime(h, ns, f, nn) if ns and nn and not one_pole else np.nan,
                len(per),
                per.mean() if len(per) else np.nan,
                t,
                pt,
                note,
            )
        )
    cols = [
        "dimension",
        "pole_a",
        "pole_b",
        "n",
        "within",
        "within_rate",
        "ci_low",
        "ci_high",
        "chance",
        "p_binom",
        "hits",
        "signal_n",
        "false_alarms",
        "noise_n",
        "d_prime",
        "n_participants",
        "mean_d_prime",
        "t",
        "p_t",
        "note",
    ]
    return pd.DataFrame(rows, columns=cols)
