"""A seeded synthetic gesture: what a participant exploring the cube might do.

:class:`SyntheticGesture` is a function of time ``t -> (x, y, z)``, the same
for the same seed however it is queried. It chains minimum-jerk movements
(``s = 10 tau^3 - 15 tau^4 + 6 tau^5``) between targets: corners, edge
midpoints and face centres of the cube at small or large amplitudes, and
interior points; each movement ends in a hold, and some holds are followed by
a return to the centre. A small smooth tremor (a few sinusoids) is added.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from experiment.devices.sample import (
    HOLD_LAST,
    NO_OUTAGES,
    Clock,
    ClockDrivenSource,
    LossPolicy,
    Outages,
    Sample,
)

#: Target kinds and their probabilities.
TARGET_KINDS = ("corner", "edge", "face", "interior")


@dataclass(frozen=True)
class GestureSettings:
    """Shape of the synthetic exploration (times in seconds, distances in cube units)."""

    start_hold: float = 0.5  # at the centre before the first movement
    small: tuple[float, float] = (0.15, 0.45)  # amplitude range of small gestures
    large: tuple[float, float] = (0.6, 1.0)  # amplitude range of large gestures
    p_large: float = 0.5
    kind_weights: tuple[float, float, float, float] = (0.45, 0.25, 0.15, 0.15)
    speed: tuple[float, float] = (0.8, 2.0)  # mean speed of a movement (units/s)
    min_move: float = 0.25  # shortest movement duration (s)
    hold: tuple[float, float] = (0.3, 1.5)
    p_return: float = 0.35  # chance of going back to the centre after a hold
    noise: float = 0.01  # tremor amplitude per axis
    noise_hz: tuple[float, float] = (0.7, 5.0)


def min_jerk(tau: float) -> float:
    """Minimum-jerk position profile on [0, 1] (Flash & Hogan 1985)."""
    tau = 0.0 if tau < 0.0 else (1.0 if tau > 1.0 else tau)
    return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau))


class SyntheticGesture:
    """``gesture(t) -> np.ndarray(3)``, deterministic for a seed (segments made lazily)."""

    def __init__(self, seed: int, settings: GestureSettings | None = None):
        self.seed = int(seed)
        self.settings = settings or GestureSettings()
        self._rng = np.random.default_rng([self.seed, 0])
        noise_rng = np.random.default_rng([self.seed, 1])
        s = self.settings
        self._freq = noise_rng.uniform(*s.noise_hz, size=(3, 3)) * 2 * np.pi
        self._phase = noise_rng.uniform(0, 2 * np.pi, size=(3, 3))
        # the per-frame path works on Python floats (numpy on a handful of scalars
        # costs more than the arithmetic): the tremor's (frequency, phase) per axis
        self._tremor = tuple(
            tuple(zip(self._freq[k].tolist(), self._phase[k].tolist(), strict=True))
            for k in range(3)
        )
        self._starts: list[float] = [0.0]
        self._segments: list[tuple[float, float, np.ndarray, np.ndarray]] = [
            (0.0, s.start_hold, np.zeros(3), np.zeros(3))
        ]
        self._floats: list[tuple[float, float, tuple[float, ...], tuple[float, ...]]] = [
            (0.0, s.start_hold, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
        ]

    # -- building the plan -------------------------------------------------------------
    def _target(self) -> tuple[str, np.ndarray]:
        s, rng = self.settings, self._rng
        w = np.array(s.kind_weights) / sum(s.kind_weights)
        kind = TARGET_KINDS[int(rng.choice(len(TARGET_KINDS), p=w))]
        amp = rng.uniform(*(s.large if rng.random() < s.p_large else s.small))
        signs = rng.choice((-1.0, 1.0), size=3)
        if kind == "corner":
            return kind, amp * signs
        if kind == "interior":
            return kind, rng.uniform(-amp, amp, size=3)
        keep = 2 if kind == "edge" else 1
        mask = np.zeros(3)
        mask[rng.permutation(3)[:keep]] = 1.0
        return kind, amp * signs * mask

    def _append(self, p1: np.ndarray, move: bool) -> None:
        s, rng = self.settings, self._rng
        _, t0, _, p0 = self._segments[-1]
        if move:
            dist = float(np.linalg.norm(p1 - p0))
            dur = s.min_move + dist / rng.uniform(*s.speed)
        else:
            dur = rng.uniform(*s.hold)
        self._segments.append((t0, t0 + dur, p0, p1))
        self._floats.append((t0, t0 + dur, tuple(p0.tolist()), tuple(p1.tolist())))
        self._starts.append(t0)

    def _extend(self, t: float) -> None:
        s = self.settings
        while self._segments[-1][1] <= t:
            _, target = self._target()
            self._append(target, move=True)
            self._append(target, move=False)
            if self._rng.random() < s.p_return:
                self._append(np.zeros(3), move=True)
                self._append(np.zeros(3), move=False)

    def plan(self, until: float) -> list[tuple[float, float, np.ndarray, np.ndarray]]:
        """The segments (start, end, from, to) covering ``[0, until]``."""
        self._extend(until)
        return [seg for seg in self._segments if seg[0] <= until]

    # -- evaluation --------------------------------------------------------------------
    def __call__(self, t: float) -> np.ndarray:
        return np.array(self.xyz(t))

    def xyz(self, t: float) -> tuple[float, float, float]:
        """The position at ``t`` as three floats (the per-frame path: no numpy)."""
        t = max(0.0, float(t))
        self._extend(t)
        i = bisect.bisect_right(self._starts, t) - 1
        t0, t1, p0, p1 = self._floats[i]
        s = min_jerk((t - t0) / (t1 - t0))
        gain = self.settings.noise / 3
        x, y, z = (
            _clip(a + (b - a) * s + _tremor(waves, t) * gain)
            for a, b, waves in zip(p0, p1, self._tremor, strict=True)
        )
        return x, y, z


def _tremor(waves: tuple[tuple[float, float], ...], t: float) -> float:
    """The sum of ``sin(freq * t + phase)`` over one axis' sinusoids."""
    total = 0.0
    for freq, phase in waves:
        total += math.sin(freq * t + phase)
    return total


def _clip(v: float) -> float:
    return -1.0 if v < -1.0 else (1.0 if v > 1.0 else v)


class SyntheticSource(ClockDrivenSource):
    """A :class:`SyntheticGesture` evaluated at ``clock()`` (time 0 = :meth:`start`)."""

    def __init__(
        self,
        gesture: SyntheticGesture,
        *,
        clock: Clock,
        loss: LossPolicy = HOLD_LAST,
        outages: Outages = NO_OUTAGES,
    ):
        super().__init__(clock, loss=loss, outages=outages)
        self.gesture = gesture
        self._t0 = 0.0

    def start(self) -> None:
        self._t0 = self.clock()
        super().start()

    def evaluate(self, t: float) -> Sample:
        x, y, z = self.gesture.xyz(t - self._t0)
        return Sample(t, x, y, z, 0, True)

    def describe(self) -> dict[str, Any]:
        return {
            "kind": "simulated",
            "name": "synthetic gesture",
            "vid_pid": None,
            "seed": self.gesture.seed,
            "calibration": None,
        }
