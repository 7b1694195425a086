"""Save one exploration frame of a running session as a PNG (for docs and the demo).

:class:`Screenshot` is an observer (it counts trials and frames) that also
wraps the display: when the chosen frame is next, the back buffer is read just
before that flip (reading the front buffer after a flip gives black frames on
some drivers, virtual displays among them).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from experiment.protocol.plan import PlannedTrial
from experiment.record import FrameRecord, SessionObserver


class Screenshot(SessionObserver):
    """Saves the first frame ``at_seconds`` into the trial at ``trial_position`` (0 = first)."""

    def __init__(self, display: Any, path: Path, trial_position: int = 0, at_seconds: float = 2.0):
        self.display = display
        self.path = Path(path)
        self.at_seconds = at_seconds
        self.trial_position = trial_position
        self._trials = -1
        self._start: float | None = None
        self._armed = False
        self.saved = False

    # the display side
    @property
    def period(self) -> float:
        return self.display.period

    @property
    def refresh(self) -> Any:
        return self.display.refresh

    @property
    def win(self) -> Any:
        return self.display.win

    def wait_for_frame(self) -> None:
        self.display.wait_for_frame()

    def flip(self) -> float:
        if self._armed and not self.saved:
            self.display.win.getMovieFrame(buffer="back")
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self.display.win.saveMovieFrames(str(self.path))
            self.saved = True
        return self.display.flip()

    def close(self) -> str | None:  # both the display's and the observer's close
        return f"screenshot: {self.path}" if self.saved else None

    # the observer side
    def trial_started(self, trial: PlannedTrial, profile_name: str) -> None:
        self._trials += 1
        self._start = None

    keeps_frames = False  # numbers only (experiment.record.keeps_frames)

    def frame(self, record: FrameRecord) -> None:
        if record.frame == 0:
            self._start = record.time
        due = self._start is not None and record.time - self._start >= self.at_seconds
        self._armed = self._trials == self.trial_position and due
