"""`sipp-pomdp bench env`: arena env steps/s beside the raw MuJoCo limit, in the same run.

The raw limit for a task is the same model, from the same start state with
the same actions, doing only what an agent step must: the env's per-frame
agent dynamics for its frames per step (``World.step_frame``) and one render (update scene, render,
read pixels) with the same GL context, no Python beyond the loop. The env and
the raw loop are measured in alternating rounds so machine drift hits both
alike; the ratio is what to read.

Scaling over processes is measured two ways, each against one process in the
same block. ``--processes``: N independent processes, each stepping its own
env flat out over the same wall-clock window (what N trainings or N
evaluation workers get); all play the same start and actions as the single
process, so the ratio is scaling alone. ``--vector``: one async vector env of N copies,
stepped in lockstep as an RL learner steps it: every step waits for the
slowest copy, and what a frame costs depends on the view, so lockstep loses
what the per-step spread costs; the shared vector env of N (``make_vector_env(...,
vectorization="shared")``) beside it steps a share in the main process. The lockstep bound printed beside it is that
cost alone: N / E[max of N copies' step times], from step times measured one
process at a time. ``--memory-steps N`` also samples one env's resident
memory over N steps.
"""

from __future__ import annotations

import multiprocessing
import os
import time

import mujoco
import numpy as np

from sipp_pomdp.arena.env import DECISION_PERIOD, FRAME_SKIP, MOVES, TURNS, ArenaEnv
from sipp_pomdp.arena.gl import backend_in_use, renderer_in_use
from sipp_pomdp.bench.results import write_rows
from sipp_pomdp.envs import TASKS, make_env, make_vector_env, resolve_arena
from sipp_pomdp.vector.slots import default_env_workers


def env_rate(env, actions) -> float:
    """Agent steps/s of the env playing ``actions`` from its current state."""
    start = time.perf_counter()
    for a in actions:
        _, _, terminated, truncated, _ = env.step(int(a))
        if terminated or truncated:
            env.reset()
    return len(actions) / (time.perf_counter() - start)


