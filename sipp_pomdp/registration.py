"""Gymnasium ids for the arenas, one per task file; entry points are strings, so nothing heavy loads here.

The tasks are the stems of the packaged ``arenas/*.yaml`` files: adding a task
file adds its id (``goal_behind_wall`` -> ``SippPOMDP/GoalBehindWall-v0``).
"""

from __future__ import annotations

import gymnasium

from sipp_pomdp.arena.files import packaged_arenas


def task_id(task: str) -> str:
    """The Gymnasium id of a task: its file stem in CamelCase, ``goal_on_wall`` -> ``SippPOMDP/GoalOnWall-v0``."""
    return f"SippPOMDP/{''.join(word.capitalize() for word in task.split('_'))}-v0"


# task name (the file stem in arenas/) -> Gymnasium id
TASK_IDS = {task: task_id(task) for task in packaged_arenas()}
ARENA_ID = "SippPOMDP/Arena-v0"


def _register() -> None:
    for task, env_id in TASK_IDS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(env_id, entry_point="sipp_pomdp.envs:make_task_env", kwargs={"task": task})
    if ARENA_ID not in gymnasium.registry:
        gymnasium.register(ARENA_ID, entry_point="sipp_pomdp.arena.env:ArenaEnv")


_register()
