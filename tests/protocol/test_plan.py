"""The plan: a pure, seeded function of (protocol, participant, session)."""

from __future__ import annotations

import hashlib
import random
import subprocess
import sys
from collections import Counter

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from experiment.files.errors import UsageError
from experiment.protocol import load_protocol, make_plan
from experiment.protocol.plan import derive_seed, participant_number, shuffle, spread_shuffle

SIX = "[low_expressivity, high_expressivity, slow, fast, negative, positive]"

STUDY = f"""\
name: study
seed: 2008
blocks:
  - {{name: practice, practice: true, trials: [neutral]}}
  - name: main
    profiles: {SIX}
    repetitions: 3
    order: balanced_latin_square
instructions:
  break: {{every: 6}}
"""

RANDOM = f"""\
name: rnd
seed: 5
blocks:
  - name: main
    profiles: {SIX}
    repetitions: 3
    order: random
    constraints: {{no_immediate_repeat: true}}
"""


def _main_sequence(plan, block="main"):
    return [t.profile for t in plan.trials if t.block == block]


def test_same_inputs_same_plan(write):
    path = write(RANDOM)
    assert make_plan(load_protocol(path), "7", 2) == make_plan(load_protocol(path), "7", 2)


def _sha256_seed(text: bytes) -> int:
    # the rule of docs/protocols.md ("Seed"), as plan.derive_seed states it: the first
    # 32 bits (big-endian) of SHA-256 of "padlab-plan", seed, participant, session, NUL-joined
    return int.from_bytes(hashlib.sha256(text).digest()[:4], "big")


def test_seed_is_sha256_of_protocol_seed_participant_and_session():
    assert derive_seed(2008, "1", 1) == _sha256_seed(b"padlab-plan\x002008\x001\x001")
    assert derive_seed(0, "007", 2) == _sha256_seed(b"padlab-plan\x000\x00007\x002")
    assert derive_seed(2008, "1", 2) != derive_seed(2008, "1", 1)
    assert derive_seed(2008, "01", 1) != derive_seed(2008, "1", 1)


def test_plan_records_the_seed_and_inputs(write):
    plan = make_plan(load_protocol(write(STUDY)), "007", 3)
    assert (plan.protocol, plan.participant, plan.session) == ("study", "007", 3)
    assert plan.seed == derive_seed(2008, "007", 3)


def test_plan_does_not_depend_on_python_hash_randomisation(write):
    path = write(RANDOM)
    code = (
        "import sys; from experiment.protocol import load_protocol, make_plan; "
        f"p = make_plan(load_protocol({str(path)!r}), 'P3', 1); "
        "print([t.agent for t in p.trials])"
    )
    outputs = {
        subprocess.run(
            [sys.executable, "-c", code],
            capture_output=True,
            text=True,
            check=True,
            env={"PYTHONHASHSEED": seed, "PADLAB_HOME": str(path.parents[1] / "home"), "PATH": ""},
        ).stdout
        for seed in ("1", "2")
    }
    assert len(outputs) == 1 and outputs.pop().startswith("['")


def test_random_block_keeps_its_counts_and_constraint(write):
    # RANDOM: six profiles x 3 repetitions, no_immediate_repeat
    for participant in ("1", "2", "3"):
        got = [t.agent for t in make_plan(load_protocol(write(RANDOM)), participant, 1).trials]
        assert Counter(got) == {p: 3 for p in SIX.strip("[]").split(", ")}
        assert all(a != b for a, b in zip(got, got[1:], strict=False))


def test_sessions_change_the_random_order(write):
    p = load_protocol(write(RANDOM))
    orders = {tuple(t.agent for t in make_plan(p, "1", s).trials) for s in range(1, 6)}
    assert len(orders) == 5


def test_random_order_is_a_permutation_without_immediate_repeats(write):
    p = load_protocol(write(RANDOM))
    for participant in map(str, range(1, 30)):
        seq = [t.agent for t in make_plan(p, participant).trials]
        assert Counter(seq) == Counter(list(p.blocks[0].agents) * 3)
        assert all(a != b for a, b in zip(seq, seq[1:], strict=False))


def test_practice_first_then_main(write):
    plan = make_plan(load_protocol(write(STUDY)), "1")
    first = plan.trials[0]
    assert (first.index, first.block, first.block_index, first.practice, first.profile) == (
        1,
        "practice",
        1,
        True,
        "neutral",
    )
    assert [t.index for t in plan.trials] == list(range(1, 20))
    assert all(not t.practice and t.block_index == 2 for t in plan.trials[1:])
    assert [t.trial_in_block for t in plan.trials[1:]] == list(range(1, 19))


def test_latin_row_repeats_for_each_repetition(write):
    plan = make_plan(load_protocol(write(STUDY)), "4")
    seq = _main_sequence(plan)
    assert seq[:6] == seq[6:12] == seq[12:]
    assert [t.repetition for t in plan.trials[1:]] == [1] * 6 + [2] * 6 + [3] * 6


