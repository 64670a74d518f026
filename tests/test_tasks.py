"""Each of the five SIPP tasks is solvable by a scripted controller, and reward follows.

The task files draw the agent's start (and, in goal and goal_behind_wall, the goal) at every
reset; the scripted routes are worked out from each episode's actual positions.
"""

import numpy as np
import pytest

from sipp_pomdp.arena.env import ArenaEnv
from sipp_pomdp.arena.scripted import WaypointController, task_route
from sipp_pomdp.envs import resolve_arena

TASKS = ("goal", "goal_behind_wall", "goal_tunnel", "goal_occluded_tunnel", "goal_on_wall")


def drive(env, route, max_steps=1000):
    controller = WaypointController(route)
    total, heights, info, terminated = 0.0, [], {}, False
    for _ in range(max_steps):
        _, reward, terminated, truncated, info = env.step(controller.act(env))
        total += reward
        heights.append(info["agent_pos"][1])
        if terminated or truncated:
            break
    return total, terminated, info, heights


def arena_file(tmp_path, text_items):
    path = tmp_path / "arena.yaml"
    path.write_text("!ArenaConfig\narenas:\n  0: !Arena\n    t: 1000\n    items:\n" + text_items)
    return path


def item(name, x, z, rot=0, y=0, size=None):
    text = (f"    - !Item\n      name: {name}\n      positions: [!Vector3 {{x: {x}, y: {y}, z: {z}}}]\n"
            f"      rotations: [{rot}]\n")
    if size:
        text += f"      sizes: [!Vector3 {{x: {size[0]}, y: {size[1]}, z: {size[2]}}}]\n"
    return text


@pytest.mark.parametrize("task", TASKS)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_scripted_controller_solves_task(task, seed):
    env = ArenaEnv(resolve_arena(task))
    env.reset(seed=seed)
    route = task_route(task, env)
    total, terminated, info, _ = drive(env, route)
    assert terminated and info["success"], f"{task} seed {seed}: ended at {info['agent_pos']} via {route}"
    assert total == 1.0  # binary reward: exactly one 1 when the goal is reached
    assert info["passed"] is True
    env.close()


def test_straight_at_the_goal_behind_wall_is_blocked(tmp_path):
    wall = item("Wall", 20, 20, size=(24, 3, 1))
    env = ArenaEnv(arena_file(tmp_path, item("Agent", 15, 8) + wall + item("GoodGoal", 15, 30)))
    env.reset(seed=0)
    total, _, info, _ = drive(env, [(15, 30)], max_steps=150)
    assert not info["success"] and total == 0.0
    assert info["agent_pos"][2] < 19.6  # stopped by the wall's near face (z = 19.5)


def test_tunnel_walls_are_solid(tmp_path):
    # Drive at the goal straight through the tunnel's side wall, at full speed.
    tunnel = item("CylinderTunnelTransparent", 20, 20, size=(8, 5, 10))
    env = ArenaEnv(arena_file(tmp_path, item("Agent", 3, 20, rot=90) + tunnel + item("GoodGoal", 20, 20)))
    env.reset(seed=0)
    total, _, info, _ = drive(env, [(20, 20)], max_steps=200)
    assert not info["success"] and abs(info["agent_pos"][0] - 16) < 1.0


def test_box_blocks_the_tunnel_until_pushed():
    env = ArenaEnv(resolve_arena("goal_occluded_tunnel"))
    env.reset(seed=0)
    total, _, info, _ = drive(env, [(20, 9), (20, 20)] if env.agent_position[2] < 20 else [(20, 31), (20, 20)],
                              max_steps=200)
    assert not info["success"] and (info["agent_pos"][2] < 14.0 or info["agent_pos"][2] > 26.0)
    # the successful route moves the box at the near entrance well clear of it (x 16..24)
    env.reset(seed=0)
    near_z = 14.0 if env.agent_position[2] < 20 else 26.0
    drive(env, task_route("goal_occluded_tunnel", env))
    k = next(i for i, o in enumerate(env.world.objects) if o.type == "LightBlock" and o.position[2] == near_z)
    body = env.world.model.body(f"LightBlock_{k}").id
    assert env.data.xpos[body][0] < 16 - 4.5


def test_leaving_the_wall_drops_the_agent_to_the_floor():
    # Up the ramp onto the wall's long arm, then off its side.
    env = ArenaEnv(resolve_arena("goal_on_wall"))
    env.reset(seed=0)
    route = task_route("goal_on_wall", env)[:-2] + [(20, 22), (14, 22)]
    total, terminated, info, heights = drive(env, route, max_steps=400)
    assert max(heights) > 1.9  # it was on top of the wall (2 high)
    assert heights[-1] < 0.05 and not info["success"]  # and fell back to the floor


@pytest.mark.parametrize("task", TASKS)
def test_reset_seed_fixes_the_episode_and_seeds_vary_it(task):
    env = ArenaEnv(resolve_arena(task))
    episodes = []
    for seed in (0, 1, 2, 3, 4, 5, 0):
        _, info = env.reset(seed=seed)
        episodes.append((tuple(np.round(info["agent_pos"], 6)), round(env.agent_rotation, 6),
                         tuple(np.round(info["goal_pos"], 6))))
    assert episodes[0] == episodes[-1]  # the same seed, the same episode
    assert len(set(episodes[:-1])) == 6  # every seed its own start
    starts = {e[0] for e in episodes[:-1]}
    assert len(starts) == 6
    if task in ("goal", "goal_behind_wall"):  # the goal moves too
        assert len({e[2] for e in episodes[:-1]}) == 6
    else:  # the layout is fixed
        assert len({e[2] for e in episodes[:-1]}) == 1
    env.close()
