"""Inputs: HID joysticks (hidapi), PsychoPy/pyglet joysticks, mouse, scripted and synthetic.

Every input is an :class:`AxisSource` publishing a :class:`Sample` (session-clock
time, calibrated x, y, z in [-1, 1], buttons, connected). :func:`open_source`
builds one from a spec; :class:`Calibration` and :class:`AxisMap` turn raw
device values into the PAD point. See docs/devices.md.
"""

from experiment.devices.calibration import (
    AxisCalibration,
    AxisMap,
    Calibration,
    load_calibration,
    save_calibration,
)
from experiment.devices.factory import open_source
from experiment.devices.sample import AxisSource, LossPolicy, Outages, Sample

__all__ = [
    "AxisCalibration",
    "AxisMap",
    "AxisSource",
    "Calibration",
    "LossPolicy",
    "Outages",
    "Sample",
    "load_calibration",
    "open_source",
    "save_calibration",
]
