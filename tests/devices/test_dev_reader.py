"""The HID reader thread against a fake device emitting reports at 500 Hz."""

from __future__ import annotations

import json
import time

import pytest
from hid_vectors import T16000M, T16000M_INFO, t16000m_report

from experiment.devices import Calibration, open_source
from experiment.devices.calibration import AxisCalibration
from experiment.devices.hid_fake import FakeStick, FakeTransport
from experiment.devices.hid_transport import DeviceInfo, HidapiDevice, PermissionDenied
from experiment.files.errors import UsageError

CAL = Calibration().for_ranges({"x": (0, 16383), "y": (0, 16383), "rz": (0, 255)})


def wait_for(predicate, timeout=3.0):
    end = time.perf_counter() + timeout
    while time.perf_counter() < end:
        if predicate():
            return True
        time.sleep(0.002)
    return False


def clock():
    return time.perf_counter() - 100.0  # a session clock with another origin


def test_latest_sample_is_the_last_report_read(fake_stick, fake_transport):
    source = open_source("hid", clock=clock, transport=fake_transport)
    source.start()
    time.sleep(0.3)
    source.stop()
    # every report read was published, and the one published last is the last one read
    assert source.reports == fake_stick.reads
    assert fake_stick.reads > 50  # 150 expected at 500 Hz; loose on a busy machine
    assert source.latest_raw()["x"] == (fake_stick.reads - 1) % 16384
    s = source.latest()
    assert s.x == CAL.x.apply((fake_stick.reads - 1) % 16384)
    assert (s.y, s.z, s.connected) == (0.0, 0.0, True)  # Y 8191, Rz 128: inside the dead zone


def test_timestamps_are_monotonic_and_on_the_session_clock(fake_transport):
    with open_source("hid", clock=clock, transport=fake_transport) as source:
        assert wait_for(lambda: source.reports > 0)
        times = []
        end = time.perf_counter() + 0.2
        while time.perf_counter() < end:
            s = source.latest()
            now = clock()
            assert s.time <= now + 1e-6
            times.append(s.time)
            time.sleep(0.0005)  # a frame loop waits on the flip; spinning starves the reader
        assert clock() - source.latest().time < 0.1
    assert all(b >= a for a, b in zip(times, times[1:], strict=False))
    assert len(set(times)) > 20  # ~100 reports in 0.2 s


def test_stop_is_clean_and_idempotent(fake_stick, fake_transport):
    source = open_source("hid", clock=clock, transport=fake_transport)
    source.start()
    assert wait_for(lambda: source.reports > 5)
    source.stop()
    source.stop()
    assert not source._thread.is_alive()
    assert (fake_stick.opens, fake_stick.closes) == (1, 1)
    reads = fake_stick.reads
    time.sleep(0.05)
    assert fake_stick.reads == reads


def steady_stick(x=12000, rate=500.0):
    return FakeStick(T16000M_INFO, T16000M, lambda n: t16000m_report(x, 8191, 128, 0b101), rate)


@pytest.mark.parametrize("loss", ["hold", "centre"])
def test_unplug_reports_disconnected_and_replug_resumes(loss):
    stick = steady_stick()
    source = open_source("hid", clock=clock, loss=loss, transport=FakeTransport([stick]))
    with source:
        assert wait_for(lambda: source.reports > 0)
        before = source.latest()
        stick.unplug()
        assert wait_for(lambda: not source.latest().connected)
        lost = source.latest()
        if loss == "hold":  # the last sample, as it was
            assert (lost.time, lost.x, lost.buttons) == (before.time, before.x, 0b101)
        else:
            assert (lost.x, lost.y, lost.z, lost.buttons) == (0.0, 0.0, 0.0, 0)
        # re-plugged on another path, as Linux does: found again by VID:PID and serial
        stick.info = DeviceInfo(
            b"/dev/hidraw-fake7", 0x044F, 0xB10A, "T.16000M", usage_page=1, usage=4, interface=0
        )
        stick.replug()
        assert wait_for(lambda: source.latest().connected and source.latest().x == before.x)
        assert source.latest().time > before.time
    assert (stick.opens, stick.closes) == (2, 2)


def test_permission_denied_points_to_the_docs():
    stick = FakeStick(T16000M_INFO, T16000M, lambda n: b"", denied=True)
    source = open_source("hid", clock=clock, transport=FakeTransport([stick]))
    with pytest.raises(UsageError, match=r"permission denied .*docs/devices\.md"):
        source.start()


