"""The journal's worst-case promise: a background thread that writes frames left waiting.

The frame loop appends records to :class:`~experiment.datalog.journal.FrameJournal`,
which writes them in batches when the next frame comes. When no next frame
comes (a stall, a blocking screen the session forgot to announce) this thread
writes any record that waited :data:`~experiment.datalog.journal.FLUSH_AGE`
seconds, checking every :data:`~experiment.datalog.journal.FLUSH_PERIOD`, so
a frame is on disk (in the kernel) at most 0.075 s after its flip.
"""

from __future__ import annotations

import threading

from experiment.datalog.journal import FLUSH_AGE, FLUSH_PERIOD, FrameJournal


class JournalFlusher:
    """Starts at construction; :meth:`stop` ends the thread (idempotent)."""

    def __init__(self, journal: FrameJournal, age: float = FLUSH_AGE, period: float = FLUSH_PERIOD):
        self.journal = journal
        self.age = age
        self.period = period
        self.flushes = 0  # how many times the thread itself wrote (tests read it)
        self._stop = threading.Event()
        self._thread = threading.Thread(
            target=self._run, name="padlab-journal-flusher", daemon=True
        )
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.wait(self.period):
            try:
                if self.journal.flush_older(self.age):
                    self.flushes += 1
            except OSError:  # the disk is gone: the frame loop's own write will say so
                return

    def stop(self) -> None:
        self._stop.set()
        if self._thread.is_alive() and self._thread is not threading.current_thread():
            self._thread.join()
