"""One writer per session folder (issue #13, item 1): a second writer, a resume and a recover
on a live session exit 2 naming the holder; a lock left by a SIGKILLed process blocks nothing."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from experiment.cli import main
from experiment.datalog.folder import create_session_folder
from experiment.datalog.lock import LOCK_NAME, SessionLock
from experiment.datalog.logger import DataLog
from experiment.datalog.recover import recover
from experiment.datalog.resume import prepare_resume
from experiment.files.errors import UsageError

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def folder(tmp_path):
    paths = create_session_folder(tmp_path / "ses-1", "name: tiny\n", {}, ["q"])
    log = DataLog(paths, ["q"])
    log.session_started({"participant": "1", "session": 1})
    log.close()
    return paths


def holder_text() -> str:
    return f"pid {os.getpid()} on host {socket.gethostname()}"


def test_second_lock_names_the_holder(folder):
    with SessionLock.acquire(folder.root, "testing"):
        with pytest.raises(UsageError, match=f"in use by {holder_text()} \\(testing\\)"):
            SessionLock.acquire(folder.root, "testing again")
    assert not (folder.root / LOCK_NAME).exists()  # released: the file is gone


def test_second_writer_is_refused(folder):
    log = DataLog(folder, ["q"])
    try:
        with pytest.raises(UsageError, match="running this session"):
            DataLog(folder, ["q"])
    finally:
        log.close()
    DataLog(folder, ["q"]).close()  # free again once the first is closed


def test_recover_and_resume_on_a_live_session_are_refused(folder, capsys):
    log = DataLog(folder, ["q"])
    try:
        with pytest.raises(UsageError, match=f"in use by {holder_text()}"):
            recover(folder.root)
        with pytest.raises(UsageError, match=f"in use by {holder_text()}"):
            prepare_resume(folder.root, protocol=None, plan=None)
        assert main(["recover", str(folder.root)]) == 2
        assert f"in use by {holder_text()}" in capsys.readouterr().err
    finally:
        log.close()


def test_lock_of_a_killed_process_does_not_block_recovery(folder):
    code = textwrap.dedent(f"""
        import sys, time
        from experiment.datalog.lock import SessionLock
        lock = SessionLock.acquire({str(folder.root)!r}, "running this session")
        print("locked", flush=True)
        time.sleep(60)
    """)
    child = subprocess.Popen(
        [sys.executable, "-c", code],
        stdout=subprocess.PIPE,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
    )
    try:
        assert child.stdout.readline().strip() == "locked"
        with pytest.raises(UsageError, match=f"pid {child.pid} "):
            recover(folder.root)
        os.kill(child.pid, signal.SIGKILL)
        child.wait(timeout=10)
    finally:
        if child.poll() is None:
            child.kill()
        child.stdout.close()
    assert (folder.root / LOCK_NAME).exists()  # stale file left behind by the kill ...
    report = recover(folder.root)  # ... but the kernel released the lock
    assert report.status == "crashed"
    assert not (folder.root / LOCK_NAME).exists()


def test_not_a_session_folder_gets_no_lock_file(tmp_path):
    with pytest.raises(UsageError, match="not a PADlab session folder"):
        recover(tmp_path)
    assert list(tmp_path.iterdir()) == []
