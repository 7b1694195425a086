"""Replay of a recorded trajectory: a CSV file with columns ``time,x,y,z[,buttons][,trial]``.

Values are interpolated linearly between rows (buttons hold the previous
row's value); before the first row the first row is reported, after the last
row the last. Without a ``trial`` column, time 0 of the file is the moment
:meth:`ScriptedSource.start` is called (the session clock).

With a ``trial`` column the file holds one trajectory per trial, each timed
from that trial's start (the ``trial_start`` event, just before its first
exploration frame): the source listens to the session (it is a
:class:`~experiment.record.SessionObserver`) and reports the stick at rest
(centre, no button) outside explorations and in trials the file leaves out,
so the centre gate passes without timing anything by hand.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from experiment.devices.sample import (
    HOLD_LAST,
    NO_OUTAGES,
    Clock,
    ClockDrivenSource,
    LossPolicy,
    Outages,
    Sample,
)
from experiment.files.errors import InputError, Problem
from experiment.record import SessionObserver

COLUMNS = ("time", "x", "y", "z")
AT_REST = (np.zeros(3), 0)


@dataclass(frozen=True)
class Trajectory:
    """Rows of a trajectory: times (increasing), xyz (n, 3) in [-1, 1], buttons (n,)."""

    times: np.ndarray
    xyz: np.ndarray
    buttons: np.ndarray
    source: str = ""
    trials: np.ndarray | None = None  # (n,) trial numbers, when the file has a trial column

    def for_trial(self, trial: int) -> Trajectory | None:
        """The rows of ``trial`` (None when the file has none for it)."""
        if self.trials is None:
            return self
        keep = self.trials == trial
        if not keep.any():
            return None
        return Trajectory(self.times[keep], self.xyz[keep], self.buttons[keep], self.source)

    def at(self, t: float) -> tuple[np.ndarray, int]:
        """Interpolated (x, y, z) and the buttons at time ``t``."""
        times = self.times
        i = int(np.searchsorted(times, t, side="right"))
        if i <= 0:
            return self.xyz[0], int(self.buttons[0])
        if i >= len(times):
            return self.xyz[-1], int(self.buttons[-1])
        t0, t1 = times[i - 1], times[i]
        w = (t - t0) / (t1 - t0)
        return self.xyz[i - 1] + w * (self.xyz[i] - self.xyz[i - 1]), int(self.buttons[i - 1])


def load_trajectory(path: str | Path) -> Trajectory:
    """Read and check a trajectory CSV; every bad cell is reported as FILE:LINE:COL."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise InputError([Problem(str(path), 0, 0, f"cannot read the file: {exc}")]) from None
    rows = list(csv.reader(text.splitlines()))
    if not rows:
        raise InputError(
            [Problem(str(path), 1, 1, "the file is empty; expected a header time,x,y,z[,buttons]")]
        )
    header = [h.strip() for h in rows[0]]
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        raise InputError(
            [
                Problem(
                    str(path),
                    1,
                    1,
                    f"expected columns time,x,y,z[,buttons]; missing {', '.join(missing)}",
                )
            ]
        )
    cols = [header.index(c) for c in COLUMNS]
    bcol = header.index("buttons") if "buttons" in header else None
    tcol = header.index("trial") if "trial" in header else None
    problems: list[Problem] = []
    data: list[tuple[int, tuple[float, ...]]] = []  # (line, values)
    time_cols: dict[int, int] = {}  # line -> character column of its time cell
    for n, row in enumerate(rows[1:], start=2):
        values = (
            _row(path, n, row, cols, bcol, tcol, problems) if any(c.strip() for c in row) else None
        )
        if values is not None:
            data.append((n, values))
            time_cols[n] = _char_col(row, cols[0])
    if not problems and not data:
        problems.append(Problem(str(path), 2, 1, "expected at least one data row"))
    done: set[float] = set()  # trials whose rows are over
    for (_, prev), (line, cur) in zip(data, data[1:], strict=False):
        if cur[5] != prev[5]:
            done.add(prev[5])
            if cur[5] in done:
                problems.append(
                    Problem(
                        str(path),
                        line,
                        _char_col(rows[line - 1], tcol or 0),
                        f"trial: the rows of trial {int(cur[5])} must follow each other",
                    )
                )
            continue
        if cur[0] <= prev[0]:
            problems.append(
                Problem(
                    str(path),
                    line,
                    time_cols[line],
                    f"time: expected a time after {prev[0]!r}, found {cur[0]!r}",
                )
            )
    if problems:
        raise InputError(problems)
    arr = np.array([values for _, values in data], dtype=np.float64)
    trials = arr[:, 5].astype(np.int64) if tcol is not None else None
    return Trajectory(arr[:, 0], arr[:, 1:4], arr[:, 4].astype(np.int64), str(path), trials)


