"""Make docs/quality_strip.png: the same 84x84 frames rendered ``fast`` and ``high``.

Top row: ``quality="fast"``, what training renders (no shadows, no
anti-aliasing); bottom row: ``quality="high"``, what videos and figures use
(shadows, 4x multisampling). Each column is one task at ``reset(seed)``, the
same state in both rows (reset, then the scripted route towards the goal
as in make_tasks_strip.py), upscaled x3 nearest-neighbour so pixels stay pixels.
Run from the repository root:

    MUJOCO_GL=egl python docs/make_quality_strip.py
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from make_tasks_strip import approach_goal, join_columns  # docs/ is on the path when run as below
from sipp_pomdp.run import record as video
from sipp_pomdp.envs import TASKS, make_env

SCALE = 3


def frame(task: str, seed: int, quality: str) -> np.ndarray:
    env = make_env(task, quality=quality)
    try:
        obs, info = env.reset(seed=seed)
        obs, _, _ = approach_goal(env, task, obs, info)
        return video.upscale_nearest(obs, SCALE)
    finally:
        env.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", default=str(Path(__file__).with_name("quality_strip.png")))
    args = parser.parse_args()
    import imageio.v2 as imageio

    size = 84 * SCALE
    columns = []
    for task in TASKS:
        columns.append(np.vstack([video.text_bar(task, size, 30), frame(task, args.seed, "fast"),
                                  np.full((6, size, 3), 255, np.uint8), frame(task, args.seed, "high")]))
    labels = np.vstack([np.full((30, 60, 3), 255, np.uint8), video.text_bar("fast", 60, size),
                        np.full((6, 60, 3), 255, np.uint8), video.text_bar("high", 60, size)])
    imageio.imwrite(args.out, join_columns([labels, *columns]))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
