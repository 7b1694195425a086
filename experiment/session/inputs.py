"""Reading the participant's inputs once per frame: stick, buttons, keys, text, mouse.

:class:`InputReader` turns the raw sources into :class:`Inputs` and finds the
buttons *newly* pressed since the previous read (a held button counts once).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from experiment.session.interfaces import (
    Clock,
    KeySource,
    Pointer,
    PointerState,
    StickSample,
    StickSource,
)

__all__ = ["InputReader", "Inputs", "NoPointer", "PointerState", "PsychoPyPointer"]


@dataclass(frozen=True, slots=True)
class Inputs:
    """What the participant did, read once for a frame (``now`` on the session clock)."""

    now: float
    sample: StickSample
    pressed: int  # bit mask of the buttons pressed since the previous read
    keys: tuple[str, ...]
    text: str
    pointer: PointerState | None

    def button(self, index: int) -> bool:
        """Whether button ``index`` (0-based) was just pressed."""
        return bool(self.pressed >> index & 1)


class NoPointer:
    def state(self) -> PointerState | None:
        return None


class PsychoPyPointer:
    """The mouse over a PsychoPy (pyglet) window, via pyglet event handlers."""

    def __init__(self, win: Any):
        self._size = tuple(win.size)
        self._pos = (0.0, 0.0)
        self._clicked = False
        win.winHandle.push_handlers(on_mouse_motion=self._motion, on_mouse_press=self._press)

    def _to_height(self, x: float, y: float) -> tuple[float, float]:
        w, h = self._size
        return ((x - w / 2) / h, (y - h / 2) / h)

    def _motion(self, x: float, y: float, dx: float, dy: float) -> None:
        self._pos = self._to_height(x, y)

    def _press(self, x: float, y: float, button: int, modifiers: int) -> None:
        self._pos = self._to_height(x, y)
        if button == 1:  # pyglet.window.mouse.LEFT
            self._clicked = True

    def state(self) -> PointerState:
        out = PointerState(self._pos, self._clicked)
        self._clicked = False
        return out


class InputReader:
    """One place that reads the stick, keys, text and mouse (button edges tracked here)."""

    def __init__(self, source: StickSource, keys: KeySource, pointer: Pointer, clock: Clock):
        self.source = source
        self.keys = keys
        self.pointer = pointer
        self.clock = clock
        self._held = 0

    def poll_keys(self) -> tuple[tuple[str, ...], str]:
        return tuple(k.key for k in self.keys.poll()), self.keys.text()

    def sample(self) -> tuple[StickSample, int]:
        """The latest stick sample and the bit mask of buttons newly pressed."""
        s = self.source.latest()
        mask = int(s.buttons) if s.connected else 0
        pressed = mask & ~self._held
        self._held = mask
        return s, pressed

    def read(self) -> Inputs:
        keys, text = self.poll_keys()
        sample, pressed = self.sample()
        return Inputs(self.clock(), sample, pressed, keys, text, self.pointer.state())

    def hold_buttons(self) -> None:
        """Treat the buttons held now as already pressed (after a screen change)."""
        s = self.source.latest()
        self._held = int(s.buttons) if s.connected else 0
