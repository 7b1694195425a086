"""``participants.tsv`` and ``participants.json`` at a protocol's data root (BIDS style).

One row per participant (``participant_id`` = ``sub-<ID>``), one column per
``participant_info`` field. :func:`record_participant` adds or updates one
participant's row: under an exclusive lock (``participants.tsv.lock``), it
reads the table, keeps every earlier row and every earlier column, and
replaces the file atomically (temporary file, fsync, rename), so a crash or
two sessions starting at once never lose a row.
"""

from __future__ import annotations

import csv
import io
import json
import os
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from experiment.datalog.sessionfile import write_json_atomic

ID_COLUMN = "participant_id"


def participant_id(participant: str) -> str:
    """The BIDS ``participant_id``: ``sub-<ID>`` (an ID given as ``sub-07`` stays so)."""
    return participant if participant.startswith("sub-") else f"sub-{participant}"


def record_participant(
    root: Path, participant: str, values: Mapping[str, Any], fields: Sequence[Any]
) -> Path:
    """Add or update ``participant``'s row of ``root/participants.tsv``; returns its path.

    ``fields`` are the protocol's ``InfoField`` objects (they describe the
    columns in ``participants.json``); empty values do not erase earlier ones.
    """
    root = Path(root)
    root.mkdir(parents=True, exist_ok=True)
    tsv = root / "participants.tsv"
    with _locked(root / "participants.tsv.lock"):
        header, rows = read_table(tsv)
        columns = [ID_COLUMN] + [c for c in header if c != ID_COLUMN]
        columns += [f.id for f in fields if f.id not in columns]
        pid = participant_id(participant)
        row = next((r for r in rows if r.get(ID_COLUMN) == pid), None)
        if row is None:
            row = {ID_COLUMN: pid}
            rows.append(row)
        row.update({k: _cell(v) for k, v in values.items() if v is not None and v != ""})
        _write_text_atomic(tsv, _table_text(columns, rows))
        _update_sidecar(root / "participants.json", fields)
    return tsv


def read_table(path: Path) -> tuple[list[str], list[dict[str, str]]]:
    """Header and rows of a TSV file (empty when it does not exist)."""
    if not path.exists():
        return [], []
    reader = csv.reader(io.StringIO(path.read_text(encoding="utf-8")), delimiter="\t")
    lines = [r for r in reader if r]
    if not lines:
        return [], []
    header = lines[0]
    return header, [dict(zip(header, r, strict=False)) for r in lines[1:]]


def _cell(value: Any) -> str:
    return str(value).replace("\t", " ").replace("\n", " ")


def _table_text(columns: list[str], rows: list[dict[str, str]]) -> str:
    """BIDS TSV: tab-separated, ``n/a`` for a missing value."""
    lines = ["\t".join(columns)]
    lines += ["\t".join(r.get(c) or "n/a" for c in columns) for r in rows]
    return "\n".join(lines) + "\n"


def _update_sidecar(path: Path, fields: Sequence[Any]) -> None:
    """participants.json: a description of each column (earlier entries kept)."""
    data: dict[str, Any] = {}
    if path.exists():
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError):
            data = {}
    data.setdefault(ID_COLUMN, {"Description": "participant ID (sub-<ID>), as given to padlab"})
    for f in fields:
        entry: dict[str, Any] = {"Description": f.description or f.label or f.id, "Type": f.type}
        if f.choices:
            entry["Levels"] = {c: c for c in f.choices}
        if f.min is not None or f.max is not None:
            entry["Range"] = [f.min, f.max]
        data[f.id] = entry
    write_json_atomic(path, data)


def _write_text_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    with open(tmp, "w", encoding="utf-8", newline="") as fh:
        fh.write(text)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


@contextmanager
def _locked(path: Path) -> Iterator[None]:
    """An exclusive ``flock`` on ``path`` (a no-op where fcntl does not exist)."""
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        try:
            import fcntl
        except ImportError:  # Windows: the atomic replace still keeps the file whole
            yield
            return
        fcntl.flock(fd, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fd, fcntl.LOCK_UN)
    finally:
        os.close(fd)
