"""Read one trial of a session folder for replay: its frames and the face it used.

Works on any folder that follows the data contract (docs/data-format.md), including a
crashed session that was recovered: a torn last line is ignored, a trial that
was restarted keeps its last attempt (a new attempt starts at ``frame == 0``),
and a trial missing from ``trials.csv`` is still found in ``frames.csv``.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

from experiment.files.errors import UsageError
from experiment.model.pad import AXES, EMOTIONS
from experiment.record import LIFE_COLUMNS

C_COLUMNS = tuple(f"c_{e}" for e in EMOTIONS)
N_COLUMNS = tuple(f"n_{e}" for e in EMOTIONS)
NEEDED = ("trial", "frame", "time", "dt", *AXES, *N_COLUMNS, *C_COLUMNS)
DEFAULT_FACE = "default"


@dataclass(frozen=True)
class TrialFrames:
    """The recorded frames of one trial (arrays in recording order) and what was shown."""

    trial: int
    frame: np.ndarray  # (n,) int
    time: np.ndarray  # (n,) flip times, s, session clock
    dt: np.ndarray  # (n,)
    pad: np.ndarray  # (n, 3) pleasure, arousal, dominance
    n: np.ndarray  # (n, 8)
    c: np.ndarray  # (n, 8)
    life: np.ndarray  # (n, 4) blink, gaze yaw, gaze pitch, head pitch (0 before life existed)
    profile: str
    agent: str
    face: str
    note: str = ""  # why the face is a guess, when it is one

    @property
    def duration(self) -> float:
        return float(self.time[-1] - self.time[0]) if len(self.time) else 0.0


def check_session_dir(folder: Path) -> None:
    """UsageError unless ``folder`` looks like a session folder."""
    if not folder.is_dir():
        raise UsageError(f"{folder}: no such session folder")
    missing = [n for n in ("session.json", "frames.csv") if not (folder / n).is_file()]
    if missing:
        inside = sorted(p.name for p in folder.iterdir() if (p / "session.json").is_file())
        hint = f"; session folders in it: {', '.join(inside)}" if inside else ""
        raise UsageError(
            f"{folder} is not a PADlab session folder (no {' or '.join(missing)}){hint}"
        )


def read_frames(folder: Path) -> pd.DataFrame:
    """frames.csv with the columns replay needs; torn or incomplete rows dropped."""
    path = folder / "frames.csv"
    try:
        table = pd.read_csv(path, on_bad_lines="skip", low_memory=False, encoding_errors="replace")
    except pd.errors.EmptyDataError:
        raise UsageError(f"{path} is empty") from None
    missing = [c for c in NEEDED if c not in table.columns]
    if missing:
        raise UsageError(f"{path}: missing column(s) {', '.join(missing)}")
    return clean_frames(table.loc[:, _columns(table)])


def _columns(table: pd.DataFrame) -> list[str]:
    """NEEDED, and the agent-life columns when the session has them (older ones do not)."""
    life = list(LIFE_COLUMNS) if all(c in table.columns for c in LIFE_COLUMNS) else []
    return list(NEEDED) + life


def clean_frames(table: pd.DataFrame) -> pd.DataFrame:
    """Only sound rows: numbers everywhere (dt may be empty), finite, whole trial and frame
    numbers, no exact duplicates. A torn line parses with NaN in its last columns."""
    table = table.apply(pd.to_numeric, errors="coerce").replace([np.inf, -np.inf], np.nan)
    table = table.dropna(subset=[c for c in table.columns if c != "dt"])
    for col in ("trial", "frame"):
        v = table[col]
        table = table[(v == np.round(v)) & (v.abs() < 2**31)]
    return table.drop_duplicates(subset=["trial", "frame", "time"])


def read_journal_frames(folder: Path) -> pd.DataFrame:
    """frames.journal (the crash-safe frame log) as a frames table; empty if unreadable."""
    from experiment.datalog.journal import JournalError, read_journal
    from experiment.record import FRAME_COLUMNS

    path = folder / "frames.journal"
    try:
        records = read_journal(path)
    except (OSError, JournalError):
        return pd.DataFrame(columns=list(NEEDED))
    table = pd.DataFrame(records, columns=list(FRAME_COLUMNS))
    return clean_frames(table.loc[:, _columns(table)])


def last_attempt(rows: pd.DataFrame) -> pd.DataFrame:
    """The rows of a trial's last attempt (a new attempt starts at frame 0), in time order:
    a row whose time is not after every earlier row's is dropped."""
    starts = np.flatnonzero(rows["frame"].to_numpy() == 0)
    rows = rows.iloc[starts[-1] :] if len(starts) else rows
    t = rows["time"].to_numpy(dtype=np.float64)
    earlier = np.maximum.accumulate(np.r_[-np.inf, t[:-1]])
    return rows[t > earlier]


