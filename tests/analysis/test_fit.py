"""Fitting a profile from simulated logs recovers the profile that produced them."""

from __future__ import annotations

import re

import numpy as np
import pandas as pd
import pytest

from analysis.bezier import bezier_eval
from analysis.contract import EMOTIONS, FRAME_COLUMNS
from analysis.fit import fit_profile
from analysis.segments import segment
from analysis.synthetic import Dynamics, simulate_dynamics

CURVES = (
    ((0.0, 0.0), (0.6, 0.0), (0.8, 0.1), (1.0, 1.0)),  # late, like 'negative'
    ((0.0, 0.0), (0.15, 0.9), (1.0, 1.0)),  # early, like 'high_expressivity'
    ((0.0, 0.0), (0.5, 0.3), (1.0, 0.4)),  # capped, like 'low_expressivity'
    ((0.0, 0.0), (1.0, 1.0)),
)  # linear
TRUE = Dynamics(
    "test",
    inc=(0.05, 0.3, 0.2, 0.03, 0.1, 0.3, 0.08, 0.5),
    dec=(0.3, 0.1, 0.05, 0.03, 0.2, 0.15, 0.4, 0.06),
    curves=CURVES * 2,
)


def _sweeps(n_trials: int, n_frames: int, rng) -> np.ndarray:
    """Activations that visit the whole [0, 1] range: slow ramps, holds and jumps."""
    t = np.arange(n_frames) / 60.0
    out = np.empty((n_trials, n_frames, 8))
    for i in range(n_trials):
        for e in range(8):
            period = rng.uniform(2.0, 6.0)
            wave = 0.5 - 0.5 * np.cos(2 * np.pi * t / period + rng.uniform(0, 6.3))
            steps = np.repeat(rng.uniform(0, 1, n_frames // 90 + 1), 90)[:n_frames]
            out[i, :, e] = np.where(t < t[-1] / 2, wave, steps)
    return np.clip(out, 0, 1)


def _log(n: np.ndarray, dt: np.ndarray, dyn: Dynamics) -> pd.DataFrame:
    target, c = simulate_dynamics(dyn, n, dt)
    trials, frames = n.shape[:2]
    cols = {
        "participant": "p",
        "session": "1",
        "trial": np.repeat(np.arange(trials), frames),
        "frame": np.tile(np.arange(frames), trials),
        "time": np.cumsum(dt).ravel(),
        "dt": dt.ravel(),
        "input_time": 0.0,
        "x": 0.0,
        "y": 0.0,
        "z": 0.0,
        "buttons": 0,
        "pleasure": 0.0,
        "arousal": 0.0,
        "dominance": 0.0,
    }
    for group, arr in (("n", n), ("target", target), ("c", c)):
        for i, e in enumerate(EMOTIONS):
            cols[f"{group}_{e}"] = np.round(arr[..., i].ravel(), 6)  # as written to the CSV
    df = pd.DataFrame(cols)
    assert list(df.columns[2:]) == list(FRAME_COLUMNS)
    return df


@pytest.mark.parametrize("drop_rate", [0.0, 0.05])
def test_fit_recovers_rates_and_curves(drop_rate):
    rng = np.random.default_rng(5)
    n = _sweeps(6, 1800, rng)
    dt = np.where(rng.random(n.shape[:2]) < drop_rate, 2.0, 1.0) / 60.0  # dropped frames
    frames, seg = segment(_log(n, dt, TRUE))
    fit = fit_profile(frames, seg).set_index("emotion")
    # Every rate limit is reached many times in 3 minutes of sweeps: exact up to the
    # 6-decimal rounding of the log (|dC| error <= 1e-6 over steps of >= 0.003).
    assert fit["inc"].to_numpy() == pytest.approx(TRUE.inc, rel=2e-3)
    assert fit["dec"].to_numpy() == pytest.approx(TRUE.dec, rel=2e-3)
    assert fit["inc_reached"].all() and fit["dec_reached"].all()
    grid = np.linspace(0, 1, 201)
    for i, e in enumerate(EMOTIONS):
        pts = np.array(
            [[float(v) for v in p.strip("()").split(",")] for p in fit.loc[e, "curve"].split(") (")]
        )
        err = np.abs(bezier_eval(pts, grid) - bezier_eval(np.array(CURVES[i % 4]), grid))
        assert err.max() < 0.01, (e, err.max())
        assert fit.loc[e, "rmse_c"] < 1e-3


def test_fit_flags_a_rate_that_was_never_reached():
    # N rises by at most 1/600 per frame and the curve is linear, so the target moves
    # slower than inc = 1.0 allows (step 0.1): the estimate is the largest observed rate,
    # dC/(6 dt) = (1/600)/(0.1) = 0.01667, flagged as not reached.
    n = np.tile(np.clip(np.arange(900) / 600.0, 0, 1)[None, :, None], (1, 1, 8))
    dyn = Dynamics("fast", (1.0,) * 8, (1.0,) * 8, (((0.0, 0.0), (1.0, 1.0)),) * 8)
    frames, seg = segment(_log(n, np.full(n.shape[:2], 1 / 60), dyn))
    fit = fit_profile(frames, seg)
    assert fit["inc"].to_numpy() == pytest.approx(1 / 60, rel=1e-3)
    assert not fit["inc_reached"].any()


def test_fit_on_a_log_from_the_runtime_model():
    """The fit inverts experiment.model.step (the code that runs sessions), not our simulator."""
    model_mod = pytest.importorskip("experiment.model.step")
    from experiment.model.profiles import load_profile

    profile = load_profile("negative")
    model = model_mod.ExpressiveModel(profile)
    rng = np.random.default_rng(9)
    corners = np.array(
        [
            [-1, 1, -1],
            [-1, -1, -1],
            [-1, 1, 1],
            [-1, -1, 1],
            [1, 1, 1],
            [1, -1, 1],
            [1, -1, -1],
            [1, 1, -1],
        ],
        float,
    )
    rows = []
    for trial in range(4):
        model.reset()
        for k in range(1800):
            if k % 120 == 0:
                goal = corners[rng.integers(8)] * rng.uniform(0.2, 1.0)
            res = model.step(goal, 1 / 60)
            rows.append((trial, k, res.n.copy(), res.target.copy(), res.c.copy()))
    n = np.array([r[2] for r in rows]).reshape(4, 1800, 8)
    c = np.array([r[4] for r in rows]).reshape(4, 1800, 8)
    df = _log(n, np.full((4, 1800), 1 / 60), TRUE)
    for i, e in enumerate(EMOTIONS):
        df[f"c_{e}"] = np.round(c[..., i].ravel(), 6)
    frames, seg = segment(df)
    fit = fit_profile(frames, seg).set_index("emotion")
    truth = profile.ordered()
    # Jumps between corners saturate the rate limits: inc and dec are recovered.
    assert fit["inc"].to_numpy() == pytest.approx([t.inc for t in truth], rel=2e-3)
    assert fit["dec"].to_numpy() == pytest.approx([t.dec for t in truth], rel=2e-3)


def test_fit_with_noise_on_c_keeps_the_bounds():
    # The case: noise of SD 1e-4 on the logged C. The noise SD is estimated from the
    # log (second differences), the bounds are found within a few noise SDs, and the rates
    # stay within 3 % of the truth (issue #12 measured +18 % to +2,200 % before).
    rng = np.random.default_rng(5)
    n = _sweeps(6, 1800, rng)
    df = _log(n, np.full(n.shape[:2], 1 / 60), TRUE)
    for e in EMOTIONS:
        df[f"c_{e}"] = df[f"c_{e}"] + rng.normal(0, 1e-4, len(df))
    frames, seg = segment(df)
    fit = fit_profile(frames, seg).set_index("emotion")
    # The estimate also picks up the signal's own curvature (fast curves), so it can only
    # err upwards: between the true 1e-4 (less 10 % sampling error) and 1.3e-4.
    assert np.all((fit["noise_c"] > 0.9e-4) & (fit["noise_c"] < 1.3e-4))
    assert fit["inc"].to_numpy() == pytest.approx(TRUE.inc, rel=0.03)
    assert fit["dec"].to_numpy() == pytest.approx(TRUE.dec, rel=0.03)
    assert fit["inc_reached"].all() and fit["dec_reached"].all()


def _curve_errors(fit: pd.DataFrame) -> np.ndarray:
    """Per emotion, the largest |fitted - true curve| over the explored range [0, n_max]."""
    out = []
    for i, e in enumerate(EMOTIONS):
        pts = np.array(
            [[float(v) for v in p.strip("()").split(",")] for p in fit.loc[e, "curve"].split(") (")]
        )
        grid = np.linspace(0, fit.loc[e, "n_max"], 201)
        out.append(
            np.abs(bezier_eval(pts, grid) - bezier_eval(np.array(CURVES[i % 4]), grid)).max()
        )
    return np.array(out)


def test_fit_with_noise_on_c_recovers_the_curves():
    # Issue #12: with noise of SD 1e-4 on C the rates were right but the curves of five
    # emotions missed the truth by 0.12 to 0.54: the rate-limited steps whose noise put
    # them below the "on the bound" threshold were taken as samples of the curve. Each bin
    # median of the curve samples has an SE of 1.25 sd / sqrt(count) (sd for a bin of one
    # frame) and the control points are written with 4 decimals (at most 2.5e-4 on the
    # steepest curve, slope 4.5), so the curves must lie within 10 sd + 2.5e-4 of the
    # truth (measured after the fix: 9e-5 to 8e-4 on this log, 8e-4 for fear).
    sd = 1e-4
    rng = np.random.default_rng(5)
    n = _sweeps(6, 1800, rng)
    df = _log(n, np.full(n.shape[:2], 1 / 60), TRUE)
    for e in EMOTIONS:
        df[f"c_{e}"] = df[f"c_{e}"] + rng.normal(0, sd, len(df))
    frames, seg = segment(df)
    fit = fit_profile(frames, seg).set_index("emotion")
    assert fit["curve_flag"].tolist() == [""] * 8
    errors = _curve_errors(fit)
    assert np.all(errors < 10 * sd + 2.5e-4), dict(zip(EMOTIONS, errors.round(5), strict=True))


def test_a_curve_hidden_by_the_noise_is_not_reported():
    # Noise of SD 1e-2 on C: the rate noise (1e-2 * sqrt(2) / 0.1 = 0.14) is larger than
    # every bound, so no step is clearly off the bounds: no curve, and the flag says why.
    rng = np.random.default_rng(5)
    n = _sweeps(2, 1800, rng)
    df = _log(n, np.full(n.shape[:2], 1 / 60), TRUE)
    for e in EMOTIONS:
        df[f"c_{e}"] = df[f"c_{e}"] + rng.normal(0, 1e-2, len(df))
    frames, seg = segment(df)
    fit = fit_profile(frames, seg)
    assert fit["curve"].tolist() == [""] * 8
    # the estimated SD is printed with 2 digits: 0.0097 to 0.01 on this log
    assert all(
        re.fullmatch(
            r"not identified: the noise on C \(SD 0\.0(1|09\d)\) hides which steps "
            r"were rate-limited",
            f,
        )
        for f in fit["curve_flag"]
    ), fit["curve_flag"].tolist()


def test_curve_is_not_reported_beyond_the_explored_range():
    # N never exceeds 0.003: no curve, a flag that says why.
    n = np.tile((0.003 * np.sin(np.arange(600) / 30.0) ** 2)[None, :, None], (1, 1, 8))
    frames, seg = segment(_log(n, np.full(n.shape[:2], 1 / 60), TRUE))
    fit = fit_profile(frames, seg)
    assert fit["curve"].tolist() == [""] * 8
    assert fit["curve_flag"].tolist() == ["not identified: N explored only up to 0.003"] * 8
