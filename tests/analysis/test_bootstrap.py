"""Participant-cluster bootstrap: each resample against a direct computation, and its intervals."""

from __future__ import annotations

import time

import numpy as np
import pandas as pd
import pytest
from statsmodels.stats.inter_rater import cohens_kappa

from analysis.bootstrap import (
    accuracy,
    cluster_intervals,
    hit_rates,
    kappas,
    resample,
    unbiased_hit_rates,
)
from analysis.question import Choice
from analysis.recognition import confusion, unbiased_hit_rate

CHOICE = Choice("q", "profile", ("a", "b"), ("a", "b", "none"), "test")


def _answers(per_participant: list[list[tuple[str, str]]]) -> pd.DataFrame:
    rows = [
        (f"p{i:02d}", prof, ans) for i, trials in enumerate(per_participant) for prof, ans in trials
    ]
    df = pd.DataFrame(rows, columns=["participant", "profile", "answer"])
    df["session"], df["trial"] = "1", np.arange(len(df))
    df["correct"] = df["profile"] == df["answer"]
    return df


def _random_counts(seed: int, people: int = 9) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, 5, size=(people, 2, 3))


def test_resampled_tables_are_the_drawn_participants_summed():
    counts = _random_counts(1)
    boot = resample(counts, resamples=50, seed=7)
    # Redraw the same indices as resample() does (same generator, same call).
    drawn = np.random.default_rng(7).integers(0, 9, size=(50, 9))
    for b in (0, 17, 49):
        assert boot.tables[b].tolist() == counts[drawn[b]].sum(axis=0).tolist()


def test_statistics_per_resample_match_the_pooled_functions():
    counts = _random_counts(2)
    tables = resample(counts, resamples=20, seed=3).tables
    diag = np.array([0, 1])  # rows a, b -> columns a, b; "none" is no row
    for b in range(20):
        df = pd.DataFrame(tables[b], index=["a", "b"], columns=["a", "b", "none"])
        square = df.reindex(index=["a", "b", "none"], fill_value=0).to_numpy(float)
        # Reference: statsmodels' cohens_kappa and analysis.unbiased_hit_rate on the table.
        assert kappas(tables, diag)[b] == pytest.approx(cohens_kappa(square).kappa, abs=1e-12)
        assert unbiased_hit_rates(tables, diag)[b] == pytest.approx(
            unbiased_hit_rate(df)["hu"].to_numpy(), abs=1e-12
        )
        assert hit_rates(tables, diag)[b] == pytest.approx(
            np.diag(tables[b]) / tables[b].sum(axis=1), abs=1e-15
        )
        assert accuracy(tables, diag)[b] == pytest.approx(np.trace(tables[b]) / tables[b].sum())


def test_identical_participants_give_a_point_interval():
    # Every resample of identical participants has the same proportions: 3/4 correct for a,
    # 1/4 for b, so both percentiles equal the pooled value.
    one = [("a", "a")] * 3 + [("a", "b")] + [("b", "b")] + [("b", "a")] * 3
    table, summary = cluster_intervals(_answers([one] * 8), CHOICE)
    assert table["ci_low_participants"].tolist() == pytest.approx([0.75, 0.25], abs=1e-12)
    assert table["ci_high_participants"].tolist() == pytest.approx([0.75, 0.25], abs=1e-12)
    assert summary["kappa"]["se_participants"] == pytest.approx(0.0, abs=1e-12)


def test_clustered_answers_widen_the_interval_well_beyond_wilson():
    # Half the participants always right, half always wrong: pooled 0.5 over 200 trials of a
    # (Wilson [0.43, 0.57]); resampling participants, the share of "always right" ones in a
    # resample of 10 is Binomial(10, 0.5)/10, whose 2.5/97.5 percentiles are 0.2 and 0.8.
    right = [("a", "a")] * 20 + [("b", "b")] * 20
    wrong = [("a", "b")] * 20 + [("b", "a")] * 20
    table, summary = cluster_intervals(_answers([right] * 5 + [wrong] * 5), CHOICE)
    assert table.loc[0, "ci_low_participants"] == pytest.approx(0.2, abs=0.001)
    assert table.loc[0, "ci_high_participants"] == pytest.approx(0.8, abs=0.001)
    assert summary["settings"] == {
        "method": "percentile bootstrap over participants",
        "resamples": 2000,
        "seed": 20260105,
        "participants": 10,
    }


def test_seeded_and_fast():
    rng = np.random.default_rng(5)
    people = [[(p, rng.choice(["a", "b", "none"])) for p in ("a", "b") * 18] for _ in range(100)]
    answers = _answers(people)
    start = time.perf_counter()
    first = cluster_intervals(answers, CHOICE)
    elapsed = time.perf_counter() - start
    assert cluster_intervals(answers, CHOICE)[0].equals(first[0])
    assert elapsed < 1.0  # the brief's budget: well under a second for 100 participants


def test_confusion_of_the_example_is_what_the_bootstrap_starts_from():
    one = [("a", "a"), ("a", "none"), ("b", "a")]
    answers = _answers([one])
    assert confusion(answers, CHOICE).to_numpy().tolist() == [[1, 0, 1], [1, 0, 0]]
