"""`sipp-pomdp evaluate RUN_DIR|CHECKPOINT`: success rate on fixed seeds.

Episode k starts from reset seed ``2**31 + k`` (training seeds lie below
2**31, so evaluation never replays a training start), and its actions are
sampled from a generator seeded by the same number, so the same checkpoint
and episode count always give the same figure, however many envs run side by
side. The success rate comes with a 95% Wilson score interval; on Atari the
mean raw score with a normal-approximation 95% interval. For arena files with
a pass mark, the pass rate per arena.

On the arenas each episode also records how near it came (``Approach``): its
closest approach to the goal and the highest point the agent reached. A binary
reward says only that a policy never succeeds; these say how far it got, for
example whether it ever climbed onto goal_on_wall's wall.
"""

from __future__ import annotations

import json
import math
import warnings
from pathlib import Path

import numpy as np
from tqdm import tqdm

from sipp_pomdp.arena.config import ArenaFileError, load_arena_config
from sipp_pomdp.atari import make_atari_env
from sipp_pomdp.files import atomic_write
from sipp_pomdp.run.approach import APPROACH_KEYS
from sipp_pomdp.run.envs import evaluation_seeds, make_env_fns

Z95 = 1.959963984540054


class RandomPolicy:
    """Uniform random actions over ``num_actions`` (the arenas' 9 by default), or uniform within
    a Box ``action_space``'s bounds; has the act() of a loaded policy, reproducible per episode
    through ``rngs`` (one generator per row)."""

    def __init__(self, num_actions: int = 9, seed: int | None = 0, action_space=None):
        self.num_actions = num_actions
        self.box = action_space if action_space is not None and hasattr(action_space, "low") else None
        if action_space is not None and self.box is None:
            self.num_actions = int(action_space.n)
        self.rng = np.random.default_rng(seed)

    def _one(self, rng: np.random.Generator):
        if self.box is not None:
            return rng.uniform(self.box.low, self.box.high).astype(np.float32)
        return int(rng.integers(self.num_actions))

    def act(self, obs, deterministic: bool = False, rngs=None) -> np.ndarray:
        if rngs is None:
            if self.box is None:
                return self.rng.integers(self.num_actions, size=len(obs))
            return np.stack([self._one(self.rng) for _ in range(len(obs))])
        return np.array([self._one(r) for r in rngs])


def random_gym_policy(env_id: str) -> tuple[RandomPolicy, dict]:
    """(a random policy over the env's actions, the env config train --gym would give it): a
    state env takes a stack of one, a pixel env the stack of 4 (sipp_pomdp.gym_pixels)."""
    import gymnasium as gym

    from sipp_pomdp.gym_pixels import UnsupportedEnv, default_frame_stack, make_gym_env

    try:
        frame_stack = default_frame_stack(env_id)
        env = make_gym_env(env_id, None, frame_stack)
    except gym.error.Error as exc:  # an unknown id, a missing module
        raise UnsupportedEnv(f"--gym {env_id}: {exc}") from None
    try:
        return (RandomPolicy(action_space=env.action_space),
                {"env": {"kind": "gym", "name": env_id, "kwargs": {}, "frame_stack": frame_stack}})
    finally:
        env.close()


def random_atari_policy(game: str) -> RandomPolicy:
    """Uniform actions over ``game``'s minimal action set (what the agents choose from)."""
    env = make_atari_env(game)
    try:
        return RandomPolicy(int(env.action_space.n))
    finally:
        env.close()


GOAL_LEVEL_TOLERANCE = 0.25  # arena units below the goal's base that still count as at its height
RAISED_GOAL = 0.5  # a goal whose base is this far above the floor is raised (on a wall, a platform)


