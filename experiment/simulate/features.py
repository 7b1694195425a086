"""What an observer can tell from a trial: the face's movement relative to the gesture.

Three numbers per trial, from the activation ``N`` (what the gesture asks
for) and the displayed values ``C`` (what the face does), both (frames, 8):

- ``expressivity``: log of how far the face goes per unit of gesture, sum C / sum N;
- ``speed``: log of how much the face's changes follow the gesture's, the
  relative total variation of C over that of N (a slow face smooths the
  gesture out, a fast one follows every change);
- ``valence``: which valence it favours, log(C/N on positive emotions) -
  log(C/N on negative emotions).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from experiment.model.pad import EMOTIONS, POSITIVE

if TYPE_CHECKING:
    from experiment.model.step import ExpressiveModel

FEATURES: tuple[str, ...] = ("expressivity", "speed", "valence")
_EPS = 1e-6
_POS = np.array([e in POSITIVE for e in EMOTIONS])
_POS.setflags(write=False)


@dataclass(frozen=True)
class Observation:
    expressivity: float
    speed: float
    valence: float

    def vector(self) -> np.ndarray:
        return np.array([self.expressivity, self.speed, self.valence])


def observe(n: np.ndarray, c: np.ndarray) -> Observation:
    """The three features of a trial (see the module doc)."""
    n = np.asarray(n, dtype=float).reshape(-1, 8)
    c = np.asarray(c, dtype=float).reshape(-1, 8)
    sum_n, sum_c = n.sum() + _EPS, c.sum() + _EPS
    expressivity = np.log(sum_c / sum_n)
    if len(n) > 1:
        var_n = np.abs(np.diff(n, axis=0)).sum() / sum_n
        var_c = np.abs(np.diff(c, axis=0)).sum() / sum_c
        speed = np.log((var_c + _EPS) / (var_n + _EPS))
    else:
        speed = 0.0
    pos = np.log((c[:, _POS].sum() + _EPS) / (n[:, _POS].sum() + _EPS))
    neg = np.log((c[:, ~_POS].sum() + _EPS) / (n[:, ~_POS].sum() + _EPS))
    return Observation(float(expressivity), float(speed), float(pos - neg))


def replay(model: ExpressiveModel, m: np.ndarray, dt: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """N and C that ``model`` (reset first) gives for the PAD points ``m`` and steps ``dt``."""
    model.reset()
    out = np.zeros((3, 8))
    n = np.empty((len(m), 8))
    c = np.empty((len(m), 8))
    point = np.zeros(3)
    for k in range(len(m)):
        point[:] = m[k]
        model.step_into(point, float(dt[k]), out)
        n[k], c[k] = out[0], out[2]
    model.reset()
    return n, c
