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
from collections import deque
from collections.abc import Callable, Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import TypeVar

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.feather as feather
from tqdm import tqdm

from analysis.aggregate import VERSION, SessionAggregate, fit_parts, load_aggregate, save
from analysis.cache import FOLDER
from analysis.contract import AXES, EMOTIONS
from analysis.fitmerge import FIT_VERSION, ProfileAccumulator
from analysis.load import Study, finished_trials, frames_frame, session_frames
from analysis.segments import Segments, session_segments
from analysis.trialmetrics import metrics_from_arrays

_N = tuple(f"n_{e}" for e in EMOTIONS)
_C = tuple(f"c_{e}" for e in EMOTIONS)
T = TypeVar("T")
R = TypeVar("R")
#: Sessions aggregated at once (threads: the CSV parse, the FFTs and most of numpy release
#: the GIL); memory holds at most this many sessions' frames.
WORKERS = min(2, os.cpu_count() or 1)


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


def _compute(
    folder: Path, key: tuple[str, str], trials: pd.DataFrame, columns: tuple[str, ...], cache: bool
) -> SessionAggregate | None:
    notes: list[str] = []
    table = session_frames(
        folder, finished_trials(folder), set(trials["trial"].tolist()), notes, columns, cache
    )
    if table is None or not table.num_rows:
        return SessionAggregate(pd.DataFrame(), {}, tuple(notes)) if table is not None else None
    order, seg = session_segments(*key, _column(table, "trial"), _column(table, "frame"))
    m, n, c = (_block(table, names, order) for names in (AXES, _N, _C))
    dt = _column(table, "dt", order).astype(np.float64)
    del table
    metrics = metrics_from_arrays(m.astype(np.float64), n, c, dt, seg)
    parts = fit_parts(n, c, dt, seg, _profiles(seg, trials))
    return SessionAggregate(metrics, parts, tuple(notes))


def _profiles(seg: Segments, trials: pd.DataFrame) -> np.ndarray:
    """:func:`analysis.trialmetrics.trial_profiles` within one session, whose frames hold
    only the trials of ``trials`` (one row per trial number): a lookup by trial number."""
    by_trial = dict(zip(trials["trial"].tolist(), trials["profile"].tolist(), strict=True))
    return np.array([by_trial[t] for t in seg.keys["trial"].tolist()], dtype=object)


def _column(table: pa.Table, name: str, order: np.ndarray | None = None) -> np.ndarray:
    values = table.column(name).to_numpy()
    return values if order is None else values[order]


def _block(table: pa.Table, names: tuple[str, ...], order: np.ndarray | None) -> np.ndarray:
    """The columns ``names`` as one (rows, k) float32 array, rows in ``order``."""
    out = np.empty((table.num_rows, len(names)), dtype=np.float32)
    for i, name in enumerate(names):
        out[:, i] = table.column(name).to_numpy()
    return out if order is None else out[order]


def _wanted(trials: pd.DataFrame) -> list[int]:
    return sorted(int(t) for t in trials["trial"])


def session_aggregate(
    study: Study, row: pd.Series, trials: pd.DataFrame, parts: bool = True
) -> SessionAggregate | None:
    """The aggregate of one session of ``study.sessions`` (cached when allowed; with
    ``parts=False`` a cached aggregate is read without its fit parts)."""
    folder, stream = Path(row["path"]), study.stream
    assert stream is not None
    path = aggregate_path(folder, _wanted(trials), stream.columns) if stream.cache else None
    if path is not None and path.exists():
        agg = load_aggregate(path, parts)
        if agg is not None:
            return agg
    agg = _compute(
        folder, (row["participant"], row["session"]), trials, stream.columns, stream.cache
    )
    if agg is not None and path is not None:
        for old in path.parent.glob("aggregates-*"):
            if old != path:
                old.unlink(missing_ok=True)
        save(agg, path)
    return agg


def _session_trials(study: Study) -> list[tuple[pd.Series, pd.DataFrame]]:
    by_session = dict(tuple(study.trials.groupby(["participant", "session"], sort=False)))
    return [
        (row, by_session.get((row["participant"], row["session"]), study.trials.iloc[:0]))
        for _, row in study.sessions.iterrows()
    ]


