"""Whatever a protocol file contains, loading gives a Protocol or an InputError, never a crash."""

from __future__ import annotations

import copy
import os

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from experiment.files.errors import InputError
from experiment.protocol import load_protocol, make_plan, protocol_to_yaml
from tests.protocol.test_load import FULL

IMPLICIT = """\
name: implicit
blocks:
  - {name: p, practice: true, trials: [neutral]}
  - {name: main, profiles: [slow, fast, positive], repetitions: 2, order: latin_square}
questions:
  - {id: which, type: choice, prompt: Which, options: profiles}
  - {id: like, type: likert, prompt: Like, points: 5, start: 3}
instructions:
  blocks: {main: Go}
  break: {every: 2}
"""
BASES = [yaml.safe_load(FULL), yaml.safe_load(IMPLICIT)]

scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-3, 40),
    st.floats(-2, 40),
    st.sampled_from(
        [
            "",
            "x",
            "slow",
            "all",
            "profiles",
            "time",
            "#00ff00",
            "{trial}",
            "{",
            "hid:1:2",
            "-x",
            "random",
        ]
    ),
)
values = st.recursive(
    scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=3),
        st.dictionaries(st.sampled_from(["id", "a", "name"]), inner, max_size=2),
    ),
    max_leaves=4,
)


def _paths(data, prefix=()):
    yield prefix
    if isinstance(data, dict):
        for k, v in data.items():
            yield from _paths(v, (*prefix, k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from _paths(v, (*prefix, i))


CASES = [(b, p) for b in range(len(BASES)) for p in _paths(BASES[b]) if p]
DELETE = object()


def _replace(data, path, value):
    out = copy.deepcopy(data)
    target = out
    for key in path[:-1]:
        target = target[key]
    if value is DELETE:
        del target[path[-1]]
    else:
        target[path[-1]] = value
    return out


# PADLAB_FUZZ=2000 for a longer search.
@settings(
    max_examples=int(os.environ.get("PADLAB_FUZZ", "150")),
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)
@given(case=st.sampled_from(CASES), value=st.one_of(values, st.just(DELETE)))
def test_any_value_anywhere_is_reported_not_crashed(write, case, value):
    base, path = case
    path_file = write(yaml.safe_dump(_replace(BASES[base], path, value), sort_keys=False))
    try:
        protocol = load_protocol(path_file)
    except InputError as exc:
        assert exc.problems and all(
            p.file == str(path_file) or p.file.endswith(".yaml") for p in exc.problems
        )
        return
    # a protocol that loads can be planned and written out again
    plan = make_plan(protocol, "3")
    again = load_protocol(write(protocol_to_yaml(protocol), "again.yaml"))
    assert make_plan(again, "3").trials == plan.trials


@pytest.mark.parametrize(
    "text",
    ["[1, 2]\n", "just text\n", "name: x\nblocks: 3\n", "name: x\nblocks: [3, [1], {}]\n", "\n"],
)
def test_odd_documents_are_input_errors(write, text):
    with pytest.raises(InputError):
        load_protocol(write(text))
