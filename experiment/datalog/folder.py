"""The session folder: ``<data>/<protocol>/sub-<participant>/ses-<session>/``.

Created before the first trial, never overwritten: :func:`create_session_folder`
fails when the folder exists (``padlab run --resume`` continues one instead).
"""

from __future__ import annotations

import os
import re
import shutil
from dataclasses import dataclass
from pathlib import Path

from experiment.datalog.csvfiles import create_csv
from experiment.files.errors import UsageError, abbreviate
from experiment.record import FRAME_COLUMNS, trial_columns

_LABEL = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")
#: Longest participant or protocol label (a folder name must stay well under 255 bytes).
MAX_LABEL = 64


@dataclass(frozen=True)
class SessionPaths:
    """The files of one session folder."""

    root: Path

    @property
    def session_json(self) -> Path:
        return self.root / "session.json"

    @property
    def protocol_yaml(self) -> Path:
        return self.root / "protocol.yaml"

    @property
    def profiles(self) -> Path:
        return self.root / "profiles"

    @property
    def trials_csv(self) -> Path:
        return self.root / "trials.csv"

    @property
    def frames_csv(self) -> Path:
        return self.root / "frames.csv"

    @property
    def events_csv(self) -> Path:
        return self.root / "events.csv"

    @property
    def journal(self) -> Path:
        return self.root / "frames.journal"


def check_label(value: str, what: str) -> str:
    """A participant or protocol label usable in a folder name (else UsageError)."""
    value = str(value).strip()
    if len(value) > MAX_LABEL:
        raise UsageError(
            f"{what} is {len(value)} characters long; at most {MAX_LABEL} "
            "can be used in a folder name"
        )
    if not _LABEL.match(value):
        raise UsageError(
            f"{what} {abbreviate(value)!r} cannot be used in a folder name: use "
            "letters, digits, '-', '_' or '.', starting with a letter or digit"
        )
    return value


def session_dir(data_root: Path, protocol: str, participant: str, session: int) -> Path:
    """Where a session's data go."""
    label = check_label(participant, "participant")
    label = label[4:] if label.startswith("sub-") else label  # never sub-sub-07
    return (
        Path(data_root)
        / check_label(protocol, "protocol name")
        / f"sub-{check_label(label, 'participant')}"
        / f"ses-{int(session)}"
    )


def create_session_folder(
    root: Path,
    protocol_yaml: str,
    profile_files: dict[str, Path],
    question_ids: list[str],
    labels: tuple[str, ...] = (),
) -> SessionPaths:
    """Create the folder with protocol.yaml, profiles/ and the CSV headers.

    ``labels`` are the agents' label names (trials.csv columns after ``face``).

    Raises UsageError (nothing touched) when the folder already exists.
    """
    root = Path(root)
    root.parent.mkdir(parents=True, exist_ok=True)
    try:
        os.mkdir(root)
    except FileExistsError:
        raise UsageError(
            f"{root} already exists; PADlab never overwrites a session: use "
            "--resume to continue it, or another --session number"
        ) from None
    paths = SessionPaths(root)
    paths.protocol_yaml.write_text(protocol_yaml, encoding="utf-8")
    paths.profiles.mkdir()
    for name, src in sorted(profile_files.items()):
        shutil.copyfile(src, paths.profiles / f"{name}.yaml")
    create_csv(paths.trials_csv, trial_columns(question_ids, labels))
    create_csv(paths.frames_csv, FRAME_COLUMNS)
    return paths
