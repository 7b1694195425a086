"""The agent-life schedule (issue #10, deliverable 5): seeded, in range, timing-free."""

from __future__ import annotations

import math

import numpy as np
import pytest

from experiment.life import AgentLife, LifeSettings, life_seed
from experiment.life.schedule import CLOSE_FRACTION, SACCADE_BASE, SACCADE_SLOPE

ON = LifeSettings(enabled=True)


def states(life: AgentLife, times) -> np.ndarray:
    out = np.zeros((len(times), 4))
    for i, t in enumerate(times):
        life.at_into(float(t), out[i])
    return out


def test_the_same_seed_and_trial_give_the_same_life_and_another_trial_another():
    t = np.arange(0.0, 20.0, 1 / 60)
    a, b = states(AgentLife(ON, 42, 3), t), states(AgentLife(ON, 42, 3), t)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, states(AgentLife(ON, 42, 4), t))
    assert not np.array_equal(a, states(AgentLife(ON, 43, 3), t))
    assert life_seed(42, 3) == AgentLife(ON, 42, 3).seed != life_seed(42, 4)


def test_the_value_at_t_does_not_depend_on_the_frame_times_asked_before():
    # 60 Hz, 144 Hz, and a jump straight to each time on a fresh schedule
    t = np.arange(0.0, 40.0, 1 / 60)
    fast = AgentLife(ON, 7, 1)
    states(fast, np.arange(0.0, 40.0, 1 / 144))
    direct = np.array([states(AgentLife(ON, 7, 1), [x])[0] for x in t[::97]])
    assert np.array_equal(states(AgentLife(ON, 7, 1), t)[::97], direct)
    assert np.array_equal(states(fast, t[::97]), direct)


def test_blink_intervals_and_durations_stay_in_their_ranges():
    life = AgentLife(LifeSettings(enabled=True, blink_interval=(2.0, 6.0)), 1, 1)
    onsets, durations = life.blinks(8000.0)
    gaps = np.diff(onsets)
    assert 0.5 <= onsets[0] <= 6.0  # the first blink: within [0.25 x 2, 6] s
    assert gaps.min() >= 2.0 and gaps.max() <= 6.0
    # uniform on [2, 6]: mean 4 s, sd 4/sqrt(12) = 1.155 s; ~2000 gaps -> se 0.026 s
    assert gaps.mean() == pytest.approx(4.0, abs=0.1)
    assert gaps.std() == pytest.approx(4 / math.sqrt(12), abs=0.1)
    # each blink lasts 150 ms x [0.9, 1.1]
    assert durations.min() >= 0.135 - 1e-12 and durations.max() <= 0.165 + 1e-12


def test_a_blink_closes_fast_then_opens_more_slowly():
    life = AgentLife(ON, 5, 2)
    onsets, durations = life.blinks(10.0)
    t0, d = float(onsets[0]), float(durations[0])
    assert life.blink_at(t0 - 1e-3) == 0.0
    assert life.blink_at(t0 + CLOSE_FRACTION * d) == 1.0  # fully closed at 40 %
    assert life.blink_at(t0 + d + 1e-6) == 0.0
    assert 0.054 <= CLOSE_FRACTION * d <= 0.066  # 60 ms x [0.9, 1.1] closing
    # half-closed going down after 20 % of the blink, half-open coming up at 70 %
    assert life.blink_at(t0 + 0.2 * d) == pytest.approx(0.5, abs=1e-9)
    assert life.blink_at(t0 + 0.7 * d) == pytest.approx(0.5, abs=1e-9)
    amounts = [life.blink_at(float(t)) for t in np.linspace(0.0, 10.0, 20001)]
    assert min(amounts) == 0.0 and max(amounts) <= 1.0


def test_gaze_fixations_saccades_and_amplitudes_stay_in_their_ranges():
    s = LifeSettings(enabled=True, gaze_amplitude=3.0, fixation=(0.5, 3.0))
    starts, targets, saccades = AgentLife(s, 9, 1).fixations(4000.0)
    holds = np.diff(starts) - saccades[:-1]  # from a saccade's end to the next's start
    assert holds.min() >= 0.5 - 1e-9 and holds.max() <= 3.0 + 1e-9
    assert np.all(np.abs(targets[:, 0]) <= 3.0) and np.all(np.abs(targets[:, 1]) <= 1.8)
    assert np.hypot(targets[:, 0], targets[:, 1] / 0.6).max() <= 3.0 + 1e-9
    amplitude = np.linalg.norm(np.diff(targets, axis=0), axis=1)
    assert np.allclose(saccades[1:], SACCADE_BASE + SACCADE_SLOPE * amplitude, atol=1e-12)
    assert saccades[1:].max() <= 0.021 + 0.0022 * 6.0  # at most 34 ms: a fast movement


def test_the_gaze_holds_during_a_fixation_and_moves_during_a_saccade():
    life = AgentLife(ON, 11, 1)
    starts, targets, saccades = life.fixations(10.0)
    k = 2
    assert life.gaze_at(float(starts[k]) - 1e-6) == tuple(targets[k - 1])
    assert life.gaze_at(float(starts[k] + saccades[k])) == tuple(targets[k])
    mid = life.gaze_at(float(starts[k] + saccades[k] / 2))
    assert mid == pytest.approx(tuple((targets[k - 1] + targets[k]) / 2), abs=1e-9)
    assert life.gaze_at(0.0) == (0.0, 0.0)  # a trial starts looking at the participant


def test_breathing_is_a_slow_small_sine():
    life = AgentLife(LifeSettings(enabled=True, breathing_rate=0.25, breathing_amplitude=0.3), 3, 1)
    t = np.linspace(0.0, 8.0, 801)
    pitch = np.array([life.head_pitch_at(float(x)) for x in t])
    assert np.abs(pitch).max() <= 0.3 and np.abs(pitch).max() >= 0.299  # 8 s = 2 breaths
    assert np.allclose(pitch[:401], pitch[400:], atol=1e-12)  # period 4 s = 1 / 0.25 Hz


def test_each_part_can_be_switched_off():
    t = np.arange(0.0, 30.0, 1 / 60)
    off = LifeSettings(enabled=True, blink=False, gaze=False, breathing=False)
    assert not states(AgentLife(off, 1, 1), t).any()
    only_blink = states(AgentLife(LifeSettings(enabled=True, gaze=False, breathing=False), 1, 1), t)
    assert only_blink[:, 0].max() > 0.9 and not only_blink[:, 1:].any()
