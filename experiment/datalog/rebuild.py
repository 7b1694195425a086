"""Reading a session folder back: rows, events, journal attempts, and rewriting the CSVs.

Shared by ``padlab recover`` and ``padlab run --resume``.
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass
from datetime import datetime, timedelta
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from experiment.datalog.csvfiles import csv_line, frames_text, read_rows
from experiment.datalog.folder import SessionPaths
from experiment.datalog.journal import JournalError, last_attempts, read_journal
from experiment.datalog.sessionfile import read_session, write_text_atomic
from experiment.files.errors import UsageError, abbreviate
from experiment.record import EVENT_COLUMNS, FRAME_COLUMNS, trial_columns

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
    """Read a session folder; UsageError when it is not one or is damaged beyond repair.

    Journal records whose trial or frame number is not a whole finite number are
    skipped (they cannot belong to a trial); a trials.csv row whose trial is not a
    number is an error (rewriting the file would lose it).
    """
    paths = SessionPaths(Path(root))
    if not paths.root.is_dir() or not paths.session_json.is_file():
        raise UsageError(f"{root} is not a PADlab session folder (no session.json)")
    info = _read_info(paths)
    header, rows = _read_csv(paths.trials_csv)
    _, events = _read_csv(paths.events_csv)
    try:
        records = read_journal(paths.journal) if paths.journal.exists() else _no_records()
    except JournalError as exc:
        raise UsageError(str(exc)) from None
    except OSError as exc:
        raise UsageError(f"{paths.journal}: cannot read: {exc.strerror or exc}") from None
    if not header:
        header = list(trial_columns(_question_ids(paths, events)))
    _check_trial_numbers(paths, rows)
    return Folder(paths, info, header, rows, events, last_attempts(_whole_trials(records)))


def _no_records() -> np.ndarray:
    return np.zeros((0, len(FRAME_COLUMNS)))


def _read_info(paths: SessionPaths) -> dict[str, Any]:
    try:
        info = read_session(paths.session_json)
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        raise UsageError(
            f"{paths.session_json}: session.json is damaged ({abbreviate(str(exc))})"
            "; restore it from a backup or write a minimal one: "
            '{"status": "running"}'
        ) from None
    if not isinstance(info, dict):
        raise UsageError(
            f"{paths.session_json}: session.json is damaged: expected a JSON "
            f"object, found {type(info).__name__}"
        )
    return info


def _read_csv(path: Path) -> tuple[list[str], list[dict[str, str]]]:
    if not path.exists():
        return [], []
    try:
        return read_rows(path)
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise UsageError(f"{path}: cannot read: {abbreviate(str(exc))}") from None


def _check_trial_numbers(paths: SessionPaths, rows: list[dict[str, str]]) -> None:
    for i, r in enumerate(rows):
        value = r.get("trial")
        if _int(value) is None or str(_int(value)) != str(value).strip():
            raise UsageError(
                f"{paths.trials_csv} line {i + 2}: trial {abbreviate(str(value))!r}"
                " is not a trial number; fix or remove the row, then run again"
            )


def _whole_trials(records: np.ndarray) -> np.ndarray:
    """Records whose trial and frame numbers are finite whole numbers."""
    ok = np.ones(len(records), dtype=bool)
    for col in (0, 1):
        v = records[:, col]
        ok &= np.isfinite(v) & (v == np.round(v)) & (np.abs(v) < 2**31)
    return records[ok]


def _question_ids(paths: SessionPaths, events: list[dict[str, str]]) -> list[str]:
    """Question ids for a trials.csv header that is missing: protocol.yaml, else the answers."""
    ids: list[str] = []
    try:
        data = yaml.safe_load(paths.protocol_yaml.read_text(encoding="utf-8"))
        ids = [str(q["id"]) for q in data.get("questions") or []]
    except Exception:  # noqa: BLE001 - damaged or missing: fall back to the answers
        for e in events:
            if e.get("kind") == "answer":
                try:
                    q = str(json.loads(e.get("detail") or "{}")["question"])
                except (ValueError, KeyError, TypeError):
                    continue
                if q not in ids:
                    ids.append(q)
    return ids


def rewrite_trials(f: Folder, rows: list[dict[str, Any]]) -> None:
    """Replace trials.csv with its header and ``rows`` (atomically)."""
    text = csv_line(f.header) + "".join(csv_line([r.get(c) for c in f.header]) for r in rows)
    write_text_atomic(f.paths.trials_csv, text)


def ensure_events_header(f: Folder) -> None:
    """Give a missing or empty events.csv its header line (before recovery appends to it)."""
    path = f.paths.events_csv
    if not path.exists() or path.stat().st_size == 0:
        write_text_atomic(path, csv_line(EVENT_COLUMNS))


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
    times = [t for t in times if math.isfinite(t)]
    return max(times) if times else None


def iso_at(start: str | None, seconds: float | None) -> str | None:
    """``start`` (ISO 8601 UTC) plus ``seconds``, as ISO 8601 UTC; None if unknown."""
    if not isinstance(start, str) or seconds is None or not math.isfinite(seconds):
        return None
    try:
        t0 = datetime.fromisoformat(start.replace("Z", "+00:00"))
        t = t0 + timedelta(seconds=seconds)
    except (ValueError, OverflowError):
        return None
    return t.isoformat(timespec="milliseconds").replace("+00:00", "Z")


def _int(value: Any) -> int | None:
    try:
        return int(float(value))
    except (TypeError, ValueError, OverflowError):
        return None


def number(value: Any, default: float = 0.0) -> float:
    """A finite float from a CSV cell or JSON value, else ``default``."""
    try:
        v = float(value)
    except (TypeError, ValueError, OverflowError):
        return default
    return v if math.isfinite(v) else default
