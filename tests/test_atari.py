"""Atari under the Machado et al. (2018) protocol: what a user relies on when comparing scores."""

import numpy as np
import pytest

from sipp_pomdp.atari import MACHADO_PROTOCOL, AtariProtocol, make_atari_env, make_atari_vector_env, rom_id

BACKENDS = ["ale", "gymnasium"]


def _random_actions(env, rng):
    return rng.integers(0, env.single_action_space.n, size=env.num_envs)


def test_default_protocol_is_machado_et_al():
    p = AtariProtocol()
    assert p == MACHADO_PROTOCOL
    assert p.repeat_action_probability == 0.25
    assert p.frameskip == 4
    assert (p.frame_size, p.grayscale, p.frame_stack) == (84, True, 4)
    assert p.terminal_on_life_loss is False
    assert p.max_frames_per_episode == 108_000 and p.max_agent_steps_per_episode == 27_000
    assert p.full_action_space is False
    assert p.reward_clipping is False
    with pytest.raises(ValueError):
        AtariProtocol(repeat_action_probability=1.5)


def test_game_names():
    for name in ["Gravitar", "gravitar", "ALE/Gravitar-v5", "GravitarNoFrameskip-v4"]:
        assert rom_id(name) == "gravitar"
    assert rom_id("MontezumaRevenge") == "montezuma_revenge"
    assert rom_id("ALE/MsPacman-v5") == "ms_pacman"
    with pytest.raises(ValueError, match="did you mean gravitar"):
        rom_id("Gravitr")


@pytest.mark.parametrize("game", ["Gravitar", "Venture", "Solaris"])
def test_hard_exploration_games_step_under_the_protocol(game):
    env = make_atari_vector_env(game, num_envs=2, seed=0)
    try:
        assert env.protocol == MACHADO_PROTOCOL
        assert env.backend == "ale"  # the installed ale-py has a native vector env
        obs, info = env.reset()
        assert obs.shape == (2, 4, 84, 84) and obs.dtype == np.uint8
        lives = info["lives"].copy()
        assert (lives > 0).all()
        rng = np.random.default_rng(0)
        for step in range(1, 3001):
            obs, reward, terminated, truncated, info = env.step(_random_actions(env, rng))
            assert obs.shape == (2, 4, 84, 84) and reward.shape == (2,)
            assert (info["episode_frame_number"] == 4 * step).all()  # frame-skip 4
            lost = info["lives"] < lives
            if lost.any():
                assert not terminated[lost].any(), "a lost life must not end the episode"
                assert (info["lives"][lost] > 0).all()
                break
        else:
            pytest.fail(f"{game}: no life lost in 3000 random steps")
    finally:
        env.close()


def test_minimal_action_set():
    env = make_atari_vector_env("Pong", num_envs=1, seed=0)
    assert env.single_action_space.n == 6  # Pong's minimal set; the full set has 18
    env.close()


def test_sticky_actions_are_the_randomness():
    """Same actions, different seeds: identical without sticky actions, different with them."""
    def diverges(p):
        env = make_atari_vector_env("Gravitar", 2, seed=0, protocol=AtariProtocol(repeat_action_probability=p))
        env.reset()
        rng = np.random.default_rng(1)
        differ = False
        for _ in range(100):
            a = rng.integers(env.single_action_space.n)
            obs, *_ = env.step(np.array([a, a]))
            differ |= not np.array_equal(obs[0], obs[1])
        env.close()
        return differ

    assert not diverges(0.0)
    assert diverges(0.25)


@pytest.mark.parametrize("backend", BACKENDS)
def test_episodes_truncate_at_the_frame_cap(backend):
    env = make_atari_vector_env(
        "Gravitar", 2, seed=0, protocol=AtariProtocol(max_frames_per_episode=200), backend=backend
    )
    try:
        assert env.protocol.max_frames_per_episode == 200
        env.reset()
        rng = np.random.default_rng(0)
        for step in range(1, 51):
            obs, reward, terminated, truncated, info = env.step(_random_actions(env, rng))
            assert obs.shape == (2, 4, 84, 84) and obs.dtype == np.uint8
            if step < 50:
                assert not truncated.any()
        assert truncated.all() and not terminated.any()
        assert (info["episode"]["l"] == 50).all() and info["_episode"].all()
        assert (info["episode_frame_number"] == 200).all()
    finally:
        env.close()


