"""Frames one session at a time: per-session aggregates, cached, merged into the tables.

For a study loaded with ``frames="stream"``, :func:`stream_tables` reads each session's
frames (from its Arrow cache or frames.csv), reduces them to a
:class:`~analysis.aggregate.SessionAggregate`, drops the frames and merges the aggregate:
memory holds one session's frames plus bounded accumulators. The aggregate is cached as
``<session>/analysis-cache/aggregates-<key>.npz``, the key a hash of frames.csv's and
trials.csv's size and modification time, the trials wanted (practice or not), the columns and the
aggregate's version; a re-run then reads only those small files.
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Iterator
from pathlib import Path

import pandas as pd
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
    return folder / FOLDER / f"aggregates-{key}.npz"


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


def merged(study: Study, progress: bool = False
           ) -> tuple[pd.DataFrame, dict[str, ProfileAccumulator], list[str]]:
    """Per-trial metrics of every session, the profiles' merged fit parts, and notes."""
    metrics, notes = [], []
    profiles: dict[str, ProfileAccumulator] = {}
    for _, agg in aggregates(study, progress):
        notes += agg.notes
        if len(agg.metrics):
            metrics.append(agg.metrics)
        for name, part in agg.parts.items():
            profiles.setdefault(name, ProfileAccumulator()).add(part)
    table = pd.concat(metrics, ignore_index=True) if metrics else pd.DataFrame()
    return table, profiles, notes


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


def fit_tables(profiles: dict[str, ProfileAccumulator]) -> pd.DataFrame:
    """``profile_fits``: one block of eight emotion rows per profile."""
    parts = []
    for name, acc in profiles.items():
        table = acc.fit()
        table.insert(0, "profile", name)
        parts.append(table)
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()

