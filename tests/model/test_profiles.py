"""Profile files: loading, layering, and one test per kind of bad file."""

import textwrap

import pytest

from experiment.files.errors import InputError
from experiment.model.pad import EMOTIONS
from experiment.model.profiles import available_profiles, load_profile

SIX = ["low_expressivity", "high_expressivity", "slow", "fast", "negative", "positive"]


def write(tmp_path, text, name="p.yaml"):
    path = tmp_path / name
    text = text.replace("name: layered", "name: p")
    path.write_text(textwrap.dedent(text).lstrip())
    return path


def problems(path):
    with pytest.raises(InputError) as err:
        load_profile(path)
    return [str(p) for p in err.value.problems]


def test_shipped_profiles_load():
    names = {p.stem for p in available_profiles()}
    assert set(SIX) | {"neutral"} <= names
    for name in names:
        profile = load_profile(name)
        assert tuple(profile.emotions) == EMOTIONS


def test_layers_most_specific_wins(tmp_path):
    path = write(
        tmp_path,
        """
        name: layered
        description: test
        defaults: {inc: 0.3, dec: 0.4, curve: linear}
        groups:
          positive: {inc: 0.1}
        emotions:
          joy: {inc: 0.9, curve: [[0, 0], [0.5, 1], [1, 1]]}
    """,
    )
    p = load_profile(path)
    assert (p.emotions["fear"].inc, p.emotions["fear"].dec) == (0.3, 0.4)
    assert p.emotions["relief"].inc == 0.1
    assert p.emotions["joy"].inc == 0.9 and p.emotions["joy"].dec == 0.4
    assert p.emotions["joy"].curve.points == ((0, 0), (0.5, 1), (1, 1))
    assert p.emotions["fear"].curve.points == ((0, 0), (1, 1))


BASE = "name: p\ndescription: test\n"


@pytest.mark.parametrize(
    "body, expected",
    [
        # missing key: no dec anywhere
        (
            "defaults: {inc: 0.3, curve: linear}\n",
            ":1:1: (top level): emotion 'fear' has no dec: give it under emotions.fear, "
            "groups.negative or defaults",
        ),
        # wrong type
        (
            "defaults: {inc: fast, dec: 0.3, curve: linear}\n",
            ":3:17: defaults.inc: expected a number, found string 'fast'",
        ),
        # rate above 1
        (
            "defaults: {inc: 1.5, dec: 0.3, curve: linear}\n",
            ":3:17: defaults.inc: expected a number in (0, 1], found 1.5",
        ),
        # rate zero
        (
            "defaults: {inc: 0.3, dec: 0, curve: linear}\n",
            ":3:27: defaults.dec: expected a number in (0, 1], found 0",
        ),
        # non-monotone curve: the offending point is named
        (
            "defaults: {inc: 0.3, dec: 0.3}\nemotions:\n  joy:\n    curve: [[0, 0], [0.6, 0.5], "
            "[0.4, 0.8], [1, 1]]\n",
            ":6:33: emotions.joy.curve[2]: x must not decrease along the curve: "
            "x = 0.4 after x = 0.6",
        ),
        # unknown emotion with its suggestion
        (
            "defaults: {inc: 0.3, dec: 0.3, curve: linear}\nemotions:\n  joyy: {inc: 0.5}\n",
            ":5:3: emotions.joyy: unknown emotion 'joyy' (did you mean 'joy'?)",
        ),
        # misspelt field
        (
            "defaults: {inc: 0.3, decay: 0.3, curve: linear}\n",
            ":3:22: defaults.decay: unknown key 'decay' (did you mean 'dec'?)",
        ),
        # misspelt top-level key
        (
            "default: {inc: 0.3, dec: 0.3, curve: linear}\n",
            ":3:1: default: unknown key 'default' (did you mean 'defaults'?)",
        ),
        # unknown valence group
        (
            "defaults: {inc: 0.3, dec: 0.3, curve: linear}\ngroups:\n  postive: {inc: 0.1}\n",
            ":5:3: groups.postive: unknown valence group 'postive' (did you mean 'positive'?)",
        ),
        # curve endpoints
        (
            "defaults: {inc: 0.3, dec: 0.3, curve: [[0, 0], [0.9, 1]]}\n",
            ":3:48: defaults.curve[1]: the last control point must have x = 1, found x = 0.9",
        ),
        # unknown curve name
        (
            "defaults: {inc: 0.3, dec: 0.3, curve: lineer}\n",
            ":3:39: defaults.curve: expected one of linear; found string 'lineer' (did you mean "
            "'linear'?)",
        ),
    ],
)
def test_bad_profiles(tmp_path, body, expected):
    path = write(tmp_path, BASE + body)
    found = problems(path)
    assert any(
        line == f"{path}{expected}" or line.startswith(f"{path}{expected}") for line in found
    ), found


def test_name_must_match_file_name(tmp_path):
    text = "name: fsat\ndescription: x\ndefaults: {inc: 1, dec: 1, curve: linear}\n"
    path = write(tmp_path, text, "fast_copy.yaml")
    assert problems(path) == [
        f"{path}:1:7: name: expected 'fast_copy' (the file name, which "
        "protocols and the data use), found 'fsat'; rename the file or the "
        "profile"
    ]


def test_missing_name_and_syntax_error(tmp_path):
    path = write(tmp_path, "description: x\ndefaults: {inc: 0.3, dec: 0.3, curve: linear}\n")
    assert problems(path) == [f"{path}:1:1: (top level): missing required key 'name'"]
    path = write(tmp_path, "name: [unclosed\n", "syntax.yaml")
    assert problems(path)[0].startswith(f"{path}:2:1: invalid YAML")


def test_unknown_profile_name_suggests():
    from experiment.files.errors import UsageError

    with pytest.raises(UsageError, match="no profile 'fsat' \\(did you mean 'fast'\\?\\)"):
        load_profile("fsat")