@pytest.mark.parametrize("backend", BACKENDS)
def test_raw_episode_scores_are_in_info(backend):
    env = make_atari_vector_env(
        "SpaceInvaders", 2, seed=0, protocol=AtariProtocol(max_frames_per_episode=1600), backend=backend
    )
    try:
        env.reset()
        rng = np.random.default_rng(0)
        running = np.zeros(2)
        scores, rewards_seen = [], []
        for _ in range(401):
            _, reward, terminated, truncated, info = env.step(_random_actions(env, rng))
            running += reward
            rewards_seen.append(reward)
            if "episode" in info:
                done = info["_episode"]
                np.testing.assert_array_equal(info["episode"]["r"][done], running[done])  # integer scores: exact sums
                scores += list(info["episode"]["r"][done])
                running[done] = 0
        assert len(scores) >= 2
        assert max(scores) > 0
        assert np.max(rewards_seen) > 1  # raw score increments (5..30 points), not clipped to 1
    finally:
        env.close()


def test_backends_and_the_single_env_give_the_same_frames():
    """Without sticky actions the game is deterministic, so the ALE vector env, the
    Gymnasium vector env and the single env must agree pixel for pixel, including
    the reset-padded stack of a new episode after the frame cap."""
    protocol = AtariProtocol(repeat_action_probability=0.0, max_frames_per_episode=120)
    ale = make_atari_vector_env("Gravitar", 2, seed=0, protocol=protocol, backend="ale")
    gym_vec = make_atari_vector_env("Gravitar", 2, seed=0, protocol=protocol, backend="gymnasium")
    single = make_atari_env("ALE/Gravitar-v5", protocol=protocol)
    try:
        obs_a, _ = ale.reset()
        obs_g, _ = gym_vec.reset()
        obs_s, _ = single.reset(seed=0)
        assert single.observation_space.shape == (4, 84, 84)
        np.testing.assert_array_equal(obs_a, obs_g)
        np.testing.assert_array_equal(obs_a[0], obs_s)
        assert (obs_a[:, 0] == obs_a[:, 3]).all()  # a new episode's stack repeats its first frame
        rng = np.random.default_rng(0)
        for step in range(35):  # the cap ends the episode at step 30; the next obs starts a new one
            actions = rng.integers(0, 18, size=2)
            obs_a, reward_a, _, trunc_a, _ = ale.step(actions)
            obs_g, reward_g, _, trunc_g, _ = gym_vec.step(actions)
            np.testing.assert_array_equal(obs_a, obs_g)
            np.testing.assert_array_equal(trunc_a, trunc_g)
            np.testing.assert_array_equal(reward_a, reward_g)
            if step < 30:
                obs_s, *_ = single.step(int(actions[0]))
                np.testing.assert_array_equal(obs_a[0], obs_s)
            if step == 30:
                assert (obs_a[:, 0] == obs_a[:, 3]).all()
    finally:
        ale.close()
        gym_vec.close()
        single.close()


def test_bad_input_is_rejected():
    with pytest.raises(ValueError, match="num_envs"):
        make_atari_vector_env("Gravitar", 0, seed=0)
    with pytest.raises(ValueError, match="backend"):
        make_atari_vector_env("Gravitar", 1, seed=0, backend="envpool")


