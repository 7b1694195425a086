"""The curve editor: one emotion's Bézier curve with draggable control points.

Press near a control point and drag it (the designer keeps the curve valid);
double-click elsewhere to add a point there; right-click an inner point to
remove it. The live activation N of the emotion shows as a vertical line with
its target T.
"""

from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPointF, QSize, Qt
from PyQt6.QtGui import QColor, QMouseEvent, QPainter, QPaintEvent, QPen
from PyQt6.QtWidgets import QWidget

from experiment.designer.curve_edit import nearest_point
from experiment.designer.qt.painting import (
    COMPARE,
    MUTED,
    UnitBox,
    colour,
    frame,
    plot_area,
    polyline,
)
from experiment.designer.session import Designer
from experiment.model.curves import BezierCurve
from experiment.model.pad import EMOTIONS

GRAB_PX = 12.0
SAMPLES = np.linspace(0.0, 1.0, 121)
SAMPLES.setflags(write=False)


def sampled(curve: BezierCurve) -> np.ndarray:
    """``curve`` at :data:`SAMPLES`, as drawn."""
    return np.asarray(curve(SAMPLES), dtype=np.float64)


class CurveEditor(QWidget):
    """Draws and edits ``designer``'s curve for :attr:`emotion`."""

    def __init__(self, designer: Designer, parent: QWidget | None = None):
        super().__init__(parent)
        self.designer = designer
        self.emotion = EMOTIONS[4]
        self.live_n: float | None = None
        self._dragging = False
        self.setMinimumSize(220, 200)
        self.setMouseTracking(False)

    def sizeHint(self) -> QSize:
        return QSize(320, 260)

    def box(self) -> UnitBox:
        return UnitBox(plot_area(self.width(), self.height()))

    def set_emotion(self, emotion: str) -> None:
        self.emotion = emotion
        self.update()

    def point_px(self, index: int) -> QPointF:
        """Where control point ``index`` is drawn (tests press there)."""
        x, y = self.designer.points(self.emotion)[index]
        return self.box().to_px(x, y)

    # -- drawing -----------------------------------------------------------
    def paintEvent(self, event: QPaintEvent | None) -> None:
        p = QPainter(self)
        p.setRenderHint(QPainter.RenderHint.Antialiasing)
        box = self.box()
        frame(p, box, "activation N", "target T = B(N)")
        polyline(p, box, [0, 1], [0, 1], QPen(MUTED, 1, Qt.PenStyle.DotLine))
        i = EMOTIONS.index(self.emotion)
        other = self.designer.compare_profile
        if other is not None:
            curve = other.emotions[self.emotion].curve
            polyline(p, box, SAMPLES, sampled(curve), QPen(COMPARE, 1.5, Qt.PenStyle.DashLine))
        curve = self.designer.profile.emotions[self.emotion].curve
        pts = self.designer.points(self.emotion)
        polyline(
            p,
            box,
            [x for x, _ in pts],
            [y for _, y in pts],
            QPen(QColor(255, 255, 255, 90), 1, Qt.PenStyle.DashLine),
        )
        polyline(p, box, SAMPLES, sampled(curve), QPen(colour(i), 2.5))
        if self.live_n is not None:
            n = float(self.live_n)
            polyline(p, box, [n, n], [0, float(curve(n))], QPen(QColor("#ffffff"), 1))
        p.setPen(QPen(QColor("#ffffff"), 1.5))
        for k, (x, y) in enumerate(pts):
            end = k in (0, len(pts) - 1)
            p.setBrush(QColor("#ffffff") if end else colour(i))
            p.drawEllipse(box.to_px(x, y), 5.0, 5.0)
        p.end()

    # -- gestures -------------------------------------------------------------
    def _near(self, pos: QPointF) -> int | None:
        box = self.box()
        pts = [box.to_px(x, y) for x, y in self.designer.points(self.emotion)]
        return nearest_point([(q.x(), q.y()) for q in pts], pos.x(), pos.y(), GRAB_PX)

    def mousePressEvent(self, event: QMouseEvent | None) -> None:
        if event is None:
            return
        index = self._near(event.position())
        if index is None:
            return
        if event.button() == Qt.MouseButton.RightButton:
            if 0 < index < len(self.designer.points(self.emotion)) - 1:
                self.designer.remove_point(self.emotion, index)
            return
        self.designer.begin_drag(self.emotion, index)
        self._dragging = True

    def mouseMoveEvent(self, event: QMouseEvent | None) -> None:
        if self._dragging and event is not None:
            pos = event.position()
            self.designer.drag_to(*self.box().from_px(pos.x(), pos.y()))

    def mouseReleaseEvent(self, event: QMouseEvent | None) -> None:
        if self._dragging:
            self._dragging = False
            self.designer.end_drag()

    def mouseDoubleClickEvent(self, event: QMouseEvent | None) -> None:
        if event is None:
            return
        pos = event.position()
        if self._near(pos) is None:
            x, _ = self.box().from_px(pos.x(), pos.y())
            if 0.0 < x < 1.0:
                self.designer.insert_point(self.emotion, x)
