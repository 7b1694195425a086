"""Scripted answers: a CSV file that answers every question of a session, for tests and pilots.

The file has the columns ``trial,question,value`` and an optional ``rt``::

    trial,question,value,rt
    *,expressivity,0.7,1.2        # every trial (a number on the slider's scale)
    1,profile_choice,fast,0.8     # trial 1 (an option id)
    2,profile_choice,slow,
    *,comment,"très expressif",   # free text

``trial`` is the plan's trial number (from 1) or ``*`` for every trial (a
numbered row wins); ``value`` is written as ``trials.csv`` logs it (an option
id, a number on the scale, a Likert point, a text), and is checked by the
question's kind (:meth:`QuestionKind.scripted`); ``rt`` (seconds, default
:data:`DEFAULT_RT`) is when the answer is confirmed. Every question of every
planned trial must be answered, so a scripted session never waits for input.
:class:`ScriptedParticipant` plays the file: it continues instruction screens
after :data:`READ_TIME`, ends button-ended trials :data:`END_AFTER` s after
``min_duration`` and enters each answer at its ``rt``.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from experiment.files.errors import InputError, Problem
from experiment.protocol.kinds import kind_of

DEFAULT_RT = 0.5
READ_TIME = 0.3
END_AFTER = 1.0
COLUMNS = ("trial", "question", "value")


@dataclass(frozen=True)
class PlannedAnswer:
    """One answer to enter: the kind's planned value and the time it is confirmed."""

    planned: Any
    rt: float


def load_answers(
    path: str | Path, protocol: Any, plan: Any
) -> dict[tuple[int, str], PlannedAnswer]:
    """(trial, question id) -> answer for every planned trial; InputError (FILE:LINE:COL)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise InputError([Problem(str(path), 0, 0, f"cannot read the file: {exc}")]) from None
    rows = list(csv.reader(io.StringIO(text)))
    header = [h.strip() for h in rows[0]] if rows else []
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        raise InputError(
            [
                Problem(
                    str(path),
                    1,
                    1,
                    f"expected the columns trial,question,value[,rt]; missing {', '.join(missing)}",
                )
            ]
        )
    given, problems = _read_rows(path, rows, header, protocol, len(plan.trials))
    out: dict[tuple[int, str], PlannedAnswer] = {}
    for t in plan.trials:
        for q in protocol.questions:
            answer = given.get((t.index, q.id)) or given.get((0, q.id))
            if answer is None:
                problems.append(
                    Problem(
                        str(path),
                        len(rows) + 1,
                        1,
                        f"no answer for question '{q.id}' of trial {t.index}; "
                        f"add a row '{t.index},{q.id},...' (or '*,{q.id},...')",
                    )
                )
            else:
                out[(t.index, q.id)] = answer
    if problems:
        raise InputError(problems)
    return out


def _read_rows(
    path: Path, rows: list[list[str]], header: list[str], protocol: Any, n_trials: int
) -> tuple[dict[tuple[int, str], PlannedAnswer], list[Problem]]:
    col = {name: header.index(name) for name in (*COLUMNS, "rt") if name in header}
    questions = {q.id: q for q in protocol.questions}
    given: dict[tuple[int, str], PlannedAnswer] = {}
    problems: list[Problem] = []
    for line, row in enumerate(rows[1:], start=2):
        if not any(c.strip() for c in row):
            continue
        cells = {name: (row[i] if i < len(row) else "") for name, i in col.items()}

        def bad(name: str, message: str, line: int = line, row: list[str] = row) -> None:
            at = 1 + sum(len(c) + 1 for c in row[: col[name]])
            problems.append(Problem(str(path), line, at, f"{name}: {message}"))

        trial = _trial(cells["trial"].strip(), n_trials)
        if trial is None:
            bad(
                "trial",
                f"expected a trial number from 1 to {n_trials} or *, found {cells['trial']!r}",
            )
            continue
        q = questions.get(cells["question"].strip())
        if q is None:
            bad(
                "question",
                f"expected a question id ({', '.join(questions) or 'none'}), "
                f"found {cells['question']!r}",
            )
            continue
        try:
            planned = kind_of(q).scripted(q, cells["value"])
        except ValueError as exc:
            bad("value", str(exc))
            continue
        rt = _rt(cells.get("rt", ""))
        if rt is None:
            bad("rt", f"expected seconds > 0 (or empty), found {cells['rt']!r}")
            continue
        given[(trial, q.id)] = PlannedAnswer(planned, rt)
    return given, problems


def _trial(text: str, n_trials: int) -> int | None:
    if text == "*":
        return 0
    return int(text) if text.isdigit() and 1 <= int(text) <= n_trials else None


def _rt(text: str) -> float | None:
    if not text.strip():
        return DEFAULT_RT
    try:
        value = float(text)
    except ValueError:
        return None
    return value if value > 0 else None


class ScriptedParticipant:
    """The participant driver that plays a scripted answers file (see the module)."""

    def __init__(self, answers: dict[tuple[int, str], PlannedAnswer], min_duration: float):
        self.answers = answers
        self.min_duration = min_duration
        self._current: PlannedAnswer | None = None

    def continue_screen(self, inputs: Any, elapsed: float) -> bool:
        return elapsed >= READ_TIME

    def end_trial(self, inputs: Any, explored: float) -> bool:
        return explored >= self.min_duration + END_AFTER

    def begin_question(self, state: Any, trial: Any) -> None:
        self._current = self.answers[(trial.index, state.question.id)]

    def respond(self, state: Any, inputs: Any, elapsed: float) -> bool:
        assert self._current is not None, "respond() before begin_question()"
        if elapsed < self._current.rt:
            return False
        kind_of(state.question).enter(state, self._current.planned)
        return True
