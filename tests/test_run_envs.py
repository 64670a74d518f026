"""run.envs: the one list of env keys that train, evaluate and record pass to ArenaEnv."""

import inspect

from sipp_pomdp.arena.env import ArenaEnv
from sipp_pomdp.run.envs import ENV_KEYS, arena_kwargs


def test_every_env_key_is_an_arena_env_keyword():
    params = inspect.signature(ArenaEnv.__init__).parameters
    assert all(params[k].kind is inspect.Parameter.KEYWORD_ONLY for k in ENV_KEYS)


def test_arena_kwargs_leave_null_keys_at_their_default_and_drop_the_rest():
    env = {"kind": "arena", "name": "goal", "frame_skip": 2, "max_steps": None, "frame_stack": 4, "size": 64}
    assert arena_kwargs(env) == {"frame_skip": 2, "size": 64}


def test_an_arena_episode_ends_with_how_high_it_climbed_and_how_near_it_came():
    """Training logs episode_highest and episode_closest from these (issue 50: goal on wall's runs
    never succeed, so the columns show whether they climb the wall and near the goal)."""
    from sipp_pomdp.arena.scripted import WaypointController, task_route
    from sipp_pomdp.run.config import resolve_config
    from sipp_pomdp.run.envs import make_env

    env = make_env(resolve_config("ppo", "arena", "goal_on_wall", 0)["env"])
    env.reset(seed=1)
    controller = WaypointController(task_route("goal_on_wall", env.unwrapped))
    while True:
        _, _, terminated, truncated, info = env.step(controller.act(env.unwrapped))
        if terminated or truncated:
            break
        assert "highest" not in info  # only at an episode's end
    assert info["success"] and info["highest"] > 1.9  # up the ramp onto the 2-high wall
    assert info["closest_to_goal"] < 2.0
    env.close()
