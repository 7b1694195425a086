"""The display rule: how the eight activations C become the FAPs the face shows.

The paper's rule is linear, ``b = sum_i C_i F_i`` (``F_i`` the FAP vector of
emotion i's table), which the GPU applies as ``v0 + sum_i C_i E_i``. Blends
of tables that push the same FAP the same way then pile up past anything a
face can do (at the joy corner of a strong profile three smiles add up to a
grimace). The default rule, ``saturate``, keeps every FAP inside its natural
range and stays as cheap on the GPU as the sum:

1. ``b = sum_i C_i F_i`` (as in the paper).
2. Per FAP a soft limit ``l_f = L_f * soft(b_f / L_f)``. The natural range ``L_f`` is,
   per direction, ``HEADROOM`` (1.15) times the largest value any table gives the FAP
   at C = 1: a blend never goes more than 15 % past the most intense posed expression
   that uses the FAP. ``soft`` is the identity up to the knee ``KNEE = 1 / HEADROOM``
   and then rises smoothly (tanh, C1 at the knee) towards 1, so a single emotion at
   any C <= 1 is shown exactly as its table times C.
3. The face is split into three regions that share no FAP: the upper face
   (brows and forehead, FAPs 31-38), the eyes (lids and eyeballs, 19-26) and the
   lower face (cheeks, nose, lips, jaw, chin: every other FAP). Per region one
   factor ``s_r = min_f l_f / b_f`` over the region's FAPs scales every emotion
   alike, ``w_{i,r} = C_i s_r``, so the region keeps the blend's shape and its
   most saturated FAP lands exactly on its limit; every other FAP of the region
   is then inside its range too.

The renderer uploads C and the three factors; the vertex shader scales the sum
of each vertex by its region's factor (a smooth step between the upper and the
lower face at the eye line). ``linear`` gives ``s_r = 1``: the paper's sum.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numba
import numpy as np

from experiment.face.expressions import ExpressionTable
from experiment.vocabulary import EMOTIONS

if TYPE_CHECKING:
    from experiment.face.mesh import FaceMesh

#: The display rules ``blend:`` accepts.
RULES: tuple[str, ...] = ("saturate", "linear")

#: The face regions, in the order of the shader's ``u_region_s``.
REGIONS: tuple[str, ...] = ("upper", "eyes", "lower")

#: The natural range of a FAP over the largest value a table gives it.
HEADROOM = 1.15

#: Below this fraction of its natural range a FAP passes unchanged (every table at C <= 1).
KNEE = 1.0 / HEADROOM

#: The band of rest y (cm above the eye line) over which the upper face hands over to
#: the lower face: brow FAPs move nothing below eye + 0.35 cm, cheek FAPs nothing above
#: eye + 0.2 cm (see ``rig.memberships``).
UPPER_BAND = (0.2, 0.35)


def region_of(fap_id: int) -> str:
    """The blend region of a FAP: ``upper`` (brows), ``eyes`` (lids, eyeballs) or ``lower``."""
    if 31 <= fap_id <= 38:
        return "upper"
    if 19 <= fap_id <= 26:
        return "eyes"
    return "lower"


def soft_limit(x: np.ndarray) -> np.ndarray:
    """``soft`` of the module docstring on |x| (sign kept): identity to KNEE, then to 1."""
    a = np.abs(x)
    over = KNEE + (1.0 - KNEE) * np.tanh((a - KNEE) / (1.0 - KNEE))
    return np.sign(x) * np.where(a <= KNEE, a, over)


@numba.njit(cache=True, nogil=True)
def _region_scales(  # pragma: no cover - numba
    c: np.ndarray,
    table: np.ndarray,
    high: np.ndarray,
    low: np.ndarray,
    region: np.ndarray,
    out: np.ndarray,
) -> None:
    """``s_r = min_f soft(|b_f| / L_f) / (|b_f| / L_f)`` per region, into ``out`` (ones)."""
    n_e, n_f = table.shape
    for f in range(n_f):
        b = 0.0
        for i in range(n_e):
            b += c[i] * table[i, f]
        # |b| over the range of its direction (a positive b always has a positive range:
        # b is a non-negative combination of the tables)
        a = abs(b) / (high[f] if b >= 0.0 else low[f])
        if a <= KNEE or a < 1e-12:
            continue
        ratio = (KNEE + (1.0 - KNEE) * np.tanh((a - KNEE) / (1.0 - KNEE))) / a
        r = region[f]
        if ratio < out[r]:
            out[r] = ratio


@dataclass(frozen=True)
class Blender:
    """The tables as a matrix and the rule that turns C into region factors (read-only)."""

    rule: str
    fap_ids: tuple[int, ...]
    table: np.ndarray  # (8, F): FAP values of each emotion at C = 1
    high: np.ndarray  # (F,) natural range upwards (>= 0)
    low: np.ndarray  # (F,) natural range downwards (>= 0, a magnitude)
    region: np.ndarray  # (F,) index into REGIONS, non-decreasing (columns sorted by region)
    starts: np.ndarray  # (R',) first column of each region that has FAPs
    present: np.ndarray  # (R',) which region each start is
    # high, low with zeros as 1 (set in __post_init__; not compared, not shown)
    _safe: np.ndarray = field(init=False, repr=False, compare=False)

    @property
    def high_safe(self) -> np.ndarray:
        return self._safe[0]

    @property
    def low_safe(self) -> np.ndarray:
        return self._safe[1]

    def __post_init__(self) -> None:
        safe = np.stack([np.where(r > 0.0, r, 1.0) for r in (self.high, self.low)])
        safe.setflags(write=False)
        object.__setattr__(self, "_safe", safe)

    def fap_vector(self, c: np.ndarray) -> np.ndarray:
        """``b = sum_i C_i F_i`` over ``fap_ids`` (the linear blend)."""
        return np.asarray(c, np.float64) @ self.table

    def limits(self, b: np.ndarray) -> np.ndarray:
        """The soft-limited FAP values ``l_f`` for the linear blend ``b``."""
        rng = np.where(b >= 0.0, self.high, self.low)
        safe = np.where(rng > 0.0, rng, 1.0)
        return np.where(rng > 0.0, safe * soft_limit(b / safe), 0.0)

    def scales(self, c: np.ndarray) -> np.ndarray:
        """The region factors ``s_r`` (3,) in REGIONS order for activations C."""
        if self.rule == "linear":
            return np.ones(len(REGIONS))
        out = np.ones(len(REGIONS))
        _region_scales(
            np.asarray(c, np.float64), self.table, self.high_safe, self.low_safe, self.region, out
        )
        return out

    def shown(self, c: np.ndarray) -> dict[int, float]:
        """The FAP values the face shows for C under this rule (FAP id -> value)."""
        b = self.fap_vector(c) * self.scales(c)[self.region]
        return {f: float(v) for f, v in zip(self.fap_ids, b, strict=True) if v != 0.0}


def build_blender(tables: Mapping[str, ExpressionTable], rule: str = "saturate") -> Blender:
    """The :class:`Blender` of eight tables (EMOTIONS order) under ``rule``."""
    if rule not in RULES:
        raise ValueError(f"blend rule must be one of {', '.join(RULES)}, found {rule!r}")
    used = {f for t in tables.values() for f in t.values}
    ids = tuple(sorted(used, key=lambda f: (REGIONS.index(region_of(f)), f)))
    table = np.zeros((len(EMOTIONS), len(ids)))
    for i, emotion in enumerate(EMOTIONS):
        for k, f in enumerate(ids):
            table[i, k] = tables[emotion].values.get(f, 0.0)
    high = HEADROOM * np.maximum(table.max(axis=0, initial=0.0), 0.0)
    low = HEADROOM * np.maximum(-table.min(axis=0, initial=0.0), 0.0)
    region = np.array([REGIONS.index(region_of(f)) for f in ids], dtype=np.intp)
    present, starts = np.unique(region, return_index=True)
    for a in (table, high, low, region, starts, present):
        a.setflags(write=False)
    return Blender(rule, ids, table, high, low, region, starts, present)


def vertex_regions(mesh: FaceMesh) -> np.ndarray:
    """(n, 3) weight of each vertex in each region (rows sum to 1), as the shader computes."""
    from experiment.face.mesh import EYE, LID, TEETH, TONGUE

    n = len(mesh.positions)
    out = np.zeros((n, len(REGIONS)))
    mat = mesh.material
    y = mesh.positions[:, 1].astype(np.float64) - float(mesh.landmarks.eye_left[1])
    lo, hi = UPPER_BAND
    t = np.clip((y - lo) / (hi - lo), 0.0, 1.0)
    up = t * t * (3.0 - 2.0 * t)
    up[np.isin(mat, (TEETH, TONGUE))] = 0.0
    eyes = np.isin(mat, (EYE, LID))
    up[eyes] = 0.0
    out[:, 0] = up
    out[:, 1] = eyes
    out[:, 2] = np.where(eyes, 0.0, 1.0 - up)
    return out
