"""Decode input reports with a plan compiled from a :class:`Descriptor`.

``ReportDecoder(descriptor).decode(data)`` returns ``{"x": 8191, ..., "hat": 2 | None,
"buttons": bitmask}`` for the named axes of Generic Desktop (x, y, z, rx, ry, rz, slider,
dial, wheel, hat) and Simulation Controls (rudder, throttle), and the buttons (bit 0 =
HID usage Button 1, which PADlab calls button 0), from variable or array items. Fields
are packed least-significant bit first; values are sign-extended only when the logical
minimum is negative.
"""

from __future__ import annotations

from dataclasses import dataclass

from experiment.devices.hid_descriptor import Descriptor, Field, usage_name

#: The axis names the decoder extracts, in the order they are printed.
AXIS_NAMES = ("x", "y", "z", "rx", "ry", "rz", "slider", "dial", "wheel", "rudder", "throttle")

_Axis = tuple[str, int, int, int]  # name, bit offset, mask, sign bit (0 = unsigned)


@dataclass(frozen=True)
class _Plan:
    axes: tuple[_Axis, ...]
    hat: tuple[int, int, int, int, int] | None  # offset, mask, sign, logical min, max
    button_runs: tuple[tuple[int, int, int], ...]  # offset, mask of count bits, shift
    button_arrays: tuple[tuple[int, int, int, int, Field], ...]  # offset, size, mask, count
    length: int  # bytes after the report ID


def _sign(f: Field) -> int:
    return 1 << (f.size - 1) if f.signed and f.size else 0


def _compile(fields: list[Field], length: int) -> _Plan:
    axes: list[_Axis] = []
    hat = None
    bits: list[tuple[int, int]] = []  # (bit offset, button number) of 1-bit buttons
    arrays = []
    seen: set[str] = set()
    for f in fields:
        if f.constant or f.size == 0 or f.count == 0 or f.size > 32:
            continue  # padding (Report Size 0 is tolerated as empty), or not an axis
        mask = (1 << f.size) - 1
        if not f.variable:
            if any(r.page == 0x09 for r in f.usages):
                arrays.append((f.offset, f.size, mask, f.count, f))
            continue
        for i in range(f.count):
            usage = f.usage_at(i)
            if usage is None:
                continue
            off = f.offset + i * f.size
            page, number = usage
            if page == 0x09 and number > 0 and f.size == 1:
                bits.append((off, number))
                continue
            name = usage_name(page, number)
            if name in seen:
                continue
            if name == "hat":
                hat = (off, mask, _sign(f), f.logical_min, f.logical_max)
                seen.add(name)
            elif name in AXIS_NAMES:
                axes.append((name, off, mask, _sign(f)))
                seen.add(name)
    return _Plan(tuple(axes), hat, _runs(bits), tuple(arrays), length)


def _runs(bits: list[tuple[int, int]]) -> tuple[tuple[int, int, int], ...]:
    """Group 1-bit buttons whose offsets and numbers both increase by one."""
    runs: list[list[int]] = []  # [offset, count, first number]
    for off, number in sorted(bits):
        last = runs[-1] if runs else None
        if last and off == last[0] + last[1] and number == last[2] + last[1]:
            last[1] += 1
        else:
            runs.append([off, 1, number])
    return tuple((off, (1 << n) - 1, first - 1) for off, n, first in runs)


class ReportDecoder:
    """Decode the input reports of one descriptor (safe to share; holds no state)."""

    def __init__(self, descriptor: Descriptor):
        self.descriptor = descriptor
        by_id: dict[int, list[Field]] = {}
        for f in descriptor.inputs():
            by_id.setdefault(f.report_id, []).append(f)
        self._plans = {rid: _compile(fs, descriptor.report_bytes(rid)) for rid, fs in by_id.items()}
        self._single = next(iter(self._plans)) if len(self._plans) == 1 else None

    def ranges(self) -> dict[str, tuple[int, int]]:
        """Logical (min, max) of every named axis (and the hat) the device reports."""
        out: dict[str, tuple[int, int]] = {}
        for f in self.descriptor.inputs():
            if f.constant or not f.variable:
                continue
            for i in range(f.count):
                usage = f.usage_at(i)
                name = usage_name(*usage) if usage else ""
                if (name in AXIS_NAMES or name == "hat") and name not in out:
                    out[name] = (f.logical_min, f.logical_max)
        return out

    def max_report_bytes(self) -> int:
        """The longest input report, report-ID byte included."""
        extra = 1 if self.descriptor.numbered else 0
        return max((p.length for p in self._plans.values()), default=0) + extra

    def _split(self, data: bytes) -> tuple[_Plan | None, bytes]:
        if self.descriptor.numbered:
            plan = self._plans.get(data[0]) if data else None
            if plan is None and self._single is not None:
                single = self._plans[self._single]
                if len(data) == single.length:  # the ID byte was stripped by the OS
                    return single, data
            return plan, data[1:]
        plan = self._plans.get(0)
        if plan is not None and len(data) == plan.length + 1 and data[0] == 0:
            return plan, data[1:]  # a zero report number in front of an unnumbered report
        return plan, data

    def decode(self, data: bytes | bytearray) -> dict[str, int | None] | None:
        """Values of one report, or None for a report ID the descriptor does not declare."""
        plan, payload = self._split(bytes(data))
        if plan is None:
            return None
        big = int.from_bytes(payload, "little")
        out: dict[str, int | None] = {}
        for name, off, mask, sign in plan.axes:
            v = (big >> off) & mask
            out[name] = v - (sign << 1) if v & sign else v
        if plan.hat is not None:
            off, mask, sign, low, high = plan.hat
            v = (big >> off) & mask
            v = v - (sign << 1) if v & sign else v
            out["hat"] = v if low <= v <= high else None  # outside the range = centred
        buttons = 0
        for off, mask, shift in plan.button_runs:
            buttons |= ((big >> off) & mask) << shift
        for off, size, mask, count, f in plan.button_arrays:
            buttons |= _array_buttons(big, off, size, mask, count, f)
        if plan.button_runs or plan.button_arrays:
            out["buttons"] = buttons
        return out


def _array_buttons(big: int, off: int, size: int, mask: int, count: int, f: Field) -> int:
    """Button bits of an Array item: each slot holds an index into the usage list."""
    buttons = 0
    for i in range(count):
        v = (big >> (off + i * size)) & mask
        if f.signed and v & (1 << (size - 1)):
            v -= 1 << size
        if not f.logical_min <= v <= f.logical_max:
            continue
        usage = f.usage_at(v - f.logical_min)
        if usage and usage[0] == 0x09 and usage[1] > 0:
            buttons |= 1 << (usage[1] - 1)
    return buttons


def pressed(buttons: int) -> list[int]:
    """1-based numbers of the pressed buttons in a bitmask."""
    return [i + 1 for i in range(buttons.bit_length()) if buttons >> i & 1]


def to_json_values(values: dict[str, int | None]) -> dict[str, object]:
    """The ``padlab hid decode`` form: buttons as a list of pressed numbers."""
    out: dict[str, object] = {k: v for k, v in values.items() if k != "buttons"}
    out["buttons"] = pressed(int(values.get("buttons") or 0))
    return out
