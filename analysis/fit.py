"""Fit an expressive profile (inc, dec, curve) from logged N and C.

The model (docs/profiles.md) logs, per frame k of a trial, ``C_k = C_{k-1} +
clamp(B(N_k) - C_{k-1}, -dec * s_k, +inc * s_k)`` with ``s_k = dt_k * 6``
(``rate/10 * dt*60``). So:

1. the rate of change ``r_k = (C_k - C_{k-1}) / s_k`` never exceeds ``inc`` nor
   falls below ``-dec``, and sits exactly on the bound on the frames where the
   limit was active: ``inc`` is estimated as the largest ``r_k`` and ``dec`` as the
   largest ``-r_k``. The limit counts as reached when at least three frames sit on
   that value *and* lag the fitted curve (C below B(N) on a rise); otherwise the
   estimate is only a lower bound (``inc_reached = False``);
2. on every other frame the step was not limited, so ``C_k = B(N_k)`` exactly:
   those frames are samples of the curve. Their medians in 64 bins of N are fitted
   by a Bézier curve of the requested degree (least squares, control points in
   [0, 1]^2, x non-decreasing from 0 to 1; see :func:`fit_curve`).
   The curve is identified only for N up to the largest N observed (``n_max``);
3. as a check, C is re-simulated from the logged N with the fitted values and
   compared with the logged C (``rmse_c``, on up to 40 trials spread over the log).

Logs with noise on C (a real renderer's readback, a log written with fewer
decimals) are handled by estimating the noise SD from the data
(:func:`noise_sd`): the bound and the "reached" decision use tolerances of a
few noise SDs instead of the exact-arithmetic ones, and only frames whose rate lies
:data:`BAND_SDS` rate-noise SDs inside both bounds are curve samples (the frames on
a bound scatter to both sides of it; :func:`band_threshold`). A curve is reported only
when N reached 0.2, and flagged when N stayed below 0.95 (``curve_flag``) or when the
noise hides which steps were rate-limited (:func:`no_curve_note`).

The first frame of each trial is never used as a step (C before it is unknown).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from itertools import combinations_with_replacement

import numpy as np
import pandas as pd
from scipy.optimize import lsq_linear, minimize
from scipy.special import comb

from analysis.contract import EMOTIONS
from analysis.segments import Segments

_BINS = 64
_MAX_SAMPLES = 50_000
_CHECK_TRIALS = 40
MIN_N_RANGE = 0.2  # below this largest N the curve is not reported
BAND_SDS = 5.0  # noisy logs: curve samples lie this many rate-noise SDs inside the bounds
_T = np.linspace(0.0, 1.0, 513)


@dataclass(frozen=True)
class EmotionFit:
    """The fitted dynamics of one emotion (see the module docstring)."""

    emotion: str
    inc: float
    inc_reached: bool
    dec: float
    dec_reached: bool
    curve: tuple[tuple[float, float], ...]
    n_max: float
    n_curve_frames: int
    rmse_curve: float
    noise_c: float = 0.0
    curve_note: str = ""  # why there is no curve when it is not the explored range


def _bernstein(t: np.ndarray, degree: int) -> np.ndarray:
    k = np.arange(degree + 1)
    return comb(degree, k) * t[:, None] ** k * (1.0 - t[:, None]) ** (degree - k)


@lru_cache(maxsize=8)
def _basis(degree: int) -> np.ndarray:
    """Bernstein basis on the 513 samples of t (computed once per degree, read-only)."""
    basis = _bernstein(_T, degree)
    basis.flags.writeable = False
    return basis


def curve_on(points: np.ndarray, n: np.ndarray, basis: np.ndarray) -> np.ndarray:
    """``B(n)`` by interpolation on 513 samples of the curve (error below 1e-5)."""
    x = basis @ points[:, 0]
    y = basis @ points[:, 1]
    return np.interp(n, x, y)


def _design(inner: np.ndarray, n: np.ndarray, degree: int) -> np.ndarray:
    """Bernstein basis at the t where x(t) = n, for interior x control points ``inner``."""
    xs = np.concatenate([[0.0], np.sort(np.clip(inner, 0.0, 1.0)), [1.0]])
    t = np.interp(n, _basis(degree) @ xs, _T)
    return _bernstein(t, degree)


def _solve(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Least squares ``a y = b`` by the normal equations (a few bins x 4 columns), falling
    back to ``lstsq`` when they are singular."""
    try:
        return np.linalg.solve(a.T @ a, a.T @ b)
    except np.linalg.LinAlgError:
        return np.linalg.lstsq(a, b, rcond=None)[0]


