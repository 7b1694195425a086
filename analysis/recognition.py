"""Forced-choice recognition: confusion, hit rates, Wagner's Hu, Cohen's kappa.

Rows are the presented profiles, columns the answers. Library implementations
are used wherever one exists: Wilson intervals from
``statsmodels.stats.proportion.proportion_confint(method='wilson')``, exact
binomial tests from ``scipy.stats.binomtest``, paired t-tests from
``scipy.stats.ttest_rel`` and kappa from ``statsmodels.stats.inter_rater``.
Wagner's unbiased hit rate (Wagner 1993, J. Nonverbal Behav. 17:3-28) has no
well-kept library implementation and is written here.
"""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
from scipy import stats
from statsmodels.stats.inter_rater import cohens_kappa
from statsmodels.stats.proportion import proportion_confint

from analysis.question import Choice


def answer_table(
    trials: pd.DataFrame, choice: Choice, extra: tuple[str, ...] = ()
) -> tuple[pd.DataFrame, list[str]]:
    """The answered trials of the recognition question, one row each.

    Parameters
    ----------
    trials : pandas.DataFrame
        ``Study.trials``.
    choice : Choice
        From :func:`analysis.resolve_choice`.
    extra : tuple of str
        Further trials columns to carry (agent attributes such as ``face``).

    Returns
    -------
    (pandas.DataFrame, list of str)
        ``participant, session, trial, profile, answer, correct`` and notes (trials
        left out for lack of an answer, answers outside the options).
    """
    notes = []
    df = pd.DataFrame(
        {
            "participant": trials["participant"].astype("str"),
            "session": trials["session"].astype("str"),
            "trial": trials["trial"].to_numpy(),
            "profile": trials[choice.truth].astype("str"),
            "answer": trials[choice.id].astype("str"),
            **{name: trials[name].astype("str") for name in extra},
        }
    )
    missing = trials[choice.id].isna()
    if missing.any():
        notes.append(
            f"{int(missing.sum())} trial(s) without an answer to {choice.id!r} were left out"
        )
    df = df[~missing.to_numpy()].reset_index(drop=True)
    stray = sorted(set(df["answer"]) - set(choice.options))
    if stray:
        notes.append(
            f"answers outside the options of {choice.id!r}: {', '.join(stray)} "
            "(kept as extra columns)"
        )
    df["correct"] = df["profile"] == df["answer"]
    return df, notes


def confusion(answers: pd.DataFrame, choice: Choice) -> pd.DataFrame:
    """The confusion matrix of counts.

    Parameters
    ----------
    answers : pandas.DataFrame
        From :func:`answer_table` (needs ``profile`` and ``answer``).
    choice : Choice
        Gives the rows (presented profiles) and columns (answer options, in protocol
        order; answers outside them are appended).

    Returns
    -------
    pandas.DataFrame
        Counts, index ``profile``, one column per answer; unused options are 0 columns.
    """
    rows = list(choice.presented)
    cols = list(choice.options) + sorted(set(answers["answer"]) - set(choice.options))
    counts = pd.crosstab(answers["profile"], answers["answer"])
    counts = counts.reindex(index=rows, columns=cols, fill_value=0).astype("int64")
    counts.index.name, counts.columns.name = "profile", "answer"
    return counts


def row_percent(counts: pd.DataFrame) -> pd.DataFrame:
    """Each row of a confusion matrix as percentages of its total.

    Parameters
    ----------
    counts : pandas.DataFrame
        Confusion counts.

    Returns
    -------
    pandas.DataFrame
        Same shape; NaN for a row with no presentations.
    """
    totals = counts.sum(axis=1).replace(0, np.nan)
    return counts.div(totals, axis=0) * 100.0


def unbiased_hit_rate(counts: pd.DataFrame) -> pd.DataFrame:
    """Wagner's (1993) unbiased hit rate and its chance proportion, per presented category.

    ``Hu_i = n_ii**2 / (n_i. * n_.i)`` and ``pc_i = (n_i. / N) * (n_.i / N)``, with
    ``n_i.`` the row total (times i was presented), ``n_.i`` the column total (times
    answer i was given) and ``N`` the grand total. Hu is 0 when answer i was never
    given (``n_ii = 0``), NaN when i was never presented or is not an answer option.

    Parameters
    ----------
    counts : pandas.DataFrame
        Confusion counts, rows = presented, columns = answers (same labels).

    Returns
    -------
    pandas.DataFrame
        Indexed by profile: ``hu``, ``pc``, ``answer_used`` (n_.i > 0).
    """
    total = counts.to_numpy().sum()
    out = []
    for prof in counts.index:
        n_row = counts.loc[prof].sum()
        if prof not in counts.columns or n_row == 0:
            out.append((prof, np.nan, np.nan, False))
            continue
        n_col = counts[prof].sum()
        hit = counts.loc[prof, prof]
        hu = hit**2 / (n_row * n_col) if n_col > 0 else 0.0
        out.append((prof, float(hu), float(n_row * n_col / total**2), bool(n_col > 0)))
    return pd.DataFrame(out, columns=["profile", "hu", "pc", "answer_used"]).set_index("profile")


