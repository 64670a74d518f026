"""Make docs/tasks_strip.png: what the agent sees in each of the five tasks.

Top row: the agent's own 84x84 first-person frame (upscaled x3, nearest-neighbour);
bottom row: the overhead view of the same moment, the agent's path from its
start in orange, the agent a white dot with its heading, the goal in a yellow ring.
Each frame comes from ``reset(seed)`` and the scripted controller's route
(``sipp_pomdp.arena.scripted.task_route``) driven until the agent is within
``NEAR`` units of the goal, so the goal is more than a few pixels (behind the
wall and on top of the L-wall it stays hidden or small, as the tasks intend). Run from the repository root:

    MUJOCO_GL=egl python docs/make_tasks_strip.py
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from sipp_pomdp.run import record as video
from sipp_pomdp.arena.scripted import WaypointController, task_route
from sipp_pomdp.envs import TASKS, make_env

SCALE = 3
NEAR = 9.0  # units from the goal at which the frame is taken
MAX_STEPS = 300


def approach_goal(env, task: str, obs, info):
    """Drive the task's scripted route until the agent is within NEAR of the goal
    -> (obs, info, overhead trail in arena positions)."""
    base = env.unwrapped
    trail = [info["agent_pos"]]
    controller = WaypointController(task_route(task, base))
    for _ in range(MAX_STEPS):
        if np.linalg.norm(np.subtract(info["agent_pos"], info["goal_pos"])[[0, 2]]) < NEAR:
            break
        obs, _, terminated, truncated, info = env.step(controller.act(base))
        trail.append(info["agent_pos"])
        if terminated or truncated:
            break
    return obs, info, trail


def task_frame(task: str, seed: int, scale: int = SCALE) -> np.ndarray:
    """[label; first-person x scale; overhead] for one task."""
    env = make_env(task)
    try:
        obs, info = env.reset(seed=seed)
        base = env.unwrapped
        size = 84 * scale
        goal = base.overhead_pixel(info["goal_pos"], size)
        obs, info, path = approach_goal(env, task, obs, info)
        trail = [base.overhead_pixel(p, size) for p in path]
        overhead = video.draw_overhead(base.render_overhead(size), trail, goal, base.agent_rotation)
        label = video.text_bar(task, size, 30)
        return np.vstack([label, video.upscale_nearest(obs, scale), overhead])
    finally:
        env.close()


def join_columns(columns: list[np.ndarray], gap: int = 6) -> np.ndarray:
    """Equal-height images side by side, ``gap`` white pixels between them."""
    white = np.full((columns[0].shape[0], gap, 3), 255, dtype=np.uint8)
    return np.hstack([c for col in columns for c in (col, white)][:-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", default=str(Path(__file__).with_name("tasks_strip.png")))
    args = parser.parse_args()
    import imageio.v2 as imageio

    strip = join_columns([task_frame(task, args.seed) for task in TASKS])
    imageio.imwrite(args.out, strip)
    print(f"wrote {args.out} ({strip.shape[1]}x{strip.shape[0]})")


if __name__ == "__main__":
    main()
