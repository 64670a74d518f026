"""Making arena envs: by task name, arena file, or Gymnasium id; single or vector.

A task is named by its file stem in the packaged ``arenas/`` folder (``goal``,
``goal_tunnel``, ...); anything else is taken as a path to an Animal-AI file.
"""

from __future__ import annotations

import gymnasium

from sipp_pomdp.arena.env import ArenaEnv
from sipp_pomdp.arena.files import packaged_arenas, resolve_arena  # noqa: F401 - part of this module's face
from sipp_pomdp.registration import ARENA_ID, TASK_IDS
from sipp_pomdp.vector import SharedVectorEnv

TASKS = dict(TASK_IDS)
FRAME_STACK = 4


def make_task_env(task: str, **kwargs):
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


def make_vector_env(name_or_path, num_envs: int, frame_stack: int = FRAME_STACK,
                    vectorization: str = "async", **kwargs) -> gymnasium.vector.VectorEnv:
    """N copies, each stacking its last ``frame_stack`` frames: obs (N, 4, 84, 84, 3) uint8.

    ``async`` runs each copy in its own process (Gymnasium's AsyncVectorEnv, started
    by forkserver, so no GL state is inherited); ``sync`` steps them in this process;
    ``shared`` steps a share here and the rest in one worker per remaining core, with
    same-step autoreset (sipp_pomdp.vector.SharedVectorEnv: the fastest on few cores).
    Seed them at the first reset: ``venv.reset(seed=s)`` seeds copy i with ``s + i``.
    """
    if num_envs < 1:
        raise ValueError("num_envs must be >= 1")
    resolve_arena(name_or_path)  # fail here, not in a worker
    fns = [_stacked_env_fn(name_or_path, frame_stack, kwargs) for _ in range(num_envs)]
    if vectorization == "sync":
        venv = gymnasium.vector.SyncVectorEnv(fns)
    elif vectorization == "async":
        venv = gymnasium.vector.AsyncVectorEnv(fns, context="forkserver")
    elif vectorization == "shared":
        venv = SharedVectorEnv(fns)
    else:
        raise ValueError(f"vectorization must be 'sync', 'async' or 'shared', got {vectorization!r}")
    return venv
