"""Calibration maths, calibration files and the axis map."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from experiment.devices import AxisMap, Calibration, Sample, load_calibration, save_calibration
from experiment.devices.calibration import AxisCalibration
from experiment.files.errors import InputError, UsageError
from experiment.files.validate import validate_path

# an asymmetric axis: centre 600 in 0..1000, dead zone 10 %
AX = AxisCalibration("x", centre=600, minimum=0, maximum=1000, dead_zone=0.1)


@pytest.mark.parametrize(
    ("raw", "expected"),
    [
        (600, 0.0),  # centre
        (1000, 1.0),  # stop
        (0, -1.0),  # other stop
        (640, 0.0),  # u = 40/400 = 0.1: the dead-zone edge
        (800, (0.5 - 0.1) / 0.9),  # u = 200/400 = 0.5 -> (0.5 - 0.1) / (1 - 0.1)
        (300, -(0.5 - 0.1) / 0.9),  # u = -300/600 = -0.5
        (1200, 1.0),  # beyond the calibrated range: clipped
    ],
)
def test_axis_rescales_around_the_centre_with_a_rescaling_dead_zone(raw, expected):
    assert AX.apply(raw) == pytest.approx(expected, abs=1e-12)


def test_dead_zone_output_is_continuous_at_its_edge():
    # just outside the edge the output is close to 0, not a jump to the dead-zone value
    just_out = 640 + 1e-6 * 400
    assert 0.0 < AX.apply(just_out) < 1e-5


def test_invert_negates():
    ax = AxisCalibration("y", centre=0, minimum=-1, maximum=1, dead_zone=0.0, invert=True)
    assert (ax.apply(1.0), ax.apply(-0.25)) == (-1.0, 0.25)


def test_default_calibration_reads_x_y_rz_with_y_pushed_forward_positive():
    cal = Calibration().for_ranges({"x": (0, 16383), "y": (0, 16383), "rz": (0, 255)})
    assert (cal.x.usage, cal.y.usage, cal.z.usage) == ("x", "y", "rz")
    # HID Y is 0 when the stick is pushed forward: that is +1
    assert cal.apply({"x": 16383, "y": 0, "rz": 0}) == (1.0, 1.0, -1.0)
    assert cal.x.centre == 8191.5


def test_default_twist_falls_back_when_the_device_has_no_rz():
    cal = Calibration().for_ranges({"x": (0, 255), "y": (0, 255), "z": (0, 255)})
    assert cal.z.usage == "z"
    with pytest.raises(
        UsageError,
        match=r"reads 'rz' for z, but the device reports only "
        r"these axes: x, y$",
    ):
        Calibration().for_ranges({"x": (0, 255), "y": (0, 255)})


def test_missing_raw_value_reads_as_centre():
    cal = Calibration().for_ranges({"x": (0, 255), "y": (0, 255), "rz": (0, 255)})
    assert cal.apply({"x": 255}) == (1.0, 0.0, 0.0)


def test_save_and_load_round_trip(tmp_path):
    cal = Calibration(
        AxisCalibration("x", 8000.0, 100.0, 16000.0, 0.07, False),
        AxisCalibration("y", 8200.0, 0.0, 16383.0, 0.05, True),
        AxisCalibration("rz", 130.0, 3.0, 250.0, 0.1, False),
        device="044F:B10A",
    )
    path = save_calibration(cal, tmp_path / "stick.yaml")
    back = load_calibration(path)
    assert back == Calibration(cal.x, cal.y, cal.z, device="044F:B10A", explicit=True)
    assert validate_path(path) == "calibration"
    with pytest.raises(UsageError, match=r"already exists; choose another --out or pass --force"):
        save_calibration(cal, path)


def test_partial_file_uses_the_logical_range(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(
        "format: padlab-calibration\naxes:\n  x: {usage: x}\n  y: {usage: y}\n"
        "  z: {usage: slider, dead_zone: 0.2}\n"
    )
    cal = load_calibration(path).for_ranges({"x": (0, 10), "y": (0, 10), "slider": (0, 255)})
    assert (cal.y.invert, cal.z.usage, cal.z.centre, cal.z.dead_zone) == (
        True,
        "slider",
        127.5,
        0.2,
    )


def test_bad_file_reports_every_problem_with_its_position(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(
        "format: padlab-calibration\n"
        "device: joystick\n"
        "axes:\n"
        "  x: {usage: xx, min: 10, max: 5}\n"
        "  y: {usage: y, dead_zone: 1.5, invrt: true}\n"
    )
    with pytest.raises(InputError) as err:
        load_calibration(path)
    lines = [str(p) for p in err.value.problems]
    assert lines == [
        f"{path}:2:9: device: expected VID:PID in hexadecimal like 044F:B10A, "
        f"found string 'joystick'",
        f"{path}:4:3: axes: missing required key 'z'",
        f"{path}:4:14: axes.x.usage: expected one of x, y, z, rx, ry, rz, slider, dial, wheel, "
        f"rudder, throttle; found string 'xx' (did you mean 'x'?)",
        f"{path}:4:32: axes.x.max: expected max greater than min (10), found 5",
        f"{path}:5:28: axes.y.dead_zone: expected a number in [0, 1), found 1.5",
        f"{path}:5:33: axes.y.invrt: unknown key 'invrt' (did you mean 'invert'?); "
        f"allowed keys: usage, centre, min, max, dead_zone, invert",
    ]


def test_axis_map_default_and_inversion():
    s = Sample(0.0, 0.1, -0.2, 0.3)
    assert AxisMap().apply(s).tolist() == [0.1, -0.2, 0.3]
    assert AxisMap("-y", "x", "-z").apply(s).tolist() == [0.2, 0.1, -0.3]
    assert isinstance(AxisMap().apply(s), np.ndarray)


def test_axis_map_rejects_reused_axes_in_code():
    with pytest.raises(ValueError, match=r"each of x, y, z must be used once"):
        AxisMap("x", "-x", "z")


@given(
    lo=st.integers(-40000, 40000),
    span=st.integers(10, 80000),
    centre_frac=st.floats(0.1, 0.9),
    dz=st.floats(0.0, 0.5),
    raws=st.lists(st.floats(0.0, 1.0), min_size=2, max_size=20),
)
def test_calibrated_axis_is_monotonic_bounded_and_exact_at_centre_and_stops(
    lo, span, centre_frac, dz, raws
):
    hi = lo + span
    c = lo + centre_frac * span
    ax = AxisCalibration("x", c, lo, hi, dz)
    assert (ax.apply(c), ax.apply(lo), ax.apply(hi)) == (0.0, -1.0, 1.0)
    values = sorted(lo + r * span for r in raws)
    out = [ax.apply(v) for v in values]
    assert all(-1.0 <= o <= 1.0 for o in out)
    assert all(b >= a for a, b in zip(out, out[1:], strict=False))
