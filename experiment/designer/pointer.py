"""An :class:`AxisSource` fed by the designer's own PAD pad (the mouse in the window).

The factory's mouse source reads a PsychoPy window; in the designer the pointer
lives in a Qt widget, which calls :meth:`PointerSource.move` (x, y in [-1, 1])
and :meth:`PointerSource.scroll` (z). Tests call the same methods.
"""

from __future__ import annotations

from typing import Any

from experiment.devices.sample import AxisSource, Clock, Sample


def _clip(v: float) -> float:
    return -1.0 if v < -1.0 else (1.0 if v > 1.0 else float(v))


class PointerSource(AxisSource):
    """x and y from the pointer, z from the wheel (``wheel_step`` per notch)."""

    def __init__(self, clock: Clock, wheel_step: float = 0.1):
        self._clock = clock
        self._wheel_step = wheel_step
        self._xyz = [0.0, 0.0, 0.0]
        self._buttons = 0

    def start(self) -> None:
        return None

    def stop(self) -> None:
        return None

    def describe(self) -> dict[str, Any]:
        return {
            "kind": "mouse",
            "name": "designer PAD pad (wheel: dominance)",
            "vid_pid": None,
            "calibration": None,
        }

    def move(self, x: float, y: float, buttons: int | None = None) -> None:
        self._xyz[0], self._xyz[1] = _clip(x), _clip(y)
        if buttons is not None:
            self._buttons = buttons

    def scroll(self, notches: float) -> None:
        self._xyz[2] = _clip(self._xyz[2] + notches * self._wheel_step)

    def set_z(self, z: float) -> None:
        self._xyz[2] = _clip(z)

    def latest(self) -> Sample:
        x, y, z = self._xyz
        return Sample(self._clock(), x, y, z, self._buttons)
