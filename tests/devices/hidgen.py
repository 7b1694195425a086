"""Build HID report descriptors and reports item by item (test helper).

Short items follow USB HID 1.11 section 6.2.2.2: prefix = tag << 4 | type << 2
| size code (0, 1, 2 or 4 data bytes, code 3 = 4 bytes), data little-endian.
"""

from __future__ import annotations

MAIN, GLOBAL, LOCAL = 0, 1, 2
INPUT, OUTPUT, FEATURE, COLLECTION, END_COLLECTION = 0x8, 0x9, 0xB, 0xA, 0xC
USAGE_PAGE, LOGICAL_MIN, LOGICAL_MAX, REPORT_SIZE, REPORT_ID, REPORT_COUNT = 0, 1, 2, 7, 8, 9
PUSH, POP = 0xA, 0xB
USAGE, USAGE_MIN, USAGE_MAX = 0, 1, 2
DATA_VAR, CONST, CONST_VAR, DATA_ARRAY, DATA_VAR_NULL = 0x02, 0x01, 0x03, 0x00, 0x42

GD = {
    "x": 0x30,
    "y": 0x31,
    "z": 0x32,
    "rx": 0x33,
    "ry": 0x34,
    "rz": 0x35,
    "slider": 0x36,
    "dial": 0x37,
    "wheel": 0x38,
    "hat": 0x39,
}


def item(
    kind: int, tag: int, value: int = 0, nbytes: int | None = None, signed: bool = False
) -> bytes:
    """One short item; ``nbytes`` defaults to the smallest size that holds ``value``."""
    if nbytes is None:
        nbytes = 0 if value == 0 and kind == MAIN and tag == END_COLLECTION else 1
        while not _fits(value, nbytes, signed):
            nbytes = {0: 1, 1: 2, 2: 4}[nbytes]
    code = {0: 0, 1: 1, 2: 2, 4: 3}[nbytes]
    data = (value & ((1 << (8 * nbytes)) - 1)).to_bytes(nbytes, "little") if nbytes else b""
    return bytes([tag << 4 | kind << 2 | code]) + data


def _fits(value: int, nbytes: int, signed: bool) -> bool:
    bits = 8 * nbytes
    if signed:
        return -(1 << (bits - 1)) <= value < (1 << (bits - 1))
    return 0 <= value < (1 << bits)


def g(tag: int, value: int, **kw) -> bytes:
    return item(GLOBAL, tag, value, **kw)


def loc(tag: int, value: int, **kw) -> bytes:
    return item(LOCAL, tag, value, **kw)


def main(tag: int, value: int = 0) -> bytes:
    return item(MAIN, tag, value)


def pack(values: list[tuple[int, int, int]], nbytes: int) -> bytes:
    """A report from (bit offset, bit size, value) triples, LSB first, two's complement."""
    big = 0
    for off, size, v in values:
        big |= (v & ((1 << size) - 1)) << off
    return big.to_bytes(nbytes, "little")
