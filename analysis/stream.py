"""Frames one session at a time: per-session aggregates, cached, merged into the tables.

For a study loaded with ``frames="stream"``, :func:`stream_tables` reads each session's
frames (from its Arrow cache or frames.csv), reduces them to a
:class:`~analysis.aggregate.SessionAggregate`, drops the frames and merges the aggregate:
memory holds one session's frames plus bounded accumulators. The aggregate is cached as
``<session>/analysis-cache/aggregates-<key>.bin``, the key a hash of frames.csv's and
trials.csv's size and modification time, the trials wanted (practice or not), the columns and the
aggregate's version; a re-run then reads only those small files.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
import pyarrow as pa
import pyarrow.feather as feather
from tqdm import tqdm

from analysis.aggregate import VERSION, SessionAggregate, fit_parts, load_aggregate, save
from analysis.cache import FOLDER
from analysis.fitmerge import ProfileAccumulator
from analysis.load import Study, finished_trials, frames_frame, session_frames
from analysis.segments import segment
from analysis.trialmetrics import frame_arrays, raw_metrics, trial_profiles


def aggregate_path(folder: Path, wanted: list[int], columns: tuple[str, ...]) -> Path | None:
    """Where the session's aggregate of the ``wanted`` trials is cached (None without
    frames.csv)."""
    parts = [f"v{VERSION}", ",".join(map(str, wanted)), ",".join(columns)]
    for name in ("frames.csv", "trials.csv"):
        try:
            st = os.stat(folder / name)
        except OSError:
            return None
        parts.append(f"{name}:{st.st_size}:{st.st_mtime_ns}")
    key = hashlib.sha1("|".join(parts).encode()).hexdigest()[:16]  # noqa: S324 (a cache key)
    return folder / FOLDER / f"aggregates-{key}.bin"


def _compute(folder: Path, key: tuple[str, str], trials: pd.DataFrame, columns: tuple[str, ...],
             cache: bool) -> SessionAggregate | None:
    notes: list[str] = []
    table = session_frames(folder, finished_trials(folder), set(trials["trial"].tolist()),
                           notes, columns, cache)
    if table is None or not table.num_rows:
        return SessionAggregate(pd.DataFrame(), {}, tuple(notes)) if table is not None else None
    frames, seg = segment(frames_frame([table], [key]))
    del table
    n, c, dt = frame_arrays(frames)
    metrics = raw_metrics(frames, seg)
    parts = fit_parts(n, c, dt, seg, trial_profiles(seg.keys, trials))
    return SessionAggregate(metrics, parts, tuple(notes))


def session_aggregate(study: Study, row: pd.Series, trials: pd.DataFrame
                      ) -> SessionAggregate | None:
    """The aggregate of one session of ``study.sessions`` (cached when allowed)."""
    folder, stream = Path(row["path"]), study.stream
    assert stream is not None
    wanted = sorted(int(t) for t in trials["trial"])
    path = aggregate_path(folder, wanted, stream.columns) if stream.cache else None
    if path is not None and path.exists():
        agg = load_aggregate(path)
        if agg is not None:
            return agg
    agg = _compute(folder, (row["participant"], row["session"]), trials, stream.columns,
                   stream.cache)
    if agg is not None and path is not None:
        for old in path.parent.glob("aggregates-*"):
            if old != path:
                old.unlink(missing_ok=True)
        save(agg, path)
    return agg


def aggregates(study: Study, progress: bool = False
               ) -> Iterator[tuple[pd.Series, SessionAggregate]]:
    """Each session's aggregate, in the order of ``study.sessions``."""
    by_session = dict(tuple(study.trials.groupby(["participant", "session"], sort=False)))
    rows = [row for _, row in study.sessions.iterrows()]
    for row in tqdm(rows, desc="frames", unit="session", disable=not progress):
        trials = by_session.get((row["participant"], row["session"]), study.trials.iloc[:0])
        agg = session_aggregate(study, row, trials)
        if agg is not None:
            yield row, agg


@dataclass
class Merged:
    """Every session's per-trial metrics, the profiles' merged fit parts, the notes, and
    the aggregates' cache keys (None when a session's aggregate is not cached)."""

    metrics: pd.DataFrame
    profiles: dict[str, ProfileAccumulator]
    notes: list[str]
    keys: list[str] | None


def merged(study: Study, progress: bool = False) -> Merged:
    """Stream every session and merge its aggregate."""
    metrics, notes = [], []
    profiles: dict[str, ProfileAccumulator] = {}
    keys: list[str] | None = []
    for row, agg in aggregates(study, progress):
        path = _cached_path(study, row)
        keys = keys + [path.name] if keys is not None and path is not None else None
        notes += agg.notes
        if len(agg.metrics):
            metrics.append(agg.metrics)
        for name, part in agg.parts.items():
            profiles.setdefault(name, ProfileAccumulator()).add(part)
    table = pd.concat(metrics, ignore_index=True) if metrics else pd.DataFrame()
    return Merged(table, profiles, notes, keys)


def _cached_path(study: Study, row: pd.Series) -> Path | None:
    assert study.stream is not None
    if not study.stream.cache:
        return None
    trials = study.trials[(study.trials["participant"] == row["participant"])
                          & (study.trials["session"] == row["session"])]
    path = aggregate_path(Path(row["path"]), sorted(int(t) for t in trials["trial"]),
                          study.stream.columns)
    return path if path is not None and path.exists() else None


def example_frames(study: Study, participant: str, session: str, trial: int
                   ) -> pd.DataFrame:
    """The frames of one trial (read again from its session's cache or CSV)."""
    assert study.stream is not None
    row = study.sessions[(study.sessions["participant"] == participant)
                         & (study.sessions["session"] == session)].iloc[0]
    table = session_frames(Path(row["path"]), {trial}, {trial}, [], study.stream.columns,
                           study.stream.cache)
    assert table is not None
    frames = frames_frame([table], [(participant, session)])
    frames = frames[frames["trial"] == trial].reset_index(drop=True)
    return frames.sort_values("frame", kind="stable", ignore_index=True) if len(frames) \
        else frames


def fit_tables(study: Study, state: Merged) -> pd.DataFrame:
    """``profile_fits``: one block of eight emotion rows per profile.

    When every session's aggregate is cached, the table is cached too, in the sessions'
    common folder (``analysis-cache/profile-fits-<key>.arrow``, the key a hash of the
    aggregates' keys in order), so that a re-run does not fit again.
    """
    path = None
    if state.keys is not None and len(study.sessions):
        root = Path(os.path.commonpath(list(study.sessions["path"])))
        digest = hashlib.sha1("|".join([f"v{VERSION}", *state.keys]).encode()).hexdigest()
        path = root / FOLDER / f"profile-fits-{digest[:16]}.arrow"  # noqa: S324 (a cache key)
        with contextlib.suppress(OSError, pa.ArrowException):
            return feather.read_feather(path)
    table = _fit_all(state.profiles)
    if path is not None:
        with contextlib.suppress(OSError, pa.ArrowException):
            path.parent.mkdir(exist_ok=True)
            for old in path.parent.glob("profile-fits-*"):
                old.unlink(missing_ok=True)
            feather.write_feather(table, path, compression="uncompressed")
    return table


def _fit_all(profiles: dict[str, ProfileAccumulator]) -> pd.DataFrame:
    parts = []
    for name, acc in profiles.items():
        table = acc.fit()
        table.insert(0, "profile", name)
        parts.append(table)
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()

