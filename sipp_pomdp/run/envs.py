"""A run config's ``env`` section -> factories of frame-stacked single envs, and seeds.

Each factory gives what one sub-env of ``sipp_pomdp.envs.make_vector_env``
would be: the arena env wrapped in ``FrameStackObservation(env, k,
padding_type="reset")``; an Atari game under its protocol; or any
Gymnasium pixel env at 84x84, stacked the same way (sipp_pomdp.gym_pixels). The agent steps them one by one (see slots.py).

Seeds: training episodes start from seeds drawn in [0, 2**31); evaluation
uses the fixed seeds ``EVAL_SEED_BASE + k`` >= 2**31, so the two never meet.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Callable

import gymnasium as gym
import numpy as np

from sipp_pomdp.atari import make_atari_env
from sipp_pomdp.envs import FRAME_STACK
from sipp_pomdp.envs import make_env as make_arena_env
from sipp_pomdp.gym_pixels import make_gym_env
from sipp_pomdp.run.approach import Approach, tracks_approach
from sipp_pomdp.run.config import ENV_KINDS

EVAL_SEED_BASE = 2**31
# The keys of a config's env section that are ArenaEnv keyword arguments (train, evaluate and record
# all pass these; frame_stack is the wrapper's; a key set to null is left at ArenaEnv's default).
ENV_KEYS = ("frame_skip", "decision_period", "size", "reward", "max_steps", "quality", "arena_index", "lenient")


def arena_kwargs(env_config: dict) -> dict:
    """The ArenaEnv keyword arguments of a config's env section."""
    return {k: env_config[k] for k in ENV_KEYS if env_config.get(k) is not None}


def check_kind(kind: str) -> None:
    """A ValueError for an env kind the factory cannot build."""
    if kind not in ENV_KINDS:
        raise ValueError(f"unknown env kind {kind!r}; expected " + " or ".join(map(repr, ENV_KINDS)))


def make_env(env_config: dict, render_mode: str | None = None):
    """One frame-stacked env for ``env_config`` (a module-level function, so
    factories pickle into env worker processes)."""
    kind, name = env_config["kind"], env_config["name"]
    check_kind(kind)
    if kind == "arena":
        env = EpisodeApproach(make_arena_env(name, render_mode=render_mode, **arena_kwargs(env_config)))
        return gym.wrappers.FrameStackObservation(env, env_config.get("frame_stack") or FRAME_STACK,
                                                  padding_type="reset")
    if kind == "gym":
        return make_gym_env(name, env_config.get("kwargs"), env_config.get("frame_stack") or FRAME_STACK, render_mode)
    return make_atari_env(name)


class EpisodeApproach(gym.Wrapper):
    """How near each arena episode came to its goal, in the info of its last step: ``highest`` (the
    agent base's greatest height), ``closest_to_goal`` (its least distance to a good goal's base) and
    ``goal_height`` (run/approach.py), which evaluate reports and training's metrics.csv logs, so that
    a policy that climbs or nears the goal without reaching it shows (goal on wall, issue 50)."""

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self.approach = Approach(info) if tracks_approach(info) else None
        return obs, info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        if self.approach is not None:
            self.approach.update(info)
            if terminated or truncated:
                info = {**info, **self.approach.result()}
        return obs, reward, terminated, truncated, info


def make_env_fn(env_config: dict, render_mode: str | None = None) -> Callable:
    """A picklable zero-argument factory of one frame-stacked env."""
    check_kind(env_config["kind"])  # here, not in an env worker
    return functools.partial(make_env, dict(env_config), render_mode)


def make_env_fns(env_config: dict, num_envs: int, render_mode: str | None = None) -> list[Callable]:
    return [make_env_fn(env_config, render_mode) for _ in range(num_envs)]


def training_seeds(seed: int, num_envs: int, start: int = 0) -> list[int]:
    """Reset seeds of the env slots of run ``seed``, its ``start``-th (re)start.
    A resumed run (start = 1, 2, ...) draws fresh episodes rather than repeating them."""
    state = np.random.SeedSequence([int(seed), int(start)]).generate_state(num_envs, dtype=np.uint32)
    return [int(s) % EVAL_SEED_BASE for s in state]


def evaluation_seeds(episodes: int) -> list[int]:
    return [EVAL_SEED_BASE + k for k in range(episodes)]


@dataclass(frozen=True)
class GoalCells:
    """Where a state env's ``desired_goal`` sits in its flattened observation, and the grid its goals
    are counted on: a maze's cells (Gymnasium-Robotics: cell (i, j) has its centre at
    ((j + 0.5) s - W s / 2, H s / 2 - (i + 0.5) s), and a goal is a centre plus noise of up to 0.25 s),
    or squares of side 1 where the env has no maze."""

    goal: slice
    scale: float = 1.0
    x_offset: float = 0.0  # W / 2: the map's half-width in cells
    y_offset: float = 0.0  # H / 2

    def count(self, episodes) -> int:
        """How many distinct goal cells the episodes' first observations hold."""
        cells = set()
        for e in episodes:
            x, y = e.frames[0].reshape(-1)[self.goal][:2]
            cells.add((int(np.floor(x / self.scale + self.x_offset)), int(np.floor(self.y_offset - y / self.scale))))
        return len(cells)


def goal_cells(env_config: dict) -> GoalCells | None:
    """The GoalCells of a gym state env whose Dict observation names a ``desired_goal`` (FlattenObservation
    concatenates the Dict's keys in the space's order), else None. Makes the env once."""
    if env_config["kind"] != "gym" or (env_config.get("frame_stack") or FRAME_STACK) != 1:
        return None
    from sipp_pomdp.gym_pixels import _make  # here: it imports the env packages

    env = _make(env_config["name"], dict(env_config.get("kwargs") or {}))
    try:
        space = env.observation_space
        if not isinstance(space, gym.spaces.Dict) or "desired_goal" not in space.spaces:
            return None
        start = 0
        for key, sub in space.spaces.items():
            size = int(np.prod(sub.shape))
            if key == "desired_goal":
                break
            start += size
        maze = getattr(env.unwrapped, "maze", None)
        if maze is None:
            return GoalCells(slice(start, start + size))
        return GoalCells(slice(start, start + size), float(maze.maze_size_scaling), maze.map_width / 2,
                         maze.map_length / 2)
    finally:
        env.close()