def _cost(inner: np.ndarray, n: np.ndarray, c: np.ndarray, w: np.ndarray, degree: int) -> float:
    a = _design(inner, n, degree) * w[:, None]
    y = np.clip(_solve(a, c * w), 0.0, 1.0)
    return float(np.sum((a @ y - c * w) ** 2))


def _grid_costs(
    cands: np.ndarray, n: np.ndarray, c: np.ndarray, w: np.ndarray, degree: int
) -> np.ndarray:
    """:func:`_cost` of every candidate row of ``cands`` at once (batched pseudo-inverse)."""
    m = len(cands)
    xs = np.column_stack([np.zeros(m), np.sort(np.clip(cands, 0.0, 1.0), axis=1), np.ones(m)])
    curves = xs @ _basis(degree).T  # (m, 513): x(t)
    t = np.stack([np.interp(n, x, _T) for x in curves])  # (m, bins)
    a = _bernstein(t.ravel(), degree).reshape(m, len(n), degree + 1) * w[None, :, None]
    rhs = c * w
    y = np.clip(np.einsum("mkb,b->mk", np.linalg.pinv(a), rhs), 0.0, 1.0)
    return np.sum((np.einsum("mbk,mk->mb", a, y) - rhs) ** 2, axis=1)


def fit_curve(n: np.ndarray, c: np.ndarray, degree: int = 3) -> tuple[np.ndarray, float]:
    """Least-squares Bézier of ``degree`` through the samples ``C = B(N)``.

    The samples are reduced to medians in 64 bins of N (weighted by the square root
    of their counts). For fixed x control points the curve is linear in the y
    control points, so y is solved by bounded linear least squares
    (``scipy.optimize.lsq_linear``) and only the interior x are searched: a grid,
    then Nelder-Mead from the best grid point (variable projection).

    Returns the control points (degree + 1, 2) and the RMS error on the binned medians.
    """
    if len(n) > _MAX_SAMPLES:  # evenly spaced frames: plenty for 64 bin medians
        keep = np.linspace(0, len(n) - 1, _MAX_SAMPLES).astype(np.int64)
        n, c = n[keep], c[keep]
    edges = np.linspace(0.0, max(float(n.max()), 1e-6), _BINS + 1)
    which = np.clip(np.searchsorted(edges, n, side="right") - 1, 0, _BINS - 1)
    groups = pd.DataFrame({"bin": which, "n": n, "c": c}).groupby("bin")
    med = groups.median()
    w = np.sqrt(groups.size().to_numpy(float))
    w = w / w.max()
    bn, bc = med["n"].to_numpy(), med["c"].to_numpy()
    inner = np.zeros(0)
    if degree > 1:
        grid = np.linspace(0.0, 1.0, 13)
        cands = np.array(list(combinations_with_replacement(grid, degree - 1)))
        inner = cands[int(np.argmin(_grid_costs(cands, bn, bc, w, degree)))]
        res = minimize(
            _cost,
            inner,
            args=(bn, bc, w, degree),
            method="Nelder-Mead",
            options={"xatol": 1e-5, "fatol": 1e-12, "maxiter": 400},
        )
        inner = np.sort(np.clip(res.x, 0.0, 1.0))
    a = _design(inner, bn, degree)
    ys = lsq_linear(a * w[:, None], bc * w, bounds=(0.0, 1.0)).x
    pts = np.column_stack([np.concatenate([[0.0], inner, [1.0]]), ys])
    rmse = float(np.sqrt(np.mean((a @ ys - bc) ** 2)))
    return pts, rmse


