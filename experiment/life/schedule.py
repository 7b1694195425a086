"""One trial's life: seeded blink and gaze schedules, and breathing, as functions of time.

The schedules are drawn in fixed chunks from generators seeded by
:func:`life_seed` (one stream for blinks, one for gaze, one for the breathing
phase), so the value at time ``t`` is the same whenever and however often it is
asked: it depends on the session seed, the trial number and ``t`` only.
"""

from __future__ import annotations

import hashlib
import math

import numpy as np

from experiment.life.settings import LifeSettings

#: Events drawn per extension of a schedule.
CHUNK = 32
#: A blink closes in this fraction of its duration and opens in the rest (closing is
#: about 1.5-2x faster than opening: Evinger, Manning & Sibony 1991).
CLOSE_FRACTION = 0.4
#: Each blink's duration is the setting times a factor drawn from this range.
DURATION_JITTER = (0.9, 1.1)
#: Saccade duration = SACCADE_BASE + SACCADE_SLOPE x amplitude (s, deg): the main sequence.
SACCADE_BASE, SACCADE_SLOPE = 0.021, 0.0022
#: Share of fixations that return to (near) straight ahead, at the participant.
RETURN_SHARE = 0.5
#: Vertical extent of the gaze area relative to the horizontal (people shift gaze
#: more sideways than up and down).
VERTICAL_SCALE = 0.6


def life_seed(session_seed: int, trial: int) -> int:
    """The trial's life seed: the first 32 bits of SHA-256 of the session seed and trial."""
    text = f"padlab-life\0{int(session_seed)}\0{int(trial)}".encode()
    return int.from_bytes(hashlib.sha256(text).digest()[:4], "big")


def _smooth(u: float) -> float:
    return u * u * (3.0 - 2.0 * u)


class AgentLife:
    """The life of one trial: ``at_into(t, out)`` fills (blink, yaw, pitch, head pitch).

    ``t`` is seconds since the trial's first frame; angles are degrees (yaw + =
    towards the face's left, pitch + = down, as the renderer's ``gaze``).
    """

    def __init__(self, settings: LifeSettings, session_seed: int, trial: int):
        self.settings = settings
        self.seed = life_seed(session_seed, trial)
        self._blink_rng = np.random.default_rng([self.seed, 1])
        self._gaze_rng = np.random.default_rng([self.seed, 2])
        phase_rng = np.random.default_rng([self.seed, 3])
        self._phase = float(phase_rng.uniform(0.0, 2.0 * math.pi))
        self._onsets = np.zeros(0)
        self._durations = np.zeros(0)
        lo, hi = settings.blink_interval
        self._next_onset = float(self._blink_rng.uniform(0.25 * lo, hi))
        self._starts = np.array([0.0])  # saccade k starts at _starts[k] (k = 0: none)
        self._targets = np.zeros((1, 2))
        self._saccades = np.zeros(1)

    # -- the schedules ----------------------------------------------------------------
    def blinks(self, until: float) -> tuple[np.ndarray, np.ndarray]:
        """Onsets and durations (s) of every blink starting before ``until``."""
        self._extend_blinks(until)
        keep = self._onsets < until
        return self._onsets[keep], self._durations[keep]

    def fixations(self, until: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Saccade onsets (0 for the first fixation), targets (yaw, pitch) and durations."""
        self._extend_gaze(until)
        keep = self._starts < until
        return self._starts[keep], self._targets[keep], self._saccades[keep]

    def _extend_blinks(self, t: float) -> None:
        s = self.settings
        while self._next_onset <= t:
            gaps = self._blink_rng.uniform(*s.blink_interval, CHUNK)
            factors = self._blink_rng.uniform(*DURATION_JITTER, CHUNK)
            onsets = self._next_onset + np.concatenate([[0.0], np.cumsum(gaps[:-1])])
            self._onsets = np.concatenate([self._onsets, onsets])
            self._durations = np.concatenate([self._durations, s.blink_duration * factors])
            self._next_onset = float(onsets[-1] + gaps[-1])

    def _extend_gaze(self, t: float) -> None:
        s = self.settings
        while self._starts[-1] <= t:
            holds = self._gaze_rng.uniform(*s.fixation, CHUNK)
            back = self._gaze_rng.uniform(0.0, 1.0, CHUNK) < RETURN_SHARE
            radius = s.gaze_amplitude * np.sqrt(self._gaze_rng.uniform(0.0, 1.0, CHUNK))
            radius = np.where(back, 0.25 * radius, radius)
            angle = self._gaze_rng.uniform(0.0, 2.0 * math.pi, CHUNK)
            targets = np.stack(
                [radius * np.cos(angle), VERTICAL_SCALE * radius * np.sin(angle)], -1
            )
            previous = np.concatenate([self._targets[-1:], targets[:-1]])
            amplitude = np.linalg.norm(targets - previous, axis=1)
            starts = (self._starts[-1] + self._saccades[-1]) + np.cumsum(holds)
            starts[1:] += np.cumsum(SACCADE_BASE + SACCADE_SLOPE * amplitude)[:-1]
            self._starts = np.concatenate([self._starts, starts])
            self._targets = np.concatenate([self._targets, targets])
            self._saccades = np.concatenate(
                [self._saccades, SACCADE_BASE + SACCADE_SLOPE * amplitude]
            )

    # -- the values at t --------------------------------------------------------------
    def blink_at(self, t: float) -> float:
        """The lid closure in [0, 1] at ``t``: smooth closing, then a slower opening."""
        if not self.settings.blink or t < 0.0:
            return 0.0
        self._extend_blinks(t)
        j = int(np.searchsorted(self._onsets, t, side="right")) - 1
        if j < 0:
            return 0.0
        u, d = t - float(self._onsets[j]), float(self._durations[j])
        close = CLOSE_FRACTION * d
        if u < close:
            return _smooth(u / close)
        if u < d:
            return 1.0 - _smooth((u - close) / (d - close))
        return 0.0

    def gaze_at(self, t: float) -> tuple[float, float]:
        """The gaze (yaw, pitch) in degrees at ``t``: fixations joined by saccades."""
        if not self.settings.gaze or t < 0.0:
            return (0.0, 0.0)
        self._extend_gaze(t)
        k = int(np.searchsorted(self._starts, t, side="right")) - 1
        target = self._targets[k]
        u = (t - float(self._starts[k])) / max(float(self._saccades[k]), 1e-9)
        if k == 0 or u >= 1.0:
            return (float(target[0]), float(target[1]))
        yaw, pitch = self._targets[k - 1] + _smooth(u) * (target - self._targets[k - 1])
        return (float(yaw), float(pitch))

    def head_pitch_at(self, t: float) -> float:
        """The breathing head pitch (deg) at ``t``: a slow sine of seeded phase."""
        s = self.settings
        if not s.breathing:
            return 0.0
        return s.breathing_amplitude * math.sin(2.0 * math.pi * s.breathing_rate * t + self._phase)

    def at_into(self, t: float, out: np.ndarray) -> None:
        """Fill ``out`` (4,) with blink, gaze yaw, gaze pitch and head pitch at ``t``."""
        out[0] = self.blink_at(t)
        out[1], out[2] = self.gaze_at(t)
        out[3] = self.head_pitch_at(t)
