"""One reader thread per HID device, publishing the latest calibrated sample.

The thread opens the device, reads its report descriptor, then loops on
blocking reads with a timeout; each report is stamped on arrival
(``time.perf_counter_ns`` mapped to the session clock), decoded, calibrated
and published by a single attribute assignment, so :meth:`HidSource.latest`
is a plain read. Every call on the device handle stays on that thread. When
the device disappears the source publishes ``connected=False`` (holding the
last sample or the centre) and looks for it again until it comes back.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass
from typing import Any

from experiment.devices.calibration import Calibration
from experiment.devices.hid_descriptor import parse_descriptor
from experiment.devices.hid_report import ReportDecoder
from experiment.devices.hid_transport import (
    DOCS,
    DeviceGone,
    DeviceInfo,
    HidDevice,
    HidTransport,
    PermissionDenied,
)
from experiment.devices.sample import AxisSource, Clock, LossPolicy, Sample, centre_sample
from experiment.files.errors import UsageError


@dataclass(frozen=True)
class ReaderSettings:
    """Timing of the reader thread and what a lost device reports."""

    read_timeout_ms: int = 50
    reconnect_interval_s: float = 0.25
    presence_check_s: float = 1.0  # after this long without a report, check it is still there
    open_timeout_s: float = 5.0
    loss: LossPolicy = LossPolicy()


def clock_offset(clock: Clock, tries: int = 5) -> float:
    """``clock() - perf_counter``, from the tightest of a few bracketed readings."""
    best = (float("inf"), 0.0)
    for _ in range(tries):
        a = time.perf_counter_ns()
        c = clock()
        b = time.perf_counter_ns()
        best = min(best, (b - a, c - (a + b) / 2e9))
    return best[1]


class _Link:
    """An open device: the handle, its decoder and the resolved calibration."""

    def __init__(self, dev: HidDevice, calibration: Calibration):
        dev.open()
        try:
            descriptor = parse_descriptor(dev.get_report_descriptor())
            self.decoder = ReportDecoder(descriptor)
            self.calibration = calibration.for_ranges(self.decoder.ranges())
        except BaseException:
            dev.close()
            raise
        self.dev = dev
        self.size = max(64, self.decoder.max_report_bytes() + 1)


class HidSource(AxisSource):
    """A HID joystick read by its own thread (see the module docstring).

    ``clock`` is called from the reader thread too (it must be thread-safe, as
    ``time.perf_counter`` and PsychoPy clocks are). A source is started once.
    """

    def __init__(
        self,
        transport: HidTransport,
        info: DeviceInfo,
        *,
        clock: Clock,
        calibration: Calibration | None = None,
        settings: ReaderSettings = ReaderSettings(),
    ):
        self.transport = transport
        self.info = info
        self.clock = clock
        self.calibration = calibration or Calibration()
        self.settings = settings
        self._resolved: Calibration | None = None
        self._latest = centre_sample(clock(), connected=False)
        self._raw: dict[str, int | None] = {}
        self._stop = threading.Event()
        self._ready = threading.Event()
        self._error: BaseException | None = None
        self._thread: threading.Thread | None = None
        self._offset = 0.0
        self._ranges: dict[str, tuple[int, int]] = {}
        self.reports = 0  # reports received (for benchmarks and diagnostics)
        self.failure: str | None = None  # the last unexpected reader error, if any

    # -- the frame loop's side ---------------------------------------------------------
    def latest(self) -> Sample:
        return self._latest

    def latest_raw(self) -> dict[str, int | None]:
        """The latest raw logical values by usage name (for ``padlab calibrate``)."""
        return self._raw

    @property
    def active_calibration(self) -> Calibration:
        """The calibration resolved against the open device (the given one before start)."""
        return self._resolved or self.calibration

    def decoder_ranges(self) -> dict[str, tuple[int, int]]:
        """Logical ranges of the device's axes (after :meth:`start`)."""
        return dict(self._ranges)

    def start(self) -> None:
        if self._thread is not None:
            return
        self._offset = clock_offset(self.clock)
        self._thread = threading.Thread(
            target=self._run, name=f"hid {self.info.vid_pid}", daemon=True
        )
        self._thread.start()
        if not self._ready.wait(self.settings.open_timeout_s):
            self.stop()
            raise UsageError(
                f"{self.info.label()}: the device did not answer in "
                f"{self.settings.open_timeout_s:g} s"
            )
        if self._error is not None:
            self.stop()
            message = str(self._error)
            if not isinstance(self._error, (OSError, UsageError)):
                message = f"{self.info.label()}: {type(self._error).__name__}: {message}"
            if isinstance(self._error, PermissionDenied) and DOCS not in message:
                message += f"; install the udev rule described in {DOCS}"
            raise UsageError(message)

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None and self._thread is not threading.current_thread():
            self._thread.join(timeout=2.0)

    def describe(self) -> dict[str, Any]:
        cal = self.active_calibration
        return {
            "kind": "hid",
            "name": self.info.name or self.info.label(),
            "vid_pid": self.info.vid_pid,
            "manufacturer": self.info.manufacturer,
            "transport": getattr(self.transport, "name", type(self.transport).__name__),
            "calibration": cal.to_dict(),
        }

    # -- the reader thread -------------------------------------------------------------
    def _run(self) -> None:
        link = self._connect_first()
        while link is not None:
            try:
                self._read_loop(link)
            except DeviceGone:
                pass
            except Exception as exc:  # a bad report must not kill the thread silently
                self.failure = f"{type(exc).__name__}: {exc}"
            finally:
                link.dev.close()
            if self._stop.is_set():
                return
            now = self.clock()
            self._latest = self.settings.loss.lost(self._latest, now)
            link = self._reconnect()

    def _connect_first(self) -> _Link | None:
        try:
            link = _Link(self.transport.device(self.info), self.calibration)
        except Exception as exc:  # reported by start() in the caller's thread
            self._error = exc
            self._ready.set()
            return None
        self._resolved = link.calibration
        self._ranges = link.decoder.ranges()
        self._latest = centre_sample(self.clock())
        self._ready.set()
        return link

    def _reconnect(self) -> _Link | None:
        while not self._stop.wait(self.settings.reconnect_interval_s):
            info = self._find()
            if info is None:
                continue
            try:
                link = _Link(self.transport.device(info), self.calibration)
            except Exception:  # not ready yet (e.g. udev still setting permissions)
                continue
            self.info = info
            self._resolved = link.calibration
            self._offset = clock_offset(self.clock)
            self._latest = centre_sample(self.clock())  # found again; the next report moves it
            return link
        return None

    def _find(self) -> DeviceInfo | None:
        """The same stick after a re-plug (its path may have changed)."""
        old = self.info
        for d in self.transport.enumerate():
            if (d.vendor_id, d.product_id, d.serial, d.interface) == (
                old.vendor_id,
                old.product_id,
                old.serial,
                old.interface,
            ):
                return d
        return None

    def _read_loop(self, link: _Link) -> None:
        read, decode = link.dev.read, link.decoder.decode
        cal, offset = link.calibration, self._offset
        state: dict[str, int | None] = {}
        size, timeout = link.size, self.settings.read_timeout_ms
        stop = self._stop
        check_ns = int(self.settings.presence_check_s * 1e9)
        now_ns = time.perf_counter_ns
        last_ns = now_ns()
        while not stop.is_set():
            data = read(size, timeout)
            if not data:  # a stick at rest may send nothing; one that is gone may too
                if now_ns() - last_ns > check_ns:
                    if self._find() is None:
                        raise DeviceGone(f"{self.info.vid_pid}: no longer enumerated")
                    last_ns = now_ns()
                continue
            last_ns = now_ns()
            t = last_ns * 1e-9 + offset
            values = decode(data)
            if values is None:
                continue
            state.update(values)
            x, y, z = cal.apply(state)
            self._raw = dict(state)
            self._latest = Sample(t, x, y, z, int(state.get("buttons") or 0), True)
            self.reports += 1