def noise_sd(c: np.ndarray, first: np.ndarray) -> float:
    """SD of white noise on the logged C, from the second differences within trials.

    For C smooth at the frame rate plus independent noise of SD s, the second
    difference is dominated by the noise, with SD s * sqrt(6); its median absolute
    value (times 1.4826, the normal consistency factor) is robust to the few kinks
    where a rate limit starts or stops. A clean log (6-decimal rounding only) gives
    about 1e-7.
    """
    if len(c) < 3:
        return 0.0
    d2 = c[2:] - 2.0 * c[1:-1] + c[:-2]
    inside = ~first[1:-1] & ~first[2:]
    if not inside.any():
        return 0.0
    values = np.abs(d2[inside])
    if len(values) > _MAX_SAMPLES * 4:  # evenly spaced: a median of 200,000 is plenty
        values = values[:: len(values) // (_MAX_SAMPLES * 4)]
    return float(1.4826 * np.median(values) / np.sqrt(6.0))


def _rate_bound(r: np.ndarray, rate_noise: float = 0.0) -> tuple[float, np.ndarray, np.ndarray]:
    """The rate limit, the mask of the frames that sit on it, and the mask of the frames
    too close to it to be curve samples.

    Clean logs: the largest rate, frames within 1e-3 relative + 5e-5 of it (both masks).
    When the noise on the rate (``rate_noise``, its SD) is larger than a third of that, the
    largest rate is an extreme of the noise: frames within 4 noise SDs of it sit on the
    bound, the limit is their median, and a frame is a curve sample only when its rate lies
    more than :data:`BAND_SDS` noise SDs below that limit (see :func:`band_threshold`).
    """
    if not np.any(r > 0):
        none = np.zeros(len(r), dtype=bool)
        return np.nan, none, none
    top = float(r.max())
    if not noisy(top, rate_noise):
        on = r >= top - clean_tolerance(top)
        return top, on, on
    on = r >= top - 4.0 * rate_noise
    rate = float(np.median(r[on]))
    return rate, on, r >= band_threshold(rate, top, rate_noise)


def band_threshold(rate: float, top: float, rate_noise: float) -> float:
    """The rate at or above which a step is not taken as a sample of the curve.

    On a noisy log the frames on a bound scatter symmetrically around it (SD
    ``rate_noise``), so those that fall below the "on the bound" threshold (4 SDs under
    the largest rate, i.e. about the bound itself) are still lagging the curve. Steps
    within :data:`BAND_SDS` SDs of the bound are therefore left out of the curve samples:
    a rate-limited step falls below that with probability 3e-7. Clean logs: the threshold
    of the frames on the bound.
    """
    if not noisy(top, rate_noise):
        return top - clean_tolerance(top)
    return rate - BAND_SDS * rate_noise


def clean_tolerance(top: float) -> float:
    """How far below the largest rate ``top`` a step of a clean log still sits on the
    bound: 1e-3 relative + 5e-5 (the log's rounding)."""
    return 1e-3 * top + 5e-5


def noisy(top: float, rate_noise: float) -> bool:
    """Whether the noise on the rate (SD ``rate_noise``) exceeds a third of the clean
    tolerance around the largest rate ``top``."""
    return 3.0 * rate_noise > clean_tolerance(top)


def fit_emotion(
    n: np.ndarray,
    c: np.ndarray,
    dt: np.ndarray,
    first: np.ndarray,
    emotion: str = "",
    degree: int = 3,
) -> EmotionFit:
    """Fit one emotion's inc, dec and curve from its logged N and C.

    Parameters
    ----------
    n, c : numpy.ndarray
        Logged activation and displayed value, 1-D over all frames of all trials.
    dt : numpy.ndarray
        Frame intervals (s).
    first : numpy.ndarray of bool
        True on the first frame of each trial (never used as a step).
    emotion : str
        Name carried into the result.
    degree : int, default 3
        Degree of the fitted Bézier curve.

    Returns
    -------
    EmotionFit

    Notes
    -----
    A bound counts as reached when at least three frames on it lag the fitted curve
    by more than 0.0005 (C below B(N) on a rise, above it on a fall): a steady ramp
    that the face simply follows also has a constant rate, but no lag.
    """
    n, c, dt = (np.asarray(a, dtype=np.float64) for a in (n, c, dt))
    valid = ~first & (dt > 0)
    noise = noise_sd(c, first)
    step = 6.0 * float(np.median(dt[valid])) if valid.any() else 0.1
    rate_noise = noise * np.sqrt(2.0) / step
    r = np.where(valid, np.diff(c, prepend=0.0) / np.where(dt > 0, 6.0 * dt, 1.0), -np.inf)
    inc, up, up_band = _rate_bound(r, rate_noise)
    dec, down, down_band = _rate_bound(np.where(valid, -r, -np.inf), rate_noise)
    free = valid & ~up_band & ~down_band
    n_max = float(n[valid].max()) if valid.any() else float(n.max())
    if free.sum() < 2:
        tops = (float(r.max()), float(np.max(np.where(valid, -r, -np.inf))))
        note = no_curve_note(tops, noise, rate_noise)
        return EmotionFit(emotion, inc, False, dec, False, (), n_max, 0, np.nan, noise, note)
    pts, rmse = fit_curve(n[free], c[free], degree)
    fitted = curve_on(pts, n, _basis(degree))
    lag = max(5e-4, 3.0 * noise)
    inc_ok = int((up & (fitted - c > lag)).sum()) >= 3
    dec_ok = int((down & (c - fitted > lag)).sum()) >= 3
    if not (inc_ok and dec_ok):
        free = valid & ~(up_band & inc_ok) & ~(down_band & dec_ok)
        pts, rmse = fit_curve(n[free], c[free], degree)
    curve = tuple((round(float(x), 4), round(float(y), 4)) for x, y in pts)
    return EmotionFit(emotion, inc, inc_ok, dec, dec_ok, curve, n_max, int(free.sum()), rmse, noise)


def no_curve_note(tops: tuple[float, float], noise: float, rate_noise: float) -> str:
    """Why an emotion with too few curve samples has no curve: the noise, when the rate
    noise is large next to either bound's largest rate (``tops``); else nothing to add."""
    if not any(noisy(t, rate_noise) for t in tops):
        return ""
    return f"not identified: the noise on C (SD {noise:.2g}) hides which steps were rate-limited"


def curve_flag(n_max: float) -> str:
    """What the explored range of N allows: empty when it covered (almost) all of [0, 1]."""
    if n_max < MIN_N_RANGE:
        return f"not identified: N explored only up to {n_max:.3f}"
    if n_max < 0.95:
        return f"identified for N in [0, {n_max:.2f}] only; beyond that it is extrapolated"
    return ""


def simulate_c(
    fits: list[EmotionFit], n: np.ndarray, dt: np.ndarray, c: np.ndarray, seg: Segments
) -> np.ndarray:
    """C re-simulated from logged N with the fitted values, as padded (trials, frames, 8).

    Each trial starts at its logged first C; frames past a trial's end are NaN.
    """
    from analysis.dynamics import padded

    n_pad = padded(n, seg.starts, seg.lengths)
    dt_pad = padded(dt[:, None], seg.starts, seg.lengths)[..., 0]
    basis = _basis(3)
    target = np.stack(
        [
            curve_on(_elevate(np.asarray(f.curve), 3), n_pad[..., i], basis)
            if f.curve
            else n_pad[..., i]
            for i, f in enumerate(fits)
        ],
        axis=-1,
    )
    inc = np.array([f.inc if np.isfinite(f.inc) else 1.0 for f in fits]) * 6.0
    dec = np.array([f.dec if np.isfinite(f.dec) else 1.0 for f in fits]) * 6.0
    out = np.full_like(target, np.nan)
    cur = c[seg.starts].astype(np.float64)
    out[:, 0] = cur
    for k in range(1, target.shape[1]):
        scale = dt_pad[:, k, None]
        cur = cur + np.clip(target[:, k] - cur, -dec * scale, inc * scale)
        out[:, k] = cur
    out[np.arange(target.shape[1])[None, :] >= seg.lengths[:, None]] = np.nan
    return out


def _elevate(points: np.ndarray, degree: int) -> np.ndarray:
    """Raise a control polygon to ``degree`` (same curve; Farin's degree elevation)."""
    pts = points
    while len(pts) - 1 < degree:
        d = len(pts) - 1
        a = np.arange(1, d + 1)[:, None] / (d + 1)
        pts = np.vstack([pts[:1], a * pts[:-1] + (1 - a) * pts[1:], pts[-1:]])
    return pts


def fit_arrays(
    n: np.ndarray, c: np.ndarray, dt: np.ndarray, seg: Segments, degree: int = 3
) -> pd.DataFrame:
    """:func:`fit_profile` on arrays: ``n``, ``c`` (rows, 8) and ``dt`` (rows,) of ``seg``."""
    first = seg.first
    fits = [fit_emotion(n[:, i], c[:, i], dt, first, e, degree) for i, e in enumerate(EMOTIONS)]
    sim = logged = None
    if degree <= 3:  # the check runs on up to _CHECK_TRIALS trials, evenly spread
        from analysis.dynamics import padded
        from analysis.segments import take_rows

        which = np.zeros(len(seg.starts), dtype=bool)
        which[np.linspace(0, len(seg.starts) - 1, _CHECK_TRIALS).astype(int)] = True
        rows, sub = take_rows(seg, which)
        sim = simulate_c(fits, n[rows], dt[rows], c[rows], sub)
        logged = padded(c[rows], sub.starts, sub.lengths)
    return fit_table(fits, sim, logged)


def fit_table(
    fits: list[EmotionFit], sim: np.ndarray | None, logged: np.ndarray | None
) -> pd.DataFrame:
    """One row per emotion fit; ``rmse_c`` from C re-simulated (``sim``) against the logged C
    (both padded (trials, frames, 8), NaN past a trial's end), NaN without them."""
    rows = []
    for i, f in enumerate(fits):
        rmse_c = (
            float(np.sqrt(np.nanmean((sim[..., i] - logged[..., i]) ** 2)))
            if sim is not None and logged is not None
            else np.nan
        )
        flag = f.curve_note or curve_flag(f.n_max)
        shown = "" if f.n_max < MIN_N_RANGE else " ".join(f"({x:g}, {y:g})" for x, y in f.curve)
        rows.append(
            (
                f.emotion,
                f.inc,
                f.inc_reached,
                f.dec,
                f.dec_reached,
                shown,
                f.n_max,
                flag,
                f.n_curve_frames,
                f.rmse_curve,
                rmse_c,
                f.noise_c,
            )
        )
    cols = [
        "emotion",
        "inc",
        "inc_reached",
        "dec",
        "dec_reached",
        "curve",
        "n_max",
        "curve_flag",
        "n_curve_frames",
        "rmse_curve",
        "rmse_c",
        "noise_c",
    ]
    return pd.DataFrame(rows, columns=cols)


def fit_profile(frames: pd.DataFrame, seg: Segments, degree: int = 3) -> pd.DataFrame:
    """Fit all eight emotions on the trials in ``seg`` (frames of one profile).

    Returns
    -------
    pandas.DataFrame
        One row per emotion: ``emotion, inc, inc_reached, dec, dec_reached, curve``
        (control points as text; empty when N never reached 0.2), ``n_max, curve_flag``
        (what the explored range of N allows), ``n_curve_frames, rmse_curve, rmse_c,
        noise_c`` (the SD of the noise on C estimated from the log; see :func:`noise_sd`).
    """
    dt = frames["dt"].to_numpy(np.float64)
    n = frames[[f"n_{e}" for e in EMOTIONS]].to_numpy(np.float32)
    c = frames[[f"c_{e}" for e in EMOTIONS]].to_numpy(np.float32)
    return fit_arrays(n, c, dt, seg, degree)
