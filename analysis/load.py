"""Find session folders under a path and load them into tidy tables."""

from __future__ import annotations

import sys
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.compute as pc
from tqdm import tqdm

from analysis.contract import AXES, EMOTIONS, FRAME_COLUMNS, TRIAL_COLUMNS
from analysis.errors import DataError
from analysis.provenance import choose, protocol_notes, provenance
from analysis.readers import (
    Question,
    read_agents,
    read_frames,
    read_questions,
    read_session_json,
    read_trials_raw,
    typed_trials,
)

#: The frames.csv columns that :func:`analysis.analyse` uses.
ANALYSIS_COLUMNS: tuple[str, ...] = (
    ("trial", "frame", "time", "dt", *AXES)
    + tuple(f"n_{e}" for e in EMOTIONS)
    + tuple(f"c_{e}" for e in EMOTIONS)
)


@dataclass(frozen=True)
class FrameStream:
    """How :func:`analysis.analyse` reads the frames of a study loaded with
    ``frames="stream"``: one session at a time, from each session's ``path``."""

    columns: tuple[str, ...] = ANALYSIS_COLUMNS
    cache: bool = True


@dataclass(frozen=True)
class Study:
    """Everything loaded from a set of session folders.

    Attributes
    ----------
    sessions : pandas.DataFrame
        One row per session: ``participant, session, protocol, status, flagged,
        n_trials, ...`` (``flagged`` is true for aborted, crashed or running sessions).
    trials : pandas.DataFrame
        One row per finished trial: ``participant, session, session_status`` and
        the ``trials.csv`` columns, typed (``practice`` bool, answers of slider and
        Likert questions float, choice answers str).
    frames : pandas.DataFrame or None
        ``participant, session`` (categorical) and the ``frames.csv`` columns
        (float32 values, float64 times), or None when no session has frames.csv.
    questions : tuple of Question
        The questions of the protocols (or inferred from trials.csv without one).
    notes : tuple of str
        What the loader dropped, flagged or guessed.
    attributes : tuple of str
        Agent attributes in ``trials`` beside profile and agent: ``face`` and any label
        the protocol's agents carry (from trials.csv when it has them, else from each
        session's protocol.yaml).
    stream : FrameStream or None
        Set when loaded with ``frames="stream"`` (``frames`` is then None): the frames are
        read one session at a time by :func:`analysis.analyse`.
    """

    sessions: pd.DataFrame
    trials: pd.DataFrame
    frames: pd.DataFrame | None
    questions: tuple[Question, ...]
    notes: tuple[str, ...]
    attributes: tuple[str, ...] = ()
    stream: FrameStream | None = None

    def question(self, qid: str) -> Question | None:
        """The question with id ``qid``, or None."""
        return next((q for q in self.questions if q.id == qid), None)


def find_sessions(path: str | Path) -> list[Path]:
    """Every session folder (a folder holding ``session.json``) at or under ``path``.

    Raises
    ------
    DataError
        When ``path`` does not exist or holds no session folder.
    """
    root = Path(path)
    if not root.exists():
        raise DataError(
            str(root), "expected a session folder or a folder of them, found nothing at this path"
        )
    if root.is_file():
        if root.name == "session.json":
            return [root.parent]
        raise DataError(str(root), "expected a folder (or its session.json), found a file")
    if (root / "session.json").exists():
        return [root]
    found = sorted(p.parent for p in root.rglob("session.json"))
    if not found:
        hint = " (it has trials.csv but no session.json)" if (root / "trials.csv").exists() else ""
        raise DataError(
            str(root),
            "expected session folders (each with session.json, as in "
            f"data/<protocol>/sub-<id>/ses-<n>/), found none{hint}",
        )
    return found


