"""A scripted waypoint controller: drives the agent through arena positions.

Used by the tests to show each task is solvable, and useful to make
demonstrations. Positions are arena coordinates (x, z); actions are the env's
Discrete(9), action = 3 x move + turn over ``arena.env``'s MOVES (none, forward,
backward) and TURNS (none, right, left): 0 none, 1 right, 2 left, 3 forward,
4 forward-right, 5 forward-left, 6 backward, 7 backward-right, 8 backward-left;
this controller uses 0 to 5.
The agent keeps its momentum as Animal-AI's does (top speed ~49 u/s, ~7 units
of coasting), so the controller brakes (the no-move action) before each
waypoint but the last, and turns in place only once nearly stopped.
"""

from __future__ import annotations

import math

FORWARD, RIGHT, LEFT = 3, 1, 2  # move index 1 (x 3), turn indices 1 and 2: add a turn to FORWARD to drive and turn
NOOP = 0
STEP_SECONDS = 0.12  # one agent step at the default decision_period 3 x frame_skip 2
STOP_PER_SPEED = 0.02 * 0.8784 / (1 - 0.8784)  # coasting distance per u/s on no-move (x0.9 and drag a frame)
CREEP_SPEED = 1.5  # below this the agent may always drive on (a step from rest covers ~1.4 units to a stop)
SPEED_GAIN_PER_STEP = 7.0  # at most what one forward step adds to the speed (6 frames x 1.17 u/s)


def bearing(agent_xz, target_xz) -> float:
    """Animal-AI rotation (degrees clockwise from +z) that faces the target."""
    return math.degrees(math.atan2(target_xz[0] - agent_xz[0], target_xz[1] - agent_xz[1])) % 360.0


def heading_error(rotation: float, target_rotation: float) -> float:
    """Signed degrees to turn clockwise (positive) to face target_rotation."""
    return (target_rotation - rotation + 180.0) % 360.0 - 180.0


def steer(rotation: float, agent_xz, target_xz, speed: float = 0.0, brake: bool = False,
          turn_only_above: float = 15.0) -> int:
    """One action toward the target.

    Far off its bearing: turn, with no move (which also brakes). Else drive, with a turn to
    correct, unless ``brake`` and one more forward step would leave too little room to stop
    (nearly at rest it drives on: it stops within about a step's coast of the target).
    """
    err = heading_error(rotation, bearing(agent_xz, target_xz))
    turn = (RIGHT if err > 0 else LEFT) if abs(err) > 4.0 else NOOP
    if abs(err) > turn_only_above:
        return turn
    if brake and speed > CREEP_SPEED:
        room = math.dist(agent_xz, target_xz)
        if speed * STEP_SECONDS + (speed + SPEED_GAIN_PER_STEP) * STOP_PER_SPEED > room:
            return turn  # no move: quick stop
    return FORWARD + turn


def face(rotation: float, target_rotation: float, tolerance: float = 6.0) -> int | None:
    """A turn action toward target_rotation, or None once within tolerance."""
    err = heading_error(rotation, target_rotation)
    if abs(err) <= tolerance:
        return None
    return RIGHT if err > 0 else LEFT


class WaypointController:
    """Visits waypoints (x, z) in order; ``act(env)`` reads the unwrapped ArenaEnv's state.

    It brakes to stop at every waypoint but the last (through which it may drive at speed).
    """

    def __init__(self, waypoints, reach: float = 0.8):
        self.waypoints = [tuple(w) for w in waypoints]
        self.reach = reach
        self.index = 0

    @property
    def done(self) -> bool:
        return self.index >= len(self.waypoints)

    def act(self, env) -> int:
        pos, vel = env.agent_position, env.agent_velocity
        xz = (pos[0], pos[2])
        while not self.done and math.dist(xz, self.waypoints[self.index]) < self.reach:
            self.index += 1
        if self.done:
            return NOOP
        last = self.index == len(self.waypoints) - 1
        return steer(env.agent_rotation, xz, self.waypoints[self.index], math.hypot(vel[0], vel[2]), brake=not last)


def _of_type(env, name):
    return [o for o in env.world.objects if o.type == name]


def task_route(task: str, env) -> list[tuple[float, float]]:
    """Waypoints (x, z) that solve the SIPP task ``task`` from the env's current episode.

    Read from the episode's actual agent, goal and object positions (the task files of
    tools/make_task_arenas.py: starts and goals drawn at every reset).
    """
    agent = env.agent_position
    ax, az = float(agent[0]), float(agent[2])
    goal = env.goal_positions()[0]
    gx, gz = float(goal[0]), float(goal[2])
    if task == "goal":
        return [(gx, gz)]
    if task == "goal_behind_wall":
        wall = _of_type(env, "Wall")[0]
        (cx, _, cz), length = wall.position, wall.size[0]
        along_x = round(wall.rotation) % 180 == 0  # the wall's length runs along x, else along z
        u = (1.0, 0.0) if along_x else (0.0, 1.0)  # its length direction
        n = (0.0, 1.0) if along_x else (1.0, 0.0)  # its normal
        side = lambda x, z: (x - cx) * n[0] + (z - cz) * n[1]  # noqa: E731 - signed offset from the wall
        s_agent, s_goal = side(ax, az), side(gx, gz)
        ends = []
        for sign in (1.0, -1.0):
            ex, ez = cx + sign * (length / 2 + 1.5) * u[0], cz + sign * (length / 2 + 1.5) * u[1]
            near = (ex + math.copysign(2.5, s_agent) * n[0], ez + math.copysign(2.5, s_agent) * n[1])
            far = (ex + math.copysign(2.5, s_goal) * n[0], ez + math.copysign(2.5, s_goal) * n[1])
            ends.append((math.dist((ax, az), near) + math.dist(far, (gx, gz)), [near, far]))
        return min(ends)[1] + [(gx, gz)]
    if task == "goal_tunnel":  # the tunnel's axis runs along z, open at z = 15 and 25
        entrance = (20.0, 11.0) if az < 20 else (20.0, 29.0)
        return [entrance, (gx, gz)]
    if task == "goal_occluded_tunnel":
        # Along the box at the near entrance (z = 14 or 26), from its east end, pushing it west out of
        # the way; back out, then in through the cleared entrance.
        flip = (lambda z: z) if az < 20 else (lambda z: 40.0 - z)  # noqa: E731 - mirror for the north side
        start = [(ax, 9.0)] if ax < 15 and flip(az) > 9 else []  # out to the near side's z = 9 line first
        route = [(31.0, 9.0), (31.0, 13.2), (28.0, 14.0), (11.0, 14.0), (14.0, 10.0), (20.0, 10.0)]
        return [(x, flip(z)) for x, z in start + route] + [(gx, gz)]
    if task == "goal_on_wall":  # around the L-shaped wall to the ramp's foot, up it, along the L
        route = []
        if az > 7:
            side_x = 37.0 if ax >= 20 else 3.0
            route += [(side_x, az), (side_x, 5.0)]
        return route + [(20.0, 5.0), (20.0, 10.0), (20.0, 27.5), (gx, gz)]
    raise ValueError(f"no scripted route for task {task!r}")
