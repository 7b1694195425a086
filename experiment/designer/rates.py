"""Attack and decay rates as researchers think of them: time to the apex.

A rate ``r`` moves C by at most ``r/10`` per 1/60 s (:mod:`experiment.model.dynamics`),
so going from 0 to 1 takes ``10 / r`` frames at 60 Hz, ``(10 / r) / 60`` seconds,
and ``seconds * fps`` frames on a display refreshing at ``fps``.
"""

from __future__ import annotations

from dataclasses import dataclass

from experiment.model.dynamics import frames_to_apex

#: Slider limits: the profile format allows (0, 1]; 0.005 is 33 s to the apex.
RATE_MIN = 0.005
RATE_MAX = 1.0


@dataclass(frozen=True)
class ApexTime:
    """How long a full rise (or fall) takes at one rate."""

    rate: float
    seconds: float
    frames: float  # at the display's rate
    fps: float

    def label(self) -> str:
        return (
            f"{self.rate:.3f}: {self.seconds:.2f} s = {self.frames:.0f} frames at {self.fps:g} Hz"
        )


def apex_time(rate: float, fps: float = 60.0) -> ApexTime:
    """Time to the apex at ``rate`` on a display refreshing at ``fps``."""
    seconds = frames_to_apex(rate) / 60.0
    return ApexTime(rate, seconds, seconds * fps, fps)


def clamp_rate(rate: float) -> float:
    """A slider value kept inside the range the profile format accepts."""
    return round(min(max(float(rate), RATE_MIN), RATE_MAX), 4)
