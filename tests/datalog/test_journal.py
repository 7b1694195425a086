"""The frame journal: exact round trip, torn records, attempts."""

from __future__ import annotations

import numpy as np
import pytest

from experiment.datalog.journal import (
    HEADER,
    N_FIELDS,
    RECORD_BYTES,
    FrameJournal,
    JournalError,
    last_attempts,
    read_journal,
)
from experiment.record import FRAME_COLUMNS, FrameRecord


def record(trial: int, frame: int, t: float) -> FrameRecord:
    base = np.arange(8) / 8
    return FrameRecord(
        trial,
        frame,
        t,
        1 / 60,
        t - 0.004,
        0.1,
        -0.2,
        0.3,
        5,
        0.1,
        -0.2,
        0.3,
        base + trial,
        base * 2,
        base * 3,
    )


def test_records_round_trip_exactly(tmp_path):
    j = FrameJournal(tmp_path / "j")
    recs = [record(1, k, 0.5 + k / 60) for k in range(5)]
    for r in recs:
        j.append(r)
    j.close()
    out = read_journal(tmp_path / "j")
    assert out.shape == (5, N_FIELDS)
    assert N_FIELDS == len(FRAME_COLUMNS) == 40  # 36 + the 4 agent-life columns
    for row, r in zip(out, recs, strict=True):
        assert tuple(row.tolist()) == tuple(float(v) for v in r.as_row())


def test_file_size_is_header_plus_fixed_records(tmp_path):
    j = FrameJournal(tmp_path / "j")
    for k in range(3):
        j.append(record(1, k, k / 60))
    j.flush()
    assert (tmp_path / "j").stat().st_size == len(HEADER) + 3 * RECORD_BYTES == j.offset
    j.close()


def test_torn_last_record_is_ignored_and_cut_before_appending(tmp_path):
    path = tmp_path / "j"
    j = FrameJournal(path)
    for k in range(3):
        j.append(record(1, k, k / 60))
    j.close()
    with open(path, "ab") as fh:  # a crash in the middle of a write
        fh.write(b"\x01" * 100)
    assert len(read_journal(path)) == 3
    j = FrameJournal(path)
    j.append(record(2, 0, 1.0))
    j.close()
    out = read_journal(path)
    assert out[:, 0].tolist() == [1, 1, 1, 2]
    assert path.stat().st_size == len(HEADER) + 4 * RECORD_BYTES


def test_read_from_offset_gives_only_the_new_records(tmp_path):
    j = FrameJournal(tmp_path / "j")
    j.append(record(1, 0, 0.0))
    mark = j.offset
    j.append(record(2, 0, 1.0))
    j.append(record(2, 1, 1.1))
    assert j.read_from(mark)[:, :2].tolist() == [[2, 0], [2, 1]]
    j.close()


def test_not_a_journal(tmp_path):
    path = tmp_path / "j"
    path.write_bytes(b"something else entirely")
    with pytest.raises(JournalError, match="not a PADlab frame journal"):
        read_journal(path)


def test_last_attempt_of_each_trial_is_kept(tmp_path):
    rows = [(1, 0), (1, 1), (2, 0), (2, 1), (2, 2), (2, 0), (2, 1), (3, 0)]
    recs = np.zeros((len(rows), N_FIELDS))
    recs[:, :2] = rows
    recs[:, 2] = np.arange(len(rows))
    attempts = last_attempts(recs)
    assert sorted(attempts) == [1, 2, 3]
    assert attempts[2][:, 2].tolist() == [5.0, 6.0]  # the restarted attempt
    assert attempts[1][:, 1].tolist() == [0, 1]


