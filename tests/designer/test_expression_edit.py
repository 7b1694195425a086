"""Expression tables: mirrored FAP edits, validated XML saves, one emotion re-baked."""

from __future__ import annotations

import numpy as np
import pytest

from experiment.cli import main
from experiment.designer.expression_edit import ExpressionEditor, face_with_table, mirror_of
from experiment.face.expressions import expressions_dir, load_table, load_tables
from experiment.files.errors import InputError


def test_mirror_pairs_by_name():
    # faps.py: 12 raise_l_cornerlip / 13 raise_r_cornerlip, 8 lower_t_lip_lm / 9 ..._rm
    assert [mirror_of(i) for i in (12, 13, 8, 57, 37)] == [13, 12, 9, 58, 38]
    assert mirror_of(3) is None  # open_jaw has no side


@pytest.fixture()
def editor() -> ExpressionEditor:
    return ExpressionEditor(load_tables())


def test_mirrored_edit_sets_both_sides(editor):
    assert editor.set_fap("joy", 12, 210) == {12: 210.0, 13: 210.0}
    assert (editor.value("joy", 12), editor.value("joy", 13)) == (210.0, 210.0)


def test_unmirrored_edit_sets_one_side(editor):
    before = editor.value("reproach", 13)
    editor.set_fap("reproach", 12, 55, mirrored=False)
    assert (editor.value("reproach", 12), editor.value("reproach", 13)) == (55.0, before)


def test_values_are_clamped_into_the_fap_range(editor):
    # faps.py: open_jaw (3) accepts [0, 1300]
    assert editor.set_fap("fear", 3, 5000) == {3: 1300.0}
    assert editor.set_fap("fear", 3, -20) == {3: 0.0}
    assert 3 not in editor.values("fear")  # zero means absent from the table


def test_save_keeps_the_header_comment_and_validates(editor, tmp_path):
    editor.set_fap("joy", 59, 300)
    out = editor.save("joy", tmp_path / "joy.xml")
    text = out.read_text()
    # the shipped file's declaration and the comments before <expression>, as written there
    head = (expressions_dir() / "joy.xml").read_text().split("<expression", 1)[0]
    assert head.startswith('<?xml version="1.0" encoding="UTF-8"?>\n<!-- Joy: ')
    assert text.startswith(head)
    # joy.xml is composed of action units: its <fap> elements are adjustments on top of their
    # sum (write_table), so the edit is checked by reading the file back
    assert load_table(out).values[59] == 300.0
    assert main(["validate", str(out)]) == 0
    assert load_table(out).values == editor.values("joy")


def test_a_table_that_fails_the_checks_is_not_written(editor, tmp_path):
    # the emotion must match the file name (expressions.py): saving joy as anger.xml fails
    with pytest.raises(
        InputError,
        match=r"anger\.xml:\d+:\d+: <expression>: emotion 'joy' "
        r"does not match the file name",
    ):
        editor.save("joy", tmp_path / "anger.xml")
    assert not (tmp_path / "anger.xml").exists()


def test_face_with_table_rebakes_only_that_emotion(coarse_face):
    editor = ExpressionEditor(coarse_face.tables)
    editor.set_fap("joy", 12, 400)
    face = face_with_table(coarse_face, editor.tables["joy"])
    old, new = coarse_face.baked.displacements, face.baked.displacements
    assert np.abs(new[4] - old[4]).max() > 0.01  # cm: the lip corners moved further
    assert np.array_equal(np.delete(new, 4, axis=0), np.delete(old, 4, axis=0))
    assert face.tables["joy"].values[12] == 400.0


@pytest.fixture(scope="module")
def coarse_face():
    from experiment.face import load_face

    return load_face("default", resolution_mm=6)


def test_shipped_tables_round_trip_unchanged(tmp_path):
    editor = ExpressionEditor(load_tables())
    for emotion in ("anger", "relief"):
        out = editor.save(emotion, tmp_path / f"{emotion}.xml")
        assert load_table(out).values == load_table(expressions_dir() / f"{emotion}.xml").values
