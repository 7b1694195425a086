"""Parsed frames.csv kept as a columnar file, so that a re-analysis skips CSV parsing.

The cache of ``<session>/frames.csv`` is
``<session>/analysis-cache/frames-<size>-<mtime_ns>.parquet``: the name is the key,
so a CSV that changed (another size or modification time) is parsed again and
its stale cache files are removed. The CSV files are never modified. A cache
holds the columns that were parsed (all 36, or the analysis' 23); a request for
columns it lacks parses the CSV again. A folder that cannot be written to just
gets no cache. Deleting ``analysis-cache/`` is always safe.
"""

from __future__ import annotations

import contextlib
import os
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

FOLDER = "analysis-cache"
_TRUNCATED = b"padlab.truncated_last_line"


def cache_path(csv: Path) -> Path:
    """Where the parsed copy of ``csv`` lives, keyed by its size and modification time."""
    st = os.stat(csv)
    return csv.parent / FOLDER / f"{csv.stem}-{st.st_size}-{st.st_mtime_ns}.parquet"


def read_cached(csv: Path, columns: tuple[str, ...]) -> tuple[pa.Table, bool] | None:
    """The cached table restricted to ``columns`` and whether the CSV's last line was cut
    short; None when there is no usable cache."""
    path = cache_path(csv)
    if not path.exists():
        return None
    try:
        schema = pq.read_schema(path)
        if not set(columns) <= set(schema.names):
            return None
        table = pq.read_table(path, columns=list(columns), use_threads=True)
    except (OSError, pa.ArrowException):
        return None
    meta = schema.metadata or {}
    return table, meta.get(_TRUNCATED) == b"1"


def write_cached(csv: Path, table: pa.Table, truncated: bool) -> None:
    """Store ``table`` as the cache of ``csv`` (quietly nothing when the folder is read-only)."""
    path = cache_path(csv)
    with contextlib.suppress(OSError):
        path.parent.mkdir(exist_ok=True)
        for old in path.parent.glob(f"{csv.stem}-*.parquet"):
            if old != path:
                old.unlink()
        meta = {_TRUNCATED: b"1" if truncated else b"0"}
        tmp = path.with_suffix(".tmp")
        pq.write_table(table.replace_schema_metadata(meta), tmp, compression="lz4")
        os.replace(tmp, path)
