"""Discrete session events (the rows of events.csv), and the one path to the observers.

The kinds are :data:`experiment.record.EVENT_KINDS`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from experiment.record import SessionObserver


class EventLog:
    """Stamps events with the session clock and the current trial, then notifies.

    ``tolerant`` (set while a session is being closed after a failure): an
    observer that raises does not keep the others from hearing about it; its
    error is kept in ``errors``.
    """

    def __init__(self, observers: Sequence[SessionObserver], clock: Callable[[], float]):
        self.observers = tuple(observers)
        self.clock = clock
        self.trial = 0  # 0 outside trials
        self.tolerant = False
        self.errors: list[BaseException] = []

    def emit(self, kind: str, detail: str = "", time: float | None = None) -> None:
        t = self.clock() if time is None else time
        self.notify("event", t, self.trial, kind, detail)

    def notify(self, method: str, *args) -> None:
        """Call ``method(*args)`` on every observer, in order."""
        for obs in self.observers:
            if not self.tolerant:
                getattr(obs, method)(*args)
                continue
            try:
                getattr(obs, method)(*args)
            except Exception as exc:  # noqa: BLE001 - kept, raised after the others heard
                self.errors.append(exc)
