"""One frame of any screen, at its lowest: flip what was drawn, and the keys pressed since.

:class:`Frame` is shared by the screen loop (:mod:`experiment.session.loop`)
and by the experimenter's screens (:mod:`experiment.session.control`), so both
draw, flip and log keys the same way.
"""

from __future__ import annotations

from experiment.session.events import EventLog
from experiment.session.inputs import InputReader
from experiment.session.interfaces import Clock, Display, Screen


class Frame:
    """The window side of a screen: ``flip()``, ``message(text)``; ``keys()`` polls and logs."""

    def __init__(
        self, display: Display, screen: Screen, reader: InputReader, events: EventLog, clock: Clock
    ):
        self.display = display
        self.screen = screen
        self.reader = reader
        self.events = events
        self.clock = clock

    def flip(self) -> float:
        """Show what was drawn; returns the flip time on the session clock."""
        return self.display.flip()

    def message(self, text: str, hint: str | None = None) -> float:
        """Draw a text screen and flip; returns the flip time."""
        self.screen.message(text, hint)
        return self.display.flip()

    def keys(self) -> tuple[str, ...]:
        """The keys pressed since the last poll, each logged as a ``key`` event."""
        keys, _ = self.reader.poll_keys()
        for k in keys:
            self.events.emit("key", k)
        return keys
