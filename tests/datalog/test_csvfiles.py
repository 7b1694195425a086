"""CSV cells and lines, torn lines, header creation."""

from __future__ import annotations

import numpy as np
import pytest

from experiment.datalog.csvfiles import (
    EventWriter,
    create_csv,
    csv_line,
    format_value,
    frames_text,
    read_rows,
)
from experiment.record import EVENT_COLUMNS, FRAME_COLUMNS


@pytest.mark.parametrize(
    "value, text",
    [
        (None, ""),
        (float("nan"), ""),
        (True, "1"),
        (False, "0"),
        (3, "3"),
        (np.int64(4), "4"),
        (0.1, "0.1"),
        (1 / 3, "0.3333333333"),
        (12345.678901234, "12345.6789"),
        ("joy", "joy"),
    ],
)
def test_format_value(value, text):
    assert format_value(value) == text


def test_csv_line_quotes_commas_and_quotes():
    assert csv_line(["a,b", 'say "hi"', 2]) == '"a,b","say ""hi""",2\n'


def test_frames_text_writes_integer_columns_as_integers():
    rec = np.zeros((1, len(FRAME_COLUMNS)))
    rec[0, :4] = (3, 17, 1.25, 1 / 60)
    rec[0, 8] = 6  # buttons
    cells = frames_text(rec).strip().split(",")
    assert cells[:4] == ["3", "17", "1.25", "0.01666666667"]
    assert cells[8] == "6"
    assert len(cells) == len(FRAME_COLUMNS)


def test_read_rows_drops_a_torn_last_line(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text("a,b\n1,2\n3,4\n5,")
    header, rows = read_rows(path)
    assert header == ["a", "b"]
    assert rows == [{"a": "1", "b": "2"}, {"a": "3", "b": "4"}]


def test_create_csv_never_overwrites(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text("precious\n")
    with pytest.raises(FileExistsError):
        create_csv(path, ["a"])
    assert path.read_text() == "precious\n"


def test_event_writer_appends_rows(tmp_path):
    path = tmp_path / "events.csv"
    w = EventWriter(path)
    w.write(1.5, 2, "key", "escape")
    w.write(2.0, 2, "answer", '{"question": "q", "value": "a,b"}')
    w.close()
    header, rows = read_rows(path)
    assert header == list(EVENT_COLUMNS)
    assert rows[1]["detail"] == '{"question": "q", "value": "a,b"}'
    assert [r["kind"] for r in rows] == ["key", "answer"]
