"""``padlab run`` without a display: a virtual one, said on the terminal and in session.json.

Run in a child process: the virtual display it starts is stopped when the run
ends, and a pyglet connection to it must not outlive it in the test process.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

TINY = Path(__file__).parent / "data" / "tiny.yaml"
ROOT = Path(__file__).resolve().parents[2]


def test_run_without_a_display_starts_a_virtual_one(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env["PYTHONPATH"] = str(ROOT)
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "experiment",
            "run",
            str(TINY),
            "--participant",
            "1",
            "--data",
            str(tmp_path),
            "--fast-forward",
            "--renderer",
            "shape",
        ],
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert "no display (DISPLAY is not set): running in a virtual display (Xvfb)" in done.stdout
    info = json.loads((tmp_path / "tiny" / "sub-1" / "ses-1" / "session.json").read_text())
    assert info["virtual_display"] is True
    assert isinstance(info["gl_renderer"], str) and info["gl_renderer"]
    assert (info["renderer"], info["face_drawing"]) == ("shape", None)
    # fast-forward frames are 1/60 s apart on the fake clock (wiring.FAST_FORWARD_PERIOD)
    assert info["nominal_rate"] == 60.0
    assert abs(info["measured_rate"] - 60.0) < 1e-6
