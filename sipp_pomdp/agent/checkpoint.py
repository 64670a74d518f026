"""Checkpoints: written atomically, read with ``torch.load(weights_only=True)``.

Two kinds, both dicts of tensors and plain Python:

- ``model`` (``checkpoints/step_*.pt``, ``final.pt``): the network and the
  config it was trained with; enough to evaluate or record.
- ``training_state`` (``checkpoints/latest.pt``, and the one before it in
  ``checkpoints/previous.pt``): additionally the optimiser, RNG states,
  imitation buffer, RND statistics and counters; what --resume reads. Two are
  kept so that a corrupt latest (a disk fault, a bad copy) loses one
  checkpoint interval, not the run.
"""

from __future__ import annotations

import io
import os
import shutil
from pathlib import Path

FORMAT = 1


class CheckpointError(ValueError):
    """A file that is not a readable sipp-pomdp checkpoint, or one that could not be written."""


def _fsync_dir(folder: Path) -> None:
    dir_fd = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(dir_fd)
    finally:
        os.close(dir_fd)


def _write_tmp(path: Path, data: bytes) -> Path:
    """``data`` in a fsynced temp file beside ``path``; on any error (a full disk, a read-only
    folder) the partial temp file is removed and CheckpointError says how much space was needed."""
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        free = shutil.disk_usage(path.parent).free
    except OSError:
        free = None
    try:
        if free is not None and free < len(data):
            raise OSError(28, "No space left on device")
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        space = f"; it needs {len(data):,} bytes" + (f", {free:,} are free there" if free is not None else "")
        raise CheckpointError(f"cannot write {path}: {exc.strerror or exc}{space}") from None
    return tmp


def atomic_write_bytes(path: Path, write) -> None:
    """Write through ``write(file)`` (into memory, so the size is known first) to a temp file
    beside ``path``, fsync, then rename over it: ``path`` is either the old or the new file."""
    path = Path(path)
    buffer = io.BytesIO()
    write(buffer)
    tmp = _write_tmp(path, buffer.getvalue())
    os.replace(tmp, path)
    _fsync_dir(path.parent)


def atomic_write_text(path: Path, text: str) -> None:
    atomic_write_bytes(path, lambda f: f.write(text.encode()))


def save(obj: dict, path: Path, keep_previous: Path | None = None) -> None:
    """Write ``obj`` to ``path`` atomically; with ``keep_previous``, the file it replaces
    becomes that one (so the last two are kept)."""
    import torch

    path = Path(path)
    buffer = io.BytesIO()
    torch.save(obj, buffer)
    tmp = _write_tmp(path, buffer.getvalue())
    if keep_previous is not None and path.exists():
        os.replace(path, keep_previous)  # a kill between the two renames leaves previous.pt: resume reads it
    os.replace(tmp, path)
    _fsync_dir(path.parent)


def load(path: Path, map_location="cpu") -> dict:
    """A checkpoint's dict; CheckpointError (one line, naming the file) for anything else."""
    import pickle
    import warnings

    import torch

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no checkpoint at {path}")
    try:
        with warnings.catch_warnings():  # torch warns about pickle protocols of files it then refuses
            warnings.simplefilter("ignore")
            state = torch.load(path, map_location=map_location, weights_only=True)
    except pickle.UnpicklingError as exc:
        reason = ("it holds objects other than tensors and plain Python, which a weights-only load refuses"
                  if "Weights only load failed" in str(exc) else "not a torch checkpoint")
        raise CheckpointError(f"{path} is not a sipp-pomdp checkpoint: {reason}") from None
    except Exception as exc:  # noqa: BLE001 - torch.load of arbitrary bytes raises anything (struct.error, ...)
        first = str(exc).splitlines()[0][:120] if str(exc) else type(exc).__name__
        raise CheckpointError(f"{path} is not a sipp-pomdp checkpoint (unreadable or truncated: {first})") from None
    if not isinstance(state, dict) or state.get("format") != FORMAT:
        raise CheckpointError(f"{path} is not a sipp-pomdp checkpoint (format {FORMAT})")
    return state


def load_training_state(checkpoints: Path, map_location="cpu", say=print) -> dict | None:
    """The newest readable training state in a run's ``checkpoints/`` folder: latest.pt, else
    previous.pt (saying why, via ``say``); None when there is neither; CheckpointError when
    every one there is unreadable."""
    checkpoints = Path(checkpoints)
    candidates = [checkpoints / "latest.pt", checkpoints / "previous.pt"]
    errors = []
    for path in candidates:
        if not path.is_file():
            continue
        try:
            state = load(path, map_location)
            if state.get("kind", "training_state") != "training_state" or "ppo" not in state:
                raise CheckpointError(f"{path} holds no training state")
        except CheckpointError as exc:
            errors.append((path, str(exc)))
            continue
        for bad, message in errors:  # kept for a look, and out of the way of the next rotation
            os.replace(bad, bad.with_name(bad.name + ".corrupt"))
            say(f"{message}; moved it to {bad.name}.corrupt and resuming from the previous checkpoint "
                f"{path} (live step {state['live_steps']})")
        return state
    if errors:
        raise CheckpointError("no readable training state to resume: " + "; ".join(m for _, m in errors))
    return None


def training_state_exists(checkpoints: Path) -> bool:
    return any((Path(checkpoints) / name).is_file() for name in ("latest.pt", "previous.pt"))


def find_checkpoint(path_or_run_dir) -> Path:
    """A checkpoint file as given, or a run directory's final.pt, else its latest.pt."""
    path = Path(path_or_run_dir)
    if path.is_file():
        return path
    if path.is_dir():
        for candidate in (path / "final.pt", path / "checkpoints" / "latest.pt", path / "checkpoints" / "previous.pt"):
            if candidate.is_file():
                return candidate
        raise FileNotFoundError(f"{path} has neither final.pt nor checkpoints/latest.pt: is it a run directory?")
    raise FileNotFoundError(f"{path} is neither a checkpoint file nor a run directory")


def model_state(state: dict) -> dict:
    """The network's weights from either kind of checkpoint."""
    return state["model"] if "model" in state else state["ppo"]["model"]
