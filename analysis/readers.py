"""Readers for the files of one session folder, each checking the contract.

Every problem raises :class:`~analysis.errors.DataError` naming the file (and
line where one applies), what was expected and what was found. A last line cut
short by a crash (no final newline and fewer fields than the header) is dropped
and reported through the returned notes.
"""

from __future__ import annotations

import csv
import io
import json
import os
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.csv as pacsv
import yaml

from analysis.cache import read_cached, write_cached
from analysis.contract import (
    FRAME_COLUMNS,
    LIFE_COLUMNS,
    QUESTION_TYPES,
    STATUSES,
    TRIAL_COLUMNS,
)
from analysis.errors import DataError

_INT_COLUMNS = ("trial", "n_frames", "dropped_frames")
_FLOAT_COLUMNS = ("start_time", "end_time", "duration")
_TRUE = {"1", "true", "yes"}
_FALSE = {"0", "false", "no"}


@dataclass(frozen=True)
class Question:
    """One question of a protocol, as far as the analysis needs it.

    ``options`` are the option ids of a choice question (in protocol order),
    ``labels`` their labels; ``low``/``high`` the ends of a slider or Likert scale
    (a Likert scale of ``points`` runs from 1 to ``points``); ``prompt`` the text
    the participant read.
    """

    id: str
    type: str
    options: tuple[str, ...] = ()
    labels: tuple[str, ...] = ()
    low: float | None = None
    high: float | None = None
    prompt: str = ""


def read_session_json(path: Path) -> dict:
    """Read ``session.json``; requires ``participant``, ``session`` and a valid ``status``."""
    try:
        meta = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise DataError(
            str(path), f"expected JSON, found a syntax error: {exc.msg}", exc.lineno
        ) from None
    if not isinstance(meta, dict):
        raise DataError(str(path), f"expected a JSON object, found {type(meta).__name__}")
    missing = [k for k in ("status", "participant", "session") if k not in meta]
    if missing:
        raise DataError(
            str(path), f"expected keys status, participant, session; missing: {', '.join(missing)}"
        )
    if meta["status"] not in STATUSES:
        raise DataError(
            str(path), f"expected status one of {', '.join(STATUSES)}, found {meta['status']!r}"
        )
    return meta


def _cut_partial_last_line(text: str, n_fields: int, path: Path, notes: list[str]) -> str:
    if text.endswith("\n") or "\n" not in text:
        return text
    head, last = text.rsplit("\n", 1)
    if len(next(csv.reader([last]), [])) < n_fields:
        notes.append(f"{path}: dropped a truncated last line ({last[:40]!r}...)")
        return head + "\n"
    return text


def read_trials_raw(path: Path, notes: list[str]) -> tuple[list[str], list[list[str]]]:
    """Header and rows of ``trials.csv`` as strings; checks the column count of every line."""
    text = path.read_text(encoding="utf-8")
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        raise DataError(str(path), "expected a header line, found an empty file", 1)
    header = rows[0]
    missing = [c for c in TRIAL_COLUMNS if c not in header]
    if missing:
        hint = " (this looks like frames.csv)" if "pleasure" in header else ""
        raise DataError(
            str(path),
            f"expected the trials.csv columns {', '.join(TRIAL_COLUMNS)}"
            f"; missing: {', '.join(missing)}{hint}",
            1,
        )
    text = _cut_partial_last_line(text, len(header), path, notes)
    rows = list(csv.reader(io.StringIO(text)))[1:]
    for i, row in enumerate(rows, start=2):
        if len(row) != len(header):
            raise DataError(str(path), f"expected {len(header)} fields, found {len(row)}", i)
    return header, drop_duplicate_trials(path, header, rows, notes)


def drop_duplicate_trials(
    path: Path, header: list[str], rows: list[list[str]], notes: list[str]
) -> list[list[str]]:
    """Drop repeated identical rows (with a note); two different rows of one trial are an error.

    A row written twice (a copy-paste, a resumed session merged by hand) would count its
    answer twice and break every per-trial join; it is kept once. Two rows with the same
    trial number but different content cannot be told apart, so they are refused.
    """
    col = header.index("trial")
    first: dict[str, tuple[int, list[str]]] = {}
    kept, dropped = [], []
    for line, row in enumerate(rows, start=2):
        key = row[col].strip()
        if key not in first:
            first[key] = (line, row)
            kept.append(row)
        elif first[key][1] == row:
            dropped.append(line)
        else:
            raise DataError(
                str(path),
                f"column 'trial': expected each trial once, found trial "
                f"{key} again with different values (first on line "
                f"{first[key][0]})",
                line,
            )
    if dropped:
        notes.append(
            f"{path}: {len(dropped)} duplicated row(s) dropped (line(s) "
            f"{', '.join(map(str, dropped))} repeat an earlier row exactly)"
        )
    return kept


