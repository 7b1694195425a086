"""Undo/redo as a stack of snapshots.

:meth:`History.record` is called *before* each change with a key naming what
changes (``"curve:joy:2"`` for a drag of joy's point 2). Consecutive records with
the same key merge into one undo step, so a whole drag or slider move undoes at
once; :meth:`History.close` ends such a gesture.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any


class History:
    """Undo and redo stacks of opaque snapshots taken and restored by two callables."""

    def __init__(self, take: Callable[[], Any], restore: Callable[[Any], None], limit: int = 200):
        self._take = take
        self._restore = restore
        self._limit = limit
        self._undo: list[Any] = []
        self._redo: list[Any] = []
        self._open: str | None = None

    @property
    def can_undo(self) -> bool:
        return bool(self._undo)

    @property
    def can_redo(self) -> bool:
        return bool(self._redo)

    def record(self, key: str) -> None:
        """Snapshot the state before a change named ``key`` (merged with an open gesture)."""
        if key == self._open:
            return
        self._undo.append(self._take())
        del self._undo[: -self._limit]
        self._redo.clear()
        self._open = key

    def close(self) -> None:
        """End the current gesture: the next change starts a new undo step."""
        self._open = None

    def undo(self) -> bool:
        """Back one step; False when there is nothing to undo."""
        if not self._undo:
            return False
        self._redo.append(self._take())
        self._restore(self._undo.pop())
        self._open = None
        return True

    def redo(self) -> bool:
        """Forward one step; False when there is nothing to redo."""
        if not self._redo:
            return False
        self._undo.append(self._take())
        self._restore(self._redo.pop())
        self._open = None
        return True

    def clear(self) -> None:
        self._undo.clear()
        self._redo.clear()
        self._open = None
