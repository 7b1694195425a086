"""Every analysis of a loaded study, as named tables plus a JSON-ready summary."""

from __future__ import annotations

import sys
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from analysis.bootstrap import cluster_intervals
from analysis.dimensions import dimension_table
from analysis.errors import DataError
from analysis.exploration import (
    amplitude_correlation,
    amplitude_vs_accuracy,
    summary_by_profile,
)
from analysis.factorial import by_attribute, check_attributes
from analysis.fit import fit_arrays
from analysis.load import Study, load
from analysis.mixed import mixed_model
from analysis.progress import Stages
from analysis.question import Choice, resolve_choice
from analysis.ratings import participant_means, pole_comparisons, rating_questions, rating_summary
from analysis.recognition import (
    answer_table,
    by_participant,
    confusion,
    hit_table,
    hu_tests,
    kappa,
    row_percent,
)
from analysis.segments import Segments, segment, take, take_rows
from analysis.stream import example_frames, fit_tables, merged
from analysis.trialmetrics import (
    example_title,
    finish_metrics,
    frame_arrays,
    raw_metrics,
    typical_trial,
)

ALTERNATIVES = ("two-sided", "greater")
_PROVENANCE = (
    "participant",
    "session",
    "status",
    "simulated",
    "input_kind",
    "renderer",
    "clock",
    "protocol",
    "protocol_sha256",
    "n_trials",
)
_SUMMARY_METRICS = [
    "duration",
    "path_length",
    "mean_distance",
    "max_distance",
    "time_centre",
    "peak_c_max",
    "lag_median",
    "attack_max",
    "decay_max",
]


@dataclass(frozen=True)
class Results:
    """The outcome of :func:`analyse`.

    Attributes
    ----------
    choice : Choice
        The recognition question analysed and how it was chosen.
    tables : dict of str to pandas.DataFrame
        Named result tables (each written as ``<name>.csv``).
    summary : dict
        Accuracy, kappa, counts, settings and notes (written as ``summary.json``).
    example : pandas.DataFrame or None
        Frames of the trial drawn in the trajectory and time-course figures.
    rating_means : dict of str to pandas.DataFrame
        Participant means per rating question (for the ratings figure).
    """

    choice: Choice
    tables: dict[str, pd.DataFrame]
    summary: dict
    example: pd.DataFrame | None
    rating_means: dict[str, pd.DataFrame]

    @property
    def notes(self) -> list[str]:
        return list(self.summary["notes"])


def recognition_tables(
    study: Study, choice: Choice, alternative: str = "two-sided", by: tuple[str, ...] = ()
) -> tuple[dict[str, pd.DataFrame], dict, list[str], pd.DataFrame]:
    """Confusion, hit rates, Hu (pooled, per participant, tests), kappa, dimensions, mixed;
    with ``by``, the hit table per level of each agent attribute."""
    answers, notes = answer_table(study.trials, choice, by)
    if answers.empty:
        raise DataError(
            "trials.csv", f"expected answered trials for question {choice.id!r}, found none"
        )
    answered = set(answers["profile"])
    choice = replace(choice, presented=tuple(p for p in choice.presented if p in answered))
    k = len(choice.options)
    counts = confusion(answers, choice)
    rec, boot = _with_participant_intervals(
        hit_table(counts, k, alternative), answers, choice, notes
    )
    per = by_participant(answers, choice, alternative)
    plain = counts.rename_axis(columns=None)
    tables = {
        "confusion": plain.reset_index(),
        "confusion_percent": row_percent(plain).round(2).reset_index(),
        "recognition": rec,
        "recognition_by_participant": per.drop(columns="p_binom"),
        "binomial_by_participant": per[
            ["participant", "profile", "n", "hits", "hit_rate", "p_binom"]
        ],
        "hu_tests": hu_tests(per, choice.presented, alternative),
        "dimensions": dimension_table(answers, choice.options, alternative),
    }
    if tables["dimensions"].empty:
        notes.append(
            "no dimension has both poles presented (low/high_expressivity, "
            "slow/fast, negative/positive): dimension analysis not applicable"
        )
    notes += [f"{r.dimension}: {r.note}" for r in tables["dimensions"].itertuples() if r.note]
    unused = [p for p in choice.presented if p in counts.columns and counts[p].sum() == 0]
    if unused:
        notes.append(f"Hu is 0 for {', '.join(unused)}: that answer was never given")
    factors = ("profile", *(a for a in by if answers[a].nunique() > 1))
    mixed, note = mixed_model(answers, choice.presented, factors)
    notes.append(note)
    if mixed is not None:
        tables["mixed_model"] = mixed
    summary: dict[str, Any] = {
        "question": choice.id,
        "question_chosen": choice.how,
        "truth_column": choice.truth,
        "k": k,
        "chance": 1.0 / k,
        "alternative": alternative,
        "accuracy": float(answers["correct"].mean()),
        "n_trials": int(len(answers)),
        "n_participants": int(answers["participant"].nunique()),
        "accuracy_participants": boot.get("accuracy"),
        "kappa": {**kappa(counts), **boot.get("kappa", {})},
        "bootstrap": boot.get("settings"),
        "counts": {p: int(counts.loc[p].sum()) for p in counts.index},
        "hu_zero": unused,
    }
    summary["presented"] = list(choice.presented)
    summary["by"] = {}
    for attribute in by:
        tables[f"recognition_by_{attribute}"], summary["by"][attribute] = by_attribute(
            answers, choice, attribute, alternative
        )
    return tables, summary, notes, answers


