"""The simulated participant: features, replay, choosing the closest profile."""

from __future__ import annotations

import numpy as np
import pytest
from support import PROFILES, Models

from experiment.devices.synthetic import SyntheticGesture
from experiment.protocol import Question, Scale
from experiment.simulate.decide import feature_of, judge
from experiment.simulate.features import observe, replay

DT = 1 / 60


def trajectory(seed: int, seconds: float = 6.0) -> np.ndarray:
    g = SyntheticGesture(seed)
    return np.array([g(k * DT) for k in range(int(seconds / DT))])


def test_face_equal_to_gesture_has_zero_features():
    n = np.abs(np.sin(np.linspace(0, 6, 300)))[:, None] * np.ones(8) / 2
    obs = observe(n, n)
    assert (obs.expressivity, obs.speed, obs.valence) == pytest.approx((0, 0, 0), abs=1e-5)


def test_half_as_far_is_log_half_expressivity():
    n = np.abs(np.sin(np.linspace(0, 6, 300)))[:, None] * np.ones(8)
    assert observe(n, n / 2).expressivity == pytest.approx(np.log(0.5), abs=1e-5)


def test_replay_reproduces_the_model():
    models = Models()
    m = trajectory(1)
    dt = np.full(len(m), DT)
    model = models("fast")
    n1, c1 = replay(model, m, dt)
    n2, c2 = replay(model, m, dt)
    assert np.array_equal(c1, c2) and c1.max() > 0.1


def prototypes(m):
    models = Models()
    dt = np.full(len(m), DT)
    return {p: observe(*replay(models(p), m, dt)) for p in PROFILES}


@pytest.mark.parametrize("truth", PROFILES)
def test_without_noise_the_observer_picks_the_true_profile(truth):
    m = trajectory(5)
    protos = prototypes(m)
    j = judge(protos[truth], protos, noise=0.0, rng=np.random.default_rng(0))
    assert j.closest() == truth


def test_the_paper_pairs_are_ordered_on_their_feature():
    protos = prototypes(trajectory(9))
    assert protos["high_expressivity"].expressivity > protos["low_expressivity"].expressivity
    assert protos["fast"].speed > protos["slow"].speed
    assert protos["positive"].valence > protos["negative"].valence


def test_noise_makes_mistakes_at_a_rate_that_grows_with_it():
    m = trajectory(3)
    protos = prototypes(m)
    rng = np.random.default_rng(1)

    def errors(noise):
        return sum(
            judge(protos[t], protos, noise, rng).closest() != t for t in PROFILES for _ in range(40)
        )

    low, high = errors(0.2), errors(2.0)
    assert low < high
    assert high > 40  # of 240 answers


def test_scale_questions_map_to_features_by_measures_not_words():
    def q(qid, prompt, measures=None):
        return Question(qid, "slider", prompt, scale=Scale(0, 1, (), ()), measures=measures)

    assert feature_of(q("e", "Quelle expressivité ?", "expressivity")) == "expressivity"
    assert feature_of(q("s2", "Wie schnell?", "speed")) == "speed"
    assert feature_of(q("v", "¿Agradable?", "valence")) == "valence"
    # English words in the prompt no longer decide anything
    assert feature_of(q("expressivity", "How expressive and fast?")) is None
