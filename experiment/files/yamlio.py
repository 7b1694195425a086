"""YAML loading that remembers where every key and value came from.

``load_located(path)`` returns the plain Python data and a :class:`Locator`
that maps a key path (``("emotions", "joy", "inc")``) to its line and column,
so that validators can report ``FILE:LINE:COL:`` for any value.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from experiment.files.errors import InputError, Problem

Key = tuple[str | int, ...]


@dataclass(frozen=True)
class Locator:
    """Positions (1-based line, column) of values and keys by key path."""

    file: str
    values: dict[Key, tuple[int, int]] = field(default_factory=dict)
    keys: dict[Key, tuple[int, int]] = field(default_factory=dict)

    def where(self, path: Sequence[str | int], *, key: bool = False) -> tuple[int, int]:
        """Position of the value at ``path`` (or of its key), else of its nearest parent."""
        path = tuple(path)
        table = self.keys if key else self.values
        while path:
            if path in table:
                return table[path]
            if path in self.values:
                return self.values[path]
            path = path[:-1]
        return self.values.get((), (1, 1))

    def problem(self, path: Sequence[str | int], message: str, *, key: bool = False) -> Problem:
        line, col = self.where(path, key=key)
        return Problem(self.file, line, col, message)


def _convert(node: yaml.Node, path: Key, loc: Locator, build: yaml.SafeLoader) -> Any:
    loc.values[path] = (node.start_mark.line + 1, node.start_mark.column + 1)
    if isinstance(node, yaml.MappingNode):
        out: dict[Any, Any] = {}
        for key_node, value_node in node.value:
            key = _convert(key_node, path, loc, build)
            if isinstance(key, (dict, list)) or isinstance(key, bool) or key is None:
                key = str(key)
            child = (*path, key)
            loc.keys[child] = (key_node.start_mark.line + 1, key_node.start_mark.column + 1)
            if key in out:
                raise InputError([loc.problem(child, f"duplicate key '{key}'", key=True)])
            out[key] = _convert(value_node, child, loc, build)
        loc.values[path] = (node.start_mark.line + 1, node.start_mark.column + 1)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_convert(item, (*path, i), loc, build) for i, item in enumerate(node.value)]
    return build.construct_object(node, deep=True)


def parse_located(text: str, file: str) -> tuple[Any, Locator]:
    """Parse YAML text; syntax errors become an :class:`InputError` with position."""
    loc = Locator(file)
    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        raise InputError([Problem(file, line, col, f"invalid YAML: {exc.problem}")]) from None
    if node is None:
        raise InputError([Problem(file, 1, 1, "the file is empty; expected a YAML mapping")])
    build = yaml.SafeLoader("")
    try:
        return _convert(node, (), loc, build), loc
    finally:
        build.dispose()


def load_located(path: str | Path) -> tuple[Any, Locator]:
    """Read and parse a YAML file, keeping positions (see :func:`parse_located`)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError([Problem(str(path), 0, 0, "no such file")]) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError([Problem(str(path), 0, 0, f"cannot read the file: {exc}")]) from None
    return parse_located(text, str(path))