def looks_like(path: Path, data: Any) -> bool:
    """``padlab validate`` detection: a ``.csv`` file whose header names time, x, y and z."""
    if path.suffix.lower() != ".csv" or not path.is_file():
        return False
    try:
        with open(path, encoding="utf-8", newline="") as fh:
            header = next(csv.reader(fh), [])
    except (OSError, UnicodeDecodeError):
        return False
    return set(COLUMNS) <= {h.strip() for h in header}


def validate_file(path: Path) -> None:
    """``padlab validate``: a trajectory file, every bad cell as FILE:LINE:COL."""
    load_trajectory(path)


def _char_col(row: list[str], index: int) -> int:
    """1-based character column where cell ``index`` starts (unquoted CSV)."""
    return 1 + sum(len(cell) + 1 for cell in row[:index])


def _row(
    path: Path,
    line: int,
    row: list[str],
    cols: list[int],
    bcol: int | None,
    tcol: int | None,
    problems: list[Problem],
) -> tuple[float, ...] | None:
    """time, x, y, z, buttons, trial (0 without a trial column) of one line."""
    out: list[float] = []
    ok = True
    for name, c in zip((*COLUMNS, "buttons", "trial"), (*cols, bcol, tcol), strict=True):
        if c is None:
            out.append(0.0)
            continue
        cell = row[c].strip() if c < len(row) else ""
        try:
            v = int(cell) if name in ("buttons", "trial") else float(cell)
            bad = (
                (name == "buttons" and v < 0)
                or (name == "trial" and v < 1)
                or (name in "xyz" and not -1.0 <= v <= 1.0)
                or not math.isfinite(v)
            )
        except ValueError:
            bad = True
        if bad:
            ok = False
            want = {
                "time": "a number",
                "buttons": "a non-negative integer",
                "trial": "a trial number (1 or more)",
            }.get(name, "a number in [-1, 1]")
            problems.append(
                Problem(
                    str(path), line, _char_col(row, c), f"{name}: expected {want}, found {cell!r}"
                )
            )
            continue
        out.append(v)
    return tuple(out) if ok else None


class ScriptedSource(ClockDrivenSource, SessionObserver):
    """Replays a :class:`Trajectory`, evaluated at ``clock()`` in :meth:`latest`.

    A trajectory with a ``trial`` column is replayed per trial, from each
    trial's start (the session must have this source among its observers).
    """

    def __init__(
        self,
        trajectory: Trajectory,
        *,
        clock: Clock,
        loss: LossPolicy = HOLD_LAST,
        outages: Outages = NO_OUTAGES,
    ):
        super().__init__(clock, loss=loss, outages=outages)
        self.trajectory = trajectory
        self._t0 = 0.0
        self._playing: Trajectory | None = None if trajectory.trials is not None else trajectory

    @property
    def per_trial(self) -> bool:
        return self.trajectory.trials is not None

    def start(self) -> None:
        self._t0 = self.clock()
        super().start()

    def trial_started(self, trial: Any, profile_name: str) -> None:
        if self.per_trial:
            self._playing = self.trajectory.for_trial(int(trial.index))
            self._t0 = self.clock()

    def event(self, time: float, trial: int, kind: str, detail: str) -> None:
        if self.per_trial and kind == "exploration_end":
            self._playing = None

    def evaluate(self, t: float) -> Sample:
        playing = self._playing
        xyz, buttons = AT_REST if playing is None else playing.at(t - self._t0)
        return Sample(t, float(xyz[0]), float(xyz[1]), float(xyz[2]), buttons, True)

    def describe(self) -> dict[str, Any]:
        tr = self.trajectory
        return {
            "kind": "scripted",
            "name": tr.source,
            "vid_pid": None,
            "rows": int(len(tr.times)),
            "duration_s": float(tr.times[-1] - tr.times[0]),
            "calibration": None,
        }
