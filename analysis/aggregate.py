"""What one session's frames contribute to the analysis, in a few hundred kilobytes.

:func:`session_aggregate` reduces the frames of one session to

* its per-trial metrics (:func:`analysis.trialmetrics.raw_metrics`), exactly;
* per profile, what the profile fit needs (:class:`ProfilePart`): the number of usable
  steps and the largest N per emotion (exact), an evenly spaced sample of at most
  :data:`SAMPLE_ROWS` frames (N, C, the rate r = dC / (6 dt), the second difference of
  C, dt), the :data:`TOP_ROWS` frames with the largest rise and with the largest fall
  per emotion (with the floor above which they are complete), and one check trial;
* the notes its frames gave (a truncated line, rows with missing values, ...).

:func:`save` / :func:`load_aggregate` store it as one small binary file (a JSON header,
then the arrays' bytes).
"""

from __future__ import annotations

import contextlib
import json
import mmap
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from analysis.segments import Segments, take_rows

SAMPLE_ROWS = 1024
TOP_ROWS = 128
_MAGIC = b"PADLAB-AGG\n"
VERSION = 1  # bump when an aggregate or the streamed fit changes: old cache files are ignored


@dataclass(frozen=True)
class Extremes:
    """Per emotion (columns), the frames with the largest ``value`` (rows); complete above
    ``floor``."""

    value: np.ndarray
    n: np.ndarray
    c: np.ndarray
    floor: np.ndarray


@dataclass(frozen=True)
class ProfilePart:
    """One session's contribution to one profile's fit (see the module docstring)."""

    sample: dict[str, np.ndarray]
    stride: int
    count: int
    n_max: np.ndarray
    up: Extremes
    down: Extremes
    check: dict[str, np.ndarray]


@dataclass(frozen=True)
class SessionAggregate:
    """Per-trial metrics, per-profile fit parts and notes of one session."""

    metrics: pd.DataFrame
    parts: dict[str, ProfilePart]
    notes: tuple[str, ...]


