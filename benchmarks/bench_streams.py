"""Per-frame cost of the stream observers (OSC/UDP, LSL) and of a replay's side panel.

Each ``frame()`` call is timed individually with perf_counter_ns, against a
no-op ``SessionObserver.frame`` call measured in the same run (the baseline:
what the runner pays for any observer). OSC is measured with a loopback
listener (drained between batches, outside the timing) and with nothing
listening; LSL with and without a connected inlet. Prints a Markdown block for
benchmarks/RESULTS.md.
"""

from __future__ import annotations

import platform
import socket
import time
from datetime import datetime, timezone

import numpy as np
import pylsl

from experiment.record import FrameRecord, SessionObserver
from experiment.replay.panel import Panel
from experiment.streams.lsl import LslStreams
from experiment.streams.osc import OscStream, OscTarget

CALLS = 20_000
BATCH = 500


def records(count: int) -> list[FrameRecord]:
    rng = np.random.default_rng(1)
    out = []
    for k in range(count):
        n, c = rng.random(8), rng.random(8)
        out.append(
            FrameRecord(
                1, k, k / 60, 1 / 60, k / 60, 0.0, 0.0, 0.0, 0, *rng.uniform(-1, 1, 3), n, n, c
            )
        )
    return out


def time_calls(fn, recs: list[FrameRecord], between=None) -> np.ndarray:
    """Nanoseconds per call of ``fn(record)``; ``between()`` runs untimed every BATCH calls."""
    ns = np.empty(len(recs), dtype=np.int64)
    clock = time.perf_counter_ns
    for k, rec in enumerate(recs):
        if between is not None and k % BATCH == 0:
            between()
        t0 = clock()
        fn(rec)
        ns[k] = clock() - t0
    return ns


def drain(sock: socket.socket) -> None:
    try:
        while True:
            sock.recv(4096)
    except BlockingIOError:
        pass


def osc_cases(recs) -> dict[str, np.ndarray]:
    listener = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    listener.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 22)
    listener.bind(("127.0.0.1", 0))
    listener.setblocking(False)
    port = listener.getsockname()[1]
    osc = OscStream(OscTarget("127.0.0.1", port))
    out = {
        "OSC frame(), listener on loopback": time_calls(osc.frame, recs, lambda: drain(listener))
    }
    summary_listening = osc.close()
    listener.close()
    osc = OscStream(OscTarget("127.0.0.1", port))
    out["OSC frame(), nothing listening"] = time_calls(osc.frame, recs)
    print(f"  {summary_listening}\n  {osc.close()}")
    return out


def lsl_cases(recs) -> dict[str, np.ndarray]:
    lsl = LslStreams()
    lsl.session_started({"participant": "bench", "session": "1", "protocol": "bench"})
    out = {"LSL frame(), no inlet": time_calls(lsl.frame, recs)}
    found = pylsl.resolve_byprop("source_id", "padlab:bench:bench:1:frames", timeout=5)
    inlet = pylsl.StreamInlet(found[0])
    inlet.open_stream(timeout=5)
    out["LSL frame(), one inlet pulling"] = time_calls(
        lsl.frame, recs, lambda: inlet.pull_chunk(timeout=0.0, max_samples=BATCH * 2)
    )
    print(f"  {lsl.close()}")
    return out


def panel_case(recs) -> dict[str, np.ndarray]:
    panel = Panel(360, "trial 1 · fast (A)", "bench", 10.0)
    sub = recs[:500]
    return {
        "replay side panel draw (360 px)": time_calls(
            lambda r: panel.draw(np.array([r.pleasure, r.arousal, r.dominance]), r.n, r.c, r.time),
            sub,
        )
    }


def main() -> None:
    recs = records(CALLS)
    base = time_calls(SessionObserver().frame, recs)
    cases = {**osc_cases(recs), **lsl_cases(recs), **panel_case(recs)}
    base_med = float(np.median(base))
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    print(
        f"\n{stamp}, {platform.node()} ({platform.processor() or platform.machine()}, "
        f"Python {platform.python_version()}), {CALLS} calls per case\n"
    )
    print("| per frame | median (us) | p99 (us) | median / no-op observer |")
    print("|---|---|---|---|")
    print(
        f"| no-op `SessionObserver.frame` (baseline) | {base_med / 1e3:.2f} | "
        f"{np.percentile(base, 99) / 1e3:.2f} | 1 |"
    )
    for name, ns in cases.items():
        med = float(np.median(ns))
        ratio = f"{med / base_med:.0f}x" if name.startswith(("OSC", "LSL")) else "—"
        print(f"| {name} | {med / 1e3:.2f} | {np.percentile(ns, 99) / 1e3:.2f} | {ratio} |")


if __name__ == "__main__":
    main()
