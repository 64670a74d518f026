"""Making arena envs: by task name, arena file, or Gymnasium id; single or vector.

A task is named by its file stem in the packaged ``arenas/`` folder (``goal``,
``goal_tunnel``, ...); anything else is taken as a path to an Animal-AI file.
"""

from __future__ import annotations

from pathlib import Path

import gymnasium

from sipp_pomdp.data import data_dir
from sipp_pomdp.registration import ARENA_ID, TASK_IDS

TASKS = dict(TASK_IDS)
FRAME_STACK = 4


def packaged_arenas() -> dict[str, Path]:
    """Arena files shipped with the package, by stem."""
    return {p.stem: p for p in sorted(data_dir("arenas").glob("*.y*ml"))}


def resolve_arena(name_or_path) -> Path:
    """A path to an arena file from a task name or a path; a clear error otherwise."""
    path = Path(name_or_path)
    if path.is_file():
        return path
    shipped = packaged_arenas()
    if str(name_or_path) in shipped:
        return shipped[str(name_or_path)]
    raise FileNotFoundError(
        f"no arena file or task named {str(name_or_path)!r}; tasks: {', '.join(sorted(shipped))}; "
        "or give the path of an Animal-AI arena file"
    )


def make_task_env(task: str, **kwargs):
    from sipp_pomdp.arena.env import ArenaEnv

    return ArenaEnv(resolve_arena(task), **kwargs)


def make_env(name_or_path, **kwargs) -> gymnasium.Env:
    """One arena env (84x84x3 uint8 frames, Discrete(9)), wrapped by Gymnasium's checks."""
    if str(name_or_path) in TASKS:
        return gymnasium.make(TASKS[str(name_or_path)], **kwargs)
    return gymnasium.make(ARENA_ID, arena=str(resolve_arena(name_or_path)), **kwargs)


def _stacked_env_fn(name_or_path, frame_stack: int, kwargs: dict):
    def make():
        env = make_env(name_or_path, **kwargs)
        if frame_stack > 1:
            env = gymnasium.wrappers.FrameStackObservation(env, frame_stack, padding_type="reset")
        return env

    return make


def make_vector_env(name_or_path, num_envs: int, seed: int | None = None, frame_stack: int = FRAME_STACK,
                    vectorization: str = "async", **kwargs) -> gymnasium.vector.VectorEnv:
    """N copies, each stacking its last ``frame_stack`` frames: obs (N, 4, 84, 84, 3) uint8.

    ``async`` runs each copy in its own process (started by forkserver, so no GL
    state is inherited); ``sync`` steps them in this process. Copy i is seeded
    ``seed + i`` at the first reset when ``seed`` is given.
    """
    if num_envs < 1:
        raise ValueError("num_envs must be >= 1")
    resolve_arena(name_or_path)  # fail here, not in a worker
    fns = [_stacked_env_fn(name_or_path, frame_stack, kwargs) for _ in range(num_envs)]
    if vectorization == "sync":
        venv = gymnasium.vector.SyncVectorEnv(fns)
    elif vectorization == "async":
        venv = gymnasium.vector.AsyncVectorEnv(fns, context="forkserver")
    else:
        raise ValueError(f"vectorization must be 'sync' or 'async', got {vectorization!r}")
    if seed is not None:
        venv._sipp_seed = seed  # noqa: SLF001 - read by callers that want the first reset seeded
    return venv