def step_rates(c: np.ndarray, dt: np.ndarray, first: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Usable steps (not a trial's first frame, dt > 0) and the rate per frame and emotion
    (-inf where unusable)."""
    valid = ~first & (dt > 0)
    step = np.diff(c.astype(np.float64), axis=0, prepend=0.0)
    r = np.where(valid[:, None], step / np.where(dt > 0, 6.0 * dt, 1.0)[:, None], -np.inf)
    return valid, r


def second_differences(c: np.ndarray, first: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """|second difference of C| at ``rows`` (float32; NaN where it spans trials)."""
    inside = rows >= 2
    prev = np.maximum(rows - 1, 0)
    inside &= ~first[prev] & ~first[rows]
    c0, c1, c2 = (c[np.maximum(rows - k, 0)].astype(np.float64) for k in (0, 1, 2))
    return np.where(inside[:, None], np.abs(c0 - 2.0 * c1 + c2), np.nan).astype(np.float32)


def _extremes(value: np.ndarray, n: np.ndarray, c: np.ndarray, valid: np.ndarray) -> Extremes:
    """Per column, the :data:`TOP_ROWS` largest ``value`` of the ``valid`` rows (in row
    order) with their N and C, and the floor above which they are complete (the largest
    value left out; :func:`analysis.sketch.top_of`, all columns at once)."""
    usable = int(valid.sum())
    if usable <= TOP_ROWS:
        rows = np.flatnonzero(valid)
        return Extremes(value[rows], n[rows], c[rows], np.full(value.shape[1], -np.inf))
    neg = np.where(valid, -value.T, np.inf)  # (columns, rows), contiguous: fast to partition
    part = np.argpartition(neg, TOP_ROWS, axis=1)
    cols = np.arange(value.shape[1])[:, None]
    floor = -neg[cols[:, 0], part[:, TOP_ROWS]]
    keep = np.sort(part[:, :TOP_ROWS], axis=1)
    return Extremes(
        value.T[cols, keep].T.copy(),
        n.T[cols, keep].T.copy(),
        c.T[cols, keep].T.copy(),
        floor.astype(np.float64),
    )


def profile_part(n: np.ndarray, c: np.ndarray, dt: np.ndarray, seg: Segments) -> ProfilePart:
    """The fit part of the trials in ``seg`` (rows of one profile in one session)."""
    valid, r = step_rates(c, dt, seg.first)
    return _profile_part(n, c, dt, seg, valid, r)


def _profile_part(
    n: np.ndarray, c: np.ndarray, dt: np.ndarray, seg: Segments, valid: np.ndarray, r: np.ndarray
) -> ProfilePart:
    idx = np.flatnonzero(valid)
    stride = max(1, -(-len(idx) // SAMPLE_ROWS))
    pick = idx[::stride]
    d2 = second_differences(c, seg.first, pick)
    sample = {"n": n[pick], "c": c[pick], "r": r[pick], "d2": d2, "dt": dt[pick]}
    n_max = n[valid].max(axis=0) if len(idx) else n.max(axis=0)
    first_trial = slice(int(seg.starts[0]), int(seg.starts[0] + seg.lengths[0]))
    check = {"n": n[first_trial], "c": c[first_trial], "dt": dt[first_trial]}
    return ProfilePart(
        sample,
        stride,
        len(idx),
        n_max.astype(np.float64),
        _extremes(r, n, c, valid),
        _extremes(-r, n, c, valid),
        check,
    )


def fit_parts(
    n: np.ndarray, c: np.ndarray, dt: np.ndarray, seg: Segments, profile: np.ndarray
) -> dict[str, ProfilePart]:
    """One :class:`ProfilePart` per profile of the trials in ``seg`` (the rates computed
    once for all: a trial's steps do not depend on the other trials)."""
    valid, r = step_rates(c, dt, seg.first)
    parts = {}
    for name in pd.unique(profile):
        rows, sub = take_rows(seg, profile == name)
        parts[str(name)] = _profile_part(n[rows], c[rows], dt[rows], sub, valid[rows], r[rows])
    return parts


def _arrays(agg: SessionAggregate) -> dict[str, np.ndarray]:
    out: dict[str, np.ndarray] = {}
    for i, part in enumerate(agg.parts.values()):
        out.update({f"p{i}.s.{k}": v for k, v in part.sample.items()})
        out.update({f"p{i}.k.{k}": v for k, v in part.check.items()})
        out[f"p{i}.meta"] = np.array([part.stride, part.count])
        out[f"p{i}.n_max"] = part.n_max
        for side in ("up", "down"):
            ext = getattr(part, side)
            out.update({f"p{i}.{side}.{k}": getattr(ext, k) for k in ("value", "n", "c", "floor")})
    return out


def save(agg: SessionAggregate, path: Path) -> None:
    """Write ``agg`` to ``path`` (quietly nothing when the folder is read-only).

    The file is a JSON header (names, dtypes, shapes and offsets; text columns and notes)
    then the arrays' bytes, so that reading it is one read and no parsing of numbers.
    """
    arrays = _arrays(agg)
    text = {
        c: agg.metrics[c].astype(str).tolist()
        for c in agg.metrics
        if not pd.api.types.is_numeric_dtype(agg.metrics[c])
    }
    arrays.update({f"m.{c}": agg.metrics[c].to_numpy() for c in agg.metrics if c not in text})
    index, offset = [], 0
    for name, value in arrays.items():
        value = np.ascontiguousarray(value)
        arrays[name] = value
        index.append((name, value.dtype.str, value.shape, offset))
        offset += -(-value.nbytes // 8) * 8
    header = json.dumps(
        {
            "version": VERSION,
            "arrays": index,
            "text": text,
            "columns": list(agg.metrics.columns),
            "notes": list(agg.notes),
            "profiles": list(agg.parts),
        }
    ).encode()
    with contextlib.suppress(OSError):
        path.parent.mkdir(exist_ok=True)
        tmp = path.with_name(path.name + ".tmp")
        with open(tmp, "wb") as fh:
            fh.write(_MAGIC + len(header).to_bytes(8, "little") + header)
            fh.write(b"\0" * (-fh.tell() % 8))
            for value in arrays.values():
                fh.write(value.tobytes())
                fh.write(b"\0" * (-value.nbytes % 8))
        os.replace(tmp, path)


def _part(data: dict[str, np.ndarray], i: int) -> ProfilePart:
    def group(prefix: str) -> dict[str, np.ndarray]:
        return {k[len(prefix) :]: v.copy() for k, v in data.items() if k.startswith(prefix)}

    ext = {
        side: Extremes(*(data[f"p{i}.{side}.{k}"].copy() for k in ("value", "n", "c", "floor")))
        for side in ("up", "down")
    }
    stride, count = (int(v) for v in data[f"p{i}.meta"])
    return ProfilePart(
        group(f"p{i}.s."),
        stride,
        count,
        data[f"p{i}.n_max"].copy(),
        ext["up"],
        ext["down"],
        group(f"p{i}.k."),
    )


def _read(path: Path) -> tuple[dict, dict[str, np.ndarray]]:
    with open(path, "rb") as fh:
        raw = mmap.mmap(fh.fileno(), 0, access=mmap.ACCESS_READ)
    if raw[: len(_MAGIC)] != _MAGIC:
        raise ValueError("not an aggregate file")
    size = int.from_bytes(raw[len(_MAGIC) : len(_MAGIC) + 8], "little")
    start = len(_MAGIC) + 8
    header = json.loads(raw[start : start + size])
    base = start + size + (-(start + size) % 8)
    data = {}
    for name, dtype, shape, offset in header["arrays"]:
        count = int(np.prod(shape)) if shape else 1
        data[name] = np.frombuffer(raw, np.dtype(dtype), count, base + offset).reshape(shape)
    return header, data  # views of the map: copied by whoever keeps them


def load_aggregate(path: Path, parts: bool = True) -> SessionAggregate | None:
    """The aggregate stored at ``path`` (without its fit parts unless ``parts``; the file is
    memory-mapped, so what is not used is not read), or None when it is missing,
    unreadable or of another version."""
    try:
        header, data = _read(path)
        if header.get("version") != VERSION:
            return None
        columns = {
            c: header["text"][c] if c in header["text"] else data[f"m.{c}"].copy()
            for c in header["columns"]
        }
        fit = {str(p): _part(data, i) for i, p in enumerate(header["profiles"])} if parts else {}
        return SessionAggregate(pd.DataFrame(columns), fit, tuple(header["notes"]))
    except (OSError, ValueError, KeyError, TypeError, IndexError):
        return None
