"""Milliseconds per 84x84 eye frame, 256x256 overhead frame and env step, per task.

The quick look at where an arena step's time goes (the fast-path table in docs/performance.md):
200 eye frames and 20 overhead frames of each task's reset state, then 300 random
steps. For ratios against a baseline in the same run use `sipp-pomdp bench env`.

    MUJOCO_GL=egl python benchmarks/frame_cost.py [TASK ...]
"""

import sys
import time

import numpy as np

from sipp_pomdp.arena.env import ArenaEnv
from sipp_pomdp.envs import TASKS, resolve_arena


def frame_cost(task: str) -> tuple[float, float, float]:
    """(eye frame, overhead frame, env step) in milliseconds."""
    env = ArenaEnv(resolve_arena(task))
    try:
        env.reset(seed=0)
        for _ in range(20):
            env.render_first_person(84)
        start = time.perf_counter()
        for _ in range(200):
            env.render_first_person(84)
        eye = (time.perf_counter() - start) / 200 * 1e3
        start = time.perf_counter()
        for _ in range(20):
            env.render_overhead(256)
        overhead = (time.perf_counter() - start) / 20 * 1e3
        start = time.perf_counter()
        for action in np.random.default_rng(0).integers(0, 9, 300):
            _, _, terminated, truncated, _ = env.step(int(action))
            if terminated or truncated:
                env.reset()
        step = (time.perf_counter() - start) / 300 * 1e3
        return eye, overhead, step
    finally:
        env.close()


if __name__ == "__main__":
    for task in sys.argv[1:] or list(TASKS):
        eye, overhead, step = frame_cost(task)
        print(f"{task:22s} eye {eye:.2f} ms  overhead256 {overhead:.2f} ms  step {step:.2f} ms")
