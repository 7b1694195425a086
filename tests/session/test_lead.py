"""The adaptive lead and late sampling of WindowDisplay, on a fake clock and a fake window."""

from __future__ import annotations

import math

import pytest

from experiment.session.clock import FakeClock
from experiment.session.display import Refresh, WindowDisplay
from experiment.session.lead import ALLOWANCE_STEP, MARGIN, AdaptiveLead, FixedLead

PERIOD = 1 / 60


def test_lead_is_the_recent_p95_plus_the_margin():
    lead = AdaptiveLead(PERIOD, window=100, start=0.9)
    costs = [0.001 * (1 + k % 10) for k in range(100)]  # 1..10 ms, ten of each
    for cost in costs:  # none over the starting lead (15 ms): nothing held
        lead.add(cost)
    # sorted, index int(0.95 * 100) = 95 is a 10 ms cost
    assert lead.lead() == pytest.approx(0.010 + MARGIN, abs=1e-12)
    for _ in range(100):  # the spread-out costs leave the window
        lead.add(0.003)
    assert lead.lead() == pytest.approx(0.003 + MARGIN, abs=1e-12)


def test_warm_up_covers_the_worst_cost_then_the_slowest_5_percent_may_run_late():
    lead = AdaptiveLead(PERIOD, start=0.1)  # starts at 1.67 ms
    lead.add(0.006)  # a warm-up frame (of 10) that needed more: covered at once
    assert lead.lead() == pytest.approx(0.006 + MARGIN, abs=1e-12)
    for _ in range(120):
        lead.add(0.002)
    assert lead.lead() == pytest.approx(0.002 + MARGIN, abs=1e-12)
    for _ in range(5):  # 5 late frames in 120: below the p95 (index 114 of 120)
        lead.add(0.009)
    assert lead.lead() == pytest.approx(0.002 + MARGIN, abs=1e-12)
    for _ in range(10):  # 15 in 120: the p95 is one of them, recomputed at once
        lead.add(0.009)
    assert lead.lead() == pytest.approx(0.009 + MARGIN, abs=1e-12)
    for _ in range(120):  # longer than a period: capped at the period less the floor
        lead.add(0.030)
    assert lead.lead() == pytest.approx(PERIOD - 0.0005, abs=1e-12)


def test_a_hidden_miss_adds_a_decaying_allowance_to_the_lead():
    from experiment.session.lead import ALLOWANCE_DECAY

    lead = AdaptiveLead(PERIOD)
    for _ in range(120):
        lead.add(0.003)
    assert lead.lead() == pytest.approx(0.003 + MARGIN, abs=1e-12)
    lead.add(0.003, hidden_miss=True)
    lead.add(0.003, hidden_miss=True)
    assert lead.lead() == pytest.approx(0.003 + MARGIN + 2 * ALLOWANCE_STEP, abs=1e-12)
    for _ in range(693):  # the allowance's half-life: 0.999 ** 693 = 0.5000
        lead.add(0.003)
    assert lead.allowance == pytest.approx(2 * ALLOWANCE_STEP * ALLOWANCE_DECAY**693)
    assert lead.allowance == pytest.approx(ALLOWANCE_STEP, rel=1e-3)


def test_lead_rejects_a_bad_period():
    with pytest.raises(ValueError, match="period must be positive"):
        AdaptiveLead(0.0)


class VsyncWindow:
    """Flip blocks until the next refresh (a multiple of the period) after ``swap`` s."""

    def __init__(self, clock: FakeClock, swap: float = 0.0002):
        self.clock, self.swap = clock, swap

    def flip(self) -> None:
        t = self.clock() + self.swap
        self.clock.now = math.ceil(t / PERIOD - 1e-9) * PERIOD

    def close(self) -> None:
        pass


class PacedWindow:
    """Flip costs ``swap`` s and waits for nothing (a virtual display)."""

    def __init__(self, clock: FakeClock, swap: float = 0.0005):
        self.clock, self.swap = clock, swap

    def flip(self) -> None:
        self.clock.advance(self.swap)

    def close(self) -> None:
        pass


def run_frames(
    display: WindowDisplay, clock: FakeClock, draw: float, n: int = 200
) -> tuple[list[float], list[float]]:
    """(input-to-flip latencies, flip times) of ``n`` frames that each cost ``draw`` s."""
    latencies, flips = [], []
    for _ in range(n):
        display.wait_for_frame()
        sampled = clock()
        clock.advance(draw)
        t = display.flip()
        latencies.append(t - sampled)
        flips.append(t)
    return latencies[20:], flips[20:]