def raw_rate(env, actions, start_state) -> float:
    """The raw MuJoCo limit: the same model, start state and actions, nothing but what a step must do.

    Per agent step: ``frames_per_step`` physics frames of the env's own per-frame
    dynamics (``World.step_frame``: a turn, a push or quick stop, ``mj_step``) and one render
    (update scene, render, read pixels) with the env's own GL context. The same
    states give the same views, so both loops draw the same pixels: what a frame
    costs depends on what is in view (a transparent tunnel filling it costs more).
    """
    model = env.world.model
    data = mujoco.MjData(model)
    data.qpos[:], data.qvel[:] = start_state
    mujoco.mj_forward(model, data)
    scene, ctx, option = env.renderer.render_parts(eye=True)  # the env's own GL, MjrContext and eye settings
    perturb = mujoco.MjvPerturb()
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
    cam.fixedcamid = env.world.eye_camera
    viewport = mujoco.MjrRect(0, 0, env.size, env.size)
    buf = np.empty((env.size, env.size, 3), dtype=np.uint8)
    step_frame, frames = env.world.step_frame, env.frames_per_step
    start = time.perf_counter()
    for a in actions:
        move, turn = MOVES[a // 3], TURNS[a % 3]
        for _ in range(frames):
            step_frame(data, move, turn)
        mujoco.mjv_updateScene(model, data, option, perturb, cam, mujoco.mjtCatBit.mjCAT_ALL, scene)
        mujoco.mjr_render(viewport, scene, ctx)
        mujoco.mjr_readPixels(buf, None, viewport, ctx)
    return len(actions) / (time.perf_counter() - start)


def _vector_rate(task: str, n: int, steps: int, vectorization: str = "async") -> float:
    venv = make_vector_env(task, num_envs=n, vectorization=vectorization)
    venv.reset(seed=0)
    rng = np.random.default_rng(0)
    for _ in range(20):  # warm up the workers
        venv.step(rng.integers(0, 9, size=n))
    start = time.perf_counter()
    for _ in range(steps):
        venv.step(rng.integers(0, 9, size=n))
    rate = steps * n / (time.perf_counter() - start)
    venv.close()
    return rate


def _process_worker(task: str, seed: int, seconds: float, barrier, results) -> None:
    """One of N processes: build, warm up, wait for the others, then step flat out for ``seconds``."""
    env = make_env(task)
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    env_rate(env, rng.integers(0, 9, size=50))
    barrier.wait()
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:  # env_rate's loop, in chunks until the window closes
        chunk = rng.integers(0, 9, size=50)
        env_rate(env, chunk)
        steps += len(chunk)
    results.put(steps / (time.perf_counter() - start))
    env.close()


def _independent_rate(task: str, n: int, seconds: float) -> float:
    """Total agent steps/s of ``n`` processes, each with its own env, over the same window."""
    ctx = multiprocessing.get_context("forkserver")
    barrier, results = ctx.Barrier(n), ctx.Queue()
    # every process plays the same start and actions as the single one, so the
    # ratio measures scaling alone (views differ in cost from start to start)
    procs = [ctx.Process(target=_process_worker, args=(task, 0, seconds, barrier, results)) for _ in range(n)]
    for proc in procs:
        proc.start()
    rates = [results.get(timeout=seconds + 120) for _ in procs]
    for proc in procs:
        proc.join()
    return float(sum(rates))


def _step_times(task: str, seed: int, steps: int):
    """Wall time of each step of one copy of a vector env's env (frame stack included), in this process."""
    venv = make_vector_env(task, num_envs=1, vectorization="sync")
    venv.reset(seed=seed)
    rng = np.random.default_rng(seed)
    for _ in range(20):
        venv.step(rng.integers(0, 9, size=1))
    times = np.empty(steps)
    for i in range(steps):
        action = rng.integers(0, 9, size=1)
        start = time.perf_counter()
        venv.step(action)
        times[i] = time.perf_counter() - start
    venv.close()
    return times


def lockstep_bound(step_times) -> float:
    """Steps/s of copies stepped in lockstep with a free core each: N / E[max_i t_i] over aligned steps."""
    times = np.stack(step_times)
    return times.shape[0] / float(times.max(axis=0).mean())


def _rss_mb() -> float:
    with open(f"/proc/{os.getpid()}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def run(tasks=None, steps=1000, rounds=3, processes=(2,), seconds=8.0, vector=(2, 4, 8), vector_steps=300,
        memory_steps=0, csv_path=None) -> int:
    """The env benchmark; ``tasks`` None: every task; results also to the CSV file ``csv_path``."""
    tasks = tasks or list(TASKS)
    rows = []
    print(f"env benchmark: 84x84, frame-skip {FRAME_SKIP} x {DECISION_PERIOD} physics frames, {steps} steps x {rounds} rounds, "
          f"LP_NUM_THREADS={os.environ.get('LP_NUM_THREADS', '0 (default)')}")
    print(f"{'task':<22} {'env steps/s':>12} {'raw MuJoCo':>11} {'ratio':>6}")
    for task in tasks:
        env = ArenaEnv(resolve_arena(task))
        rng = np.random.default_rng(0)
        env.reset(seed=0)
        env_rate(env, rng.integers(0, 9, size=100))  # warm up
        env_best, raw_best = 0.0, 0.0
        for k in range(rounds):
            # Both loops play the same actions from the same start; the episode is long
            # enough (1000 steps) that the env does not reset within a round.
            actions = rng.integers(0, 9, size=steps)
            env.reset(seed=k)
            start_state = (env.data.qpos.copy(), env.data.qvel.copy())
            env_best = max(env_best, env_rate(env, actions))
            raw_best = max(raw_best, raw_rate(env, actions, start_state))
        renderer = renderer_in_use()  # with the env's context current
        ratio = env_best / raw_best
        rows.append({"measure": "single", "task": task, "envs": 1, "steps_per_s": round(env_best, 1),
                     "raw_mujoco_per_s": round(raw_best, 1), "ratio": round(ratio, 3)})
        print(f"{task:<22} {env_best:>12.0f} {raw_best:>11.0f} {ratio:>6.2f}")
        env.close()
    print(f"(GL backend: {backend_in_use()}, renderer: {renderer})")

    if processes or vector:
        task = tasks[0]
        one = _independent_rate(task, 1, seconds)
        print(f"\nscaling ({task}; {os.cpu_count()} CPUs): one process steps {one:.0f}/s")
        rows.append({"measure": "processes", "task": task, "envs": 1, "steps_per_s": round(one, 1),
                     "raw_mujoco_per_s": "", "ratio": 1.0})
        print(f"{'measure':<34} {'total steps/s':>14} {'x one':>6}")
        for n in processes:
            rate = _independent_rate(task, n, seconds)
            rows.append({"measure": "processes", "task": task, "envs": n, "steps_per_s": round(rate, 1),
                         "raw_mujoco_per_s": "", "ratio": round(rate / one, 3)})
            print(f"{f'{n} independent processes':<34} {rate:>14.0f} {rate / one:>6.2f}")
        if vector:
            times = [_step_times(task, seed, vector_steps) for seed in range(max(vector))]
        for n in vector:
            rate = _vector_rate(task, n, vector_steps)
            shared = _vector_rate(task, n, vector_steps, "shared")
            bound = lockstep_bound(times[:n])
            rows.append({"measure": "vector", "task": task, "envs": n, "steps_per_s": round(rate, 1),
                         "raw_mujoco_per_s": "", "ratio": round(rate / one, 3)})
            rows.append({"measure": "shared_vector", "task": task, "envs": n, "steps_per_s": round(shared, 1),
                         "raw_mujoco_per_s": "", "ratio": round(shared / one, 3)})
            rows.append({"measure": "lockstep_bound", "task": task, "envs": n, "steps_per_s": round(bound, 1),
                         "raw_mujoco_per_s": "", "ratio": round(bound / one, 3)})
            print(f"{f'async vector env of {n} (lockstep)':<34} {rate:>14.0f} {rate / one:>6.2f}"
                  f"   lockstep bound {bound:.0f}/s with a free core per copy")
            print(f"{f'shared vector env of {n}':<34} {shared:>14.0f} {shared / one:>6.2f}"
                  f"   {default_env_workers(n)} worker(s) + this process")

    if memory_steps:
        env = ArenaEnv(resolve_arena(tasks[0]))
        env.reset(seed=0)
        rng = np.random.default_rng(0)
        samples = []
        chunk = max(memory_steps // 10, 1)
        for i in range(10):
            env_rate(env, rng.integers(0, 9, size=chunk))
            samples.append(_rss_mb())
        print(f"\nresident memory over {memory_steps} steps (MB, every {chunk}): "
              + " ".join(f"{s:.0f}" for s in samples))
        print(f"growth after the first tenth: {samples[-1] - samples[0]:+.1f} MB")
        rows.append({"measure": "memory_growth_mb", "task": tasks[0], "envs": 1,
                     "steps_per_s": round(samples[-1] - samples[0], 1), "raw_mujoco_per_s": "", "ratio": ""})
        env.close()

    if csv_path:
        write_rows(rows, csv_path)
        print(f"wrote {csv_path}")
    return 0
