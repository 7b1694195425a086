"""Experimenter control at any moment: Escape (confirm, then abort), pause, lost device.

Each screen here is its own small loop (draw and flip a message, then poll the
keys) and returns the seconds it took, so the exploration can leave that time
out. The screen loop (:mod:`experiment.session.loop`) calls :meth:`Controls.check`
and :meth:`Controls.wait_for_device` on every frame of every screen.
"""

from __future__ import annotations

from experiment.protocol.strings import Strings
from experiment.session.context import ControlKeys, SessionAborted
from experiment.session.frame import Frame
from experiment.session.interfaces import StickSource


class Controls:
    """The Escape, pause and lost-device screens, drawn through ``frame``."""

    def __init__(self, frame: Frame, source: StickSource, strings: Strings, keys: ControlKeys):
        self.frame = frame
        self.events = frame.events
        self.clock = frame.clock
        self.source = source
        self.strings = strings
        self.keys = keys

    def check(self, keys: tuple[str, ...], text_entry: bool = False) -> float:
        """Log key presses and act on Escape / the pause key; returns the seconds spent."""
        spent = 0.0
        for k in keys:
            self.events.emit("key", k)
        for k in keys:
            if k == self.keys.abort:
                spent += self.confirm_abort()
            elif k == self.keys.pause and not text_entry:
                spent += self.pause()
        return spent

    def _screen(self, text: str) -> tuple[str, ...]:
        self.frame.message(text)
        return self.frame.keys()

    def confirm_abort(self) -> float:
        """Ask to confirm ending the session: raises SessionAborted on yes."""
        t0 = self.clock()
        self.events.emit("escape")
        while True:
            keys = self._screen(
                self.strings.escape_confirm.format(
                    yes=self.keys.yes[0].upper(), no=self.keys.no[0].upper()
                )
            )
            if any(k in self.keys.yes for k in keys):
                self.events.emit("abort", "confirmed by the experimenter")
                raise SessionAborted("ended by the experimenter")
            if any(k in self.keys.no for k in keys):
                self.events.emit("escape_cancelled")
                break
        self.frame.reader.hold_buttons()
        return self.clock() - t0

    def pause(self) -> float:
        """Pause until the pause key is pressed again (Escape still works)."""
        t0 = self.clock()
        self.events.emit("pause", self.keys.pause)
        while True:
            keys = self._screen(self.strings.pause)
            if self.keys.abort in keys:
                self.confirm_abort()
            if self.keys.pause in keys:
                break
        self.events.emit("resume_pause", self.keys.pause)
        self.frame.reader.hold_buttons()
        return self.clock() - t0

    def wait_for_device(self) -> float:
        """The stick is gone: show a message until it is back (Escape still works)."""
        t0 = self.clock()
        self.events.emit("device_lost", _describe(self.source))
        while True:
            keys = self._screen(self.strings.device_lost)
            if self.keys.abort in keys:
                self.confirm_abort()
            if self.source.latest().connected:
                break
        self.events.emit("device_found", _describe(self.source))
        self.frame.reader.hold_buttons()
        return self.clock() - t0


def _describe(source: StickSource) -> str:
    try:
        d = source.describe()
    except Exception:  # noqa: BLE001 - a description is only informative
        return ""
    return str(d.get("name") or d.get("kind") or "") if isinstance(d, dict) else str(d)