_POOLED_NOTE = (
    "pooled Wilson intervals, binomial tests and kappa's asymptotic interval treat "
    "trials as independent; the *_participants intervals resample participants"
)


def _with_participant_intervals(
    rec: pd.DataFrame, answers: pd.DataFrame, choice: Choice, notes: list[str]
) -> tuple[pd.DataFrame, dict]:
    """The hit table with participant-bootstrap intervals beside the pooled ones."""
    if answers["participant"].nunique() < 2:
        notes.append("one participant: no participant-level intervals")
        return rec, {}
    table, boot = cluster_intervals(answers, choice)
    notes.append(
        _POOLED_NOTE + f" ({boot['settings']['resamples']} resamples, percentile "
        f"intervals, seed {boot['settings']['seed']})"
    )
    rec = rec.merge(table, on="profile", how="left")
    order = [
        "profile",
        "n",
        "hits",
        "hit_rate",
        "ci_low",
        "ci_high",
        "ci_low_participants",
        "ci_high_participants",
        "p_binom",
        "hu",
        "hu_ci_low_participants",
        "hu_ci_high_participants",
        "pc",
    ]
    return rec[order], boot


def _metric_tables(metrics: pd.DataFrame) -> tuple[dict[str, pd.DataFrame], dict]:
    tables = {
        "trial_metrics": metrics,
        "exploration_by_profile": summary_by_profile(metrics, _SUMMARY_METRICS),
        "amplitude_accuracy": amplitude_vs_accuracy(metrics),
    }
    return tables, {"amplitude_correlation": amplitude_correlation(metrics)}


def frame_tables(
    study: Study, answers: pd.DataFrame, fit: bool = True, stages: Stages | None = None
) -> tuple[dict[str, pd.DataFrame], dict, pd.DataFrame]:
    """Per-trial exploration and dynamics metrics, summaries, amplitude relation, fits
    (from ``study.frames``, all in memory)."""
    stages = stages or Stages(False)
    stages("exploration and dynamics per trial")
    frames, seg = segment(study.frames)
    metrics = finish_metrics(raw_metrics(frames, seg), study.trials, answers)
    tables, extra = _metric_tables(metrics)
    if fit:
        stages("profile fits")
        n, c, dt = frame_arrays(frames)
        tables["profile_fits"] = _fits(n, c, dt, seg, metrics["profile"].to_numpy())
    typical = typical_trial(metrics)
    ex = take(frames, seg, np.arange(len(seg.starts)) == typical)[0]
    ex.attrs["title"] = example_title(metrics, typical)
    return tables, extra, ex


def streamed_frame_tables(
    study: Study, answers: pd.DataFrame, fit: bool = True, stages: Stages | None = None
) -> tuple[dict[str, pd.DataFrame], dict, pd.DataFrame | None, list[str]]:
    """:func:`frame_tables` for a study loaded with ``frames="stream"``: one session's frames
    at a time (:mod:`analysis.stream`); also returns the notes the frames gave."""
    stages = stages or Stages(False)
    stages("exploration, dynamics and fit aggregates, one session at a time")
    state = merged(study, progress=stages.show and sys.stderr.isatty(), fit=fit)
    if state.metrics.empty:
        return {}, {}, None, state.notes
    metrics = finish_metrics(state.metrics, study.trials, answers)
    tables, extra = _metric_tables(metrics)
    if fit:
        stages("profile fits")
        tables["profile_fits"] = fit_tables(study, state)
    typical = typical_trial(metrics)
    ex = example_frames(study, *metrics.loc[typical, ["participant", "session", "trial"]])
    ex.attrs["title"] = example_title(metrics, typical)
    return tables, extra, ex, state.notes


