"""Mouse and keyboard, for piloting a study without a stick.

The pointer's position in the PsychoPy window gives x and y (window edges =
+-1, up = +y); the scroll wheel and two held keys move z. Everything is read
from state the window's event dispatch (``win.flip()``) already updated, so
:meth:`MouseSource.latest` never waits.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from experiment.devices.sample import AxisSource, Clock, Sample
from experiment.files.errors import UsageError


@dataclass(frozen=True)
class MouseSettings:
    """How z is driven: wheel notches and two held keys (pyglet key names)."""

    wheel_step: float = 0.1  # z change per wheel notch
    key_rate: float = 1.0  # z change per second while a key is held
    key_down: str = "PAGEDOWN"  # z towards -1
    key_up: str = "PAGEUP"  # z towards +1


class _ScrollHandler:
    """A pyglet event handler that only accumulates wheel notches."""

    def __init__(self) -> None:
        self.notches = 0.0

    def on_mouse_scroll(self, x: int, y: int, scroll_x: float, scroll_y: float) -> None:
        self.notches += scroll_y


def _clip(v: float) -> float:
    return -1.0 if v < -1.0 else (1.0 if v > 1.0 else v)


class MouseSource(AxisSource):
    """x, y from the mouse in ``window``; z from the wheel and two keys."""

    def __init__(self, window: Any, *, clock: Clock, settings: MouseSettings = MouseSettings()):
        if window is None:
            raise UsageError("the mouse source needs a PsychoPy window")
        self.window = window
        self.clock = clock
        self.settings = settings
        self._mouse: Any = None
        self._z = 0.0
        self._t = 0.0

    def start(self) -> None:
        from psychopy import event
        from pyglet.window import key

        self._mouse = event.Mouse(win=self.window)
        self._keys = key.KeyStateHandler()
        self._scroll = _ScrollHandler()
        self._codes = (getattr(key, self.settings.key_down), getattr(key, self.settings.key_up))
        self.window.winHandle.push_handlers(self._keys, self._scroll)
        self._t = self.clock()
        self._z = 0.0

    def stop(self) -> None:
        if self._mouse is not None:
            handle = self.window.winHandle
            for h in (self._keys, self._scroll):
                handle.remove_handlers(h)
            self._mouse = None

    def latest(self) -> Sample:
        from psychopy.tools.monitorunittools import convertToPix

        t = self.clock()
        s = self.settings
        pix = convertToPix(
            vertices=[0, 0], pos=self._mouse.getPos(), units=self.window.units, win=self.window
        )
        w, h = self.window.size
        held = int(self._keys[self._codes[1]]) - int(self._keys[self._codes[0]])
        notches, self._scroll.notches = self._scroll.notches, 0.0
        self._z = _clip(self._z + held * s.key_rate * (t - self._t) + notches * s.wheel_step)
        self._t = t
        pressed = self._mouse.getPressed()
        buttons = sum(1 << i for i, b in enumerate(pressed) if b)
        return Sample(
            t,
            _clip(float(pix[0]) / (w / 2)),
            _clip(float(pix[1]) / (h / 2)),
            self._z,
            buttons,
            True,
        )

    def describe(self) -> dict[str, Any]:
        s = self.settings
        return {
            "kind": "mouse",
            "name": "mouse and keyboard",
            "vid_pid": None,
            "z": {
                "wheel_step": s.wheel_step,
                "key_rate": s.key_rate,
                "keys": [s.key_down, s.key_up],
            },
            "calibration": None,
        }