def test_packed_records_are_written_as_they_are(tmp_path):
    from types import SimpleNamespace

    from experiment.record import pack_frame

    ntc = np.arange(24, dtype=float).reshape(3, 8) / 24
    sample = SimpleNamespace(x=0.5, y=-0.5, z=0.25, buttons=3)
    r = pack_frame(4, 9, 2.5, 1 / 60, 2.49, sample, np.array([0.5, -0.5, 0.25]), ntc)
    assert r.c.tolist() == ntc[2].tolist() and r.buttons == 3
    j = FrameJournal(tmp_path / "j")
    j.append(r)
    j.append(FrameRecord(*r.as_row()[:12], r.n.copy(), r.target.copy(), r.c.copy()))
    j.close()
    a, b = read_journal(tmp_path / "j")
    assert a.tolist() == b.tolist() == [float(v) for v in r.as_row()]


def test_records_wait_at_most_a_batch_or_max_delay(tmp_path):
    from experiment.datalog.journal import BATCH, MAX_DELAY

    path = tmp_path / "j"
    j = FrameJournal(path)
    for k in range(BATCH - 1):  # 200 Hz: less than MAX_DELAY apart in all
        j.append(record(1, k, k / 200))
    assert len(read_journal(path)) == 0  # still waiting
    j.append(record(1, BATCH - 1, (BATCH - 1) / 200))
    assert len(read_journal(path)) == BATCH  # the batch is full: written
    j.append(record(1, BATCH, 1.0))
    j.append(record(1, BATCH + 1, 1.0 + MAX_DELAY))  # slow frames: written by age
    assert len(read_journal(path)) == BATCH + 2
    j.close()


def test_a_journal_without_the_life_fields_is_read_with_life_zero(tmp_path):
    """PADlab 0.1 journals had 36 fields: recover/replay read them (a static face)."""
    import struct

    from experiment.datalog.journal import LEGACY_FIELDS, MAGIC, N_FIELDS, read_journal

    rows = np.arange(2 * LEGACY_FIELDS, dtype="<f8").reshape(2, LEGACY_FIELDS)
    path = tmp_path / "frames.journal"
    path.write_bytes(MAGIC + struct.pack("<II", LEGACY_FIELDS, 0) + rows.tobytes() + b"\0" * 5)
    got = read_journal(path)
    assert got.shape == (2, N_FIELDS)
    assert np.array_equal(got[:, :LEGACY_FIELDS], rows) and not got[:, LEGACY_FIELDS:].any()


def _packed(j: FrameJournal | None, frame: int):
    from types import SimpleNamespace

    from experiment.record import pack_frame

    ntc = np.arange(24, dtype=float).reshape(3, 8) / 24 + frame
    sample = SimpleNamespace(x=0.5, y=-0.5, z=0.25, buttons=3)
    out = None if j is None else j.row()
    m = np.array([0.5, -0.5, 0.25])
    return pack_frame(4, frame, frame / 60, 1 / 60, frame / 60 - 0.004, sample, m, ntc, out=out)


def test_records_packed_into_the_journal_s_row_are_written_as_if_copied(tmp_path):
    """Issue #11: pack_frame(out=journal.row()) writes the same file, with no copy."""
    from experiment.datalog.journal import BATCH

    direct, copied = FrameJournal(tmp_path / "direct"), FrameJournal(tmp_path / "copied")
    for k in range(2 * BATCH + 3):
        r = _packed(direct, k)
        assert r.packed is not None and np.shares_memory(r.packed, direct._pending)
        direct.append(r)
        copied.append(_packed(None, k))
    direct.close()
    copied.close()
    assert (tmp_path / "direct").read_bytes() == (tmp_path / "copied").read_bytes()


def test_a_row_whose_batch_was_written_meanwhile_is_copied(tmp_path):
    """The flusher thread may write the batch between row() and append(): copied then."""
    j = FrameJournal(tmp_path / "j")
    j.append(_packed(j, 0))
    r = _packed(j, 1)  # packed into row 1 ...
    j.flush()  # ... the waiting batch (row 0) is written: the next record goes to row 0
    j.append(r)
    j.close()
    rows = read_journal(tmp_path / "j")
    assert rows[:, 1].tolist() == [0.0, 1.0]
    assert rows[1].tolist() == [float(v) for v in _packed(None, 1).as_row()]
