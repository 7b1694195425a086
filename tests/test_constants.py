"""No module-level mutable state in experiment/: constants are tuples, frozensets,
read-only mappings or read-only arrays (docs/architecture.md, "Module-level state")."""

from __future__ import annotations

import importlib
import pkgutil

import numpy as np

import experiment

#: Rooms not checked yet (docs/architecture.md lists their module-level tables).
NOT_CHECKED = ("experiment.face", "experiment.__main__")  # __main__ runs the CLI


def runtime_modules() -> list[str]:
    names = [m.name for m in pkgutil.walk_packages(experiment.__path__, "experiment.")]
    return sorted(n for n in names if not any(n == r or n.startswith(r + ".") for r in NOT_CHECKED))


def mutable_globals(module: object) -> list[str]:
    found = []
    for name, value in vars(module).items():
        if name.startswith("__"):
            continue
        if isinstance(value, (dict, list, set, bytearray)):
            found.append(f"{module.__name__}.{name}: {type(value).__name__}")
        elif isinstance(value, np.ndarray) and value.flags.writeable:
            found.append(f"{module.__name__}.{name}: writable array")
    return found


def test_no_module_level_dict_list_set_or_writable_array():
    found = []
    for name in runtime_modules():
        found += mutable_globals(importlib.import_module(name))
    assert found == []


def test_the_check_finds_a_writable_array_and_a_dict():
    import types

    mod = types.ModuleType("fake")
    mod.TABLE = {"a": 1}
    mod.ARRAY = np.zeros(3)
    frozen = np.zeros(3)
    frozen.setflags(write=False)
    mod.FROZEN, mod.ITEMS = frozen, ("a",)
    assert mutable_globals(mod) == ["fake.TABLE: dict", "fake.ARRAY: writable array"]
