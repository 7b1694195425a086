"""Latin squares: every item once per position; Williams designs also balance carry-over."""

from __future__ import annotations

from collections import Counter

import pytest

from experiment.protocol.latin import balanced_latin_square, latin_square, williams_first_row


def _columns_balanced(rows, times: int) -> bool:
    n = len(rows[0])
    return all(Counter(r[p] for r in rows) == dict.fromkeys(range(n), times) for p in range(n))


def _pairs(rows) -> Counter:
    return Counter((r[k], r[k + 1]) for r in rows for k in range(len(r) - 1))


@pytest.mark.parametrize("n", range(1, 10))
def test_latin_square_each_item_once_in_each_position(n):
    rows = latin_square(n)
    assert len(rows) == n
    assert all(sorted(r) == list(range(n)) for r in rows)
    assert _columns_balanced(rows, 1)


def test_williams_first_row_follows_0_1_n_minus_1_2():
    # 0, 1, n-1, 2, n-2, 3 for n = 6 (Williams 1949)
    assert williams_first_row(6) == (0, 1, 5, 2, 4, 3)
    assert williams_first_row(5) == (0, 1, 4, 2, 3)


@pytest.mark.parametrize("n", [2, 4, 6, 8, 10])
def test_balanced_square_even_n_each_ordered_pair_once(n):
    rows = balanced_latin_square(n)
    assert len(rows) == n
    assert _columns_balanced(rows, 1)
    assert _pairs(rows) == {(a, b): 1 for a in range(n) for b in range(n) if a != b}


@pytest.mark.parametrize("n", [3, 5, 7, 9])
def test_balanced_square_odd_n_uses_two_squares_each_pair_twice(n):
    rows = balanced_latin_square(n)
    assert len(rows) == 2 * n
    assert all(sorted(r) == list(range(n)) for r in rows)
    assert _columns_balanced(rows, 2)
    assert _pairs(rows) == {(a, b): 2 for a in range(n) for b in range(n) if a != b}


def test_single_item_square():
    assert latin_square(1) == ((0,),) and balanced_latin_square(1) == ((0,),)


def test_square_size_must_be_positive():
    with pytest.raises(ValueError, match="n >= 1"):
        latin_square(0)
