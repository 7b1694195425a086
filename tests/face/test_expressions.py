"""Expression tables: the shipped XML files, the documented format and its error messages."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from experiment.cli import main
from experiment.face.expressions import (
    ExpressionTable,
    expressions_dir,
    load_table,
    load_tables,
    write_table,
)
from experiment.files.errors import InputError
from experiment.model.pad import EMOTIONS


def test_one_valid_table_per_emotion():
    tables = load_tables()
    assert list(tables) == list(EMOTIONS)
    for emotion, t in tables.items():
        assert t.emotion == emotion and t.values, emotion
    assert tables["anger"].blush > 0 and tables["reproach"].blush > 0
    assert tables["fear"].pallor > 0 and tables["distress"].pallor > 0


def test_padlab_validate_accepts_the_shipped_tables(capsys):
    files = sorted(str(p) for p in expressions_dir().glob("*.xml"))
    assert len(files) == 8
    assert main(["validate", *files]) == 0
    assert capsys.readouterr().out.count("ok (expression)") == 8


def _write(tmp_path: Path, body: str, name: str = "joy.xml") -> Path:
    p = tmp_path / name
    p.write_text('<?xml version="1.0" encoding="UTF-8"?>\n' + body)
    return p


def _problems(path: Path) -> list[str]:
    with pytest.raises(InputError) as err:
        load_table(path)
    return [str(p) for p in err.value.problems]


def test_unknown_fap(tmp_path):
    p = _write(
        tmp_path,
        '<expression emotion="joy">\n  <fap id="99" value="10"/>\n'
        '  <fap id="48" value="10"/>\n</expression>\n',
    )
    probs = _problems(p)
    assert re.fullmatch(
        rf"{re.escape(str(p))}:3:3: <fap>: unknown FAP 99; .*3-26, 31-42, 51-64", probs[0]
    )
    assert "head pose is given to the renderer separately" in probs[1] and ":4:3:" in probs[1]


def test_value_out_of_range_and_not_a_number(tmp_path):
    p = _write(
        tmp_path,
        '<expression emotion="joy">\n  <fap id="3" value="-5"/>\n'
        '  <fap id="19" value="wide"/>\n</expression>\n',
    )
    probs = _problems(p)
    assert probs[0].endswith(
        ":3:3: <fap>: FAP 3 (open_jaw): expected a value in [0, 1300] MNS units, found -5"
    )
    assert probs[1].endswith(
        ":4:3: <fap>: FAP 19 (close_t_l_eyelid): value must be a number, found 'wide'"
    )


def test_malformed_xml(tmp_path):
    p = _write(tmp_path, '<expression emotion="joy">\n  <fap id="3" value="5">\n</expression>\n')
    (prob,) = _problems(p)
    assert re.fullmatch(rf"{re.escape(str(p))}:4:3: malformed XML: mismatched tag", prob)


def test_structure_errors(tmp_path):
    p = _write(
        tmp_path,
        '<expression emotion="fear" colour="x">\n'
        '  <fap id="12" name="raise_r_cornerlip" value="5"/>\n'
        '  <fap id="12" value="6"/>\n'
        '  <fapp id="4" value="1"/>\n'
        '  <skin blush="2"/>\n</expression>\n',
    )
    text = "\n".join(_problems(p))
    assert ":2:1: <expression>: unknown attribute 'colour'" in text
    assert ":2:1: <expression>: emotion 'fear' does not match the file name 'joy.xml'" in text
    assert (
        ":3:3: <fap>: FAP 12 is 'raise_l_cornerlip', not 'raise_r_cornerlip' "
        "('raise_r_cornerlip' is FAP 13)"
        in text
    )
    assert ":4:3: <fap>: FAP 12 (raise_l_cornerlip) is given twice (first at line 3)" in text
    assert ":5:3: unknown element <fapp> (did you mean 'fap'?)" in text
    assert ":6:3: <skin>: blush must be a number in [0, 1], found '2'" in text


def test_corrupted_table_exits_2_with_positions(tmp_path, capsys):
    bad = tmp_path / "joy.xml"
    shutil.copy(expressions_dir() / "joy.xml", bad)
    bad.write_text(bad.read_text().replace('value="130"', 'value="13000"', 1))
    assert main(["validate", str(bad)]) == 2
    err = capsys.readouterr().err
    assert re.search(rf"^{re.escape(str(bad))}:\d+:\d+: <fap>: FAP 12 .* found 13000$", err, re.M)


def test_write_then_read_round_trip(tmp_path):
    t = ExpressionTable("relief", {3: 100.0, 19: 250.5}, 0.0, 0.2, "a <test> & more")
    p = tmp_path / "relief.xml"
    write_table(t, p)
    back = load_table(p)
    assert (back.emotion, back.values, back.pallor, back.description) == (
        "relief",
        t.values,
        0.2,
        t.description,
    )
