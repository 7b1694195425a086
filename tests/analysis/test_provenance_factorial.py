"""Provenance (simulated or real, input, renderer, protocol versions) and factorial designs."""

from __future__ import annotations

import json

import pandas as pd
import pytest

import analysis
from analysis.synthetic import Observer, StudySpec, write_study
from experiment.cli import main


def _real(folder, kind: str = "hid", renderer: str | None = None) -> None:
    """Make a synthetic session look as if a person ran it with ``kind`` input."""
    path = folder / "session.json"
    meta = json.loads(path.read_text())
    meta["input"] = {"device": kind, "description": {"kind": kind, "name": "test stick"}}
    if renderer:
        meta["renderer"] = renderer
    path.write_text(json.dumps(meta))


@pytest.fixture()
def mixed_folder(tmp_path):
    folders = write_study(
        tmp_path / "data",
        StudySpec(participants=6, repeats=2, frames=False, observer=Observer(0.6), seed=8),
    )
    for f in folders[:4]:
        _real(f, "hid", "NVIDIA RTX")
    return tmp_path / "data", folders


def test_simulated_sessions_are_left_out_of_real_data(mixed_folder):
    root, _ = mixed_folder
    study = analysis.load(root, frames=False)
    assert study.sessions["participant"].tolist() == ["001", "002", "003", "004"]
    assert (
        "2 simulated session(s) left out (the folder also holds real ones); "
        "--include-simulated keeps them"
    ) in study.notes
    kept = analysis.load(root, frames=False, include_simulated=True)
    assert len(kept.sessions) == 6
    assert kept.sessions["simulated"].tolist() == [False] * 4 + [True] * 2


def test_summary_and_report_state_how_sessions_were_run(mixed_folder, tmp_path):
    root, _ = mixed_folder
    out = tmp_path / "out"
    assert main(["analyse", str(root), "--out", str(out), "--include-simulated"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    first, last = summary["sessions"][0], summary["sessions"][-1]
    assert (first["input_kind"], first["renderer"], first["simulated"]) == (
        "hid",
        "NVIDIA RTX",
        False,
    )
    assert (last["input_kind"], last["renderer"], last["simulated"]) == (
        "simulated",
        "not recorded",
        True,
    )
    assert len(first["protocol_sha256"]) == 64
    assert summary["simulated_only"] is False
    assert "Sessions: how each was run" in (out / "report.html").read_text()
    assert (
        pd.read_csv(out / "sessions.csv")["input_kind"].tolist() == ["hid"] * 4 + ["simulated"] * 2
    )


def test_a_folder_of_simulated_sessions_only_gets_a_banner(tmp_path, capsys):
    write_study(tmp_path / "demo", StudySpec(participants=5, repeats=1, frames=False, seed=9))
    out = tmp_path / "out"
    assert main(["analyse", str(tmp_path / "demo"), "--out", str(out)]) == 0
    assert capsys.readouterr().out.startswith("SIMULATED DATA")
    assert json.loads((out / "summary.json").read_text())["simulated_only"] is True
    assert "class='banner'>SIMULATED DATA" in (out / "report.html").read_text()


def test_two_versions_of_one_protocol_get_a_note(mixed_folder):
    root, folders = mixed_folder
    path = folders[0] / "session.json"
    meta = json.loads(path.read_text())
    meta["protocol"]["sha256"] = "f" * 64
    path.write_text(json.dumps(meta))
    notes = analysis.load(root, frames=False).notes
    assert any(
        n.startswith("protocol 'synthetic' comes in 2 versions (sha256 ")
        and "ffffffffffff… (1)" in n
        for n in notes
    )


@pytest.fixture(scope="module")
def factorial(tmp_path_factory):
    """2 faces x 3 profiles x 3 repeats, 10 participants; face 'anna' 0.9, 'ben' 0.4 correct."""
    root = tmp_path_factory.mktemp("factorial")
    write_study(
        root,
        StudySpec(
            participants=10,
            repeats=3,
            frames=False,
            seed=12,
            profiles=("slow", "fast", "positive"),
            faces=("anna", "ben"),
            face_accuracy=(0.9, 0.4),
        ),
    )
    return root


def test_face_comes_from_the_protocol_agents(factorial):
    study = analysis.load(factorial, frames=False)
    assert study.attributes == ("face",)
    main_trials = study.trials
    assert sorted(set(main_trials["face"])) == ["anna", "ben"]
    assert (main_trials["agent"].str.split("@").str[1] == main_trials["face"]).all()


def test_recognition_by_face(factorial, tmp_path):
    out = tmp_path / "out"
    assert main(["analyse", str(factorial), "--out", str(out), "--by", "face"]) == 0
    table = pd.read_csv(out / "recognition_by_face.csv")
    assert table[["face", "profile", "n"]].values.tolist() == [
        ["anna", "slow", 30],
        ["anna", "fast", 30],
        ["anna", "positive", 30],
        ["ben", "slow", 30],
        ["ben", "fast", 30],
        ["ben", "positive", 30],
    ]
    # The counts per level add up to the pooled table.
    pooled = pd.read_csv(out / "recognition.csv")
    assert table.groupby("profile", sort=False)["hits"].sum().tolist() == pooled["hits"].tolist()
    summary = json.loads((out / "summary.json").read_text())
    assert summary["by"]["face"]["anna"]["n_trials"] == 90
    # Observers were 0.9 accurate on anna and 0.4 on ben: 90 trials each, so the two
    # accuracies differ by far more than their binomial SDs (0.03 and 0.05).
    assert summary["by"]["face"]["anna"]["accuracy"] > summary["by"]["face"]["ben"]["accuracy"]


def test_mixed_model_takes_face_as_a_fixed_effect(factorial):
    res = analysis.analyse(factorial, by=("face",))
    terms = res.tables["mixed_model"]["term"].tolist()
    assert terms == ["(intercept: slow, anna)", "fast", "positive", "face: ben", "participant SD"]
    ben = res.tables["mixed_model"].set_index("term").loc["face: ben"]
    assert ben["estimate"] < 0 and ben["p"] < 0.001


def test_unknown_attribute_exits_2(factorial, tmp_path, capsys):
    assert main(["analyse", str(factorial), "--out", str(tmp_path / "o"), "--by", "hair"]) == 2
    assert (
        "--by: expected an agent attribute (a trials.csv column or an attribute of the "
        "protocol's agents: face), found 'hair'"
    ) in capsys.readouterr().err