def fits_cache_path(study: Study) -> Path | None:
    """Where the study's profile fits are cached: in the sessions' common folder, keyed by
    a hash of every session's aggregate key in order (None unless all are cached)."""
    if study.stream is None or not study.stream.cache or not len(study.sessions):
        return None
    keys = [f"v{VERSION}", f"fit{FIT_VERSION}"]
    for row, trials in _session_trials(study):
        path = aggregate_path(Path(row["path"]), _wanted(trials), study.stream.columns)
        if path is None:
            continue
        if not path.exists():
            return None
        keys.append(path.name)
    root = Path(os.path.commonpath(list(study.sessions["path"])))
    digest = hashlib.sha1("|".join(keys).encode()).hexdigest()[:16]  # noqa: S324 (a cache key)
    return root / FOLDER / f"profile-fits-{digest}.arrow"


@dataclass
class Merged:
    """Every session's per-trial metrics, the profiles' merged fit parts (empty when the
    fits come from the cache), the notes, and the cached fits (or None)."""

    metrics: pd.DataFrame
    profiles: dict[str, ProfileAccumulator]
    notes: list[str]
    fits: pd.DataFrame | None = None


def _read_fits(path: Path | None) -> pd.DataFrame | None:
    if path is None or not path.exists():
        return None
    with contextlib.suppress(OSError, pa.ArrowException):
        return feather.read_feather(path)
    return None


def _in_order(fn: Callable[[T], R], items: list[T], workers: int) -> Iterator[R]:
    """``map(fn, items)`` on ``workers`` threads, in order, at most ``workers`` ahead (so at
    most that many sessions' frames are in memory at once)."""
    if workers <= 1 or len(items) <= 1:
        yield from map(fn, items)
        return
    with ThreadPoolExecutor(workers) as pool:
        pending: deque[Future[R]] = deque()
        for item in items:
            pending.append(pool.submit(fn, item))
            if len(pending) >= workers:
                yield pending.popleft().result()
        while pending:
            yield pending.popleft().result()


def merged(study: Study, progress: bool = False, fit: bool = True) -> Merged:
    """Stream every session and merge its aggregate (its fit parts only when ``fit`` and
    the fits are not cached)."""
    fits = _read_fits(fits_cache_path(study)) if fit else None
    parts = fit and fits is None
    metrics, notes = [], []
    profiles: dict[str, ProfileAccumulator] = {}
    items = _session_trials(study)

    def one(item: tuple[pd.Series, pd.DataFrame]) -> SessionAggregate | None:
        return session_aggregate(study, item[0], item[1], parts)

    for agg in tqdm(
        _in_order(one, items, WORKERS),
        total=len(items),
        desc="frames",
        unit="session",
        disable=not progress,
    ):
        if agg is None:
            continue
        notes += agg.notes
        if len(agg.metrics):
            metrics.append(agg.metrics)
        for name, part in agg.parts.items():
            profiles.setdefault(name, ProfileAccumulator()).add(part)
    table = pd.concat(metrics, ignore_index=True) if metrics else pd.DataFrame()
    return Merged(table, profiles, notes, fits)


def example_frames(study: Study, participant: str, session: str, trial: int) -> pd.DataFrame:
    """The frames of one trial (read again from its session's cache or CSV)."""
    assert study.stream is not None
    row = study.sessions[
        (study.sessions["participant"] == participant) & (study.sessions["session"] == session)
    ].iloc[0]
    table = session_frames(
        Path(row["path"]), {trial}, {trial}, [], study.stream.columns, study.stream.cache
    )
    assert table is not None
    frames = frames_frame([table], [(participant, session)])
    frames = frames[frames["trial"] == trial].reset_index(drop=True)
    return frames.sort_values("frame", kind="stable", ignore_index=True) if len(frames) else frames


def fit_tables(study: Study, state: Merged) -> pd.DataFrame:
    """``profile_fits``: one block of eight emotion rows per profile; cached (see
    :func:`fits_cache_path`) when every session's aggregate is."""
    if state.fits is not None:
        return state.fits
    table = _fit_all(state.profiles)
    path = fits_cache_path(study)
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
