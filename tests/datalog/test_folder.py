"""Session folder layout, labels, never overwriting, session.json replacement."""

from __future__ import annotations

import json
import re

import pytest

from experiment.datalog.folder import create_session_folder, session_dir
from experiment.datalog.sessionfile import read_session, utc_now, write_json_atomic
from experiment.files.errors import UsageError


def test_session_dir_follows_the_contract(tmp_path):
    assert session_dir(tmp_path, "demo", "007", 2) == tmp_path / "demo" / "sub-007" / "ses-2"


@pytest.mark.parametrize("bad", ["", "../x", "a b", "x/y", "-x"])
def test_bad_participant_labels_are_refused(tmp_path, bad):
    with pytest.raises(UsageError, match="cannot be used in a folder name"):
        session_dir(tmp_path, "demo", bad, 1)


def test_folder_has_headers_protocol_and_profiles(tmp_path):
    prof = tmp_path / "fast.yaml"
    prof.write_text("name: fast\n")
    paths = create_session_folder(tmp_path / "s", "name: p\n", {"fast": prof}, ["q1", "q2"])
    assert paths.protocol_yaml.read_text() == "name: p\n"
    assert (paths.profiles / "fast.yaml").read_text() == "name: fast\n"
    assert paths.trials_csv.read_text().strip().split(",")[-4:] == ["q1", "q1_rt", "q2", "q2_rt"]
    assert paths.frames_csv.read_text().startswith("trial,frame,time,dt,input_time,x,y,z,buttons,")


def test_an_existing_folder_is_never_touched(tmp_path):
    root = tmp_path / "s"
    root.mkdir()
    (root / "trials.csv").write_text("old data\n")
    with pytest.raises(UsageError, match="already exists; PADlab never overwrites"):
        create_session_folder(root, "name: p\n", {}, [])
    assert (root / "trials.csv").read_text() == "old data\n"
    assert sorted(p.name for p in root.iterdir()) == ["trials.csv"]


def test_session_json_is_replaced_whole(tmp_path):
    path = tmp_path / "session.json"
    write_json_atomic(path, {"status": "running", "n": 1})
    write_json_atomic(path, {"status": "complete", "n": 2})
    assert read_session(path) == {"status": "complete", "n": 2}
    assert json.loads(path.read_text())["n"] == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["session.json"]  # no temp file left


def test_utc_now_is_iso_8601_utc():
    assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z", utc_now())