def read_trials(folder: Path) -> dict[int, dict[str, Any]]:
    """trials.csv rows by trial number (empty when the file is missing or empty)."""
    path = folder / "trials.csv"
    if not path.is_file():
        return {}
    try:
        table = pd.read_csv(
            path, on_bad_lines="skip", dtype=str, keep_default_na=False, encoding_errors="replace"
        )
    except pd.errors.EmptyDataError:
        return {}
    out: dict[int, dict[str, Any]] = {}
    for row in table.to_dict("records"):
        try:
            out[int(row["trial"])] = row
        except (KeyError, ValueError):
            continue
    return out


def read_agents(folder: Path) -> dict[str, dict[str, Any]]:
    """protocol.yaml's agents: label → {profile, face, ...} (empty when unreadable)."""
    path = folder / "protocol.yaml"
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    except (OSError, ValueError, yaml.YAMLError):  # ValueError: bytes that are not UTF-8
        return {}
    agents = data.get("agents") if isinstance(data, dict) else None
    if isinstance(agents, dict):
        return {str(k): v if isinstance(v, dict) else {} for k, v in agents.items()}
    if isinstance(agents, list):
        return {str(a.get("label")): a for a in agents if isinstance(a, dict)}
    return {}


def started_as(folder: Path, trial: int) -> dict[str, Any]:
    """The trial's ``trial_start`` event detail in events.csv (agent, profile, face), or {}."""
    path = folder / "events.csv"
    try:
        table = pd.read_csv(path, on_bad_lines="skip", dtype=str, keep_default_na=False)
        starts = table[(table["kind"] == "trial_start") & (table["trial"] == str(trial))]
        detail = json.loads(starts["detail"].iloc[-1]) if len(starts) else {}
    except (OSError, ValueError, KeyError, pd.errors.EmptyDataError):
        return {}
    return detail if isinstance(detail, dict) else {}


def which_face(agent: str, agents: dict[str, dict[str, Any]]) -> tuple[str, str]:
    """(face name, note): the agent's face, the only face in use, or the default."""
    if agent in agents:
        return str(agents[agent].get("face") or DEFAULT_FACE), ""
    faces = {str(a.get("face") or DEFAULT_FACE) for a in agents.values()}
    if len(faces) == 1:
        return faces.pop(), ""
    why = f"agent '{agent}' not in protocol.yaml" if agent else "trial not in trials.csv"
    return DEFAULT_FACE, f"{why}; using face '{DEFAULT_FACE}'"


def trial_rows(folder: Path, trial: int) -> tuple[pd.DataFrame, str]:
    """The frame rows of the trial's last attempt, and where they came from if not frames.csv.

    A killed session that was not recovered has its last trial only in the journal.
    """
    frames = read_frames(folder)
    if (frames["trial"] == trial).any():
        return last_attempt(frames[frames["trial"] == trial]), ""
    journal = read_journal_frames(folder)
    if (journal["trial"] == trial).any():
        return (
            last_attempt(journal[journal["trial"] == trial]),
            "frames read from frames.journal (session not recovered)",
        )
    available = sorted({int(t) for t in frames["trial"]} | {int(t) for t in journal["trial"]})
    listed = ", ".join(map(str, available)) or "none"
    raise UsageError(f"{folder} has no frames for trial {trial}; trials with frames: {listed}")


def load_trial(folder: str | Path, trial: int) -> TrialFrames:
    """The frames of ``trial`` in the session folder; UsageError naming the trials that exist."""
    folder = Path(folder)
    check_session_dir(folder)
    rows, source = trial_rows(folder, trial)
    row = read_trials(folder).get(trial) or started_as(folder, trial)
    agent, agents = str(row.get("agent", "")), read_agents(folder)
    if agent not in agents and row.get("face"):  # the trial_start event names the face
        face, note = str(row["face"]), ""
    else:
        face, note = which_face(agent, agents)
    note = "; ".join(x for x in (source, note) if x)
    return TrialFrames(
        trial=trial,
        frame=rows["frame"].to_numpy(dtype=np.int64),
        time=rows["time"].to_numpy(dtype=np.float64),
        dt=rows["dt"].to_numpy(dtype=np.float64),
        pad=rows[list(AXES)].to_numpy(dtype=np.float64),
        n=rows[list(N_COLUMNS)].to_numpy(dtype=np.float64),
        c=rows[list(C_COLUMNS)].to_numpy(dtype=np.float64),
        life=_life(rows),
        profile=str(row.get("profile", "")),
        agent=agent,
        face=face,
        note=note,
    )


def _life(rows: pd.DataFrame) -> np.ndarray:
    """The (n, 4) agent-life values of the rows (zeros for a session without them)."""
    if all(c in rows.columns for c in LIFE_COLUMNS):
        return rows[list(LIFE_COLUMNS)].to_numpy(dtype=np.float64)
    return np.zeros((len(rows), len(LIFE_COLUMNS)))


def session_label(folder: Path) -> str:
    """``protocol · sub-X · ses-Y`` from session.json, for titles (folder name if unreadable)."""
    try:
        info = json.loads((folder / "session.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return folder.name
    proto = info.get("protocol", "")
    if isinstance(proto, dict):
        proto = proto.get("name", "")
    return f"{proto} · sub-{info.get('participant', '?')} · ses-{info.get('session', '?')}"
