"""Which trials.csv column is the forced-choice recognition answer, and its categories."""

from __future__ import annotations

from dataclasses import dataclass

import pandas as pd

from analysis.contract import PAPER_ORDER
from analysis.errors import DataError
from analysis.load import Study


@dataclass(frozen=True)
class Choice:
    """The recognition question as analysed.

    ``truth`` is the trials.csv column holding the presented category
    (``profile``, or ``agent`` when the options are agent labels);
    ``presented`` the categories shown (confusion rows) and ``options`` the
    answer categories (columns; k = len(options)); ``how`` says how it was chosen.
    """

    id: str
    truth: str
    presented: tuple[str, ...]
    options: tuple[str, ...]
    how: str


def _ordered(values: set[str], preferred: tuple[str, ...]) -> tuple[str, ...]:
    first = [v for v in preferred if v in values]
    return tuple(first + sorted(values - set(first)))


def _values(trials: pd.DataFrame, column: str) -> set[str]:
    return set(trials[column].dropna().astype(str))


def _from_options(study: Study, qid: str, options: tuple[str, ...], how: str) -> Choice:
    trials = study.trials
    for truth in ("profile", "agent"):
        shown = _values(trials, truth)
        if shown and shown <= set(options):
            presented = tuple(o for o in options if o in shown)
            return Choice(qid, truth, presented, options, how)
    raise DataError(
        "protocol.yaml",
        f"question {qid!r}: expected options that include every "
        f"presented profile ({', '.join(sorted(_values(trials, 'profile')))}), "
        f"found options {', '.join(options)}",
    )


def _inferred(study: Study, qid: str, how: str) -> Choice:
    shown = _values(study.trials, "profile")
    answers = _values(study.trials, qid)
    if not answers <= shown | {""}:
        raise DataError(
            "trials.csv",
            f"column {qid!r}: expected answers that are profile "
            f"names, found {', '.join(sorted(answers - shown)[:5])}",
        )
    cats = _ordered(shown, PAPER_ORDER)
    return Choice(qid, "profile", cats, cats, how)


def resolve_choice(study: Study, qid: str | None = None) -> Choice:
    """Find the recognition question and its categories.

    Parameters
    ----------
    study : Study
        The loaded study.
    qid : str, optional
        A question id; by default the choice question whose options include every
        presented profile (or agent label), or, without protocol.yaml, the trials.csv
        answer column whose values are all profile names.

    Returns
    -------
    Choice
        The question id, the truth column, presented and answer categories, and why.

    Raises
    ------
    DataError
        When ``qid`` is unknown or not a choice question, or when no question fits.
    """
    if qid is not None:
        q = study.question(qid)
        if q is None:
            known = ", ".join(x.id for x in study.questions) or "none"
            raise DataError("--question", f"expected one of the questions ({known}), found {qid!r}")
        if q.type != "choice":
            raise DataError(
                "--question", f"expected a choice question, found {qid!r} of type {q.type}"
            )
        if q.options:
            return _from_options(study, q.id, q.options, "as requested")
        return _inferred(study, q.id, "as requested (no protocol.yaml: options inferred)")
    shown = _values(study.trials, "profile")
    for truth in ("profile", "agent"):
        values = _values(study.trials, truth)
        for q in study.questions:
            if q.type == "choice" and q.options and values and values <= set(q.options):
                return _from_options(
                    study, q.id, q.options, f"the choice question whose options are the {truth}s"
                )
    for q in study.questions:
        if q.type == "choice" and not q.options and q.id in study.trials:
            answers = _values(study.trials, q.id)
            if answers and answers <= shown:
                return _inferred(
                    study,
                    q.id,
                    "no protocol.yaml; the trials.csv column whose values are all profile names",
                )
    raise DataError(
        "trials.csv",
        "expected a choice question whose options are the presented "
        f"profiles ({', '.join(sorted(shown))}), found none; name one with "
        "--question ID",
    )
