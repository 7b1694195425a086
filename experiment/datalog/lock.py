"""One writer per session folder: an exclusive ``fcntl.flock`` on ``session.lock``.

The writer of a session (``padlab run``, ``run --resume``, ``padlab recover``)
takes the lock before it touches the folder and holds it until it is done;
the lock file records the holder's pid, host and start time so that a second
writer can say who holds it. The lock itself is the kernel's: when the holder
dies (even by SIGKILL) its file descriptor closes and the lock is free again,
so a stale ``session.lock`` file never blocks recovery (its recorded holder is
simply overwritten by the next writer).

A writer that finishes removes the file, so a closed session folder holds only
its data files. Because the file can be removed, a writer that got the lock
checks that the file it locked is still the one at ``session.lock`` and tries
again if not (otherwise two writers could lock two different files).
"""

from __future__ import annotations

import fcntl
import json
import os
import socket
from pathlib import Path

from experiment.datalog.sessionfile import utc_now
from experiment.files.errors import UsageError

LOCK_NAME = "session.lock"


class SessionLock:
    """An exclusive lock on one session folder, held until :meth:`release`."""

    def __init__(self, root: Path, fd: int):
        self.root = Path(root)
        self._fd = fd

    @classmethod
    def acquire(cls, root: Path, purpose: str) -> SessionLock:
        """Lock ``root`` (an existing folder) or raise UsageError naming the holder."""
        for _ in range(_TRIES):
            fd = _try_lock(Path(root), purpose)
            if fd is not None:
                _write_holder(fd, purpose)
                return cls(root, fd)
        raise UsageError(
            f"{root}: {LOCK_NAME} keeps changing under this process; "
            "another writer is busy with the folder"
        )

    @property
    def held(self) -> bool:
        return self._fd >= 0

    def release(self) -> None:
        """Remove the lock file and unlock."""
        if self._fd >= 0:
            try:
                os.unlink(self.root / LOCK_NAME)
            except OSError:
                pass
            fcntl.flock(self._fd, fcntl.LOCK_UN)
            os.close(self._fd)
            self._fd = -1

    def __enter__(self) -> SessionLock:
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()


#: How often acquire() retries when the lock file was replaced between open and flock.
_TRIES = 5


def _try_lock(root: Path, purpose: str) -> int | None:
    """A locked fd on ``root/session.lock``; None if that file was removed meanwhile."""
    path = root / LOCK_NAME
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as exc:
        raise UsageError(f"{root}: cannot open {LOCK_NAME}: {exc.strerror or exc}") from None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = _describe(_read_holder(fd))
        os.close(fd)
        raise UsageError(
            f"{root} is in use by {holder}; wait for it to finish (or stop it) before {purpose}"
        ) from None
    except OSError as exc:  # pragma: no cover - file systems without flock
        os.close(fd)
        raise UsageError(f"{root}: cannot lock {LOCK_NAME}: {exc.strerror or exc}") from None
    try:
        same = os.stat(path).st_ino == os.fstat(fd).st_ino
    except FileNotFoundError:
        same = False
    if not same:
        os.close(fd)
        return None
    return fd


def holder_info() -> dict[str, object]:
    """What this process records in the lock file."""
    return {"pid": os.getpid(), "host": socket.gethostname(), "since": utc_now()}


def _write_holder(fd: int, purpose: str) -> None:
    data = (json.dumps({**holder_info(), "purpose": purpose}) + "\n").encode("utf-8")
    os.ftruncate(fd, 0)
    os.pwrite(fd, data, 0)
    os.fsync(fd)


def _read_holder(fd: int) -> dict[str, object]:
    try:
        data = json.loads(os.pread(fd, 4096, 0).decode("utf-8", "replace") or "{}")
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def _describe(holder: dict[str, object]) -> str:
    if not holder.get("pid"):
        return "another process (its pid is not recorded yet)"
    what = f" ({holder['purpose']})" if holder.get("purpose") else ""
    since = f" since {holder['since']}" if holder.get("since") else ""
    return f"pid {holder.get('pid')} on host {holder.get('host', '?')}{what}{since}"
