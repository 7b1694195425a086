"""Benchmark: input -> flip latency of the frame loop's sampling designs, side by side.

A simulated window whose ``flip()`` blocks until the next refresh of a 60 Hz
grid (blocking vsync) or returns at once (a virtual display, paced in
software), and a simulated frame whose read + step + draw costs DRAW ms of
CPU (spun, with +-JITTER ms of seeded uniform noise). The session's own
``WindowDisplay`` runs the loop on the real clock with three leads:

- sample after flip: ``FixedLead(period)`` (the loop's design under vsync
  before the adaptive lead);
- fixed lead: ``FixedLead(0.004)`` (the old ``PACED_LEAD`` under software pacing);
- adaptive p95 + 1 ms: ``AdaptiveLead(margin=0.001)``, the session's default
  before issue #11's last change;
- adaptive p95 + 0.25 ms: ``AdaptiveLead`` with the session's default margin
  (:data:`experiment.session.lead.MARGIN`).

Reported per design and mode: input -> flip median and p95 (ms), refreshes
missed, the frame's measured wall cost (read -> flip call: the simulated
cost plus whatever preemption added) and its thread CPU (the simulated cost
alone: wall minus CPU is the time the thread was preempted), and whether the
median is within the draw cost + 1 ms (issue #11). ``--fifo`` runs the
process under ``SCHED_FIFO`` (root), which takes the other processes'
preemption away: the design's own latency, without the machine's load.

Usage: .venv/bin/python benchmarks/bench_latency.py [--frames N] [--draw MS] [--jitter MS]
       [--fifo]
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import random
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from experiment.session.clock import SessionClock  # noqa: E402
from experiment.session.display import Refresh, WindowDisplay  # noqa: E402
from experiment.session.lead import MARGIN, AdaptiveLead, FixedLead  # noqa: E402

PERIOD = 1 / 60


def spin(seconds: float) -> None:
    end = time.perf_counter() + seconds
    while time.perf_counter() < end:
        pass


class VsyncWindow:
    """``flip()`` blocks until the next multiple of the period on the session clock."""

    def __init__(self, clock: SessionClock):
        self.clock = clock

    def flip(self) -> None:
        now = self.clock()
        self.clock.sleep_until(math.ceil(now / PERIOD) * PERIOD)

    def close(self) -> None:
        pass


class PacedWindow:
    """``flip()`` costs 0.1 ms and waits for nothing (a virtual display)."""

    def flip(self) -> None:
        spin(0.0001)

    def close(self) -> None:
        pass


DESIGNS = {
    "sample after flip": lambda: FixedLead(PERIOD),
    "fixed lead 4 ms": lambda: FixedLead(0.004),
    "adaptive p95 +1 ms": lambda: AdaptiveLead(PERIOD, margin=0.001),
    f"adaptive p95 +{MARGIN * 1000:g} ms": lambda: AdaptiveLead(PERIOD),
}


def run(design: str, paced: bool, frames: int, draw: float, jitter: float) -> dict:
    clock = SessionClock()
    lead = DESIGNS[design]()
    win = PacedWindow() if paced else VsyncWindow(clock)
    display = WindowDisplay(win, clock, Refresh(60.0, PERIOD, paced), lead=lead)
    rng = random.Random(1)
    latency, flips, busy, cpu = [], [], [], []
    for _ in range(frames):
        display.wait_for_frame()
        sampled, cpu0 = clock(), time.thread_time()
        spin(draw + rng.uniform(-jitter, jitter))
        busy.append(clock() - sampled)
        cpu.append(time.thread_time() - cpu0)
        t = display.flip()
        latency.append(t - sampled)
        flips.append(t)
    lat = np.array(latency[30:])  # after the lead's warm-up
    gaps = np.diff(flips[30:])
    missed = int(np.maximum(np.rint(gaps / PERIOD) - 1, 0).sum())
    cost, work = np.array(busy[30:]), np.array(cpu[30:])
    return {
        "median": float(np.median(lat)),
        "p95": float(np.percentile(lat, 95)),
        "missed": missed,
        "n": len(lat),
        "cost": float(np.median(cost)),
        "cost95": float(np.percentile(cost, 95)),
        "cpu95": float(np.percentile(work, 95)),
        "preempted": int((cost - work > 0.0005).sum()),
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=330)
    ap.add_argument("--draw", type=float, default=3.0, help="simulated frame cost (ms)")
    ap.add_argument("--jitter", type=float, default=0.5, help="+- uniform noise (ms)")
    ap.add_argument("--fifo", action="store_true", help="run under SCHED_FIFO (root)")
    args = ap.parse_args()
    if args.fifo:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(10))
    draw, jitter = args.draw / 1000, args.jitter / 1000
    load = os.getloadavg()
    print(
        f"bench_latency: {platform.node()}, {os.cpu_count()} CPUs, load "
        f"{load[0]:.1f} {load[1]:.1f} {load[2]:.1f}; simulated frame cost {args.draw:g} "
        f"+- {args.jitter:g} ms, 60 Hz, {args.frames} frames per design, "
        f"{'SCHED_FIFO' if args.fifo else f'nice {os.nice(0)}'}"
    )
    print(
        f"  {'mode':<8}{'design':<24}{'median':>9}{'p95':>9}{'missed':>8}"
        f"{'cost':>9}{'cost95':>9}{'cpu95':>9}{'preempted':>10}   median <= draw + 1 ms"
    )
    for paced in (False, True):
        mode = "paced" if paced else "vsync"
        for design in DESIGNS:
            r = run(design, paced, args.frames, draw, jitter)
            ok = r["median"] <= draw + 0.001
            print(
                f"  {mode:<8}{design:<24}{r['median'] * 1000:>7.2f}ms{r['p95'] * 1000:>7.2f}ms"
                f"{r['missed']:>8}{r['cost'] * 1000:>7.2f}ms{r['cost95'] * 1000:>7.2f}ms"
                f"{r['cpu95'] * 1000:>7.2f}ms{r['preempted']:>10}   {'yes' if ok else 'no'}"
            )
    print(
        "  (input -> flip: from the read to the flip's return; cost: the frame's wall time "
        "from the read to the flip's call, median and p95 - on a busy machine it is the "
        "simulated CPU cost plus preemption; cpu95: its thread CPU, p95; preempted: frames "
        "whose wall cost exceeds their CPU by more than 0.5 ms)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
