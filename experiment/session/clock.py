"""Session clocks: seconds since the session's zero, real or simulated.

Every time PADlab logs (frame flips, input samples, events) comes from one
clock object called as ``clock()``. :class:`SessionClock` follows
``time.perf_counter``; :class:`FakeClock` only moves when told to, which is
how fast-forward runs (tests, simulated pilots) stay deterministic.
"""

from __future__ import annotations

import time

#: The last part of a wait is spun rather than slept: sleeping wakes up late and cold.
SPIN = 0.002


class SessionClock:
    """Real time: ``clock()`` is ``start`` plus the seconds since construction."""

    fake = False

    def __init__(self, start: float = 0.0):
        self._origin = time.perf_counter() - start
        self.wait_cpu = 0.0  # main-thread CPU seconds spent waiting (the spin), in total

    def __call__(self) -> float:
        return time.perf_counter() - self._origin

    def sleep_until(self, t: float) -> None:
        """Wait until ``clock() >= t``: sleep, then spin the last :data:`SPIN` seconds.

        The CPU the spin costs is added to :attr:`wait_cpu`, so frame CPU can be
        counted outside the waits.
        """
        remaining = t - self()
        if remaining <= 0:
            return
        cpu = time.thread_time()
        if remaining > SPIN:
            time.sleep(remaining - SPIN)
        while self() < t:
            pass
        self.wait_cpu += time.thread_time() - cpu


class FakeClock:
    """Simulated time: starts at ``start`` and moves only with :meth:`advance`."""

    fake = True

    def __init__(self, start: float = 0.0):
        self.now = float(start)

    def __call__(self) -> float:
        return self.now

    def advance(self, dt: float) -> None:
        self.now += dt

    def sleep_until(self, t: float) -> None:
        self.now = max(self.now, t)
