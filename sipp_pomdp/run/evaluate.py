"""`sipp-pomdp evaluate RUN_DIR|CHECKPOINT`: success rate on fixed seeds.

Episode k starts from reset seed ``2**31 + k`` (training seeds lie below
2**31, so evaluation never replays a training start), and its actions are
sampled from a generator seeded by the same number, so the same checkpoint
and episode count always give the same figure, however many envs run side by
side. The success rate comes with a 95% Wilson score interval; on Atari the
mean raw score with a normal-approximation 95% interval. For arena files with
a pass mark, the pass rate per arena.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import warnings
from pathlib import Path

import numpy as np
from tqdm import tqdm

from sipp_pomdp.agent import load_policy
from sipp_pomdp.arena.files import arena_files
from sipp_pomdp.arena.config import ArenaFileError, load_arena_config
from sipp_pomdp.atari import game_name, make_atari_env
from sipp_pomdp.envs import resolve_arena
from sipp_pomdp.files import atomic_write
from sipp_pomdp.run.envs import evaluation_seeds, make_env_fns

Z95 = 1.959963984540054


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("source", metavar="RUN_DIR|CHECKPOINT|random",
                        help="a run directory, a checkpoint (.pt), or 'random' (uniform actions; needs "
                             "--task, --arena or --atari)")
    parser.add_argument("--episodes", type=int, default=None,
                        help="episodes to play (default 100; with several arena files: per arena, default 1)")
    parser.add_argument("--num-envs", type=int, default=8, help="envs played side by side (default 8)")
    env = parser.add_mutually_exclusive_group()
    env.add_argument("--task", help="evaluate on this task instead of the one trained on")
    env.add_argument("--arena", metavar="FILE", nargs="+",
                     help="evaluate on these arena files or folders instead; with several files, every arena "
                          "of every file is played and scored against its pass mark, as in the competition")
    env.add_argument("--atari", metavar="GAME",
                     help="an ALE game under the run's protocol (with 'random': the random-policy baseline)")
    parser.add_argument("--lenient", action="store_true", help="skip unknown object types in arena files")
    parser.add_argument("--deterministic", action="store_true", help="take the most probable action")
    parser.add_argument("--device", default="cpu", help="torch device (default cpu)")
    parser.add_argument("--output", metavar="FILE.json", help="also write the results as JSON here")


class RandomPolicy:
    """Uniform random actions over ``num_actions`` (the arenas' 9 by default); has the act() of a
    loaded policy, reproducible per episode through ``rngs`` (one generator per row)."""

    def __init__(self, num_actions: int = 9, seed: int | None = 0):
        self.num_actions = num_actions
        self.rng = np.random.default_rng(seed)

    def act(self, obs, deterministic: bool = False, rngs=None) -> np.ndarray:
        if rngs is None:
            return self.rng.integers(self.num_actions, size=len(obs))
        return np.array([int(r.integers(self.num_actions)) for r in rngs])


def run(args: argparse.Namespace) -> int:
    from sipp_pomdp.cli import check_output_path  # cli imports this module: a real cycle

    if (args.episodes is not None and args.episodes < 1) or args.num_envs < 1:
        print("sipp-pomdp evaluate: error: --episodes and --num-envs must be >= 1", file=sys.stderr)
        return 2
    if args.output:
        check_output_path(args.output, "--output")  # before the evaluation, not after it
    if args.task:
        resolve_arena(args.task)  # a misspelt task fails in one line here, not in an env worker
    if args.source == "random":
        if not (args.task or args.arena or args.atari):
            print("sipp-pomdp evaluate: error: 'random' needs --task, --arena or --atari", file=sys.stderr)
            return 2
        if args.atari:
            try:
                policy, config = _random_atari_policy(args.atari), {"env": {"kind": "atari", "name": args.atari}}
            except ValueError as exc:
                print(f"sipp-pomdp evaluate: error: {exc}", file=sys.stderr)
                return 2
        else:
            policy, config = RandomPolicy(), {"env": {"kind": "arena", "name": args.task or ""}}
    else:
        try:
            policy, config = load_policy(args.source, device=args.device)
        except (FileNotFoundError, ValueError) as exc:
            print(f"sipp-pomdp evaluate: error: {exc}", file=sys.stderr)
            return 2
    env_config = dict(config["env"])
    if args.atari and args.source != "random":
        if env_config["kind"] != "atari":
            print("sipp-pomdp evaluate: error: --atari only for agents trained on Atari", file=sys.stderr)
            return 2
        if game_name(env_config["name"]) != game_name(args.atari):
            print(f"sipp-pomdp evaluate: error: the agent was trained on {env_config['name']}, not {args.atari} "
                  f"(its action set belongs to its game)", file=sys.stderr)
            return 2
    if args.task or args.arena:
        if env_config["kind"] != "arena":
            print("sipp-pomdp evaluate: error: --task/--arena only for agents trained on arenas", file=sys.stderr)
            return 2
    if args.arena:
        files = arena_files(args.arena)
        if not files:
            print(f"sipp-pomdp evaluate: error: no arena files in {' '.join(args.arena)}", file=sys.stderr)
            return 2
        if len(files) > 1 or Path(args.arena[0]).is_dir():
            return _run_competition(policy, env_config, files, args)
        env_config["name"] = str(files[0].resolve())
    elif args.task:
        env_config["name"] = args.task
    result = evaluate(policy, env_config, args.episodes or 100, args.num_envs, args.deterministic, progress=True)
    print(format_result(result, args.source))
    if args.output:
        atomic_write(Path(args.output), json.dumps(result, indent=2) + "\n")
    return 0


def _random_atari_policy(game: str) -> RandomPolicy:
    """Uniform actions over ``game``'s minimal action set (what the agents choose from)."""
    env = make_atari_env(game)
    try:
        return RandomPolicy(int(env.action_space.n))
    finally:
        env.close()


def _run_competition(policy, env_config: dict, files, args) -> int:
    """Every arena of every file, scored against its pass mark: the competition's pass rate."""
    per_arena = args.episodes or 1
    # Animal-AI scoring and each arena's own time limit, whatever the agent trained with.
    env_config = {**env_config, "reward": "animalai", "max_steps": None}
    rows, failures = [], []
    for n, path in enumerate(files, 1):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore" if args.lenient else "error")
                arenas = load_arena_config(path, lenient=args.lenient).arenas
        except (ArenaFileError, UserWarning) as exc:
            failures.append((path, str(exc)))
            print(f"[{n}/{len(files)}] {path}: FAIL {exc}")
            continue
        for arena in arenas:
            config = {**env_config, "name": str(Path(path).resolve()), "arena_index": arena.index,
                      "lenient": args.lenient}
            with warnings.catch_warnings():  # the skipped types were reported above, or refused
                warnings.simplefilter("ignore")
                result = evaluate(policy, config, per_arena, min(args.num_envs, per_arena),
                                  args.deterministic)["summary"]
            passed = result.get("pass_by_arena", {}).get(str(arena.index), {"passed": 0, "episodes": per_arena})
            rows.append({"file": str(path), "arena": arena.index, "pass_mark": arena.pass_mark,
                         "mean_score": result["mean_return"], "passed": passed["passed"], "episodes": per_arena})
            print(f"[{n}/{len(files)}] {path} arena {arena.index}: score {result['mean_return']:.3f} "
                  f"(pass mark {arena.pass_mark}), passed {passed['passed']}/{per_arena}")
    played = sum(r["episodes"] for r in rows)
    passed_total = sum(r["passed"] for r in rows)
    print(f"\npass rate: {passed_total}/{played} = {passed_total / max(played, 1):.3f} over {len(rows)} arenas in "
          f"{len(files) - len(failures)} files; {len(failures)} files failed to load")
    if args.output:
        atomic_write(Path(args.output), json.dumps({"arenas": rows, "failures": [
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

    def begin(i: int) -> None:
        nonlocal next_episode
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
            actions = policy.act(np.stack([obs[i] for i in active]), deterministic=deterministic,
                                 rngs=[rngs[i] for i in active])
            for i, action in zip(active, actions):
                obs[i], reward, terminated, truncated, info = envs[i].step(int(action))
                returns[i] += reward
                lengths[i] += 1
                if terminated or truncated:
                    results[slot_episode[i]] = {
                        "seed": seeds[slot_episode[i]], "return": float(returns[i]), "length": int(lengths[i]),
                        "success": bool(info["success"]) if "success" in info else None,
                        "passed": None if info.get("passed") is None else bool(info["passed"]),
                        "arena_index": None if info.get("arena_index") is None else int(info["arena_index"]),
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
    for arena, v in s.get("pass_by_arena", {}).items():
        lines.append(f"arena {arena}: passed {v['passed']}/{v['episodes']} ({v['pass_rate']:.2f})")
    return "\n".join(lines)