def run_competition(policy, env_config: dict, files, episodes: int | None = None, num_envs: int = 8,
                    deterministic: bool = False, lenient: bool = False, output=None) -> int:
    """Every arena of every file, scored against its pass mark: the competition's pass rate;
    ``episodes`` per arena (default 1); the results also go to the JSON file ``output``."""
    per_arena = episodes or 1
    # Animal-AI scoring and each arena's own time limit, whatever the agent trained with.
    env_config = {**env_config, "reward": "animalai", "max_steps": None}
    rows, failures = [], []
    for n, path in enumerate(files, 1):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore" if lenient else "error")
                arenas = load_arena_config(path, lenient=lenient).arenas
        except (ArenaFileError, UserWarning) as exc:
            failures.append((path, str(exc)))
            print(f"[{n}/{len(files)}] {path}: FAIL {exc}")
            continue
        for arena in arenas:
            config = {**env_config, "name": str(Path(path).resolve()), "arena_index": arena.index,
                      "lenient": lenient}
            with warnings.catch_warnings():  # the skipped types were reported above, or refused
                warnings.simplefilter("ignore")
                result = evaluate(policy, config, per_arena, min(num_envs, per_arena),
                                  deterministic)["summary"]
            passed = result.get("pass_by_arena", {}).get(str(arena.index), {"passed": 0, "episodes": per_arena})
            rows.append({"file": str(path), "arena": arena.index, "pass_mark": arena.pass_mark,
                         "mean_score": result["mean_return"], "passed": passed["passed"], "episodes": per_arena})
            print(f"[{n}/{len(files)}] {path} arena {arena.index}: score {result['mean_return']:.3f} "
                  f"(pass mark {arena.pass_mark}), passed {passed['passed']}/{per_arena}")
    played = sum(r["episodes"] for r in rows)
    passed_total = sum(r["passed"] for r in rows)
    print(f"\npass rate: {passed_total}/{played} = {passed_total / max(played, 1):.3f} over {len(rows)} arenas in "
          f"{len(files) - len(failures)} files; {len(failures)} files failed to load")
    if output:
        atomic_write(Path(output), json.dumps({"arenas": rows, "failures": [
            {"file": str(f), "error": e} for f, e in failures], "pass_rate": passed_total / max(played, 1)},
            indent=2) + "\n")
    return 1 if failures else 0


def wilson_interval(successes: int, n: int, z: float = Z95) -> tuple[float, float]:
    """Wilson score interval for a binomial proportion (good at 0% and 100% too)."""
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return (max(0.0, centre - half), min(1.0, centre + half))


def evaluate(policy, env_config: dict, episodes: int, num_envs: int = 8, deterministic: bool = False,
             progress: bool = False) -> dict:
    """Play ``episodes`` episodes with the fixed evaluation seeds -> results and summary."""
    seeds = evaluation_seeds(episodes)
    envs = [fn() for fn in make_env_fns(env_config, min(num_envs, episodes))]
    results: list[dict | None] = [None] * episodes
    slot_episode = [-1] * len(envs)
    obs = [None] * len(envs)
    rngs = [None] * len(envs)
    returns = np.zeros(len(envs))
    lengths = np.zeros(len(envs), dtype=np.int64)
    next_episode = 0

    recurrent = getattr(policy, "recurrent", False)  # a hidden state per slot, zero at each episode's start

    def begin(i: int) -> None:
        nonlocal next_episode
        if recurrent:
            policy.reset(i)
        slot_episode[i] = next_episode
        if next_episode < episodes:
            obs[i], _ = envs[i].reset(seed=seeds[next_episode])
            rngs[i] = np.random.default_rng(seeds[next_episode])
            returns[i], lengths[i] = 0.0, 0
        next_episode += 1

    bar = tqdm(total=episodes, desc="evaluate", unit="episode", disable=not progress, leave=False)
    try:
        for i in range(len(envs)):
            begin(i)
        while any(k < episodes for k in slot_episode):
            active = [i for i, k in enumerate(slot_episode) if k < episodes]
            extra = {"slots": active} if recurrent else {}
            actions = policy.act(np.stack([obs[i] for i in active]), deterministic=deterministic,
                                 rngs=[rngs[i] for i in active], **extra)
            for i, action in zip(active, actions):
                obs[i], reward, terminated, truncated, info = envs[i].step(action if np.ndim(action) else int(action))
                returns[i] += reward
                lengths[i] += 1
                if terminated or truncated:
                    results[slot_episode[i]] = {
                        "seed": seeds[slot_episode[i]], "return": float(returns[i]), "length": int(lengths[i]),
                        "success": bool(info["success"]) if "success" in info else None,
                        "passed": None if info.get("passed") is None else bool(info["passed"]),
                        "arena_index": None if info.get("arena_index") is None else int(info["arena_index"]),
                        # how near it came, from the arena env's last info (run/envs.py, EpisodeApproach)
                        **{k: info[k] for k in APPROACH_KEYS if k in info},
                    }
                    bar.update(1)
                    begin(i)
    finally:
        bar.close()
        for env in envs:
            env.close()
    return summarize(results, env_config, deterministic)