def _answer_kinds(
    header: list[str], rows: list[list[str]], questions: tuple[Question, ...] | None
) -> tuple[dict, tuple[Question, ...]]:
    if questions is not None:
        kinds = {q.id: "float" if q.type in ("slider", "likert") else "str" for q in questions}
        return kinds, questions
    inferred = []
    kinds = {}
    for j, name in enumerate(header):
        if name in TRIAL_COLUMNS or f"{name}_rt" not in header:
            continue
        values = [r[j] for r in rows if r[j] != ""]
        try:
            [float(v) for v in values]
            numeric = bool(values)
        except ValueError:
            numeric = False
        kinds[name] = "float" if numeric else "str"
        inferred.append(Question(name, "slider" if numeric else "choice"))
    return kinds, tuple(inferred)


def _check_questions(path: Path, header: list[str], questions: tuple[Question, ...]) -> None:
    for q in questions:
        if q.id not in header:
            raise DataError(
                str(path),
                f"protocol.yaml declares question {q.id!r}; expected a column {q.id!r}, found none",
                1,
            )


def _load_session(
    folder: Path,
    meta: dict,
    notes: list[str],
    practice: bool,
    frames: bool,
    columns: tuple[str, ...],
    cache: bool = True,
):
    trials_path = folder / "trials.csv"
    if not trials_path.exists():
        raise DataError(
            str(trials_path), "expected trials.csv in every session folder, found no such file"
        )
    proto_path = folder / "protocol.yaml"
    questions = read_questions(proto_path) if proto_path.exists() else None
    header, rows = read_trials_raw(trials_path, notes)
    if questions is not None:
        _check_questions(trials_path, header, questions)
    kinds, questions = _answer_kinds(header, rows, questions)
    trials = typed_trials(trials_path, header, rows, kinds)
    if proto_path.exists():
        _add_agent_attributes(trials, read_agents(proto_path))
    finished = set(trials["trial"].tolist())
    if not practice:
        trials = trials[~trials["practice"]].reset_index(drop=True)
    table = None
    if frames:
        table = session_frames(
            folder, finished, set(trials["trial"].tolist()), notes, columns, cache
        )
    return trials, table, questions, proto_path.exists()


def session_frames(
    folder: Path,
    finished: set[int],
    wanted: set[int],
    notes: list[str],
    columns: tuple[str, ...] = FRAME_COLUMNS,
    cache: bool = True,
) -> pa.Table | None:
    """The frames of one session's ``wanted`` trials (None without frames.csv).

    Rows with missing values are left out, and frames of trials that are not
    ``finished`` (not in trials.csv), with notes.
    """
    frames_path = folder / "frames.csv"
    if not frames_path.exists():
        return None
    table = _drop_missing(read_frames(frames_path, notes, columns, cache), frames_path, notes)
    logged = set(pc.unique(table["trial"]).to_pylist())
    if logged - finished:
        notes.append(
            f"{frames_path}: frames of trial(s) "
            f"{', '.join(map(str, sorted(logged - finished)))} left out: not in "
            "trials.csv (unfinished)"
        )
    if not logged <= wanted:
        keep = pc.is_in(table["trial"], pa.array(sorted(wanted), pa.int32()))
        table = table.filter(keep)
    return table


def finished_trials(folder: Path) -> set[int]:
    """The trial numbers of a session's trials.csv (every row, practice included)."""
    header, rows = read_trials_raw(folder / "trials.csv", [])
    col = header.index("trial")
    return {int(r[col]) for r in rows}


def _drop_missing(table: pa.Table, path: Path, notes: list[str]) -> pa.Table:
    """Frame rows with an empty or NaN value are left out, with a note counting them."""
    keep = None
    for name in table.column_names:
        col = table[name]
        ok = pc.is_valid(col)
        if pa.types.is_floating(col.type):
            ok = pc.and_(ok, pc.invert(pc.is_nan(col)))
        keep = ok if keep is None else pc.and_(keep, ok)
    if keep is None:
        return table
    bad = len(table) - pc.sum(keep).as_py() if len(table) else 0
    if not bad:
        return table
    notes.append(f"{path}: {bad} frame row(s) with empty or NaN values left out")
    return table.filter(keep)


