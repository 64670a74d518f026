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
