"""One line per stage of an analysis on stderr, with the time since the start."""

from __future__ import annotations

import sys
import time
from typing import TextIO


class Stages:
    """``stages("profile fits")`` prints ``padlab analyse: profile fits (12.3 s)`` when shown."""

    def __init__(self, show: bool, stream: TextIO | None = None) -> None:
        self.show = show
        self.stream = stream
        self.start = time.perf_counter()

    def __call__(self, stage: str) -> None:
        if self.show:
            print(
                f"padlab analyse: {stage} ({time.perf_counter() - self.start:.1f} s)",
                file=self.stream or sys.stderr,
                flush=True,
            )
