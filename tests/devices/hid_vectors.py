"""The issue's two public HID test vectors and a fake T.16000M (test helper)."""

from __future__ import annotations

from experiment.devices.hid_transport import DeviceInfo

# Thrustmaster T.16000M (044F:B10A) and an Xbox One controller through Windows' HID
# layer (045E:02FF): USB captures quoted in issue 4.
T16000M = bytes.fromhex(
    "05 01 09 04 a1 01 05 09 19 01 29 10 15 00 25 01 35 00 45 01 75 01 95 10 81 02 05 01 09 39"
    " 15 00 25 07 35 00 46 3b 01 65 14 75 04 95 01 81 42 81 01 09 30 15 00 26 ff 3f 35 00 46"
    " ff 3f 65 00 75 0e 95 01 81 02 75 02 95 01 81 01 09 31 75 0e 95 01 81 02 75 02 95 01 81"
    " 01 09 35 09 36 15 00 26 ff 00 35 00 46 ff 00 65 00 75 08 95 02 81 02 75 08 95 37 81 01"
    " 06 00 ff 27 ff ff 00 00 09 01 75 08 95 04 b1 a2 c0"
)
T16000M_REPORT = bytes.fromhex("01 00 02 ff 1f ff 3f 80 ff") + bytes(55)
XBOX = bytes.fromhex(
    "05 01 09 05 a1 01 a1 00 09 30 09 31 15 00 26 ff ff 35 00 46 ff ff 95 02 75 10 81 02 c0"
    " a1 00 09 33 09 34 15 00 26 ff ff 35 00 46 ff ff 95 02 75 10 81 02 c0 a1 00 09 32 15 00"
    " 26 ff ff 35 00 46 ff ff 95 01 75 10 81 02 c0 05 09 19 01 29 10 95 10 75 01 81 02 05 01"
    " 09 39 15 01 25 08 35 00 46 3b 10 66 0e 00 75 04 95 01 81 42 75 04 95 01 81 03 75 08 95"
    " 02 81 03 c0"
)
XBOX_REPORT = bytes.fromhex("00 80 00 00 ff ff 34 12 00 04 03 00 08 00 00")

T16000M_INFO = DeviceInfo(
    path=b"/dev/hidraw-fake0",
    vendor_id=0x044F,
    product_id=0xB10A,
    name="T.16000M",
    manufacturer="Thrustmaster",
    usage_page=1,
    usage=4,
    interface=0,
)


def t16000m_report(x: int, y: int, rz: int, buttons: int = 0, hat: int = 15) -> bytes:
    """A T.16000M report: buttons 16 bits, hat 4 (+4 pad), X 14 (+2), Y 14 (+2), Rz, Slider."""
    big = buttons | (hat & 0xF) << 16 | (x & 0x3FFF) << 24 | (y & 0x3FFF) << 40 | rz << 56
    return big.to_bytes(9, "little") + bytes(55)


def counting_report(n: int) -> bytes:
    """Report n carries n in X (mod 16384), so a sample tells which report it came from."""
    return t16000m_report(n % 16384, 8191, 128)


# Sony DualShock 4 (054C:09CC), USB: the input part of its descriptor (report ID 1) and two
# of its feature reports, as quoted by USB-sniffing projects. The report layout below is the
# one documented for the DS4 (psdevwiki / eleccelerator "DualShock 4"): LX LY RX RY, hat in
# the low nibble of byte 5 (8 = released) and square, cross, circle, triangle in its high
# nibble, L1 R1 L2 R2 share options L3 R3 in byte 6, PS and touchpad in bits 0-1 of byte 7
# (bits 2-7: a counter), then the L2 and R2 triggers.
DS4 = bytes.fromhex(
    "05 01 09 05 a1 01 85 01 09 30 09 31 09 32 09 35 15 00 26 ff 00 75 08 95 04 81 02"
    " 09 39 15 00 25 07 35 00 46 3b 01 65 14 75 04 95 01 81 42 65 00 05 09 19 01 29 0e"
    " 15 00 25 01 75 01 95 0e 81 02 06 00 ff 09 20 75 06 95 01 15 00 25 7f 81 02"
    " 05 01 09 33 09 34 15 00 26 ff 00 75 08 95 02 81 02 06 00 ff 09 21 95 36 81 02"
    " 85 05 09 22 95 1f 91 02 85 04 09 23 95 24 b1 02 c0"
)
# LX 0x80, LY 0x7f, RX 0x20, RY 0xe0; hat released (8) + square + triangle; options;
# PS + counter 5; L2 0x40, R2 0xff; 54 bytes of motion data
DS4_REPORT = bytes.fromhex("01 80 7f 20 e0 98 20 15 40 ff") + bytes(54)
