"""``padlab recover``: turn a crashed session's journal into the CSV files.

The journal holds every frame the process wrote before it died; events.csv
holds each trial's start (block, agent, profile) and each answer. Recovery
rebuilds frames.csv from the journal, adds a trials.csv row (``end_reason``
``crashed``, with the answers found in events.csv) for each trial that
started but has no row, marks session.json ``crashed`` and says what it found.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from experiment.datalog.csvfiles import csv_line
from experiment.datalog.lock import SessionLock
from experiment.datalog.rebuild import (
    UNFINISHED,
    Folder,
    ensure_events_header,
    iso_at,
    last_time,
    number,
    read_folder,
    rewrite_frames,
    rewrite_trials,
    started_trials,
    trial_answers,
    trial_meta,
)
from experiment.datalog.sessionfile import utc_now, write_json_atomic
from experiment.files.errors import UsageError
from experiment.record import FRAME_COLUMNS


@dataclass(frozen=True)
class PartialTrial:
    trial: int
    profile: str
    n_frames: int
    last_time: float | None
    answers: tuple[str, ...]


@dataclass(frozen=True)
class RecoveryReport:
    root: Path
    previous_status: str
    status: str
    finished: tuple[int, ...]
    partial: tuple[PartialTrial, ...]
    n_frames: int
    changed: bool

    def lines(self) -> list[str]:
        if not self.changed:
            return [f"{self.root}: status {self.previous_status}, nothing to recover"]
        out = [
            f"recovered {self.root} (was {self.previous_status}, now {self.status})",
            f"  {len(self.finished)} finished trial(s) intact: {_ranges(self.finished) or 'none'}",
        ]
        for p in self.partial:
            when = "no frames" if p.last_time is None else f"frames up to t = {p.last_time:.3f} s"
            answered = ", ".join(p.answers) or "none"
            out.append(
                f"  trial {p.trial} ({p.profile or 'unknown profile'}) was running: "
                f"{p.n_frames} frame(s), {when}; answers kept: {answered}; "
                "row added with end_reason=crashed"
            )
        out.append(f"  frames.csv rebuilt from the journal: {self.n_frames} frame(s)")
        return out


def recover(root: Path, force: bool = False) -> RecoveryReport:
    """Recover the session folder ``root`` (a no-op for complete/aborted sessions unless forced).

    Takes the folder's lock first: a live session (or another recovery) is a UsageError that
    names the process holding it.
    """
    read_folder(root)  # not a session folder: say so before creating a lock file in it
    with SessionLock.acquire(Path(root), "recovering it"):
        return recover_held(root, force)


def recover_held(root: Path, force: bool = False) -> RecoveryReport:
    """:func:`recover` for a caller that already holds the folder's lock."""
    f = read_folder(root)
    before = str(f.info.get("status", "running"))
    have_row = {int(r["trial"]) for r in f.rows}
    missing = sorted(started_trials(f) - have_row)
    if before in ("complete", "aborted") and not force:
        _check_intact(f, before, missing)
        return RecoveryReport(Path(root), before, before, tuple(sorted(f.finished)), (), 0, False)
    ensure_events_header(f)
    new_rows, partial = [], []
    for t in missing:
        row, p = _partial_row(f, t)
        new_rows.append(row)
        partial.append(p)
    rows = sorted(f.rows + new_rows, key=lambda r: int(r["trial"]))
    rewrite_trials(f, rows)
    n_frames = rewrite_frames(f, [int(r["trial"]) for r in rows])
    status = _status_after(f, before, rows, partial)
    _update_info(f, status, rows, partial)
    _append_event(f, f"recovered: {len(partial)} partial trial(s), {n_frames} frame(s)")
    return RecoveryReport(
        Path(root), before, status, tuple(sorted(f.finished)), tuple(partial), n_frames, True
    )


