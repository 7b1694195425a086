"""Devices benchmark: HID report decode, and the frame loop's read of the latest sample.

Targets (issue 4): decoding one report <= 10 us median; ``latest()`` <= 2 us median
while a reader thread publishes at 1 kHz. Each figure is the median / p99 of batch
means (a batch = N calls timed together), with a baseline measured in the same run:
``int.from_bytes`` of the same report for decoding, a plain method returning an
attribute for ``latest()``.
"""

from __future__ import annotations

import platform
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "devices"))

from hid_vectors import (  # noqa: E402
    DS4,
    DS4_REPORT,
    T16000M,
    T16000M_INFO,
    T16000M_REPORT,
    XBOX,
    XBOX_REPORT,
    counting_report,
)

from experiment.devices.calibration import Calibration  # noqa: E402
from experiment.devices.hid_descriptor import parse_descriptor  # noqa: E402
from experiment.devices.hid_fake import FakeStick, FakeTransport  # noqa: E402
from experiment.devices.hid_reader import HidSource  # noqa: E402
from experiment.devices.hid_report import ReportDecoder  # noqa: E402

BATCH = 1000
BATCHES = 300


def per_call_us(fn, arg=None, batches: int = BATCHES, n: int = BATCH) -> list[float]:
    """Mean time per call (us) of each of ``batches`` batches of ``n`` calls."""
    out = []
    rng = range(n)
    for _ in range(batches):
        t0 = time.perf_counter_ns()
        if arg is None:
            for _ in rng:
                fn()
        else:
            for _ in rng:
                fn(arg)
        out.append((time.perf_counter_ns() - t0) / n / 1000)
    return out


def summary(xs: list[float]) -> tuple[float, float]:
    xs = sorted(xs)
    return statistics.median(xs), xs[min(len(xs) - 1, int(0.99 * len(xs)))]


def row(name: str, xs: list[float], base: float | None = None, target: float | None = None):
    med, p99 = summary(xs)
    ratio = f"{med / base:6.1f}x" if base else "      "
    verdict = "" if target is None else ("  PASS" if med <= target else "  FAIL")
    print(f"  {name:44s} median {med:7.3f} us  p99 {p99:7.3f} us  {ratio}{verdict}")
    return med


def bench_decode() -> None:
    print("decode one input report (baseline: int.from_bytes of the same bytes)")
    for label, desc, report in (
        ("T.16000M (64 B, no ID)", T16000M, T16000M_REPORT),
        ("Xbox One (15 B, no ID)", XBOX, XBOX_REPORT),
        ("DualShock 4 (64 B, report ID 1)", DS4, DS4_REPORT),
    ):
        dec = ReportDecoder(parse_descriptor(desc))
        base = row(f"baseline {label}", per_call_us(lambda r: int.from_bytes(r, "little"), report))
        row(f"decode {label}", per_call_us(dec.decode, report), base, target=10.0)
    dec = ReportDecoder(parse_descriptor(T16000M))
    cal = Calibration().for_ranges(dec.ranges())
    row(
        "decode + calibrate T.16000M (reader work)",
        per_call_us(lambda r: cal.apply(dec.decode(r)), T16000M_REPORT),
    )


class Plain:
    def __init__(self, value):
        self._latest = value

    def latest(self):
        return self._latest


def bench_latest() -> None:
    print(
        "latest() in the frame loop while the reader publishes at 1 kHz "
        "(baseline: a plain method returning an attribute)"
    )
    stick = FakeStick(T16000M_INFO, T16000M, counting_report, rate_hz=1000.0)
    source = HidSource(FakeTransport([stick]), T16000M_INFO, clock=time.perf_counter)
    source.start()
    try:
        time.sleep(0.2)
        base = row("baseline Plain.latest()", per_call_us(Plain(source.latest()).latest))
        r0, t0 = source.reports, time.perf_counter()
        times = per_call_us(source.latest)
        rate = (source.reports - r0) / (time.perf_counter() - t0)
        row("HidSource.latest()", times, base, target=2.0)
        ages = []
        for _ in range(2000):
            ages.append((time.perf_counter() - source.latest().time) * 1e6)
            time.sleep(0.0005)
        print(f"  reader published {rate:7.0f} reports/s during the measurement")
        med, p99 = summary(ages)
        print(
            f"  age of the latest sample, main thread idle between reads: median {med:6.0f} us"
            f"  p99 {p99:6.0f} us  (1 kHz: ~500 us median expected)"
        )
        ages = []
        for _ in range(500):
            t_end = time.perf_counter() + 0.002
            while time.perf_counter() < t_end:  # 2 ms of pure-Python work holding the GIL
                pass
            ages.append((time.perf_counter() - source.latest().time) * 1e6)
        med, p99 = summary(ages)
        print(
            f"  age of the latest sample, main thread busy (GIL held):  median {med:6.0f} us"
            f"  p99 {p99:6.0f} us"
        )
    finally:
        source.stop()


def main() -> int:
    print(
        f"devices benchmark, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, "
        f"Python {platform.python_version()}, {platform.machine()}, "
        f"{platform.processor() or 'cpu'}"
    )
    bench_decode()
    bench_latest()
    return 0


if __name__ == "__main__":
    sys.exit(main())
