"""make_vector_env(..., vectorization="shared"): a share of the copies stepped in this process,
the rest in workers, stepping exactly as Gymnasium's SyncVectorEnv in same-step autoreset."""

import gymnasium
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode

from sipp_pomdp.envs import FRAME_STACK, _stacked_env_fn, make_vector_env
from sipp_pomdp.vector import SharedVectorEnv


def _same(a, b) -> bool:
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype == object or b.dtype == object:
        return a.shape == b.shape and all(x == y or (x is None and y is None) for x, y in zip(a.ravel(), b.ravel()))
    return np.array_equal(a, b, equal_nan=True)


def test_shared_vector_env_steps_as_gymnasiums_same_step_vector_env():
    fns = [_stacked_env_fn("goal", FRAME_STACK, {"max_steps": 9}) for _ in range(3)]
    expected = gymnasium.vector.SyncVectorEnv(fns, autoreset_mode=AutoresetMode.SAME_STEP)
    shared = SharedVectorEnv(fns, workers=1)  # copies 0-1 stepped here, copy 2 in a worker
    try:
        assert shared.metadata["autoreset_mode"] == AutoresetMode.SAME_STEP
        assert shared.observation_space == expected.observation_space
        obs_a, info_a = expected.reset(seed=5)
        obs_b, info_b = shared.reset(seed=5)
        assert np.array_equal(obs_a, obs_b) and info_a.keys() == info_b.keys()
        assert all(_same(info_a[k], info_b[k]) for k in info_a)
        rng = np.random.default_rng(0)
        ended = 0
        for _ in range(20):
            actions = rng.integers(0, 9, size=3)
            a, b = expected.step(actions), shared.step(actions)
            for x, y in zip(a[:4], b[:4]):  # obs, rewards, terminations, truncations
                assert np.array_equal(x, y)
            assert a[4].keys() == b[4].keys()
            for key in a[4]:
                if key == "final_info":
                    continue
                if key == "final_obs":
                    ends = a[4]["_final_obs"]
                    assert all(np.array_equal(a[4][key][i], b[4][key][i]) for i in np.flatnonzero(ends))
                    ended += int(ends.sum())
                else:
                    assert _same(a[4][key], b[4][key]), key
            if "final_info" in a[4]:
                for key in a[4]["final_info"]:
                    assert _same(a[4]["final_info"][key], b[4]["final_info"][key]), key
        assert ended >= 3  # episodes of 9 steps: every copy ended and reset at least once
    finally:
        expected.close()
        shared.close()


def test_shared_vector_env_is_offered_by_make_vector_env_and_refuses_bad_input():
    venv = make_vector_env("goal", 2, vectorization="shared")
    try:
        assert isinstance(venv, SharedVectorEnv)
        obs, _ = venv.reset(seed=[1, 2])
        assert obs.shape == (2, FRAME_STACK, 84, 84, 3)
        with pytest.raises(ValueError, match="2 actions"):
            venv.step(np.zeros(3, dtype=int))
        with pytest.raises(ValueError, match="seeds"):
            venv.reset(seed=[1])
        with pytest.raises(ValueError, match="options"):
            venv.reset(options={"x": 1})
    finally:
        venv.close()
    with pytest.raises(ValueError, match="'shared'"):
        make_vector_env("goal", 2, vectorization="threads")
