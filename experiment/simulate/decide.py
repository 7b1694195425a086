"""Turning an observation into answers: closest option, scale positions, a description.

The observer compares what it saw with what each candidate profile would have
done with the same gesture (the trial's logged PAD points and frame steps,
replayed through each profile), in feature units scaled by the spread of the
candidates, after adding decision noise ``noise`` (in those units).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from experiment.protocol.schema import Question
from experiment.simulate.features import FEATURES, Observation


@dataclass(frozen=True)
class Judgement:
    """The noisy observation and the candidate prototypes it is compared with."""

    seen: np.ndarray  # (3,) features plus noise
    names: tuple[str, ...]  # candidate profiles
    prototypes: np.ndarray  # (k, 3)

    @property
    def spread(self) -> np.ndarray:
        s = self.prototypes.std(axis=0) if len(self.prototypes) > 1 else np.ones(3)
        return np.where(s > 1e-9, s, 1.0)

    def closest(self) -> str:
        """The candidate profile nearest to what was seen."""
        d = (((self.prototypes - self.seen) / self.spread) ** 2).sum(axis=1)
        return self.names[int(np.argmin(d))]

    def fraction(self, feature: str) -> float:
        """Where the seen value of ``feature`` lies between the candidates' extremes (0..1)."""
        j = FEATURES.index(feature)
        lo, hi = self.prototypes[:, j].min(), self.prototypes[:, j].max()
        if hi - lo < 1e-9:
            return 0.5
        return float(np.clip((self.seen[j] - lo) / (hi - lo), 0.0, 1.0))

    def describe(self) -> str:
        """A short free-text answer: the features that stand out."""
        mid = np.median(self.prototypes, axis=0)
        words = (
            ("not very expressive", "very expressive"),
            ("slow", "fast"),
            ("favours negative", "favours positive"),
        )
        return ", ".join(w[int(self.seen[j] > mid[j])] for j, w in enumerate(words))


def judge(
    obs: Observation, prototypes: dict[str, Observation], noise: float, rng: np.random.Generator
) -> Judgement:
    """Add decision noise to ``obs`` and set it against the candidates' ``prototypes``."""
    names = tuple(prototypes)
    protos = np.array([prototypes[n].vector() for n in names]) if names else np.zeros((0, 3))
    j = Judgement(obs.vector(), names, protos)
    seen = obs.vector() + noise * j.spread * rng.standard_normal(3)
    return Judgement(seen, names, protos)


def feature_of(question: Question) -> str | None:
    """The feature a scale question rates: its ``measures:`` (never words of its prompt)."""
    return question.measures if question.measures in FEATURES else None