def summarize(results: list[dict], env_config: dict, deterministic: bool) -> dict:
    n = len(results)
    summary = {"env": env_config["name"], "episodes": n, "deterministic": deterministic,
               "seeds": [results[0]["seed"], results[-1]["seed"]]}
    rets = np.array([r["return"] for r in results])
    summary["mean_return"] = float(rets.mean())
    half = Z95 * rets.std(ddof=1) / math.sqrt(n) if n > 1 else float("nan")
    summary["return_ci95"] = [float(rets.mean() - half), float(rets.mean() + half)]
    if all(r["success"] is not None for r in results):
        wins = sum(r["success"] for r in results)
        summary["success_rate"] = wins / n
        summary["success_ci95"] = list(wilson_interval(wins, n))
    if results and all(r.get("closest_to_goal") is not None for r in results):  # every episode tracked
        summary["closest_to_goal_median"] = float(np.median([r["closest_to_goal"] for r in results]))
        summary["highest_median"] = float(np.median([r["highest"] for r in results]))
        if any(r["goal_height"] > RAISED_GOAL for r in results):
            up = sum(r["highest"] >= r["goal_height"] - GOAL_LEVEL_TOLERANCE for r in results)
            summary["reached_goal_height"] = up / n
            summary["reached_goal_height_ci95"] = list(wilson_interval(up, n))
    passed = [r for r in results if r["passed"] is not None]
    if passed:
        per_arena = {}
        for r in passed:
            entry = per_arena.setdefault(r["arena_index"], {"episodes": 0, "passed": 0})
            entry["episodes"] += 1
            entry["passed"] += int(r["passed"])
        summary["pass_by_arena"] = {str(k): {**v, "pass_rate": v["passed"] / v["episodes"]}
                                    for k, v in sorted(per_arena.items(), key=lambda kv: (kv[0] is None, kv[0]))}
    return {"summary": summary, "episodes": results}


def format_result(result: dict, source) -> str:
    s = result["summary"]
    lines = [f"{source} on {s['env']}: {s['episodes']} episodes, seeds {s['seeds'][0]}..{s['seeds'][1]}"
             f"{' (deterministic)' if s['deterministic'] else ''}"]
    if "success_rate" in s:
        lo, hi = s["success_ci95"]
        lines.append(f"success rate {s['success_rate']:.3f}  (95% Wilson CI {lo:.3f}-{hi:.3f})")
    lo, hi = s["return_ci95"]
    lines.append(f"mean return {s['mean_return']:.3f}  (95% CI {lo:.3f}-{hi:.3f})")
    if "closest_to_goal_median" in s:
        lines.append(f"closest approach to the goal: median {s['closest_to_goal_median']:.2f} units; "
                     f"highest point reached: median {s['highest_median']:.2f}")
    if "reached_goal_height" in s:
        lo, hi = s["reached_goal_height_ci95"]
        lines.append(f"reached the raised goal's height in {s['reached_goal_height']:.3f} of episodes  "
                     f"(95% Wilson CI {lo:.3f}-{hi:.3f})")
    for arena, v in s.get("pass_by_arena", {}).items():
        lines.append(f"arena {arena}: passed {v['passed']}/{v['episodes']} ({v['pass_rate']:.2f})")
    return "\n".join(lines)
