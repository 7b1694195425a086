"""The descriptor parser and report decoder: the issue's vectors and the tricky items."""

from __future__ import annotations

import pytest
from hid_vectors import T16000M, T16000M_REPORT, XBOX, XBOX_REPORT
from hidgen import (
    COLLECTION,
    CONST,
    CONST_VAR,
    DATA_ARRAY,
    DATA_VAR,
    DATA_VAR_NULL,
    END_COLLECTION,
    INPUT,
    LOGICAL_MAX,
    LOGICAL_MIN,
    POP,
    PUSH,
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

from experiment.devices.hid_descriptor import parse_descriptor
from experiment.devices.hid_report import ReportDecoder, pressed, to_json_values
from experiment.files.errors import UsageError


def decode(descriptor: bytes, report: bytes) -> dict:
    return ReportDecoder(parse_descriptor(descriptor)).decode(report)


def test_t16000m_vector_decodes_as_the_issue_states():
    # issue 4: button 1, hat 2, X 8191, Y 16383 (0..16383), Rz 128, Slider 255
    values = to_json_values(decode(T16000M, T16000M_REPORT))
    assert values == {"x": 8191, "y": 16383, "rz": 128, "slider": 255, "hat": 2, "buttons": [1]}


def test_t16000m_layout_and_ranges():
    desc = parse_descriptor(T16000M)
    assert desc.numbered is False
    assert desc.application == (0x01, 0x04)  # Generic Desktop Joystick
    assert desc.report_bytes(0) == 64  # 16+4+4+14+2+14+2+8+8 bits + 55 padding bytes
    assert desc.report_bytes(0, "feature") == 4
    assert ReportDecoder(desc).ranges() == {
        "hat": (0, 7),
        "x": (0, 16383),
        "y": (0, 16383),
        "rz": (0, 255),
        "slider": (0, 255),
    }
    x = next(f for f in desc.inputs() if f.usage_at(0) == (0x01, 0x30))
    assert (x.offset, x.size, x.count) == (24, 14, 1)


def test_xbox_vector_decodes_as_the_issue_states():
    # issue 4: X 32768, Y 0, Rx 65535, Ry 4660, Z 1024 (0..65535), buttons 1 and 2, hat 8
    values = to_json_values(decode(XBOX, XBOX_REPORT))
    assert values == {
        "x": 32768,
        "y": 0,
        "rx": 65535,
        "ry": 4660,
        "z": 1024,
        "hat": 8,
        "buttons": [1, 2],
    }


def test_xbox_hat_zero_is_centred():
    # the hat's logical range is 1..8 with a null state: 0 means centred
    report = bytearray(XBOX_REPORT)
    report[12] = 0x00
    assert decode(XBOX, bytes(report))["hat"] is None


def test_xbox_logical_max_ffff_is_reread_as_unsigned():
    # 26 ff ff is -1 as a signed 16-bit value, below the minimum 0: it means 65535
    assert ReportDecoder(parse_descriptor(XBOX)).ranges()["x"] == (0, 65535)


JOY = g(USAGE_PAGE, 1) + loc(USAGE, 4) + main(COLLECTION, 1)
END = main(END_COLLECTION)


def _axis(usage: int, lo: int, hi: int, size: int, **kw) -> bytes:
    return (
        loc(USAGE, usage)
        + g(LOGICAL_MIN, lo, signed=True)
        + g(LOGICAL_MAX, hi, **kw)
        + g(REPORT_SIZE, size)
        + g(REPORT_COUNT, 1)
        + main(INPUT, DATA_VAR)
    )


def test_negative_logical_minimum_sign_extends():
    desc = JOY + _axis(0x30, -512, 511, 10, signed=True) + _axis(0x31, 0, 1023, 10) + END
    report = pack([(0, 10, -3), (10, 10, 1021)], 3)
    assert decode(desc, report) == {"x": -3, "y": 1021}


def test_unsigned_field_is_never_sign_extended():
    # 0..255 in 8 bits: 0xff is 255, not -1
    desc = JOY + _axis(0x35, 0, 255, 8) + END
    assert decode(desc, b"\xff") == {"rz": 255}


def test_fields_wider_than_8_bits_across_byte_boundaries():
    # hid-parser mis-decodes these; 3 bits of padding put X at bit 3, 13 bits wide
    desc = (
        JOY
        + g(REPORT_SIZE, 3)
        + g(REPORT_COUNT, 1)
        + main(INPUT, CONST)
        + _axis(0x30, 0, 8191, 13)
        + _axis(0x31, 0, 0xFFFFF, 20, nbytes=4)
        + END
    )
    report = pack([(3, 13, 0x1ABC), (16, 20, 0xFEDCB)], 5)
    assert decode(desc, report) == {"x": 0x1ABC, "y": 0xFEDCB}


def test_report_ids_prefix_a_byte_and_reports_are_decoded_by_id():
    desc = (
        JOY
        + g(REPORT_ID, 1)
        + _axis(0x30, 0, 255, 8)
        + g(REPORT_ID, 2)
        + _axis(0x31, 0, 255, 8)
        + END
    )
    parsed = parse_descriptor(desc)
    assert parsed.numbered and parsed.input_report_ids() == (1, 2)
    dec = ReportDecoder(parsed)
    assert dec.decode(b"\x01\x10") == {"x": 0x10}
    assert dec.decode(b"\x02\x20") == {"y": 0x20}
    assert dec.decode(b"\x07\x20") is None  # an ID the descriptor does not declare


def test_single_numbered_report_with_its_id_stripped():
    # some platforms hand over a numbered report without its ID byte
    desc = JOY + g(REPORT_ID, 3) + _axis(0x30, 0, 255, 8) + _axis(0x31, 0, 255, 8) + END
    dec = ReportDecoder(parse_descriptor(desc))
    assert dec.decode(b"\x03\x05\x06") == {"x": 5, "y": 6}
    assert dec.decode(b"\x05\x06") == {"x": 5, "y": 6}


def test_unnumbered_report_with_a_zero_report_number_in_front():
    desc = JOY + _axis(0x30, 0, 255, 8) + _axis(0x31, 0, 255, 8) + END
    assert decode(desc, b"\x00\x05\x06") == {"x": 5, "y": 6}


def test_push_pop_restore_the_global_state():
    desc = (
        JOY
        + g(LOGICAL_MIN, 0)
        + g(LOGICAL_MAX, 255, nbytes=2)
        + g(REPORT_SIZE, 8)
        + g(REPORT_COUNT, 1)
        + g(PUSH, 0, nbytes=0)
        + g(LOGICAL_MAX, 15)
        + g(REPORT_SIZE, 4)
        + loc(USAGE, 0x30)
        + main(INPUT, DATA_VAR)
        + g(REPORT_SIZE, 4)
        + main(INPUT, CONST)
        + g(POP, 0, nbytes=0)
        + loc(USAGE, 0x31)
        + main(INPUT, DATA_VAR)
        + END
    )
    dec = ReportDecoder(parse_descriptor(desc))
    assert dec.ranges() == {"x": (0, 15), "y": (0, 255)}
    assert dec.decode(b"\xfa\xc8") == {"x": 10, "y": 200}


def test_usage_min_max_buttons_and_usage_page_applied_at_the_main_item():
    # the Usage Page item comes after the usages: it still applies to them (HID 1.11 6.2.2.8)
    desc = (
        JOY
        + loc(USAGE_MIN, 1)
        + loc(USAGE_MAX, 12)
        + g(USAGE_PAGE, 9)
        + g(LOGICAL_MIN, 0)
        + g(LOGICAL_MAX, 1)
        + g(REPORT_SIZE, 1)
        + g(REPORT_COUNT, 12)
        + main(INPUT, DATA_VAR)
        + g(REPORT_COUNT, 4)
        + main(INPUT, CONST)
        + END
    )
    assert pressed(decode(desc, pack([(0, 12, 0b100000000101)], 2))["buttons"]) == [1, 3, 12]


def test_extended_32_bit_usage_carries_its_page():
    desc = (
        g(USAGE_PAGE, 0xFF00, nbytes=2)
        + loc(USAGE, 0x0001_0035, nbytes=4)
        + g(LOGICAL_MIN, 0)
        + g(LOGICAL_MAX, 255, nbytes=2)
        + g(REPORT_SIZE, 8)
        + g(REPORT_COUNT, 1)
        + main(INPUT, DATA_VAR)
    )
    assert decode(desc, b"\x2a") == {"rz": 42}


def test_constant_array_padding_and_report_size_zero_are_skipped():
    desc = (
        JOY
        + g(REPORT_SIZE, 0)
        + g(REPORT_COUNT, 3)
        + main(INPUT, CONST_VAR)
        + g(REPORT_SIZE, 8)
        + g(REPORT_COUNT, 1)
        + main(INPUT, CONST)  # array padding
        + g(REPORT_SIZE, 0)
        + loc(USAGE, 0x32)
        + main(INPUT, DATA_VAR)  # size-0 data
        + _axis(0x30, 0, 255, 8)
        + END
    )
    assert decode(desc, b"\x99\x07") == {"x": 7}


def test_hat_with_null_state_outside_its_range_is_centred():
    desc = (
        JOY
        + loc(USAGE, 0x39)
        + g(LOGICAL_MIN, 0)
        + g(LOGICAL_MAX, 7)
        + g(REPORT_SIZE, 4)
        + g(REPORT_COUNT, 1)
        + main(INPUT, DATA_VAR_NULL)
        + g(REPORT_SIZE, 4)
        + main(INPUT, CONST)
        + END
    )
    assert decode(desc, b"\x05") == {"hat": 5}
    assert decode(desc, b"\x0f") == {"hat": None}


def test_button_array_items_map_indices_to_buttons():
    # two slots of 8 bits each hold a button number (0 = none), usages Button 1..8
    desc = (
        JOY
        + g(USAGE_PAGE, 9)
        + loc(USAGE_MIN, 1)
        + loc(USAGE_MAX, 8)
        + g(LOGICAL_MIN, 1)
        + g(LOGICAL_MAX, 8)
        + g(REPORT_SIZE, 8)
        + g(REPORT_COUNT, 2)
        + main(INPUT, DATA_ARRAY)
        + END
    )
    assert pressed(decode(desc, b"\x03\x07")["buttons"]) == [3, 7]
    assert decode(desc, b"\x00\x00")["buttons"] == 0


def test_long_items_are_skipped():
    long_item = bytes([0xFE, 2, 0x10, 0xAA, 0xBB])
    desc = JOY + long_item + _axis(0x30, 0, 255, 8) + END
    assert decode(desc, b"\x42") == {"x": 0x42}


def test_short_report_reads_missing_bits_as_zero():
    assert decode(T16000M, T16000M_REPORT[:5]) == {
        "x": 8191,
        "y": 0,
        "rz": 0,
        "slider": 0,
        "hat": 2,
        "buttons": 1,
    }


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (bytes.fromhex("05 01 26 ff"), r"truncated at byte 2 \(item 0x26\)"),
        (bytes.fromhex("05 01 b4"), r"Pop without a Push at byte 2"),
        (bytes.fromhex("05 01 c0"), r"End Collection without a Collection at byte 2"),
        (bytes.fromhex("85 00"), r"Report ID 0 is reserved"),
        (
            bytes.fromhex("77 ff ff ff ff 97 ff ff 00 00 81 02"),
            r"declares 65535 fields of 4294967295",
        ),
        (bytes.fromhex("75 08 96 00 10 81 02 81 02"), r"grows past 4096 bytes at byte 7"),
    ],
)
def test_malformed_descriptors_are_reported_with_the_byte_position(data, message):
    with pytest.raises(UsageError, match=message):
        parse_descriptor(data)


def test_dualshock4_numbered_report_decodes_as_documented():
    from hid_vectors import DS4, DS4_REPORT

    desc = parse_descriptor(DS4)
    assert desc.numbered and desc.input_report_ids() == (1,)
    assert desc.report_bytes(1) == 63  # (4*8 + 4 + 14 + 6 + 2*8) bits = 9 bytes, + 54 vendor
    values = to_json_values(ReportDecoder(desc).decode(DS4_REPORT))
    # buttons 1-4 = byte 5 bits 4-7 (square 1, triangle 4), 5-12 = byte 6 (options: bit 5 ->
    # button 10), 13-14 = byte 7 bits 0-1 (PS -> 13); hat 8 is outside 0..7: released
    assert values == {
        "x": 0x80,
        "y": 0x7F,
        "z": 0x20,
        "rz": 0xE0,
        "rx": 0x40,
        "ry": 0xFF,
        "hat": None,
        "buttons": [1, 4, 10, 13],
    }
