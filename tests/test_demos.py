"""Recorded episodes for REPLAY's buffer (sipp-pomdp demos, replay.seed_episodes; run/demos.py)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from sipp_pomdp.agent.config import ConfigError
from sipp_pomdp.cli import main
from sipp_pomdp.run.config import resolve_config
from sipp_pomdp.run.demos import DemoError, load_episodes, record_scripted, save_episodes
from sipp_pomdp.run.envs import make_env


@pytest.fixture(scope="module")
def goal_demos():
    env = resolve_config("sipp_replay", "arena", "goal", 0)["env"]
    episodes, seeds = record_scripted(env, 2, progress=False)
    return env, episodes, seeds


def test_scripted_demos_are_successes_whose_frames_are_what_the_env_shows(goal_demos):
    env_config, episodes, seeds = goal_demos
    assert len(episodes) == 2 and all(e.ret == 1.0 and e.terminated for e in episodes)
    # the stored actions, played again from the same reset, give back the stored frames and rewards
    env = make_env(env_config)
    episode = episodes[0]
    obs, _ = env.reset(seed=seeds[0])
    np.testing.assert_array_equal(episode.stack(0, 4), obs)
    for t, action in enumerate(episode.actions):
        obs, reward, terminated, truncated, _ = env.step(int(action))
        np.testing.assert_array_equal(episode.stack(t + 1, 4), obs)
        assert reward == episode.rewards[t]
    assert terminated
    env.close()


def test_a_demos_file_round_trips_and_is_refused_for_another_env(goal_demos, tmp_path):
    env_config, episodes, seeds = goal_demos
    path = tmp_path / "demos.pt"
    save_episodes(path, episodes, env_config, seeds, source="test")
    loaded = load_episodes(path, env_config)
    for a, b in zip(loaded, episodes):
        np.testing.assert_array_equal(a.frames, b.frames)
        np.testing.assert_array_equal(a.actions, b.actions)
    with pytest.raises(DemoError, match="frame_skip 2 there, 4 here"):
        load_episodes(path, {**env_config, "frame_skip": 4})
    with pytest.raises(DemoError, match="no such file"):
        load_episodes(tmp_path / "missing.pt", env_config)
    torch.save({"something": "else"}, tmp_path / "other.pt")
    with pytest.raises(DemoError, match="not a"):
        load_episodes(tmp_path / "other.pt", env_config)


def test_seed_episodes_needs_replay():
    with pytest.raises(ConfigError, match="replay.seed_episodes needs replay.enabled"):
        resolve_config("ppo", "arena", "goal", 0, sets=["replay.seed_episodes=x.pt"])


def test_a_run_starts_with_the_recorded_episodes_in_its_buffer(goal_demos, tmp_path, capsys):
    env_config, episodes, seeds = goal_demos
    path = tmp_path / "demos.pt"
    save_episodes(path, episodes, env_config, seeds, source="test")
    run_dir = tmp_path / "run"
    assert main(["train", "--task", "goal", "--agent", "sipp_replay", "--steps", "64", "--num-envs", "2",
                 "--set", "ppo.n_steps=32", "--set", "ppo.minibatches=2", "--set", f"replay.seed_episodes={path}",
                 "--run-dir", str(run_dir), "--env-workers", "0", "--no-progress"]) == 0
    state = torch.load(run_dir / "checkpoints" / "latest.pt", weights_only=True)
    stored = state["ppo"]["replay"]["buffer"]["episodes"]
    assert sorted(len(e["actions"]) for e in stored) == sorted(len(e) for e in episodes)
    # a file of another env is refused in one line before the run directory is written (only its lock is there)
    other = tmp_path / "run2"
    assert main(["train", "--task", "goal_tunnel", "--agent", "sipp_replay", "--steps", "64",
                 "--set", f"replay.seed_episodes={path}", "--run-dir", str(other), "--no-progress"]) == 1
    assert "recorded in another env" in capsys.readouterr().err
    assert [p.name for p in other.iterdir()] == [".lock"]


def test_the_demos_command_writes_a_file_that_train_accepts(tmp_path, capsys):
    out = tmp_path / "d.pt"
    assert main(["demos", "--task", "goal", "--episodes", "1", "--out", str(out), "--no-progress"]) == 0
    assert f"--set replay.seed_episodes={out}" in capsys.readouterr().out
    env = resolve_config("sipp_replay", "arena", "goal", 0)["env"]
    assert len(load_episodes(out, env)) == 1
    assert main(["demos", "--task", "nowhere", "--out", str(tmp_path / "x.pt")]) == 2
    assert "unknown task 'nowhere'" in capsys.readouterr().err
