"""The session observer that sends trigger codes on the flip where an event becomes visible.

An event with a code in the table (``trial_start``, ``question_onset``, ...)
is queued; ``schedule(fn)`` (PsychoPy's ``win.callOnFlip``) runs the queue
right after the next flip, where the output sends the codes and each send is
logged as a ``trigger`` event (detail ``CODE KIND``) with that flip's time on
the session clock. Events after which no flip comes (``session_end``,
``abort``) are sent at once. The log is the data log's ``event`` method, so a
trigger row goes to events.csv and to nobody else.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from experiment.record import SessionObserver
from experiment.triggers.backends import TriggerOutput

#: Events no flip follows: their codes are sent when they happen.
AT_ONCE = frozenset({"session_end", "abort"})

Log = Callable[[float, int, str, str], None]


class TriggerObserver(SessionObserver):
    """Sends ``codes[kind]`` through ``output`` on the next flip (see the module)."""

    def __init__(
        self,
        output: TriggerOutput,
        codes: Mapping[str, int],
        schedule: Callable[[Callable[[], None]], None],
        clock: Callable[[], float],
        log: Log | None = None,
    ):
        self.output = output
        self.codes = codes
        self.schedule = schedule
        self.clock = clock
        self.log = log
        self._queue: list[tuple[int, str, int]] = []  # (code, kind, trial)
        self.n_sent = 0

    def event(self, time: float, trial: int, kind: str, detail: str) -> None:
        code = self.codes.get(kind)
        if code is None:
            return
        first = not self._queue
        self._queue.append((code, kind, trial))
        if kind in AT_ONCE:
            self.on_flip()
        elif first:
            self.schedule(self.on_flip)

    def on_flip(self) -> None:
        """Send what is queued (called right after a flip)."""
        t = self.clock()
        queue, self._queue = self._queue, []
        for code, kind, trial in queue:
            self.output.send(code)
            self.n_sent += 1
            if self.log is not None:
                self.log(t, trial, "trigger", f"{code} {kind}")

    def close(self) -> str | None:
        if self._queue:
            self.on_flip()
        self.output.close()
        return f"triggers: {self.n_sent} code(s) sent ({self.output.name})"


def describe_table(codes: Mapping[str, int]) -> list[str]:
    """One line per code of the table, for ``padlab triggers test``."""
    return [f"{code:3d}  {kind}" for kind, code in codes.items()]


__all__ = ["AT_ONCE", "TriggerObserver", "describe_table"]
