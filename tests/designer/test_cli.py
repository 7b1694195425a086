"""``padlab design`` arguments: bad ones exit 2 with a message, before any window opens."""

from __future__ import annotations

from experiment.cli import main


def test_unknown_input_exits_2(capsys):
    assert main(["design", "--input", "mouze"]) == 2
    assert (
        "unknown input 'mouze'; expected one of mouse, joystick, hid, simulated"
        in capsys.readouterr().err
    )


def test_tiny_face_exits_2(capsys):
    assert main(["design", "--size", "8"]) == 2
    assert "--size: expected at least 32 pixels, found 8" in capsys.readouterr().err
