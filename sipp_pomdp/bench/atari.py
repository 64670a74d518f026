"""`sipp-pomdp bench atari`: RND training steps/s on an Atari game beside the raw env.

For each number of envs (default 8 and 32) it measures, in the same process
and one after another:

- ``vector env``: ale-py's threaded vector env (``make_atari_vector_env``)
  stepped with random actions: the ceiling an Atari learner could reach;
- ``single envs``: the same number of single envs (``make_atari_env``)
  stepped one by one with random actions, which is how the trainer steps
  them (slots that can pause for REPLAY);
- ``training``: the ``atari_rnd`` agent's rollout + GAE + PPO/RND update
  (``sipp_pomdp.agent.ppo.PPO``), live steps per second of wall time, after
  one untimed warm-up iteration; RND's random-action initialisation is not
  part of it. Once per ``--precisions`` entry (default fp32 and auto, i.e.
  before and after bf16 autocast where the CPU has it).

and the ratio training / vector env. Steps are agent steps (4 frames each).
The machine is shared, so compare figures from one run only.
"""

from __future__ import annotations

import os
import sys
import time

import numpy as np
import torch

from sipp_pomdp.agent.ppo import PPO
from sipp_pomdp.agent.precision import cpu_bf16_flags, resolve
from sipp_pomdp.atari import make_atari_env, make_atari_vector_env, rom_id
from sipp_pomdp.bench.results import write_rows
from sipp_pomdp.run.config import resolve_config
from sipp_pomdp.run.envs import make_env_fns, training_seeds
from sipp_pomdp.vector.slots import make_slots


def measure_vector_env(game: str, num_envs: int, seconds: float, seed: int) -> float:
    """Random-action steps/s of ale-py's threaded vector env."""
    env = make_atari_vector_env(game, num_envs, seed, backend="ale")
    rng = np.random.default_rng(seed)
    env.reset()
    n = env.single_action_space.n
    for _ in range(20):  # let the threads spin up
        env.step(rng.integers(0, n, num_envs))
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        env.step(rng.integers(0, n, num_envs))
        steps += num_envs
    elapsed = time.perf_counter() - start
    env.close()
    return steps / elapsed


def measure_single_envs(game: str, num_envs: int, seconds: float, seed: int) -> float:
    """Random-action steps/s of single envs stepped one after another, with autoreset."""
    envs = [make_atari_env(game) for _ in range(num_envs)]
    for i, env in enumerate(envs):
        env.reset(seed=seed + i)
    rng = np.random.default_rng(seed)
    n = envs[0].action_space.n
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        for env in envs:
            _, _, terminated, truncated, _ = env.step(int(rng.integers(n)))
            if terminated or truncated:
                env.reset()
        steps += num_envs
    elapsed = time.perf_counter() - start
    for env in envs:
        env.close()
    return steps / elapsed


def measure_training(game: str, agent: str, num_envs: int, iterations: int, seed: int,
                     n_steps: int | None = None, threads: int | None = None,
                     precision: str = "fp32") -> tuple[float, int]:
    """Live steps/s of the agent's collect + advantages + update, after one warm-up
    iteration -> (steps/s, torch threads the update used)."""
    sets = [f"ppo.n_steps={n_steps}"] if n_steps else []
    config = resolve_config(agent, "atari", game, seed, num_envs=num_envs, sets=sets)
    ppo = PPO(make_slots(make_env_fns(config["env"], num_envs)), config["agent"], seed, update_threads=threads,
              precision=precision)
    try:
        ppo.start(training_seeds(seed, num_envs), rnd_warm_up=False)

        def iteration():
            ppo.collect()
            ppo.compute_advantages()
            return ppo.update()

        iteration()  # untimed: first allocations and torch's kernel choices
        live_before, start = ppo.live_steps, time.perf_counter()
        for _ in range(iterations):
            iteration()
        elapsed = time.perf_counter() - start
        return (ppo.live_steps - live_before) / elapsed, ppo.update_threads
    finally:
        ppo.close()


def run(game="Gravitar", agent="atari_rnd", envs=(8, 32), env_seconds=5.0, iterations=3, n_steps=None, threads=0,
        precisions=("fp32", "auto"), seed=0, out=None) -> int:
    """The Atari benchmark; results also to ``out`` (a Path: .csv or .json)."""
    if any(n < 1 for n in envs) or iterations < 1 or env_seconds <= 0:
        print("error: --envs values and --iterations must be >= 1 and --env-seconds > 0", file=sys.stderr)
        return 2
    try:
        rom_id(game)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"bench atari: {game}, agent {agent}, torch {torch.__version__}, {os.cpu_count()} cores "
          f"(load average {os.getloadavg()[0]:.1f}; CPU bf16 flags: {', '.join(cpu_bf16_flags()) or 'none'}); "
          "agent steps/s (4 frames each)", flush=True)
    precisions = list(dict.fromkeys(resolve(p, "cpu")[0] for p in precisions))
    rows = []
    for n in envs:
        vector = measure_vector_env(game, n, env_seconds, seed)
        single = measure_single_envs(game, n, env_seconds, seed)
        print(f"  {n:3d} envs: vector env {vector:8.0f}/s   single envs {single:8.0f}/s", flush=True)
        for precision in precisions:
            train, used_threads = measure_training(game, agent, n, iterations, seed, n_steps,
                                              threads or None, precision)
            rows.append({"game": game, "agent": agent, "num_envs": n, "precision": precision,
                         "update_threads": used_threads, "vector_env_sps": round(vector, 1),
                         "single_envs_sps": round(single, 1), "train_sps": round(train, 1),
                         "train_over_vector_env": round(train / vector, 4)})
            print(f"       training in {precision}: {train:7.1f}/s ({used_threads} update threads)   "
                  f"training / vector env = {train / vector:.3f}", flush=True)
    if out is not None:
        write_rows(rows, out)
        print(f"wrote {out}")
    return 0
