"""Checks that the files a protocol names exist and are valid: profiles, faces, calibration.

Relative paths are relative to the protocol file's folder; bare names are
looked up in the project's folders (``profiles/NAME.yaml``,
``stimuli/faces/NAME.yaml``).

A protocol is a file someone may hand you, so what it names is confined: a
profile or face path must lie (symbolic links followed) inside the protocol's
own folder or the PADlab project folder (``$PADLAB_HOME`` or the checkout,
which holds ``profiles/`` and ``stimuli/``). And a named
file that is not of the expected kind is reported without quoting it: its
problems are listed only when it looks like a file of that kind.
"""

from __future__ import annotations

import importlib
from pathlib import Path
from types import MappingProxyType
from typing import Any

from experiment.files.checks import Checker
from experiment.files.errors import InputError, Problem, UsageError
from experiment.files.paths import profiles_dir, project_root, resolve_named, stimuli_dir
from experiment.files.yamlio import Key, load_located


def faces_dir() -> Path:
    return stimuli_dir() / "faces"


def _looks_like_path(name: str) -> bool:
    return "/" in name or "\\" in name or name.endswith((".yaml", ".yml"))


def allowed_roots(base: Path) -> tuple[Path, ...]:
    """Where a protocol's profile and face files may be: its folder and the project's."""
    return tuple(p.resolve() for p in (base, project_root(), profiles_dir(), stimuli_dir()))


def _inside(path: Path, roots: tuple[Path, ...]) -> bool:
    return any(path == r or r in path.parents for r in roots)


def _resolve(ck: Checker, name: str, path: Key, base: Path, folder: Path, what: str) -> Path | None:
    if _looks_like_path(name):
        candidate = Path(name).expanduser()
        candidate = candidate if candidate.is_absolute() else base / candidate
        if not candidate.is_file():
            ck.error(path, f"the {what} file {candidate} does not exist")
            return None
        resolved = candidate.resolve()
        if not _inside(resolved, allowed_roots(base)):
            ck.error(
                path,
                f"the {what} file {candidate} is outside the protocol's folder and "
                f"the PADlab folder; copy it next to the protocol (or into "
                f"{folder}) and name it from there",
            )
            return None
        return resolved
    try:
        return resolve_named(name, folder, ".yaml", what).resolve()
    except UsageError as exc:
        ck.error(path, str(exc))
        return None


#: What a protocol can refer to by name: (folder, validating module, its loader).
_KINDS = MappingProxyType(
    {
        "profile": (profiles_dir, "experiment.model.profiles", "load_profile"),
        "face": (faces_dir, "experiment.face.params", "load_params"),
    }
)


def check_reference(
    ck: Checker, what: str, value: Any, path: Key, base: Path, seen: dict
) -> tuple[str, Path | None]:
    """(name, resolved file) for a ``what`` reference; validates the file once."""
    folder, module, loader = _KINDS[what]
    name = ck.string(value, path)
    if name is None:
        return str(value), None
    found = _resolve(ck, name, path, base, folder(), what)
    if found is None:
        return Path(name).stem, None
    report_once(ck, path, found, seen, what, module, loader)
    return found.stem, found


def check_profile(
    ck: Checker, value: Any, path: Key, base: Path, seen: dict
) -> tuple[str, Path | None]:
    """(profile name, resolved file) for a profile reference; validates the file once."""
    return check_reference(ck, "profile", value, path, base, seen)


def check_face(
    ck: Checker, value: Any, path: Key, base: Path, seen: dict
) -> tuple[str, Path | None]:
    """(face name, resolved file) for a face reference; validates the file once."""
    return check_reference(ck, "face", value, path, base, seen)


def report_once(
    ck: Checker, path: Key, found: Path, seen: dict, what: str, module: str, loader: str
) -> None:
    """Validate ``found`` with ``module.loader`` once per file; report its problems once."""
    if found not in seen:
        seen[found] = _problems(found, module, loader, what)
    if seen[found]:
        ck.error(path, f"the {what} file {found} is invalid (problems listed under its name)")
        ck.problems.extend(seen[found])
        seen[found] = []


def _problems(path: Path, module: str, loader: str, what: str = "") -> list:
    """The problems ``module.loader(path)`` raises (none when that loader does not exist).

    A YAML file that does not look like the expected kind gives one problem that quotes
    nothing of it (it may be any readable file: a protocol must not become a file viewer).
    """
    try:
        mod = importlib.import_module(module)
        load = getattr(mod, loader)
    except (ImportError, AttributeError):
        return []
    if path.suffix.lower() in (".yaml", ".yml") and hasattr(mod, "looks_like"):
        try:
            data, _ = load_located(path)
        except InputError:
            data = None
        if not mod.looks_like(path, data):
            return [
                Problem(
                    str(path),
                    1,
                    1,
                    f"not a {what or 'valid'} file (or not readable "
                    f"as one); see 'padlab validate {path}'",
                )
            ]
    try:
        load(path)
    except InputError as exc:
        return list(exc.problems)
    return []


def check_calibration(ck: Checker, value: Any, path: Key, base: Path) -> Path | None:
    """The resolved calibration file; validated by the devices package when it can."""
    name = ck.string(value, path)
    if name is None:
        return None
    candidate = Path(name).expanduser()
    candidate = (candidate if candidate.is_absolute() else base / candidate).resolve()
    if not candidate.is_file():
        ck.error(path, f"the calibration file {candidate} does not exist")
        return candidate
    report_once(
        ck, path, candidate, {}, "calibration", "experiment.devices.calibration", "load_calibration"
    )
    return candidate
