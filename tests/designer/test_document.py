"""The profile document: resolution like the loader, edits, comments kept, validated saves."""

from __future__ import annotations

from pathlib import Path

import pytest

from experiment.cli import main
from experiment.designer.document import ProfileDocument
from experiment.files.errors import InputError
from experiment.files.paths import profiles_dir
from experiment.model.pad import EMOTIONS
from experiment.model.profiles import load_profile


@pytest.mark.parametrize("name", sorted(p.stem for p in profiles_dir().glob("*.yaml")))
def test_resolves_every_shipped_profile_like_the_loader(name):
    doc = ProfileDocument.load(profiles_dir() / f"{name}.yaml")
    assert doc.profile().emotions == load_profile(name).emotions


@pytest.mark.parametrize("name", sorted(p.stem for p in profiles_dir().glob("*.yaml")))
def test_saving_unchanged_keeps_the_file_byte_for_byte(tmp_path, name):
    src = profiles_dir() / f"{name}.yaml"
    out = ProfileDocument.load(src).save(tmp_path / f"{name}.yaml")
    assert out.read_text() == src.read_text()


def test_edit_keeps_comments_and_key_order_and_validates(tmp_path):
    doc = ProfileDocument.load(profiles_dir() / "negative.yaml")
    doc.set("joy", "curve", [(0, 0), (0.2, 0.9), (1, 1)])
    doc.set("joy", "inc", 0.8)
    path = doc.save(tmp_path / "mine.yaml")
    text = path.read_text()
    head = (profiles_dir() / "negative.yaml").read_text().splitlines()[:2]
    assert text.splitlines()[:2] == head  # the schema line and the first comment, as they were
    keys = [line.split(":")[0] for line in text.splitlines() if line and line[0].isalpha()]
    assert keys == ["name", "description", "defaults", "groups", "emotions"]
    assert "name: mine\n" in text
    assert "    curve: [[0, 0], [0.2, 0.9], [1, 1]]\n" in text
    assert main(["validate", str(path)]) == 0
    joy = load_profile(path).emotions["joy"]
    assert (joy.inc, joy.curve.points) == (0.8, ((0, 0), (0.2, 0.9), (1, 1)))


def test_copy_to_group_moves_settings_to_the_group_and_drops_overrides():
    doc = ProfileDocument.load(profiles_dir() / "neutral.yaml")
    doc.set("fear", "inc", 0.7)
    doc.set("anger", "inc", 0.1)
    assert doc.copy_to_group("fear", "negative", ("inc",)) == EMOTIONS[:4]
    assert doc.data["groups"]["negative"]["inc"] == 0.7
    assert "emotions" not in doc.data  # both overrides were only inc: entries removed
    assert [doc.rate(e, "inc") for e in EMOTIONS] == [0.7] * 4 + [0.3] * 4


def test_copy_to_all_sets_the_defaults():
    doc = ProfileDocument.load(profiles_dir() / "positive.yaml")
    doc.copy_to_group("joy", "all")
    assert "groups" not in doc.data and "emotions" not in doc.data
    prof = doc.profile()
    assert {(s.inc, s.dec, s.curve.points) for s in prof.ordered()} == {
        (prof.emotions["joy"].inc, prof.emotions["joy"].dec, prof.emotions["joy"].curve.points)
    }


def test_an_invalid_document_is_not_saved(tmp_path):
    doc = ProfileDocument.load(profiles_dir() / "fast.yaml")
    doc.data["defaults"]["inc"] = 1.5  # only possible by hand: the designer clamps
    target = tmp_path / "broken.yaml"
    with pytest.raises(
        InputError,
        match=r"broken\.yaml:\d+:\d+: defaults\.inc: expected a "
        r"number in \(0, 1\], found 1\.5",
    ):
        doc.save(target)
    assert not target.exists()


def test_unknown_group_is_refused():
    doc = ProfileDocument.load(profiles_dir() / "fast.yaml")
    with pytest.raises(KeyError, match="unknown group 'neg'"):
        doc.copy_to_group("joy", "neg")


def test_load_reports_bad_files_with_position(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\ndescription: x\ndefaults: {inc: 0, dec: 0.3, curve: linear}\n")
    with pytest.raises(InputError, match=r"bad\.yaml:3:\d+: defaults\.inc"):
        ProfileDocument.load(Path(bad))