def _convert(path: Path, name: str, values: list[str], kind: str) -> pd.Series:
    out: list[bool | int | float] = []
    for i, v in enumerate(values, start=2):
        s = v.strip()
        try:
            if kind == "bool":
                if s.lower() not in _TRUE | _FALSE:
                    raise ValueError
                out.append(s.lower() in _TRUE)
            elif kind == "int":
                out.append(int(s))
            else:
                out.append(float(s) if s else np.nan)
        except ValueError:
            expected = {"bool": "0/1 or true/false", "int": "an integer", "float": "a number"}
            raise DataError(
                str(path), f"column {name!r}: expected {expected[kind]}, found {v!r}", i
            ) from None
    dtype = {"bool": "bool", "int": "int64", "float": "float64"}[kind]
    return pd.Series(out, dtype=dtype)


def typed_trials(
    path: Path, header: list[str], rows: list[list[str]], kinds: dict[str, str]
) -> pd.DataFrame:
    """Build the trials table; ``kinds`` maps answer columns to ``'float'`` or ``'str'``."""
    cols = {name: [r[j] for r in rows] for j, name in enumerate(header)}
    out: dict[str, pd.Series] = {}
    for name, values in cols.items():
        kind = (
            "int"
            if name in _INT_COLUMNS
            else "bool"
            if name == "practice"
            else "float"
            if name in _FLOAT_COLUMNS or name.endswith("_rt")
            else kinds.get(name, "str")
        )
        if kind == "str":
            out[name] = pd.Series([v if v != "" else None for v in values], dtype="str")
        else:
            out[name] = _convert(path, name, values, kind)
    return pd.DataFrame(out)


_FRAME_TYPES = {c: pa.float32() for c in FRAME_COLUMNS}
_FRAME_TYPES.update(
    {
        "trial": pa.int32(),
        "frame": pa.int32(),
        "buttons": pa.int32(),
        "time": pa.float64(),
        "dt": pa.float64(),
        "input_time": pa.float64(),
    }
)


def _tail(path: Path, size: int = 65536) -> bytes:
    with open(path, "rb") as fh:
        fh.seek(max(os.path.getsize(path) - size, 0))
        return fh.read()


def read_frames(
    path: Path, notes: list[str], columns: tuple[str, ...] = FRAME_COLUMNS, cache: bool = True
) -> pa.Table:
    """Read ``frames.csv`` with pyarrow: float32 values, float64 times, int32 counters.

    The whole header is checked; only ``columns`` are converted and returned. With
    ``cache``, a columnar copy under ``analysis-cache/`` is used when it is current and
    written otherwise (:mod:`analysis.cache`).
    """
    with open(path, "rb") as fh:
        first = fh.readline().decode("utf-8", "replace").strip()
    header = tuple(h.strip().strip('"') for h in first.split(","))
    if header not in (FRAME_COLUMNS, FRAME_COLUMNS + LIFE_COLUMNS):  # life columns: optional
        missing = [c for c in FRAME_COLUMNS if c not in header]
        extra = [c for c in header if c not in FRAME_COLUMNS + LIFE_COLUMNS]
        what = (
            f"missing: {', '.join(missing)}"
            if missing
            else f"unexpected: {', '.join(extra)}"
            if extra
            else "the columns are out of order"
        )
        raise DataError(
            str(path),
            f"expected the {len(FRAME_COLUMNS)} frames.csv columns "
            f"trial, frame, time, ... c_admiration; {what}",
            1,
        )
    cached = read_cached(path, columns) if cache else None
    if cached is not None:
        if cached[1]:
            notes.append(f"{path}: dropped a truncated last line")
        return cached[0]
    table, truncated = _parse_frames(path, notes, columns, len(header))
    if cache:
        write_cached(path, table, truncated)
    return table


