"""YAML loading that remembers where every key and value came from, within bounds.

``load_located(path)`` returns the plain Python data and a :class:`Locator`
that maps a key path (``("emotions", "joy", "inc")``) to its line and column,
so that validators can report ``FILE:LINE:COL:`` for any value.

Every user file is hostile until read: the loader refuses, with a located
:class:`~experiment.files.errors.InputError`, anything it cannot turn into
plain data safely:

- nesting deeper than :data:`MAX_DEPTH` (checked on the event stream, before
  the recursive composer sees it, and again after aliases are expanded);
- more than :data:`MAX_NODES` values once aliases are expanded (an alias bomb
  costs at most that many steps, not gigabytes);
- recursive aliases (``&r [*r]``), merge keys (``<<: *b``), tags other than the
  plain YAML types (``!custom``, ``!!python/...``, ``!!binary``, ``!!set``);
- scalars their tag cannot build (``!!int notanumber``), control characters,
  bytes that are not UTF-8 (located by line, column and byte offset).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from experiment.files.errors import InputError, Problem, abbreviate

Key = tuple[str | int, ...]

#: Deepest nesting of mappings and lists accepted (protocols need about 6).
MAX_DEPTH = 64
#: Most values (scalars, lists, mappings) accepted once aliases are expanded.
MAX_NODES = 100_000
#: Largest file read, in bytes (the shipped protocols are under 10 kB).
MAX_BYTES = 1024 * 1024

#: libyaml's parser when PyYAML has it (much faster); a file it refuses is read again with
#: the pure-Python parser, whose messages say more (``expected ',' or '}', but got ...``).
LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_YAML = "tag:yaml.org,2002:"
#: Scalar tags that build plain data (the implicit types of YAML 1.1 as PyYAML resolves them).
SCALAR_TAGS = frozenset(_YAML + t for t in ("str", "int", "float", "bool", "null", "timestamp"))
_MAP, _SEQ, _MERGE = _YAML + "map", _YAML + "seq", _YAML + "merge"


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


class _Builder:
    """Turns a composed node graph into plain data, counting every value it builds."""

    def __init__(self, loc: Locator):
        self.loc = loc
        self.count = 0
        self.active: set[int] = set()  # ids of the collection nodes being built (alias loops)
        self.constructor = yaml.SafeLoader("")

    def fail(self, node: yaml.Node, message: str) -> InputError:
        mark = node.start_mark
        return InputError([Problem(self.loc.file, mark.line + 1, mark.column + 1, message)])

    def convert(self, node: yaml.Node, path: Key) -> Any:
        self.count += 1
        if self.count > MAX_NODES:
            raise self.fail(
                node,
                f"more than {MAX_NODES} values once aliases are expanded "
                "(an alias bomb?); write the values out or use fewer aliases",
            )
        if len(path) > MAX_DEPTH:
            raise self.fail(node, f"nested deeper than {MAX_DEPTH} levels")
        self.loc.values[path] = (node.start_mark.line + 1, node.start_mark.column + 1)
        if isinstance(node, yaml.ScalarNode):
            return self.scalar(node)
        if id(node) in self.active:
            raise self.fail(node, "recursive alias: this value contains itself")
        self.active.add(id(node))
        try:
            if isinstance(node, yaml.MappingNode):
                return self.mapping(node, path)
            assert isinstance(node, yaml.SequenceNode)  # composer nodes are of three kinds
            return self.sequence(node, path)
        finally:
            self.active.discard(id(node))

    def mapping(self, node: yaml.MappingNode, path: Key) -> dict[Any, Any]:
        if node.tag != _MAP:
            raise self.fail(
                node, f"unsupported tag {abbreviate(node.tag)!r} on a mapping; remove the tag"
            )
        out: dict[Any, Any] = {}
        for key_node, value_node in node.value:
            if key_node.tag == _MERGE:
                raise self.fail(key_node, "merge keys ('<<') are not supported; write the keys out")
            key = self.convert(key_node, path)
            if isinstance(key, (dict, list)) or isinstance(key, bool) or key is None:
                key = abbreviate(str(key))
            child = (*path, key)
            self.loc.keys[child] = (key_node.start_mark.line + 1, key_node.start_mark.column + 1)
            if key in out:
                raise InputError(
                    [self.loc.problem(child, f"duplicate key '{abbreviate(str(key))}'", key=True)]
                )
            out[key] = self.convert(value_node, child)
        # the keys were converted at this path too: put the mapping's own position back
        self.loc.values[path] = (node.start_mark.line + 1, node.start_mark.column + 1)
        return out

    def sequence(self, node: yaml.SequenceNode, path: Key) -> list[Any]:
        if node.tag != _SEQ:
            raise self.fail(
                node, f"unsupported tag {abbreviate(node.tag)!r} on a list; remove the tag"
            )
        return [self.convert(item, (*path, i)) for i, item in enumerate(node.value)]

    def scalar(self, node: yaml.ScalarNode) -> Any:
        if node.tag not in SCALAR_TAGS:
            raise self.fail(
                node,
                f"unsupported tag {abbreviate(node.tag)!r}; PADlab files hold "
                "plain text, numbers, true/false and null only",
            )
        try:
            return self.constructor.construct_object(node, deep=True)
        except (yaml.YAMLError, ValueError, TypeError, OverflowError) as exc:
            what = node.tag[len(_YAML) :]
            raise self.fail(
                node,
                f"{abbreviate(node.value)!r} is not a valid {what} "
                f"({abbreviate(str(exc).splitlines()[0])})",
            ) from None


def _check_events(text: str, file: str, loader: type = LOADER) -> None:
    """Refuse too-deep nesting before the (recursive) composer sees the document."""
    depth = 0
    for event in yaml.parse(text, Loader=loader):
        if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
            depth += 1
            if depth > MAX_DEPTH:
                mark = event.start_mark
                line, col = (mark.line + 1, mark.column + 1) if mark is not None else (0, 0)
                raise InputError(
                    [Problem(file, line, col, f"nested deeper than {MAX_DEPTH} levels")]
                )
        elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
            depth -= 1


def _yaml_problem(exc: yaml.YAMLError, text: str, file: str) -> Problem:
    if isinstance(exc, yaml.MarkedYAMLError):
        mark = exc.problem_mark or exc.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        return Problem(file, line, col, f"invalid YAML: {abbreviate(str(exc.problem))}")
    if isinstance(exc, yaml.reader.ReaderError):
        line, col = _line_col(text, exc.position)
        return Problem(
            file,
            line,
            col,
            f"invalid YAML: character #x{exc.character:04x} is not "
            "allowed (control characters must not appear in the file)",
        )
    return Problem(file, 1, 1, f"invalid YAML: {abbreviate(str(exc))}")


def _slow_problem(text: str, file: str) -> Problem | None:
    """The pure-Python parser's problem with ``text`` (None if it finds none)."""
    if LOADER is yaml.SafeLoader:
        return None
    try:
        _check_events(text, file, yaml.SafeLoader)
        yaml.compose(text, Loader=yaml.SafeLoader)
    except InputError as exc:
        return exc.problems[0]
    except yaml.YAMLError as exc:
        return _yaml_problem(exc, text, file)
    except RecursionError:
        return None
    return None