def _add_agent_attributes(trials: pd.DataFrame, agents: dict[str, dict[str, str]]) -> None:
    """Columns for the agents' attributes (face, labels) that trials.csv does not have."""
    names = list(dict.fromkeys(k for attrs in agents.values() for k in attrs))
    for name in names:
        if name in trials or name in TRIAL_COLUMNS:
            continue
        values = {label: attrs.get(name) for label, attrs in agents.items()}
        trials[name] = pd.Series(trials["agent"].map(values), dtype="str")


def _session_row(meta: dict, folder: Path, n_trials: int) -> dict:
    raw_proto = meta.get("protocol")
    proto = raw_proto if isinstance(raw_proto, dict) else {}
    return {
        "participant": str(meta["participant"]),
        "session": str(meta["session"]),
        "protocol": str(proto.get("name", meta.get("protocol", ""))),
        "protocol_sha256": str(proto.get("sha256", "")),
        "status": meta["status"],
        "flagged": meta["status"] != "complete",
        "n_trials": n_trials,
        "start": meta.get("start"),
        "end": meta.get("end"),
        "refresh_rate": meta.get("refresh_rate"),
        "dropped_frames": meta.get("dropped_frames"),
        "seed": meta.get("seed"),
        **provenance(meta),
        "path": str(folder),
    }


def _merge_questions(found: list[tuple[Question, ...]], notes: list[str]) -> tuple:
    merged: dict[str, Question] = {}
    for qs in found:
        for q in qs:
            if q.id in merged and merged[q.id] != q:
                notes.append(
                    f"question {q.id!r} differs between sessions; using its first definition"
                )
            merged.setdefault(q.id, q)
    return tuple(merged.values())


def frames_frame(tables: list[pa.Table], keys: list[tuple[str, str]]) -> pd.DataFrame:
    lengths = np.array([t.num_rows for t in tables])
    frames = pa.concat_tables(tables).to_pandas(split_blocks=True, self_destruct=True)
    for i, name in enumerate(("participant", "session")):
        labels = [k[i] for k in keys]
        cats = list(dict.fromkeys(labels))
        codes = np.repeat(np.array([cats.index(v) for v in labels], dtype=np.int32), lengths)
        frames.insert(i, name, pd.Categorical.from_codes(codes, categories=cats))
    return frames


def _frame_columns(wanted: Iterable[str] | None) -> tuple[str, ...]:
    if wanted is None:
        return FRAME_COLUMNS
    unknown = [c for c in wanted if c not in FRAME_COLUMNS]
    if unknown:
        raise ValueError(f"frame_columns: not frames.csv columns: {', '.join(unknown)}")
    return tuple(c for c in FRAME_COLUMNS if c in set(wanted) | {"trial", "frame"})


