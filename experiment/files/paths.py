"""Where the project's data folders are, and name-or-path resolution."""

from __future__ import annotations

import os
from pathlib import Path

from experiment.files.errors import UsageError, suggest


def project_root() -> Path:
    """The PADlab folder (``$PADLAB_HOME`` if set, else the source checkout)."""
    env = os.environ.get("PADLAB_HOME")
    return Path(env) if env else Path(__file__).resolve().parents[2]


def stimuli_dir() -> Path:
    return project_root() / "stimuli"


def profiles_dir() -> Path:
    return project_root() / "profiles"


def protocols_dir() -> Path:
    return project_root() / "protocols"


def resolve_named(name_or_path: str | Path, folder: Path, suffix: str, what: str) -> Path:
    """A path as given if it exists, else ``folder/NAME{suffix}``; clear error otherwise."""
    candidate = Path(name_or_path)
    if candidate.suffix and candidate.exists():
        return candidate
    named = folder / f"{name_or_path}{suffix}"
    if named.exists():
        return named
    if candidate.exists() and candidate.is_file():
        return candidate
    known = sorted(p.stem for p in folder.glob(f"*{suffix}"))
    raise UsageError(
        f"no {what} '{name_or_path}'{suggest(str(name_or_path), known)}; "
        f"known {what}s in {folder}: {', '.join(known) or 'none'}"
    )
