"""Synthetic studies with a known answer: perfect, random and biased observers."""

from __future__ import annotations

import pytest

import analysis


def test_perfect_observer(perfect_study):
    res = analysis.analyse(perfect_study, fit=False)
    rec = res.tables["recognition"]
    # 5 participants x 3 repeats = 15 presentations per profile, all correct.
    assert rec["n"].tolist() == [15] * 6
    assert rec["hit_rate"].tolist() == [1.0] * 6
    assert rec["hu"].tolist() == [1.0] * 6  # n_ii^2 / (n_i. n_.i) = 15^2 / (15 * 15)
    assert res.summary["kappa"]["kappa"] == pytest.approx(1.0)
    assert res.summary["accuracy"] == 1.0
    # Every answer correct: the mixed model has nothing to fit.
    assert "mixed model skipped: every answer was correct" in " ".join(res.notes)


def test_random_observer_is_at_chance(random_study):
    res = analysis.analyse(random_study, fit=False)
    rec = res.tables["recognition"]
    # 200 presentations per profile at p = 1/6: SD of a hit rate is sqrt(p(1-p)/200) = 0.026,
    # so all six within 0.09 (3.4 SD) of 1/6; seeded, so the check is deterministic.
    assert (rec["hit_rate"] - 1 / 6).abs().max() < 0.09
    assert abs(res.summary["kappa"]["kappa"]) < 0.06
    # Hu is close to its chance value pc, and no Hu test is significant at 0.001.
    assert (rec["hu"] - rec["pc"]).abs().max() < 0.03
    assert (res.tables["hu_tests"]["p"] > 0.001).all()


def test_biased_observer_hu_exposes_what_hit_rates_hide(biased_study):
    res = analysis.analyse(biased_study, fit=False)
    rec = res.tables["recognition"].set_index("profile")
    # P(answer fast | fast shown) = 0.6 + 0.4/6 = 0.667: the raw hit rate looks like
    # strong recognition, far above 1/6 ...
    assert rec.loc["fast", "hit_rate"] > 0.55
    assert rec.loc["fast", "p_binom"] < 1e-20
    # ... but 'fast' is answered for every profile alike, so Hu_fast is at chance:
    # Hu = 0.667^2 / (0.667 * 6 * 0.667) * ... = 0.667/6 = 0.111 = pc = (1/6)(0.667).
    assert rec.loc["fast", "hu"] == pytest.approx(rec.loc["fast", "pc"], abs=0.03)
    assert rec.loc["fast", "hu"] < 0.2 * rec.loc["fast", "hit_rate"]
    hu_fast = res.tables["hu_tests"].set_index("profile").loc["fast"]
    assert hu_fast["p"] > 0.001


def test_profiles_outside_the_paper_skip_the_dimension_analysis(tmp_path):
    from analysis.synthetic import Observer, StudySpec, write_study

    write_study(
        tmp_path,
        StudySpec(
            participants=2,
            repeats=2,
            profiles=("calm", "tense"),
            frames=False,
            observer=Observer(accuracy=1.0),
        ),
    )
    res = analysis.analyse(tmp_path, fit=False)
    assert res.tables["recognition"]["profile"].tolist() == ["calm", "tense"]
    assert res.tables["dimensions"].empty
    assert any("dimension analysis not applicable" in n for n in res.notes)
