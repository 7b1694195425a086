"""Trigger outputs: parallel port, serial (USB TTL boxes), LSL markers and a fake for tests.

Every output has ``send(code)`` (an integer 1-255; it must return quickly:
it runs right after a flip) and ``close()``. :func:`open_output` opens the one
a protocol's ``triggers:`` names, or raises UsageError saying why it cannot.
"""

from __future__ import annotations

import threading
import time
from typing import Any, Protocol

from experiment.files.errors import UsageError
from experiment.protocol.triggers import TriggerSettings


class TriggerOutput(Protocol):
    name: str

    def send(self, code: int) -> None: ...

    def close(self) -> None: ...


class FakeOutput:
    """Sends nothing; keeps ``(perf_counter time, code)`` of every send (tests, dry runs)."""

    name = "fake"

    def __init__(self) -> None:
        self.sent: list[tuple[float, int]] = []

    def send(self, code: int) -> None:
        self.sent.append((time.perf_counter(), int(code)))

    def close(self) -> None:
        return None


class ParallelOutput:
    """A parallel port (``psychopy.parallel``): the code on the data pins for ``pulse_ms``."""

    name = "parallel"

    def __init__(self, address: int, pulse_ms: float, port: Any = None):
        if port is None:
            try:
                from psychopy import parallel

                port = parallel.ParallelPort(address=address)
            except Exception as exc:  # noqa: BLE001 - no port, no driver, no permission
                raise UsageError(
                    f"triggers: cannot open the parallel port at 0x{address:04X}: {exc}"
                ) from None
        self.port = port
        self.pulse_s = pulse_ms / 1000
        self._timer: threading.Timer | None = None

    def send(self, code: int) -> None:
        if self._timer is not None:
            self._timer.cancel()
        self.port.setData(int(code))
        self._timer = threading.Timer(self.pulse_s, self.port.setData, (0,))
        self._timer.daemon = True
        self._timer.start()

    def close(self) -> None:
        if self._timer is not None:
            self._timer.cancel()
        self.port.setData(0)


class SerialOutput:
    """A serial port or USB TTL box (pyserial): one byte per code."""

    name = "serial"

    def __init__(self, port: str, baudrate: int, link: Any = None):
        if link is None:
            try:
                import serial

                link = serial.Serial(port, baudrate, timeout=0, write_timeout=0)
            except Exception as exc:  # noqa: BLE001 - no such port, busy, no permission
                raise UsageError(f"triggers: cannot open the serial port {port}: {exc}") from None
        self.link = link

    def send(self, code: int) -> None:
        self.link.write(bytes((int(code),)))

    def close(self) -> None:
        self.link.close()


class LslMarkers:
    """An LSL marker outlet ``PADlab-triggers`` (type ``Markers``, one int32 per code)."""

    name = "lsl"

    def __init__(self, outlet: Any = None):
        if outlet is None:
            try:
                import pylsl

                info = pylsl.StreamInfo(
                    "PADlab-triggers",
                    "Markers",
                    1,
                    pylsl.IRREGULAR_RATE,
                    "int32",
                    "padlab-triggers",
                )
                outlet = pylsl.StreamOutlet(info)
            except Exception as exc:  # noqa: BLE001 - liblsl missing
                raise UsageError(f"triggers: cannot open an LSL outlet: {exc}") from None
        self.outlet = outlet

    def send(self, code: int) -> None:
        self.outlet.push_sample([int(code)])

    def close(self) -> None:
        return None


def open_output(settings: TriggerSettings) -> TriggerOutput:
    """The output ``settings.backend`` names, opened."""
    if settings.backend == "parallel":
        return ParallelOutput(settings.address, settings.pulse_ms)
    if settings.backend == "serial":
        return SerialOutput(settings.port, settings.baudrate)
    if settings.backend == "lsl":
        return LslMarkers()
    return FakeOutput()
