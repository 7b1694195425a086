"""The layering rules of docs/architecture.md, checked on the source (ast), not at run time.

Every ``import`` and ``from ... import`` counts, function-level ones included,
so a lazy import cannot hide a dependency that runs the wrong way.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

#: (room, rooms it must not import): a room is a module name prefix.
FORBIDDEN: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("experiment.vocabulary", ("experiment",)),
    (
        "experiment.devices",
        (
            "experiment.session",
            "experiment.face",
            "experiment.model",
            "experiment.app",
            "experiment.life",
        ),
    ),
    (
        "experiment.model",
        (
            "experiment.face",
            "experiment.session",
            "experiment.devices",
            "experiment.datalog",
            "experiment.app",
        ),
    ),
    (
        "experiment.face",
        (
            "experiment.model",
            "experiment.devices",
            "experiment.session",
            "experiment.protocol",
            "experiment.app",
            "experiment.life",  # the app passes the life state in as numbers
        ),
    ),
    ("experiment.datalog", ("experiment.session", "experiment.app")),
    ("experiment.streams", ("experiment.session", "experiment.app")),
    ("experiment.simulate", ("experiment.session", "experiment.app")),
    ("experiment.triggers", ("experiment.session", "experiment.app", "experiment.datalog")),
    ("experiment.protocol", ("experiment.session", "experiment.app")),
    # the question kinds: pure rules; the screen and the participants pass themselves in
    (
        "experiment.protocol.kinds",
        (
            "experiment.session",
            "experiment.app",
            "experiment.simulate",
            "experiment.devices",
            "experiment.face",
            "experiment.datalog",
        ),
    ),
    # the session sees interfaces, protocol types and the record type only
    (
        "experiment.session",
        (
            "experiment.datalog",
            "experiment.streams",
            "experiment.simulate",
            "experiment.model",
            "experiment.devices",
            "experiment.face",
            "experiment.app",
            "experiment.cli",
            "experiment.offline",
            "experiment.replay",
            "experiment.life",  # the app wires each trial's life in (SessionSpec.life)
        ),
    ),
    (
        "analysis",
        (
            "psychopy",
            "moderngl",
            "hid",
            "pyglet",
            "experiment.session",
            "experiment.app",
            "experiment.face",
            "experiment.devices",
        ),
    ),
)

#: The record module may import only these (it sits below every room that uses it).
RECORD_MAY_IMPORT = ("experiment.vocabulary",)

#: The agent's life (issue #10) is a pure room: numpy and the vocabulary only.
LIFE_MAY_IMPORT = ("experiment.vocabulary", "experiment.life")

#: Only the command line starts the application.
APP_USERS = ("experiment.cli", "experiment.app")


def module_name(path: Path, root: Path) -> str:
    parts = list(path.relative_to(root).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imports_of(path: Path, name: str) -> set[str]:
    """Every module named by an import statement in ``path`` (relative imports resolved)."""
    found: set[str] = set()
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            found.add(base)
            found.update(f"{base}.{alias.name}" for alias in node.names)
    return found


def import_graph(root: Path, packages: tuple[str, ...]) -> dict[str, set[str]]:
    """Module name -> the names it imports, for every ``.py`` file under ``packages``."""
    graph: dict[str, set[str]] = {}
    for pkg in packages:
        for path in sorted((root / pkg).rglob("*.py")):
            name = module_name(path, root)
            graph[name] = imports_of(path, name)
    return graph


def within(name: str, room: str) -> bool:
    return name == room or name.startswith(room + ".")


def violations(
    graph: dict[str, set[str]], rules: tuple[tuple[str, tuple[str, ...]], ...]
) -> list[str]:
    out = []
    for module, imported in sorted(graph.items()):
        for room, banned in rules:
            if not within(module, room):
                continue
            for target in sorted(imported):
                if target.rpartition(".")[0] in imported:
                    continue  # ``from a.b import c``: reported once, as a.b
                hit = [b for b in banned if within(target, b) and not within(target, room)]
                if hit:
                    out.append(f"{module} imports {target} ({room} must not import {hit[0]})")
    return out


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Groups of modules that import each other (directly or around a circle).

    Edges to a package's ``__init__`` are left out: re-exporting a package's
    own modules is not a circle between rooms.
    """
    packages = {n for n in graph if (ROOT / n.replace(".", "/") / "__init__.py").exists()}
    edges = {
        n: {t for t in imps if t in graph and t not in packages and t != n}
        for n, imps in graph.items()
    }
    return _strongly_connected(edges)


def _strongly_connected(edges: dict[str, set[str]]) -> list[list[str]]:
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    groups: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in sorted(edges[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                groups.append(sorted(group))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    return groups


@pytest.fixture(scope="module")
def graph() -> dict[str, set[str]]:
    return import_graph(ROOT, ("experiment", "analysis"))


def test_no_room_imports_a_room_it_must_not(graph):
    assert violations(graph, FORBIDDEN) == []


def test_the_record_module_imports_only_the_vocabulary(graph):
    own = sorted(
        t
        for t in graph["experiment.record"]
        if within(t, "experiment") and not any(within(t, allowed) for allowed in RECORD_MAY_IMPORT)
    )
    assert own == []


def test_life_imports_only_numpy_and_the_vocabulary(graph):
    life = [m for m in graph if within(m, "experiment.life")]
    assert life  # the room exists
    outside = sorted(
        f"{m} -> {t}"
        for m in life
        for t in graph[m]
        if not any(
            within(t, ok)
            for ok in (*LIFE_MAY_IMPORT, "numpy", "__future__", "dataclasses", "hashlib", "math")
        )
    )
    assert outside == []


def test_only_the_command_line_starts_the_application(graph):
    users = sorted(
        m
        for m, imps in graph.items()
        if any(within(t, "experiment.app") for t in imps)
        and not any(within(m, u) for u in APP_USERS)
    )
    assert users == []


def test_no_import_circles_in_the_runtime(graph):
    runtime = {m: imps for m, imps in graph.items() if within(m, "experiment")}
    assert cycles(runtime) == []


# -- the checker itself ------------------------------------------------------------------


def _tree(tmp_path: Path, files: dict[str, str]) -> dict[str, set[str]]:
    for rel, text in files.items():
        path = tmp_path / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return import_graph(tmp_path, ("experiment",))


def test_a_function_level_import_is_found(tmp_path):
    graph = _tree(
        tmp_path,
        {
            "experiment/__init__.py": "",
            "experiment/devices/__init__.py": "",
            "experiment/devices/x.py": "def f():\n    from experiment.session.runner import run\n",
        },
    )
    assert violations(graph, FORBIDDEN) == [
        "experiment.devices.x imports experiment.session.runner "
        "(experiment.devices must not import experiment.session)"
    ]


def test_a_relative_import_is_resolved(tmp_path):
    graph = _tree(
        tmp_path,
        {
            "experiment/__init__.py": "",
            "experiment/model/__init__.py": "",
            "experiment/model/x.py": "from ..face import mesh\n",
        },
    )
    assert "experiment.face.mesh" in graph["experiment.model.x"]
    assert violations(graph, FORBIDDEN)[0].startswith("experiment.model.x imports experiment.face")


def test_a_circle_is_found():
    edges = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}
    assert _strongly_connected(edges) == [["a", "b", "c"]]
