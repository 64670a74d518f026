"""How near an arena episode came to its goal: the measure evaluate reports and training logs."""

from __future__ import annotations

import math

import numpy as np


#: the keys of ``Approach.result``: what an arena episode's last info carries (run/envs.py, EpisodeApproach)
APPROACH_KEYS = ("closest_to_goal", "highest", "goal_height")


class Approach:
    """How near one arena episode came to its goal, from the env's ``info`` at each step.

    ``closest_to_goal``: the least distance (arena units, x, y and z) between the agent's base and
    the nearest good goal's base over the steps where a goal was left (an eaten goal has no
    position). ``highest``: the greatest height of the agent's base above the floor, to compare
    with ``goal_height``, the goal's base at the episode's start.
    """

    def __init__(self, info: dict):
        self.closest = math.inf
        self.highest = -math.inf
        self.goal_height = float(info["goal_pos"][1])
        self.update(info)

    def update(self, info: dict) -> None:
        agent, goal = info["agent_pos"], info["goal_pos"]
        self.highest = max(self.highest, float(agent[1]))
        if not np.isnan(goal).any():
            self.closest = min(self.closest, float(np.linalg.norm(np.asarray(agent) - np.asarray(goal))))

    def result(self) -> dict:
        return {"closest_to_goal": self.closest if math.isfinite(self.closest) else None,
                "highest": self.highest, "goal_height": self.goal_height}


def tracks_approach(info: dict) -> bool:
    return "agent_pos" in info and "goal_pos" in info and not np.isnan(info["goal_pos"]).any()
