"""The experimenter console: a live status line on the terminal and a JSON status file.

:class:`ExperimenterConsole` is a session observer. Its hooks only store a few
numbers under a lock (the ``frame`` hook counts the frame: well under a
microsecond of work in the frame loop); a thread of its own wakes every
``interval`` seconds, builds the status (:meth:`status`) and shows it as one
line on the terminal (rewritten in place) and/or replaces a JSON file with it
atomically, for a second screen. ``blind`` hides the agent and the profile.
"""

from __future__ import annotations

import sys
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any, TextIO

from experiment.datalog.sessionfile import write_json_atomic
from experiment.record import SessionObserver

INTERVAL_S = 0.5


class ExperimenterConsole(SessionObserver):
    """What the experimenter sees while a session runs (see the module)."""

    def __init__(
        self,
        n_trials: int,
        *,
        streams: tuple[str, ...] = (),
        blind: bool = False,
        status_file: Path | None = None,
        out: TextIO | None = None,
        interval: float = INTERVAL_S,
        clock: Callable[[], float] | None = None,
    ):
        self.n_trials = n_trials
        self.streams = streams
        self.blind = blind
        self.status_file = Path(status_file) if status_file else None
        self.out = out
        self.interval = interval
        self._lock = threading.Lock()
        self._state: dict[str, Any] = {
            "state": "starting",
            "trial": 0,
            "block": "",
            "agent": "",
            "profile": "",
            "last_answer": None,
            "dropped_frames": 0,
            "stick": "connected",
            "session_time": 0.0,
            "trials_done": 0,
        }
        self._durations: list[float] = []
        self._trial_started_at: float | None = None
        self._frames = 0
        self._last_time = 0.0
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._width = 0

    # -- the hooks (cheap: store and return) --------------------------------------------
    def session_started(self, info: dict[str, Any]) -> None:
        with self._lock:
            self._state["state"] = "running"
            self._state["trials_done"] = int(info.get("trials_completed") or 0)
        self._thread = threading.Thread(target=self._run, name="console", daemon=True)
        self._thread.start()

    def trial_started(self, trial: Any, profile_name: str) -> None:
        with self._lock:
            self._state.update(
                trial=int(trial.index),
                block=str(trial.block),
                agent=str(trial.agent),
                profile=profile_name,
                state="exploring",
            )
            self._trial_started_at = self._last_time
            self._frames = 0

    keeps_frames = False  # numbers only (experiment.record.keeps_frames)

    def frame(self, record: Any) -> None:
        self._frames += 1  # read by the thread; an int store needs no lock
        self._last_time = record.time

    def event(self, time: float, trial: int, kind: str, detail: str) -> None:
        with self._lock:
            self._last_time = time
            if kind == "device_lost":
                self._state["stick"] = "LOST"
            elif kind == "device_found":
                self._state["stick"] = "connected"
            elif kind == "pause":
                self._state["state"] = "paused"
            elif kind == "resume_pause":
                self._state["state"] = "exploring"
            elif kind == "question_onset":
                self._state["state"] = f"question {detail}"
            elif kind == "trial_start":
                self._trial_started_at = time

    def answer(self, trial: Any, question_id: str, value: Any, rt: float) -> None:
        with self._lock:
            self._state["last_answer"] = {
                "question": question_id,
                "value": value,
                "rt": round(float(rt), 3),
            }

    def trial_ended(self, row: dict[str, Any]) -> None:
        with self._lock:
            self._state["dropped_frames"] += int(row.get("dropped_frames") or 0)
            self._state["trials_done"] += 1
            self._state["state"] = "between trials"
            if self._trial_started_at is not None:
                self._durations.append(self._last_time - self._trial_started_at)

    def session_ended(self, status: str) -> None:
        with self._lock:
            self._state["state"] = status

    def close(self) -> str | None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join()
        self._refresh()  # the final state, whatever the timing
        if self.out is not None and self._width:
            self.out.write("\n")
            self.out.flush()
        return None

    # -- the status ---------------------------------------------------------------------
    def status(self) -> dict[str, Any]:
        """The status as the JSON file holds it."""
        with self._lock:
            s = dict(self._state)
            durations = list(self._durations)
        s["session_time"] = round(self._last_time, 3)
        s["n_trials"] = self.n_trials
        s["frames_this_trial"] = self._frames
        left = self.n_trials - s["trials_done"]
        mean = sum(durations) / len(durations) if durations else None
        s["remaining_s"] = None if mean is None else round(left * mean, 1)
        s["streams"] = list(self.streams)
        if self.blind:
            s["agent"] = s["profile"] = "(hidden)"
        return s

    def line(self, s: dict[str, Any] | None = None) -> str:
        """The status as one terminal line."""
        s = s or self.status()
        answer = s["last_answer"]
        last = f"{answer['question']}={answer['value']}" if answer else "-"
        left = "?" if s["remaining_s"] is None else _clock(s["remaining_s"])
        who = f"{s['agent']}/{s['profile']}" if s["agent"] else "-"
        streams = ",".join(s["streams"]) or "none"
        return (
            f"trial {s['trial']}/{s['n_trials']} [{s['block'] or '-'}] {who} | "
            f"{s['state']} | {_clock(s['session_time'])} elapsed, ~{left} left | "
            f"last {last} | dropped {s['dropped_frames']} | stick {s['stick']} | "
            f"streams {streams}"
        )

    def _run(self) -> None:
        while not self._stop.wait(self.interval):
            self._refresh()

    def _refresh(self) -> None:
        s = self.status()
        if self.status_file is not None:
            write_json_atomic(self.status_file, s)
        if self.out is not None:
            text = self.line(s)
            pad = max(0, self._width - len(text))
            self.out.write("\r" + text + " " * pad)
            self.out.flush()
            self._width = len(text)


def _clock(seconds: float) -> str:
    m, s = divmod(int(round(seconds)), 60)
    return f"{m}:{s:02d}"


def make_console(
    n_trials: int, streams: tuple[str, ...], mode: str, blind: bool, status_file: Path | None
) -> ExperimenterConsole | None:
    """The console ``--console auto|on|off`` and ``--status FILE`` ask for (None: neither)."""
    show = mode == "on" or (mode == "auto" and sys.stderr.isatty())
    if not show and status_file is None:
        return None
    return ExperimenterConsole(
        n_trials,
        streams=streams,
        blind=blind,
        status_file=status_file,
        out=sys.stderr if show else None,
    )


__all__ = ["ExperimenterConsole", "make_console"]
