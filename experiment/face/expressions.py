"""Expression tables: one XML file per emotion, FAP id -> value in FAP units.

The format (``docs/face.md`` has the full description)::

    <?xml version="1.0" encoding="UTF-8"?>
    <expression emotion="joy" version="1">
      <description>Duchenne smile: AU6 + AU12</description>
      <fap id="12" name="raise_l_cornerlip" value="140"/>
      <fap id="13" value="140"/>
      <skin blush="0" pallor="0"/>
    </expression>

``emotion`` is one of the eight PAD emotions (and must match the file name when
the file is called ``<emotion>.xml``); every ``fap`` has an ``id`` among the
FAPs in :mod:`experiment.face.faps` and a ``value`` inside that FAP's range,
``name`` is optional but must match the id when given; ``skin`` (optional)
gives the flush (``blush``) and the pallor this emotion adds, in [0, 1].
Problems are reported as ``FILE:LINE:COL: message``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any
from xml.parsers import expat

from experiment.face.faps import BY_ID, BY_NAME, NOT_EXPRESSION
from experiment.files.errors import InputError, Problem, suggest
from experiment.files.paths import stimuli_dir
from experiment.files.xmlio import parse_xml
from experiment.vocabulary import EMOTIONS

FORMAT_VERSION = "1"


@dataclass(frozen=True)
class ExpressionTable:
    emotion: str
    values: dict[int, float]  # FAP id -> value (FAP units), sorted by id
    blush: float = 0.0
    pallor: float = 0.0
    description: str = ""
    source: str = "built-in"


@dataclass
class _Node:
    tag: str
    attrs: dict[str, str]
    line: int
    col: int
    text: str = ""
    children: list[_Node] = field(default_factory=list)


def _parse(path: Path) -> _Node:
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise InputError([Problem(str(path), 0, 0, "no such file")]) from None
    except OSError as exc:
        raise InputError([Problem(str(path), 0, 0, f"cannot read the file: {exc}")]) from None
    parser = expat.ParserCreate()
    stack: list[_Node] = []
    root: list[_Node] = []

    def start(tag: str, attrs: dict[str, str]) -> None:
        node = _Node(tag, dict(attrs), parser.CurrentLineNumber, parser.CurrentColumnNumber + 1)
        if stack:
            stack[-1].children.append(node)
        else:
            root.append(node)
        stack.append(node)

    def end(tag: str) -> None:
        stack.pop()

    def text(data: str) -> None:
        if stack:
            stack[-1].text += data

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = text
    try:
        parser.Parse(data, True)
    except expat.ExpatError as exc:
        msg = expat.ErrorString(exc.code)
        raise InputError(
            [Problem(str(path), exc.lineno, exc.offset + 1, f"malformed XML: {msg}")]
        ) from None
    return root[0]


def _number(text: str) -> float | None:
    try:
        v = float(text)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def _fap_hint() -> str:
    ids = sorted(BY_ID)
    runs: list[str] = []
    start = prev = ids[0]
    for i in ids[1:] + [None]:
        if i is not None and i == prev + 1:
            prev = i
            continue
        runs.append(f"{start}-{prev}" if prev != start else f"{start}")
        if i is not None:
            start = prev = i
    return ", ".join(runs)


def load_table(path: str | Path) -> ExpressionTable:
    """Read and validate one expression table; raises InputError listing every problem."""
    path = Path(path)
    root = parse_xml(path)  # bounded, located (experiment.files.xmlio)
    f = str(path)
    problems: list[Problem] = []

    def err(node: _Node, message: str) -> None:
        problems.append(Problem(f, node.line, node.col, message))

    def attrs(node: _Node, allowed: tuple[str, ...], required: tuple[str, ...]) -> None:
        for a in node.attrs:
            if a not in allowed:
                err(
                    node,
                    f"<{node.tag}>: unknown attribute '{a}'{suggest(a, allowed)}; "
                    f"allowed: {', '.join(allowed)}",
                )
        for a in required:
            if a not in node.attrs:
                err(node, f"<{node.tag}>: missing required attribute '{a}'")

    if root.tag != "expression":
        err(root, f"expected the root element <expression>, found <{root.tag}>")
        raise InputError(problems)
    attrs(root, ("emotion", "version"), ("emotion",))
    emotion = root.attrs.get("emotion", "")
    if "emotion" in root.attrs and emotion not in EMOTIONS:
        err(
            root,
            f"<expression>: emotion '{emotion}' is not one of {', '.join(EMOTIONS)}"
            f"{suggest(emotion, EMOTIONS)}",
        )
    elif path.stem in EMOTIONS and emotion and emotion != path.stem:
        err(root, f"<expression>: emotion '{emotion}' does not match the file name '{path.name}'")
    version = root.attrs.get("version", FORMAT_VERSION)
    if version != FORMAT_VERSION:
        err(
            root,
            f"<expression>: unsupported format version '{version}'; expected '{FORMAT_VERSION}'",
        )

    values: dict[int, float] = {}
    seen_at: dict[int, _Node] = {}
    blush = pallor = 0.0
    description = ""
    skin_seen = False
    for node in root.children:
        if node.tag == "description":
            attrs(node, (), ())
            description = " ".join(node.text.split())
        elif node.tag == "fap":
            attrs(node, ("id", "name", "value"), ("id", "value"))
            raw_id = node.attrs.get("id")
            if raw_id is None:
                continue
            try:
                fap_id = int(raw_id)
            except ValueError:
                err(node, f"<fap>: id must be an integer FAP number, found '{raw_id}'")
                continue
            if fap_id not in BY_ID:
                why = NOT_EXPRESSION.get(fap_id)
                reason = f" ({why})" if why else ""
                err(
                    node,
                    f"<fap>: unknown FAP {fap_id}{reason}; expression tables accept FAPs "
                    f"{_fap_hint()}",
                )
                continue
            fdef = BY_ID[fap_id]
            name = node.attrs.get("name")
            if name is not None and name != fdef.name:
                hint = (
                    f" ('{name}' is FAP {BY_NAME[name].id})"
                    if name in BY_NAME
                    else suggest(name, [fdef.name])
                )
                err(node, f"<fap>: FAP {fap_id} is '{fdef.name}', not '{name}'{hint}")
            if fap_id in seen_at:
                first = seen_at[fap_id]
                err(
                    node,
                    f"<fap>: FAP {fap_id} ({fdef.name}) is given twice "
                    f"(first at line {first.line})",
                )
                continue
            seen_at[fap_id] = node
            raw = node.attrs.get("value")
            if raw is None:
                continue
            v = _number(raw)
            if v is None:
                err(
                    node,
                    f"<fap>: FAP {fap_id} ({fdef.name}): value must be a number, found '{raw}'",
                )
                continue
            if not fdef.low <= v <= fdef.high:
                err(
                    node,
                    f"<fap>: FAP {fap_id} ({fdef.name}): expected a value in "
                    f"[{fdef.low:g}, {fdef.high:g}] {fdef.unit} units, found {v:g}",
                )
                continue
            values[fap_id] = v
        elif node.tag == "skin":
            attrs(node, ("blush", "pallor"), ())
            if skin_seen:
                err(node, "<skin>: given twice")
            skin_seen = True
            for key in ("blush", "pallor"):
                if key not in node.attrs:
                    continue
                v = _number(node.attrs[key])
                if v is None or not 0.0 <= v <= 1.0:
                    err(
                        node, f"<skin>: {key} must be a number in [0, 1], found '{node.attrs[key]}'"
                    )
                elif key == "blush":
                    blush = v
                else:
                    pallor = v
        else:
            allowed = ("description", "fap", "skin")
            err(
                node,
                f"unknown element <{node.tag}>{suggest(node.tag, allowed)}; "
                f"<expression> contains {', '.join('<' + a + '>' for a in allowed)}",
            )
    if problems:
        raise InputError(sorted(problems, key=lambda p: (p.line, p.col)))
    return ExpressionTable(emotion, dict(sorted(values.items())), blush, pallor, description, f)


def expressions_dir() -> Path:
    return stimuli_dir() / "expressions"


def load_tables(folder: str | Path | None = None) -> dict[str, ExpressionTable]:
    """The eight tables ``<folder>/<emotion>.xml`` (default ``stimuli/expressions``).

    Returned in :data:`EMOTIONS` order.
    """
    folder = Path(folder) if folder is not None else expressions_dir()
    tables: dict[str, ExpressionTable] = {}
    problems: list[Problem] = []
    for emotion in EMOTIONS:
        path = folder / f"{emotion}.xml"
        if not path.exists():
            problems.append(Problem(str(path), 0, 0, f"no expression table for '{emotion}'"))
            continue
        try:
            tables[emotion] = load_table(path)
        except InputError as exc:
            problems.extend(exc.problems)
    if problems:
        raise InputError(problems)
    return tables


def write_table(
    table: ExpressionTable, path: str | Path, comments: dict[int, str] | None = None
) -> None:
    """Write ``table`` in the documented format (used to save tuned tables)."""
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<expression emotion="{table.emotion}" version="{FORMAT_VERSION}">',
    ]
    if table.description:
        lines.append(f"  <description>{_escape(table.description)}</description>")
    for fap_id, value in table.values.items():
        note = f"  <!-- {comments[fap_id]} -->" if comments and fap_id in comments else ""
        lines.append(f'  <fap id="{fap_id}" name="{BY_ID[fap_id].name}" value="{value:g}"/>{note}')
    if table.blush or table.pallor:
        lines.append(f'  <skin blush="{table.blush:g}" pallor="{table.pallor:g}"/>')
    lines.append("</expression>")
    Path(path).write_text("\n".join(lines) + "\n", encoding="utf-8")


def _escape(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def looks_like(path: Path, data: Any) -> bool:
    """Validator detection: expression tables are the ``.xml`` files."""
    return path.suffix.lower() == ".xml"


def validate_file(path: Path) -> None:
    load_table(path)
