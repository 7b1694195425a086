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
        (["--corners"], "--corners needs --profile NAME"),
        (["--profile", "fast"], "--profile is used only with --corners"),
        (["--sheet", "--corners", "--profile", "fast"], "give one"),
        (["--corners", "--profile", "fast", "--blink", "1"], "--corners renders its own"),
        (["--blink", "1.5"], "--blink expects a number in [0, 1], found 1.5"),
        (["--gaze", "10"], "--gaze expects YAW,PITCH in degrees within +-45, found '10'"),
        (["--gaze", "90,0"], "--gaze expects YAW,PITCH"),
    ],
)
def test_bad_arguments_exit_2(tmp_path, capsys, args, message):
    assert main(["render", *args, "--out", str(tmp_path / "x.png")]) == 2
    assert message in capsys.readouterr().err


def test_unknown_face_exits_2(tmp_path, capsys):
    assert main(["render", "--face", "nobody", "--out", str(tmp_path / "x.png")]) == 2
    assert "no face 'nobody'" in capsys.readouterr().err


def test_render_the_corners_of_a_profile(coarse_yaml, tmp_path, capsys):
    out = tmp_path / "corners.png"
    args = ["render", "--corners", "--profile", "high_expressivity", "--face", str(coarse_yaml)]
    assert main([*args, "--tile", "64", "--out", str(out)]) == 0
    img = Image.open(out)
    # centre + four negative corners, then the legend cell + four positive corners
    assert img.size[0] == 5 * 64 and img.size[1] > 2 * 64


def test_unknown_profile_exits_2(coarse_yaml, tmp_path, capsys):
    out = tmp_path / "c.png"
    rc = main(
        [
            "render",
            "--corners",
            "--profile",
            "nobody",
            "--face",
            str(coarse_yaml),
            "--out",
            str(out),
        ]
    )
    assert rc == 2
    assert "nobody" in capsys.readouterr().err


def test_linear_blend_and_eye_channels_change_the_image(coarse_yaml, tmp_path):
    def render(*extra: str) -> np.ndarray:
        out = tmp_path / f"{len(list(tmp_path.iterdir()))}.png"
        base = ["render", "--face", str(coarse_yaml), "--size", "48", "--out", str(out)]
        assert main([*base, *extra]) == 0
        return np.asarray(Image.open(out)).astype(int)

    corner = ["--emotion", "joy=1", "--emotion", "relief=0.71", "--emotion", "admiration=0.71"]
    assert np.abs(render(*corner) - render(*corner, "--blend", "linear")).max() > 0
    plain = render()
    assert np.array_equal(plain, render("--blink", "0", "--gaze", "0,0"))
    assert np.abs(render("--blink", "1") - plain).max() > 20