@pytest.mark.parametrize("paced", [False, True])
def test_adaptive_lead_samples_late_without_missing_a_refresh(paced):
    clock = FakeClock()
    win = PacedWindow(clock) if paced else VsyncWindow(clock)
    display = WindowDisplay(win, clock, Refresh(60.0, PERIOD, paced))
    latencies, flips = run_frames(display, clock, draw=0.004)
    # a frame costs 4 ms of drawing plus the swap: the lead settles at that plus the
    # margin, so input -> flip is at most that (paced: the slot is the flip's call, and
    # the swap comes after the margin's idle)
    assert max(latencies) <= 0.004 + win.swap + MARGIN + 1e-9
    assert min(latencies) >= 0.004 + win.swap - 1e-9
    gaps = [b - a for a, b in zip(flips, flips[1:], strict=False)]
    assert max(gaps) == pytest.approx(PERIOD, abs=1e-9)  # no slot missed


def test_sampling_straight_after_the_flip_shows_a_refresh_old_input():
    clock = FakeClock()
    display = WindowDisplay(
        VsyncWindow(clock), clock, Refresh(60.0, PERIOD, False), lead=FixedLead(PERIOD)
    )
    latencies, _ = run_frames(display, clock, draw=0.004)
    assert min(latencies) == pytest.approx(PERIOD, abs=1e-9)


class LateVsyncWindow(VsyncWindow):
    """As VsyncWindow, but every 5th flip returns 4 ms after its refresh (a late wake-up)."""

    def __init__(self, clock: FakeClock):
        super().__init__(clock)
        self.n = 0

    def flip(self) -> None:
        super().flip()
        self.n += 1
        if self.n % 5 == 0:
            self.clock.advance(0.004)


def test_a_late_flip_return_does_not_move_the_predicted_refresh():
    clock = FakeClock()
    win = LateVsyncWindow(clock)
    display = WindowDisplay(win, clock, Refresh(60.0, PERIOD, False))
    latencies, flips = run_frames(display, clock, draw=0.003)
    on_grid = [t for t in flips if abs(t / PERIOD - round(t / PERIOD)) < 1e-6]
    late = [t for t in flips if t not in on_grid]
    assert len(late) == len(flips) // 5  # only the late returns are off the grid ...
    gaps = [round((b - a) / PERIOD) for a, b in zip(on_grid, on_grid[1:], strict=False)]
    assert set(gaps) <= {1, 2}  # ... and no refresh was missed (2: a late one in between)
    assert sorted(latencies)[len(latencies) // 2] <= 0.003 + win.swap + MARGIN + 1e-9


class SlowVsyncWindow(VsyncWindow):
    """Refreshes every 1/59.94 s while the display was measured at 60 Hz."""

    REAL = 1 / 59.94

    def flip(self) -> None:
        t = self.clock() + self.swap
        self.clock.now = math.ceil(t / self.REAL - 1e-9) * self.REAL


def test_the_predicted_refresh_follows_a_display_slower_than_measured():
    clock = FakeClock()
    win = SlowVsyncWindow(clock)
    display = WindowDisplay(win, clock, Refresh(60.0, PERIOD, False))
    latencies, flips = run_frames(display, clock, draw=0.003, n=1200)  # 20 s: 1 refresh drift
    gaps = [round((b - a) / win.REAL) for a, b in zip(flips, flips[1:], strict=False)]
    assert set(gaps) == {1}  # no refresh missed
    # the grid lags the slower refresh by at most its drift per frame / tracking (~0.3 ms)
    assert max(latencies[-200:]) <= 0.003 + win.swap + MARGIN + 0.0005


class SlowSwapVsyncWindow(VsyncWindow):
    """As VsyncWindow, but every 10th flip needs 0.5 ms more before the refresh (the
    driver's own work, hidden under vsync: the lead sees it only as a missed refresh)."""

    def __init__(self, clock: FakeClock):
        super().__init__(clock)
        self.n = 0

    def flip(self) -> None:
        self.n += 1
        self.swap = 0.0007 if self.n % 10 == 0 else 0.0002
        super().flip()


def test_near_misses_raise_the_lead_s_allowance_not_the_lead_to_a_whole_period():
    clock = FakeClock()
    win = SlowSwapVsyncWindow(clock)
    display = WindowDisplay(win, clock, Refresh(60.0, PERIOD, False))
    latencies, flips = run_frames(display, clock, draw=0.003, n=1200)
    missed = sum(round((b - a) / PERIOD) - 1 for a, b in zip(flips, flips[1:], strict=False))
    # each near miss (the flip called in time, the refresh missed) raises the lead's
    # allowance by ALLOWANCE_STEP: two lift it above the slow swaps' 0.5 ms; it then
    # decays (half-life 693 frames) and further misses lift it again: 4 misses in
    # 1,180 frames, allowance 0.59 ms at the end (fake clock, exact; measured).
    # Before, a near miss counted a whole refresh as the frame's cost (55 misses and
    # a full refresh of input -> flip at the median with a 0.25 ms margin).
    assert missed == 4
    assert sorted(latencies)[len(latencies) // 2] <= 0.003 + MARGIN + 3 * ALLOWANCE_STEP + 1e-9
