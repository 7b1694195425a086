"""The dental arch's tooth coordinate: real tooth widths from the midline back."""

from __future__ import annotations

import numpy as np
import pytest

from experiment.face.parts import (
    LOWER_TOOTH_WIDTHS,
    UPPER_TOOTH_WIDTHS,
    dental_arch,
    tooth_coordinate,
)


def test_tooth_coordinate_puts_the_gaps_at_the_cumulative_widths():
    # upper: central incisor 0.85 cm, lateral 0.65, canine 0.75 (the table's first three)
    arc = np.array([0.0, 0.425, 0.85, -0.85, 1.5, 2.25, -2.25])
    k = tooth_coordinate(arc, UPPER_TOOTH_WIDTHS)
    assert k == pytest.approx([0.0, 0.5, 1.0, -1.0, 2.0, 3.0, -3.0], abs=1e-12)


def test_tooth_coordinate_continues_past_the_last_molar():
    # lower widths sum to 5.3 cm; 1.05 cm (the last width) further is one more tooth
    total = sum(LOWER_TOOTH_WIDTHS)
    k = tooth_coordinate(np.array([total, total + 1.05]), LOWER_TOOTH_WIDTHS)
    assert k == pytest.approx([7.0, 8.0], abs=1e-12)


@pytest.mark.parametrize("upper", [True, False])
def test_arch_midline_is_a_gap_between_the_central_incisors(upper):
    arch = dental_arch(5.0, 1.0, 0.0, half_width=2.9, depth=2.3, upper=upper)
    front = arch.aux[:48]  # the front row, 48 columns (the default)
    x = arch.verts[:48, 0]
    # the coordinate is odd in x: the midline (x = 0) is tooth coordinate 0
    assert np.interp(0.0, x, front[:, 0]) == pytest.approx(0.0, abs=1e-9)
    assert front[:, 0] == pytest.approx(-front[::-1, 0], abs=1e-9)
