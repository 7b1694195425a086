"""Small synthetic studies shared by the analysis tests (written once per test session)."""

from __future__ import annotations

import pytest

from analysis.synthetic import Observer, StudySpec, write_study


def _study(tmp_path_factory, name: str, spec: StudySpec):
    root = tmp_path_factory.mktemp(name)
    write_study(root, spec)
    return root


@pytest.fixture(scope="session")
def frames_study(tmp_path_factory):
    """6 participants x 6 profiles x 2 repeats, 3 s trials with frames, accuracy 0.7."""
    return _study(
        tmp_path_factory,
        "frames",
        StudySpec(
            participants=6, repeats=2, duration=3.0, observer=Observer(accuracy=0.7), seed=11
        ),
    )


@pytest.fixture(scope="session")
def perfect_study(tmp_path_factory):
    return _study(
        tmp_path_factory,
        "perfect",
        StudySpec(participants=5, repeats=3, frames=False, observer=Observer(accuracy=1.0), seed=1),
    )


@pytest.fixture(scope="session")
def random_study(tmp_path_factory):
    return _study(
        tmp_path_factory,
        "random",
        StudySpec(
            participants=20, repeats=10, frames=False, observer=Observer(accuracy=None), seed=2
        ),
    )


@pytest.fixture(scope="session")
def biased_study(tmp_path_factory):
    """Answers 'fast' 60 % of the time, otherwise uniformly at random."""
    return _study(
        tmp_path_factory,
        "biased",
        StudySpec(
            participants=20,
            repeats=10,
            frames=False,
            seed=3,
            observer=Observer(accuracy=None, bias_to="fast", bias=0.6),
        ),
    )
