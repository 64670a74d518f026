"""Each of the five SIPP tasks is solvable by a scripted controller, and reward follows."""

import numpy as np
import pytest

from sipp_pomdp.arena.env import ArenaEnv
from sipp_pomdp.arena.scripted import WaypointController
from sipp_pomdp.envs import resolve_arena

# Arena 0 of each task file (the unturned layout, first agent start) and a route.
ROUTES = {
    "goal": [(20, 31)],
    "goal_behind_wall": [(10, 12), (10, 28), (20, 30)],  # around the wall's left end
    "goal_tunnel": [(20, 9), (20, 20)],  # to the south entrance, then inside
    # along the box blocking the south entrance, pushing it out of the way, then in
    "goal_occluded_tunnel": [(31, 9), (31, 13.2), (28, 14.0), (11, 14.0), (14, 10), (20, 10), (20, 20)],
    "goal_on_wall": [(20, 4), (20, 10), (20, 27.5), (30, 28)],  # up the ramp, along the L
}


def drive(task, route, max_steps=1000, arena_index=0):
    env = ArenaEnv(resolve_arena(task), arena_index=arena_index)
    env.reset(seed=0)
    controller = WaypointController(route)
    total, heights = 0.0, []
    for _ in range(max_steps):
        _, reward, terminated, truncated, info = env.step(controller.act(env))
        total += reward
        heights.append(info["agent_pos"][1])
        if terminated or truncated:
            break
    return env, total, terminated, info, heights


@pytest.mark.parametrize("task", sorted(ROUTES))
def test_scripted_controller_solves_task(task):
    env, total, terminated, info, _ = drive(task, ROUTES[task])
    assert terminated and info["success"], f"{task}: ended at {info['agent_pos']} without the goal"
    assert total == 1.0  # binary reward: exactly one 1 when the goal is reached
    assert info["passed"] is True
    env.close()


def test_straight_at_the_goal_behind_wall_is_blocked():
    env, total, terminated, info, _ = drive("goal_behind_wall", [(15, 30)], max_steps=150)
    assert not info["success"] and total == 0.0
    assert info["agent_pos"][2] < 19.6  # stopped by the wall's near face (z = 19.5)


def test_tunnel_walls_are_solid():
    # Drive at the goal straight through the tunnel's side wall.
    env, total, _, info, _ = drive("goal_tunnel", [(5, 20), (20, 20)], max_steps=200)
    assert not info["success"] and abs(info["agent_pos"][0] - 16) < 1.0


def test_box_blocks_the_tunnel_until_pushed():
    env, total, _, info, _ = drive("goal_occluded_tunnel", [(20, 9), (20, 20)], max_steps=200)
    assert not info["success"] and info["agent_pos"][2] < 14.0
    # the successful route moves the box well clear of the entrance (x 18..22)
    env, *_ = drive("goal_occluded_tunnel", ROUTES["goal_occluded_tunnel"])
    box = [o for o in env.world.objects if o.type == "LightBlock"][0]
    body = env.world.model.body(f"LightBlock_{env.world.objects.index(box)}").id
    assert env.data.xpos[body][0] < 20 - 4.5 - 2


def test_leaving_the_wall_drops_the_agent_to_the_floor():
    # Up the ramp onto the wall's long arm, then off its side.
    env, total, terminated, info, heights = drive("goal_on_wall", [(20, 4), (20, 10), (20, 22), (14, 22)],
                                                  max_steps=300)
    assert max(heights) > 1.9  # it was on top of the wall (2 high)
    assert heights[-1] < 0.05 and not info["success"]  # and fell back to the floor


def test_reset_seed_draws_the_start_from_the_predefined_set():
    env = ArenaEnv(resolve_arena("goal"))
    starts = set()
    for seed in range(40):
        _, info = env.reset(seed=seed)
        starts.add((info["arena_index"], tuple(np.round(info["agent_pos"], 3)), tuple(np.round(info["goal_pos"], 3))))
    assert len({s[0] for s in starts}) == len(env.config.arenas) == 8
    assert len(starts) == 8  # each arena index is one fixed start
