"""``padlab design`` arguments: bad ones exit 2 with a message, before any window opens;
a run in its own virtual display exits 0."""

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


def test_a_run_in_its_own_virtual_display_exits_0(tmp_path):
    """Without a display the command starts Xvfb; Qt's X connection must close before the
    display stops, or Qt ends the process with status 1 after the run."""
    import os
    import shutil
    import subprocess
    import sys

    import pytest

    pytest.importorskip("PyQt6.QtWidgets")
    pytest.importorskip("pyvirtualdisplay")
    if not sys.platform.startswith("linux") or shutil.which("Xvfb") is None:
        pytest.skip("needs Xvfb")
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    args = ["design", "--frames", "3", "--size", "32", "--mesh-mm", "6"]
    code = f"from experiment.cli import main; raise SystemExit(main({args!r}))"
    done = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300
    )
    assert "padlab design: 3 frames at" in done.stdout
    assert (done.returncode, "X11 connection broke" in done.stderr) == (0, False)