def wilson(hits: int, n: int) -> tuple[float, float]:
    """Wilson 95 % score interval of ``hits / n``, clipped to [0, 1] and around the rate.

    ``proportion_confint`` returns 0.9999999999999999 for the upper limit of 7/7 (and
    of 9/9, 12/12, ...): below the rate itself, which matplotlib refuses as an error
    bar. The clipping changes the limits by at most a few ulps.
    """
    low, high = proportion_confint(hits, n, alpha=0.05, method="wilson")
    rate = hits / n
    return float(min(max(low, 0.0), rate)), float(max(min(high, 1.0), rate))


def hit_table(counts: pd.DataFrame, k: int, alternative: str = "two-sided") -> pd.DataFrame:
    """Hit rates with Wilson intervals, binomial tests and Hu, one row per presented profile.

    Parameters
    ----------
    counts : pandas.DataFrame
        Confusion counts (rows presented, columns answered).
    k : int
        Number of answer options; chance is ``1/k``.
    alternative : {'two-sided', 'greater'}
        As in ``scipy.stats.binomtest``.

    Returns
    -------
    pandas.DataFrame
        ``profile, n, hits, hit_rate, ci_low, ci_high, p_binom, hu, pc`` (Wilson 95 %
        score interval; exact binomial test against 1/k).
    """
    hu = unbiased_hit_rate(counts)
    rows = []
    for prof in counts.index:
        n = int(counts.loc[prof].sum())
        hits = int(counts.loc[prof, prof]) if prof in counts.columns else 0
        if n == 0:
            rows.append((prof, 0, 0, np.nan, np.nan, np.nan, np.nan, np.nan, np.nan))
            continue
        low, high = wilson(hits, n)
        p = stats.binomtest(hits, n, 1.0 / k, alternative=alternative).pvalue
        rows.append((prof, n, hits, hits / n, low, high, p, hu.loc[prof, "hu"], hu.loc[prof, "pc"]))
    cols = ["profile", "n", "hits", "hit_rate", "ci_low", "ci_high", "p_binom", "hu", "pc"]
    return pd.DataFrame(rows, columns=cols)


def participant_counts(
    answers: pd.DataFrame, choice: Choice, cols: list[str]
) -> tuple[list[str], np.ndarray]:
    """Participants (sorted) and their confusion counts, shape (participants, rows, cols)."""
    people = sorted(set(answers["participant"]))
    p = pd.Categorical(answers["participant"], categories=people).codes
    r = pd.Categorical(answers["profile"], categories=list(choice.presented)).codes
    a = pd.Categorical(answers["answer"], categories=cols).codes
    counts = np.zeros((len(people), len(choice.presented), len(cols)), dtype=np.int64)
    np.add.at(counts, (p, r, a), 1)
    return people, counts


def answer_columns(answers: pd.DataFrame, choice: Choice) -> list[str]:
    """The confusion columns: the options in protocol order, then answers outside them."""
    return list(
        confusion(answers.iloc[:0], choice).columns.union(
            pd.Index(sorted(set(answers["answer"]))), sort=False
        )
    )


