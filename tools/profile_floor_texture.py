"""What the sand floor texture costs per eye frame: with and without it, alternating.

Two envs of each task, one whose floor is textured and one whose floor is a flat colour,
render the same 84x84 eye frame in alternating blocks, so that load on a shared machine
falls on both alike, and each block is timed in this process's CPU time (llvmpipe renders
in the calling thread with ``LP_NUM_THREADS=0``, the default here), so that waiting for a
busy core does not count. Prints the median ratio textured / flat per task; issue 13 keeps
the texture only while it costs under 10% of a frame. Run from the repository root:

    MUJOCO_GL=egl python tools/profile_floor_texture.py [--blocks 20] [--frames 50] [task ...]
"""

from __future__ import annotations

import argparse
import functools
import statistics
import time

import sipp_pomdp.arena.env as arena_env
from sipp_pomdp.arena.world import build_world
from sipp_pomdp.envs import TASKS, resolve_arena


def make(task: str, floor_texture: bool, quality: str) -> arena_env.ArenaEnv:
    arena_env.build_world = functools.partial(build_world, floor_texture=floor_texture)
    try:
        env = arena_env.ArenaEnv(resolve_arena(task), quality=quality)
        env.reset(seed=0, options={"arena_index": 0})
    finally:
        arena_env.build_world = build_world
    return env


def block_ms(env, frames: int) -> float:
    r = env._renderer
    t = time.process_time()
    for _ in range(frames):
        r.render(env.data, env.world.eye_camera, 84, 84, eye=True)
    return (time.process_time() - t) / frames * 1e3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tasks", nargs="*", default=list(TASKS))
    parser.add_argument("--blocks", type=int, default=20)
    parser.add_argument("--frames", type=int, default=50)
    parser.add_argument("--quality", default="fast")
    args = parser.parse_args()
    for task in args.tasks:
        envs = {True: make(task, True, args.quality), False: make(task, False, args.quality)}
        for env in envs.values():
            block_ms(env, 20)  # warm up
        ratios, ms = [], {True: [], False: []}
        for b in range(args.blocks):
            order = (True, False) if b % 2 == 0 else (False, True)
            got = {tex: block_ms(envs[tex], args.frames) for tex in order}
            for tex in got:
                ms[tex].append(got[tex])
            ratios.append(got[True] / got[False])
        print(f"{task:22s} textured/flat {statistics.median(ratios):.3f} "
              f"(quartiles {statistics.quantiles(ratios, n=4)[0]:.3f}-{statistics.quantiles(ratios, n=4)[2]:.3f}); "
              f"median CPU ms textured {statistics.median(ms[True]):.2f}, flat {statistics.median(ms[False]):.2f}")
        for env in envs.values():
            env.close()


if __name__ == "__main__":
    main()
