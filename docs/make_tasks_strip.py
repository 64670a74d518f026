"""Make docs/tasks_strip.png: what the agent sees in each of the five tasks.

Top row: the agent's own 84x84 first-person frame (upscaled x3, nearest-neighbour);
bottom row: the overhead view of the same moment, the agent's path from its
start in orange, the agent a white dot with its heading, the goal in a yellow ring.
Each frame comes from ``reset(seed)`` and, where ``APPROACH`` says so, a few
steps of the scripted controller driving toward the goal (so the goal is more
than a few pixels). Run from the repository root:

    MUJOCO_GL=egl python docs/make_tasks_strip.py
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from sipp_pomdp import video
from sipp_pomdp.arena.scripted import steer
from sipp_pomdp.envs import TASKS, make_env

SCALE = 3
APPROACH = {"goal": 25}  # scripted steps toward the goal before the frame is taken


def task_frame(task: str, seed: int, scale: int = SCALE) -> np.ndarray:
    """[label; first-person x scale; overhead] for one task."""
    env = make_env(task)
    try:
        obs, info = env.reset(seed=seed)
        base = env.unwrapped
        size = 84 * scale
        trail = [base.overhead_pixel(info["agent_pos"], size)]
        goal = base.overhead_pixel(info["goal_pos"], size)
        for _ in range(APPROACH.get(task, 0)):
            pos = info["agent_pos"]
            action = steer(base.agent_rotation, (pos[0], pos[2]), (info["goal_pos"][0], info["goal_pos"][2]))
            obs, _, terminated, truncated, info = env.step(action)
            trail.append(base.overhead_pixel(info["agent_pos"], size))
            if terminated or truncated:
                break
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
