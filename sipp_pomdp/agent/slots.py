"""What the learner needs of the env slots it is handed, as a Protocol.

The slots themselves (sipp_pomdp.vector.slots: in this process or shared with
worker processes) sit beside the envs, and the run layer builds them; PPO only
steps them. Naming the interface here lets agent/ say what it needs without
importing the package that starts processes and touches envs, and lets the
learner train on any object that fits (a test's fake, someone else's envs).
"""

from __future__ import annotations

from typing import Any, Protocol

import gymnasium as gym
import numpy as np


class SlotStep(Protocol):
    """One slot's step, with same-step autoreset: ``obs`` is the next episode's first
    observation when the episode ended, ``final_obs`` the ended one's last (else None)."""

    obs: np.ndarray
    reward: float
    terminated: bool
    truncated: bool
    final_obs: np.ndarray | None
    info: dict[str, Any]

    @property
    def ended(self) -> bool: ...


class Slots(Protocol):
    """N envs a learner steps slot by slot, so that a slot can pause (REPLAY replays meanwhile)."""

    num_envs: int
    workers: int  # env worker processes besides this one: the learner's forward leaves them their cores
    single_observation_space: gym.spaces.Space
    single_action_space: gym.spaces.Discrete

    def reset(self, seeds: list[int | None]) -> np.ndarray:
        """Reset every env with its own seed -> stacked observations (N, *obs_shape)."""

    def step_many(self, actions: dict[int, int]) -> dict[int, SlotStep]:
        """Step only the slots in ``actions`` (slot -> action); the others stay paused."""

    def close(self) -> None: ...