def _fits(
    n: np.ndarray, c: np.ndarray, dt: np.ndarray, seg: Segments, profile: np.ndarray
) -> pd.DataFrame:
    parts = []
    for name in pd.unique(profile):
        rows, sub = take_rows(seg, profile == name)
        table = fit_arrays(n[rows], c[rows], dt[rows], sub)
        table.insert(0, "profile", name)
        parts.append(table)
    return pd.concat(parts, ignore_index=True)


def analyse(
    study: Study | str | Path,
    question: str | None = None,
    alternative: str = "two-sided",
    fit: bool = True,
    by: tuple[str, ...] = (),
    progress: bool = False,
) -> Results:
    """Run every analysis on a study (or on the session folders under a path).

    Parameters
    ----------
    study : Study, str or Path
        A loaded study, or a path, loaded with ``analysis.load(path, frames="stream")``.
        Frames are analysed from ``study.frames`` when it was loaded with them (all in
        memory), one session at a time when it was loaded with ``frames="stream"``.
    question : str, optional
        The choice question to analyse (default: the one whose options are the profiles).
    alternative : {'two-sided', 'greater'}
        Alternative hypothesis of the binomial tests and t-tests against chance.
    fit : bool, default True
        Fit each profile's dynamics from the logged N and C (needs frames.csv).
    by : tuple of str
        Agent attributes (``face``, or labels the protocol gives agents): a
        ``recognition_by_<attribute>`` table each, and a fixed effect in the mixed model.
    progress : bool, default False
        Print one line per stage on stderr.

    Returns
    -------
    Results
    """
    if alternative not in ALTERNATIVES:
        raise ValueError(f"alternative must be one of {ALTERNATIVES}, found {alternative!r}")
    stages = Stages(progress)
    if not isinstance(study, Study):
        stages("loading")
        study = load(study, frames="stream")
    stages("recognition, bootstrap and mixed model")
    choice = resolve_choice(study, question)
    check_attributes(study.trials, tuple(by), study.attributes)
    tables, summary, notes, answers = recognition_tables(study, choice, alternative, tuple(by))
    qids = rating_questions(study.questions, study.trials)
    means = {q: participant_means(study.trials, q) for q in qids}
    if qids:
        stages("ratings")
        # rating_questions takes its ids from study.questions: every one is found
        rated = {qid: found for qid in qids if (found := study.question(qid)) is not None}
        scales = {q: (rated[q].low, rated[q].high) for q in qids}
        tables["ratings"] = rating_summary(study.trials, qids, tuple(summary["presented"]), scales)
        tables["rating_poles"] = pole_comparisons(study.trials, qids)
        summary["scales"] = scales
        summary["prompts"] = {q: rated[q].prompt for q in qids}
        summary["question_types"] = {q: rated[q].type for q in qids}
    example: pd.DataFrame | None = None
    more: dict[str, pd.DataFrame] = {}
    if study.stream is not None:
        more, extra, example, frame_notes = streamed_frame_tables(study, answers, fit, stages)
        notes += frame_notes
    elif study.frames is not None and len(study.frames):
        more, extra, example = frame_tables(study, answers, fit, stages)
    if more:
        tables.update(more)
        summary.update(extra)
    else:
        notes.append(
            "no frame data (no frames.csv, or loaded without frames): exploration "
            "and dynamics were not computed"
        )
    sessions = study.sessions[[c for c in _PROVENANCE if c in study.sessions]]
    tables["sessions"] = sessions
    summary["sessions"] = sessions.to_dict(orient="records")
    summary["simulated_only"] = bool(len(sessions) and study.sessions["simulated"].all())
    flagged = study.sessions.loc[study.sessions["flagged"], ["participant", "session", "status"]]
    summary["flagged_sessions"] = flagged.to_dict(orient="records")
    summary["n_sessions"] = int(len(study.sessions))
    summary["notes"] = [*study.notes, f"recognition question {choice.id!r}: {choice.how}", *notes]
    return Results(choice, tables, summary, example, means)
