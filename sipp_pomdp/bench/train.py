"""`sipp-pomdp bench train`: PPO training steps/s beside Stable-Baselines3, and REPLAY's cost.

All on the same registered arena env, the same number of envs, n_steps,
epochs and minibatch size, in the same run (the machines are shared and
noisy: read the ratios). Variants, each timed over whole iterations
(rollout + update) after one warm-up iteration:

- ``ours``: this package's PPO (the ``ppo`` preset's loop: collect, GAE, update).
- ``ours+buffer``: REPLAY recording every live episode into a full buffer
  but never replaying (``replay.prob=0``): the bookkeeping REPLAY costs.
- ``ours+replay``: REPLAY as trained (``replay.prob=0.3``): a replayed step
  renders nothing, so it can be cheaper per agent step than a live one.
- ``sb3``: Stable-Baselines3 PPO ``CnnPolicy`` (DummyVecEnv + VecFrameStack(4)),
  SB3's default; ``sb3-subproc``: the same on SubprocVecEnv (one process per env).

Ours steps its envs in ``--env-workers`` processes (train's default: one per
core), which only step the slots that act.

So that episodes end and the buffer fills within a short benchmark, episodes
are cut at ``--max-steps`` (default 100) and the REPLAY variants store every
episode (``replay.threshold=-1``). Agent steps/s = (n_steps x num_envs) /
seconds per iteration, live and replayed alike.
"""

from __future__ import annotations

import argparse
import functools
import json
import os
import time


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--task", default="goal", help="arena task (default goal)")
    parser.add_argument("--num-envs", type=int, default=8, help="envs (default 8)")
    parser.add_argument("--n-steps", type=int, default=128, help="steps per env per rollout (default 128)")
    parser.add_argument("--iterations", type=int, default=3, help="timed iterations per variant (default 3)")
    parser.add_argument("--max-steps", type=int, default=100, help="episode length cap (default 100)")
    parser.add_argument("--threads", type=int, default=0, help="torch threads for both (default: free cores)")
    parser.add_argument("--env-workers", type=int, help="our env processes (default: one per core)")
    parser.add_argument("--variants", nargs="*", default=["ours", "ours+buffer", "ours+replay", "sb3", "sb3-subproc"],
                        help="which to run (default all)")
    parser.add_argument("--json", metavar="FILE", help="also write the results here")


def _ours(task: str, num_envs: int, n_steps: int, iterations: int, max_steps: int, threads: int,
          replay_prob: float | None, env_workers: int) -> dict:
    import torch

    from sipp_pomdp.agent.config import resolve_config
    from sipp_pomdp.agent.environments import make_env_fns, training_seeds
    from sipp_pomdp.agent.ppo import PPO

    sets = [f"ppo.n_steps={n_steps}", f"env.max_steps={max_steps}"]
    preset = "ppo"
    if replay_prob is not None:
        preset = "sipp_replay"
        sets += [f"replay.prob={replay_prob}", "replay.threshold=-1"]
    config = resolve_config(preset, "arena", task, 0, num_envs=num_envs, sets=sets)
    torch.manual_seed(0)
    ppo = PPO(make_env_fns(config["env"], num_envs), config["agent"], 0, update_threads=threads,
              env_workers=env_workers)
    ppo.start(training_seeds(0, num_envs))
    times, collect_times, replay_fractions = [], [], []
    try:
        for it in range(iterations + 1):
            start = time.perf_counter()
            stats = ppo.collect()
            collected = time.perf_counter()
            ppo.compute_advantages()
            ppo.update()
            if it > 0:  # the first iteration warms up (and fills the buffer)
                times.append(time.perf_counter() - start)
                collect_times.append(collected - start)
                replay_fractions.append(stats["replay_fraction"])
    finally:
        ppo.close()
    return {"seconds_per_iteration": sum(times) / len(times),
            "collect_seconds": sum(collect_times) / len(collect_times),
            "replay_fraction": sum(replay_fractions) / len(replay_fractions),
            "buffer_size": len(ppo.buffer) if ppo.buffer is not None else None}


