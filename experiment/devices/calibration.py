"""Calibration (raw device values -> x, y, z in [-1, 1]) and the axis map (x, y, z -> P, A, D).

Per axis: the device usage that feeds it, a centre, the range (min/max), a dead
zone that *rescales* (0 at the dead-zone edge rising continuously to +-1 at the
stop) and an inversion. The default reads HID X, Y and Rz, with Y inverted so
that pushing the stick forward gives +y. A calibration file is YAML::

    format: padlab-calibration
    device: 044F:B10A          # optional: the stick it was made for
    axes:
      x: {usage: x, centre: 8191, min: 0, max: 16383, dead_zone: 0.05, invert: false}
      y: {usage: y, centre: 8191, min: 0, max: 16383, dead_zone: 0.05, invert: true}
      z: {usage: rz, centre: 128, min: 0, max: 255, dead_zone: 0.08, invert: false}

``centre``, ``min`` and ``max`` may be left out: the device's logical range is used.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any, cast

import numpy as np
import yaml

from experiment.devices.hid_report import AXIS_NAMES
from experiment.devices.sample import Sample
from experiment.files.checks import Checker
from experiment.files.errors import UsageError
from experiment.files.yamlio import load_located

FORMAT = "padlab-calibration"
STICK_AXES = ("x", "y", "z")
DEFAULT_DEAD_ZONE = 0.05
#: Devices without Rz: the twist (z) falls back to the first of these they report.
Z_FALLBACK = ("rz", "z", "rudder", "rx", "slider", "dial")


@dataclass(frozen=True)
class AxisCalibration:
    """One stick axis: ``usage`` (device axis name) and its centre, range, dead zone."""

    usage: str
    centre: float | None = None
    minimum: float | None = None
    maximum: float | None = None
    dead_zone: float = DEFAULT_DEAD_ZONE
    invert: bool = False

    def resolved(self, low: float, high: float) -> AxisCalibration:
        """Fill a missing range from the logical range ``low..high`` (centre = midpoint)."""
        lo = low if self.minimum is None else self.minimum
        hi = high if self.maximum is None else self.maximum
        c = (lo + hi) / 2 if self.centre is None else self.centre
        return replace(self, centre=c, minimum=lo, maximum=hi)

    def apply(self, raw: float) -> float:
        """Calibrated value in [-1, 1] of a raw value (call :meth:`resolved` first)."""
        c, lo, hi = cast(float, self.centre), cast(float, self.minimum), cast(float, self.maximum)
        span = (hi - c) if raw >= c else (c - lo)
        u = (raw - c) / span if span > 0 else 0.0
        u = 1.0 if u > 1.0 else (-1.0 if u < -1.0 else u)
        a = abs(u)
        dz = self.dead_zone
        v = 0.0 if a <= dz else math.copysign((a - dz) / (1.0 - dz), u)
        return -v if self.invert and v else v  # (no -0.0)


@dataclass(frozen=True)
class Calibration:
    """How raw device axes become the stick's x, y, z (see the module docstring)."""

    x: AxisCalibration = AxisCalibration("x")
    y: AxisCalibration = AxisCalibration("y", invert=True)
    z: AxisCalibration = AxisCalibration("rz")
    device: str | None = None  # VID:PID it was made for
    explicit: bool = False  # True when read from a file (no usage fallback then)

    @classmethod
    def unit(cls, dead_zone: float = 0.0) -> Calibration:
        """Sources that already give [-1, 1] values named x, y, z (mouse, pyglet)."""

        def ax(name: str) -> AxisCalibration:
            return AxisCalibration(name, 0.0, -1.0, 1.0, dead_zone)

        return cls(ax("x"), ax("y"), ax("z"))

    def axes(self) -> tuple[AxisCalibration, AxisCalibration, AxisCalibration]:
        return (self.x, self.y, self.z)

    def for_ranges(self, ranges: Mapping[str, tuple[float, float]]) -> Calibration:
        """Resolve against a device's axis ranges; UsageError if an axis is missing."""
        out = []
        for stick, axis in zip(STICK_AXES, self.axes(), strict=True):
            if axis.usage not in ranges and stick == "z" and not self.explicit:
                found = next((u for u in Z_FALLBACK if u in ranges), None)
                axis = replace(axis, usage=found) if found else axis
            if axis.usage not in ranges:
                have = ", ".join(ranges) or "none"
                raise UsageError(
                    f"the calibration reads '{axis.usage}' for {stick}, but the "
                    f"device reports only these axes: {have}"
                )
            out.append(axis.resolved(*ranges[axis.usage]))
        return replace(self, x=out[0], y=out[1], z=out[2])

    def apply(self, raw: Mapping[str, float | None]) -> tuple[float, float, float]:
        """(x, y, z) from a dict of raw values by usage (missing values read as the centre)."""
        return tuple(  # type: ignore[return-value]
            a.apply(cast(float, a.centre if raw.get(a.usage) is None else raw[a.usage]))
            for a in self.axes()
        )

    def to_dict(self) -> dict[str, Any]:
        """The YAML/JSON form (also recorded in session.json)."""
        axes = {}
        for name, a in zip(STICK_AXES, self.axes(), strict=True):
            d = asdict(a)
            entry: dict[str, Any] = {"usage": a.usage}
            for key, out_key in (("centre", "centre"), ("minimum", "min"), ("maximum", "max")):
                if d[key] is not None:
                    entry[out_key] = d[key]
            entry.update(dead_zone=a.dead_zone, invert=a.invert)
            axes[name] = entry
        out: dict[str, Any] = {"format": FORMAT}
        if self.device:
            out["device"] = self.device
        out["axes"] = axes
        return out


