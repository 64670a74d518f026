"""A scripted waypoint controller: drives the agent through arena positions.

Used by the tests to show each task is solvable, and useful to make
demonstrations. Positions are arena coordinates (x, z); actions are the env's
Discrete(9): 1 forward, 2 backward, 3+1 forward-right, 3+2 forward-left, 1 right, 2 left.
"""

from __future__ import annotations

import math

FORWARD, RIGHT, LEFT = 3, 1, 2  # Discrete(9) = move * 3 + turn; these are move=1 / turn=1,2
NOOP = 0


def bearing(agent_xz, target_xz) -> float:
    """Animal-AI rotation (degrees clockwise from +z) that faces the target."""
    return math.degrees(math.atan2(target_xz[0] - agent_xz[0], target_xz[1] - agent_xz[1])) % 360.0


def heading_error(rotation: float, target_rotation: float) -> float:
    """Signed degrees to turn clockwise (positive) to face target_rotation."""
    return (target_rotation - rotation + 180.0) % 360.0 - 180.0


def steer(rotation: float, agent_xz, target_xz, turn_only_above: float = 15.0) -> int:
    """One action toward the target: turn in place if far off, else drive with correction."""
    err = heading_error(rotation, bearing(agent_xz, target_xz))
    if abs(err) > turn_only_above:
        return RIGHT if err > 0 else LEFT
    if abs(err) > 4.0:
        return FORWARD + (RIGHT if err > 0 else LEFT)
    return FORWARD


def face(rotation: float, target_rotation: float, tolerance: float = 6.0) -> int | None:
    """A turn action toward target_rotation, or None once within tolerance."""
    err = heading_error(rotation, target_rotation)
    if abs(err) <= tolerance:
        return None
    return RIGHT if err > 0 else LEFT


class WaypointController:
    """Visits waypoints (x, z) in order; ``act(env)`` reads the unwrapped ArenaEnv's state."""

    def __init__(self, waypoints, reach: float = 0.6):
        self.waypoints = [tuple(w) for w in waypoints]
        self.reach = reach
        self.index = 0

    @property
    def done(self) -> bool:
        return self.index >= len(self.waypoints)

    def act(self, env) -> int:
        pos = env.agent_position
        xz = (pos[0], pos[2])
        while not self.done and math.dist(xz, self.waypoints[self.index]) < self.reach:
            self.index += 1
        if self.done:
            return NOOP
        return steer(env.agent_rotation, xz, self.waypoints[self.index])
