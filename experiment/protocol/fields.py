"""Reading one mapping of a protocol with defaults, on top of the files Checker.

Every reader returns the default when the key is absent and records a problem
(returning the default) when the value is wrong, so that a whole file is
checked in one pass and :meth:`Checker.done` reports everything at once.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, overload

from experiment.files.checks import Checker, describe
from experiment.files.yamlio import Key


@dataclass
class Section:
    """One mapping of the file at ``path`` (``data`` is ``{}`` when absent or invalid)."""

    ck: Checker
    data: Mapping[str, Any]
    path: Key

    @classmethod
    def of(
        cls,
        ck: Checker,
        value: Any,
        path: Key,
        *,
        required: Iterable[str] = (),
        optional: Iterable[str] | None = (),
    ) -> Section:
        """Check ``value`` is a mapping with only the allowed keys (null counts as empty).

        ``optional=None`` allows any key (a mapping whose keys are names, not settings).
        """
        if value is None:
            value = {}
        mapping = ck.mapping(value, path)
        if mapping is None:
            return cls(ck, {}, path)
        if optional is not None:
            ck.keys(mapping, path, required=required, optional=optional)
        return cls(ck, mapping, path)

    def at(self, key: str | int) -> Key:
        return (*self.path, key)

    def has(self, key: str) -> bool:
        return key in self.data

    def sub(
        self, key: str, *, required: Iterable[str] = (), optional: Iterable[str] | None = ()
    ) -> Section:
        return Section.of(
            self.ck, self.data.get(key), self.at(key), required=required, optional=optional
        )

    @overload
    def number(self, key: str, default: float, **bounds: Any) -> float: ...
    @overload
    def number(self, key: str, default: None, **bounds: Any) -> float | None: ...

    def number(self, key: str, default: float | None, **bounds: Any) -> float | None:
        """The number at ``key`` (checked against ``bounds``), or ``default``."""
        if key not in self.data:
            return default
        value = self.ck.number(self.data[key], self.at(key), **bounds)
        return default if value is None else float(value)

    def integer(self, key: str, default: int, **bounds: Any) -> int:
        if key not in self.data:
            return default
        value = self.ck.number(self.data[key], self.at(key), integer=True, **bounds)
        return default if value is None else int(value)

    def boolean(self, key: str, default: bool) -> bool:
        if key not in self.data:
            return default
        value = self.ck.boolean(self.data[key], self.at(key))
        return default if value is None else value

    def string(self, key: str, default: str) -> str:
        if key not in self.data:
            return default
        value = text(self.ck, self.data[key], self.at(key))
        return default if value is None else value

    def text(self, key: str, default: str | None) -> str | None:
        """A string that may also be ``null`` (meaning: none)."""
        if key not in self.data:
            return default
        if self.data[key] is None:
            return None
        value = text(self.ck, self.data[key], self.at(key), nonempty=False)
        return default if value is None else value

    def choice(self, key: str, default: str, choices: Sequence[str]) -> str:
        if key not in self.data:
            return default
        value = self.ck.choice(self.data[key], self.at(key), choices)
        return default if value is None else value

    def error(self, key: str | int | None, message: str, *, key_pos: bool = False) -> None:
        path = self.path if key is None else self.at(key)
        self.ck.error(path, message, key=key_pos)


BOOLEAN_HINT = (
    "; YAML reads unquoted yes, no, on, off, true and false as booleans: put the text in quotes"
)


def text(ck: Checker, value: Any, path: Key, *, nonempty: bool = True) -> str | None:
    """A string; a boolean gets a hint about YAML's unquoted yes/no."""
    if isinstance(value, bool):
        ck.error(path, f"expected a string, found {describe(value)}{BOOLEAN_HINT}")
        return None
    return ck.string(value, path, nonempty=nonempty)


def number_list(
    ck: Checker, value: Any, path: Key, *, length: int | None = None, **bounds: Any
) -> list[float] | None:
    """A list of numbers (of exactly ``length`` items when given); None when wrong."""
    items = ck.sequence(value, path)
    if items is None:
        return None
    if length is not None and len(items) != length:
        ck.error(path, f"expected a list of {length} numbers, found {describe(items)}")
        return None
    out = [ck.number(x, (*path, i), **bounds) for i, x in enumerate(items)]
    numbers = [float(v) for v in out if v is not None]
    return None if len(numbers) != len(out) else numbers


def string_list(ck: Checker, value: Any, path: Key) -> list[str] | None:
    """A list of non-empty strings; None when wrong."""
    items = ck.sequence(value, path)
    if items is None:
        return None
    out = [text(ck, x, (*path, i)) for i, x in enumerate(items)]
    strings = [v for v in out if v is not None]
    return None if len(strings) != len(out) else strings
