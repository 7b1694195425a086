"""Bounded XML (issue #13, items 2 and 3): entity bombs, odd encodings and broken files are
located errors; the expression tables load through this reader."""

from __future__ import annotations

import time

import pytest

from experiment.face.expressions import load_table
from experiment.files.errors import InputError
from experiment.files.paths import stimuli_dir
from experiment.files.xmlio import parse_bytes

BOMB = (
    b'<?xml version="1.0"?>\n<!DOCTYPE lolz [\n <!ENTITY lol "lol">\n'
    + b"".join(
        b' <!ENTITY lol%d "%s">\n' % (i, b"&lol%d;" % (i - 1) * 10 if i > 1 else b"&lol;" * 10)
        for i in range(1, 10)
    )
    + b']>\n<expression emotion="joy"><fap id="3">&lol9;</fap></expression>\n'
)


def problem(data: bytes) -> str:
    with pytest.raises(InputError) as info:
        parse_bytes(data, "t.xml")
    assert len(info.value.problems) == 1
    return str(info.value.problems[0])


def test_entity_bomb_is_refused_quickly():
    t0 = time.perf_counter()
    msg = problem(BOMB)
    assert time.perf_counter() - t0 < 1.0  # before: validate hung
    assert msg.startswith("t.xml:2:") and "document type declarations" in msg


def test_external_entity_is_refused():
    data = b'<!DOCTYPE x [<!ENTITY e SYSTEM "file:///etc/passwd">]><x>&e;</x>'
    assert "document type" in problem(data)


@pytest.mark.parametrize("name", ["ebcdic", "cp500", "utf-32", "shift_jis"])
def test_unsupported_encoding_is_located(name):
    msg = problem(f'<?xml version="1.0" encoding="{name}"?><x/>'.encode())
    assert msg.startswith("t.xml:1:31:") and f"unsupported encoding '{name}'" in msg


def test_latin1_declaration_is_read():
    root = parse_bytes(
        '<?xml version="1.0" encoding="ISO-8859-1"?><x a="é"/>'.encode("latin-1"), "t.xml"
    )
    assert root.attrs == {"a": "é"}


def test_malformed_and_empty_are_located():
    assert problem(b"<a><b></a>").startswith("t.xml:1:")
    assert "malformed XML" in problem(b"")


def test_deep_nesting_is_refused():
    assert "deeper than" in problem(b"<a>" * 100 + b"</a>" * 100)


def test_long_text_is_linear():
    t0 = time.perf_counter()
    root = parse_bytes(b"<a>" + b"x&amp;" * 200_000 + b"</a>", "t.xml")
    assert len(root.text) == 400_000 and time.perf_counter() - t0 < 5.0


def test_shipped_tables_still_load():
    table = load_table(stimuli_dir() / "expressions" / "joy.xml")
    assert table.emotion == "joy" and table.values


def test_expression_table_bomb_is_located(tmp_path):
    path = tmp_path / "joy.xml"
    path.write_bytes(BOMB)
    with pytest.raises(InputError, match=r"joy\.xml:2:\d+: document type"):
        load_table(path)
