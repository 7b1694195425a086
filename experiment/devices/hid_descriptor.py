"""A HID report-descriptor parser (USB HID 1.11, section 6.2.2).

``parse_descriptor(data)`` walks the short items of a report descriptor and
returns a :class:`Descriptor`: one :class:`Field` per Input, Output or
Feature main item, with its report ID, bit offset, size, count, flags,
logical range and usages. Global items (with Push/Pop), local items (Usage,
Usage Minimum/Maximum, extended 32-bit usages) and report IDs are handled;
the usage page is applied when the main item is reached, as the specification
says. Long items are skipped.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from types import MappingProxyType

from experiment.files.errors import UsageError

MAX_REPORT_BITS = 8 * 4096  # longer than any report the OS hands over
MAIN_KINDS = MappingProxyType({0x8: "input", 0x9: "output", 0xB: "feature"})

#: Generic Desktop (page 0x01) usages with a name PADlab reports.
GENERIC_DESKTOP = MappingProxyType(
    {
        0x04: "joystick",
        0x05: "gamepad",
        0x08: "multi-axis",
        0x30: "x",
        0x31: "y",
        0x32: "z",
        0x33: "rx",
        0x34: "ry",
        0x35: "rz",
        0x36: "slider",
        0x37: "dial",
        0x38: "wheel",
        0x39: "hat",
    }
)
#: Simulation Controls (page 0x02): flight sticks often report these.
SIMULATION = MappingProxyType({0xBA: "rudder", 0xBB: "throttle"})
PAGES = MappingProxyType(
    {0x01: "generic desktop", 0x02: "simulation", 0x09: "button", 0x0C: "consumer"}
)


def usage_name(page: int, usage: int) -> str:
    """A lower-case name: ``x``, ``rz``, ``hat``, ``button 3`` or ``0xff00:0x0001``."""
    if page == 0x01 and usage in GENERIC_DESKTOP:
        return GENERIC_DESKTOP[usage]
    if page == 0x02 and usage in SIMULATION:
        return SIMULATION[usage]
    if page == 0x09:
        return f"button {usage}"
    return f"0x{page:04x}:0x{usage:04x}"


@dataclass(frozen=True)
class UsageRange:
    """Usages ``page:low..page:high`` (a single usage has low == high)."""

    page: int
    low: int
    high: int

    def __len__(self) -> int:
        return max(0, self.high - self.low + 1)


@dataclass(frozen=True)
class Field:
    """One main item: ``count`` values of ``size`` bits from ``offset`` (bits after the ID)."""

    kind: str  # input | output | feature
    report_id: int  # 0 = unnumbered
    offset: int
    size: int
    count: int
    flags: int
    logical_min: int
    logical_max: int
    usages: tuple[UsageRange, ...]
    collection: tuple[tuple[int, int], ...]  # (page, usage) of enclosing collections

    @property
    def constant(self) -> bool:
        return bool(self.flags & 0x01)

    @property
    def variable(self) -> bool:
        return bool(self.flags & 0x02)

    @property
    def relative(self) -> bool:
        return bool(self.flags & 0x04)

    @property
    def null_state(self) -> bool:
        return bool(self.flags & 0x40)

    @property
    def signed(self) -> bool:
        """Values are two's complement only when the logical minimum is negative."""
        return self.logical_min < 0

    def usage_at(self, index: int) -> tuple[int, int] | None:
        """(page, usage) of the ``index``-th usage (the last one repeats), None if none."""
        if not self.usages:
            return None
        for rng in self.usages:
            if index < len(rng):
                return rng.page, rng.low + index
            index -= len(rng)
        last = self.usages[-1]
        return last.page, last.high

    def describe(self) -> str:
        flags = "const" if self.constant else ("var" if self.variable else "array")
        if self.relative:
            flags += ",rel"
        if self.null_state:
            flags += ",null"
        names = ", ".join(_range_name(r) for r in self.usages) or "-"
        rid = f"id {self.report_id}" if self.report_id else "no id"
        return (
            f"{self.kind:7s} {rid:6s} bits {self.offset:4d} {self.size:2d}x{self.count:<3d} "
            f"{flags:14s} logical {self.logical_min}..{self.logical_max}  {names}"
        )


def _range_name(r: UsageRange) -> str:
    if r.low == r.high:
        return usage_name(r.page, r.low)
    if r.page == 0x09:
        return f"buttons {r.low}-{r.high}"
    return f"{usage_name(r.page, r.low)} .. {usage_name(r.page, r.high)}"


@dataclass(frozen=True)
class Descriptor:
    """Every field of a descriptor and the byte length of each report."""

    fields: tuple[Field, ...]
    numbered: bool  # True when the descriptor declares report IDs
    application: tuple[int, int] | None  # (page, usage) of the first application collection

    def inputs(self) -> tuple[Field, ...]:
        return tuple(f for f in self.fields if f.kind == "input")

    def report_bytes(self, report_id: int, kind: str = "input") -> int:
        """Length of one report in bytes, without the report-ID byte."""
        bits = max(
            (
                f.offset + f.size * f.count
                for f in self.fields
                if f.kind == kind and f.report_id == report_id
            ),
            default=0,
        )
        return (bits + 7) // 8

    def input_report_ids(self) -> tuple[int, ...]:
        return tuple(sorted({f.report_id for f in self.inputs()}))


@dataclass(frozen=True)
class _Globals:
    page: int = 0
    logical_min: int = 0
    logical_max: int = 0
    logical_max_raw: tuple[int, int] = (0, 0)  # (unsigned value, byte length)
    size: int = 0
    count: int = 0
    report_id: int = 0


