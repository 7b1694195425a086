"""Read-only views: the step response, the N/T/C bars and the PAD cube (also the mouse pad)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from PyQt6.QtCore import QPointF, QRectF, QSize, Qt
from PyQt6.QtGui import QColor, QMouseEvent, QPainter, QPaintEvent, QPen, QWheelEvent
from PyQt6.QtWidgets import QWidget

from experiment.designer.pointer import PointerSource
from experiment.designer.qt.painting import (
    COMPARE,
    GRID,
    MUTED,
    PANEL,
    TEXT,
    UnitBox,
    colour,
    frame,
    plot_area,
    polyline,
)
from experiment.designer.session import Designer
from experiment.model.pad import EMOTIONS

#: (times, C, hold) of a step response, as :meth:`Designer.step_response` gives it.
Response = tuple[np.ndarray, np.ndarray, float]


class StepPlot(QWidget):
    """C(t) of one emotion: its corner pushed at t = 0, held, released (and profile B's)."""

    def __init__(self, designer: Designer, parent: QWidget | None = None):
        super().__init__(parent)
        self.designer = designer
        self.emotion = EMOTIONS[4]
        self._cache: tuple[Response, Response | None] | None = None
        self.setMinimumSize(220, 130)

    def sizeHint(self) -> QSize:
        return QSize(320, 160)

    def set_emotion(self, emotion: str) -> None:
        self.emotion = emotion
        self.refresh()

    def _responses(self) -> tuple[Response, Response | None]:
        """Profile A's step response and profile B's (None without a comparison)."""
        a = self.designer.step_response(self.emotion)
        b = None
        if self.designer.compare_profile is not None:
            b = self.designer.step_response(self.emotion, self.designer.compare_profile)
        return a, b

    def refresh(self) -> None:
        """Recompute from the designer's current profile(s)."""
        self._cache = self._responses()
        self.update()

    def paintEvent(self, event: QPaintEvent | None) -> None:
        if self._cache is None:
            self._cache = self._responses()
        (t, c, hold), b = self._cache
        span = 2 * hold if b is None else 2 * max(hold, b[2])
        p = QPainter(self)
        p.setRenderHint(QPainter.RenderHint.Antialiasing)
        box = UnitBox(plot_area(self.width(), self.height()), (0.0, span), (0.0, 1.05))
        frame(
            p,
            box,
            "time (s)",
            "displayed C",
            ticks=(0.0, 0.5, 1.0),
            xticks=[round(x, 1) for x in np.linspace(0, span, 5)],
        )
        polyline(p, box, [hold, hold], [0, 1.05], QPen(MUTED, 1, Qt.PenStyle.DotLine))
        if b is not None:
            polyline(p, box, b[0], b[1], QPen(COMPARE, 1.5, Qt.PenStyle.DashLine))
        polyline(p, box, t, c, QPen(colour(EMOTIONS.index(self.emotion)), 2.2))
        p.end()


class BarsView(QWidget):
    """Live N (outline), T (thin) and C (filled) for the eight emotions."""

    def __init__(self, parent: QWidget | None = None):
        super().__init__(parent)
        self.n = self.t = self.c = np.zeros(8)
        self.c_compare: np.ndarray | None = None
        self.setMinimumSize(240, 120)

    def sizeHint(self) -> QSize:
        return QSize(320, 150)

    def set_values(
        self,
        n: np.ndarray,
        t: np.ndarray,
        c: np.ndarray,
        c_compare: np.ndarray | None = None,
    ) -> None:
        self.n, self.t, self.c = np.asarray(n), np.asarray(t), np.asarray(c)
        self.c_compare = None if c_compare is None else np.asarray(c_compare)
        self.update()

    def paintEvent(self, event: QPaintEvent | None) -> None:
        p = QPainter(self)
        p.setRenderHint(QPainter.RenderHint.Antialiasing)
        r = QRectF(4, 4, self.width() - 8, self.height() - 24)
        p.fillRect(r, PANEL)
        slot = r.width() / 8
        font = p.font()
        font.setPointSizeF(7.0)
        p.setFont(font)
        for i, e in enumerate(EMOTIONS):
            x0 = r.left() + i * slot + slot * 0.18
            w = slot * 0.64

            def bar(v: float, x: float, width: float) -> QRectF:
                h = max(0.0, min(1.0, float(v))) * (r.height() - 6)
                return QRectF(x, r.bottom() - 3 - h, width, h)

            p.setPen(Qt.PenStyle.NoPen)
            p.setBrush(colour(i))
            p.drawRect(bar(self.c[i], x0, w))
            p.setBrush(Qt.BrushStyle.NoBrush)
            p.setPen(QPen(TEXT, 1))
            p.drawRect(bar(self.n[i], x0, w))
            tb = bar(self.t[i], x0, w)
            p.setPen(QPen(QColor("#ffffff"), 2))
            p.drawLine(QPointF(tb.left(), tb.top()), QPointF(tb.right(), tb.top()))
            if self.c_compare is not None:
                p.setPen(QPen(COMPARE, 2, Qt.PenStyle.DashLine))
                cb = bar(self.c_compare[i], x0, w)
                p.drawLine(QPointF(cb.left(), cb.top()), QPointF(cb.right(), cb.top()))
            p.setPen(MUTED)
            p.drawText(
                QRectF(r.left() + i * slot, r.bottom() + 2, slot, 14),
                Qt.AlignmentFlag.AlignCenter,
                e[:5],
            )
        p.setPen(MUTED)
        p.drawText(
            QRectF(r.left() + 4, r.top() + 2, r.width(), 12),
            Qt.AlignmentFlag.AlignLeft,
            "C filled · T white line · N outline",
        )
        p.end()


class PadView(QWidget):
    """The PAD cube in an oblique view: the eight corners and the current point.

    With the mouse input, the pointer over this view drives pleasure (left-right)
    and arousal (down-up); the wheel drives dominance (drawn as depth).
    """

    DEPTH = (0.32, 0.22)  # screen offset of +1 dominance, in half-cube units

    def __init__(
        self,
        designer: Designer,
        pointer: PointerSource | None = None,
        parent: QWidget | None = None,
    ):
        super().__init__(parent)
        self.designer = designer
        self.pointer = pointer
        self.m = np.zeros(3)
        self.setMinimumSize(200, 180)
        self.setMouseTracking(pointer is not None)

    def sizeHint(self) -> QSize:
        return QSize(300, 240)

    TOP = 18  # pixels kept for the P, A, D readout

    def _scale(self) -> tuple[float, float, float]:
        h = self.height() - self.TOP
        s = min(self.width(), h) / (2 * (1 + self.DEPTH[0]) + 0.6)
        return self.width() / 2, self.TOP + h / 2, s

    def project(self, m: Sequence[float] | np.ndarray) -> QPointF:
        cx, cy, s = self._scale()
        dx, dy = self.DEPTH
        return QPointF(cx + s * (m[0] + dx * m[2]), cy - s * (m[1] + dy * m[2]))

    def to_pad(self, px: float, py: float) -> tuple[float, float]:
        """The (pleasure, arousal) under a pixel at the current dominance."""
        cx, cy, s = self._scale()
        dx, dy = self.DEPTH
        return (px - cx) / s - dx * self.m[2], (cy - py) / s - dy * self.m[2]

    def set_point(self, m: Sequence[float] | np.ndarray) -> None:
        self.m = np.asarray(m, dtype=np.float64)
        self.update()

    def paintEvent(self, event: QPaintEvent | None) -> None:
        p = QPainter(self)
        p.setRenderHint(QPainter.RenderHint.Antialiasing)
        p.fillRect(self.rect(), PANEL)
        corners = [np.array((x, y, z)) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
        p.setPen(QPen(GRID, 1.2))
        for a in corners:
            for b in corners:
                if np.sum(a != b) == 1 and tuple(a) < tuple(b):
                    p.drawLine(self.project(a), self.project(b))
        vectors = self.designer.rig.corners.vectors
        font = p.font()
        font.setPointSizeF(7.5)
        p.setFont(font)
        c = self.designer.rig.c(0)
        for i, e in enumerate(EMOTIONS):
            q = self.project(vectors[i])
            p.setPen(Qt.PenStyle.NoPen)
            p.setBrush(colour(i))
            p.drawEllipse(q, 4 + 6 * float(c[i]), 4 + 6 * float(c[i]))
            p.setPen(TEXT)
            p.drawText(
                QRectF(q.x() - 40, q.y() + (6 if vectors[i][1] < 0 else -20), 80, 14),
                Qt.AlignmentFlag.AlignCenter,
                e,
            )
        m = self.m
        p.setPen(QPen(MUTED, 1, Qt.PenStyle.DotLine))
        p.drawLine(self.project((m[0], m[1], -1)), self.project((m[0], m[1], 1)))
        p.setPen(QPen(QColor("#ffffff"), 2))
        p.setBrush(QColor("#ffd166"))
        p.drawEllipse(self.project(m), 6, 6)
        p.setPen(MUTED)
        p.drawText(
            QRectF(6, 4, self.width() - 12, 14),
            Qt.AlignmentFlag.AlignLeft,
            f"P {m[0]:+.2f}  A {m[1]:+.2f}  D {m[2]:+.2f}",
        )
        p.end()

    def mouseMoveEvent(self, event: QMouseEvent | None) -> None:
        if self.pointer is not None and event is not None:
            pos = event.position()
            self.pointer.move(*self.to_pad(pos.x(), pos.y()))

    def wheelEvent(self, event: QWheelEvent | None) -> None:
        if self.pointer is not None and event is not None:
            self.pointer.scroll(event.angleDelta().y() / 120.0)