def by_participant(
    answers: pd.DataFrame, choice: Choice, alternative: str = "two-sided"
) -> pd.DataFrame:
    """Hit rates, Hu and binomial tests per participant and profile.

    Parameters
    ----------
    answers : pandas.DataFrame
        From :func:`answer_table`.
    choice : Choice
        The question analysed; chance is ``1 / len(choice.options)``.
    alternative : {'two-sided', 'greater'}
        For the binomial tests.

    Returns
    -------
    pandas.DataFrame
        ``participant, profile, n, hits, hit_rate, hu, pc, p_binom``; Hu and pc from
        each participant's own confusion matrix (as :func:`unbiased_hit_rate`), rows
        only where the participant saw the profile.
    """
    cols = answer_columns(answers, choice)
    people, counts = participant_counts(answers, choice, cols)
    n_row = counts.sum(axis=2)  # (participants, profiles)
    n_col = counts.sum(axis=1)  # (participants, answers)
    total = counts.sum(axis=(1, 2))[:, None]
    out = []
    for i, prof in enumerate(choice.presented):
        j = cols.index(prof) if prof in cols else None
        hits = counts[:, i, j] if j is not None else np.zeros(len(people), dtype=np.int64)
        col = n_col[:, j] if j is not None else np.zeros(len(people), dtype=np.int64)
        with np.errstate(divide="ignore", invalid="ignore"):
            hu = np.where(col > 0, hits**2 / (n_row[:, i] * col), 0.0)
            pc = n_row[:, i] * col / total[:, 0] ** 2
        if j is None:
            hu, pc = np.full(len(people), np.nan), np.full(len(people), np.nan)
        for pi, pid in enumerate(people):
            n = int(n_row[pi, i])
            if n == 0:
                continue
            p = stats.binomtest(
                int(hits[pi]), n, 1.0 / len(choice.options), alternative=alternative
            ).pvalue
            out.append((pid, prof, n, int(hits[pi]), hits[pi] / n, float(hu[pi]), float(pc[pi]), p))
    cols_out = ["participant", "profile", "n", "hits", "hit_rate", "hu", "pc", "p_binom"]
    table = pd.DataFrame(out, columns=cols_out)
    order = {p: i for i, p in enumerate(choice.presented)}
    return table.sort_values(
        ["participant", "profile"],
        key=lambda s: s.map(order) if s.name == "profile" else s,
        kind="stable",
    ).reset_index(drop=True)


def hu_tests(
    per_participant: pd.DataFrame, presented: tuple[str, ...], alternative: str = "two-sided"
) -> pd.DataFrame:
    """Paired t-test across participants of ``asin(sqrt(Hu))`` against ``asin(sqrt(pc))``.

    Parameters
    ----------
    per_participant : pandas.DataFrame
        From :func:`by_participant` (needs ``profile, hu, pc``).
    presented : tuple of str
        Profiles to test, in output order.
    alternative : {'two-sided', 'greater'}
        As in ``scipy.stats.ttest_rel`` (``greater``: Hu above chance).

    Returns
    -------
    pandas.DataFrame
        ``profile, mean_asin_hu, mean_asin_pc, t, df, p`` (radians; t and p NaN when
        fewer than two participants saw the profile or the differences are constant).
    """
    rows = []
    for prof in presented:
        sub = per_participant[per_participant["profile"] == prof].dropna(subset=["hu", "pc"])
        a = np.arcsin(np.sqrt(sub["hu"].to_numpy(float)))
        b = np.arcsin(np.sqrt(sub["pc"].to_numpy(float)))
        if len(a) < 2 or np.all(a - b == (a - b)[0]):
            t, p = np.nan, np.nan
        else:
            res = stats.ttest_rel(a, b, alternative=alternative)
            t, p = float(res.statistic), float(res.pvalue)
        rows.append(
            (prof, a.mean() if len(a) else np.nan, b.mean() if len(b) else np.nan, t, len(a) - 1, p)
        )
    return pd.DataFrame(rows, columns=["profile", "mean_asin_hu", "mean_asin_pc", "t", "df", "p"])


def kappa(counts: pd.DataFrame) -> dict:
    """Cohen's kappa between presented and answered category, with its 95 % interval.

    Parameters
    ----------
    counts : pandas.DataFrame
        Confusion counts.

    Returns
    -------
    dict
        ``kappa, ci_low, ci_high, se``; the interval is asymptotic, clipped to [-1, 1];
        under perfect agreement (kappa = 1, where the asymptotic SE is undefined) it is
        [1, 1] with SE 0.

    Notes
    -----
    The table is squared over the union of labels (an option never presented
    gets an empty row) as ``statsmodels.stats.inter_rater.cohens_kappa`` needs.
    """
    labels = list(dict.fromkeys(list(counts.index) + list(counts.columns)))
    square = counts.reindex(index=labels, columns=labels, fill_value=0).to_numpy(float)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # a degenerate table gives NaN
        res = cohens_kappa(square)
    if np.isclose(float(res.kappa), 1.0, rtol=0.0, atol=1e-12):
        return {"kappa": 1.0, "ci_low": 1.0, "ci_high": 1.0, "se": 0.0}
    return {
        "kappa": float(res.kappa),
        "ci_low": max(float(res.kappa_low), -1.0),
        "ci_high": min(float(res.kappa_upp), 1.0),
        "se": float(res.std_kappa),
    }
