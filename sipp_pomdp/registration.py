"""Gymnasium ids for the arenas; entry points are strings, so nothing heavy loads here."""

from __future__ import annotations

import gymnasium

# task name (the file stem in arenas/) -> Gymnasium id
TASK_IDS = {
    "goal": "SippPOMDP/Goal-v0",
    "goal_behind_wall": "SippPOMDP/GoalBehindWall-v0",
    "goal_tunnel": "SippPOMDP/GoalTunnel-v0",
    "goal_occluded_tunnel": "SippPOMDP/GoalOccludedTunnel-v0",
    "goal_on_wall": "SippPOMDP/GoalOnWall-v0",
}
ARENA_ID = "SippPOMDP/Arena-v0"


def _register() -> None:
    for task, env_id in TASK_IDS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(env_id, entry_point="sipp_pomdp.envs:make_task_env", kwargs={"task": task})
    if ARENA_ID not in gymnasium.registry:
        gymnasium.register(ARENA_ID, entry_point="sipp_pomdp.arena.env:ArenaEnv")


_register()
