"""The commands: padlab hid decode, padlab devices [--watch], padlab calibrate."""

from __future__ import annotations

import argparse
import json
import time

import pytest
from hid_vectors import T16000M, T16000M_INFO, T16000M_REPORT, XBOX, XBOX_REPORT, t16000m_report

from experiment.cli import calibrate as calibrate_cli
from experiment.cli import main
from experiment.cli.devices import list_devices, watch
from experiment.devices import load_calibration
from experiment.devices.calibration import AxisCalibration
from experiment.devices.hid_fake import FakeStick, FakeTransport
from experiment.files.errors import UsageError


def decode_cli(capsys, *args):
    code = main(["hid", "decode", *args])
    out = capsys.readouterr()
    return code, out.out, out.err


def test_hid_decode_t16000m(capsys):
    code, out, _ = decode_cli(
        capsys, "--descriptor", T16000M.hex(" "), "--report", T16000M_REPORT.hex(" ")
    )
    assert code == 0
    assert json.loads(out.splitlines()[-1]) == {
        "x": 8191,
        "y": 16383,
        "rz": 128,
        "slider": 255,
        "hat": 2,
        "buttons": [1],
    }
    assert "application collection: joystick; report IDs: none" in out
    assert "input report: 64 bytes" in out


def test_hid_decode_xbox_from_a_hex_text_file(tmp_path, capsys):
    path = tmp_path / "xbox.txt"
    path.write_text(XBOX.hex(" ") + "\n")
    code, out, _ = decode_cli(capsys, "--descriptor", str(path), "--report", XBOX_REPORT.hex())
    assert code == 0
    assert json.loads(out.splitlines()[-1]) == {
        "x": 32768,
        "y": 0,
        "rx": 65535,
        "ry": 4660,
        "z": 1024,
        "hat": 8,
        "buttons": [1, 2],
    }


def test_hid_decode_commented_c_array_file(tmp_path, capsys):
    # the form descriptor tools print: "0x05, 0x01,  // Usage Page (Generic Desktop)"
    lines = [f"0x{b:02X},  // item byte {i}" for i, b in enumerate(XBOX)]
    path = tmp_path / "xbox.h"
    path.write_text("/* Xbox One controller */\n" + "\n".join(lines) + "\n")
    code, out, _ = decode_cli(capsys, "--descriptor", str(path), "--report", XBOX_REPORT.hex())
    assert code == 0 and json.loads(out.splitlines()[-1])["ry"] == 4660


def test_hid_decode_raw_binary_file_without_report_lists_fields(tmp_path, capsys):
    path = tmp_path / "t16000m.bin"
    path.write_bytes(T16000M)
    code, out, _ = decode_cli(capsys, "--descriptor", str(path))
    assert code == 0
    fields = [line for line in out.splitlines() if line.startswith("  ")]
    assert len(fields) == 10  # 9 input items + 1 feature item
    assert "bits   24 14x1   var" in fields[3] and fields[3].endswith("logical 0..16383  x")


def test_hid_decode_centred_hat_is_null(capsys):
    report = bytearray(XBOX_REPORT)
    report[12] = 0
    _, out, _ = decode_cli(capsys, "--descriptor", XBOX.hex(), "--report", report.hex())
    assert json.loads(out.splitlines()[-1])["hat"] is None


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["--descriptor", "05 01 zz"],
            "--descriptor: expected hexadecimal bytes like '05 01 09 04', found 'zz'",
        ),
        (["--descriptor", "missing.bin"], "--descriptor: no such file 'missing.bin'"),
        (["--descriptor", "05 01 26 ff"], "report descriptor truncated at byte 2"),
        (
            ["--descriptor", "85 01 09 30 75 08 95 01 81 02", "--report", "02 10"],
            "--report: report ID 2 is not an input report of this descriptor (input report IDs: 1)",
        ),
        (["--descriptor", XBOX.hex(), "--report", "0g"], "--report: expected hexadecimal bytes"),
        (
            ["--descriptor", "06 00 ff 09 01 75 08 95 04 b1 02", "--report", "00"],
            "--report: the descriptor declares no input report to decode",
        ),
    ],
)
def test_hid_decode_bad_input_exits_2_with_a_message(capsys, args, message):
    code, out, err = decode_cli(capsys, *args)
    assert code == 2
    assert err.startswith("padlab: error: ") and message in err


def test_devices_lists_nothing_and_exits_0(capsys, monkeypatch):
    monkeypatch.setattr("experiment.devices.pyglet_joystick.pyglet_joysticks", lambda: [])
    assert list_devices(FakeTransport([])) == 0
    assert "no controllers found" in capsys.readouterr().out


