""":class:`Designer`: everything the design window can do, as plain Python.

The window's widgets call these methods and redraw from the answers; tests and
scripts call the same methods::

    d = Designer.open("neutral")
    d.drag_point("joy", 1, 0.2, 0.9)        # a whole drag (begin, moves, end) at once
    d.set_rate("joy", "inc", 0.8)
    d.copy_to_group("joy", "positive")
    d.undo(); d.redo()
    d.step((1, 1, 1), 1 / 60).c              # the live C through the real model
    d.save("profiles/my_profile.yaml")      # validated like padlab validate

Every change notifies :attr:`Designer.listeners` with a short topic (``"profile"``,
``"compare"``, ``"expression"``, ``"history"``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from experiment.designer import curve_edit
from experiment.designer.document import ProfileDocument
from experiment.designer.expression_edit import ExpressionEditor
from experiment.designer.history import History
from experiment.designer.live import LiveRig
from experiment.designer.rates import ApexTime, apex_time, clamp_rate
from experiment.face.expressions import ExpressionTable, load_tables
from experiment.model.plots import response_window, step_response
from experiment.model.profiles import Profile, resolve_profile_path
from experiment.model.step import StepResult

Listener = Callable[[str], None]


class Designer:
    """A profile being designed, its comparison profile, expression tables and live model."""

    def __init__(
        self, document: ProfileDocument, tables: dict[str, ExpressionTable], fps: float = 60.0
    ):
        self.document = document
        self.expressions = ExpressionEditor(tables)
        self.compare_document: ProfileDocument | None = None
        self.fps = float(fps)
        self.listeners: list[Listener] = []
        self.history = History(self._take, self._restore)
        self.rig = LiveRig(document.profile())
        self._drag: tuple[str, int] | None = None

    @classmethod
    def open(
        cls,
        profile: str | Path = "neutral",
        expressions: str | Path | None = None,
        fps: float = 60.0,
    ) -> Designer:
        """Start from a shipped profile (by name) or a file, and an expression folder."""
        doc = ProfileDocument.load(resolve_profile_path(profile))
        return cls(doc, load_tables(expressions), fps)

    # -- notifications and snapshots ---------------------------------------
    def _notify(self, topic: str) -> None:
        for listener in list(self.listeners):
            listener(topic)

    def _take(self) -> tuple:
        return self.document.snapshot(), self.expressions.snapshot()

    def _restore(self, snap: tuple) -> None:
        self.document.restore(snap[0])
        self.expressions.restore(snap[1])
        self._profile_changed()
        self._notify("expression")

    def _profile_changed(self) -> None:
        self.rig.set_profile(0, self.document.profile())
        self._notify("profile")

    # -- reading -------------------------------------------------------------
    @property
    def profile(self) -> Profile:
        return self.rig.models[0].profile

    @property
    def compare_profile(self) -> Profile | None:
        return self.rig.models[1].profile if len(self.rig.models) > 1 else None

    def points(self, emotion: str) -> tuple[tuple[float, float], ...]:
        return self.document.points(emotion)

    def rate(self, emotion: str, field: str) -> float:
        return self.document.rate(emotion, field)

    def apex(self, emotion: str, field: str) -> ApexTime:
        """Time to the apex of ``inc`` (rise) or ``dec`` (fall) at the display's rate."""
        return apex_time(self.rate(emotion, field), self.fps)

    def step_response(
        self, emotion: str, profile: Profile | None = None
    ) -> tuple[np.ndarray, np.ndarray, float]:
        """(times, C, hold): the corner pushed at t = 0, held ``hold`` s, released."""
        profile = profile or self.profile
        hold = response_window(profile)
        t, c = step_response(profile, emotion, hold, hold, rate=self.fps, corners=self.rig.corners)
        return t, c, hold

    # -- curve edits -----------------------------------------------------------
    def begin_drag(self, emotion: str, index: int) -> None:
        self.history.close()
        self._drag = (emotion, index)

    def drag_to(self, x: float, y: float) -> tuple[float, float]:
        """Move the dragged point towards (x, y); returns where it went (kept valid)."""
        if self._drag is None:
            raise RuntimeError("no drag in progress: call begin_drag first")
        emotion, index = self._drag
        pts = curve_edit.move_point(self.points(emotion), index, x, y)
        if pts != self.points(emotion):
            self.history.record(f"curve:{emotion}:{index}")
            self.document.set(emotion, "curve", pts)
            self._profile_changed()
        return pts[index]

    def end_drag(self) -> None:
        self._drag = None
        self.history.close()

    def drag_point(self, emotion: str, index: int, x: float, y: float) -> tuple[float, float]:
        """A whole drag of one control point to (x, y): one undo step."""
        self.begin_drag(emotion, index)
        try:
            return self.drag_to(x, y)
        finally:
            self.end_drag()

    def insert_point(self, emotion: str, x: float) -> int:
        self.history.close()
        self.history.record(f"insert:{emotion}")
        pts, index = curve_edit.insert_point(self.points(emotion), x)
        self.document.set(emotion, "curve", pts)
        self.history.close()
        self._profile_changed()
        return index

    def remove_point(self, emotion: str, index: int) -> None:
        pts = curve_edit.remove_point(self.points(emotion), index)
        self.history.close()
        self.history.record(f"remove:{emotion}")
        self.document.set(emotion, "curve", pts)
        self.history.close()
        self._profile_changed()

    # -- rates and groups --------------------------------------------------------
    def set_rate(self, emotion: str, field: str, value: float) -> float:
        """Set ``inc`` or ``dec`` (clamped to the format's range); slider moves merge."""
        if field not in ("inc", "dec"):
            raise KeyError(f"expected 'inc' or 'dec', found '{field}'")
        v = clamp_rate(value)
        if v != self.rate(emotion, field):
            self.history.record(f"rate:{emotion}:{field}")
            self.document.set(emotion, field, v)
            self._profile_changed()
        return v

    def copy_to_group(
        self, emotion: str, target: str, fields: Sequence[str] = ("inc", "dec", "curve")
    ) -> tuple[str, ...]:
        """Give a group (``negative``, ``positive`` or ``all``) this emotion's settings."""
        self.history.close()
        self.history.record(f"group:{target}")
        members = self.document.copy_to_group(emotion, target, fields)
        self.history.close()
        self._profile_changed()
        return members

    # -- files -------------------------------------------------------------------
    def load(self, profile: str | Path) -> None:
        """Start again from another profile (clears the history)."""
        self.document = ProfileDocument.load(resolve_profile_path(profile))
        self.history.clear()
        self._profile_changed()
        self._notify("history")

    def compare(self, profile: str | Path | None) -> None:
        """Show a second profile on the same input (None: stop comparing)."""
        if profile is None:
            self.compare_document = None
            self.rig.set_profile(1, None)
        else:
            self.compare_document = ProfileDocument.load(resolve_profile_path(profile))
            self.rig.set_profile(1, self.compare_document.profile())
        self._notify("compare")

    def save(self, path: str | Path | None = None) -> Path:
        """Save the profile YAML (validated; ``name`` follows the file name)."""
        out = self.document.save(path)
        self._profile_changed()
        return out

    # -- expression tables ---------------------------------------------------------
    def set_fap(
        self, emotion: str, fap_id: int, value: float, *, mirrored: bool = True
    ) -> dict[int, float]:
        key = f"fap:{emotion}:{fap_id}:{mirrored}"
        self.history.record(key)
        changed = self.expressions.set_fap(emotion, fap_id, value, mirrored=mirrored)
        self._notify("expression")
        return changed

    def save_expression(self, emotion: str, path: str | Path) -> Path:
        return self.expressions.save(emotion, path)

    # -- history and the live model -------------------------------------------------
    def undo(self) -> bool:
        done = self.history.undo()
        self._notify("history")
        return done

    def redo(self) -> bool:
        done = self.history.redo()
        self._notify("history")
        return done

    def step(self, m: Sequence[float], dt: float) -> StepResult:
        """One frame of the live model(s); returns profile A's N, T and C."""
        return self.rig.step(m, dt)[0]
