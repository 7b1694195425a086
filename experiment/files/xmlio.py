"""Bounded XML reading for the expression tables: a small element tree with positions.

``parse_xml(path)`` returns the root :class:`XmlNode` (tag, attributes, text,
children, 1-based line and column). Whatever cannot be read safely is an
:class:`~experiment.files.errors.InputError` located at ``FILE:LINE:COL``:

- a document type declaration (``<!DOCTYPE``, and with it every entity
  declaration: no entity bomb, no external entity) is refused;
- an encoding declaration other than UTF-8, UTF-16, ISO-8859-1 or US-ASCII
  (``encoding="ebcdic"``) is refused with the names accepted;
- more than :data:`MAX_ELEMENTS` elements, nesting deeper than
  :data:`MAX_DEPTH`, or a file larger than :data:`~experiment.files.yamlio.MAX_BYTES`.

Character data is gathered in lists and joined once, so a long text costs
linear time.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from xml.parsers import expat

from experiment.files.errors import InputError, Problem, abbreviate
from experiment.files.yamlio import read_bytes

#: Most elements accepted in one file (an expression table has about 70).
MAX_ELEMENTS = 10_000
#: Deepest element nesting accepted (an expression table has 2 levels).
MAX_DEPTH = 32
#: Encodings expat reads itself (anything else would go through Python's codecs).
ENCODINGS = ("utf-8", "utf-16", "iso-8859-1", "us-ascii")
_DECL = re.compile(rb"^\s*<\?xml[^>]*?encoding\s*=\s*['\"]([^'\"]*)['\"]", re.IGNORECASE)


@dataclass
class XmlNode:
    """One element: ``text`` is its character data (children's text not included)."""

    tag: str
    attrs: dict[str, str]
    line: int
    col: int
    text: str = ""
    children: list[XmlNode] = field(default_factory=list)
    parts: list[str] = field(default_factory=list, repr=False)


class _Refused(Exception):
    """Raised from an expat handler; carries the message (the position is the parser's)."""


def _check_encoding(data: bytes, file: str) -> None:
    match = _DECL.match(data[:200])
    if match is None:
        return
    name = match.group(1).decode("ascii", "replace")
    if name.lower().replace("_", "-") not in ENCODINGS + ("utf8", "latin-1", "ascii"):
        col = match.start(1) + 1
        raise InputError(
            [
                Problem(
                    file,
                    1,
                    col,
                    f"unsupported encoding {abbreviate(name)!r} in "
                    f"the XML declaration; use one of: "
                    f"{', '.join(ENCODINGS)} (UTF-8 is best)",
                )
            ]
        )


class _TreeBuilder:
    def __init__(self, parser: expat.XMLParserType):
        self.parser = parser
        self.stack: list[XmlNode] = []
        self.root: list[XmlNode] = []
        self.count = 0

    def start(self, tag: str, attrs: dict[str, str]) -> None:
        self.count += 1
        if self.count > MAX_ELEMENTS:
            raise _Refused(f"more than {MAX_ELEMENTS} elements; not an expression table")
        if len(self.stack) >= MAX_DEPTH:
            raise _Refused(f"elements nested deeper than {MAX_DEPTH} levels")
        p = self.parser
        node = XmlNode(tag, dict(attrs), p.CurrentLineNumber, p.CurrentColumnNumber + 1)
        (self.stack[-1].children if self.stack else self.root).append(node)
        self.stack.append(node)

    def end(self, tag: str) -> None:
        node = self.stack.pop()
        node.text = "".join(node.parts)
        node.parts.clear()

    def text(self, data: str) -> None:
        if self.stack:
            self.stack[-1].parts.append(data)


def _doctype(*_args: object) -> None:
    raise _Refused(
        "document type declarations (<!DOCTYPE ...>, entities) are not allowed "
        "in PADlab files; remove it"
    )


def _entity(*_args: object) -> None:
    raise _Refused("entity declarations are not allowed in PADlab files")


def _parser() -> tuple[expat.XMLParserType, _TreeBuilder]:
    parser = expat.ParserCreate()
    tree = _TreeBuilder(parser)
    parser.StartElementHandler = tree.start
    parser.EndElementHandler = tree.end
    parser.CharacterDataHandler = tree.text
    parser.StartDoctypeDeclHandler = _doctype
    parser.EntityDeclHandler = _entity
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    return parser, tree


def parse_bytes(data: bytes, file: str) -> XmlNode:
    """The root element of an XML document; every problem is a located InputError."""
    _check_encoding(data, file)
    parser, tree = _parser()
    try:
        parser.Parse(data, True)
    except _Refused as exc:
        raise InputError(
            [Problem(file, parser.CurrentLineNumber, parser.CurrentColumnNumber + 1, str(exc))]
        ) from None
    except expat.ExpatError as exc:
        msg = expat.ErrorString(exc.code)
        raise InputError(
            [Problem(file, exc.lineno, exc.offset + 1, f"malformed XML: {msg}")]
        ) from None
    except (LookupError, ValueError) as exc:  # an encoding expat hands to Python's codecs
        raise InputError(
            [
                Problem(
                    file,
                    1,
                    1,
                    f"cannot read the XML: {abbreviate(str(exc))}; "
                    f"use one of: {', '.join(ENCODINGS)}",
                )
            ]
        ) from None
    if not tree.root:
        raise InputError([Problem(file, 1, 1, "no XML element found")])
    return tree.root[0]


def parse_xml(path: str | Path) -> XmlNode:
    """Read and parse an XML file (see :func:`parse_bytes`)."""
    path = Path(path)
    return parse_bytes(read_bytes(path), str(path))
