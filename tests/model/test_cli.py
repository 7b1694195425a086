"""The foundation commands: exit codes, messages, output files."""

import csv
import subprocess
import sys

import numpy as np
import pytest

from experiment.cli import main
from experiment.record import FRAME_COLUMNS


def test_version(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0
    assert capsys.readouterr().out.startswith("padlab 0.")


def test_validate_ok_and_bad(tmp_path, capsys):
    assert main(["validate", "profiles/fast.yaml", "profiles/slow.yaml"]) == 0
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        "name: bad\ndescription: x\ndefaults: {inc: 1.5, dec: 0.3, curve: linear}\n"
        "emotions:\n  joyy: {inc: 0.5}\n"
    )
    capsys.readouterr()
    assert main(["validate", "profiles/fast.yaml", str(bad)]) == 2
    err = capsys.readouterr().err.splitlines()
    assert f"{bad}:3:17: defaults.inc: expected a number in (0, 1], found 1.5" in err
    assert any(
        line.startswith(f"{bad}:5:3: emotions.joyy: unknown emotion 'joyy' (did you mean 'joy'?)")
        for line in err
    )
    assert err[-1] == "1 of 2 file(s) invalid"


def test_validate_no_traceback_in_subprocess(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        "name: bad\ndescription: x\ndefaults:\n  inc: 0.3\n  dec: 0.3\n"
        "  curve: [[0, 0], [0.7, 0.2], [0.5, 0.9], [1, 1]]\n"
    )
    proc = subprocess.run(
        [sys.executable, "-m", "experiment", "validate", str(bad)], capture_output=True, text=True
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert proc.stderr.startswith(f"{bad}:6:31: defaults.curve[2]: x must not decrease")


def test_validate_missing_file(capsys):
    assert main(["validate", "no/such.yaml"]) == 2
    assert "no/such.yaml:0:0: no such file" in capsys.readouterr().err


def test_profiles_list_and_show(tmp_path, capsys):
    assert main(["profiles"]) == 0
    out = capsys.readouterr().out
    for name in (
        "neutral",
        "slow",
        "fast",
        "negative",
        "positive",
        "low_expressivity",
        "high_expressivity",
    ):
        assert f"\n{name} " in f"\n{out}"
    png = tmp_path / "slow.png"
    assert main(["profiles", "show", "slow", "--plot", str(png)]) == 0
    out = capsys.readouterr().out
    assert "joy            0.03  0.03    5.56    5.56" in out
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20_000


def test_profiles_show_unknown(capsys):
    assert main(["profiles", "show", "fsat"]) == 2
    assert "did you mean 'fast'?" in capsys.readouterr().err


def read_frames(path):
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    return rows[0], np.array(rows[1:], dtype=float)


def test_simulate_fast_corner(tmp_path):
    out = tmp_path / "f.csv"
    assert (
        main(
            [
                "simulate",
                "--profile",
                "fast",
                "--gesture",
                "corner:joy",
                "--duration",
                "1",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    header, rows = read_frames(out)
    assert tuple(header) == FRAME_COLUMNS
    assert rows.shape == (60, len(FRAME_COLUMNS))
    col = {c: i for i, c in enumerate(header)}
    assert set(rows[:, col["trial"]]) == {1.0}
    assert rows[:, col["frame"]].tolist() == list(range(60))
    # fast: inc = 1 -> +0.1 per frame; joy's target is 1 at its corner: reached on frame 9.
    c_joy = rows[:, col["c_joy"]]
    assert np.allclose(c_joy[:10], np.arange(1, 11) / 10, atol=1e-12) and c_joy[-1] == 1.0


def test_simulate_inc_half(tmp_path):
    prof = tmp_path / "half.yaml"
    prof.write_text("name: half\ndescription: x\ndefaults: {inc: 0.5, dec: 0.5, curve: linear}\n")
    out = tmp_path / "h.csv"
    assert (
        main(
            [
                "simulate",
                "--profile",
                str(prof),
                "--gesture",
                "corner:joy",
                "--duration",
                "0.5",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    header, rows = read_frames(out)
    c_joy = rows[:, header.index("c_joy")]
    assert np.allclose(np.diff(np.r_[0.0, c_joy])[:20], 0.05, rtol=0, atol=1e-12)
    assert c_joy[19] == 1.0 and np.all(c_joy[20:] == 1.0)


def test_simulate_rate_and_sweep_and_csv(tmp_path):
    out = tmp_path / "s.csv"
    assert (
        main(
            [
                "simulate",
                "--profile",
                "neutral",
                "--gesture",
                "sweep",
                "--duration",
                "2",
                "--rate",
                "120",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    header, rows = read_frames(out)
    assert rows.shape[0] == 240
    assert np.allclose(rows[:, header.index("dt")], 1 / 120)
    traj = tmp_path / "traj.csv"
    traj.write_text("time,x,y,z\n0,0,0,0\n1,1,0,0\n")
    out2 = tmp_path / "c.csv"
    assert (
        main(
            [
                "simulate",
                "--profile",
                "neutral",
                "--gesture",
                str(traj),
                "--duration",
                "1",
                "--out",
                str(out2),
            ]
        )
        == 0
    )
    header, rows = read_frames(out2)
    assert rows[30, header.index("x")] == pytest.approx(0.5)


def test_simulate_errors(tmp_path, capsys):
    out = tmp_path / "x.csv"
    assert (
        main(
            [
                "simulate",
                "--profile",
                "fast",
                "--gesture",
                "corner:jyo",
                "--duration",
                "1",
                "--out",
                str(out),
            ]
        )
        == 2
    )
    assert "unknown emotion 'jyo' in --gesture (did you mean 'joy'?)" in capsys.readouterr().err
    out.write_text("keep me")
    assert (
        main(
            [
                "simulate",
                "--profile",
                "fast",
                "--gesture",
                "center",
                "--duration",
                "1",
                "--out",
                str(out),
            ]
        )
        == 2
    )
    assert "exists" in capsys.readouterr().err and out.read_text() == "keep me"
    traj = tmp_path / "bad.csv"
    traj.write_text("time,x,y,z\n0,0,0,0\n0.5,2,0,0\n")
    assert (
        main(
            [
                "simulate",
                "--profile",
                "fast",
                "--gesture",
                str(traj),
                "--duration",
                "1",
                "--out",
                str(tmp_path / "y.csv"),
            ]
        )
        == 2
    )
    assert f"{traj}:3:5: x: expected a number in [-1, 1], found '2'" in capsys.readouterr().err