def load(
    path: str | Path,
    *,
    practice: bool = False,
    frames: bool | str = True,
    frame_columns: tuple[str, ...] | None = None,
    progress: bool | None = None,
    include_simulated: bool = False,
    cache: bool = True,
) -> Study:
    """Load every session folder at or under ``path``.

    Parameters
    ----------
    path : str or Path
        A session folder, a folder of them (searched recursively), or a session.json.
    practice : bool, default False
        Keep practice trials (they are dropped by default).
    frames : bool or "stream", default True
        Read frames.csv where present (False: recognition and ratings only, faster).
        ``"stream"``: do not hold the frames; :func:`analysis.analyse` reads them one
        session at a time and keeps per-session aggregates (memory flat in the number of
        sessions; what ``padlab analyse`` does).
    frame_columns : tuple of str, optional
        Keep only these frames.csv columns (``trial`` and ``frame`` always); every
        column is still checked. :data:`ANALYSIS_COLUMNS` is what :func:`analysis.analyse`
        needs, and parses about a third faster than all 36.
    progress : bool, optional
        Show a progress bar; by default when there are several sessions and
        stderr is a terminal.
    include_simulated : bool, default False
        Keep sessions of the simulated participant when the folder also holds real
        ones (a folder of simulated sessions only is always loaded, with a note).
    cache : bool, default True
        Read and write the parsed frames under each session's ``analysis-cache/``
        (:mod:`analysis.cache`); a re-analysis then skips CSV parsing.

    Returns
    -------
    Study
        Sessions, trials and frames tables, questions and notes.

    Raises
    ------
    DataError
        For a path without session folders, or a file that breaks the contract.
    """
    if frames not in (True, False, "stream"):
        raise ValueError(f"frames must be True, False or 'stream', found {frames!r}")
    folders = find_sessions(path)
    metas = [read_session_json(f / "session.json") for f in folders]
    keep, notes = choose(metas, include_simulated)
    folders = [f for f, k in zip(folders, keep, strict=True) if k]
    metas = [m for m, k in zip(metas, keep, strict=True) if k]
    show = progress if progress is not None else (len(folders) > 1 and sys.stderr.isatty())
    rows, trials, tables, keys, questions = [], [], [], [], []
    seen: dict[tuple[str, str], Path] = {}
    bar = tqdm(
        list(zip(folders, metas, strict=True)),
        desc="loading sessions",
        unit="session",
        disable=not show,
    )
    for folder, meta in bar:
        tr, table, qs, has_protocol = _load_session(
            folder, meta, notes, practice, frames is True, _frame_columns(frame_columns), cache
        )
        key = (str(meta["participant"]), str(meta["session"]))
        if key in seen:
            raise DataError(
                str(folder / "session.json"),
                f"participant {key[0]} session {key[1]} was already loaded from {seen[key]}",
            )
        seen[key] = folder
        if meta["status"] != "complete":
            notes.append(
                f"{folder}: session {meta['status']}; its {len(tr)} finished trials "
                "are included and flagged"
            )
        if not has_protocol:
            notes.append(f"{folder}: no protocol.yaml; question types inferred from trials.csv")
        rows.append(_session_row(meta, folder, len(tr)))
        tr.insert(0, "participant", key[0])
        tr.insert(1, "session", key[1])
        tr.insert(2, "session_status", meta["status"])
        trials.append(tr)
        questions.append(qs)
        if table is not None:
            tables.append(table)
            keys.append(key)
    all_trials = pd.concat(trials, ignore_index=True)
    for col in ("participant", "session", "session_status"):
        all_trials[col] = all_trials[col].astype("str")
    frames_df = frames_frame(tables, keys) if tables else None
    sessions = pd.DataFrame(rows)
    notes += protocol_notes(sessions)
    merged = _consistent_types(all_trials, _merge_questions(questions, notes), notes)
    stream = (
        FrameStream(_frame_columns(frame_columns or ANALYSIS_COLUMNS), cache)
        if frames == "stream"
        else None
    )
    return Study(
        sessions,
        all_trials,
        frames_df,
        merged,
        tuple(notes),
        _attributes(all_trials, merged),
        stream,
    )


def _consistent_types(
    trials: pd.DataFrame, questions: tuple[Question, ...], notes: list[str]
) -> tuple[Question, ...]:
    """A rating column that holds text in some sessions (types inferred without
    protocol.yaml) is analysed as text, with a note, instead of failing to average."""
    out = []
    for q in questions:
        column = trials[q.id] if q.id in trials else None
        if q.type in ("slider", "likert") and column is not None and column.dtype == object:
            numbers = pd.to_numeric(column, errors="coerce")
            text = sorted({str(v) for v in column[numbers.isna() & column.notna()]})
            if text:
                trials[q.id] = column.map(lambda v: None if pd.isna(v) else str(v)).astype("str")
                notes.append(
                    f"question {q.id!r}: numbers in some sessions, text in others "
                    f"(e.g. {text[0]!r}); analysed as text, so no rating statistics"
                )
                q = Question(q.id, "text")
            else:
                trials[q.id] = numbers
        out.append(q)
    return tuple(out)


def _attributes(trials: pd.DataFrame, questions: tuple[Question, ...]) -> tuple[str, ...]:
    own = {"participant", "session", "session_status", *TRIAL_COLUMNS}
    asked = {q.id for q in questions} | {f"{q.id}_rt" for q in questions}
    return tuple(
        c for c in trials.columns if c not in own and c not in asked and not c.endswith("_rt")
    )
