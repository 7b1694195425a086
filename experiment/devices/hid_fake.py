"""A scripted HID device and transport for tests and benchmarks (no hardware).

``FakeStick`` holds a descriptor and a report function ``report(n) -> bytes``
and emits report ``n`` at ``n / rate_hz`` seconds after opening, queueing up to
64 reports like the hidraw driver does. ``unplug()`` and ``replug()`` simulate
hot-plugging; ``FakeTransport`` enumerates the plugged sticks.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence

from experiment.devices.hid_transport import DeviceGone, DeviceInfo, HidDevice, PermissionDenied

QUEUE = 64  # reports the kernel keeps for a slow reader


class FakeStick:
    """One simulated device, shared by the transport and the handles opened on it."""

    def __init__(
        self,
        info: DeviceInfo,
        descriptor: bytes,
        report: Callable[[int], bytes],
        rate_hz: float = 500.0,
        *,
        denied: bool = False,
        silent_unplug: bool = False,
    ):
        self.info = info
        self.descriptor = bytes(descriptor)
        self.report = report
        self.rate_hz = rate_hz
        self.denied = denied
        self.silent_unplug = silent_unplug  # reads time out instead of failing when unplugged
        self.plugged = True
        self.opens = 0
        self.closes = 0
        self.reads = 0
        self.lock = threading.Lock()

    def unplug(self) -> None:
        self.plugged = False

    def replug(self) -> None:
        self.plugged = True


class FakeHidDevice:
    """A handle on a :class:`FakeStick` (blocking reads with a timeout)."""

    def __init__(self, stick: FakeStick):
        self.stick = stick
        self._t0 = 0.0
        self._n = 0
        self._open = False

    def open(self) -> None:
        s = self.stick
        if s.denied:
            raise PermissionDenied(f"permission denied opening {s.info.path.decode()}")
        if not s.plugged:
            raise DeviceGone(f"{s.info.vid_pid}: no such device")
        with s.lock:
            s.opens += 1
        self._t0 = time.perf_counter()
        self._n = 0
        self._open = True

    def read(self, size: int, timeout_ms: int) -> bytes:
        s = self.stick
        if not self._open:
            raise ValueError("device not open")
        deadline = time.perf_counter() + timeout_ms / 1000
        while True:
            if not s.plugged and not s.silent_unplug:
                raise DeviceGone(f"{s.info.vid_pid}: read error")
            if not s.plugged:
                time.sleep(timeout_ms / 1000)
                return b""
            now = time.perf_counter()
            due = self._t0 + self._n / s.rate_hz
            if now >= due:
                behind = int((now - due) * s.rate_hz)
                if behind >= QUEUE:  # the oldest reports were dropped from the queue
                    self._n += behind - QUEUE + 1
                n, self._n = self._n, self._n + 1
                s.reads += 1
                return bytes(s.report(n))[:size]
            if now >= deadline:
                return b""
            time.sleep(min(due, deadline) - now)

    def get_report_descriptor(self) -> bytes:
        if not self.stick.plugged:
            raise DeviceGone("no such device")
        return self.stick.descriptor

    def close(self) -> None:
        if self._open:
            self.stick.closes += 1
        self._open = False


class FakeTransport:
    """Enumerates the plugged :class:`FakeStick` objects and opens handles on them."""

    name = "fake"

    def __init__(self, sticks: Sequence[FakeStick]):
        self.sticks = list(sticks)

    def enumerate(self) -> list[DeviceInfo]:
        return [s.info for s in self.sticks if s.plugged]

    def device(self, info: DeviceInfo) -> HidDevice:
        for s in self.sticks:
            if s.info == info:
                return FakeHidDevice(s)
        raise DeviceGone(f"{info.vid_pid}: no such device")
