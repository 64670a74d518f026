"""How fast training's env slots step 8 envs, in this process or shared with env workers.

    MUJOCO_GL=egl python benchmarks/env_slots.py [--task goal] [--steps 60] [--rounds 4]

Times one ``step_many`` of every slot (the wait of a PPO collection step), as medians over
alternating rounds, for: all envs in this process (``--env-workers 0``), this process plus
one worker (train's default on 2 cores), and this process plus two workers. Between two
steps the learner does what collection does: nothing, a sleep (a forward on another
device), or the actor-critic's bf16 forward of 8 stacks on one thread or on every core.
On 2 cores the forward on every core leaves an OpenMP thread spinning where the worker
runs, which is why ``PPO`` gives the collection's forward only the cores no worker uses
(issue 12).
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np
import torch

from sipp_pomdp.agent.networks import ActorCritic
from sipp_pomdp.cores import auto_threads
from sipp_pomdp.run.config import resolve_config
from sipp_pomdp.run.envs import make_env_fns
from sipp_pomdp.vector.slots import EnvSlots, ProcessEnvSlots

NUM_ENVS = 8


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--task", default="goal")
    parser.add_argument("--steps", type=int, default=60, help="steps per round and setting")
    parser.add_argument("--rounds", type=int, default=4, help="rounds after a warm-up one")
    args = parser.parse_args()

    config = resolve_config("ppo", "arena", args.task, 0, num_envs=NUM_ENVS, sets=["env.max_steps=100"])
    fns = make_env_fns(config["env"], NUM_ENVS)
    slots = {"this process": EnvSlots(fns), "+1 worker": ProcessEnvSlots(fns, 1),
             "+2 workers": ProcessEnvSlots(fns, 2)}
    cores = auto_threads()
    net = ActorCritic((4, 84, 84, 3), 9, precision="bf16").eval()
    obs = torch.randint(0, 256, (NUM_ENVS, 4, 84, 84, 3), dtype=torch.uint8)

    def forward(threads: int):
        def run():
            torch.set_num_threads(threads)
            net(obs)
        return run

    between = {"nothing": lambda: None, "sleep 5 ms": lambda: time.sleep(0.005),
               "forward, 1 thread": forward(1), f"forward, {cores} threads": forward(cores)}
    rng = np.random.default_rng(0)
    print(f"{args.task}: ms per step of {NUM_ENVS} envs (median of {args.rounds} rounds x {args.steps} steps)")
    print(f"{'between steps':<22}" + "".join(f"{name:>15}" for name in slots))
    try:
        for s in slots.values():
            s.reset(list(range(NUM_ENVS)))
        with torch.inference_mode():
            for label, learner in between.items():
                times = {name: [] for name in slots}
                for round_ in range(args.rounds + 1):
                    for name, s in slots.items():
                        total = 0.0
                        for _ in range(args.steps):
                            learner()
                            actions = {i: int(rng.integers(9)) for i in range(NUM_ENVS)}
                            start = time.perf_counter()
                            s.step_many(actions)
                            total += time.perf_counter() - start
                        if round_:
                            times[name].append(total / args.steps * 1e3)
                print(f"{label:<22}" + "".join(f"{statistics.median(t):>15.2f}" for t in times.values()), flush=True)
    finally:
        for s in slots.values():
            s.close()


if __name__ == "__main__":
    main()
