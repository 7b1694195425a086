"""Drag operations keep a profile curve valid (x-monotone, in [0, 1]^2, fixed end x)."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from experiment.designer.curve_edit import insert_point, move_point, nearest_point, remove_point
from experiment.model.curves import BezierCurve, control_point_problems

DEAD_ZONE = ((0.0, 0.0), (0.6, 0.0), (0.8, 0.1), (1.0, 1.0))


def test_inner_point_is_clamped_between_its_neighbours():
    # dragged past its right neighbour (x = 0.8): stops there; y above 1 stops at 1
    assert move_point(DEAD_ZONE, 1, 0.95, 1.4) == ((0, 0), (0.8, 1.0), (0.8, 0.1), (1, 1))


def test_end_points_keep_their_x():
    assert move_point(DEAD_ZONE, 0, 0.3, 0.25) == ((0.0, 0.25), *DEAD_ZONE[1:])
    assert move_point(DEAD_ZONE, 3, 0.2, -0.5) == (*DEAD_ZONE[:3], (1.0, 0.0))


def test_coordinates_are_rounded_to_a_thousandth():
    assert move_point(DEAD_ZONE, 2, 0.71234, 0.33349)[2] == (0.712, 0.333)


def test_bad_index_is_refused():
    with pytest.raises(IndexError, match="no control point 4"):
        move_point(DEAD_ZONE, 4, 0.5, 0.5)


@given(st.integers(0, 3), st.floats(-2, 3), st.floats(-2, 3))
def test_any_drag_gives_a_valid_curve(index, x, y):
    pts = move_point(DEAD_ZONE, index, x, y)
    assert control_point_problems(pts) == []
    BezierCurve(pts)  # constructs without ValueError


def test_insert_puts_the_point_on_the_curve_in_x_order():
    pts, index = insert_point(((0.0, 0.0), (1.0, 1.0)), 0.25)
    assert (pts, index) == (((0.0, 0.0), (0.25, 0.25), (1.0, 1.0)), 1)


def test_only_inner_points_can_be_removed():
    assert remove_point(DEAD_ZONE, 2) == (DEAD_ZONE[0], DEAD_ZONE[1], DEAD_ZONE[3])
    with pytest.raises(ValueError, match="only inner control points"):
        remove_point(DEAD_ZONE, 0)


def test_nearest_point_within_radius():
    assert nearest_point(DEAD_ZONE, 0.62, 0.01, 0.05) == 1
    assert nearest_point(DEAD_ZONE, 0.4, 0.5, 0.05) is None
