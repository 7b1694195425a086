"""``padlab analyse``: the files it writes, their columns, the report, and bad input."""

from __future__ import annotations

import base64
import json

import html5lib
import pandas as pd
import pytest

from experiment.cli import main

TABLES = {
    "confusion",
    "confusion_percent",
    "recognition",
    "recognition_by_participant",
    "binomial_by_participant",
    "hu_tests",
    "dimensions",
    "mixed_model",
    "ratings",
    "rating_poles",
    "trial_metrics",
    "exploration_by_profile",
    "amplitude_accuracy",
    "profile_fits",
    "sessions",
}
FIGURES = {"confusion", "hit_rates", "hu", "ratings", "trajectory", "timecourse", "amplitude"}


@pytest.fixture(scope="module")
def analysed(frames_study, tmp_path_factory):
    out = tmp_path_factory.mktemp("out")
    code = main(["analyse", str(frames_study), "--out", str(out)])
    assert code == 0
    return out


def test_writes_exactly_the_listed_files(analysed):
    names = {p.name for p in analysed.iterdir()}
    expected = (
        {f"{t}.csv" for t in TABLES}
        | {f"{f}.png" for f in FIGURES}
        | {"summary.json", "report.html"}
    )
    assert names == expected


def test_required_columns(analysed):
    def cols(name):
        return list(pd.read_csv(analysed / f"{name}.csv").columns)

    assert cols("recognition") == [
        "profile",
        "n",
        "hits",
        "hit_rate",
        "ci_low",
        "ci_high",
        "ci_low_participants",
        "ci_high_participants",
        "p_binom",
        "hu",
        "hu_ci_low_participants",
        "hu_ci_high_participants",
        "pc",
    ]
    assert cols("recognition_by_participant") == [
        "participant",
        "profile",
        "n",
        "hits",
        "hit_rate",
        "hu",
        "pc",
    ]
    assert cols("hu_tests") == ["profile", "mean_asin_hu", "mean_asin_pc", "t", "df", "p"]
    confusion = pd.read_csv(analysed / "confusion.csv")
    assert confusion.columns[0] == "profile"
    # 6 participants x 2 repeats = 12 presentations per profile.
    assert confusion.set_index("profile").sum(axis=1).tolist() == [12] * 6


def test_summary_json(analysed):
    summary = json.loads((analysed / "summary.json").read_text())
    rec = pd.read_csv(analysed / "recognition.csv")
    assert summary["n_trials"] == 72
    assert summary["accuracy"] == pytest.approx(rec["hits"].sum() / rec["n"].sum())
    assert summary["k"] == 6 and summary["question"] == "perceived"
    assert summary["kappa"]["kappa"] <= 1
    assert any(n.startswith("mixed model") for n in summary["notes"])
    mixed = pd.read_csv(analysed / "mixed_model.csv")
    assert list(mixed.columns) == [
        "term",
        "estimate",
        "se",
        "ci_low",
        "ci_high",
        "p",
        "method",
        "probability",
    ]


def test_figures_are_nonempty_pngs(analysed):
    for stem in FIGURES:
        data = (analysed / f"{stem}.png").read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000, stem


def test_report_parses_and_embeds_every_figure(analysed):
    text = (analysed / "report.html").read_text(encoding="utf-8")
    parser = html5lib.HTMLParser(strict=False, namespaceHTMLElements=False)
    doc = parser.parse(text)
    assert not parser.errors
    sources = [img.get("src") for img in doc.iter("img")]
    embedded = {base64.b64decode(s.split(",", 1)[1]) for s in sources}
    assert all(s.startswith("data:image/png;base64,") for s in sources)
    assert embedded == {(analysed / f"{f}.png").read_bytes() for f in FIGURES}
    assert "Methods" in text and "Wagner" in text and "Wilson" in text
    assert len(list(doc.iter("table"))) >= len(TABLES) - 1  # trial_metrics is CSV only


def test_prints_the_recognition_table(frames_study, tmp_path, capsys):
    assert (
        main(
            [
                "analyse",
                str(frames_study),
                "--out",
                str(tmp_path),
                "--no-fit",
                "--question",
                "perceived",
            ]
        )
        == 0
    )
    out = capsys.readouterr().out
    assert "Recognition: question 'perceived', 72 trials, 6 participant(s), k = 6" in out
    assert "high expressivity" in out and "Cohen's kappa" in out


def test_bad_input_exits_2_with_a_message(tmp_path, capsys, frames_study):
    assert main(["analyse", str(tmp_path / "missing"), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "found nothing at this path" in err and "Traceback" not in err
    assert (
        main(
            ["analyse", str(frames_study), "--out", str(tmp_path / "o"), "--question", "intensity"]
        )
        == 2
    )
    assert "expected a choice question, found 'intensity' of type slider" in capsys.readouterr().err
    assert (
        main(["analyse", str(frames_study), "--out", str(tmp_path / "o"), "--question", "nope"])
        == 2
    )
    assert (
        "expected one of the questions (perceived, intensity, naturalness)"
        in capsys.readouterr().err
    )


def test_recognition_report_for_one_session(frames_study):
    import analysis

    folder = next(frames_study.rglob("session.json")).parent
    text = analysis.recognition_report(folder)
    # One participant: 12 trials, the mixed model is skipped and says why. Synthetic
    # sessions are simulated, so the banner comes first.
    first, second = text.splitlines()[:2]
    assert first == "SIMULATED DATA (every session was run by the simulated participant)"
    assert second.startswith("Recognition: question 'perceived', 12 trials, 1 participant(s)")
    assert "mixed model skipped: 1 participant(s), at least 5 needed" in text


def test_unwritable_output_exits_2(frames_study, tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    assert main(["analyse", str(frames_study), "--out", str(blocker), "--no-fit"]) == 2
    err = capsys.readouterr().err
    assert "cannot write the outputs" in err and "Traceback" not in err
