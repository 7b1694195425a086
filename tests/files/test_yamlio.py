"""Bounded, located YAML loading (issue #13, items 2 and 3): each case below was a traceback,
a hang or a many-gigabyte allocation before, and is now one ``FILE:LINE:COL: message``."""

from __future__ import annotations

import time

import pytest

from experiment.files.errors import InputError
from experiment.files.yamlio import MAX_DEPTH, load_located, parse_located

BOMB = "\n".join(
    ["a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    + [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, 10)]
)  # 10**9 strings once expanded ("billion laughs")


def problem(text: str) -> str:
    with pytest.raises(InputError) as info:
        parse_located(text, "f.yaml")
    assert len(info.value.problems) == 1
    return str(info.value.problems[0])


def test_alias_bomb_is_refused_quickly():
    t0 = time.perf_counter()
    msg = problem(BOMB)
    # generous bound for a shared 2-core machine; before the fix it ran out of memory.
    assert time.perf_counter() - t0 < 5.0
    assert msg.startswith("f.yaml:") and "aliases are expanded" in msg


def test_moderate_aliases_still_work():
    data, _ = parse_located("base: &b [1, 2]\nother: *b\n", "f.yaml")
    assert data == {"base": [1, 2], "other": [1, 2]}


@pytest.mark.parametrize(
    ("text", "where", "words"),
    [
        ("a: !custom 1\n", "f.yaml:1:4:", "unsupported tag '!custom'"),
        ("a: !!python/object:os.system x\n", "f.yaml:1:4:", "unsupported tag"),
        ("a: !!binary aGk=\n", "f.yaml:1:4:", "unsupported tag"),
        ("a: !!set {x}\n", "f.yaml:1:4:", "unsupported tag"),
        ("a: !custom {b: 1}\n", "f.yaml:1:4:", "on a mapping"),
        ("b: &b {x: 1}\nc:\n  <<: *b\n", "f.yaml:3:3:", "merge keys"),
        ("r: &r [*r]\n", "f.yaml:1:4:", "recursive alias"),
        ("a: !!int notanumber\n", "f.yaml:1:4:", "'notanumber' is not a valid int"),
        ("a: !!float x\n", "f.yaml:1:4:", "not a valid float"),
        ("a: b\nc: \x07\n", "f.yaml:2:4:", "character #x0007"),
        ("a: [1, 2\n", "f.yaml:", "invalid YAML"),
    ],
)
def test_loader_errors_are_located(text, where, words):
    msg = problem(text)
    assert msg.startswith(where) and words in msg, msg


def test_deep_flow_nesting_is_located_not_recursion_error():
    # ~2,000 levels was a RecursionError; libyaml itself stops at 1,000 levels
    assert problem("a: " + "[" * 2000 + "]" * 2000 + "\n").startswith("f.yaml:1:")
    msg = problem("a: " + "[" * 200 + "]" * 200 + "\n")
    # the top mapping is level 1 and the first bracket (column 4) level 2, so the bracket at
    # level MAX_DEPTH + 1 is the (MAX_DEPTH)th, at column 4 + MAX_DEPTH - 1.
    assert msg.startswith(f"f.yaml:1:{4 + MAX_DEPTH - 1}:") and "deeper than" in msg


def test_deep_nesting_through_aliases_is_refused():
    lines = ["x0: &x0 " + "[" * 40 + "]" * 40]
    lines += [f"x{i}: &x{i} [*x{i - 1}]" for i in range(1, 40)]
    assert "deeper than" in problem("\n".join(lines) + "\n")


def test_non_utf8_is_located_with_byte_offset(tmp_path):
    path = tmp_path / "p.yaml"
    path.write_bytes(b"name: ok\nseed: 4\xff2\n")
    with pytest.raises(InputError) as info:
        load_located(path)
    # \xff is byte 16 of the file (0-based), the 8th byte of line 2.
    assert str(info.value.problems[0]).startswith(
        f"{path}:2:8: not UTF-8 text: byte 0xff at byte offset 16"
    )


def test_long_values_are_abbreviated_in_messages(tmp_path):
    from experiment.files.checks import Checker

    data, loc = parse_located("name: " + "x" * 10_000 + "\n", "f.yaml")
    ck = Checker(loc)
    ck.number(data["name"], ("name",))
    with pytest.raises(InputError) as info:
        ck.done()
    msg = str(info.value.problems[0])
    assert len(msg) < 200 and "(10000 characters)" in msg


def test_a_pipe_or_device_is_refused_without_reading(tmp_path):
    import os

    fifo = tmp_path / "p.yaml"
    os.mkfifo(fifo)  # reading it would block forever
    with pytest.raises(InputError, match="not a regular file"):
        load_located(fifo)
    with pytest.raises(InputError, match="not a regular file"):
        load_located("/dev/zero")


def test_a_folder_is_located(tmp_path):
    with pytest.raises(InputError, match="is a folder"):
        load_located(tmp_path)
