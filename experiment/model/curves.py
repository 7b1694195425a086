"""Bézier profile curves ``B: [0, 1] -> [0, 1]`` of any degree >= 1.

Control points ``(x_k, y_k)`` lie in ``[0, 1]^2`` with ``x_0 = 0``, ``x_n = 1``
and ``x`` non-decreasing. Then ``x(t)`` is strictly increasing (its derivative
is a Bernstein sum of non-negative differences, not all zero), so ``B`` is a
function of ``x``: ``B(N) = y(t*)`` where ``x(t*) = N``. ``t*`` is found by
Newton's method safeguarded by bisection, to full double precision, on the
x polynomial in power form (Horner's rule: no scratch memory in the kernel);
y(t) is evaluated in Bernstein form, exact at the ends and never negative.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from math import comb

import numba
import numpy as np

LINEAR: tuple[tuple[float, float], ...] = ((0.0, 0.0), (1.0, 1.0))


def control_point_problems(points: Sequence[Sequence[float]]) -> list[tuple[int | None, str]]:
    """Problems with a control polygon as ``(index or None, message)`` pairs."""
    problems: list[tuple[int | None, str]] = []
    if len(points) < 2:
        return [(None, f"expected at least 2 control points (degree >= 1), found {len(points)}")]
    for i, (x, y) in enumerate(points):
        if not (0.0 <= x <= 1.0 and 0.0 <= y <= 1.0):
            problems.append((i, f"expected a point in [0, 1]^2, found [{x:g}, {y:g}]"))
    if points[0][0] != 0.0:
        problems.append((0, f"the first control point must have x = 0, found x = {points[0][0]:g}"))
    if points[-1][0] != 1.0:
        problems.append(
            (
                len(points) - 1,
                f"the last control point must have x = 1, found x = {points[-1][0]:g}",
            )
        )
    for i in range(1, len(points)):
        if points[i][0] < points[i - 1][0]:
            problems.append(
                (
                    i,
                    f"x must not decrease along the curve: x = {points[i][0]:g} "
                    f"after x = {points[i - 1][0]:g} (the curve would not be a "
                    "function of N)",
                )
            )
    return problems


def power_coefficients(bernstein: Sequence[float] | np.ndarray) -> np.ndarray:
    """Power-basis coefficients ``a_j`` of a Bézier polynomial (``sum a_j t^j``).

    ``a_j = C(n, j) * sum_{k<=j} (-1)^(j-k) C(j, k) b_k``; evaluated by Horner's
    rule this needs no scratch memory, which keeps the frame-loop kernel fast.
    """
    b = np.asarray(bernstein, dtype=np.float64)
    n = len(b) - 1
    a = np.zeros(n + 1)
    for j in range(n + 1):
        a[j] = comb(n, j) * sum((-1) ** (j - k) * comb(j, k) * b[k] for k in range(j + 1))
    return a


@numba.njit(cache=True, nogil=True)
def bernstein(coef: np.ndarray, deg: int, t: float) -> float:
    """A Bézier polynomial in Bernstein form at ``t`` without scratch memory.

    The nested scheme of Volk & Schumaker: exact at both ends (``coef[0]`` at
    t = 0, ``coef[deg]`` at t = 1) and never negative for non-negative
    coefficients, unlike the power form.
    """
    s = 1.0 - t
    power = 1.0
    binom = 1.0
    acc = coef[0] * s
    for i in range(1, deg):
        power *= t
        binom = binom * (deg - i + 1) / i
        acc = (acc + power * binom * coef[i]) * s
    return acc + power * t * coef[deg]


@numba.njit(cache=True, nogil=True)
def _x_and_slope(ax: np.ndarray, deg: int, t: float) -> tuple[float, float]:
    """x(t) and x'(t) together by Horner's rule."""
    val = ax[deg]
    der = 0.0
    for j in range(deg - 1, -1, -1):
        der = der * t + val
        val = val * t + ax[j]
    return val, der


@numba.njit(cache=True, nogil=True)
def solve_t(ax: np.ndarray, deg: int, n: float) -> float:
    """The parameter ``t`` in [0, 1] with ``x(t) = n`` (``n`` clamped to [0, 1]).

    Newton's method from ``t = n``, kept inside a shrinking bisection bracket;
    stops when the step or the bracket is below 1e-16 (full double precision).
    """
    if n <= 0.0:
        return 0.0
    if n >= 1.0:
        return 1.0
    lo, hi, t = 0.0, 1.0, n
    for _ in range(200):
        x, slope = _x_and_slope(ax, deg, t)
        f = x - n
        if f == 0.0:
            return t
        if f > 0.0:
            hi = t
        else:
            lo = t
        cand = t - f / slope if slope > 0.0 else -1.0
        if not (lo < cand < hi):
            cand = 0.5 * (lo + hi)
        if abs(cand - t) <= 1e-16 or hi - lo <= 1e-16:
            return cand
        t = cand
    return t


@numba.njit(cache=True, nogil=True)
def evaluate(ax: np.ndarray, ys: np.ndarray, deg: int, n: float) -> float:
    """``B(n)``: x(t) = n solved in power form, y(t) from the control points' ys."""
    return min(max(bernstein(ys, deg, solve_t(ax, deg, n)), 0.0), 1.0)


@dataclass(frozen=True)
class BezierCurve:
    """A validated profile curve; call it with N (a float or an array) to get T."""

    points: tuple[tuple[float, float], ...] = LINEAR

    def __post_init__(self) -> None:
        pts = tuple((float(x), float(y)) for x, y in self.points)
        problems = control_point_problems(pts)
        if problems:
            raise ValueError(
                "; ".join(msg if i is None else f"point {i}: {msg}" for i, msg in problems)
            )
        object.__setattr__(self, "points", pts)

    @property
    def degree(self) -> int:
        return len(self.points) - 1

    @property
    def xs(self) -> np.ndarray:
        return np.array([p[0] for p in self.points])

    @property
    def ys(self) -> np.ndarray:
        return np.array([p[1] for p in self.points])

    @property
    def power_x(self) -> np.ndarray:
        """Power-basis coefficients of x(t)."""
        return power_coefficients(self.xs)

    @property
    def apex(self) -> float:
        """``B(1)``, the largest target this curve gives (the last point's y)."""
        return self.points[-1][1]

    def __call__(self, n: float | np.ndarray) -> float | np.ndarray:
        ax, ys, deg = self.power_x, self.ys, self.degree
        if np.ndim(n) == 0:
            return float(evaluate(ax, ys, deg, float(n)))
        flat = np.asarray(n, dtype=np.float64).ravel()
        out = np.array([evaluate(ax, ys, deg, v) for v in flat])
        return out.reshape(np.shape(n))
