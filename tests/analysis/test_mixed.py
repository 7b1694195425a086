"""The mixed-effects logistic regression: skipped when too small, sensible when fitted."""

from __future__ import annotations

import pandas as pd
import pytest

import analysis
from analysis.mixed import mixed_model


def test_skipped_below_five_participants():
    answers = pd.DataFrame({"participant": ["1", "2", "3", "4"] * 4, "profile": ["a", "b"] * 8,
                            "correct": [True, False, False, True] * 4})
    table, note = mixed_model(answers, ("a", "b"))
    assert table is None
    assert note == "mixed model skipped: 4 participant(s), at least 5 needed"


def test_fitted_probabilities_track_hit_rates(random_study):
    res = analysis.analyse(random_study, fit=False)
    table = res.tables["mixed_model"]
    assert table["term"].tolist()[0] == "(intercept: low_expressivity)"
    assert table["term"].tolist()[-1] == "participant SD"
    rec = res.tables["recognition"]
    # With no participant differences the typical-participant probability is close to the
    # pooled hit rate (shrinkage aside): within 0.03 for 200 trials per profile.
    assert table["probability"].iloc[:6].to_numpy() == pytest.approx(
        rec["hit_rate"].to_numpy(), abs=0.03)
