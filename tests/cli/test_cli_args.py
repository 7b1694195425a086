"""Command-line checks (issue #13, item 7): each case was a traceback (exit 1), a silent
acceptance or a write outside the data folder; now a clear message and exit 2."""

from __future__ import annotations

from pathlib import Path

import pytest

from experiment.cli import main

TINY = str(Path(__file__).resolve().parents[1] / "session" / "data" / "tiny.yaml")


def exit_2(capsys, *argv) -> str:
    """Run padlab; it must exit 2 (argparse's SystemExit or a returned 2); the stderr."""
    try:
        code = main(list(argv))
    except SystemExit as exc:
        code = exc.code
    assert code == 2
    return capsys.readouterr().err


def test_data_pointing_at_a_regular_file(tmp_path, capsys):
    f = tmp_path / "file"
    f.write_text("x")
    err = exit_2(capsys, "run", TINY, "--participant", "1", "--data", str(f))
    assert "exists and is not a folder" in err and f.read_text() == "x"


@pytest.mark.parametrize("where", ["/dev/null", "/proc/self", "/sys/kernel"])
def test_data_on_a_pseudo_file_system(capsys, where):
    assert "pseudo file system" in exit_2(
        capsys, "run", TINY, "--participant", "1", "--data", where
    )


def test_empty_data_is_not_the_current_folder(capsys):
    assert "empty string" in exit_2(capsys, "run", TINY, "--participant", "1", "--data", "")


def test_long_participant_id(tmp_path, capsys):
    err = exit_2(capsys, "run", TINY, "--participant", "p" * 300, "--data", str(tmp_path))
    assert "participant is 300 characters long; at most 64" in err
    assert list(tmp_path.iterdir()) == []


def test_plan_refuses_what_run_refuses(capsys):
    err = exit_2(capsys, "plan", TINY, "--participant", "../x")
    assert "participant '../x' cannot be used in a folder name" in err


@pytest.mark.parametrize(
    ("size", "words"),
    [
        ("100000x100000", "window size too large"),
        ("0x0", "too small"),
        ("1x2x3", "WIDTHxHEIGHT"),
    ],
)
def test_window_size_bounds(capsys, size, words):
    assert words in exit_2(capsys, "run", TINY, "--participant", "1", "--size", size)


@pytest.mark.parametrize(
    ("spec", "words"),
    [
        ("mouse:3", "input 'mouse' takes no argument"),
        ("simulated:x", "takes no argument"),
        ("hid:zzzz:1", "expected VID:PID in hexadecimal like 044F:B10A, found 'zzzz:1'"),
        ("joystick:-1", "expected joystick:N"),
        ("scripted", "expected scripted:FILE.csv"),
        ("keyboard", "unknown input 'keyboard'"),
    ],
)
def test_input_spec_syntax(capsys, spec, words):
    assert words in exit_2(capsys, "run", TINY, "--participant", "1", "--input", spec)


@pytest.mark.parametrize(
    ("duration", "words"),
    [
        ("inf", "--duration must be a number in (0, 86400]"),
        ("nan", "--duration must be"),
        ("-1", "--duration must be"),
        ("0", "--duration must be"),
        ("1e9", "--duration must be"),
    ],
)
def test_simulate_duration(tmp_path, capsys, duration, words):
    err = exit_2(
        capsys,
        "simulate",
        "--profile",
        "fast",
        "--gesture",
        "center",
        "--duration",
        duration,
        "--out",
        str(tmp_path / "o.csv"),
    )
    assert words in err and not (tmp_path / "o.csv").exists()


def test_simulate_frame_budget(tmp_path, capsys):
    err = exit_2(
        capsys,
        "simulate",
        "--profile",
        "fast",
        "--gesture",
        "center",
        "--duration",
        "86400",
        "--rate",
        "1000",
        "--out",
        str(tmp_path / "o.csv"),
    )
    assert "86400000 frames; at most 1000000" in err


def test_simulate_out_needs_an_existing_folder(tmp_path, capsys):
    err = exit_2(
        capsys,
        "simulate",
        "--profile",
        "fast",
        "--gesture",
        "center",
        "--duration",
        "1",
        "--out",
        str(tmp_path / "a" / "b" / "o.csv"),
    )
    assert "does not exist; create it first" in err and not (tmp_path / "a").exists()


def test_render_out_needs_an_existing_folder(tmp_path, capsys):
    err = exit_2(capsys, "render", "--out", str(tmp_path / "a" / "b.png"))
    assert "does not exist; create it first" in err and not (tmp_path / "a").exists()


def test_screenshot_needs_an_existing_folder(tmp_path, capsys):
    err = exit_2(
        capsys,
        "run",
        TINY,
        "--participant",
        "1",
        "--data",
        str(tmp_path / "d"),
        "--screenshot",
        str(tmp_path / "a" / "s.png"),
    )
    assert "does not exist; create it first" in err and not (tmp_path / "a").exists()


def test_replay_fps_and_size(tmp_path, capsys):
    assert "--fps must be" in exit_2(
        capsys,
        "replay",
        str(tmp_path),
        "--trial",
        "1",
        "--out",
        str(tmp_path / "o.gif"),
        "--fps",
        "inf",
    )
    assert "--size must be" in exit_2(
        capsys,
        "replay",
        str(tmp_path),
        "--trial",
        "1",
        "--out",
        str(tmp_path / "o.gif"),
        "--size",
        "100000",
    )
