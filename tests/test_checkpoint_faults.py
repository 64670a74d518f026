"""Checkpoints that survive faults (issue 17): two training states kept, a corrupt latest
falls back to the previous one, a failed write leaves no partial file and says what it
needed, and a file that is not a checkpoint is refused in one line."""

import errno
import os
import pickle
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from sipp_pomdp import files
from sipp_pomdp.agent import checkpoint
from sipp_pomdp.agent.checkpoint import CheckpointError


def _state(step: int) -> dict:
    return {"format": checkpoint.FORMAT, "kind": "training_state", "live_steps": step, "ppo": {"w": torch.ones(3)}}


def test_save_keeps_the_last_two(tmp_path):
    for step in (1, 2, 3):
        checkpoint.save(_state(step), tmp_path / "latest.pt", keep_previous=tmp_path / "previous.pt")
    assert checkpoint.load(tmp_path / "latest.pt")["live_steps"] == 3
    assert checkpoint.load(tmp_path / "previous.pt")["live_steps"] == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["latest.pt", "previous.pt"]


@pytest.mark.parametrize("hard_links", [True, False])
def test_a_kill_between_the_rotation_and_the_new_checkpoint_loses_nothing(tmp_path, monkeypatch, hard_links):
    """A SIGKILL after the old latest.pt became previous.pt but before the new one took its
    place: with hard links latest.pt is still there; without, previous.pt is, and resume uses it."""
    for step in (1, 2):
        checkpoint.save(_state(step), tmp_path / "latest.pt", keep_previous=tmp_path / "previous.pt")
    if not hard_links:
        monkeypatch.setattr(files.os, "link", lambda *a: (_ for _ in ()).throw(OSError(errno.EPERM, "no links")))
    real_replace = os.replace

    def killed_before_the_new_file_lands(src, dst):
        if Path(src).name.startswith(".latest.pt.tmp"):
            raise KeyboardInterrupt  # the process dies here
        real_replace(src, dst)

    monkeypatch.setattr(files.os, "replace", killed_before_the_new_file_lands)
    with pytest.raises(KeyboardInterrupt):
        checkpoint.save(_state(3), tmp_path / "latest.pt", keep_previous=tmp_path / "previous.pt")
    monkeypatch.undo()
    assert (tmp_path / "latest.pt").exists() == hard_links
    assert checkpoint.load(tmp_path / "previous.pt")["live_steps"] == 2
    assert checkpoint.load_training_state(tmp_path, say=lambda m: None)["live_steps"] == 2
    checkpoint.save(_state(3), tmp_path / "latest.pt", keep_previous=tmp_path / "previous.pt")  # the next save
    assert checkpoint.load(tmp_path / "latest.pt")["live_steps"] == 3
    assert sorted(p.name for p in tmp_path.iterdir() if not p.name.startswith(".")) == ["latest.pt", "previous.pt"]


@pytest.mark.parametrize("damage", ["truncate", "random", "empty"])
def test_a_corrupt_latest_falls_back_to_the_previous_one_saying_so(tmp_path, damage):
    for step in (1, 2):
        checkpoint.save(_state(step), tmp_path / "latest.pt", keep_previous=tmp_path / "previous.pt")
    latest = tmp_path / "latest.pt"
    data = latest.read_bytes()
    latest.write_bytes({"truncate": data[: len(data) // 2], "random": os.urandom(4096), "empty": b""}[damage])
    said = []
    state = checkpoint.load_training_state(tmp_path, say=said.append)
    assert state["live_steps"] == 1
    assert str(latest) in said[0] and "previous.pt" in said[0] and "live step 1" in said[0]
    assert (tmp_path / "latest.pt.corrupt").exists() and not latest.exists()


def test_old_run_directories_with_only_latest_still_resume(tmp_path):
    checkpoint.save(_state(7), tmp_path / "latest.pt")
    assert checkpoint.load_training_state(tmp_path)["live_steps"] == 7


def test_no_readable_training_state_is_one_error_naming_each_file(tmp_path):
    (tmp_path / "latest.pt").write_bytes(b"junk")
    (tmp_path / "previous.pt").write_bytes(b"more junk")
    with pytest.raises(CheckpointError, match="latest.pt.*previous.pt"):
        checkpoint.load_training_state(tmp_path)


def test_a_failed_write_removes_the_partial_file_and_says_how_much_was_needed(tmp_path, monkeypatch):
    real_open = open

    def full_disk_open(path, mode="r", *args, **kwargs):
        f = real_open(path, mode, *args, **kwargs)
        if "w" in mode and ".tmp" in str(path):
            def write(data):
                f.__class__.write(f, data[:100])
                raise OSError(errno.ENOSPC, "No space left on device")
            return _Wrapped(f, write)
        return f

    monkeypatch.setattr("builtins.open", full_disk_open)
    with pytest.raises(CheckpointError) as err:
        checkpoint.save(_state(1), tmp_path / "latest.pt")
    message = str(err.value)
    assert "No space left on device" in message and "it needs" in message and "bytes" in message
    assert list(tmp_path.iterdir()) == []


def test_too_little_free_space_is_refused_before_writing(tmp_path, monkeypatch):
    monkeypatch.setattr(files.shutil, "disk_usage", lambda p: type("U", (), {"free": 10})())
    with pytest.raises(CheckpointError, match="it needs [0-9,]+ bytes, 10 are free"):
        checkpoint.save(_state(1), tmp_path / "latest.pt")
    assert list(tmp_path.iterdir()) == []


class _Wrapped:
    def __init__(self, f, write):
        self._f, self.write = f, write

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self._f.close()

    def __getattr__(self, name):
        return getattr(self._f, name)


class _RunsCode:
    def __reduce__(self):
        return (os.system, ("echo pwned > /tmp/sipp-pomdp-pwned",))


def _not_checkpoints(tmp_path: Path) -> dict[str, Path]:
    good = tmp_path / "good.pt"
    torch.save({"format": checkpoint.FORMAT, "w": torch.ones(10_000)}, good)
    files = {"random": os.urandom(2048), "truncated": good.read_bytes()[:3000], "empty": b"",
             "pickle": pickle.dumps(_RunsCode()), "torch-pickle": None}
    out = {}
    for name, data in files.items():
        path = tmp_path / f"{name}.pt"
        if data is None:
            torch.save({"x": _RunsCode()}, path)
        else:
            path.write_bytes(data)
        out[name] = path
    out["passwd"] = Path("/etc/passwd")
    return out


def test_load_refuses_what_is_not_a_checkpoint_in_one_line(tmp_path):
    for name, path in _not_checkpoints(tmp_path).items():
        with pytest.raises(CheckpointError) as err:
            checkpoint.load(path)
        assert str(path) in str(err.value) and "\n" not in str(err.value), name
    assert not Path("/tmp/sipp-pomdp-pwned").exists()


@pytest.mark.parametrize("command", ["evaluate", "record"])
def test_evaluate_and_record_refuse_a_non_checkpoint_in_one_line(tmp_path, command):
    paths = _not_checkpoints(tmp_path)
    for name in (("random", "torch-pickle", "passwd") if command == "evaluate" else ("truncated",)):
        extra = ["--out", str(tmp_path / "v")] if command == "record" else []
        result = subprocess.run([sys.executable, "-m", "sipp_pomdp", command, str(paths[name]), *extra],
                                capture_output=True, text=True, timeout=120)
        assert result.returncode in (1, 2), (name, result.stderr)
        lines = result.stderr.strip().splitlines()
        assert len(lines) == 1 and "is not a sipp-pomdp checkpoint" in lines[0], (name, result.stderr)
