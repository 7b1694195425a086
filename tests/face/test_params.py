"""Face parameter files: the shipped appearances, validation messages, the cache key."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from experiment.face.params import load_params, looks_like, resolve_face
from experiment.files.errors import InputError
from experiment.files.validate import validate_path

SHIPPED = ("default", "ben", "chloe", "dara")


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_faces_load_and_validate(name):
    params = load_params(resolve_face(name))
    assert params.name
    assert validate_path(resolve_face(name)) == "face"


def test_at_least_three_appearances_differ():
    ps = [load_params(resolve_face(n)) for n in SHIPPED]
    tones = {p.skin.tone for p in ps}
    irises = {p.eyes.iris for p in ps}
    keys = {p.geometry_key("v") for p in ps}
    assert len(tones) >= 3 and len(irises) >= 3 and len(keys) >= 3


def test_colour_changes_do_not_change_the_mesh_key(tmp_path):
    base = Path(resolve_face("default")).read_text()
    a = tmp_path / "a.yaml"
    b = tmp_path / "b.yaml"
    a.write_text(base)
    b.write_text(base.replace("tone: [0.80, 0.60, 0.49]", "tone: [0.50, 0.40, 0.30]"))
    pa, pb = load_params(a), load_params(b)
    assert pa.skin.tone != pb.skin.tone
    assert pa.geometry_key("v") == pb.geometry_key("v")
    c = tmp_path / "c.yaml"
    c.write_text(base.replace("width: 1.0", "width: 1.1", 1))
    assert load_params(c).geometry_key("v") != pa.geometry_key("v")


def test_bad_values_are_reported_with_positions(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text(
        "face:\n  name: X\n  geometry:\n    widht: 1.0\n    height: 3\n"
        "  skin:\n    tone: [1.2, 0.5, 0.5]\n  eyes: {iris: [0.1, 0.2]}\n"
    )
    with pytest.raises(InputError) as err:
        load_params(p)
    text = str(err.value)
    assert re.search(
        rf"{re.escape(str(p))}:4:5: .*unknown key 'widht' \(did you mean 'width'\?\)", text
    )
    assert re.search(r":5:13: .*height: expected a number in \[0.8, 1.25\], found 3", text)
    assert re.search(r":7:12: .*tone\[0\]: expected a number in \[0, 1\], found 1.2", text)
    assert "expected an sRGB colour [r, g, b], found 2 numbers" in text


def test_detection_by_top_level_face_key(tmp_path):
    assert looks_like(Path("x.yaml"), {"face": {"name": "X"}})
    assert not looks_like(Path("x.yaml"), {"face": "X"})
    assert not looks_like(Path("x.yaml"), {"emotions": {}})
