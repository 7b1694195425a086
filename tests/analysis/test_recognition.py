"""Recognition statistics against values derived by hand (derivations in comments)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from analysis.dimensions import d_prime, dimension_table
from analysis.question import Choice
from analysis.recognition import (
    answer_table,
    by_participant,
    confusion,
    hit_table,
    hu_tests,
    kappa,
    row_percent,
    unbiased_hit_rate,
)

# The worked example used throughout (rows presented, columns answered):
#        a  b  c   | n_i.
#   a  [ 8, 1, 1]  | 10
#   b  [ 2, 6, 2]  | 10
#   c  [ 4, 4, 2]  | 10
#   n_.i 14 11 5   N = 30
COUNTS = pd.DataFrame([[8, 1, 1], [2, 6, 2], [4, 4, 2]], index=list("abc"), columns=list("abc"))
CHOICE = Choice("q", "profile", ("a", "b", "c"), ("a", "b", "c"), "test")


def _answers_from(counts: pd.DataFrame, participant: str = "p1") -> pd.DataFrame:
    rows = [
        (participant, "1", i, r, c)
        for r in counts.index
        for c in counts.columns
        for i in range(int(counts.loc[r, c]))
    ]
    df = pd.DataFrame(rows, columns=["participant", "session", "trial", "profile", "answer"])
    df["trial"] = np.arange(len(df))
    df["correct"] = df["profile"] == df["answer"]
    return df


def test_unbiased_hit_rate_by_hand():
    # Hu_a = 8^2/(10*14) = 64/140; Hu_b = 36/110; Hu_c = 4/50.
    # pc_a = (10/30)(14/30) = 140/900; pc_b = 110/900; pc_c = 50/900.
    hu = unbiased_hit_rate(COUNTS)
    assert hu["hu"].tolist() == pytest.approx([64 / 140, 36 / 110, 4 / 50], abs=1e-12)
    assert hu["pc"].tolist() == pytest.approx([140 / 900, 110 / 900, 50 / 900], abs=1e-12)


def test_hu_is_zero_when_the_answer_is_never_given():
    # Column c is all zeros: n_.c = 0, so Hu_c = 0 (Wagner 1993), not NaN.
    counts = pd.DataFrame([[5, 0, 0], [1, 4, 0], [3, 2, 0]], index=list("abc"), columns=list("abc"))
    hu = unbiased_hit_rate(counts)
    assert hu.loc["c", "hu"] == 0.0
    assert hu.loc["c", "answer_used"] == np.False_


def test_hit_table_wilson_and_binomial_by_hand():
    table = hit_table(COUNTS, k=3, alternative="greater").set_index("profile")
    assert table["hit_rate"].tolist() == [0.8, 0.6, 0.2]
    # Wilson 95 % for 8/10 (z = 1.959964): centre (0.8 + z^2/20) / (1 + z^2/10) = 0.716749,
    # half-width z/(1 + z^2/10) * sqrt(0.8*0.2/10 + z^2/400) = 0.226578 -> [0.4902, 0.9433]
    # (the textbook value, e.g. Newcombe 1998, Table I method 3).
    assert table.loc["a", "ci_low"] == pytest.approx(0.490171, abs=1e-5)
    assert table.loc["a", "ci_high"] == pytest.approx(0.943327, abs=1e-5)
    # P(X >= 8 | n = 10, p = 1/3) = (45*2^2 + 10*2 + 1) / 3^10 = 201/59049.
    assert table.loc["a", "p_binom"] == pytest.approx(201 / 59049, rel=1e-9)


def test_kappa_by_hand():
    # p_o = (8 + 6 + 2)/30 = 16/30; p_e = (10*14 + 10*11 + 10*5)/900 = 1/3;
    # kappa = (16/30 - 1/3) / (1 - 1/3) = 0.3.
    assert kappa(COUNTS)["kappa"] == pytest.approx(0.3, abs=1e-12)


def test_confusion_and_row_percent_from_answers():
    answers = _answers_from(COUNTS)
    counts = confusion(answers, CHOICE)
    assert counts.to_numpy().tolist() == COUNTS.to_numpy().tolist()
    # Row a: 8/10, 1/10, 1/10 -> 80 %, 10 %, 10 %.
    assert row_percent(counts).loc["a"].tolist() == pytest.approx([80.0, 10.0, 10.0])


def test_confusion_keeps_unused_options_as_zero_columns():
    choice = Choice("q", "profile", ("a", "b"), ("a", "b", "dont_know"), "test")
    answers = _answers_from(pd.DataFrame([[3, 1], [0, 4]], index=list("ab"), columns=list("ab")))
    counts = confusion(answers, choice)
    assert list(counts.columns) == ["a", "b", "dont_know"]
    assert counts["dont_know"].tolist() == [0, 0]


def test_hu_tests_arcsine_paired_t_by_hand():
    # Hu = 0.25, 0.5, 1.0 and pc = 0.25 for three participants:
    # asin(sqrt(Hu)) = pi/6, pi/4, pi/2; asin(sqrt(pc)) = pi/6 each.
    # differences 0, pi/12, pi/3: mean 0.436332, sd 0.544979, t = mean / (sd/sqrt 3) = 1.386750.
    per = pd.DataFrame(
        {
            "participant": ["1", "2", "3"],
            "profile": "a",
            "hu": [0.25, 0.5, 1.0],
            "pc": [0.25, 0.25, 0.25],
        }
    )
    row = hu_tests(per, ("a",)).iloc[0]
    assert row["mean_asin_hu"] == pytest.approx((math.pi / 6 + math.pi / 4 + math.pi / 2) / 3)
    assert row["mean_asin_pc"] == pytest.approx(math.pi / 6)
    assert row["t"] == pytest.approx(1.386750, abs=1e-6)
    assert row["df"] == 2


def test_per_participant_hu_uses_each_participants_own_matrix():
    # p1 answers perfectly (Hu = 1 for both); p2 always answers 'a':
    # p2's Hu_a = 2^2/(2*4) = 0.5, Hu_b = 0 (b never answered), pc_a = (2/4)(4/4) = 0.5.
    choice = Choice("q", "profile", ("a", "b"), ("a", "b"), "test")
    p1 = _answers_from(pd.DataFrame([[2, 0], [0, 2]], index=list("ab"), columns=list("ab")), "p1")
    p2 = _answers_from(pd.DataFrame([[2, 0], [2, 0]], index=list("ab"), columns=list("ab")), "p2")
    per = by_participant(pd.concat([p1, p2], ignore_index=True), choice).set_index(
        ["participant", "profile"]
    )
    assert per.loc[("p1", "a"), "hu"] == 1.0
    assert per.loc[("p2", "a"), "hu"] == 0.5
    assert per.loc[("p2", "b"), "hu"] == 0.0
    assert per.loc[("p2", "a"), "pc"] == 0.5


def test_d_prime_log_linear_by_hand():
    # H = (8 + 0.5)/(10 + 1) = 8.5/11, F = 2.5/11 = 1 - H, so d' = z(H) - z(1 - H) = 2 z(8.5/11)
    # = 2 * 0.747859 = 1.495717 (z from a normal table).
    assert d_prime(8, 10, 2, 10) == pytest.approx(1.495717, abs=1e-6)
    # Perfect performance stays finite: H = 10.5/11, F = 0.5/11 -> d' = 2 z(10.5/11) = 3.381.
    assert d_prime(10, 10, 0, 10) == pytest.approx(3.3813, abs=1e-4)


def test_dimension_table_by_hand():
    # slow/fast: fast shown 10 times, answered fast 7, slow 1, other 2;
    # slow shown 10 times, answered slow 6, fast 2, other 2.
    # within = (7 + 1 + 6 + 2)/20 = 0.8; chance = 2/k with k = 3 options.
    # SDT on answered-within trials, fast = signal: hits 7 of 8, false alarms 2 of 8.
    rows = (
        [("fast", "fast")] * 7
        + [("fast", "slow")]
        + [("fast", "other")] * 2
        + [("slow", "slow")] * 6
        + [("slow", "fast")] * 2
        + [("slow", "other")] * 2
    )
    answers = pd.DataFrame(rows, columns=["profile", "answer"])
    answers["participant"] = "p1"
    row = dimension_table(answers, ("slow", "fast", "other")).iloc[0]
    assert (row["dimension"], row["within"], row["n"]) == ("speed", 16, 20)
    assert row["chance"] == pytest.approx(2 / 3)
    assert (row["hits"], row["signal_n"], row["false_alarms"], row["noise_n"]) == (7, 8, 2, 8)
    assert row["d_prime"] == pytest.approx(d_prime(7, 8, 2, 8))


def test_answer_table_leaves_out_missing_answers_with_a_note():
    trials = pd.DataFrame(
        {
            "participant": ["1", "1"],
            "session": ["1", "1"],
            "trial": [1, 2],
            "profile": ["a", "b"],
            "q": pd.Series(["a", None], dtype="str"),
        }
    )
    answers, notes = answer_table(trials, CHOICE)
    assert len(answers) == 1
    assert notes == ["1 trial(s) without an answer to 'q' were left out"]
