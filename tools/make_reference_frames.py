"""Write tests/data/reference_frames.npz: what the agent sees in fixed, explicit states.

tests/test_reference_frames.py renders the same states and fails when the frames move
beyond its tolerance, so a renderer change that alters what the agent sees shows up in
CI. After an intended change of the look, camera, dynamics or task files, regenerate
and commit the file (look at the frames first: ``--png`` writes them side by side):

    MUJOCO_GL=egl python tools/make_reference_frames.py [--png /tmp/reference_frames.png]

Each state is an arena file, a reset seed and arena index, a quality, and a few scripted
actions (0-8, as ``ArenaEnv.step`` takes them); the frame is the 84x84 observation after
the last action.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
OUT = REPO / "tests" / "data" / "reference_frames.npz"
PALETTE = REPO / "tests" / "data" / "reference_palette.yaml"
TASK_NAMES = ("goal", "goal_behind_wall", "goal_tunnel", "goal_occluded_tunnel", "goal_on_wall")
# forward x6, left x3, forward-right x3: the frame moves over the sand and turns
STEPS = (3,) * 6 + (2,) * 3 + (4,) * 3


@dataclass(frozen=True)
class State:
    name: str
    arena: str  # a task name or an arena file
    quality: str = "fast"
    actions: tuple[int, ...] = ()
    seed: int = 0
    arena_index: int = 0


STATES = (
    *(State(f"{t}-reset", t) for t in TASK_NAMES),
    *(State(f"{t}-steps", t, actions=STEPS) for t in TASK_NAMES),
    *(State(f"{t}-high", t, quality="high") for t in TASK_NAMES),
    State("palette-fast", str(PALETTE)),
    State("palette-high", str(PALETTE), quality="high"),
)


def render(state: State) -> np.ndarray:
    """The (84, 84, 3) uint8 observation of ``state``."""
    from sipp_pomdp.arena.env import ArenaEnv
    from sipp_pomdp.envs import resolve_arena

    env = ArenaEnv(resolve_arena(state.arena), quality=state.quality)
    try:
        obs, _ = env.reset(seed=state.seed, options={"arena_index": state.arena_index})
        for action in state.actions:
            obs, *_ = env.step(action)
        return obs
    finally:
        env.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(OUT))
    parser.add_argument("--png", help="also write the frames side by side to this PNG, to look at")
    args = parser.parse_args()
    frames = {s.name: render(s) for s in STATES}
    np.savez_compressed(args.out, **frames)
    print(f"wrote {len(frames)} frames to {args.out} ({Path(args.out).stat().st_size // 1024} KiB)")
    if args.png:
        import imageio.v2 as imageio

        imageio.imwrite(args.png, np.hstack(list(frames.values())))
        print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