def test_devices_on_this_machine_exits_0(capsys):
    assert main(["devices"]) == 0
    out = capsys.readouterr().out
    assert "no controllers found" in out or "hid:" in out or "joystick:" in out


def test_devices_lists_a_controller_with_its_axes(capsys, fake_transport):
    assert list_devices(fake_transport) == 0
    out = capsys.readouterr().out
    assert "  hid:044F:B10A  joystick   Thrustmaster T.16000M\n" in out
    assert (
        "/dev/hidraw-fake0: hat 0..7, x 0..16383, y 0..16383, rz 0..255, slider 0..255; "
        "16 button(s)"
    ) in out


def test_devices_lists_a_controller_it_may_not_open(capsys):
    stick = FakeStick(T16000M_INFO, T16000M, lambda n: b"", denied=True)
    list_devices(FakeTransport([stick]))
    assert (
        "cannot open it: permission denied (install the udev rule, see docs/devices.md)"
        in capsys.readouterr().out
    )


def test_devices_watch_prints_calibrated_and_raw_values(capsys, fake_transport):
    assert watch("hid", None, 0.12, transport=fake_transport, rate_hz=50) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "watching T.16000M (hid); Ctrl-C stops"
    assert len(lines) >= 3 and "y +0.000" in lines[-1]
    assert "connected  raw x=" in lines[-1] and "y=8191 rz=128 slider=0 hat=None" in lines[-1]


def test_devices_watch_refuses_the_mouse():
    with pytest.raises(UsageError, match=r"the mouse input needs a PsychoPy window"):
        watch("mouse", None, 0.1)


class StickHand:
    """A fake T.16000M whose position a scripted 'experimenter' sets at each prompt."""

    def __init__(self):
        self.x, self.y, self.rz = 8000, 8300, 130
        self.resting = True
        self.stick = FakeStick(T16000M_INFO, T16000M, self.report, rate_hz=500.0)
        self.prompts: list[str] = []

    def report(self, n: int) -> bytes:
        jitter = n % 3 - 1 if self.resting else 0  # -1, 0, +1: the jitter at rest
        return t16000m_report(self.x + jitter, self.y + jitter, self.rz)

    def hold(self, **pos):
        for k, v in pos.items():
            setattr(self, k, v)
        time.sleep(0.03)  # long enough for the 5 ms recorder to see it

    def ask(self, text: str) -> str:
        self.prompts.append(text)
        self.resting = "Let go" in text
        if "extremes" in text:
            for x, y in ((100, 8300), (16300, 8300), (8000, 0), (8000, 16383), (8000, 8300)):
                self.hold(x=x, y=y)
        elif "Twist" in text:
            for rz in (2, 253, 130):
                self.hold(rz=rz)
        return ""


def _args(out, **kw):
    return argparse.Namespace(
        device=kw.get("device"),
        out=str(out),
        force=kw.get("force", False),
        dead_zone=kw.get("dead_zone", 0.05),
    )


def test_calibrate_walks_through_the_steps_and_saves(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(calibrate_cli, "REST_S", 0.15)
    hand = StickHand()
    out = tmp_path / "stick.yaml"
    code = calibrate_cli.run(
        _args(out, device="044f:b10a"), transport=FakeTransport([hand.stick]), ask=hand.ask
    )
    assert code == 0
    assert [p.split(" ")[0] for p in hand.prompts] == ["Let", "Move", "Twist", "Let"]
    cal = load_calibration(out)
    # centre = median of the rest samples (8000 +- 1 jitter), range = the extremes visited
    assert cal.x == AxisCalibration("x", 8000.0, 100.0, 16300.0, 0.05, False)
    assert cal.y == AxisCalibration("y", 8300.0, 0.0, 16383.0, 0.05, True)
    assert cal.z == AxisCalibration("rz", 130.0, 2.0, 253.0, 0.05, False)
    assert cal.device == "044F:B10A"
    assert f"saved {out}" in capsys.readouterr().out
    with pytest.raises(UsageError, match=r"already exists; choose another --out or pass --force"):
        calibrate_cli.run(_args(out), transport=FakeTransport([hand.stick]), ask=hand.ask)


def test_calibrate_refuses_an_axis_that_did_not_move(tmp_path, monkeypatch):
    monkeypatch.setattr(calibrate_cli, "REST_S", 0.1)
    hand = StickHand()
    hand.ask = lambda text: ""  # the experimenter never moves the stick
    with pytest.raises(UsageError, match=r"x \(x\) moved only over 7999\.\.8001 of 0\.\.16383"):
        calibrate_cli.run(
            _args(tmp_path / "c.yaml"), transport=FakeTransport([hand.stick]), ask=hand.ask
        )
    assert not (tmp_path / "c.yaml").exists()
