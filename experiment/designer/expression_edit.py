"""Expression-table editing: FAP values of one emotion, mirrored left/right, saved as XML.

:class:`ExpressionEditor` holds the eight tables (as loaded by
:func:`experiment.face.expressions.load_tables`); :meth:`~ExpressionEditor.set_fap`
clamps a value into the FAP's range and, when mirrored, gives the other side's
FAP the same value. :meth:`~ExpressionEditor.save` writes the documented XML
format, keeping the comments before ``<expression>`` of the file it came from,
and validates it with ``padlab validate``'s checks before replacing the file.
:func:`face_with_table` re-bakes one emotion so the live face shows the edit.
"""

from __future__ import annotations

import dataclasses
import tempfile
from collections.abc import Mapping
from pathlib import Path
from types import MappingProxyType

import numpy as np

from experiment.designer.saving import save_validated
from experiment.face import faps
from experiment.face.bake import Baked, bake
from experiment.face.expressions import ExpressionTable, write_table
from experiment.face.model import FaceModel
from experiment.model.pad import EMOTIONS

#: The FAP definitions by id and by name (read-only views of the face package's tables).
FAPS_BY_ID: Mapping[int, faps.FapDef] = MappingProxyType(faps.BY_ID)
FAPS_BY_NAME: Mapping[str, faps.FapDef] = MappingProxyType(faps.BY_NAME)
_SIDE: Mapping[str, str] = MappingProxyType({"l": "r", "r": "l", "lm": "rm", "rm": "lm"})


def mirror_of(fap_id: int) -> int | None:
    """The FAP on the other side of the face (``raise_l_cornerlip`` <-> ``raise_r_...``)."""
    tokens = FAPS_BY_ID[fap_id].name.split("_")
    swapped = [_SIDE.get(t, t) for t in tokens]
    if swapped == tokens:
        return None
    other = FAPS_BY_NAME.get("_".join(swapped))
    return other.id if other is not None else None


class ExpressionEditor:
    """Editable copies of the expression tables, emotion by emotion."""

    def __init__(self, tables: Mapping[str, ExpressionTable]):
        self.tables: dict[str, ExpressionTable] = {e: tables[e] for e in EMOTIONS}

    def values(self, emotion: str) -> dict[int, float]:
        return dict(self.tables[emotion].values)

    def value(self, emotion: str, fap_id: int) -> float:
        return float(self.tables[emotion].values.get(fap_id, 0.0))

    def set_fap(
        self, emotion: str, fap_id: int, value: float, *, mirrored: bool = True
    ) -> dict[int, float]:
        """Set one FAP (clamped into its range) and its mirror; returns what was set."""
        fdef = FAPS_BY_ID[fap_id]
        v = round(min(max(float(value), fdef.low), fdef.high), 1)
        changed = {fap_id: v}
        other = mirror_of(fap_id) if mirrored else None
        if other is not None:
            changed[other] = v
        values = self.values(emotion)
        for i, x in changed.items():
            if x == 0.0:
                values.pop(i, None)
            else:
                values[i] = x
        self.tables[emotion] = dataclasses.replace(
            self.tables[emotion], values=dict(sorted(values.items()))
        )
        return changed

    def snapshot(self) -> dict[str, ExpressionTable]:
        return dict(self.tables)

    def restore(self, snapshot: Mapping[str, ExpressionTable]) -> None:
        self.tables = dict(snapshot)

    def save(self, emotion: str, path: str | Path) -> Path:
        """Write ``emotion``'s table to ``path`` (validated first; the file is untouched
        when the checks fail, which raise :class:`InputError` naming ``path``)."""
        path = Path(path)
        table = self.tables[emotion]
        text = _header(table.source) + _table_text(table)
        save_validated(text, path, "expression")
        self.tables[emotion] = dataclasses.replace(table, source=str(path))
        return path


def _table_text(table: ExpressionTable) -> str:
    """The documented XML without its declaration (written by the face package's writer)."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "table.xml"
        write_table(table, out)
        lines = out.read_text(encoding="utf-8").splitlines(keepends=True)
    return "".join(lines[1:])


def _header(source: str) -> str:
    """The XML declaration and the comments before ``<expression`` in ``source``."""
    declaration = '<?xml version="1.0" encoding="UTF-8"?>\n'
    try:
        text = Path(source).read_text(encoding="utf-8")
    except OSError:
        return declaration
    head = text.split("<expression", 1)[0]
    if head.startswith("<?xml"):
        head = head.split("?>", 1)[1].lstrip("\n")
    return declaration + head


def face_with_table(face: FaceModel, table: ExpressionTable) -> FaceModel:
    """``face`` with one emotion's table replaced and only that emotion re-baked."""
    tables = dict(face.tables)
    tables[table.emotion] = table
    empty = {e: ExpressionTable(e, {}) for e in EMOTIONS}
    empty[table.emotion] = table
    one = bake(face.rig, empty)
    i = EMOTIONS.index(table.emotion)
    old = face.baked
    arrays = []
    for name in ("displacements", "normal_deltas", "wrinkles", "blush", "pallor"):
        a = np.array(getattr(old, name))
        a[i] = getattr(one, name)[i]
        a.setflags(write=False)
        arrays.append(a)
    return dataclasses.replace(face, tables=tables, baked=Baked(*arrays))
