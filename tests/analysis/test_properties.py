"""Property tests: invariance to order, Hu <= hit rate, kappa <= 1, Wilson contains p."""

from __future__ import annotations

import numpy as np
import pandas as pd
from hypothesis import given, settings
from hypothesis import strategies as st

from analysis.question import Choice
from analysis.recognition import by_participant, confusion, hit_table, kappa

CATS = ("a", "b", "c", "d")
CHOICE = Choice("q", "profile", CATS, CATS, "test")

trial = st.tuples(st.sampled_from(["p1", "p2", "p3"]), st.sampled_from(CATS), st.sampled_from(CATS))


def _frame(rows) -> pd.DataFrame:
    df = pd.DataFrame(rows, columns=["participant", "profile", "answer"])
    df["session"], df["trial"] = "1", np.arange(len(df))
    df["correct"] = df["profile"] == df["answer"]
    return df


@settings(max_examples=60, deadline=None)
@given(st.lists(trial, min_size=4, max_size=80), st.randoms(use_true_random=False))
def test_invariant_to_trial_and_participant_order(rows, rnd):
    df = _frame(rows)
    shuffled = df.iloc[rnd.sample(range(len(df)), len(df))].reset_index(drop=True)
    a = hit_table(confusion(df, CHOICE), 4)
    b = hit_table(confusion(shuffled, CHOICE), 4)
    pd.testing.assert_frame_equal(a, b)
    pa = by_participant(df, CHOICE).reset_index(drop=True)
    pb = by_participant(shuffled, CHOICE).reset_index(drop=True)
    pd.testing.assert_frame_equal(pa, pb)


@settings(max_examples=80, deadline=None)
@given(st.lists(trial, min_size=1, max_size=80))
def test_hu_at_most_hit_rate_kappa_at_most_one_wilson_contains(rows):
    counts = confusion(_frame(rows), CHOICE)
    table = hit_table(counts, 4).dropna(subset=["hit_rate"])
    # Hu = h * (n_ii / n_.i) with n_ii / n_.i <= 1.
    assert (table["hu"] <= table["hit_rate"] + 1e-12).all()
    assert (
        (table["ci_low"] <= table["hit_rate"] + 1e-12)
        & (table["hit_rate"] <= table["ci_high"] + 1e-12)
    ).all()
    assert kappa(counts)["kappa"] <= 1.0 + 1e-12 or np.isnan(kappa(counts)["kappa"])
