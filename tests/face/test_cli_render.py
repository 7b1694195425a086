"""``padlab render``: one image, the contact sheet, and argument errors."""

from __future__ import annotations

import numpy as np
import pytest
from face_helpers import COARSE_MM
from PIL import Image

from experiment.cli import main
from experiment.face.params import resolve_face


@pytest.fixture
def coarse_yaml(tmp_path):
    text = resolve_face("default").read_text()
    path = tmp_path / "coarse.yaml"
    path.write_text(text.replace("spacing_mm: 2.0", f"spacing_mm: {COARSE_MM}"))
    return path


def test_render_one_expression(coarse_yaml, tmp_path, capsys):
    out = tmp_path / "joy.png"
    rc = main(
        [
            "render",
            "--face",
            str(coarse_yaml),
            "--emotion",
            "joy=1",
            "--emotion",
            "fear=0.2",
            "--size",
            "48",
            "--view",
            "three-quarter",
            "--out",
            str(out),
        ]
    )
    assert rc == 0
    img = np.asarray(Image.open(out))
    assert img.shape == (48, 48, 3)
    neutral = tmp_path / "neutral.png"
    assert (
        main(
            [
                "render",
                "--face",
                str(coarse_yaml),
                "--size",
                "48",
                "--view",
                "three-quarter",
                "--out",
                str(neutral),
            ]
        )
        == 0
    )
    assert not np.array_equal(np.asarray(Image.open(neutral)), img)
    assert "48x48" in capsys.readouterr().out


def test_render_the_sheet(coarse_yaml, tmp_path):
    out = tmp_path / "sheet.png"
    assert (
        main(["render", "--sheet", "--face", str(coarse_yaml), "--tile", "64", "--out", str(out)])
        == 0
    )
    assert Image.open(out).size[0] == 5 * 64


@pytest.mark.parametrize(
    "args, message",
    [
        (["--emotion", "joyy=1"], "unknown emotion 'joyy' (did you mean 'joy'?)"),
        (["--emotion", "joy=2"], "expected a number in [0, 1], found 2"),
        (["--emotion", "joy"], "expects NAME=C"),
        (["--pose", "1,2"], "three angles"),
        (["--sheet", "--emotion", "joy=1"], "--sheet renders its own expressions"),
    ],
)
def test_bad_arguments_exit_2(tmp_path, capsys, args, message):
    assert main(["render", *args, "--out", str(tmp_path / "x.png")]) == 2
    assert message in capsys.readouterr().err


def test_unknown_face_exits_2(tmp_path, capsys):
    assert main(["render", "--face", "nobody", "--out", str(tmp_path / "x.png")]) == 2
    assert "no face 'nobody'" in capsys.readouterr().err
