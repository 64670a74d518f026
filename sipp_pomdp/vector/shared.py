"""A Gymnasium vector env that steps its copies as ``train`` does: a share in this process.

Gymnasium's ``AsyncVectorEnv`` gives each copy a process and waits in the main
process while they step; with steps under a millisecond, the round trips, the
wake-ups and the idle main process cost more than a second core gives (issue 12:
an AsyncVectorEnv of 2 stepped 0.6-1.1x as fast as one process on 2 cores).
``SharedVectorEnv`` uses training's env slots (``sipp_pomdp.vector.slots``):
this process steps one block of copies while one worker per remaining core
steps each other block, several copies per message.

Autoreset is Gymnasium's same-step mode (``AutoresetMode.SAME_STEP``): when a
copy's episode ends, the step returns the next episode's first observation,
with the last one in ``infos["final_obs"]`` and the last step's info in
``infos["final_info"]``; the other info keys are the reset's, as Gymnasium's
``SyncVectorEnv(..., autoreset_mode=AutoresetMode.SAME_STEP)`` gives them. The
action space must be discrete (as the arenas' is).
"""

from __future__ import annotations

from typing import Any, Callable

import gymnasium
import numpy as np
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

from sipp_pomdp.vector.slots import default_env_workers, make_slots


class SharedVectorEnv(gymnasium.vector.VectorEnv):
    """``len(env_fns)`` copies: a share stepped here, the rest in ``workers`` processes
    (default: one per core besides this one; 0 steps every copy here)."""

    metadata = {"autoreset_mode": AutoresetMode.SAME_STEP}

    def __init__(self, env_fns: list[Callable[[], gymnasium.Env]], workers: int | None = None):
        self.slots = make_slots(env_fns, default_env_workers(len(env_fns)) if workers is None else workers)
        self.num_envs = self.slots.num_envs
        self.single_observation_space = self.slots.single_observation_space
        self.single_action_space = self.slots.single_action_space
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)

    def reset(self, *, seed: int | list[int | None] | None = None,
              options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        """As Gymnasium's vector envs: an int seeds copy i with ``seed + i``, a list one each."""
        if options:
            raise ValueError("SharedVectorEnv.reset takes no options (the arenas take none)")
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, int):
            seeds = [seed + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"got {len(seeds)} seeds for {self.num_envs} envs")
        super().reset(seed=seed if isinstance(seed, int) else None)
        obs, reset_infos = self.slots.reset_with_infos(seeds)
        infos: dict[str, Any] = {}
        for i, info in enumerate(reset_infos):
            infos = self._add_info(infos, info, i)
        return obs, infos

    def step(self, actions) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        actions = np.asarray(actions)
        if actions.shape != (self.num_envs,):
            raise ValueError(f"expected {self.num_envs} actions, got an array of shape {actions.shape}")
        stepped = self.slots.step_many({i: int(a) for i, a in enumerate(actions)})
        steps = [stepped[i] for i in range(self.num_envs)]
        infos: dict[str, Any] = {}
        for i, step in enumerate(steps):
            if step.ended:
                infos = self._add_info(infos, {"final_obs": step.final_obs, "final_info": step.info}, i)
                infos = self._add_info(infos, step.reset_info, i)
            else:
                infos = self._add_info(infos, step.info, i)
        return (np.stack([step.obs for step in steps]),
                np.array([step.reward for step in steps], dtype=np.float64),
                np.array([step.terminated for step in steps], dtype=np.bool_),
                np.array([step.truncated for step in steps], dtype=np.bool_),
                infos)

    def close_extras(self, **kwargs) -> None:
        self.slots.close()
