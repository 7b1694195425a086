"""Small QPainter helpers shared by the designer's plots."""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from PyQt6.QtCore import QPointF, QRectF, Qt
from PyQt6.QtGui import QColor, QPainter, QPainterPath, QPen

from experiment.model.plots import COLOURS

PANEL = QColor("#20242b")
GRID = QColor("#3a404a")
TEXT = QColor("#d8dde6")
MUTED = QColor("#8a93a3")
COMPARE = QColor("#9aa4b5")


def colour(index: int) -> QColor:
    """The emotion's colour, as in ``padlab profiles show --plot``."""
    return QColor(COLOURS[index])


class UnitBox:
    """Maps data coordinates ``[x0, x1] x [y0, y1]`` into a widget rectangle (y up)."""

    def __init__(
        self,
        rect: QRectF,
        x_range: tuple[float, float] = (0.0, 1.0),
        y_range: tuple[float, float] = (0.0, 1.0),
    ):
        self.rect = rect
        self.x0, self.x1 = x_range
        self.y0, self.y1 = y_range

    def to_px(self, x: float, y: float) -> QPointF:
        r = self.rect
        u = (x - self.x0) / (self.x1 - self.x0)
        v = (y - self.y0) / (self.y1 - self.y0)
        return QPointF(r.left() + u * r.width(), r.bottom() - v * r.height())

    def from_px(self, px: float, py: float) -> tuple[float, float]:
        r = self.rect
        u = (px - r.left()) / r.width()
        v = (r.bottom() - py) / r.height()
        return self.x0 + u * (self.x1 - self.x0), self.y0 + v * (self.y1 - self.y0)


def plot_area(width: int, height: int, left: int = 34, bottom: int = 22, pad: int = 8) -> QRectF:
    return QRectF(left, pad, max(width - left - pad, 10), max(height - bottom - pad, 10))


def frame(
    p: QPainter,
    box: UnitBox,
    xlabel: str,
    ylabel: str,
    ticks: Sequence[float] = (0.0, 0.5, 1.0),
    xticks: Sequence[float] | None = None,
) -> None:
    """Background, grid lines, tick labels and axis names."""
    p.fillRect(box.rect, PANEL)
    p.setPen(QPen(GRID, 1))
    for t in ticks:
        a, b = box.to_px(box.x0, t), box.to_px(box.x1, t)
        p.drawLine(a, b)
    for t in xticks if xticks is not None else ticks:
        p.drawLine(box.to_px(t, box.y0), box.to_px(t, box.y1))
    p.setPen(MUTED)
    font = p.font()
    font.setPointSizeF(7.5)
    p.setFont(font)
    for t in ticks:
        pt = box.to_px(box.x0, t)
        p.drawText(
            QRectF(0, pt.y() - 7, box.rect.left() - 4, 14),
            Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter,
            f"{t:g}",
        )
    for t in xticks if xticks is not None else ticks:
        pt = box.to_px(t, box.y0)
        p.drawText(
            QRectF(pt.x() - 20, box.rect.bottom() + 2, 40, 12),
            Qt.AlignmentFlag.AlignCenter,
            f"{t:g}",
        )
    r = box.rect
    p.drawText(
        QRectF(r.right() - 160, r.bottom() - 16, 156, 14), Qt.AlignmentFlag.AlignRight, xlabel
    )
    p.drawText(QRectF(r.left() + 4, r.top() + 2, 200, 14), Qt.AlignmentFlag.AlignLeft, ylabel)


def polyline(
    p: QPainter, box: UnitBox, xs: Iterable[float], ys: Iterable[float], pen: QPen
) -> None:
    path = QPainterPath()
    for k, (x, y) in enumerate(zip(xs, ys, strict=True)):
        pt = box.to_px(float(x), float(y))
        if k == 0:
            path.moveTo(pt)
        else:
            path.lineTo(pt)
    p.setPen(pen)
    p.setBrush(Qt.BrushStyle.NoBrush)
    p.drawPath(path)
