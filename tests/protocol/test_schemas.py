"""JSON Schemas for editors (#14 item 7): shipped, referenced, in step with the validators."""

from __future__ import annotations

import re
from pathlib import Path

import jsonschema
import pytest
import yaml

from experiment.cli import main
from experiment.files.errors import InputError
from experiment.protocol import load_protocol
from experiment.schemas import KINDS, build, to_text

REPO = Path(__file__).resolve().parents[2]
GALLERY = REPO / "tests" / "protocol" / "gallery"
SHIPPED = {
    "protocol": sorted((REPO / "protocols").glob("*.yaml")),
    "profile": sorted((REPO / "profiles").glob("*.yaml")),
    "face": sorted((REPO / "stimuli" / "faces").glob("*.yaml")),
}
#: Gallery files whose only problems a schema cannot see: references to other files,
#: rules across keys or sections, duplicates, YAML's duplicate keys. The loader reports them.
SEMANTIC = frozenset(
    {
        # files that must exist and be valid
        "invalid_calibration",
        "invalid_profile_file",
        "invalid_script",
        "missing_calibration",
        "missing_script",
        "unknown_face",
        "unknown_profile",
        # references between sections
        "instructions_unknown_block",
        "profile_of_two_agents",
        "profile_under_trials",
        "profile_without_agent",
        "unknown_agent",
        "single_option_shorthand",
        # rules across keys
        "axis_used_twice",
        "duration_with_button_end",
        "external_face_without_osc",
        "min_duration_too_long",
        "min_duration_with_time_end",
        "slider_labels",
        "slider_range",
        "question_rt_collision",
        "bad_hid_ids",
        "bad_source",
        # order and counterbalancing rules
        "fixed_order_repeats",
        "impossible_no_repeat",
        "latin_with_duplicates",
        "single_agent_no_repeat",
        # duplicates
        "duplicate_block_names",
        "duplicate_options",
        "duplicate_question_ids",
        "yaml_duplicate_key",
    }
)


def validator(kind: str) -> jsonschema.Draft7Validator:
    schema = build(kind)
    jsonschema.Draft7Validator.check_schema(schema)
    return jsonschema.Draft7Validator(schema)


@pytest.mark.parametrize("kind", KINDS)
def test_the_shipped_schema_is_the_generated_one(kind):
    # regenerate with: padlab schema KIND --out schemas/KIND.schema.json
    assert (REPO / "schemas" / f"{kind}.schema.json").read_text(encoding="utf-8") == to_text(
        build(kind)
    )


@pytest.mark.parametrize(
    ("kind", "path"),
    [(k, p) for k, paths in SHIPPED.items() for p in paths],
    ids=lambda v: getattr(v, "name", v),
)
def test_every_shipped_file_validates_against_its_schema(kind, path):
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    assert [e.message for e in validator(kind).iter_errors(data)] == []


@pytest.mark.parametrize("path", SHIPPED["protocol"] + SHIPPED["profile"], ids=lambda p: p.name)
def test_shipped_protocols_and_profiles_name_their_schema(path):
    kind = "protocol" if path.parent.name == "protocols" else "profile"
    first = path.read_text(encoding="utf-8").splitlines()[0]
    assert first == f"# yaml-language-server: $schema=../schemas/{kind}.schema.json"
    assert (path.parent / first.split("=", 1)[1]).resolve().is_file()


def test_schema_and_validator_agree_on_the_gallery(home):
    v = validator("protocol")
    caught, missed = set(), set()
    for path in sorted(GALLERY.glob("*.yaml")):
        with pytest.raises(InputError):
            load_protocol(path)  # the validator refuses every gallery file
        try:
            data = yaml.safe_load(path.read_text(encoding="utf-8"))
        except yaml.YAMLError:
            continue  # not YAML at all: no schema applies
        (caught if list(v.iter_errors(data)) else missed).add(path.stem)
    assert missed == SEMANTIC
    # the 51 gallery files: 1 not YAML, 31 semantic, the other 19 structural (unknown keys,
    # types, ranges, choices), each refused by the schema as by the validator
    assert len(caught) == 19 and not caught & SEMANTIC


def test_the_docs_example_validates_against_the_schema():
    doc = (REPO / "docs" / "protocols.md").read_text(encoding="utf-8")
    example = next(
        b for b in re.findall(r"```yaml\n(.*?)```", doc, re.S) if b.startswith("name: my_study")
    )
    assert [e.message for e in validator("protocol").iter_errors(yaml.safe_load(example))] == []


def test_padlab_schema_prints_a_schema(capsys):
    assert main(["schema", "profile"]) == 0
    assert capsys.readouterr().out == to_text(build("profile"))
