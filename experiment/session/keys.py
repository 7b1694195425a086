"""Key input behind a small interface, so tests inject keys instead of pressing them.

A key source's ``poll()`` returns the :class:`KeyPress` es since the last call
and ``text()`` the characters typed since the last call (for text answers).
Key names are pyglet's as PsychoPy reports them (``escape``, ``space``,
``return``, ``left``, ``a`` ...).

The real one uses PsychoPy's ``event`` module (pyglet key handlers on the
window), not ``psychopy.hardware.keyboard``: the latter needs psychtoolbox,
which does not load on every machine (it fails here without libjack), and key
presses in PADlab drive the session (escape, pause, answers), for which the
frame-resolution timestamps of the event backend are enough.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass


@dataclass(frozen=True)
class KeyPress:
    key: str
    time: float


class NoKeys:
    """A key source that never reports anything."""

    def poll(self) -> list[KeyPress]:
        return []

    def text(self) -> str:
        return ""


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
    """Keys from PsychoPy's pyglet window (``psychopy.event``), stamped with ``clock``."""

    def __init__(self, win, clock: Callable[[], float]):
        from psychopy import event

        self._event = event
        self._clock = clock
        self._typed: list[str] = []
        win.winHandle.push_handlers(on_text=self._typed.append)
        event.clearEvents()

    def poll(self) -> list[KeyPress]:
        now = self._clock()
        return [KeyPress(k, now) for k in self._event.getKeys()]

    def text(self) -> str:
        out = "".join(self._typed)
        self._typed.clear()
        return out


class MergedKeys:
    """Several key sources read as one (e.g. the keyboard plus a test script)."""

    def __init__(self, sources: Sequence):
        self._sources = tuple(sources)

    def poll(self) -> list[KeyPress]:
        out: list[KeyPress] = []
        for s in self._sources:
            out += s.poll()
        return out

    def text(self) -> str:
        return "".join(s.text() for s in self._sources)
