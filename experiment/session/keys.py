"""Key input behind a small interface, so tests inject keys instead of pressing them.

A key source's ``poll()`` returns the :class:`KeyPress` es since the last call
and ``text()`` the characters typed since the last call (for text answers).
Key names are pyglet's as PsychoPy reports them (``escape``, ``space``,
``return``, ``left``, ``a`` ...).

The real one listens to the pyglet key events of PsychoPy's window (the event
backend, as ``psychopy.event`` does), not ``psychopy.hardware.keyboard``: the
latter needs psychtoolbox, which does not load on every machine (it fails here
without libjack), and key presses in PADlab drive the session (escape, pause,
answers), for which frame-resolution timestamps are enough. Reading the events
directly instead of through ``psychopy.event.getKeys`` makes a poll cost a list
swap instead of ~0.1 ms per frame.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Any

from experiment.session.interfaces import KeyPress

__all__ = ["KeyPress", "PsychoPyKeys", "ScriptedKeys", "key_name"]


class ScriptedKeys:
    """Keys scheduled at session-clock times: ``[(time, key), ...]``.

    A key whose name is a single character (or ``space``) also counts as typed
    text when it comes due.
    """

    def __init__(self, script: Iterable[tuple[float, str]], clock: Callable[[], float]):
        self._pending = sorted(script)
        self._clock = clock
        self._typed = ""

    def poll(self) -> list[KeyPress]:
        now = self._clock()
        due = [KeyPress(k, t) for t, k in self._pending if t <= now]
        self._pending = [(t, k) for t, k in self._pending if t > now]
        for press in due:
            if len(press.key) == 1:
                self._typed += press.key
            elif press.key == "space":
                self._typed += " "
        return due

    def text(self) -> str:
        out, self._typed = self._typed, ""
        return out


class PsychoPyKeys:
    """Keys from the PsychoPy window's pyglet key events, stamped with ``clock`` on arrival.

    The handlers sit on top of PsychoPy's own (which they stop, so PsychoPy's
    key buffer does not grow unread); names follow ``psychopy.event``
    (``escape``, ``return``, ``space``, ``1``, ``num_1``, ``up`` ...). PsychoPy
    dispatches window events at each flip, so ``poll()`` just drains a list.
    """

    def __init__(self, win: Any, clock: Callable[[], float]):
        from pyglet.event import EVENT_HANDLED
        from pyglet.window import key

        self._symbol_string = key.symbol_string
        self._handled = EVENT_HANDLED
        self._clock = clock
        self._pressed: list[KeyPress] = []
        self._typed: list[str] = []
        win.winHandle.push_handlers(on_key_press=self._on_key, on_text=self._on_text)

    def _on_key(self, symbol: int, modifiers: int) -> bool:
        self._pressed.append(KeyPress(key_name(self._symbol_string(symbol)), self._clock()))
        return self._handled

    def _on_text(self, text: str) -> bool:
        self._typed.append(text)
        return self._handled

    def poll(self) -> list[KeyPress]:
        out, self._pressed = self._pressed, []
        return out

    def text(self) -> str:
        out = "".join(self._typed)
        self._typed.clear()
        return out


def key_name(symbol_string: str) -> str:
    """PsychoPy's name for a pyglet key symbol string (``_1`` -> ``1``, ``ENTER`` -> ``return``)."""
    name = symbol_string.lower().lstrip("_")
    return "return" if name == "enter" else name
