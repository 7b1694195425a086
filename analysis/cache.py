"""Parsed frames.csv kept as a columnar file, so that a re-analysis skips CSV parsing.

The cache of ``<session>/frames.csv`` is
``<session>/analysis-cache/frames-<size>-<mtime_ns>.arrow`` (the Arrow IPC file
format, uncompressed, read through a memory map: no parsing and no
decompression, about half the size of the CSV): the name is the key,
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

FOLDER = "analysis-cache"
_TRUNCATED = b"padlab.truncated_last_line"


def cache_path(csv: Path) -> Path:
    """Where the parsed copy of ``csv`` lives, keyed by its size and modification time."""
    st = os.stat(csv)
    return csv.parent / FOLDER / f"{csv.stem}-{st.st_size}-{st.st_mtime_ns}.arrow"


def read_cached(csv: Path, columns: tuple[str, ...]) -> tuple[pa.Table, bool] | None:
    """The cached table restricted to ``columns`` and whether the CSV's last line was cut
    short; None when there is no usable cache."""
    path = cache_path(csv)
    if not path.exists():
        return None
    try:
        table = pa.ipc.open_file(pa.memory_map(str(path), "r")).read_all()
    except (OSError, pa.ArrowException):
        return None
    if not set(columns) <= set(table.column_names):
        return None
    meta = table.schema.metadata or {}
    return table.select(list(columns)), meta.get(_TRUNCATED) == b"1"


def write_cached(csv: Path, table: pa.Table, truncated: bool) -> None:
    """Store ``table`` as the cache of ``csv`` (quietly nothing when the folder is read-only)."""
    path = cache_path(csv)
    with contextlib.suppress(OSError):
        path.parent.mkdir(exist_ok=True)
        for old in path.parent.glob(f"{csv.stem}-*"):
            if old != path:
                old.unlink()
        table = table.replace_schema_metadata({_TRUNCATED: b"1" if truncated else b"0"})
        tmp = path.with_suffix(".tmp")
        with pa.OSFile(str(tmp), "wb") as sink, pa.ipc.new_file(sink, table.schema) as writer:
            writer.write_table(table)
        os.replace(tmp, path)
