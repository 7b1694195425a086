"""Reading a session folder back: rows, events, journal attempts, and rewriting the CSVs.

Shared by ``padlab recover`` and ``padlab run --resume``.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from datetime import datetime, timedelta
from pathlib import Path
from typing import Any

import numpy as np

from experiment.datalog.csvfiles import csv_line, frames_text, read_rows
from experiment.datalog.folder import SessionPaths
from experiment.datalog.journal import last_attempts, read_journal
from experiment.datalog.sessionfile import read_session, write_text_atomic
from experiment.files.errors import UsageError
from experiment.record import FRAME_COLUMNS

UNFINISHED = ("aborted", "crashed")


@dataclass
class Folder:
    """What a session folder holds, read tolerantly (torn last lines are dropped)."""

    paths: SessionPaths
    info: dict[str, Any]
    header: list[str]
    rows: list[dict[str, str]]
    events: list[dict[str, str]]
    attempts: dict[int, np.ndarray]

    @property
    def finished(self) -> set[int]:
        return {int(r["trial"]) for r in self.rows if r.get("end_reason") not in UNFINISHED}


def read_folder(root: Path) -> Folder:
    """Read a session folder; UsageError when it is not one."""
    paths = SessionPaths(Path(root))
    if not paths.session_json.exists():
        raise UsageError(f"{root} is not a PADlab session folder (no session.json)")
    info = read_session(paths.session_json)
    header, rows = read_rows(paths.trials_csv) if paths.trials_csv.exists() else ([], [])
    _, events = read_rows(paths.events_csv) if paths.events_csv.exists() else ([], [])
    records = read_journal(paths.journal) if paths.journal.exists() else np.zeros((0, 36))
    return Folder(paths, info, header, rows, events, last_attempts(records))


def rewrite_trials(f: Folder, rows: list[dict[str, Any]]) -> None:
    """Replace trials.csv with its header and ``rows`` (atomically)."""
    text = csv_line(f.header) + "".join(csv_line([r.get(c) for c in f.header]) for r in rows)
    write_text_atomic(f.paths.trials_csv, text)


def rewrite_frames(f: Folder, trials: list[int]) -> int:
    """Replace frames.csv with the journal's last attempt of each of ``trials``; returns rows."""
    parts = [f.attempts[t] for t in sorted(trials) if t in f.attempts]
    records = np.concatenate(parts) if parts else np.zeros((0, len(FRAME_COLUMNS)))
    write_text_atomic(f.paths.frames_csv, csv_line(FRAME_COLUMNS) + frames_text(records))
    return len(records)


def trial_meta(f: Folder, trial: int) -> dict[str, Any]:
    """The trial's last ``trial_start`` event detail (block, practice, agent, profile)."""
    meta: dict[str, Any] = {}
    for e in f.events:
        if e.get("kind") == "trial_start" and _int(e.get("trial")) == trial:
            try:
                meta = json.loads(e.get("detail") or "{}")
            except json.JSONDecodeError:
                meta = {}
    return meta


def trial_answers(f: Folder, trial: int) -> dict[str, tuple[Any, Any]]:
    """Answers logged as events for the trial's last attempt: question -> (value, rt)."""
    out: dict[str, tuple[Any, Any]] = {}
    for e in f.events:
        if _int(e.get("trial")) != trial:
            continue
        if e.get("kind") == "trial_start":
            out = {}
        elif e.get("kind") == "answer":
            try:
                d = json.loads(e.get("detail") or "{}")
                out[str(d["question"])] = (d.get("value"), d.get("rt"))
            except (json.JSONDecodeError, KeyError, TypeError):
                continue
    return out


def started_trials(f: Folder) -> set[int]:
    """Trials with a trial_start event or frames in the journal."""
    started = {_int(e.get("trial")) for e in f.events if e.get("kind") == "trial_start"}
    return ({t for t in started if t is not None}) | set(f.attempts)


def last_time(f: Folder) -> float | None:
    """The latest session-clock time in the journal or events."""
    times = [float(a[-1, 2]) for a in f.attempts.values() if len(a)]
    for e in f.events:
        try:
            times.append(float(e["time"]))
        except (KeyError, TypeError, ValueError):
            pass
    return max(times) if times else None


def iso_at(start: str | None, seconds: float | None) -> str | None:
    """``start`` (ISO 8601 UTC) plus ``seconds``, as ISO 8601 UTC; None if unknown."""
    if not start or seconds is None:
        return None
    try:
        t0 = datetime.fromisoformat(start.replace("Z", "+00:00"))
    except ValueError:
        return None
    t = t0 + timedelta(seconds=seconds)
    return t.isoformat(timespec="milliseconds").replace("+00:00", "Z")


def _int(value: Any) -> int | None:
    try:
        return int(float(value))
    except (TypeError, ValueError):
        return None
