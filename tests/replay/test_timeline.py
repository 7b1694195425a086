"""Resampling recorded flip times onto a fixed video rate."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from experiment.replay.timeline import default_fps, display_interval, video_indices


def test_display_rate_gives_one_video_frame_per_recorded_frame():
    t = 3.0 + np.arange(30) / 60
    assert video_indices(t, 1 / 60, 60).tolist() == list(range(30))


def test_half_rate_takes_every_other_frame():
    t = np.arange(30) / 60
    assert video_indices(t, 1 / 60, 30).tolist() == list(range(0, 30, 2))


def test_a_dropped_frame_is_held():
    # Frame 3 stayed on screen for two intervals (the flip for the next came late).
    t = np.array([0, 1, 2, 3, 5, 6]) / 60
    assert video_indices(t, 1 / 60, 60).tolist() == [0, 1, 2, 3, 3, 4, 5]


def test_single_frame_and_empty():
    assert video_indices(np.array([2.0]), 1 / 60, 60).tolist() == [0]
    assert video_indices(np.array([]), 1 / 60, 60).tolist() == []


def test_interval_and_default_rate():
    t = np.array([0, 1, 2, 4, 5]) / 120
    assert display_interval(t, np.full(5, 0.5)) == 1 / 120
    assert display_interval(np.array([1.0]), np.array([0.01])) == 0.01
    assert display_interval(np.array([1.0]), np.array([np.nan])) == 1 / 60
    assert default_fps(1 / 120, ".mp4") == 120.0
    assert default_fps(1 / 59.94, ".mp4") == 60.0
    assert default_fps(1 / 60, ".gif") == 25.0


@given(st.integers(1, 400), st.sampled_from([24.0, 25.0, 30.0, 60.0, 144.0]))
def test_count_covers_the_trial(count, fps):
    t = 10.0 + np.arange(count) / 60
    idx = video_indices(t, 1 / 60, fps)
    # ceil(count * fps / 60) frames (count/60 s of video), indices non-decreasing
    assert len(idx) == -(-count * int(fps) // 60)
    assert idx[0] == 0 and np.all(np.diff(idx) >= 0) and idx[-1] <= count - 1
