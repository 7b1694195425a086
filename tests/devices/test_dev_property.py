"""Property tests: random valid descriptors, random values encoded and decoded back."""

from __future__ import annotations

from hidgen import (
    COLLECTION,
    CONST,
    DATA_VAR,
    DATA_VAR_NULL,
    END_COLLECTION,
    GD,
    INPUT,
    LOGICAL_MAX,
    LOGICAL_MIN,
    REPORT_COUNT,
    REPORT_ID,
    REPORT_SIZE,
    USAGE,
    USAGE_MAX,
    USAGE_MIN,
    USAGE_PAGE,
    g,
    loc,
    main,
    pack,
)
from hypothesis import given, settings
from hypothesis import strategies as st

from experiment.devices.hid_descriptor import parse_descriptor
from experiment.devices.hid_report import ReportDecoder

AXES = [n for n in GD if n != "hat"]


@st.composite
def axis_field(draw, name: str):
    """(descriptor bytes, bit size, value, expected) for one axis with random encoding."""
    size = draw(st.integers(1, 32))
    signed = size >= 2 and draw(st.booleans())
    if signed:
        lo, hi = -(1 << (size - 1)), (1 << (size - 1)) - 1
        items = g(LOGICAL_MIN, lo, signed=True) + g(LOGICAL_MAX, hi, signed=True)
    else:
        lo, hi = 0, (1 << size) - 1
        # either a size that keeps the maximum positive, or the shortest unsigned encoding
        # (which reads negative, below the minimum, and must be re-read as unsigned)
        as_signed = draw(st.booleans()) and hi < (1 << 31)
        items = g(LOGICAL_MIN, 0) + g(LOGICAL_MAX, hi, signed=as_signed)
    value = draw(st.integers(lo, hi))
    desc = (
        loc(USAGE, GD[name])
        + items
        + g(REPORT_SIZE, size)
        + g(REPORT_COUNT, 1)
        + main(INPUT, DATA_VAR)
    )
    return desc, size, value


@st.composite
def joystick(draw):
    """A joystick descriptor with random axes, padding, buttons, a hat and report IDs."""
    names = draw(st.lists(st.sampled_from(AXES), min_size=1, max_size=6, unique=True))
    numbered = draw(st.booleans())
    n_reports = draw(st.integers(1, 2)) if numbered else 1
    reports: dict[int, list] = {rid: [] for rid in range(1, n_reports + 1)}
    expected: dict[int, dict] = {rid: {} for rid in reports}
    desc = g(USAGE_PAGE, 1) + loc(USAGE, 4) + main(COLLECTION, 1)
    parts: list[tuple[int, bytes, list, dict]] = []
    for name in names:
        rid = draw(st.integers(1, n_reports))
        fdesc, size, value = draw(axis_field(name))
        pad = draw(st.integers(0, 7))
        pad_desc = g(REPORT_SIZE, pad) + g(REPORT_COUNT, 1) + main(INPUT, CONST) if pad else b""
        parts.append(
            (rid, g(USAGE_PAGE, 1) + fdesc + pad_desc, [(size, value), (pad, 0)], {name: value})
        )
    n_buttons = draw(st.integers(0, 24))
    if n_buttons:
        mask = draw(st.integers(0, (1 << n_buttons) - 1))
        bdesc = (
            g(USAGE_PAGE, 9)
            + loc(USAGE_MIN, 1)
            + loc(USAGE_MAX, n_buttons)
            + g(LOGICAL_MIN, 0)
            + g(LOGICAL_MAX, 1)
            + g(REPORT_SIZE, 1)
            + g(REPORT_COUNT, n_buttons)
            + main(INPUT, DATA_VAR)
        )
        parts.append(
            (1, bdesc, [(1, (mask >> i) & 1) for i in range(n_buttons)], {"buttons": mask})
        )
    if draw(st.booleans()):
        hat = draw(st.integers(0, 15))  # 8..15: outside 0..7, the null state = centred
        hdesc = (
            g(USAGE_PAGE, 1)
            + loc(USAGE, GD["hat"])
            + g(LOGICAL_MIN, 0)
            + g(LOGICAL_MAX, 7)
            + g(REPORT_SIZE, 4)
            + g(REPORT_COUNT, 1)
            + main(INPUT, DATA_VAR_NULL)
        )
        parts.append((n_reports, hdesc, [(4, hat)], {"hat": hat if hat <= 7 else None}))
    for rid, part, values, exp in parts:
        desc += (g(REPORT_ID, rid) if numbered else b"") + part
        reports[rid].extend(values)
        expected[rid].update(exp)
    return desc + main(END_COLLECTION), numbered, reports, expected


def encode(values: list[tuple[int, int]]) -> bytes:
    triples, off = [], 0
    for size, v in values:
        triples.append((off, size, v))
        off += size
    return pack(triples, (off + 7) // 8)


@settings(max_examples=200, deadline=None)
@given(joystick())
def test_random_descriptors_round_trip(case):
    desc, numbered, reports, expected = case
    decoder = ReportDecoder(parse_descriptor(desc))
    for rid, values in reports.items():
        if not values:
            continue
        report = (bytes([rid]) if numbered else b"") + encode(values)
        assert decoder.decode(report) == expected[rid]


@settings(max_examples=100, deadline=None)
@given(st.binary(max_size=64))
def test_arbitrary_bytes_never_crash_the_parser(data):
    from experiment.files.errors import UsageError

    try:
        desc = parse_descriptor(data)
    except UsageError:
        return
    ReportDecoder(desc).decode(bytes(8))
