"""Bézier profile curves as functions of N (solve x(t) = N, then y(t))."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from experiment.model.curves import BezierCurve


def de_casteljau(coef, t):
    pts = list(coef)
    while len(pts) > 1:
        pts = [(1 - t) * a + t * b for a, b in zip(pts, pts[1:], strict=False)]
    return pts[0]


def bisection_reference(points, n):
    """Reference: bisect x(t) = n on t to a bracket of 1e-16, de Casteljau in Bernstein form."""
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    if n <= 0.0 or n >= 1.0:  # x(0) = 0 and x(1) = 1 by construction
        return ys[0] if n <= 0.0 else ys[-1]
    lo, hi = 0.0, 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if de_casteljau(xs, mid) < n:
            lo = mid
        else:
            hi = mid
    return de_casteljau(ys, 0.5 * (lo + hi))


@st.composite
def curves(draw, max_degree=6):
    deg = draw(st.integers(1, max_degree))
    inner = sorted(draw(st.lists(st.floats(0, 1), min_size=deg - 1, max_size=deg - 1)))
    xs = [0.0, *inner, 1.0]
    ys = draw(st.lists(st.floats(0, 1), min_size=deg + 1, max_size=deg + 1))
    return tuple(zip(xs, ys, strict=True))


# Within 1e-6 of an end where several x control points coincide, x'(t) -> 0 and
# y is ill-conditioned in N (an x rounding error of 1e-16 moves t by 1e-16 / x'(t)):
# no double-precision method reaches 1e-9 there. Away from the ends x'(t) is at
# least B_{k,n-1}(t) for the largest control-point step (which is >= 1/n), so the
# solve is well-conditioned; the ends themselves are exact.
well_conditioned_n = st.one_of(st.floats(1e-6, 1 - 1e-6), st.sampled_from([0.0, 1.0]))


@settings(max_examples=300, deadline=None)
@given(curves(), well_conditioned_n)
def test_matches_bisection_reference(points, n):
    curve = BezierCurve(points)
    assert abs(curve(n) - bisection_reference(points, n)) <= 1e-9


@given(curves(), st.floats(0, 1))
def test_values_stay_in_unit_interval(points, n):
    assert -1e-12 <= BezierCurve(points)(n) <= 1 + 1e-12


@given(st.lists(st.floats(0, 1), min_size=0, max_size=5), st.floats(0, 1))
def test_collinear_diagonal_points_give_identity(inner, n):
    # Points on the diagonal y = x with non-decreasing x: x(t) = y(t) for every t,
    # so B(N) = N whatever the parameterisation.
    xs = [0.0, *sorted(inner), 1.0]
    curve = BezierCurve(tuple((x, x) for x in xs))
    assert curve(n) == pytest.approx(n, abs=1e-12)


@given(curves())
def test_endpoints(points):
    curve = BezierCurve(points)
    assert curve(0.0) == pytest.approx(points[0][1], abs=1e-15)
    assert curve(1.0) == pytest.approx(points[-1][1], abs=1e-15)
    assert curve(-0.5) == curve(0.0) and curve(1.5) == curve(1.0)


@given(curves(), st.floats(0, 1), st.floats(0, 1))
def test_monotone_when_y_is_monotone(points, a, b):
    ys = sorted(p[1] for p in points)
    curve = BezierCurve(tuple((p[0], y) for p, y in zip(points, ys, strict=True)))
    lo, hi = min(a, b), max(a, b)
    # Non-decreasing Bernstein coefficients give a non-decreasing y(t); x(t) is increasing.
    assert curve(lo) <= curve(hi) + 1e-12


def test_known_value():
    # x = t^2 (points 0, 0, 1), y = 2t - t^2 (points 0, 1, 1): x = 0.25 -> t = 0.5 -> y = 0.75.
    assert BezierCurve(((0, 0), (0, 1), (1, 1)))(0.25) == pytest.approx(0.75, abs=1e-15)
    # Linear: identity.
    assert BezierCurve()(0.3) == 0.3
    assert BezierCurve().apex == 1.0


def test_array_evaluation():
    curve = BezierCurve(((0, 0), (0.5, 1), (1, 0.5)))
    n = np.array([[0.0, 0.2], [0.7, 1.0]])
    out = curve(n)
    assert out.shape == (2, 2)
    assert out[1, 1] == 0.5 and math.isclose(out[0, 1], curve(0.2))


@pytest.mark.parametrize(
    "points, message",
    [
        (((0, 0),), "at least 2 control points"),
        (((0.1, 0), (1, 1)), "first control point must have x = 0"),
        (((0, 0), (0.9, 1)), "last control point must have x = 1"),
        (((0, 0), (0.6, 0.2), (0.4, 0.8), (1, 1)), "x must not decrease"),
        (((0, 0), (0.5, 1.2), (1, 1)), r"expected a point in \[0, 1\]\^2"),
    ],
)
def test_rejects_invalid_control_points(points, message):
    with pytest.raises(ValueError, match=message):
        BezierCurve(points)
