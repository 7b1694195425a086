"""Discrete session events (the rows of events.csv), and the one path to the observers.

The kinds are :data:`experiment.record.EVENT_KINDS`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from experiment.record import SessionObserver, keeps_frames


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
        # who lends the next frame's row (the data log's journal), when no observer
        # keeps frame records: then the loop packs each record straight into it
        lenders = [o for o in self.observers if callable(getattr(o, "frame_row", None))]
        keep = any(keeps_frames(o) for o in self.observers)
        self._lender: Any = lenders[0] if lenders and not keep else None

    def frame_row(self) -> np.ndarray | None:
        """The row to pack the next frame record into, or None (pack a new array)."""
        return None if self._lender is None else self._lender.frame_row()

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