def test_short_atari_train_with_rnd_sipp_writes_a_complete_run_directory(tmp_path, monkeypatch):
    """`sipp-pomdp train --atari ... --agent atari_rnd_sipp`, shrunk to seconds: every artifact of
    a run directory, RND's metrics, REPLAY of the best episode, raw scores as episode_return."""
    import csv
    import functools

    import yaml

    from sipp_pomdp import atari
    from sipp_pomdp.agent import load_policy
    from sipp_pomdp.run.config import resolve_config
    from sipp_pomdp.run import envs as run_envs
    from sipp_pomdp.run.train import train

    full_length_env = atari.make_atari_env
    # 50-step episodes, so that many finish in a short run (and score: random Asterix always does)
    monkeypatch.setattr(run_envs, "make_atari_env",  # where the run layer's env factory looks it up
                        functools.partial(atari.make_atari_env, protocol=AtariProtocol(max_frames_per_episode=200)))
    config = resolve_config("atari_rnd_sipp", "atari", "Asterix", seed=0, total_steps=256, num_envs=2,
                            sets=["ppo.n_steps=32", "rnd.init_steps=8", "train.checkpoint_every=128",
                                  "replay.prob=0.5"])
    run_dir = tmp_path / "run"
    last = train(config, run_dir, progress=False)

    stored = yaml.safe_load((run_dir / "config.yaml").read_text())
    assert stored["env"] == {"kind": "atari", "name": "Asterix"}
    assert stored["agent"]["name"] == "atari_rnd_sipp" and stored["agent"]["rnd"]["enabled"]
    with open(run_dir / "metrics.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) >= 4 and int(rows[-1]["live_steps"]) >= 256
    for column in ("episode_return", "sps", "replay_fraction", "buffer_size", "intrinsic_reward",
                   "value_loss_int", "rnd_loss"):
        assert column in rows[0]
    assert all(r["success_rate"] == "" for r in rows)  # no success on Atari
    assert all(float(r["intrinsic_reward"]) > 0 for r in rows)
    scores = [float(r["episode_return"]) for r in rows if r["episode_return"]]
    assert scores and max(scores) > 50  # raw game scores (50 a fruit), not clipped rewards
    assert int(rows[-1]["buffer_size"]) == 1  # the imitation buffer holds one episode on Atari
    assert any(float(r["replay_fraction"]) > 0 for r in rows)
    assert last["live_steps"] == int(rows[-1]["live_steps"])

    assert list((run_dir / "tb").glob("events.out.tfevents.*"))
    periodic = sorted(p.name for p in (run_dir / "checkpoints").glob("step_*.pt"))
    assert len(periodic) >= 2 and periodic[-1] == f"step_{int(rows[-1]['live_steps']):09d}.pt"
    assert (run_dir / "checkpoints" / "latest.pt").is_file()
    assert (run_dir / "final.pt").is_file() and (run_dir / "videos").is_dir()

    policy, loaded = load_policy(run_dir)
    assert loaded["agent"]["name"] == "atari_rnd_sipp"
    env = make_atari_vector_env("Asterix", 2, seed=1)
    obs, _ = env.reset()
    actions = policy.act(obs)
    assert actions.shape == (2,) and ((0 <= actions) & (actions < env.single_action_space.n)).all()
    num_actions = int(env.single_action_space.n)
    env.close()

    # RUN/protocol.yaml: how the envs played the game (this run's shortened frame cap included),
    # kept out of config.yaml so that --resume's comparison of configs is unchanged
    import ale_py
    import gymnasium as gym

    protocol = yaml.safe_load((run_dir / "protocol.yaml").read_text())
    machado = {"game": "asterix", "repeat_action_probability": 0.25, "frameskip": 4, "frame_size": 84,
               "grayscale": True, "frame_stack": 4, "terminal_on_life_loss": False,
               "max_frames_per_episode": 108_000, "max_agent_steps_per_episode": 27_000,
               "full_action_space": False, "action_set": "minimal", "num_actions": num_actions,
               "noop_max": 0, "fire_reset": False, "maxpool": True, "reward_clipping": False,
               "backend": "gymnasium", "ale_py": ale_py.__version__, "gymnasium": gym.__version__}
    assert protocol == {**machado, "max_frames_per_episode": 200, "max_agent_steps_per_episode": 50,
                        "recorded": "when the run started"}
    unshortened_env = full_length_env("Asterix")
    unshortened = atari.protocol_record(unshortened_env)
    unshortened_env.close()
    assert unshortened == machado  # what a real run records
    assert "protocol" not in stored and not any(k in stored["env"] for k in ("frameskip", "backend"))

    # a run from before protocol.yaml (here: killed after its last checkpoint) resumes and gets one
    (run_dir / "protocol.yaml").unlink()
    (run_dir / "final.pt").unlink()
    config_text = (run_dir / "config.yaml").read_text()
    train(config, run_dir, resume=True, progress=False)
    assert (run_dir / "final.pt").is_file() and (run_dir / "config.yaml").read_text() == config_text
    resumed = yaml.safe_load((run_dir / "protocol.yaml").read_text())
    assert resumed["recorded"].startswith(f"on resume at live step {rows[-1]['live_steps']}")
    assert {k: v for k, v in resumed.items() if k != "recorded"} == {k: v for k, v in protocol.items()
                                                                     if k != "recorded"}
    assert not list(run_dir.glob(".*.tmp*"))  # written atomically: no temp file left

    # report reads the run as before
    from sipp_pomdp.run import report

    assert report.find_run_dirs([tmp_path]) == [run_dir.resolve()]
    loaded_run = report.load_run(run_dir)
    assert (loaded_run.env_kind, loaded_run.agent, loaded_run.last_step) == (
        "atari", "atari_rnd_sipp", int(rows[-1]["live_steps"]))
