"""HID access behind a small interface, like an HTTP client's transports.

The reader thread talks to a :class:`HidDevice` (open / read(timeout) /
get_report_descriptor / close) obtained from a :class:`HidTransport`
(enumerate / device). :class:`HidapiTransport` uses the ``hidapi`` package:
its ``hidraw`` module on Linux (the ``hid`` module there is the libusb
backend, which detaches the kernel driver), ``hid`` elsewhere. Tests use
:mod:`experiment.devices.hid_fake`.
"""

from __future__ import annotations

import os
import sys
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, Protocol

#: Generic Desktop application usages of game controllers.
CONTROLLER_USAGES = MappingProxyType({0x04: "joystick", 0x05: "gamepad", 0x08: "multi-axis"})
DOCS = "docs/devices.md"


@dataclass(frozen=True)
class DeviceInfo:
    """One enumerated HID interface (what ``hid.enumerate()`` returns, typed)."""

    path: bytes
    vendor_id: int
    product_id: int
    name: str = ""
    manufacturer: str = ""
    serial: str = ""
    usage_page: int = 0
    usage: int = 0
    interface: int = -1

    @property
    def vid_pid(self) -> str:
        return f"{self.vendor_id:04X}:{self.product_id:04X}"

    @property
    def is_controller(self) -> bool:
        return self.usage_page == 0x01 and self.usage in CONTROLLER_USAGES

    @property
    def kind(self) -> str:
        other = f"usage 0x{self.usage_page:02x}:0x{self.usage:02x}"
        return CONTROLLER_USAGES.get(self.usage, other)

    def label(self) -> str:
        who = " ".join(s for s in (self.manufacturer, self.name) if s) or "(no name)"
        return f"{self.vid_pid}  {who}"


class DeviceGone(OSError):
    """The device was unplugged (a read or open failed)."""


class PermissionDenied(OSError):
    """The OS refused to open the device (on Linux: the udev rule is missing)."""


class HidDevice(Protocol):
    """One device handle; every call stays on the reader thread."""

    def open(self) -> None: ...

    def read(self, size: int, timeout_ms: int) -> bytes:
        """One report (b"" on timeout); raises DeviceGone when unplugged."""

    def get_report_descriptor(self) -> bytes: ...

    def close(self) -> None: ...


class HidTransport(Protocol):
    def enumerate(self) -> list[DeviceInfo]: ...

    def device(self, info: DeviceInfo) -> HidDevice: ...


def hidapi_module() -> Any:
    """``hidraw`` on Linux, ``hid`` elsewhere (ImportError with advice if missing)."""
    try:
        if sys.platform.startswith("linux"):
            import hidraw as module
        else:
            import hid as module
    except ImportError as exc:  # pragma: no cover - hidapi is a dependency
        raise ImportError(
            f"the hidapi package is not installed ({exc}); pip install hidapi"
        ) from exc
    return module


def _text(value: Any) -> str:
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    return value or ""


def info_from_dict(d: dict[str, Any]) -> DeviceInfo:
    path = d.get("path") or b""
    return DeviceInfo(
        path=path if isinstance(path, bytes) else str(path).encode(),
        vendor_id=int(d.get("vendor_id") or 0),
        product_id=int(d.get("product_id") or 0),
        name=_text(d.get("product_string")),
        manufacturer=_text(d.get("manufacturer_string")),
        serial=_text(d.get("serial_number")),
        usage_page=int(d.get("usage_page") or 0),
        usage=int(d.get("usage") or 0),
        interface=int(d.get("interface_number", -1)),
    )


class HidapiDevice:
    """A real device through hidapi; OS errors become DeviceGone / PermissionDenied."""

    def __init__(self, module: Any, info: DeviceInfo):
        self._module = module
        self.info = info
        self._dev: Any = None

    def open(self) -> None:
        dev = self._module.device()
        try:
            dev.open_path(self.info.path)
        except OSError as exc:
            raise _open_error(self.info, exc) from None
        self._dev = dev

    def read(self, size: int, timeout_ms: int) -> bytes:
        try:
            data = self._dev.read(size, timeout_ms)
        except (OSError, ValueError) as exc:
            raise DeviceGone(f"{self.info.vid_pid}: {exc}") from None
        return bytes(data)

    def get_report_descriptor(self) -> bytes:
        try:
            return bytes(self._dev.get_report_descriptor(4096))
        except (OSError, ValueError) as exc:
            raise DeviceGone(
                f"{self.info.vid_pid}: cannot read the report descriptor: {exc}"
            ) from None

    def close(self) -> None:
        if self._dev is not None:
            try:
                self._dev.close()
            finally:
                self._dev = None


def _open_error(info: DeviceInfo, exc: OSError) -> OSError:
    path = info.path.decode("utf-8", "replace")
    if (
        sys.platform.startswith("linux")
        and os.path.exists(path)
        and not os.access(path, os.R_OK | os.W_OK)
    ):
        return PermissionDenied(
            f"permission denied opening {path} ({info.label()}); install the udev rule "
            f"described in {DOCS} and plug the stick in again"
        )
    if sys.platform == "darwin":
        return DeviceGone(
            f"cannot open {info.label()}: macOS opens HID devices exclusively; "
            f"quit any program using the stick, or use the 'joystick' source"
        )
    return DeviceGone(f"cannot open {info.label()}: {exc}")


class HidapiTransport:
    """Enumerate and open devices with the platform's hidapi backend."""

    def __init__(self, module: Any = None):
        self._module = module or hidapi_module()

    def enumerate(self) -> list[DeviceInfo]:
        return [info_from_dict(d) for d in self._module.enumerate()]

    def device(self, info: DeviceInfo) -> HidDevice:
        return HidapiDevice(self._module, info)


def controllers(transport: HidTransport) -> list[DeviceInfo]:
    """Enumerated game controllers (Generic Desktop joystick, gamepad, multi-axis)."""
    return [d for d in transport.enumerate() if d.is_controller]
