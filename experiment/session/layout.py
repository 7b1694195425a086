"""Where things go on screen, in PsychoPy ``height`` units (y in [-0.5, 0.5]).

Pure geometry shared by the PsychoPy screen (drawing) and the question logic
(mouse hit tests), so both agree and the geometry is testable without a window.
"""

from __future__ import annotations

from dataclasses import dataclass

PROMPT_Y = 0.36
HINT_Y = -0.45
CONFIRM_POS = (0.0, -0.36)
CONFIRM_SIZE = (0.24, 0.07)
SCALE_Y = 0.0
GATE_SCALE = 0.3  # a stick deflection of 1 is drawn 0.3 height units from the centre


@dataclass(frozen=True)
class Layout:
    """Geometry for a window of aspect ratio ``aspect`` (width / height)."""

    aspect: float = 4 / 3

    def option_positions(self, n: int) -> list[tuple[float, float]]:
        """Centres of ``n`` choice options, top to bottom."""
        spacing = min(0.085, 0.55 / max(n, 1))
        top = 0.22 if n > 1 else 0.0
        return [(0.0, top - i * spacing) for i in range(n)]

    def option_size(self, n: int) -> tuple[float, float]:
        return (min(0.7, self.aspect * 0.8), min(0.075, 0.5 / max(n, 1)))

    def option_at(self, pos: tuple[float, float], n: int) -> int | None:
        """The option under ``pos``, or None."""
        w, h = self.option_size(n)
        for i, (x, y) in enumerate(self.option_positions(n)):
            if abs(pos[0] - x) <= w / 2 and abs(pos[1] - y) <= h / 2:
                return i
        return None

    @property
    def scale_half_width(self) -> float:
        return min(self.aspect * 0.4, 0.55)

    def scale_x(self, fraction: float) -> float:
        """x of a point at ``fraction`` (0..1) along the scale."""
        return -self.scale_half_width + 2 * self.scale_half_width * fraction

    def scale_fraction_at(self, pos: tuple[float, float]) -> float | None:
        """Fraction along the scale under ``pos`` (None when off the scale)."""
        w = self.scale_half_width
        if abs(pos[1] - SCALE_Y) > 0.06 or abs(pos[0]) > w + 0.02:
            return None
        return min(1.0, max(0.0, (pos[0] + w) / (2 * w)))

    def on_confirm(self, pos: tuple[float, float]) -> bool:
        return (
            abs(pos[0] - CONFIRM_POS[0]) <= CONFIRM_SIZE[0] / 2
            and abs(pos[1] - CONFIRM_POS[1]) <= CONFIRM_SIZE[1] / 2
        )
