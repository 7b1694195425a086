"""A session folder written by the real runner (``padlab demo --fast-forward``, stopped
after three trials: status aborted), frames.csv cut to the first 60 frames of each trial."""

from __future__ import annotations

from pathlib import Path

import pytest

import analysis

FOLDER = Path(__file__).parent / "data" / "demo" / "sub-demo" / "ses-1"
# cache=False: the tests do not write analysis-cache/ into the source tree.


def test_loads_the_runners_output():
    study = analysis.load(FOLDER, cache=False)
    assert study.sessions["status"].tolist() == ["aborted"]
    # session.json: input.description.kind "simulated", clock "fast-forward", no renderer key.
    assert study.sessions[["input_kind", "simulated", "clock", "renderer"]].values.tolist() == [
        ["simulated", True, "fast-forward", "not recorded"]
    ]
    assert study.sessions["flagged"].tolist() == [True]
    assert study.trials["trial"].tolist() == [1, 2, 3, 4]
    assert study.trials["end_reason"].tolist() == ["time", "time", "time", "aborted"]
    assert len(study.frames) == 4 * 60
    assert [q.id for q in study.questions] == ["profile_choice", "expressivity"]
    assert study.question("expressivity").high == 1.0


def test_recognition_of_the_runners_output_by_hand(tmp_path):
    # trials.csv: high->high, slow->low_expressivity, low->low, positive->(no answer).
    # Answered: 3 trials; rows low, high, slow. Column totals: low 2, high 1, slow 0.
    # Hu_low = 1^2/(1*2) = 0.5, pc_low = (1/3)(2/3); Hu_high = 1, pc_high = (1/3)(1/3);
    # Hu_slow = 0 (answer never given). Accuracy 2/3.
    res = analysis.analyse(
        analysis.load(FOLDER, frame_columns=analysis.ANALYSIS_COLUMNS, cache=False)
    )
    rec = res.tables["recognition"].set_index("profile")
    assert list(rec.index) == ["low_expressivity", "high_expressivity", "slow"]
    assert rec["hu"].tolist() == pytest.approx([0.5, 1.0, 0.0])
    assert rec["pc"].tolist() == pytest.approx([2 / 9, 1 / 9, 0.0])
    assert res.summary["accuracy"] == pytest.approx(2 / 3)
    assert "1 trial(s) without an answer to 'profile_choice' were left out" in res.notes
    assert "Hu is 0 for slow: that answer was never given" in res.notes
    assert len(res.tables["trial_metrics"]) == 4
    written = analysis.write_outputs(res, tmp_path)
    assert (tmp_path / "report.html") in written
