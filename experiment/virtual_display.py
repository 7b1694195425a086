"""A virtual X display (Xvfb) for machines without a screen: CI, servers, pilots over ssh.

``padlab run`` and ``padlab demo`` start one when there is no display
(Linux, neither ``DISPLAY`` nor ``WAYLAND_DISPLAY`` set), say so on the
terminal and record it in session.json (``virtual_display``). OpenGL then
runs in software (Mesa llvmpipe), without vsync.
"""

from __future__ import annotations

import os
import sys
from typing import Any


def has_display() -> bool:
    """Whether a window can be opened without a virtual display."""
    if not sys.platform.startswith("linux"):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


class virtual_display:  # noqa: N801 - used as a context, like open()
    """A context that starts Xvfb (pyvirtualdisplay) when there is no display."""

    def __init__(
        self, size: tuple[int, int], announce: str = "(no display: running in a virtual one)"
    ):
        self.size = (max(int(size[0]), 640), max(int(size[1]), 480))
        self.announce = announce
        self._display: Any = None  # a pyvirtualdisplay Display once started

    @property
    def started(self) -> bool:
        return self._display is not None

    def __enter__(self) -> virtual_display:
        if not has_display():
            from pyvirtualdisplay import Display

            self._display = Display(visible=False, size=self.size, color_depth=24)
            self._display.start()
            print(self.announce, flush=True)
        return self

    def __exit__(self, *exc: object) -> None:
        if self._display is not None:
            self._display.stop()
            os.environ.pop("DISPLAY", None)