# -- files -----------------------------------------------------------------------------


def looks_like(path: Path, data: Any) -> bool:
    """Validator detection: a mapping with ``format: padlab-calibration``."""
    return isinstance(data, dict) and data.get("format") == FORMAT


def validate_file(path: str | Path) -> None:
    load_calibration(path)


def load_calibration(path: str | Path) -> Calibration:
    """Read and validate a calibration file; every problem is reported at once."""
    data, loc = load_located(path)
    ck = Checker(loc)
    top = ck.mapping(data, ())
    if top is None:
        ck.done()
    assert top is not None  # ck.done() raised: mapping() recorded the problem
    ck.keys(top, (), required=("format", "axes"), optional=("device", "name", "created"))
    if "format" in top:
        ck.choice(top["format"], ("format",), (FORMAT,))
    device = top.get("device")
    if device is not None and ck.string(device, ("device",)) is not None:
        if _parse_vid_pid(device) is None:
            ck.error(
                ("device",),
                f"expected VID:PID in hexadecimal like 044F:B10A, found string {device!r}",
            )
    axes_map = ck.mapping(top.get("axes", {}), ("axes",)) or {}
    ck.keys(axes_map, ("axes",), required=STICK_AXES)
    axes = {n: _axis(ck, axes_map[n], ("axes", n), n) for n in STICK_AXES if n in axes_map}
    ck.done()
    x, y, z = (axes[n] for n in STICK_AXES)
    assert x is not None and y is not None and z is not None  # else ck.done() raised
    return Calibration(x, y, z, device=device, explicit=True)


def _axis(ck: Checker, value: Any, path: tuple, stick: str) -> AxisCalibration | None:
    m = ck.mapping(value, path)
    if m is None:
        return None
    ck.keys(m, path, required=("usage",), optional=("centre", "min", "max", "dead_zone", "invert"))
    usage = ck.choice(m.get("usage"), (*path, "usage"), AXIS_NAMES) if "usage" in m else None
    nums = {k: ck.number(m[k], (*path, k)) for k in ("centre", "min", "max") if k in m}
    dz = ck.number(
        m.get("dead_zone", DEFAULT_DEAD_ZONE),
        (*path, "dead_zone"),
        low=0.0,
        high=1.0,
        high_open=True,
    )
    inv = ck.boolean(m.get("invert", stick == "y"), (*path, "invert"))
    lo, c, hi = nums.get("min"), nums.get("centre"), nums.get("max")
    if lo is not None and hi is not None and lo >= hi:
        ck.error((*path, "max"), f"expected max greater than min ({lo!r}), found {hi!r}")
    elif c is not None and ((lo is not None and c < lo) or (hi is not None and c > hi)):
        ck.error((*path, "centre"), f"expected a centre between min and max, found {c!r}")
    if usage is None or dz is None or inv is None:
        return None
    return AxisCalibration(usage, c, lo, hi, dz, inv)


def save_calibration(cal: Calibration, path: str | Path, *, overwrite: bool = False) -> Path:
    """Write ``cal`` as YAML; refuses to replace an existing file unless ``overwrite``."""
    path = Path(path)
    if path.exists() and not overwrite:
        raise UsageError(f"{path} already exists; choose another --out or pass --force")
    text = "# PADlab joystick calibration (padlab calibrate)\n"
    text += yaml.safe_dump(cal.to_dict(), sort_keys=False, default_flow_style=None)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(path)
    return path


def _parse_vid_pid(text: str) -> tuple[int, int] | None:
    parts = str(text).split(":")
    try:
        vid, pid = (int(p, 16) for p in parts)
    except ValueError:
        return None
    return (vid, pid) if 0 <= vid <= 0xFFFF and 0 <= pid <= 0xFFFF else None


def parse_vid_pid(text: str) -> tuple[int, int]:
    """``"044F:B10A"`` -> (0x044F, 0xB10A); UsageError otherwise."""
    out = _parse_vid_pid(text) if len(str(text).split(":")) == 2 else None
    if out is None:
        raise UsageError(f"expected VID:PID in hexadecimal like 044F:B10A, found '{text}'")
    return out


# -- the axis map ----------------------------------------------------------------------

SIGNED_AXES = ("x", "y", "z", "-x", "-y", "-z")
PAD = ("pleasure", "arousal", "dominance")


@dataclass(frozen=True)
class AxisMap:
    """Which stick axis drives pleasure, arousal and dominance (``-x`` inverts)."""

    pleasure: str = "x"
    arousal: str = "y"
    dominance: str = "z"

    def __post_init__(self) -> None:
        values = (self.pleasure, self.arousal, self.dominance)
        bad = [v for v in values if v not in SIGNED_AXES]
        if bad:
            raise ValueError(f"axis map values must be one of {SIGNED_AXES}, found {bad}")
        letters = [v.lstrip("-") for v in values]
        if len(set(letters)) != 3:
            raise ValueError(f"each of x, y, z must be used once, found {values}")
        idx = tuple("xyz".index(v) for v in letters)
        signs = tuple(-1.0 if v.startswith("-") else 1.0 for v in values)
        object.__setattr__(self, "_index", idx)
        object.__setattr__(self, "_sign", np.array(signs))

    def apply(self, sample: Sample) -> np.ndarray:
        """The PAD point (3,) of a sample."""
        xyz = (sample.x, sample.y, sample.z)
        i, j, k = self._index  # type: ignore[attr-defined]
        return np.array((xyz[i], xyz[j], xyz[k])) * self._sign  # type: ignore[attr-defined]

    def to_dict(self) -> dict[str, str]:
        return {"pleasure": self.pleasure, "arousal": self.arousal, "dominance": self.dominance}
