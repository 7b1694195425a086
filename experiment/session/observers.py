"""What the session runner tells the outside world while it runs.

The runner calls every :class:`SessionObserver` it was given, in order, at
each of the moments below (the data log is one; OSC/LSL streams are others).
All methods are no-ops here: subclass and override what you need.

Rules for observers:

- ``frame`` is called once per displayed frame, right after the flip, inside
  the frame loop: it must return in microseconds (no blocking I/O, no
  allocation-heavy work). Queue and send elsewhere if needed.
- ``trial`` arguments are the plan's ``PlannedTrial`` (fields ``index``,
  ``block``, ``block_index``, ``practice``, ``agent``, ``profile``, ``face``).
- Times are seconds on the session clock (the same clock as ``frames.csv``).
- An observer that raises stops the session as ``crashed`` (after the data
  is saved), so observers that talk to the network should catch their own
  transport errors.
"""

from __future__ import annotations

from typing import Any

from experiment.datalog.records import FrameRecord

__all__ = ["FrameRecord", "SessionObserver", "notify"]


class SessionObserver:
    """Base class: every hook is a no-op."""

    def session_started(self, info: dict[str, Any]) -> None:
        """The session begins; ``info`` is the content of session.json at start."""

    def trial_started(self, trial: Any, profile_name: str) -> None:
        """A trial's exploration begins (after the centre gate)."""

    def frame(self, record: FrameRecord) -> None:
        """One frame was displayed (called right after the flip)."""

    def event(self, time: float, trial: int, kind: str, detail: str) -> None:
        """A discrete event (an ``events.csv`` row); ``trial`` is 0 outside trials."""

    def question_onset(self, trial: Any, question_id: str) -> None:
        """A question appears on screen."""

    def answer(self, trial: Any, question_id: str, value: Any, rt: float) -> None:
        """The participant answered ``question_id`` with ``value`` after ``rt`` seconds."""

    def trial_ended(self, row: dict[str, Any]) -> None:
        """A trial is finished; ``row`` is its ``trials.csv`` row (column → value)."""

    def session_ended(self, status: str) -> None:
        """The session ends: ``complete``, ``aborted`` or ``crashed``."""

    def close(self) -> str | None:
        """Release resources; return a one-line summary to print, or None."""
        return None


def notify(observers: list[SessionObserver] | tuple[SessionObserver, ...],
           method: str, *args: Any) -> None:
    """Call ``method(*args)`` on every observer, in order."""
    for obs in observers:
        getattr(obs, method)(*args)
