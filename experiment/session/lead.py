"""How late a frame may start: an adaptive lead before the predicted flip.

A frame reads the input, steps the model and draws; the later it starts, the
fresher the input it shows. :class:`AdaptiveLead` keeps the last ``window``
costs of a frame (from the moment it started to the call of its flip, a
late wake-up included) and answers with the lead a
frame needs: the ``quantile`` of those costs plus a ``margin``, never less
than ``floor`` and never more than one frame period less ``floor``.

Before ``warmup`` costs are known the lead is ``start`` (a fraction of the
period) or the largest cost seen plus the margin, so the first frames of a
session are sampled early rather than late. A frame whose cost was more than
the lead it had (it ran late, and under vsync or pacing missed its slot)
makes the quantile be computed again at once; otherwise it is computed every
``window // 30`` frames. The quantile lets the slowest 5 % of frames run late:
on a busy machine a lead that covered every spike would sample early always.

Under vsync a frame can miss its refresh although its own cost fitted the
lead: the driver's or the GPU's work after the flip's call is hidden from the
CPU. Such a *hidden miss* (``add(cost, hidden_miss=True)``) raises an
allowance added to the lead by :data:`ALLOWANCE_STEP`; the allowance decays
by :data:`ALLOWANCE_DECAY` every frame after, so it stays as long as the
hidden work needs it (a miss every few hundred frames) and no longer.
"""

from __future__ import annotations

from typing import Protocol

#: Margin added to the recent cost quantile (s). The wait before a frame ends in
#: a spin (:data:`experiment.session.clock.SPIN`), so the frame starts within
#: microseconds of its planned time unless the thread is preempted, and a
#: preempted wake-up counts in the frame's cost (the quantile covers it). The
#: margin only covers what the quantile of the last frames does not: 0.25 ms
#: (1 ms before issue #11's last change, which held every frame's input that much
#: longer: benchmarks/RESULTS.md, "Frame loop: input -> flip").
MARGIN = 0.00025
#: Lowest lead: a frame always has at least this long.
FLOOR = 0.0005
#: What a hidden miss adds to the lead's allowance (s).
ALLOWANCE_STEP = 0.00025
#: The allowance's decay per frame (half-life 693 frames: 11.6 s at 60 Hz).
ALLOWANCE_DECAY = 0.999


class Lead(Protocol):
    """How long before the predicted flip a frame starts; learns from each frame's cost."""

    def lead(self) -> float: ...

    def add(self, cost: float, hidden_miss: bool = False) -> None: ...


class FixedLead:
    """A lead that does not adapt: ``seconds`` before the predicted flip (baselines, tests).

    ``FixedLead(period)`` samples straight after the previous flip.
    """

    def __init__(self, seconds: float):
        self.seconds = seconds

    def lead(self) -> float:
        return self.seconds

    def add(self, cost: float, hidden_miss: bool = False) -> None:
        pass


class AdaptiveLead:
    """``lead()`` seconds before the predicted flip at which a frame should start."""

    def __init__(
        self,
        period: float,
        *,
        window: int = 120,
        quantile: float = 0.95,
        margin: float = MARGIN,
        warmup: int = 10,
        start: float = 0.5,
    ):
        if period <= 0:
            raise ValueError(f"period must be positive, found {period!r}")
        if not 0.0 < quantile <= 1.0:
            raise ValueError(f"quantile must be in (0, 1], found {quantile!r}")
        self.period = period
        self.margin = margin
        self.quantile = quantile
        self.warmup = warmup
        self._costs = [0.0] * window
        self._n = 0  # costs seen (the ring holds the last len(self._costs) of them)
        self._lead = min(max(start * period, FLOOR), period - FLOOR)
        self._every = max(1, window // 30)  # recompute the quantile this often (frames)
        self.allowance = 0.0  # for work hidden after the flip's call (module doc)

    def lead(self) -> float:
        """The current lead (s)."""
        return min(self._lead + self.allowance, self.period - FLOOR)

    def add(self, cost: float, hidden_miss: bool = False) -> None:
        """One frame's cost (s): start of the frame to the call of its flip, waits excluded;
        ``hidden_miss``: it missed its refresh although it called the flip in time."""
        if hidden_miss:
            self.allowance = min(self.allowance + ALLOWANCE_STEP, self.period)
        else:
            self.allowance *= ALLOWANCE_DECAY
        ring = self._costs
        ring[self._n % len(ring)] = cost
        self._n += 1
        if self._n < self.warmup:  # too few to rank: cover the worst seen
            self._lead = max(self._lead, min(cost + self.margin, self.period - FLOOR))
        elif cost > self._lead or self._n % self._every == 0:
            self._lead = self._recompute()

    def _recompute(self) -> float:
        n = min(self._n, len(self._costs))
        recent = sorted(self._costs[:n])
        q = recent[min(n - 1, int(self.quantile * n))]
        return min(max(q + self.margin, FLOOR), self.period - FLOOR)

    @property
    def n(self) -> int:
        return self._n
