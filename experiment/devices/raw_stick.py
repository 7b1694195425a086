"""A stick without hardware for ``padlab calibrate --input simulated|scripted:FILE``.

:class:`RawStick` offers what the calibration walk-through reads from a HID
source (``describe``, ``active_calibration``, ``decoder_ranges``,
``latest_raw``) and turns a movement ``(x, y, z)`` in [-1, 1] into the raw
logical values of a nominal device (:data:`RANGES`: 10-bit x and y, 8-bit
twist, y pushed forward = smaller raw value, as the default calibration reads
it). The movement is a function of the step being asked: the simulated one
rests, circles to every extreme, twists both ways and rests again; a scripted
one replays a trajectory file on the wall clock, its first and last
:data:`REST_S` seconds being the two rest steps.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping
from types import MappingProxyType
from typing import Any

import numpy as np

from experiment.devices.calibration import Calibration
from experiment.devices.scripted import Trajectory

#: Logical ranges of the nominal device (usage -> (min, max)).
RANGES: Mapping[str, tuple[int, int]] = MappingProxyType(
    {"x": (0, 1023), "y": (0, 1023), "rz": (0, 255)}
)
REST_S = 1.0
MOVE_S = 1.0  # seconds the simulated stick spends on each moving step
JITTER = 0.004  # the simulated stick's rest noise (fraction of the half-range)

Movement = Callable[[float], tuple[float, float, float]]


class RawStick:
    """A source of raw values for :func:`experiment.cli.calibrate.calibrate`."""

    def __init__(
        self,
        kind: str,
        name: str,
        movement: Movement,
        clock: Callable[[], float] = time.perf_counter,
    ):
        self.kind = kind
        self.name = name
        self.movement = movement
        self.clock = clock
        self._t0 = 0.0

    def __enter__(self) -> RawStick:
        self._t0 = self.clock()
        return self

    def __exit__(self, *exc: object) -> None:
        return None

    def describe(self) -> dict[str, Any]:
        return {"kind": self.kind, "name": self.name, "vid_pid": None}

    @property
    def active_calibration(self) -> Calibration:
        return Calibration().for_ranges(RANGES)

    def decoder_ranges(self) -> dict[str, tuple[int, int]]:
        return dict(RANGES)

    def latest_raw(self) -> dict[str, int | None]:
        x, y, z = self.movement(self.clock() - self._t0)
        return {"x": _raw(x, RANGES["x"]), "y": _raw(-y, RANGES["y"]), "rz": _raw(z, RANGES["rz"])}


def _raw(value: float, span: tuple[int, int]) -> int:
    lo, hi = span
    v = min(1.0, max(-1.0, value))
    return int(round(lo + (v + 1) / 2 * (hi - lo)))


class SimulatedMovement:
    """Rest, extremes (two full circles, then the four ends), twist, rest: by step."""

    def __init__(self, seed: int = 0):
        self.step = 0
        self._since = 0.0
        self._rng = np.random.default_rng(seed)

    def next_step(self, now: float) -> None:
        self.step += 1
        self._since = now

    def __call__(self, t: float) -> tuple[float, float, float]:
        u = (t - self._since) / MOVE_S
        j = JITTER * self._rng.standard_normal(3)
        jitter = (float(j[0]), float(j[1]), float(j[2]))
        if self.step == 2:  # extremes
            a = 4 * math.pi * min(u, 1.0)
            return (math.cos(a) + jitter[0], math.sin(a) + jitter[1], jitter[2])
        if self.step == 3:  # twist
            return (jitter[0], jitter[1], math.sin(2 * math.pi * min(u, 1.0)))
        return jitter


def scripted_movement(trajectory: Trajectory) -> Movement:
    """The trajectory replayed from the start of the calibration (time 0 = its first row)."""
    first = float(trajectory.times[0])

    def move(t: float) -> tuple[float, float, float]:
        xyz, _ = trajectory.at(first + t)
        return float(xyz[0]), float(xyz[1]), float(xyz[2])

    return move


class AutoSteps:
    """Answers the walk-through's four prompts by itself, timed for ``movement``.

    Simulated: each prompt starts the next step, and the two moving steps last
    :data:`MOVE_S`. Scripted: the prompts wait for the file's timeline (rest in
    the first and last ``rest_s`` seconds, the movement in between).
    """

    def __init__(
        self,
        stick: RawStick,
        duration: float | None = None,
        say: Callable[[str], Any] = print,
        rest_s: float = REST_S,
    ):
        self.stick = stick
        self.duration = duration  # scripted: the trajectory's length
        self.say = say
        self.rest_s = rest_s
        self.asked = 0

    def __call__(self, text: str) -> None:
        self.asked += 1
        self.say(f"{text.strip()} [{self.stick.kind}]")
        now = self.stick.clock() - self.stick._t0
        movement = self.stick.movement
        if isinstance(movement, SimulatedMovement):
            movement.next_step(now)
            if self.asked in (2, 3):
                time.sleep(MOVE_S)
        elif self.asked == 3 and self.duration is not None:
            time.sleep(max(0.0, self.duration - self.rest_s - now))