def test_balanced_square_across_a_complete_set_of_participants(write):
    p = load_protocol(write(STUDY))
    rows = [_main_sequence(make_plan(p, str(k)))[:6] for k in range(1, 7)]
    profiles = set(rows[0])
    # each profile once in each position
    assert all({r[pos] for r in rows} == profiles for pos in range(6))
    # each ordered pair of different profiles follows once (first-order carry-over)
    pairs = Counter((r[i], r[i + 1]) for r in rows for i in range(5))
    assert pairs == {(a, b): 1 for a in profiles for b in profiles if a != b}


def test_odd_balanced_square_needs_twice_as_many_participants(write):
    text = STUDY.replace(SIX, "[slow, fast, negative, positive, neutral]").replace(
        "  - {name: practice, practice: true, trials: [neutral]}\n", ""
    )
    p = load_protocol(write(text))
    assert make_plan(p, "1").n_cells == 10
    rows = [_main_sequence(make_plan(p, str(k)))[:5] for k in range(1, 11)]
    assert all(Counter(r[pos] for r in rows) == dict.fromkeys(rows[0], 2) for pos in range(5))
    pairs = Counter((r[i], r[i + 1]) for r in rows for i in range(4))
    assert set(pairs.values()) == {2} and len(pairs) == 20


def test_participant_number_picks_the_row(write):
    p = load_protocol(write(STUDY))
    assert make_plan(p, "007").cell == 1 and make_plan(p, "7").cell == 1
    assert _main_sequence(make_plan(p, "P03")) == _main_sequence(make_plan(p, "3"))
    assert make_plan(p, "3").cell == 3 and make_plan(p, "3").blocks[1].row == 3
    assert make_plan(p, "6").n_cells == 6


def test_cells_cover_every_square_size(write):
    text = (
        STUDY + "  - {name: extra, profiles: [slow, fast, negative, positive], "
        "order: latin_square}\n"
    )
    text = text.replace("instructions:\n  break: {every: 6}\n", "") + "instructions: {}\n"
    p = load_protocol(write(text))
    plan = make_plan(p, "9")
    assert (plan.cell, plan.n_cells) == (9, 12)  # lcm(6, 4) = 12
    assert [(b.row, b.n_rows) for b in plan.blocks] == [(None, None), (3, 6), (1, 4)]


@pytest.mark.parametrize("participant, number", [("1", 1), ("007", 7), ("P12", 12), ("sub-03", 3)])
def test_participant_number(participant, number):
    assert participant_number(participant) == number


@pytest.mark.parametrize(
    "participant, message", [("abc", "has no digits"), ("2024-05", "has 2 groups of digits")]
)
def test_participant_without_one_number_is_refused_for_latin_squares(write, participant, message):
    p = load_protocol(write(STUDY))
    with pytest.raises(UsageError, match=message):
        make_plan(p, participant)


def test_participant_without_digits_is_fine_without_squares(write):
    plan = make_plan(load_protocol(write(RANDOM)), "alice")
    assert plan.cell is None and len(plan.trials) == 18


def test_bad_session_is_refused(write):
    with pytest.raises(UsageError, match="session must be a whole number >= 1, found 0"):
        make_plan(load_protocol(write(RANDOM)), "1", 0)


def test_breaks_count_main_trials_and_skip_the_last(write):
    plan = make_plan(load_protocol(write(STUDY)), "1")
    assert [t.index for t in plan.trials if plan.break_after(t.index)] == [7, 13]


def test_fixed_order_repeats_the_list(write):
    text = "name: f\nblocks:\n  - {name: b, trials: [slow, fast], repetitions: 2}\n"
    plan = make_plan(load_protocol(write(text)), "x")
    assert [(t.agent, t.repetition) for t in plan.trials] == [
        ("slow", 1),
        ("fast", 1),
        ("slow", 2),
        ("fast", 2),
    ]


@settings(max_examples=200, deadline=None)
@given(counts=st.lists(st.integers(1, 5), min_size=1, max_size=6), seed=st.integers(0, 2**32))
def test_spread_shuffle_keeps_items_apart_whenever_possible(counts, seed):
    items = [f"a{i}" for i, c in enumerate(counts) for _ in range(c)]
    if max(counts) > (len(items) + 1) // 2:
        return  # impossible: the loader refuses such a block
    out = spread_shuffle(items, random.Random(seed))
    assert Counter(out) == Counter(items)
    assert all(a != b for a, b in zip(out, out[1:], strict=False))


@given(items=st.lists(st.sampled_from("abcdef"), max_size=12), seed=st.integers(0, 2**32))
def test_shuffle_is_a_permutation(items, seed):
    assert Counter(shuffle(items, random.Random(seed))) == Counter(items)
