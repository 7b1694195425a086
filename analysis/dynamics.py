"""What the face showed: per-trial dynamics metrics from the logged N and C.

Per trial and emotion:

* ``peak_n_<e>``, ``peak_c_<e>``: largest activation N and displayed value C;
* ``gain_<e>``: apex gain, peak C / peak N (NaN when N never exceeded 1e-6);
* ``lag_<e>``: response lag in seconds, the lag ``l`` in [0, ``max_lag``] that
  maximises the cross-correlation ``sum_t (N_t - mean N)(C_{t+l} - mean C)``
  (computed by FFT), times the trial's median ``dt``; NaN when N or C is constant;
* ``attack_<e>``, ``decay_<e>``: the largest observed rise and fall of C per
  frame, in the profile's units (``inc``, ``dec``: the step limit is
  ``rate/10 * dt*60``, so the estimate is ``|dC| / (6 dt)``). They equal the
  profile's ``inc`` / ``dec`` whenever the rate limit was reached in the trial, and
  are lower bounds otherwise. The first frame of a trial is not used.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import pandas as pd
from scipy.fft import irfft, next_fast_len, rfft

from analysis.contract import EMOTIONS
from analysis.segments import Segments

MAX_LAG_S = 3.0
_CHUNK = 64


def _block(frames: pd.DataFrame, prefix: str) -> np.ndarray:
    return frames[[f"{prefix}_{e}" for e in EMOTIONS]].to_numpy(np.float32)


def padded(
    values: np.ndarray, starts: np.ndarray, lengths: np.ndarray, dtype: npt.DTypeLike = np.float64
) -> np.ndarray:
    """(trials, max length, k) copy of the rows of each trial, zero-padded."""
    out = np.zeros((len(starts), int(lengths.max()), values.shape[1]), dtype=dtype)
    for i, (start, length) in enumerate(zip(starts.tolist(), lengths.tolist(), strict=True)):
        out[i, :length] = values[start : start + length]  # one block copy per trial
    return out


def _centred(mat: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """``mat`` (padded, modified in place) minus each trial's mean, zero past its end."""
    mean = (mat.sum(axis=1) / lengths[:, None]).astype(mat.dtype)
    mat -= mean[:, None, :]
    for i, length in enumerate(lengths.tolist()):
        mat[i, length:] = 0
    return mat


def response_lags(
    n: np.ndarray, c: np.ndarray, seg: Segments, dt: np.ndarray, max_lag_s: float = MAX_LAG_S
) -> np.ndarray:
    """Lag (s) of C behind N per trial and emotion, shape (trials, 8)."""
    out = np.full((len(seg.starts), n.shape[1]), np.nan)
    med_dt = np.array(
        [np.median(dt[s : s + k]) for s, k in zip(seg.starts, seg.lengths, strict=True)]
    )
    for lo in range(0, len(seg.starts), _CHUNK):
        sl = slice(lo, lo + _CHUNK)
        starts, lengths = seg.starts[sl], seg.lengths[sl]
        max_lag = np.minimum(np.maximum((max_lag_s / med_dt[sl]).astype(int), 0), lengths - 1)
        a = _centred(padded(n, starts, lengths, np.float32), lengths)
        b = _centred(padded(c, starts, lengths, np.float32), lengths)
        size = next_fast_len(a.shape[1] + int(max_lag.max()) + 1, real=True)  # no wrap-around
        spec = rfft(a, size, axis=1, workers=-1)
        np.conjugate(spec, out=spec)
        spec *= rfft(b, size, axis=1, workers=-1)
        xc = irfft(spec, size, axis=1, workers=-1)[:, : int(max_lag.max()) + 1]
        usable = np.arange(xc.shape[1])[None, :] <= max_lag[:, None]
        xc = np.where(usable[..., None], xc, -np.inf)
        lag = np.argmax(xc, axis=1).astype(float)
        flat = (np.abs(a).max(axis=1) < 1e-9) | (np.abs(b).max(axis=1) < 1e-9)
        out[sl] = np.where(flat, np.nan, lag * med_dt[sl, None])
    return out


def dynamics_metrics(frames: pd.DataFrame, seg: Segments) -> pd.DataFrame:
    """Peaks, apex gain, response lag and attack/decay estimates, one row per trial."""
    return dynamics_from_arrays(
        _block(frames, "n"), _block(frames, "c"), frames["dt"].to_numpy(np.float64), seg
    )


def dynamics_from_arrays(
    n: np.ndarray, c: np.ndarray, dt: np.ndarray, seg: Segments
) -> pd.DataFrame:
    """:func:`dynamics_metrics` on arrays ``n``, ``c`` (rows, 8) and ``dt`` (rows,)."""
    peak_n = np.maximum.reduceat(n, seg.starts, axis=0)
    peak_c = np.maximum.reduceat(c, seg.starts, axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        gain = np.where(peak_n > 1e-6, peak_c / peak_n, np.nan)
        rate = np.diff(c, axis=0, prepend=c[:1]) / (6.0 * dt[:, None]).astype(np.float32)
    rate[seg.first] = 0.0
    rate[~np.isfinite(rate)] = 0.0
    attack = np.maximum.reduceat(rate, seg.starts, axis=0)
    decay = -np.minimum.reduceat(rate, seg.starts, axis=0)
    del rate
    lags = response_lags(n, c, seg, dt)
    cols: dict[str, np.ndarray] = {}
    for name, arr in (
        ("peak_n", peak_n),
        ("peak_c", peak_c),
        ("gain", gain),
        ("lag", lags),
        ("attack", attack),
        ("decay", decay),
    ):
        for i, e in enumerate(EMOTIONS):
            cols[f"{name}_{e}"] = arr[:, i].astype(np.float64)
    return pd.concat([seg.keys.reset_index(drop=True), pd.DataFrame(cols)], axis=1)
