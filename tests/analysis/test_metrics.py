"""Exploration and dynamics metrics on tiny hand-made logs, and ratings by hand."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from analysis.contract import EMOTIONS, FRAME_COLUMNS
from analysis.dynamics import dynamics_metrics
from analysis.exploration import amplitude_vs_accuracy, gesture_metrics
from analysis.ratings import pole_comparisons, rating_summary
from analysis.segments import segment


def _frames(pad: list[tuple[float, float, float]], trial: int = 1, **emotion_cols) -> pd.DataFrame:
    k = len(pad)
    df = pd.DataFrame(0.0, index=range(k), columns=list(FRAME_COLUMNS))
    df["trial"], df["frame"], df["dt"] = trial, np.arange(k), 1 / 60
    df["time"] = np.arange(1, k + 1) / 60
    df[["pleasure", "arousal", "dominance"]] = np.array(pad, float)
    for name, values in emotion_cols.items():
        df[name] = np.asarray(values, float)
    df.insert(0, "session", "1")
    df.insert(0, "participant", "p")
    return df


def test_path_distance_and_octant_time_by_hand():
    # (0,0,0) -> (0.5,0,0) -> (0.5,0.5,0) -> (0.5,0.5,0.5): path 0.5 + 0.5 + 0.5 = 1.5;
    # distances 0, 0.5, 0.7071, 0.8660: mean 0.5183, max 0.8660.
    # Octants: frame 0 is within 0.1 of the centre; frames 1-3 have P > 0, A <= 0 / > 0,
    # D <= 0 / > 0: (+,-,-) satisfaction, (+,+,-) admiration, (+,+,+) joy; 1/60 s each.
    f, seg = segment(_frames([(0, 0, 0), (0.5, 0, 0), (0.5, 0.5, 0), (0.5, 0.5, 0.5)]))
    row = gesture_metrics(f, seg).iloc[0]
    assert row["path_length"] == pytest.approx(1.5)
    assert row["mean_distance"] == pytest.approx((0 + 0.5 + 0.5**0.5 + 0.75**0.5) / 4)
    assert row["max_distance"] == pytest.approx(0.75**0.5)
    assert row["time_centre"] == pytest.approx(1 / 60)
    for e in ("satisfaction", "admiration", "joy"):
        assert row[f"time_{e}"] == pytest.approx(1 / 60)
    assert row["time_fear"] == 0.0
    assert row["duration"] == pytest.approx(4 / 60)


def test_path_length_does_not_jump_between_trials():
    a = _frames([(0, 0, 0), (0.3, 0, 0)], trial=1)
    b = _frames([(-1, -1, -1), (-1, -1, -1)], trial=2)
    f, seg = segment(pd.concat([a, b], ignore_index=True))
    assert gesture_metrics(f, seg)["path_length"].tolist() == pytest.approx([0.3, 0.0])


def test_peak_gain_attack_decay_by_hand():
    # C of joy: 0, 0.05, 0.10, 0.10, 0.07; dt = 1/60 so 6 dt = 0.1:
    # largest rise 0.05/0.1 = 0.5 (attack), largest fall 0.03/0.1 = 0.3 (decay).
    # Peak N = 0.8, peak C = 0.1 -> apex gain 0.125.
    c = [0, 0.05, 0.10, 0.10, 0.07]
    n = [0, 0.8, 0.8, 0.4, 0.0]
    f, seg = segment(_frames([(0, 0, 0)] * 5, n_joy=n, c_joy=c))
    row = dynamics_metrics(f, seg).iloc[0]
    assert row["peak_n_joy"] == pytest.approx(0.8)
    assert row["peak_c_joy"] == pytest.approx(0.1)
    assert row["gain_joy"] == pytest.approx(0.125)
    assert row["attack_joy"] == pytest.approx(0.5, rel=1e-5)
    assert row["decay_joy"] == pytest.approx(0.3, rel=1e-5)
    assert np.isnan(row["gain_fear"])  # N never rose


def test_response_lag_of_a_delayed_copy():
    # C is N delayed by 12 frames = 0.2 s at 60 Hz.
    rng = np.random.default_rng(0)
    n = np.convolve(rng.random(400), np.ones(15) / 15, mode="same")
    c = np.concatenate([np.zeros(12), n[:-12]])
    f, seg = segment(_frames([(0, 0, 0)] * 400, n_anger=n, c_anger=c))
    row = dynamics_metrics(f, seg).iloc[0]
    assert row["lag_anger"] == pytest.approx(12 / 60)
    assert np.isnan(row["lag_fear"])  # constant N and C: no lag defined


def test_amplitude_bins():
    metrics = pd.DataFrame(
        {
            "mean_distance": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8],
            "correct": [0, 0, 0, 1, 1, 1, 1, 1],
        }
    )
    table = amplitude_vs_accuracy(metrics, bins=2)
    # Halves: {0.1..0.4} has 1 of 4 correct, {0.5..0.8} 4 of 4.
    assert table["n"].tolist() == [4, 4]
    assert table["accuracy"].tolist() == [0.25, 1.0]


def test_ratings_by_hand():
    # Three participants rate slow and fast (two trials each; means in brackets):
    # slow: p1 (1, 1) -> 1, p2 (2, 2) -> 2, p3 (2, 4) -> 3: mean 2, sd 1,
    #   95 % CI 2 -+ t(0.975, 2) * 1/sqrt(3) = 2 -+ 4.302653 * 0.577350 = [-0.484138, 4.484138].
    # fast: 3, 4, 6 -> differences slow - fast = -2, -2, -3.
    rows = []
    for p, slow, fast in (("p1", (1, 1), (3, 3)), ("p2", (2, 2), (4, 4)), ("p3", (2, 4), (6, 6))):
        rows += [(p, "slow", v) for v in slow] + [(p, "fast", v) for v in fast]
    trials = pd.DataFrame(rows, columns=["participant", "profile", "r"])
    summary = rating_summary(trials, ["r"], ("slow", "fast")).set_index("profile")
    assert summary.loc["slow", "mean"] == pytest.approx(2.0)
    assert summary.loc["slow", "ci_low"] == pytest.approx(-0.484138, abs=1e-6)
    assert summary.loc["slow", "ci_high"] == pytest.approx(4.484138, abs=1e-6)
    assert (summary.loc["slow", "n_trials"], summary.loc["slow", "n_participants"]) == (6, 3)
    poles = pole_comparisons(trials, ["r"]).iloc[0]
    # paired t on d = (-2, -2, -3): mean -7/3, sd 0.57735, t = -2.3333/(0.57735/sqrt 3) = -7.0.
    assert (poles["dimension"], poles["n"]) == ("speed", 3)
    assert poles["t"] == pytest.approx(-7.0)


def test_emotion_columns_follow_the_contract_order():
    assert [c[2:] for c in FRAME_COLUMNS if c.startswith("c_")] == list(EMOTIONS)
