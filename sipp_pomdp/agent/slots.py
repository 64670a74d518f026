"""Env slots: N frame-stacked envs stepped one by one, so that one can pause.

Why not a Gymnasium vector env: a vector env steps every sub-env at once,
but REPLAY needs a slot's live env to stand still while that slot plays back
a stored episode (the replayed steps are not interactions). Stepping all
envs and discarding the paused ones' transitions would waste renders and
change the env's episodes. So each slot owns a single env (the same
``FrameStackObservation(env, 4, padding_type="reset")`` the vector env would
hold) and is stepped only when it acts. When an episode ends the env resets
at once (Gymnasium's same-step autoreset): the final observation is returned
beside the next episode's first one, which waits, untouched, while the slot
replays.

Stepping is sequential in this process; on these 2-core machines the learner,
not the env, sets the pace (DESIGN.md).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

import gymnasium as gym
import numpy as np


@dataclass
class SlotStep:
    obs: np.ndarray              # the observation to act on next (the reset obs after an episode ended)
    reward: float
    terminated: bool
    truncated: bool
    final_obs: np.ndarray | None  # the episode's last observation when it ended, else None
    info: dict[str, Any]          # the step's info (the final step's info when it ended)

    @property
    def ended(self) -> bool:
        return self.terminated or self.truncated


class EnvSlots:
    """A list of single envs with per-slot ``step`` and same-step autoreset."""

    def __init__(self, env_fns: list[Callable[[], gym.Env]]):
        if not env_fns:
            raise ValueError("need at least one env")
        self.envs = [fn() for fn in env_fns]
        self.single_observation_space = self.envs[0].observation_space
        self.single_action_space = self.envs[0].action_space
        if not isinstance(self.single_action_space, gym.spaces.Discrete):
            raise ValueError(f"PPO here needs a Discrete action space, got {self.single_action_space}")

    @property
    def num_envs(self) -> int:
        return len(self.envs)

    def reset(self, seeds: list[int]) -> np.ndarray:
        """Reset every env with its own seed -> stacked observations (N, *obs_shape)."""
        return np.stack([env.reset(seed=int(s))[0] for env, s in zip(self.envs, seeds)])

    def step(self, i: int, action: int) -> SlotStep:
        obs, reward, terminated, truncated, info = self.envs[i].step(int(action))
        if not (terminated or truncated):
            return SlotStep(obs, float(reward), False, False, None, info)
        next_obs, _ = self.envs[i].reset()
        return SlotStep(next_obs, float(reward), bool(terminated), bool(truncated), obs, info)

    def close(self) -> None:
        for env in self.envs:
            env.close()
