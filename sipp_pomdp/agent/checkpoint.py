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
import pickle
import warnings
from pathlib import Path

from sipp_pomdp.files import WriteError, atomic_write

FORMAT = 1


class CheckpointError(ValueError):
    """A file that is not a readable sipp-pomdp checkpoint, or one that could not be written."""


def save(obj: dict, path: Path, keep_previous: Path | None = None) -> None:
    """Write ``obj`` to ``path`` atomically; with ``keep_previous``, the file it replaces
    becomes that one (so the last two are kept). On any error (a full disk, a read-only
    folder) no partial file is left and CheckpointError says how much space was needed."""
    import torch  # here: --help imports this module (through run.rundir) and must not load torch

    buffer = io.BytesIO()
    torch.save(obj, buffer)
    try:
        atomic_write(path, buffer.getvalue(), keep_previous=keep_previous)
    except WriteError as exc:
        raise CheckpointError(str(exc)) from None


def load(path: Path, map_location="cpu") -> dict:
    """A checkpoint's dict; CheckpointError (one line, naming the file) for anything else."""
    import torch  # here: --help imports this module (through run.rundir) and must not load torch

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