def test_real_open_error_on_linux_names_the_udev_rule(monkeypatch):
    class Module:
        class device:  # noqa: N801 - mimics hidapi
            def open_path(self, path):
                raise OSError("open failed")

    monkeypatch.setattr("sys.platform", "linux")
    monkeypatch.setattr("os.path.exists", lambda p: True)
    monkeypatch.setattr("os.access", lambda p, mode: False)
    with pytest.raises(PermissionDenied, match=r"/dev/hidraw-fake0 .*docs/devices\.md"):
        HidapiDevice(Module, T16000M_INFO).open()


def test_missing_devices_are_usage_errors(fake_transport):
    with pytest.raises(UsageError, match=r"no HID game controller 1234:5678; found: 044F:B10A"):
        open_source("hid:1234:5678", clock=clock, transport=fake_transport)
    with pytest.raises(UsageError, match=r"no HID game controller found"):
        open_source("hid", clock=clock, transport=FakeTransport([]))
    with pytest.raises(UsageError, match=r"expected VID:PID in hexadecimal"):
        open_source("hid:joystick", clock=clock, transport=fake_transport)


def test_real_transport_without_devices_gives_a_clear_error():
    # this machine has no HID controllers (hidapi enumerates none)
    from experiment.devices.hid_transport import HidapiTransport, controllers

    if controllers(HidapiTransport()):
        pytest.skip("a HID controller is attached")
    with pytest.raises(UsageError, match=r"no HID game controller found"):
        open_source("hid", clock=clock)


def test_calibration_naming_an_axis_the_device_lacks(fake_transport):
    cal = Calibration(z=AxisCalibration("dial"), explicit=True)
    source = open_source("hid", clock=clock, calibration=cal, transport=fake_transport)
    with pytest.raises(
        UsageError,
        match=r"reads 'dial' for z, but the device reports only "
        r"these axes: hat, x, y, rz, slider",
    ):
        source.start()


def test_describe_is_json_and_records_the_calibration_in_use(fake_transport):
    with open_source("hid", clock=clock, transport=fake_transport) as source:
        d = json.loads(json.dumps(source.describe()))
    assert (d["kind"], d["vid_pid"], d["name"]) == ("hid", "044F:B10A", "T.16000M")
    assert d["calibration"]["axes"]["y"] == {
        "usage": "y",
        "centre": 8191.5,
        "min": 0,
        "max": 16383,
        "dead_zone": 0.05,
        "invert": True,
    }


def test_a_report_that_breaks_the_decoder_disconnects_and_recovers():
    calls = {"n": 0}

    def report(n):
        calls["n"] += 1
        if calls["n"] == 20:
            raise RuntimeError("garbled")  # raised inside read(), as a broken driver might
        return t16000m_report(12000, 8191, 128)

    stick = FakeStick(T16000M_INFO, T16000M, report, rate_hz=500.0)
    with open_source("hid", clock=clock, transport=FakeTransport([stick])) as source:
        assert wait_for(lambda: source.failure is not None)
        assert source.failure == "RuntimeError: garbled"
        assert wait_for(
            lambda: stick.opens == 2 and source.latest().connected and source.latest().x > 0
        )


def test_a_silent_unplug_is_noticed_by_the_presence_check():
    # some platforms just stop delivering reports: after presence_check_s without any,
    # the reader checks that the stick is still enumerated
    from experiment.devices.hid_reader import HidSource, ReaderSettings

    stick = FakeStick(
        T16000M_INFO, T16000M, lambda n: t16000m_report(12000, 8191, 128), silent_unplug=True
    )
    source = HidSource(
        FakeTransport([stick]),
        T16000M_INFO,
        clock=clock,
        settings=ReaderSettings(presence_check_s=0.1),
    )
    with source:
        assert wait_for(lambda: source.reports > 0)
        stick.unplug()
        assert wait_for(lambda: not source.latest().connected)
        stick.replug()
        assert wait_for(lambda: source.latest().connected and source.latest().x > 0)


def test_the_calibrations_device_is_preferred_over_the_first_stick(fake_stick):
    from experiment.devices.factory import find_controller

    other = FakeStick(
        DeviceInfo(b"/dev/hidraw-fake1", 0x045E, 0x02FF, "Xbox", usage_page=1, usage=5),
        b"",
        lambda n: b"",
    )
    transport = FakeTransport([other, fake_stick])
    assert find_controller("", transport).vid_pid == "045E:02FF"  # the first one
    cal = Calibration(device="044F:B10A")
    assert find_controller("", transport, cal).vid_pid == "044F:B10A"
    assert find_controller("045e:02ff", transport, cal).vid_pid == "045E:02FF"  # spec wins