def _sb3(task: str, num_envs: int, n_steps: int, iterations: int, max_steps: int, subproc: bool) -> dict:
    import torch
    from stable_baselines3 import PPO as SB3PPO
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecFrameStack

    from sipp_pomdp.agent.config import resolve_config
    from sipp_pomdp.envs import make_env

    cfg = resolve_config("ppo", "arena", task, 0, sets=[f"env.max_steps={max_steps}"])
    env_kwargs = {k: cfg["env"][k] for k in ("frame_skip", "max_steps", "reward", "quality")}
    ppo_cfg = cfg["agent"]["ppo"]
    fns = [functools.partial(make_env, task, **env_kwargs)] * num_envs
    venv = VecFrameStack(SubprocVecEnv(fns, start_method="forkserver") if subproc else DummyVecEnv(fns), n_stack=4)
    batch = n_steps * num_envs
    minibatch = -(-batch // ppo_cfg["minibatches"])  # same 7 minibatches per epoch

    class Clock(BaseCallback):
        def __init__(self):
            super().__init__()
            self.rollout_starts: list[float] = []
            self.rollout_ends: list[float] = []

        def _on_rollout_start(self) -> None:
            self.rollout_starts.append(time.perf_counter())

        def _on_rollout_end(self) -> None:
            self.rollout_ends.append(time.perf_counter())

        def _on_step(self) -> bool:
            return True

    torch.manual_seed(0)
    model = SB3PPO("CnnPolicy", venv, n_steps=n_steps, batch_size=minibatch, n_epochs=ppo_cfg["epochs"],
                   learning_rate=ppo_cfg["lr"], gamma=ppo_cfg["gamma"], gae_lambda=ppo_cfg["gae_lambda"],
                   clip_range=ppo_cfg["clip"], clip_range_vf=ppo_cfg["value_clip"], ent_coef=ppo_cfg["ent_coef"],
                   vf_coef=ppo_cfg["vf_coef"], max_grad_norm=ppo_cfg["max_grad_norm"], device="cpu", seed=0,
                   verbose=0)
    clock = Clock()
    model.learn(total_timesteps=batch * (iterations + 2), callback=clock)
    venv.close()
    starts = clock.rollout_starts
    # iteration k = rollout k start -> rollout k+1 start; skip the first (warm-up)
    spans = [b - a for a, b in zip(starts[1:], starts[2:])][:iterations]
    collect = [e - s for s, e in zip(starts[1:], clock.rollout_ends[1:])][:iterations]
    return {"seconds_per_iteration": sum(spans) / len(spans), "collect_seconds": sum(collect) / len(collect),
            "replay_fraction": 0.0, "buffer_size": None}


def run(args: argparse.Namespace) -> int:
    import torch

    from sipp_pomdp.agent.ppo import auto_threads

    threads = args.threads or auto_threads()
    cores = os.cpu_count() or 1
    workers = args.env_workers if args.env_workers is not None else (min(args.num_envs, cores) if cores > 1 else 0)
    torch.set_num_threads(threads)
    batch = args.n_steps * args.num_envs
    print(f"bench train: {args.task}, {args.num_envs} envs x {args.n_steps} steps = {batch} agent steps per "
          f"iteration, 4 epochs x 7 minibatches, {args.iterations} timed iterations each; torch {torch.__version__}, "
          f"{threads} thread(s), {workers} env worker(s) (load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores)", flush=True)
    results = {}
    for variant in args.variants:
        if variant.startswith("sb3"):
            r = _sb3(args.task, args.num_envs, args.n_steps, args.iterations, args.max_steps,
                     subproc=variant == "sb3-subproc")
        else:
            prob = {"ours": None, "ours+buffer": 0.0, "ours+replay": 0.3}[variant]
            r = _ours(args.task, args.num_envs, args.n_steps, args.iterations, args.max_steps, threads, prob,
                      workers)
        r["agent_steps_per_s"] = batch / r["seconds_per_iteration"]
        results[variant] = r
        print(f"  {variant:12s} {r['agent_steps_per_s']:7.1f} agent steps/s  ({r['seconds_per_iteration']:.2f} s "
              f"per iteration, {r['collect_seconds']:.2f} s collecting; replay fraction {r['replay_fraction']:.2f})",
              flush=True)
    for base in ("sb3", "sb3-subproc"):
        if "ours" in results and base in results:
            print(f"ours / {base}: {results['ours']['agent_steps_per_s'] / results[base]['agent_steps_per_s']:.2f}x")
    for variant in ("ours+buffer", "ours+replay"):
        if "ours" in results and variant in results:
            extra = results[variant]["seconds_per_iteration"] / results["ours"]["seconds_per_iteration"] - 1
            print(f"{variant} wall time per iteration vs ours: {100 * extra:+.1f}%")
    if args.json:
        from pathlib import Path

        from sipp_pomdp.agent.checkpoint import atomic_write_text

        atomic_write_text(Path(args.json), json.dumps({"threads": threads, "env_workers": workers,
                                                       "results": results}, indent=2) + "\n")
    return 0
