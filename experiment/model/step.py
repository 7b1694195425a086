"""The step object: from a PAD point and a frame interval to N, T and C.

``ExpressiveModel(profile).step(m, dt)`` computes, for the eight emotions in
canonical order, the activation ``N`` (Act), the target ``T = B(N)`` through
the profile's curves, and the displayed value ``C`` after the time-based
attack/decay rule. All state lives in the object (``reset()`` clears it); the
arithmetic runs in one compiled kernel so a step costs a few microseconds.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numba
import numpy as np

from experiment.model.curves import evaluate
from experiment.model.dynamics import approach
from experiment.model.pad import Corners, load_corners
from experiment.model.profiles import Profile

# Column layout of the packed parameter table (one row per emotion).
_A, _NORM2, _INC, _DEC, _DEG, _PTS = 0, 3, 4, 5, 6, 7


@dataclass(frozen=True, slots=True)
class StepResult:
    """One step's values, each an (8,) array in canonical emotion order."""

    n: np.ndarray
    target: np.ndarray
    c: np.ndarray


def pack_parameters(profile: Profile, corners: Corners) -> np.ndarray:
    """The (8, 7 + 2(d+1)) table the kernel reads: A, |A|^2, inc, dec, degree, x(t), ys.

    x(t) is stored as power-basis coefficients, y as the control points' ys
    (see :mod:`experiment.model.curves`).
    """
    settings = profile.ordered()
    max_deg = max(s.curve.degree for s in settings)
    table = np.zeros((8, _PTS + 2 * (max_deg + 1)))
    table[:, _A : _A + 3] = corners.vectors
    table[:, _NORM2] = corners.norms2
    for i, s in enumerate(settings):
        deg = s.curve.degree
        table[i, _INC], table[i, _DEC], table[i, _DEG] = s.inc, s.dec, deg
        table[i, _PTS : _PTS + deg + 1] = s.curve.power_x
        table[i, _PTS + max_deg + 1 : _PTS + max_deg + 2 + deg] = s.curve.ys
    return table


@numba.njit(cache=True, nogil=True)
def _step(m: np.ndarray, dt: float, params: np.ndarray, state: np.ndarray) -> None:
    """Advance ``state`` rows (N, T, C) by one step for PAD point ``m``."""
    p = min(max(m[0], -1.0), 1.0)
    a = min(max(m[1], -1.0), 1.0)
    d = min(max(m[2], -1.0), 1.0)
    width = (params.shape[1] - _PTS) // 2
    for i in range(8):
        act = (p * params[i, 0] + a * params[i, 1] + d * params[i, 2]) / params[i, _NORM2]
        act = min(max(act, 0.0), 1.0)
        deg = int(params[i, _DEG])
        ax = params[i, _PTS : _PTS + width]
        ys = params[i, _PTS + width :]
        target = evaluate(ax, ys, deg, act)
        state[0, i] = act
        state[1, i] = target
        state[2, i] = approach(state[2, i], target, params[i, _INC], params[i, _DEC], dt)


class ExpressiveModel:
    """Act + curves + dynamics for one profile; holds only its own C state.

    Parameters
    ----------
    profile : Profile
        The expressive profile (rates and curves per emotion).
    corners : Corners, optional
        The corner table (default ``stimuli/pad_corners.yaml``).
    """

    def __init__(self, profile: Profile, corners: Corners | None = None):
        self.profile = profile
        self.corners = corners if corners is not None else load_corners()
        self._params = pack_parameters(profile, self.corners)
        self._state = np.zeros((3, 8))
        self._m = np.zeros(3)

    def reset(self) -> None:
        """Back to the neutral face: C = 0 (and N = T = 0)."""
        self._state[:] = 0.0

    def continue_from(self, other: ExpressiveModel) -> None:
        """Take over ``other``'s N, T and C (a profile edited live keeps the face it shows)."""
        self._state[:] = other._state

    @property
    def c(self) -> np.ndarray:
        """A copy of the current displayed values C."""
        return self._state[2].copy()

    def step(self, m: Sequence[float] | np.ndarray, dt: float) -> StepResult:
        """Advance by ``dt`` seconds with the stick at PAD point ``m`` (3 numbers)."""
        self._m[0], self._m[1], self._m[2] = m[0], m[1], m[2]
        _step(self._m, float(dt), self._params, self._state)
        out = self._state.copy()
        return StepResult(out[0], out[1], out[2])

    def step_into(self, m: np.ndarray, dt: float, out: np.ndarray) -> None:
        """Like :meth:`step` but writes N, T, C as rows of ``out`` (3, 8): no allocation."""
        _step(m, float(dt), self._params, self._state)
        out[:] = self._state
