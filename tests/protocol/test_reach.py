"""What a protocol may name (issue #13, item 8): profiles and faces only inside the protocol's
folder or the project's folders, and a file of the wrong kind is never quoted."""

from __future__ import annotations

import shutil

import pytest

from experiment.files.errors import InputError
from experiment.files.paths import profiles_dir
from experiment.protocol import load_protocol


def protocol_naming(folder, profile: str, face: str | None = None) -> str:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "p.yaml"
    agent = f"{{profile: {profile!r}" + (f", face: {face!r}" if face else "") + "}"
    path.write_text(f"name: p\nagents:\n  a: {agent}\nblocks:\n  - name: main\n    trials: [a]\n")
    return str(path)


def messages(path: str) -> str:
    with pytest.raises(InputError) as info:
        load_protocol(path)
    return "\n".join(str(p) for p in info.value.problems)


def test_system_file_is_outside_and_not_quoted(tmp_path):
    out = messages(protocol_naming(tmp_path / "study", "/etc/passwd"))
    assert "is outside the protocol's folder and the PADlab folder" in out
    assert "root:" not in out


def test_relative_path_out_of_the_folder_is_refused(tmp_path):
    shutil.copy(profiles_dir() / "fast.yaml", tmp_path / "fast.yaml")
    out = messages(protocol_naming(tmp_path / "study", "../fast.yaml"))
    assert "is outside the protocol's folder" in out


def test_symlink_out_of_the_folder_is_refused(tmp_path):
    secret = tmp_path / "secret.yaml"
    secret.write_text("password: hunter2\n")
    (tmp_path / "study").mkdir()
    (tmp_path / "study" / "link.yaml").symlink_to(secret)
    out = messages(protocol_naming(tmp_path / "study", "link.yaml"))
    assert "is outside" in out and "hunter2" not in out and "password" not in out


def test_wrong_kind_inside_the_folder_is_not_quoted(tmp_path):
    (tmp_path / "study").mkdir()
    (tmp_path / "study" / "notes.yaml").write_text("password: hunter2\n")
    out = messages(protocol_naming(tmp_path / "study", "notes.yaml"))
    assert "notes.yaml:1:1: not a profile file" in out
    assert "hunter2" not in out and "password" not in out


def test_face_outside_is_refused(tmp_path):
    out = messages(protocol_naming(tmp_path / "study", "fast", face="/etc/hostname.yaml"))
    assert "face file /etc/hostname.yaml does not exist" in out or "is outside" in out


def test_profile_next_to_the_protocol_and_by_name_still_work(tmp_path):
    shutil.copy(profiles_dir() / "fast.yaml", tmp_path / "fast.yaml")
    protocol = load_protocol(protocol_naming(tmp_path, "fast.yaml"))
    assert protocol.agents["a"].profile_path == (tmp_path / "fast.yaml").resolve()
    protocol = load_protocol(protocol_naming(tmp_path / "b", "fast"))
    assert protocol.agents["a"].profile == "fast"
