"""The one interface the session and the model read: :class:`AxisSource`.

A source publishes its latest :class:`Sample`; the frame loop calls
:meth:`AxisSource.latest`, which never blocks and never calls a device
library. Time is on the session clock (seconds), passed to every source as a
``clock`` callable.
"""

from __future__ import annotations

import abc
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

Clock = Callable[[], float]


@dataclass(frozen=True)
class Sample:
    """Calibrated stick axes in [-1, 1] (before the axis map) at ``time`` (session clock)."""

    time: float
    x: float
    y: float
    z: float
    buttons: int = 0  # bit i = button i, from 0 (bit 0 is HID usage Button 1)
    connected: bool = True


def centre_sample(time: float, connected: bool = True) -> Sample:
    return Sample(time, 0.0, 0.0, 0.0, 0, connected)


@dataclass(frozen=True)
class LossPolicy:
    """What a source reports while its device is gone: the last sample, or the centre."""

    hold_last: bool = True

    def lost(self, last: Sample, now: float) -> Sample:
        """The sample to publish when the device disappears at ``now``."""
        if self.hold_last:
            return Sample(last.time, last.x, last.y, last.z, last.buttons, False)
        return Sample(now, 0.0, 0.0, 0.0, 0, False)

    @classmethod
    def named(cls, name: str) -> LossPolicy:
        return cls(hold_last=(name == "hold"))


@dataclass(frozen=True)
class Outages:
    """Test hook for clock-driven sources: the device is 'unplugged' in [t0, t1) windows."""

    windows: tuple[tuple[float, float], ...] = ()

    def down(self, t: float) -> bool:
        return any(t0 <= t < t1 for t0, t1 in self.windows)

    @classmethod
    def between(cls, window: tuple[float, float] | None) -> Outages:
        return cls(() if window is None else ((float(window[0]), float(window[1])),))


HOLD_LAST = LossPolicy()  # the default: keep the last sample while the device is gone
NO_OUTAGES = Outages()


class AxisSource(abc.ABC):
    """A joystick-like input: start it, read :meth:`latest` every frame, stop it."""

    @abc.abstractmethod
    def start(self) -> None:
        """Open the device (and start its reader); raises UsageError if it cannot."""

    @abc.abstractmethod
    def latest(self) -> Sample:
        """The most recent sample; never blocks and never calls the device library."""

    @abc.abstractmethod
    def stop(self) -> None:
        """Release the device; safe to call twice."""

    @abc.abstractmethod
    def describe(self) -> dict[str, Any]:
        """JSON-able description (kind, name, VID:PID, calibration) for session.json."""

    def __enter__(self) -> AxisSource:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()


class ClockDrivenSource(AxisSource):
    """Base for sources evaluated at ``clock()`` inside :meth:`latest` (no thread).

    Subclasses implement :meth:`evaluate`; outages (a test hook) and
    :meth:`set_connected` simulate unplugging the device.
    """

    def __init__(
        self, clock: Clock, *, loss: LossPolicy = HOLD_LAST, outages: Outages = NO_OUTAGES
    ):
        self.clock = clock
        self.loss = loss
        self.outages = outages
        self._forced_down = False
        self._last = centre_sample(0.0)

    @abc.abstractmethod
    def evaluate(self, t: float) -> Sample:
        """The sample at session time ``t`` (connected)."""

    def set_connected(self, connected: bool) -> None:
        """Simulate unplugging (False) or plugging back (True) the device."""
        self._forced_down = not connected

    def start(self) -> None:
        self._last = self.evaluate(self.clock())

    def stop(self) -> None:
        pass

    def latest(self) -> Sample:
        t = self.clock()
        if self._forced_down or self.outages.down(t):
            return self.loss.lost(self._last, t)
        self._last = self.evaluate(t)
        return self._last
