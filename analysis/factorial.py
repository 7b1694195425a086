"""Recognition per level of an agent attribute (face, or a label the protocol gives agents).

In a 2 faces x 3 profiles study the pooled tables mix the faces; these tables
repeat the hit-rate table (:func:`analysis.hit_table`) within each level, with
accuracy and kappa per level in the summary.
"""

from __future__ import annotations

from collections.abc import Sequence

import pandas as pd

from analysis.errors import DataError
from analysis.question import Choice
from analysis.recognition import confusion, hit_table, kappa


def check_attributes(trials: pd.DataFrame, names: tuple[str, ...], known: Sequence[str]) -> None:
    """Every name must be a column of the trials table (from trials.csv or protocol agents)."""
    for name in names:
        if name not in trials or trials[name].isna().all():
            have = ", ".join(known) or "none"
            raise DataError(
                "--by",
                f"expected an agent attribute (a trials.csv column or an "
                f"attribute of the protocol's agents: {have}), found "
                f"{name!r}",
            )


def by_attribute(
    answers: pd.DataFrame, choice: Choice, attribute: str, alternative: str = "two-sided"
) -> tuple[pd.DataFrame, dict]:
    """The hit table within each level of ``attribute``, and accuracy and kappa per level.

    Returns
    -------
    (pandas.DataFrame, dict)
        ``<attribute>, profile, n, hits, hit_rate, ci_low, ci_high, p_binom, hu, pc``
        (rows only for profiles shown at that level); and per level ``n_trials,
        n_participants, accuracy, kappa``.
    """
    parts, summary = [], {}
    k = len(choice.options)
    for level in sorted(set(answers[attribute].dropna().astype(str))):
        sub = answers[answers[attribute].astype(str) == level]
        counts = confusion(sub, choice)
        table = hit_table(counts, k, alternative)
        table = table[table["n"] > 0]
        table.insert(0, attribute, level)
        parts.append(table)
        summary[level] = {
            "n_trials": int(len(sub)),
            "n_participants": int(sub["participant"].nunique()),
            "accuracy": float(sub["correct"].mean()),
            "kappa": kappa(counts),
        }
    return pd.concat(parts, ignore_index=True), summary