def _parse_frames(
    path: Path, notes: list[str], columns: tuple[str, ...], n_header: int
) -> tuple[pa.Table, bool]:
    source: str | pa.Buffer = str(path)
    truncated = False
    tail = _tail(path)
    if tail and not tail.endswith(b"\n"):
        last = tail.rsplit(b"\n", 1)[-1]
        if last.count(b",") + 1 < n_header:
            data = path.read_bytes()
            source = pa.py_buffer(data[: data.rfind(b"\n") + 1])
            notes.append(f"{path}: dropped a truncated last line")
            truncated = True
    convert = pacsv.ConvertOptions(
        column_types=_FRAME_TYPES, strings_can_be_null=False, include_columns=list(columns)
    )
    try:
        stream = pa.BufferReader(source) if isinstance(source, pa.Buffer) else source
        return pacsv.read_csv(stream, convert_options=convert), truncated
    except pa.ArrowInvalid as exc:
        msg = str(exc)
        col = re.search(r"column #(\d+)", msg)
        if col and int(col.group(1)) < len(FRAME_COLUMNS):
            msg = msg.replace(col.group(0), f"column {FRAME_COLUMNS[int(col.group(1))]!r}")
        raise DataError(
            str(path),
            f"expected {len(FRAME_COLUMNS)} numeric fields per line "
            f"(integers for trial, frame, buttons); {msg}",
        ) from None


def _number(value: object, where: str, path: Path) -> float | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise DataError(str(path), f"{where}: expected a number, found {value!r}")
    return float(value)


def _question(item: object, i: int, path: Path) -> Question:
    where = f"questions[{i}]"
    if not isinstance(item, dict) or "id" not in item or "type" not in item:
        raise DataError(str(path), f"{where}: expected a mapping with id and type, found {item!r}")
    qtype = str(item["type"])
    if qtype not in QUESTION_TYPES:
        raise DataError(
            str(path), f"{where}.type: expected one of {', '.join(QUESTION_TYPES)}, found {qtype!r}"
        )
    ids, labels = [], []
    for j, opt in enumerate(item.get("options") or ()):
        if isinstance(opt, dict) and "id" in opt:
            ids.append(str(opt["id"]))
            labels.append(str(opt.get("label", opt["id"])))
        elif isinstance(opt, (str, int)):
            ids.append(str(opt))
            labels.append(str(opt))
        else:
            raise DataError(
                str(path),
                f"{where}.options[{j}]: expected a mapping with id and label, found {opt!r}",
            )
    if qtype == "choice" and not ids:
        raise DataError(str(path), f"{where}: a choice question needs options, found none")
    raw_scale = item.get("scale")
    scale = raw_scale if isinstance(raw_scale, dict) else item
    low = _number(scale.get("min"), f"{where}.min", path)
    high = _number(scale.get("max"), f"{where}.max", path)
    if qtype == "likert" and high is None and scale.get("points") is not None:
        low, high = 1.0, _number(scale.get("points"), f"{where}.points", path)
    return Question(
        str(item["id"]), qtype, tuple(ids), tuple(labels), low, high, str(item.get("prompt") or "")
    )


def read_questions(path: Path) -> tuple[Question, ...]:
    """The ``questions:`` of a resolved ``protocol.yaml``."""
    data = _protocol_data(path)
    items = data.get("questions") or []
    if not isinstance(items, list):
        raise DataError(str(path), f"questions: expected a list, found {type(items).__name__}")
    return tuple(_question(item, i, path) for i, item in enumerate(items))


def read_agents(path: Path) -> dict[str, dict[str, str]]:
    """Each agent label's attributes from ``protocol.yaml``: ``face`` and any ``labels:``.

    ``agents: {A: {profile: slow, face: anna, labels: {gender: f}}}`` gives
    ``{"A": {"face": "anna", "gender": "f"}}`` (the profile is already a trials.csv
    column). An agent without a face has the default face.
    """
    agents = _protocol_data(path).get("agents") or {}
    if not isinstance(agents, dict):
        raise DataError(str(path), f"agents: expected a mapping, found {type(agents).__name__}")
    out: dict[str, dict[str, str]] = {}
    for label, item in agents.items():
        item = item if isinstance(item, dict) else {}
        attrs = {"face": str(item.get("face") or "default")}
        labels = item.get("labels") or {}
        if not isinstance(labels, dict):
            raise DataError(
                str(path),
                f"agents.{label}.labels: expected a mapping of "
                f"attribute to value, found {labels!r}",
            )
        attrs.update({str(k): str(v) for k, v in labels.items()})
        out[str(label)] = attrs
    return out


def _protocol_data(path: Path) -> dict:
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    try:
        data = yaml.load(path.read_text(encoding="utf-8"), Loader=loader)  # noqa: S506 (safe)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise DataError(
            str(path), f"expected YAML, found a syntax error: {exc}", mark.line + 1 if mark else 0
        ) from None
    if not isinstance(data, dict):
        raise DataError(str(path), f"expected a mapping, found {type(data).__name__}")
    return data
