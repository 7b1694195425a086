"""Vectorised evaluation of profile curves ``T = B(N)`` (docs/profiles.md).

The control points ``(x_k, y_k)`` have ``x_0 = 0``, ``x_n = 1`` and ``x``
non-decreasing, so ``x(t)`` is monotone and ``B(N) = y(t*)`` with
``x(t*) = N``. ``t*`` is found by bisection on whole arrays at once (52
halvings reach double precision), which keeps a fit over a million samples fast.
"""

from __future__ import annotations

import numpy as np
from scipy.special import comb


def _bernstein(coef: np.ndarray, t: np.ndarray) -> np.ndarray:
    deg = len(coef) - 1
    k = np.arange(deg + 1)
    basis = comb(deg, k) * t[..., None] ** k * (1.0 - t[..., None]) ** (deg - k)
    return basis @ coef


def bezier_eval(points: np.ndarray, n: np.ndarray) -> np.ndarray:
    """Evaluate ``B(N)`` for the control polygon ``points`` (shape (k, 2)).

    Parameters
    ----------
    points : array_like, shape (k, 2)
        Control points, ``x`` non-decreasing from 0 to 1.
    n : array_like
        Activations; clamped to [0, 1].

    Returns
    -------
    numpy.ndarray
        ``B(N)``, same shape as ``n``.
    """
    pts = np.asarray(points, dtype=np.float64)
    xs, ys = pts[:, 0], pts[:, 1]
    target = np.clip(np.asarray(n, dtype=np.float64), 0.0, 1.0)
    flat = target.ravel()
    lo = np.zeros_like(flat)
    hi = np.ones_like(flat)
    for _ in range(52):
        mid = 0.5 * (lo + hi)
        below = _bernstein(xs, mid) < flat
        lo = np.where(below, mid, lo)
        hi = np.where(below, hi, mid)
    return _bernstein(ys, 0.5 * (lo + hi)).reshape(target.shape)
