"""The real model behind the live face: one profile, or two on the same input.

:class:`LiveRig` steps an :class:`ExpressiveModel` per profile with the same PAD
point and frame interval. When a profile is edited the model is rebuilt and its
displayed values C carry over, so the face does not jump back to neutral on
every drag.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from experiment.model.pad import Corners, load_corners
from experiment.model.profiles import Profile
from experiment.model.step import ExpressiveModel, StepResult


def _rebuilt(old: ExpressiveModel | None, profile: Profile, corners: Corners) -> ExpressiveModel:
    new = ExpressiveModel(profile, corners)
    if old is not None:
        new.continue_from(old)
    return new


class LiveRig:
    """Models for profile A and (optionally) profile B, stepped together."""

    def __init__(
        self, profile: Profile, compare: Profile | None = None, corners: Corners | None = None
    ):
        self.corners = corners if corners is not None else load_corners()
        self.models: list[ExpressiveModel] = [_rebuilt(None, profile, self.corners)]
        if compare is not None:
            self.models.append(_rebuilt(None, compare, self.corners))
        self.last: list[StepResult] = []

    def set_profile(self, slot: int, profile: Profile | None) -> None:
        """Replace profile ``slot`` (0 = A, 1 = B; None removes B), keeping C."""
        if profile is None:
            if slot != 1:
                raise ValueError(f"only profile B (slot 1) can be removed, not slot {slot}")
            del self.models[1:]
            del self.last[1:]
            return
        if slot < len(self.models):
            self.models[slot] = _rebuilt(self.models[slot], profile, self.corners)
        elif slot == len(self.models):
            self.models.append(_rebuilt(None, profile, self.corners))
        else:
            raise IndexError(f"no profile slot {slot}")

    def step(self, m: Sequence[float] | np.ndarray, dt: float) -> list[StepResult]:
        """Advance every model by ``dt`` seconds at PAD point ``m``."""
        self.last = [model.step(m, dt) for model in self.models]
        return self.last

    def c(self, slot: int = 0) -> np.ndarray:
        return self.models[slot].c

    def reset(self) -> None:
        for model in self.models:
            model.reset()
