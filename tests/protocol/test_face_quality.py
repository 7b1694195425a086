"""display.face_resolution, face_mesh ('auto', 'full' or a number) and face_smoothing."""

from __future__ import annotations

import pytest

from experiment.files.errors import InputError
from experiment.protocol import load_protocol, protocol_to_yaml
from tests.protocol.test_load import MINIMAL


def test_the_face_keys_default_to_auto(write):
    p = load_protocol(write(MINIMAL))
    assert (p.display.face_resolution, p.display.face_mesh) == ("auto", "auto")
    assert p.display.face_smoothing == "none"


def test_numbers_and_words_are_kept_and_written_back(write):
    p = load_protocol(write(MINIMAL + "display: {face_resolution: 200, face_mesh: 4.5}\n"))
    assert (p.display.face_resolution, p.display.face_mesh) == (200, 4.5)
    again = load_protocol(write(protocol_to_yaml(p)))
    assert (again.display.face_resolution, again.display.face_mesh) == (200, 4.5)
    p = load_protocol(write(MINIMAL + "display: {face_resolution: full, face_mesh: full}\n"))
    assert (p.display.face_resolution, p.display.face_mesh) == ("full", "full")
    p = load_protocol(write(MINIMAL + "display: {face_smoothing: fxaa}\n"))
    assert load_protocol(write(protocol_to_yaml(p))).display.face_smoothing == "fxaa"


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            "face_resolution: 8",
            r"p\.yaml:4:\d+: display\.face_resolution: "
            r"expected an integer in \[16, 4096\], found 8",
        ),
        ("face_resolution: 150.5", r"display\.face_resolution: expected an integer, found"),
        (
            "face_resolution: ful",
            r"expected 'auto', 'full' or an integer in \[16, 4096\], "
            r"found string 'ful' \(did you mean 'full'\?\)",
        ),
        ("face_mesh: 9", r"display\.face_mesh: expected a number in \[0\.8, 6(\.0)?\], found 9"),
        (
            "face_smoothing: fxa",
            r"display\.face_smoothing: expected one of none, fxaa, msaa4; "
            r"found .*fxa.* \(did you mean 'fxaa'\?\)",
        ),
    ],
)
def test_bad_values_are_reported_with_where_and_what(write, text, message):
    path = write(MINIMAL + "display: {" + text + "}\n")
    with pytest.raises(InputError, match=message):
        load_protocol(path)
