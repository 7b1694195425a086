"""Saving an edited file: checked as ``padlab validate`` checks it, then replaced atomically."""

from __future__ import annotations

import tempfile
from pathlib import Path

from experiment.datalog.sessionfile import write_text_atomic
from experiment.files.errors import InputError, Problem
from experiment.files.validate import validate_path


def save_validated(text: str, target: Path, kind: str) -> None:
    """Write ``text`` to ``target`` only if it validates as a ``kind`` file.

    The text is checked in a scratch copy with the target's name; problems are raised
    as :class:`InputError` naming ``target``, and ``target`` is left as it was.
    """
    with tempfile.TemporaryDirectory() as tmp:
        trial = Path(tmp) / target.name
        trial.write_text(text, encoding="utf-8")
        try:
            validate_path(trial, kind)
        except InputError as exc:
            raise InputError(
                [Problem(str(target), p.line, p.col, p.message) for p in exc.problems]
            ) from None
    target.parent.mkdir(parents=True, exist_ok=True)
    write_text_atomic(target, text)
