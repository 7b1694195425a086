"""Ratings: scale bounds from the protocol, intervals clipped to the scale, labelled axes."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
import yaml

from analysis import plots
from analysis.ratings import rating_summary
from analysis.readers import read_questions
from analysis.synthetic import Observer, StudySpec, write_study
from experiment.cli import main


def test_likert_points_give_the_scale(tmp_path):
    # padlab run writes a Likert question as `points: 7` (experiment/protocol/dump.py).
    path = tmp_path / "protocol.yaml"
    path.write_text(
        yaml.safe_dump(
            {"questions": [{"id": "nat", "type": "likert", "prompt": "How natural?", "points": 7}]}
        )
    )
    (q,) = read_questions(path)
    assert (q.low, q.high, q.prompt) == (1.0, 7.0, "How natural?")


def test_interval_is_clipped_to_the_scale():
    # Participant means 100, 100, 40: mean 80, SD 34.64, t(2) half-width
    # 4.303 * 34.64 / sqrt(3) = 86.06, so the t interval [-6.06, 166.06] is clipped to [0, 100].
    trials = pd.DataFrame(
        {"participant": ["a", "b", "c"], "profile": ["fast"] * 3, "r": [100.0, 100.0, 40.0]}
    )
    row = rating_summary(trials, ["r"], ("fast",), {"r": (0.0, 100.0)}).iloc[0]
    assert row["mean"] == pytest.approx(80.0)
    assert (row["ci_low"], row["ci_high"]) == (0.0, 100.0)
    free = rating_summary(trials, ["r"], ("fast",)).iloc[0]
    assert free["ci_high"] == pytest.approx(80.0 + 86.06, abs=0.01)


def test_axes_show_the_prompt_and_every_likert_point():
    summary = pd.DataFrame(
        {"question": ["nat"], "profile": ["fast"], "mean": [4.0], "ci_low": [3.0], "ci_high": [5.0]}
    )
    means = {"nat": pd.DataFrame({"profile": ["fast"], "mean": [4.0]})}
    fig = plots.ratings_plot(
        summary, means, {"nat": (1.0, 7.0)}, {"nat": "How natural?"}, {"nat": "likert"}
    )
    ax = fig.axes[0]
    assert ax.get_ylabel() == "How natural?"
    assert ax.get_yticks().tolist() == [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]


def test_summary_json_has_the_scales(tmp_path):
    root = tmp_path / "study"
    write_study(
        root, StudySpec(participants=5, repeats=1, frames=False, observer=Observer(0.5), seed=3)
    )
    for path in root.rglob("protocol.yaml"):  # as padlab run writes a Likert question
        data = yaml.safe_load(path.read_text())
        q = data["questions"][2]
        q.pop("min"), q.pop("max")
        q["points"] = 7
        path.write_text(yaml.safe_dump(data, sort_keys=False))
    assert main(["analyse", str(root), "--out", str(tmp_path / "out")]) == 0
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["scales"] == {"intensity": [0.0, 100.0], "naturalness": [1.0, 7.0]}
    ratings = pd.read_csv(tmp_path / "out" / "ratings.csv")
    nat = ratings[ratings["question"] == "naturalness"]
    assert np.all(nat["ci_low"] >= 1.0) and np.all(nat["ci_high"] <= 7.0)
