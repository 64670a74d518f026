"""The env refuses misuse with a clear error instead of casting or carrying on (issue 17)."""

import pickle
import threading

import numpy as np
import pytest

from sipp_pomdp.arena.env import ArenaEnv
from sipp_pomdp.arena.world import MAX_RENDER_SIZE


@pytest.fixture
def env():
    env = ArenaEnv("goal")
    env.reset(seed=0)
    yield env
    env.close()


@pytest.mark.parametrize("action, error, words", [
    (3.5, TypeError, "got 3.5"), (-0.5, TypeError, "got -0.5"), (3.0, TypeError, "got 3.0"),
    ("3", TypeError, "got str"), (True, TypeError, "got True"), (np.bool_(False), TypeError, "got"),
    (None, TypeError, "got NoneType"), (np.array([1, 2]), ValueError, "shape (2,)"),
    (np.array(2.0), TypeError, "integer"), (9, ValueError, "0..8, got 9"), (-1, ValueError, "got -1"),
])
def test_bad_actions_are_refused_not_cast(env, action, error, words):
    with pytest.raises(error, match="action") as err:
        env.step(action)
    assert words in str(err.value)


@pytest.mark.parametrize("action", [4, np.int64(4), np.uint8(4), np.array(4), np.array(4, dtype=np.int16)])
def test_integer_actions_of_any_kind_step(env, action):
    assert env.step(action)[0].shape == (84, 84, 3)


def test_step_after_the_episode_ended_needs_a_reset():
    env = ArenaEnv("goal", max_steps=2)
    env.reset(seed=0)
    env.step(0)
    assert env.step(0)[3] is True  # truncated
    with pytest.raises(RuntimeError, match="episode has ended.*reset"):
        env.step(0)
    env.reset()
    env.step(0)
    env.close()


def test_a_closed_env_says_so(env):
    env.close()
    for call in (lambda: env.step(0), lambda: env.reset(), lambda: env.render_overhead(64)):
        with pytest.raises(RuntimeError, match="closed ArenaEnv"):
            call()


def test_render_size_has_a_maximum(env):
    with pytest.raises(ValueError, match=f"render_size must be 1 to {MAX_RENDER_SIZE} pixels"):
        ArenaEnv("goal", render_size=100_000)
    with pytest.raises(ValueError, match=f"1 to {MAX_RENDER_SIZE}"):
        env.render_overhead(MAX_RENDER_SIZE + 1)


@pytest.mark.parametrize("when", ["before reset", "mid-episode"])
def test_the_env_pickles_at_any_time_and_goes_on_the_same(when):
    env = ArenaEnv("goal")
    if when == "mid-episode":
        env.reset(seed=3)
        for _ in range(5):
            env.step(1)
    copy = pickle.loads(pickle.dumps(env))
    if when == "before reset":
        env.reset(seed=3)
        copy.reset(seed=3)
    for action in (1, 4, 7):
        a, b = env.step(action), copy.step(action)
        assert np.array_equal(a[0], b[0]) and a[1:4] == b[1:4]
        assert np.array_equal(a[4]["agent_pos"], b[4]["agent_pos"])
    env.close()
    copy.close()


def test_use_from_a_second_thread_is_a_clear_error(env):
    errors = []

    def step():
        try:
            env.step(0)
        except RuntimeError as exc:
            errors.append(str(exc))

    thread = threading.Thread(target=step)
    thread.start()
    thread.join()
    assert errors and "not thread-safe" in errors[0] and "its own env" in errors[0]
    env.step(0)  # the owning thread goes on


@pytest.mark.parametrize("seed, error", [(-1, ValueError), (1.5, TypeError), ("7", TypeError), (True, TypeError)])
def test_bad_seeds_are_refused(env, seed, error):
    with pytest.raises(error, match="seed must be None or an integer >= 0"):
        env.reset(seed=seed)