def _line_col(text: str, position: int) -> tuple[int, int]:
    before = text[:position]
    return before.count("\n") + 1, position - (before.rfind("\n") + 1) + 1


def parse_located(text: str, file: str) -> tuple[Any, Locator]:
    """Parse YAML text; every problem becomes an :class:`InputError` with position."""
    loc = Locator(file)
    try:
        _check_events(text, file)
        node = yaml.compose(text, Loader=LOADER)
    except yaml.YAMLError as exc:
        raise InputError([_slow_problem(text, file) or _yaml_problem(exc, text, file)]) from None
    if node is None:
        raise InputError([Problem(file, 1, 1, "the file is empty; expected a YAML mapping")])
    builder = _Builder(loc)
    try:
        return builder.convert(node, ()), loc
    finally:
        builder.constructor.dispose()


def decode_utf8(raw: bytes, file: str) -> str:
    """``raw`` as text; bytes that are not UTF-8 give a located error with the byte offset."""
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        start = exc.start
        line = raw.count(b"\n", 0, start) + 1
        col = start - (raw.rfind(b"\n", 0, start) + 1) + 1
        raise InputError(
            [
                Problem(
                    file,
                    line,
                    col,
                    f"not UTF-8 text: byte 0x{raw[start]:02x} "
                    f"at byte offset {start} ({exc.reason}); "
                    "save the file as UTF-8",
                )
            ]
        ) from None


def read_bytes(path: Path) -> bytes:
    """A user file's bytes (at most :data:`MAX_BYTES`); problems become InputError."""
    if path.exists() and not path.is_dir() and not path.is_file():  # a FIFO would block
        raise InputError([Problem(str(path), 0, 0, "not a regular file (a device or a pipe?)")])
    try:
        with open(path, "rb") as fh:
            raw = fh.read(MAX_BYTES + 1)
    except FileNotFoundError:
        raise InputError([Problem(str(path), 0, 0, "no such file")]) from None
    except IsADirectoryError:
        raise InputError([Problem(str(path), 0, 0, "is a folder, expected a file")]) from None
    except OSError as exc:
        raise InputError(
            [Problem(str(path), 0, 0, f"cannot read the file: {exc.strerror or exc}")]
        ) from None
    if len(raw) > MAX_BYTES:
        raise InputError(
            [Problem(str(path), 0, 0, f"larger than {MAX_BYTES // 2**20} MiB; not a PADlab file")]
        )
    return raw


def load_located(path: str | Path) -> tuple[Any, Locator]:
    """Read and parse a YAML file, keeping positions (see :func:`parse_located`)."""
    path = Path(path)
    return parse_located(decode_utf8(read_bytes(path), str(path)), str(path))
