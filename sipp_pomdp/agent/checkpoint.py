"""Checkpoints: written atomically, read with ``torch.load(weights_only=True)``.

Two kinds, both dicts of tensors and plain Python:

- ``model`` (``checkpoints/step_*.pt``, ``final.pt``): the network and the
  config it was trained with; enough to evaluate or record.
- ``training_state`` (``checkpoints/latest.pt``): additionally the optimiser,
  RNG states, imitation buffer, RND statistics and counters; what --resume reads.
"""

from __future__ import annotations

import os
from pathlib import Path

FORMAT = 1


def atomic_write_bytes(path: Path, write) -> None:
    """Write through ``write(file)`` to a temp file beside ``path``, fsync, then rename over it."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    with open(tmp, "wb") as f:
        write(f)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    dir_fd = os.open(path.parent, os.O_RDONLY)
    try:
        os.fsync(dir_fd)
    finally:
        os.close(dir_fd)


def atomic_write_text(path: Path, text: str) -> None:
    atomic_write_bytes(path, lambda f: f.write(text.encode()))


def save(obj: dict, path: Path) -> None:
    import torch

    atomic_write_bytes(path, lambda f: torch.save(obj, f))


def load(path: Path, map_location="cpu") -> dict:
    import torch

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no checkpoint at {path}")
    state = torch.load(path, map_location=map_location, weights_only=True)
    if not isinstance(state, dict) or state.get("format") != FORMAT:
        raise ValueError(f"{path} is not a sipp-pomdp checkpoint (format {FORMAT})")
    return state


def find_checkpoint(path_or_run_dir) -> Path:
    """A checkpoint file as given, or a run directory's final.pt, else its latest.pt."""
    path = Path(path_or_run_dir)
    if path.is_file():
        return path
    if path.is_dir():
        for candidate in (path / "final.pt", path / "checkpoints" / "latest.pt"):
            if candidate.is_file():
                return candidate
        raise FileNotFoundError(f"{path} has neither final.pt nor checkpoints/latest.pt: is it a run directory?")
    raise FileNotFoundError(f"{path} is neither a checkpoint file nor a run directory")


def model_state(state: dict) -> dict:
    """The network's weights from either kind of checkpoint."""
    return state["model"] if "model" in state else state["ppo"]["model"]
