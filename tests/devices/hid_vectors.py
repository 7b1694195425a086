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
    " 06 00 ff 27 ff ff 00 00 09 01 75 08 95 04 b1 a2 c0")
T16000M_REPORT = bytes.fromhex("01 00 02 ff 1f ff 3f 80 ff") + bytes(55)
XBOX = bytes.fromhex(
    "05 01 09 05 a1 01 a1 00 09 30 09 31 15 00 26 ff ff 35 00 46 ff ff 95 02 75 10 81 02 c0"
    " a1 00 09 33 09 34 15 00 26 ff ff 35 00 46 ff ff 95 02 75 10 81 02 c0 a1 00 09 32 15 00"
    " 26 ff ff 35 00 46 ff ff 95 01 75 10 81 02 c0 05 09 19 01 29 10 95 10 75 01 81 02 05 01"
    " 09 39 15 01 25 08 35 00 46 3b 10 66 0e 00 75 04 95 01 81 42 75 04 95 01 81 03 75 08 95"
    " 02 81 03 c0")
XBOX_REPORT = bytes.fromhex("00 80 00 00 ff ff 34 12 00 04 03 00 08 00 00")

T16000M_INFO = DeviceInfo(path=b"/dev/hidraw-fake0", vendor_id=0x044F, product_id=0xB10A,
                          name="T.16000M", manufacturer="Thrustmaster", usage_page=1, usage=4,
                          interface=0)


def t16000m_report(x: int, y: int, rz: int, buttons: int = 0, hat: int = 15) -> bytes:
    """A T.16000M report: buttons 16 bits, hat 4 (+4 pad), X 14 (+2), Y 14 (+2), Rz, Slider."""
    big = buttons | (hat & 0xF) << 16 | (x & 0x3FFF) << 24 | (y & 0x3FFF) << 40 | rz << 56
    return big.to_bytes(9, "little") + bytes(55)


def counting_report(n: int) -> bytes:
    """Report n carries n in X (mod 16384), so a sample tells which report it came from."""
    return t16000m_report(n % 16384, 8191, 128)
