"""Latin squares for counterbalancing, as lists of rows (each a permutation of ``range(n)``).

- :func:`latin_square`: the cyclic square; row ``r`` is ``r, r+1, ... (mod n)``.
  Across its ``n`` rows every item appears once in every position.
- :func:`balanced_latin_square`: Williams (1949) design. Also balances first-order
  carry-over: every item is immediately followed by every other item equally often.
  For even ``n`` that takes ``n`` rows (each ordered pair once). For odd ``n`` no
  single ``n``-row square can do it, so the design is the Williams square plus
  the same rows reversed: ``2n`` rows, every ordered pair exactly twice and every
  item twice in every position.
"""

from __future__ import annotations


def latin_square(n: int) -> tuple[tuple[int, ...], ...]:
    """The ``n x n`` cyclic Latin square."""
    _check(n)
    return tuple(tuple((r + j) % n for j in range(n)) for r in range(n))


def williams_first_row(n: int) -> tuple[int, ...]:
    """``0, 1, n-1, 2, n-2, 3, ...``: the first row of a Williams design."""
    _check(n)
    row = [0]
    for j in range(1, n):
        row.append((j + 1) // 2 if j % 2 else n - j // 2)
    return tuple(row)


def balanced_latin_square(n: int) -> tuple[tuple[int, ...], ...]:
    """Williams design: ``n`` rows for even ``n``, ``2n`` rows (with reversals) for odd ``n``."""
    first = williams_first_row(n)
    rows = tuple(tuple((x + r) % n for x in first) for r in range(n))
    if n % 2 == 1 and n > 1:
        rows += tuple(tuple(reversed(row)) for row in rows)
    return rows


def square_for(order: str, n: int) -> tuple[tuple[int, ...], ...]:
    """The square used by a block order ``latin_square`` or ``balanced_latin_square``."""
    if order == "latin_square":
        return latin_square(n)
    if order == "balanced_latin_square":
        return balanced_latin_square(n)
    raise ValueError(f"not a Latin-square order: {order!r}")


def _check(n: int) -> None:
    if not isinstance(n, int) or n < 1:
        raise ValueError(f"a Latin square needs n >= 1 items, got {n!r}")
