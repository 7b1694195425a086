"""Edge cases that used to crash or mislead: every one ends in numbers and notes, or exit 2."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
from statsmodels.stats.proportion import proportion_confint

import analysis
from analysis import plots
from analysis.dimensions import dimension_table
from analysis.recognition import hit_table, kappa, wilson
from analysis.synthetic import Observer, StudySpec, write_study
from experiment.cli import main


def test_wilson_upper_limit_is_exactly_one_when_all_correct():
    # statsmodels' own value at 7/7 is 0.9999999999999999, one ulp below the rate 1.0.
    assert proportion_confint(7, 7, method="wilson")[1] < 1.0
    for n in (7, 9, 12):
        assert wilson(n, n)[1] == 1.0
        assert wilson(0, n)[0] == 0.0


def test_hit_rate_figure_with_all_correct_and_all_wrong_cells():
    counts = pd.DataFrame([[7, 0], [0, 0]], index=["a", "b"], columns=["a", "b"])
    counts.loc["b", "a"] = 9  # b: 0/9 correct; a: 7/7 correct
    table = hit_table(counts, 2)
    assert table["ci_high"].tolist()[0] == 1.0 and table["ci_low"].tolist()[1] == 0.0
    fig = plots.hit_rates(table, 2)  # raised "yerr must not contain negative values" before
    assert len(fig.axes) == 1


def test_error_bars_never_negative():
    err = plots.error_bars([1.0, 0.5, 0.2], [0.6, np.nan, 0.2], [0.9999999999999999, 0.7, 0.3])
    assert err.tolist() == [
        [pytest.approx(0.4), 0.0, 0.0],
        [0.0, pytest.approx(0.2), pytest.approx(0.1)],
    ]


def test_kappa_interval_under_perfect_agreement_is_one_one():
    counts = pd.DataFrame(np.diag([5, 4, 6]), index=list("abc"), columns=list("abc"))
    assert kappa(counts) == {"kappa": 1.0, "ci_low": 1.0, "ci_high": 1.0, "se": 0.0}


def test_d_prime_is_nan_with_a_note_when_one_pole_is_never_answered():
    # The case: fast shown 14 times, slow 2 times, every answer "fast": H = 14/14,
    # F = 2/2, no discrimination; the log-linear d' would be z(14.5/15) - z(2.5/3) = 0.87.
    rows = [("p1", "fast", "fast")] * 14 + [("p1", "slow", "fast")] * 2
    answers = pd.DataFrame(rows, columns=["participant", "profile", "answer"])
    table = dimension_table(answers, ("slow", "fast"))
    assert np.isnan(table.loc[0, "d_prime"])
    assert table.loc[0, "note"] == "d' not computed: fast was the only pole answered"
    assert table.loc[0, "n_participants"] == 0


def _study(root, **kw):
    spec = dict(participants=5, repeats=2, frames=False, observer=Observer(accuracy=0.5), seed=4)
    spec.update(kw)
    write_study(root, StudySpec(**spec))
    return root


def test_duplicated_row_is_dropped_with_a_note(tmp_path, capsys):
    root = _study(tmp_path / "study", frames=True, duration=0.5)
    path = sorted(root.rglob("trials.csv"))[0]
    lines = path.read_text().splitlines()
    path.write_text("\n".join([*lines, lines[3]]) + "\n")
    assert main(["analyse", str(root), "--out", str(tmp_path / "out"), "--no-fit"]) == 0
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["n_trials"] == 5 * 6 * 2  # the copy is not counted
    assert any("1 duplicated row(s) dropped" in n for n in summary["notes"])


def test_two_different_rows_of_one_trial_exit_2(tmp_path, capsys):
    root = _study(tmp_path / "study")
    path = sorted(root.rglob("trials.csv"))[0]
    lines = path.read_text().splitlines()
    fields = lines[3].split(",")
    fields[-1] = "9.9"  # same trial number, another response time
    path.write_text("\n".join([*lines, ",".join(fields)]) + "\n")
    assert main(["analyse", str(root), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert f"{path}:{len(lines) + 1}: column 'trial': expected each trial once" in err
    assert "(first on line 4)" in err


def test_text_answers_without_protocol(tmp_path):
    root = _study(tmp_path / "study")
    for path in root.rglob("trials.csv"):
        df = pd.read_csv(path, dtype=str, keep_default_na=False)
        df["comment"], df["comment_rt"] = "it looked fine", "1.5"
        df.to_csv(path, index=False)
    for path in root.rglob("protocol.yaml"):
        path.unlink()
    assert main(["analyse", str(root), "--out", str(tmp_path / "out")]) == 0


def test_perfect_recognition_writes_kappa_one_one(tmp_path):
    root = _study(tmp_path / "study", observer=Observer(accuracy=1.0), repeats=7)
    assert main(["analyse", str(root), "--out", str(tmp_path / "out")]) == 0
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    # Every participant resample is also perfect, so its kappa is 1 as well.
    assert summary["kappa"] == {
        "kappa": 1.0,
        "ci_low": 1.0,
        "ci_high": 1.0,
        "se": 0.0,
        "ci_low_participants": 1.0,
        "ci_high_participants": 1.0,
        "se_participants": 0.0,
    }


def test_rows_without_answers_are_left_out_with_a_note(tmp_path):
    root = _study(tmp_path / "study")
    path = sorted(root.rglob("trials.csv"))[0]
    df = pd.read_csv(path, dtype=str, keep_default_na=False)
    for col in ("perceived", "intensity", "naturalness"):
        df.loc[2, col] = ""
    df.to_csv(path, index=False)
    assert main(["analyse", str(root), "--out", str(tmp_path / "out")]) == 0
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["n_trials"] == 5 * 12 - 1
    assert "1 trial(s) without an answer to 'perceived' were left out" in summary["notes"]


def test_rating_column_with_text_in_one_session_without_protocol(tmp_path):
    # Without protocol.yaml the answer types are inferred per session: "naturalness" is a
    # number in four sessions and text in one. Averaging that failed with a TypeError.
    root = _study(tmp_path / "study")
    for path in root.rglob("protocol.yaml"):
        path.unlink()
    path = sorted(root.rglob("trials.csv"))[-1]
    df = pd.read_csv(path, dtype=str, keep_default_na=False)
    df["naturalness"] = "very"
    df.to_csv(path, index=False)
    assert main(["analyse", str(root), "--out", str(tmp_path / "out")]) == 0
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert (
        "question 'naturalness': numbers in some sessions, text in others (e.g. 'very'); "
        "analysed as text, so no rating statistics"
    ) in summary["notes"]
    ratings = pd.read_csv(tmp_path / "out" / "ratings.csv")
    assert set(ratings["question"]) == {"intensity"}


def test_frame_rows_with_empty_or_nan_values_are_left_out(tmp_path):
    root = _study(tmp_path / "study", frames=True, duration=0.5)
    path = sorted(root.rglob("frames.csv"))[0]
    lines = path.read_text().splitlines()
    fields = lines[10].split(",")
    fields[12] = "nan"  # n_fear
    lines[10] = ",".join(fields)
    fields = lines[20].split(",")
    fields[30] = ""  # c_anger
    lines[20] = ",".join(fields)
    path.write_text("\n".join(lines) + "\n")
    study = analysis.load(root, frame_columns=analysis.ANALYSIS_COLUMNS)
    assert f"{path}: 2 frame row(s) with empty or NaN values left out" in study.notes
    assert not study.frames.isna().any().any()
    assert main(["analyse", str(root), "--out", str(tmp_path / "out")]) == 0
