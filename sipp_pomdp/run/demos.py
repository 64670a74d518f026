"""Recorded episodes for REPLAY's imitation buffer: a scripted controller's successes, saved to a file
that a run's ``replay.seed_episodes`` puts in the buffer when training starts.

This is what PPO+D's demonstrations are (Libardi et al. 2021: a buffer seeded with human
episodes), and what issue 50 asks of goal on wall: would REPLAY learn the route if it had successes
to replay? The episodes are recorded through the training env of the run's config (the same
frame-skip, size and frame stack), stored as the buffer stores a live episode (the newest frame of
each observation, the actions, the raw rewards; agent/imitation.py), and checked against the run's
env when they are loaded, so a file recorded for one env is never replayed in another.

    sipp-pomdp demos --task goal_on_wall --episodes 10 --out demos/goal_on_wall.pt
    sipp-pomdp train --task goal_on_wall --agent sipp_replay --set replay.seed_episodes=demos/goal_on_wall.pt
"""

from __future__ import annotations

import dataclasses
import io
import sys
from pathlib import Path

import numpy as np
import torch

from sipp_pomdp.agent.imitation import Episode, EpisodeRecorder, episode_from_state, episode_state
from sipp_pomdp.arena.scripted import WaypointController, task_route
from sipp_pomdp.files import atomic_write
from sipp_pomdp.run.envs import make_env

FORMAT = "sipp-pomdp episodes 1"
DEMO_SEED_BASE = 2**30  # scripted episodes' reset seeds: DEMO_SEED_BASE + k (training draws from all of [0, 2**31))


class DemoError(ValueError):
    """A demonstrations file that cannot seed this run (missing, of another format or env)."""


def record_scripted(env_config: dict, episodes: int, first_seed: int = DEMO_SEED_BASE,
                    max_tries: int | None = None, progress: bool = True) -> tuple[list[Episode], list[int]]:
    """``episodes`` successful episodes of the scripted route controller (arena/scripted.py) on the
    task of ``env_config`` -> (episodes, their reset seeds). A reset the controller fails from is
    skipped (and counted on stderr), so every stored episode is a success."""
    if env_config["kind"] != "arena":
        raise DemoError(f"scripted demonstrations exist for the five arena tasks, not for a {env_config['kind']} env")
    env = make_env(env_config)
    task = env_config["name"]
    kept, seeds, failed = [], [], 0
    max_tries = max_tries or 5 * episodes
    try:
        for k in range(max_tries):
            if len(kept) == episodes:
                break
            seed = first_seed + k
            obs, _ = env.reset(seed=seed)
            arena = env.unwrapped
            controller = WaypointController(task_route(task, arena))
            recorder = EpisodeRecorder()
            recorder.start(obs)
            info, terminated = {}, False
            while True:
                action = controller.act(arena)
                obs, reward, terminated, truncated, info = env.step(action)
                recorder.step(action, reward, obs)
                if terminated or truncated:
                    break
            if info.get("success"):
                episode = recorder.finish(terminated=terminated)  # its frames a view of the recorder's array
                kept.append(dataclasses.replace(episode, frames=episode.frames.copy()))
                seeds.append(seed)
            else:
                failed += 1
            if progress:
                print(f"demos: {task}: {len(kept)}/{episodes} successes ({failed} resets failed)", file=sys.stderr)
    finally:
        env.close()
    if len(kept) < episodes:
        raise DemoError(f"the scripted controller succeeded in {len(kept)} of {max_tries} episodes of {task}, "
                        f"fewer than the {episodes} asked for")
    return kept, seeds


def save_episodes(path, episodes: list[Episode], env_config: dict, seeds: list[int], source: str) -> None:
    """Write the episodes atomically, with the env they were recorded in (loadable with weights_only=True)."""
    buffer = io.BytesIO()
    torch.save({"format": FORMAT, "env": dict(env_config), "source": source, "seeds": list(seeds),
                "episodes": [episode_state(e) for e in episodes]}, buffer)
    atomic_write(path, buffer.getvalue())


def load_episodes(path, env_config: dict) -> list[Episode]:
    """The episodes of a demonstrations file, refused unless they were recorded in ``env_config``'s env."""
    path = Path(path)
    if not path.is_file():
        raise DemoError(f"replay.seed_episodes: {path}: no such file (write one with `sipp-pomdp demos`)")
    try:
        data = torch.load(path, weights_only=True)
    except Exception as exc:  # a truncated or foreign file
        raise DemoError(f"replay.seed_episodes: {path} is not a demonstrations file ({exc})") from exc
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise DemoError(f"replay.seed_episodes: {path} is not a {FORMAT!r} file")
    recorded = data["env"]
    differ = sorted(k for k in set(recorded) | set(env_config) if recorded.get(k) != env_config.get(k))
    if differ:
        raise DemoError(f"replay.seed_episodes: {path} was recorded in another env: "
                        + ", ".join(f"{k} {recorded.get(k)!r} there, {env_config.get(k)!r} here" for k in differ))
    episodes = [episode_from_state(e) for e in data["episodes"]]
    if not episodes:
        raise DemoError(f"replay.seed_episodes: {path} holds no episodes")
    return episodes


def describe(episodes: list[Episode]) -> str:
    lengths = np.array([len(e) for e in episodes])
    returns = np.array([e.ret for e in episodes])
    return (f"{len(episodes)} episodes, length {lengths.min()}-{lengths.max()} (mean {lengths.mean():.0f}), "
            f"return {returns.min():g}-{returns.max():g}")
