"""``padlab validate``: which validator reads which file.

Each file kind names a module that provides ``looks_like(path, data) -> bool``
(``data`` is the parsed YAML mapping, or ``None`` for a non-YAML file) and
``validate_file(path) -> None`` (raises :class:`~experiment.files.errors.InputError`).
The first kind whose ``looks_like`` answers true validates the file.
"""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import Any

from experiment.files.errors import InputError, Problem
from experiment.files.yamlio import load_located

#: (kind, module) in detection order.
KINDS: tuple[tuple[str, str], ...] = (
    ("protocol", "experiment.protocol.load"),
    ("profile", "experiment.model.profiles"),
    ("calibration", "experiment.devices.calibration"),
    ("corners", "experiment.model.pad"),
    ("expression", "experiment.face.expressions"),
    ("face", "experiment.face.params"),
    ("trajectory", "experiment.devices.scripted"),
)


def kind_names() -> list[str]:
    return [k for k, _ in KINDS]


def detect(path: Path) -> tuple[str, Any]:
    """Return (kind, module) for ``path``; raises InputError when nothing fits."""
    data: Any = None
    if path.suffix.lower() in (".yaml", ".yml"):
        data, _ = load_located(path)
    elif not path.exists():
        raise InputError([Problem(str(path), 0, 0, "no such file")])
    for kind, module_name in KINDS:
        module = importlib.import_module(module_name)
        if module.looks_like(path, data):
            return kind, module
    raise InputError(
        [
            Problem(
                str(path),
                1,
                1,
                "cannot tell what kind of file this is; expected one of: "
                f"{', '.join(kind_names())}",
            )
        ]
    )


def validate_path(path: str | Path, kind: str | None = None) -> str:
    """Validate one file and return its kind; raises InputError with every problem."""
    path = Path(path)
    if kind is None:
        kind, module = detect(path)
    else:
        module = importlib.import_module(dict(KINDS)[kind])
    module.validate_file(path)
    return kind
