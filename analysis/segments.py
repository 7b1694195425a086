"""The trials inside a frames table: contiguous row ranges, one per trial.

Per-trial metrics over millions of frames are computed with ``numpy.ufunc.reduceat``
over these ranges rather than with a pandas groupby.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd


@dataclass(frozen=True)
class Segments:
    """Row ranges of a frames table ordered by participant, session, trial and frame.

    ``starts`` and ``lengths`` are int64 arrays; ``keys`` has one row per trial
    (``participant, session, trial``) in the same order.
    """

    starts: np.ndarray
    lengths: np.ndarray
    keys: pd.DataFrame

    @property
    def first(self) -> np.ndarray:
        """Boolean row mask: the first frame of each trial."""
        mask = np.zeros(int(self.lengths.sum()), dtype=bool)
        mask[self.starts] = True
        return mask

    def row_ids(self) -> np.ndarray:
        """For each row, the index of its trial."""
        return np.repeat(np.arange(len(self.starts)), self.lengths)


def _codes(frames: pd.DataFrame, column: str) -> np.ndarray:
    col = frames[column]
    if isinstance(col.dtype, pd.CategoricalDtype):
        return col.cat.codes.to_numpy().astype(np.int64)
    return pd.factorize(col)[0].astype(np.int64)


def segment(frames: pd.DataFrame) -> tuple[pd.DataFrame, Segments]:
    """Order ``frames`` by trial (only if needed) and find each trial's rows.

    Returns
    -------
    (pandas.DataFrame, Segments)
        The frames (the same object when already ordered) and their segments.
    """
    key = (
        (_codes(frames, "participant") << 40)
        | (_codes(frames, "session") << 20)
        | frames["trial"].to_numpy().astype(np.int64)
    )
    order, starts, lengths = _runs(key, frames["frame"].to_numpy())
    if order is not None:
        frames = frames.iloc[order].reset_index(drop=True)
    keys = pd.DataFrame(
        {
            "participant": frames["participant"].to_numpy()[starts].astype(str),
            "session": frames["session"].to_numpy()[starts].astype(str),
            "trial": frames["trial"].to_numpy()[starts].astype(np.int64),
        }
    )
    return frames, Segments(starts, lengths, keys)


def session_segments(
    participant: str, session: str, trial: np.ndarray, frame: np.ndarray
) -> tuple[np.ndarray | None, Segments]:
    """:func:`segment` for the frames of one session given as arrays: the order that sorts
    the rows by trial and frame (None when they already are) and the segments of the rows
    so ordered."""
    trial = trial.astype(np.int64)
    order, starts, lengths = _runs(trial, frame)
    ordered = trial if order is None else trial[order]
    labels = np.empty(len(starts), dtype=object)
    keys = {}
    for name, value in (("participant", participant), ("session", session)):
        labels[:] = value
        keys[name] = labels.astype(str)
    keys["trial"] = ordered[starts]
    return order, Segments(starts, lengths, pd.DataFrame(keys))


def _runs(
    key: np.ndarray, frame_no: np.ndarray
) -> tuple[np.ndarray | None, np.ndarray, np.ndarray]:
    """The order that sorts the rows by ``key`` then ``frame_no`` (None when each key's rows
    are contiguous with increasing frames already), and the start and length of each key's
    run of rows in that order."""
    change = np.flatnonzero(key[1:] != key[:-1]) + 1
    boundary = np.zeros(max(len(key) - 1, 0), dtype=bool)
    boundary[change - 1] = True
    heads = key[np.concatenate([[0], change])] if len(key) else key
    ordered = len(np.unique(heads)) == len(heads) and bool(
        np.all((np.diff(frame_no) > 0) | boundary)
    )
    order = None
    if not ordered:
        order = np.lexsort((frame_no, key))
        key = key[order]
        change = np.flatnonzero(key[1:] != key[:-1]) + 1
    starts = np.concatenate([[0], change]).astype(np.int64)
    lengths = np.diff(np.concatenate([starts, [len(key)]])).astype(np.int64)
    return order, starts, lengths


def take_rows(seg: Segments, which: np.ndarray) -> tuple[np.ndarray, Segments]:
    """Row indices of the trials selected by the boolean mask ``which``, and their segments
    renumbered as if those rows were gathered into a new table."""
    starts, lengths = seg.starts[which], seg.lengths[which]
    offsets = np.cumsum(lengths) - lengths
    rows = np.repeat(starts - offsets, lengths) + np.arange(int(lengths.sum()))
    return rows, Segments(offsets.astype(np.int64), lengths, seg.keys[which].reset_index(drop=True))


def take(frames: pd.DataFrame, seg: Segments, which: np.ndarray) -> tuple[pd.DataFrame, Segments]:
    """The frames and segments of the trials selected by the boolean mask ``which``."""
    rows, sub = take_rows(seg, which)
    return frames.iloc[rows].reset_index(drop=True), sub
