"""``open_source(spec, clock=...)``: the input named on the command line or in a protocol.

Specs: ``hid`` (the first HID game controller), ``hid:VID:PID``, ``joystick``
(PsychoPy/pyglet, ``joystick:N`` for the N-th), ``mouse`` (needs the window),
``scripted:FILE.csv`` and ``simulated`` (the seeded synthetic gesture). The
source is returned unstarted: call ``start()`` (or use it as a context manager).
"""

from __future__ import annotations

import os
import sys
from typing import Any

from experiment.devices.calibration import Calibration, parse_vid_pid
from experiment.devices.hid_transport import DOCS, DeviceInfo, HidTransport, controllers
from experiment.devices.sample import AxisSource, Clock, LossPolicy
from experiment.files.errors import UsageError, suggest

KINDS = ("hid", "joystick", "mouse", "scripted", "simulated")
SPECS = ("hid", "hid:VID:PID", "joystick", "joystick:N", "mouse", "scripted:FILE.csv", "simulated")


def open_source(
    spec: str,
    *,
    clock: Clock,
    window: Any = None,
    calibration: Calibration | None = None,
    seed: int = 0,
    loss: str = "hold",
    transport: HidTransport | None = None,
) -> AxisSource:
    """Build the source ``spec`` names; UsageError (with advice) when it cannot."""
    kind, _, arg = spec.partition(":")
    policy = LossPolicy.named(loss)
    if kind == "hid":
        return _hid(arg, clock, calibration, policy, transport)
    if kind == "joystick":
        return _joystick(arg, clock, window, calibration)
    if kind == "mouse":
        from experiment.devices.mouse import MouseSource

        return MouseSource(window, clock=clock)
    if kind == "scripted":
        from experiment.devices.scripted import ScriptedSource, load_trajectory

        if not arg:
            raise UsageError("expected scripted:FILE.csv (columns time,x,y,z[,buttons])")
        return ScriptedSource(load_trajectory(arg), clock=clock, loss=policy)
    if kind == "simulated" and not arg:
        from experiment.devices.synthetic import SyntheticGesture, SyntheticSource

        return SyntheticSource(SyntheticGesture(seed), clock=clock, loss=policy)
    raise UsageError(
        f"unknown input '{spec}'{suggest(kind, KINDS)}; expected one of {', '.join(SPECS)}"
    )


def default_transport() -> HidTransport:
    from experiment.devices.hid_transport import HidapiTransport

    return HidapiTransport()


def find_controller(
    arg: str, transport: HidTransport, calibration: Calibration | None = None
) -> DeviceInfo:
    """The controller ``VID:PID`` names (or the calibration's, or the first one)."""
    found = controllers(transport)
    wanted = arg or (calibration.device if calibration and calibration.device else "")
    if not found:
        raise UsageError(
            "no HID game controller found; plug the stick in, check with "
            "'padlab devices', or pilot with the 'mouse' or 'simulated' input"
        )
    if not wanted:
        return found[0]
    vid, pid = parse_vid_pid(wanted)
    for info in found:
        if (info.vendor_id, info.product_id) == (vid, pid):
            return info
    listed = ", ".join(i.label() for i in found)
    raise UsageError(f"no HID game controller {vid:04X}:{pid:04X}; found: {listed}")


def _check_permission(info: DeviceInfo) -> None:
    path = info.path.decode("utf-8", "replace")
    if (
        sys.platform.startswith("linux")
        and path.startswith("/dev/")
        and os.path.exists(path)
        and not os.access(path, os.R_OK | os.W_OK)
    ):
        raise UsageError(
            f"permission denied on {path} ({info.label()}); install the udev "
            f"rule described in {DOCS}, then unplug and re-plug the stick"
        )


def _hid(
    arg: str,
    clock: Clock,
    calibration: Calibration | None,
    loss: LossPolicy,
    transport: HidTransport | None,
) -> AxisSource:
    from experiment.devices.hid_reader import HidSource, ReaderSettings

    transport = transport or default_transport()
    info = find_controller(arg, transport, calibration)
    _check_permission(info)
    return HidSource(
        transport, info, clock=clock, calibration=calibration, settings=ReaderSettings(loss=loss)
    )


def _joystick(arg: str, clock: Clock, window: Any, calibration: Calibration | None) -> AxisSource:
    from experiment.devices.pyglet_joystick import JoystickSource, pyglet_joysticks

    sticks = pyglet_joysticks()
    try:
        index = int(arg) if arg else 0
    except ValueError:
        raise UsageError(f"expected joystick:N with N a number, found 'joystick:{arg}'") from None
    if not sticks:
        raise UsageError(
            "no joystick found by PsychoPy/pyglet (no /dev/input devices); see 'padlab devices'"
        )
    if not 0 <= index < len(sticks):
        raise UsageError(
            f"joystick:{index}: only {len(sticks)} joystick(s) attached (numbered from 0)"
        )
    return JoystickSource(sticks[index], clock=clock, window=window, calibration=calibration)
