"""Act: N_i = clamp(max(0, M . A_i) / |A_i|^2, 0, 1) (docs/profiles.md, "From stick to face")."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from experiment.files.errors import InputError
from experiment.model.pad import EMOTIONS, activation, load_corners

CORNERS = load_corners()
coord = st.floats(-1.5, 1.5, allow_nan=False)
point = st.tuples(coord, coord, coord)


def test_canonical_order_and_signs():
    assert EMOTIONS == (
        "fear",
        "distress",
        "anger",
        "reproach",
        "joy",
        "relief",
        "satisfaction",
        "admiration",
    )
    # the corner table of docs/profiles.md ("The PAD corners"), row by row.
    expected = [
        [-1, 1, -1],
        [-1, -1, -1],
        [-1, 1, 1],
        [-1, -1, 1],
        [1, 1, 1],
        [1, -1, 1],
        [1, -1, -1],
        [1, 1, -1],
    ]
    assert CORNERS.vectors.tolist() == expected


@given(point)
def test_activation_in_unit_range(m):
    n = activation(m, CORNERS)
    assert n.shape == (8,)
    assert np.all((n >= 0) & (n <= 1))


@pytest.mark.parametrize("i", range(8))
def test_one_at_own_corner_zero_at_opposite(i):
    corner = CORNERS.vectors[i]
    n = activation(corner, CORNERS)
    assert n[i] == 1.0
    assert activation(-corner, CORNERS)[i] == 0.0


@given(point, st.integers(0, 7))
def test_zero_on_opposite_half_space(m, i):
    a = CORNERS.vectors[i]
    m = np.clip(m, -1, 1)
    if m @ a <= 0:
        assert activation(m, CORNERS)[i] == 0.0


def test_neutral_is_all_zero_and_outside_is_clamped():
    assert activation([0, 0, 0], CORNERS).tolist() == [0.0] * 8
    assert np.array_equal(activation([5, 5, 5], CORNERS), activation([1, 1, 1], CORNERS))
    # At the joy corner (1,1,1), anger (-1,1,1) has M.A = 1, |A|^2 = 3: N = 1/3.
    assert activation([1, 1, 1], CORNERS)[EMOTIONS.index("anger")] == pytest.approx(1 / 3)


def test_corner_file_errors(tmp_path):
    bad = tmp_path / "corners.yaml"
    bad.write_text("emotions:\n  fear: [-1, 1, -1]\n  joyy: [1, 1, 1]\n  anger: [0, 0, 0]\n")
    with pytest.raises(InputError) as err:
        load_corners(bad)
    text = str(err.value)
    assert f"{bad}:3:3: emotions.joyy: unknown key 'joyy' (did you mean 'joy'?)" in text
    assert "emotions.anger: expected a non-zero vector" in text
    assert "missing required key 'distress'" in text
