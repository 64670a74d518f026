"""Where an AsyncVectorEnv step goes on this machine: IPC, and the env's cost after an idle wait.

    MUJOCO_GL=egl python benchmarks/vector_latency.py [--task goal] [--steps 400]

Prints, in one run: a pipe round trip between two processes; the env's step back to back
in this process and in a forkserver child; the same step when the process sleeps between
steps, as a vector env's worker does while it waits for the next action; and a
SyncVectorEnv against an AsyncVectorEnv of one env, with the env's own step time inside
the worker. Times are medians of per-step wall times, in ms (issue 12).
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import statistics
import time

import gymnasium
import numpy as np

from sipp_pomdp.envs import FRAME_STACK, make_env


def stacked(task: str):
    return gymnasium.wrappers.FrameStackObservation(make_env(task), FRAME_STACK, padding_type="reset")


class Timed(gymnasium.Wrapper):
    """Records the wall time of each step of the env it wraps; prints the median on close."""

    def __init__(self, env, tag: str):
        super().__init__(env)
        self.tag, self.times = tag, []

    def step(self, action):
        start = time.perf_counter()
        out = self.env.step(action)
        self.times.append(time.perf_counter() - start)
        return out

    def close(self):
        if self.times:
            print(f"  {self.tag}: the env's own step {statistics.median(self.times) * 1e3:.3f} ms", flush=True)
        self.env.close()


def timed_fn(task: str, tag: str):
    return lambda: Timed(stacked(task), tag)


def step_times(task: str, steps: int, pause: float) -> float:
    """Median env step in ms, sleeping ``pause`` seconds between steps."""
    env = stacked(task)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    times = []
    for _ in range(steps):
        action = int(rng.integers(9))
        start = time.perf_counter()
        _, _, terminated, truncated, _ = env.step(action)
        times.append(time.perf_counter() - start)
        if terminated or truncated:
            env.reset()
        if pause:
            time.sleep(pause)
    env.close()
    return statistics.median(times[20:]) * 1e3


def report_step_times(tag: str, task: str, steps: int) -> None:
    for pause in (0.0, 0.001, 0.003):
        print(f"{tag}: env step {step_times(task, steps, pause):.3f} ms, sleeping {pause * 1e3:.0f} ms between steps",
              flush=True)


def echo(conn) -> None:
    while (message := conn.recv()) is not None:
        conn.send(message)


def pipe_round_trip(ctx, trips: int = 2000) -> float:
    here, there = ctx.Pipe()
    proc = ctx.Process(target=echo, args=(there,))
    proc.start()
    for _ in range(100):
        here.send(1), here.recv()
    start = time.perf_counter()
    for _ in range(trips):
        here.send(1), here.recv()
    elapsed = (time.perf_counter() - start) / trips
    here.send(None)
    proc.join()
    return elapsed * 1e3


def vector_step(task: str, steps: int, asynchronous: bool) -> float:
    tag = "AsyncVectorEnv worker" if asynchronous else "SyncVectorEnv"
    fns = [timed_fn(task, tag)]
    venv = gymnasium.vector.AsyncVectorEnv(fns, context="forkserver") if asynchronous else gymnasium.vector.SyncVectorEnv(fns)
    venv.reset(seed=0)
    rng = np.random.default_rng(0)
    times = []
    for _ in range(steps):
        start = time.perf_counter()
        venv.step(rng.integers(0, 9, size=1))
        times.append(time.perf_counter() - start)
    print(f"{tag} of 1 env: {statistics.median(times[20:]) * 1e3:.3f} ms per vector step", flush=True)
    venv.close()
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--task", default="goal")
    parser.add_argument("--steps", type=int, default=400)
    args = parser.parse_args()
    ctx = multiprocessing.get_context("forkserver")
    print(f"{os.cpu_count()} CPUs; task {args.task}; {args.steps} steps each", flush=True)
    print(f"pipe round trip between two processes: {pipe_round_trip(ctx):.3f} ms", flush=True)
    report_step_times("this process", args.task, args.steps)
    child = ctx.Process(target=report_step_times, args=("forkserver child", args.task, args.steps))
    child.start()
    child.join()
    vector_step(args.task, args.steps, asynchronous=False)
    vector_step(args.task, args.steps, asynchronous=True)


if __name__ == "__main__":
    main()