@dataclass
class _Locals:
    usages: list[tuple[int | None, int, int]] = field(default_factory=list)  # (page, lo, hi)
    minimum: tuple[int | None, int] | None = None

    def ranges(self, page: int) -> tuple[UsageRange, ...]:
        return tuple(UsageRange(page if p is None else p, lo, hi) for p, lo, hi in self.usages)


def _signed(value: int, nbytes: int) -> int:
    bits = 8 * nbytes
    return value - (1 << bits) if nbytes and value & (1 << (bits - 1)) else value


def _usage(value: int, nbytes: int) -> tuple[int | None, int]:
    """A local usage: a 4-byte item carries its own page in the high 16 bits."""
    return (value >> 16, value & 0xFFFF) if nbytes == 4 else (None, value)


def _items(data: bytes):
    """Yield (type, tag, unsigned value, byte length, position) for each short item."""
    i = 0
    while i < len(data):
        prefix = data[i]
        if prefix == 0xFE:  # long item: size, tag, data
            if i + 2 >= len(data):
                raise UsageError(f"report descriptor truncated in a long item at byte {i}")
            i += 3 + data[i + 1]
            continue
        nbytes = (0, 1, 2, 4)[prefix & 0x03]
        if i + 1 + nbytes > len(data):
            raise UsageError(f"report descriptor truncated at byte {i} (item 0x{prefix:02x})")
        value = int.from_bytes(data[i + 1 : i + 1 + nbytes], "little")
        yield (prefix >> 2) & 0x03, prefix >> 4, value, nbytes, i
        i += 1 + nbytes


class _Parser:
    def __init__(self) -> None:
        self.g = _Globals()
        self.stack: list[_Globals] = []
        self.loc = _Locals()
        self.fields: list[Field] = []
        self.offsets: dict[tuple[str, int], int] = {}
        self.collections: list[tuple[int, int]] = []
        self.application: tuple[int, int] | None = None
        self.numbered = False

    def main(self, tag: int, value: int, pos: int) -> None:
        if tag in MAIN_KINDS:
            self._field(MAIN_KINDS[tag], value, pos)
        elif tag == 0xA:  # Collection
            ranges = self.loc.ranges(self.g.page)
            page_usage = (ranges[0].page, ranges[0].low) if ranges else (self.g.page, 0)
            if value == 0x01 and self.application is None:
                self.application = page_usage
            self.collections.append(page_usage)
        elif tag == 0xC:  # End Collection
            if not self.collections:
                raise UsageError(f"End Collection without a Collection at byte {pos}")
            self.collections.pop()
        self.loc = _Locals()

    def _field(self, kind: str, flags: int, pos: int) -> None:
        g = self.g
        if g.size * g.count > MAX_REPORT_BITS:
            raise UsageError(
                f"a main item at byte {pos} declares {g.count} fields of {g.size} "
                f"bits, longer than a report can be"
            )
        lmin, lmax = g.logical_min, g.logical_max
        if lmax < lmin:  # a maximum below the minimum was meant as an unsigned value
            lmax = g.logical_max_raw[0]
        key = (kind, g.report_id)
        offset = self.offsets.get(key, 0)
        self.fields.append(
            Field(
                kind=kind,
                report_id=g.report_id,
                offset=offset,
                size=g.size,
                count=g.count,
                flags=flags,
                logical_min=lmin,
                logical_max=lmax,
                usages=self.loc.ranges(g.page),
                collection=tuple(self.collections),
            )
        )
        self.offsets[key] = offset + g.size * g.count
        if self.offsets[key] > MAX_REPORT_BITS:
            raise UsageError(
                f"the {kind} report {g.report_id} grows past {MAX_REPORT_BITS // 8} "
                f"bytes at byte {pos}"
            )

    def global_(self, tag: int, value: int, nbytes: int, pos: int) -> None:
        g = self.g
        if tag == 0x0:
            self.g = replace(g, page=value)
        elif tag == 0x1:
            self.g = replace(g, logical_min=_signed(value, nbytes))
        elif tag == 0x2:
            self.g = replace(g, logical_max=_signed(value, nbytes), logical_max_raw=(value, nbytes))
        elif tag == 0x7:
            self.g = replace(g, size=value)
        elif tag == 0x8:
            if value == 0:
                raise UsageError(f"Report ID 0 is reserved (byte {pos})")
            self.numbered = True
            self.g = replace(g, report_id=value)
        elif tag == 0x9:
            self.g = replace(g, count=value)
        elif tag == 0xA:
            self.stack.append(g)
        elif tag == 0xB:
            if not self.stack:
                raise UsageError(f"Pop without a Push at byte {pos}")
            self.g = self.stack.pop()
        # physical range, unit and unit exponent do not change logical values

    def local(self, tag: int, value: int, nbytes: int) -> None:
        page, usage = _usage(value, nbytes)
        if tag == 0x0:
            self.loc.usages.append((page, usage, usage))
        elif tag == 0x1:
            self.loc.minimum = (page, usage)
        elif tag == 0x2 and self.loc.minimum is not None:
            min_page, low = self.loc.minimum
            self.loc.usages.append((min_page if page is None else page, low, max(low, usage)))
            self.loc.minimum = None


def parse_descriptor(data: bytes | bytearray | list[int]) -> Descriptor:
    """Parse a report descriptor; raises UsageError (with the byte position) if malformed."""
    parser = _Parser()
    for kind, tag, value, nbytes, pos in _items(bytes(data)):
        if kind == 0:
            parser.main(tag, value, pos)
        elif kind == 1:
            parser.global_(tag, value, nbytes, pos)
        elif kind == 2:
            parser.local(tag, value, nbytes)
    return Descriptor(tuple(parser.fields), parser.numbered, parser.application)
