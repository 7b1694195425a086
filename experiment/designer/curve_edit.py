"""Edits of a curve's control points that keep it a valid profile curve.

A profile curve (see :mod:`experiment.model.curves`) has every point in
``[0, 1]^2``, ``x = 0`` first, ``x = 1`` last and ``x`` never decreasing. Every
function here takes a valid point tuple and returns a valid one: a dragged
point is clamped between its neighbours' ``x`` and into ``[0, 1]``, the end
points keep their ``x``.
"""

from __future__ import annotations

from collections.abc import Sequence

from experiment.model.curves import BezierCurve

Points = tuple[tuple[float, float], ...]

#: Decimals kept for a dragged coordinate (1/1000 of the unit square).
DECIMALS = 3


def _clamp(v: float, lo: float, hi: float) -> float:
    return lo if v < lo else (hi if v > hi else v)


def move_point(points: Sequence[Sequence[float]], index: int, x: float, y: float) -> Points:
    """``points`` with point ``index`` moved as close to ``(x, y)`` as the rules allow."""
    pts = [(float(px), float(py)) for px, py in points]
    if not 0 <= index < len(pts):
        raise IndexError(f"no control point {index}; the curve has {len(pts)}")
    last = len(pts) - 1
    if index == 0:
        nx = 0.0
    elif index == last:
        nx = 1.0
    else:
        nx = _clamp(round(float(x), DECIMALS), pts[index - 1][0], pts[index + 1][0])
    ny = _clamp(round(float(y), DECIMALS), 0.0, 1.0)
    pts[index] = (nx, ny)
    return tuple(pts)


def insert_point(points: Sequence[Sequence[float]], x: float) -> tuple[Points, int]:
    """A new inner control point at ``x`` (on the current curve's value); returns its index."""
    pts = [(float(px), float(py)) for px, py in points]
    x = _clamp(round(float(x), DECIMALS), 0.0, 1.0)
    y = round(float(BezierCurve(tuple(pts))(x)), DECIMALS)
    index = next((i for i, (px, _) in enumerate(pts) if px > x), len(pts) - 1)
    index = max(index, 1)
    pts.insert(index, (x, y))
    return tuple(pts), index


def remove_point(points: Sequence[Sequence[float]], index: int) -> Points:
    """``points`` without inner point ``index`` (the end points stay)."""
    pts = [(float(px), float(py)) for px, py in points]
    if not 0 < index < len(pts) - 1:
        raise ValueError(
            f"only inner control points can be removed (1..{len(pts) - 2}), found {index}"
        )
    del pts[index]
    return tuple(pts)


def nearest_point(
    points: Sequence[Sequence[float]], x: float, y: float, radius: float
) -> int | None:
    """The index of the control point nearest ``(x, y)`` within ``radius``, else None."""
    best, best_d2 = None, radius * radius
    for i, (px, py) in enumerate(points):
        d2 = (px - x) ** 2 + (py - y) ** 2
        if d2 <= best_d2:
            best, best_d2 = i, d2
    return best
