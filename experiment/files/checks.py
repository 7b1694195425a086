"""Small validation helpers shared by every file format (MNE-style checks).

A :class:`Checker` walks plain data loaded by :mod:`experiment.files.yamlio`,
records a :class:`~experiment.files.errors.Problem` for everything wrong (with the
key path, what was expected and what was found) and raises them together.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from experiment.files.errors import InputError, Problem, abbreviate, format_path, suggest
from experiment.files.yamlio import Key, Locator

_MISSING = object()


def describe(value: Any) -> str:
    """A short description of a found value for error messages."""
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"boolean {value!r}"
    if isinstance(value, (int, float)):
        return f"number {abbreviate(repr(value))}"
    if isinstance(value, str):
        return f"string {abbreviate(value)!r}"
    if isinstance(value, Mapping):
        return "a mapping"
    if isinstance(value, list):
        return f"a list of {len(value)} item(s)"
    return type(value).__name__


class Checker:
    """Collects problems for one file; :meth:`done` raises them all at once."""

    def __init__(self, locator: Locator):
        self.loc = locator
        self.problems: list[Problem] = []

    # -- recording -------------------------------------------------------
    def error(self, path: Sequence[str | int], message: str, *, key: bool = False) -> None:
        """Record ``message`` about the value (or key) at ``path``."""
        self.problems.append(self.loc.problem(path, f"{format_path(path)}: {message}", key=key))

    def done(self) -> None:
        """Raise :class:`InputError` if anything was recorded."""
        if self.problems:
            raise InputError(sorted(set(self.problems), key=lambda p: (p.line, p.col, p.message)))

    # -- structure -------------------------------------------------------
    def mapping(self, value: Any, path: Key) -> Mapping[str, Any] | None:
        if isinstance(value, Mapping):
            return value
        self.error(path, f"expected a mapping, found {describe(value)}")
        return None

    def keys(
        self,
        mapping: Mapping[str, Any],
        path: Key,
        *,
        required: Iterable[str] = (),
        optional: Iterable[str] = (),
    ) -> None:
        """Check required keys are present and no unknown key is given."""
        required = tuple(required)
        allowed = required + tuple(optional)
        for k in mapping:
            if k not in allowed:
                self.error(
                    (*path, k),
                    f"unknown key '{abbreviate(str(k))}'{suggest(k, allowed)}; "
                    f"allowed keys: {', '.join(allowed)}",
                    key=True,
                )
        for k in required:
            if k not in mapping:
                self.error(path, f"missing required key '{k}'")

    def choice(self, value: Any, path: Key, choices: Sequence[str]) -> str | None:
        if isinstance(value, str) and value in choices:
            return value
        hint = suggest(value, choices) if isinstance(value, str) else ""
        self.error(path, f"expected one of {', '.join(choices)}; found {describe(value)}{hint}")
        return None

    def string(self, value: Any, path: Key, *, nonempty: bool = True) -> str | None:
        if isinstance(value, str) and (value.strip() or not nonempty):
            return value
        what = "a non-empty string" if nonempty else "a string"
        self.error(path, f"expected {what}, found {describe(value)}")
        return None

    def boolean(self, value: Any, path: Key) -> bool | None:
        if isinstance(value, bool):
            return value
        self.error(path, f"expected true or false, found {describe(value)}")
        return None

    def number(
        self,
        value: Any,
        path: Key,
        *,
        low: float = -math.inf,
        high: float = math.inf,
        low_open: bool = False,
        high_open: bool = False,
        integer: bool = False,
    ) -> float | None:
        """A finite number in the interval; ``low_open`` excludes ``low`` itself."""
        kind = "an integer" if integer else "a number"
        ok_type = isinstance(value, int) if integer else isinstance(value, (int, float))
        if isinstance(value, bool) or not ok_type or not _finite(value):
            self.error(path, f"expected {kind}, found {describe(value)}")
            return None
        if isinstance(value, int) and not -(2**63) <= value < 2**63:
            self.error(
                path,
                f"expected {kind} in {_interval(low, high, low_open, high_open)}, "
                f"found {describe(value)}",
            )
            return None
        too_low = value <= low if low_open else value < low
        too_high = value >= high if high_open else value > high
        if too_low or too_high:
            self.error(
                path,
                f"expected {kind} in {_interval(low, high, low_open, high_open)}, "
                f"found {abbreviate(repr(value))}",
            )
            return None
        return value

    def sequence(self, value: Any, path: Key, *, min_len: int = 0) -> list[Any] | None:
        if not isinstance(value, list):
            self.error(path, f"expected a list, found {describe(value)}")
            return None
        if len(value) < min_len:
            self.error(path, f"expected at least {min_len} item(s), found {len(value)}")
            return None
        return value


def _finite(value: int | float) -> bool:
    try:
        return math.isfinite(value)
    except OverflowError:  # an int beyond float range: finite, but far too large
        return True


def _interval(low: float, high: float, low_open: bool, high_open: bool) -> str:
    left = "(" if low_open or low == -math.inf else "["
    right = ")" if high_open or high == math.inf else "]"
    fmt = lambda x: "inf" if math.isinf(x) else f"{x:g}"  # noqa: E731
    return f"{left}{fmt(low)}, {fmt(high)}{right}"
