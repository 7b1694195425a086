"""``padlab calibrate --input simulated|scripted:FILE``: a calibration with no stick (#14)."""

from __future__ import annotations

import pytest

from experiment.cli import main
from experiment.devices import load_calibration

# rest 0..1.2 s; x to +-0.8, y to +-0.6, twist to +-1 (each held 0.2 s); rest from 3.0 s
TRAJECTORY = """time,x,y,z
0,0,0,0
1.2,0,0,0
1.3,0.8,0,0
1.5,0.8,0,0
1.6,-0.8,0,0
1.8,-0.8,0,0
1.9,0,0.6,0
2.1,0,0.6,0
2.2,0,-0.6,0
2.4,0,-0.6,0
2.5,0,0,1
2.6,0,0,1
2.7,0,0,-1
2.8,0,0,-1
2.9,0,0,0
4.2,0,0,0
"""


def test_a_scripted_trajectory_gives_its_range_and_centre(tmp_path, capsys):
    traj = tmp_path / "cal.csv"
    traj.write_text(TRAJECTORY)
    out = tmp_path / "stick.yaml"
    assert main(["calibrate", "--input", f"scripted:{traj}", "--out", str(out)]) == 0
    cal = load_calibration(out)
    # raw = round((v + 1) / 2 * (max - min)) on the nominal 10-bit x/y and 8-bit rz ranges
    # (y inverted: pushed forward = smaller raw); 0 -> 511.5 rounds to 512 (x, y), 127.5 -> 128
    got = [(a.usage, a.centre, a.minimum, a.maximum, a.dead_zone) for a in cal.axes()]
    assert got == [
        ("x", 512.0, 102.0, 921.0, 0.05),
        ("y", 512.0, 205.0, 818.0, 0.05),
        ("rz", 128.0, 0.0, 255.0, 0.05),
    ]
    assert "[scripted]" in capsys.readouterr().out


def test_a_trajectory_too_short_for_the_steps_is_refused(tmp_path, capsys):
    traj = tmp_path / "cal.csv"
    traj.write_text("time,x,y,z\n0,0,0,0\n1,1,1,1\n")
    assert (
        main(["calibrate", "--input", f"scripted:{traj}", "--out", str(tmp_path / "s.yaml")]) == 2
    )
    assert "needs at least 2.5 s (rest, movement, rest); it lasts 1 s" in capsys.readouterr().err


def test_an_unknown_input_is_a_usage_error(tmp_path, capsys):
    assert main(["calibrate", "--input", "mouse", "--out", str(tmp_path / "s.yaml")]) == 2
    assert (
        "--input: expected hid, simulated or scripted:FILE.csv, found 'mouse'"
        in capsys.readouterr().err
    )


def test_run_has_the_calibration_option_calibrate_advertises(capsys):
    with pytest.raises(SystemExit):
        main(["run", "--help"])
    assert "--calibration FILE" in capsys.readouterr().out