def _check_intact(f: Folder, status: str, missing: list[int]) -> None:
    """A folder that says complete/aborted but lacks files or rows: refuse (``--force`` fixes)."""
    lacking = [
        p.name
        for p in (f.paths.trials_csv, f.paths.frames_csv, f.paths.events_csv)
        if not p.exists()
    ]
    if lacking or missing:
        what = (
            f"{', '.join(lacking)} missing"
            if lacking
            else f"trial(s) {_ranges(tuple(missing))} started but have no trials.csv row"
        )
        raise UsageError(
            f"{f.paths.root}: session.json says {status} but {what}; "
            "padlab recover --force rebuilds it (it will be marked crashed)"
        )


def _status_after(f: Folder, before: str, rows: list[dict], partial: list) -> str:
    """``complete`` only for a session with a finished row for each planned trial."""
    if partial or before not in ("complete", "aborted"):
        return "crashed"
    if before == "complete":
        finished = sum(1 for r in rows if r.get("end_reason") not in UNFINISHED)
        planned = number(f.info.get("n_trials"), default=-1)
        return "complete" if finished == planned or (planned < 0 and finished) else "crashed"
    return before


def _partial_row(f: Folder, trial: int) -> tuple[dict[str, Any], PartialTrial]:
    meta = trial_meta(f, trial)
    frames = f.attempts.get(trial, np.zeros((0, len(FRAME_COLUMNS))))
    period = (
        number(f.info.get("frame_interval"))
        or (number(np.median(frames[:, 3])) if len(frames) else 0.0)
        or 1 / 60
    )
    times = frames[:, 2]
    start = float(times[0]) if len(times) else None
    end = float(times[-1]) if len(times) else None
    dropped = int(np.maximum(np.round(np.diff(times) / period) - 1, 0).sum()) if len(times) else 0
    row: dict[str, Any] = {
        "trial": trial,
        "block": meta.get("block"),
        "practice": meta.get("practice"),
        "profile": meta.get("profile"),
        "agent": meta.get("agent"),
        **{c: meta.get(c) for c in f.header if c in meta and c not in ("trial", "block")},
        "start_time": start,
        "end_time": end,
        "duration": None if start is None or end is None else end - start,
        "n_frames": len(frames),
        "dropped_frames": dropped,
        "end_reason": "crashed",
    }
    answers = trial_answers(f, trial)
    for qid, (value, rt) in answers.items():
        if qid in f.header:
            row[qid], row[f"{qid}_rt"] = value, rt
    return row, PartialTrial(
        trial, str(meta.get("profile") or ""), len(frames), end, tuple(sorted(answers))
    )


def _update_info(f: Folder, status: str, rows: list[dict], partial: list[PartialTrial]) -> None:
    info = f.info
    info["status"] = status
    info["trials_completed"] = sum(1 for r in rows if r.get("end_reason") not in UNFINISHED)
    info["dropped_frames"] = sum(int(number(r.get("dropped_frames"))) for r in rows)
    if not isinstance(info.get("end"), str) or not info.get("end"):
        info["end"] = iso_at(info.get("start"), last_time(f)) or utc_now()
    if not isinstance(info.get("recovered"), list):
        info["recovered"] = []
    info["recovered"].append(
        {
            "at": utc_now(),
            "partial_trials": [p.trial for p in partial],
            "frames": {str(p.trial): p.n_frames for p in partial},
        }
    )
    write_json_atomic(f.paths.session_json, info)


def _append_event(f: Folder, detail: str) -> None:
    t = last_time(f)
    with open(f.paths.events_csv, "a", encoding="utf-8") as fh:
        fh.write(csv_line((t if t is not None else 0.0, 0, "recover", detail)))


def _ranges(values: tuple[int, ...]) -> str:
    out: list[str] = []
    run: list[int] = []
    for v in values:
        if run and v == run[-1] + 1:
            run.append(v)
            continue
        if run:
            out.append(f"{run[0]}-{run[-1]}" if len(run) > 1 else str(run[0]))
        run = [v]
    if run:
        out.append(f"{run[0]}-{run[-1]}" if len(run) > 1 else str(run[0]))
    return ", ".join(out)
