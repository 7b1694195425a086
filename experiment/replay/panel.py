"""The side panel of a replay: the PAD point in its cube, the eight C bars, a timeline.

Drawn with Pillow: the static parts (titles, cube, bar labels and tracks) once,
the moving parts (point, bars, N ticks, clock) on a copy for every frame.
"""

from __future__ import annotations

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from experiment.fonts import text_font
from experiment.model.pad import EMOTIONS

BACKGROUND = (28, 29, 33)
INK = (225, 225, 230)
DIM = (95, 97, 105)
TRACK = (52, 54, 60)
#: Bar colours in EMOTIONS order (negative valence warm/dark, positive light/cool).
COLOURS = (
    (148, 103, 189),
    (140, 86, 75),
    (214, 39, 40),
    (255, 127, 14),
    (255, 210, 50),
    (23, 190, 207),
    (44, 160, 44),
    (31, 119, 180),
)
#: Screen directions of the P, A and D axes (oblique projection; y grows downwards).
AXIS_DIRS = np.array([[1.0, 0.0], [0.0, -1.0], [0.45, -0.32]])
AXIS_DIRS.setflags(write=False)


def _font(size: float) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    """DejaVu Sans (every Latin-1 / Latin Extended glyph), else Pillow's default font."""
    px = max(8, round(size))
    path = text_font()
    if path is not None:
        return ImageFont.truetype(str(path), px)
    return ImageFont.load_default(size=px)


class Panel:
    """A panel ``height`` pixels high (width 0.8 x height, even) for one trial."""

    def __init__(self, height: int, title: str, subtitle: str, duration: float):
        self.h = int(height)
        self.w = 2 * round(0.4 * self.h)
        self.duration = max(duration, 1e-9)
        self._small = _font(0.036 * self.h)
        s = min(0.8 * self.w / (2 * 1.45), 0.32 * self.h / (2 * 1.32))
        self._scale = s
        self._centre = np.array([0.5 * self.w, 0.14 * self.h + 1.32 * s])
        self._bar_top = 0.575 * self.h
        self._row = 0.039 * self.h
        self._x0, self._x1 = 0.36 * self.w, 0.94 * self.w
        self._base = self._static(title, subtitle)

    def project(self, pad: np.ndarray) -> tuple[float, float]:
        """Pixel position of a PAD point."""
        x, y = self._centre + self._scale * (np.asarray(pad, dtype=float) @ AXIS_DIRS)
        return float(x), float(y)

    def _static(self, title: str, subtitle: str) -> Image.Image:
        img = Image.new("RGB", (self.w, self.h), BACKGROUND)
        draw = ImageDraw.Draw(img)
        pad = 0.04 * self.w
        draw.text((pad, 0.02 * self.h), title, fill=INK, font=_font(0.05 * self.h))
        draw.text((pad, 0.08 * self.h), subtitle, fill=DIM, font=self._small)
        corners = [np.array([p, a, d]) for p in (-1, 1) for a in (-1, 1) for d in (-1, 1)]
        for i, u in enumerate(corners):
            for v in corners[i + 1 :]:
                if np.abs(u - v).sum() == 2:  # an edge: the corners differ on one axis
                    draw.line([self.project(u), self.project(v)], fill=DIM, width=1)
        for axis, name in enumerate(("P", "A", "D")):
            end = np.zeros(3)
            end[axis] = 1.25
            draw.line([self.project(-end / 1.25), self.project(end / 1.25)], fill=TRACK)
            draw.text(self.project(end), f"{name}+", fill=INK, font=self._small, anchor="mm")
        for i, emotion in enumerate(EMOTIONS):
            y = self._bar_top + i * self._row
            draw.text((pad, y), emotion, fill=INK, font=self._small, anchor="lm")
            draw.rectangle(self._bar_box(y, 1.0), fill=TRACK)
        draw.text(
            (self._x1, self._bar_top + 8.1 * self._row),
            "bars: C    ticks: N",
            fill=DIM,
            font=self._small,
            anchor="rm",
        )
        return img

    def _bar_box(self, y: float, value: float) -> tuple[float, float, float, float]:
        half = 0.32 * self._row
        x1 = self._x0 + (self._x1 - self._x0) * float(np.clip(value, 0.0, 1.0))
        return (self._x0, y - half, max(self._x0, x1), y + half)

    def draw(self, pad: np.ndarray, n: np.ndarray, c: np.ndarray, elapsed: float) -> np.ndarray:
        """The panel for one frame as an (h, w, 3) uint8 array."""
        img = self._base.copy()
        draw = ImageDraw.Draw(img)
        self._draw_point(draw, np.asarray(pad, dtype=float))
        for i in range(len(EMOTIONS)):
            y = self._bar_top + i * self._row
            if c[i] > 0:
                draw.rectangle(self._bar_box(y, c[i]), fill=COLOURS[i])
            xn = self._bar_box(y, n[i])[2]
            draw.line([(xn, y - 0.45 * self._row), (xn, y + 0.45 * self._row)], fill=INK)
        self._draw_clock(draw, elapsed)
        return np.asarray(img)

    def _draw_point(self, draw: ImageDraw.ImageDraw, pad: np.ndarray) -> None:
        floor = pad.copy()
        floor[1] = -1.0
        fx, fy = self.project(floor)
        px, py = self.project(pad)
        r = 0.018 * self.h
        draw.ellipse((fx - r, fy - 0.4 * r, fx + r, fy + 0.4 * r), fill=TRACK)
        draw.line([(fx, fy), (px, py)], fill=DIM)
        draw.ellipse((px - r, py - r, px + r, py + r), fill=(250, 250, 250), outline=BACKGROUND)
        text = f"P {pad[0]:+.2f}   A {pad[1]:+.2f}   D {pad[2]:+.2f}"
        draw.text((0.5 * self.w, 0.505 * self.h), text, fill=INK, font=self._small, anchor="mm")

    def _draw_clock(self, draw: ImageDraw.ImageDraw, elapsed: float) -> None:
        y = 0.95 * self.h
        x0, x1 = 0.04 * self.w, 0.96 * self.w
        frac = float(np.clip(elapsed / self.duration, 0.0, 1.0))
        draw.rectangle((x0, y - 2, x1, y + 2), fill=TRACK)
        draw.rectangle((x0, y - 2, x0 + (x1 - x0) * frac, y + 2), fill=INK)
        text = f"{elapsed:6.2f} s / {self.duration:.2f} s"
        draw.text((0.04 * self.w, y - 0.03 * self.h), text, fill=DIM, font=self._small, anchor="lm")
