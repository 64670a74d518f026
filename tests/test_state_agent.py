"""The state-based half: the Gaussian head, clipping, Dict flattening, and REPLAY with continuous actions."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
import torch

from sipp_pomdp.agent.heads import CategoricalHead, GaussianHead, make_head
from sipp_pomdp.agent.imitation import Episode
from sipp_pomdp.agent.ppo import PPO
from sipp_pomdp.gym_state import state_env
from sipp_pomdp.run.config import resolve_config
from sipp_pomdp.vector.slots import EnvSlots
from toy_env import Reach, make_reach


def test_the_gaussian_head_is_torch_normal_summed_over_dimensions():
    head = GaussianHead(gym.spaces.Box(-1, 1, (3,), np.float32))
    with torch.no_grad():
        head.log_std.copy_(torch.tensor([-0.5, 0.0, 0.7]))
    mean = torch.randn(5, 3)
    actions = torch.randn(5, 3) * 2
    normal = torch.distributions.Normal(mean, head.log_std.exp().expand_as(mean))
    torch.testing.assert_close(head.log_prob(mean, actions), normal.log_prob(actions).sum(-1), rtol=1e-6, atol=1e-6)
    torch.testing.assert_close(head.entropy(mean), normal.entropy().sum(-1), rtol=1e-6, atol=1e-6)
    # the log-std's gradient flows through both (SB3's log_std is a trained parameter)
    (head.log_prob(mean, actions).sum() + head.entropy(mean).sum()).backward()
    assert head.log_std.grad is not None and head.log_std.grad.abs().sum() > 0
    # samples have the head's spread: std 1 at log_std 0
    wide = GaussianHead(gym.spaces.Box(-1, 1, (2,), np.float32))
    draws = wide.sample(torch.zeros(20000, 2))
    assert draws.std().item() == pytest.approx(1.0, abs=0.03)


def test_heads_are_chosen_from_the_action_space():
    assert isinstance(make_head(gym.spaces.Discrete(4)), CategoricalHead)
    assert isinstance(make_head(gym.spaces.Box(-2, 2, (6,), np.float32)), GaussianHead)
    with pytest.raises(ValueError, match="Discrete or a flat Box"):
        make_head(gym.spaces.Box(0, 1, (2, 2), np.float32))


def _ppo(preset: str, sets=(), num_envs: int = 1, **reach):
    config = resolve_config(preset, "gym", "Reach", seed=0, num_envs=num_envs,
                            sets=["ppo.n_steps=64", "ppo.minibatches=4", *sets])
    envs = EnvSlots([lambda: make_reach(**reach)] * num_envs)
    torch.manual_seed(0)
    return PPO(envs, config["agent"], seed=0, update_threads=1)


def test_clipping_changes_only_what_the_env_receives():
    """The env gets the sample clipped to [-1, 1]; the rollout keeps the unclipped sample and its
    log-probability (SB3's collect_rollouts)."""
    ppo = _ppo("ppo_mlp")
    ppo.start([3])
    ppo.collect()
    s = ppo.storage
    stored = s.actions[:, 0].numpy()  # (T, 1)
    received = np.stack(ppo.envs.envs[0].unwrapped.received)
    assert (np.abs(stored) > 1).mean() > 0.2  # std 1 at the start: a third of the samples lie outside
    np.testing.assert_array_equal(received, np.clip(stored, -1, 1))
    params, _, _ = ppo.model(s.obs[:, 0])
    torch.testing.assert_close(s.logprobs[:, 0], ppo.head.log_prob(params, s.actions[:, 0]))
    ppo.close()


def test_the_clipping_check_catches_a_log_probability_of_the_clipped_action(monkeypatch):
    """The mutation test_state_learning.py cannot see on InvertedPendulum: with the collection's
    log-probability taken of the clipped action, the stored log-probabilities stop being those
    of the stored (unclipped) samples."""
    act = PPO._act

    def clipped_act(self, params, replaying):
        actions, _ = act(self, params, replaying)
        clipped = torch.clamp(actions, torch.from_numpy(self.head.low), torch.from_numpy(self.head.high))
        return actions, self.head.log_prob(params, clipped)

    monkeypatch.setattr(PPO, "_act", clipped_act)
    ppo = _ppo("ppo_mlp")
    ppo.start([3])
    ppo.collect()
    s = ppo.storage
    params, _, _ = ppo.model(s.obs[:, 0])
    with pytest.raises(AssertionError):
        torch.testing.assert_close(s.logprobs[:, 0], ppo.head.log_prob(params, s.actions[:, 0]))
    ppo.close()


def test_dict_observations_are_flattened_in_the_spaces_key_order():
    """PointMaze's Dict, as Gymnasium-Robotics builds it: the Dict space sorts its keys, so
    FlattenObservation concatenates achieved_goal, desired_goal, observation."""

    class GoalDict(gym.Env):
        observation_space = gym.spaces.Dict({
            "observation": gym.spaces.Box(-np.inf, np.inf, (4,), np.float64),
            "achieved_goal": gym.spaces.Box(-np.inf, np.inf, (2,), np.float64),
            "desired_goal": gym.spaces.Box(-np.inf, np.inf, (2,), np.float64)})
        action_space = gym.spaces.Box(-1, 1, (2,), np.float32)

        def reset(self, *, seed=None, options=None):
            return {"observation": np.arange(4.0), "achieved_goal": np.array([10.0, 11.0]),
                    "desired_goal": np.array([20.0, 21.0])}, {}

    env = state_env(GoalDict())
    obs, _ = env.reset()
    assert env.observation_space.shape == (1, 8) and env.observation_space.dtype == np.float32
    np.testing.assert_array_equal(obs, [[10, 11, 20, 21, 0, 1, 2, 3]])
    assert obs.dtype == np.float32


def test_replay_on_a_continuous_env_replays_its_stored_unclipped_actions_and_rewards():
    ppo = _ppo("sipp_replay_mlp", ["replay.buffer_size=1", "replay.prob=0.95"])
    actions = np.array([[1.7], [-2.3], [0.4], [3.1]], np.float32)  # two of them outside the bounds
    frames = np.arange(10, dtype=np.float32).reshape(5, 2)
    stored = Episode(frames=frames, actions=actions, rewards=np.array([0.0, 0.0, 0.0, 5.0], np.float32),
                     terminated=True)
    assert ppo.replay.buffer.add(stored)  # a return of 5: no live episode (at most 0.99) displaces it
    ppo.start([5])
    ppo.collect()
    s = ppo.storage
    replayed = s.replayed[:, 0].numpy()
    assert replayed.sum() >= 8  # the slot replays at most of its episode boundaries
    starts = [t for t in range(len(replayed)) if replayed[t] and (t == 0 or not replayed[t - 1])]
    for t0 in starts:
        if t0 + 4 > len(replayed):
            continue
        assert replayed[t0:t0 + 4].all()
        np.testing.assert_array_equal(s.actions[t0:t0 + 4, 0].numpy(), actions)  # unclipped, bit for bit
        np.testing.assert_array_equal(s.rewards[t0:t0 + 4, 0].numpy(), stored.rewards)
        np.testing.assert_array_equal(s.obs[t0:t0 + 4, 0, 0].numpy(), frames[:4])
        np.testing.assert_array_equal(s.ends[t0:t0 + 4, 0].numpy(), [0, 0, 0, 1])
    # log-probabilities of the replayed actions are the current network's
    params, _, _ = ppo.model(s.obs[:, 0])
    torch.testing.assert_close(s.logprobs[:, 0], ppo.head.log_prob(params, s.actions[:, 0]))
    # the live episodes' actions reach the buffer unclipped too
    live = ppo.replay.recorders[0]
    assert all(isinstance(a, np.ndarray) and a.dtype == np.float32 for a in live.actions)
    ppo.close()


def test_sil_stores_float_observations_and_continuous_actions():
    ppo = _ppo("sil_ppo_mlp", ["sil.min_steps=8", "sil.batch_size=16", "sil.reward_threshold=-1"])  # store every episode
    ppo.start([2])
    for _ in range(3):
        ppo.collect()
        ppo.compute_advantages()
        out = ppo.update()
    episodes = ppo.sil.buffer.episodes
    assert episodes and episodes[0].frames.dtype == np.float32 and episodes[0].actions.dtype == np.float32
    assert out["sil_updates"] == 10
    ppo.close()


def test_rnd_and_a_recurrent_core_refuse_vector_observations_in_one_line():
    with pytest.raises(ValueError, match="RND .* takes pixel observations"):
        _ppo("ppo_mlp", ["rnd.enabled=true"])
    with pytest.raises(ValueError, match="ppo.memory=gru"):
        _ppo("ppo_mlp", ["ppo.memory=gru"])


def test_reach_is_what_the_state_tests_think_it_is():
    env = Reach()
    env.reset(seed=0)
    _, reward, terminated, _, _ = env.step(np.array([5.0], np.float32))  # 0.2 x 5 = 1 > goal 0.6
    assert terminated and reward == pytest.approx(0.99)


FIGURE_7 = ["MountainCarContinuous-v0", "InvertedPendulum-v4", "InvertedDoublePendulum-v4", "Hopper-v4",
            "HalfCheetah-v4", "Walker2d-v4", "Ant-v4", "Humanoid-v4", "HumanoidStandup-v4", "Pusher-v5"]


@pytest.mark.parametrize("env_id", FIGURE_7)
def test_every_figure_7_task_trains_with_a_plain_install(env_id):
    """One short iteration of ppo_mlp on each MuJoCo task of the paper's Figure 7 (Pusher as v5)."""
    from sipp_pomdp.run.envs import make_env_fns

    config = resolve_config("ppo_mlp", "gym", env_id, seed=0, sets=["ppo.n_steps=32", "ppo.minibatches=2",
                                                                       "ppo.epochs=1"])
    ppo = PPO(EnvSlots(make_env_fns(config["env"], 1)), config["agent"], seed=0, update_threads=1)
    ppo.start([0])
    ppo.collect()
    ppo.compute_advantages()
    assert np.isfinite(ppo.update()["loss"])
    ppo.close()


def test_pusher_v4_is_refused_in_one_line_naming_why():
    from sipp_pomdp.gym_pixels import UnsupportedEnv, check_gym_env

    with pytest.raises(UnsupportedEnv, match="Pusher-v4.*mujoco<3"):
        check_gym_env("Pusher-v4", frame_stack=1)


def test_the_collection_forward_follows_every_update():
    """Collection runs the two MLPs fused (mlp.py); the fused weights must be those of the network
    after each update (the fused Adam leaves version counters alone, so a stale copy would go
    unnoticed by them), and after load_state_dict."""
    ppo = _ppo("ppo_mlp")
    ppo.start([1])
    x = torch.randn(6, 1, 2)
    for _ in range(2):
        ppo.collect()
        ppo.compute_advantages()
        ppo.update()
        mean, value, _ = ppo.model(x)
        with torch.inference_mode():
            fused_mean, fused_value, _, _ = ppo.model.step(x)
        torch.testing.assert_close(fused_mean, mean.detach(), rtol=1e-5, atol=1e-6)
        torch.testing.assert_close(fused_value, value.detach(), rtol=1e-5, atol=1e-6)
    other = _ppo("ppo_mlp")
    other.model.load_state_dict(ppo.model.state_dict())
    with torch.inference_mode():
        torch.testing.assert_close(other.model.step(x)[0], ppo.model.step(x)[0])
    ppo.close()
    other.close()


def test_success_is_reached_at_any_step_and_the_last_steps_flag_is_kept_beside_it():
    """PointMaze goes on after the goal: its own flag says where the point ended, not whether it arrived."""
    from sipp_pomdp.gym_state import EpisodeSuccess

    class Passing(gym.Env):
        observation_space = gym.spaces.Box(-1, 1, (1,), np.float32)
        action_space = gym.spaces.Box(-1, 1, (1,), np.float32)
        flags = [False, True, True, False]

        def reset(self, *, seed=None, options=None):
            self.t = 0
            return np.zeros(1, np.float32), {}

        def step(self, action):
            self.t += 1
            return np.zeros(1, np.float32), 0.0, False, self.t == 4, {"success": self.flags[self.t - 1]}

    env = EpisodeSuccess(Passing())
    env.reset()
    seen = [env.step(np.zeros(1))[4] for _ in range(4)]
    assert [i["success"] for i in seen] == [False, True, True, True]
    assert [i["success_at_end"] for i in seen] == [False, True, True, False]
    env.reset()
    assert env.step(np.zeros(1))[4]["success"] is False  # each episode starts unreached


def test_pointmaze_g_fixes_the_start_and_gr_redraws_it_and_goal_cells_are_counted():
    """Section 5.4.1: *_Diverse_G: a fixed start (one cell, plus the env's noise), the goal re-drawn;
    *_Diverse_GR: both re-drawn. The flattened observation is [achieved_goal, desired_goal, observation]."""
    pytest.importorskip("gymnasium_robotics")
    from sipp_pomdp.gym_pixels import make_gym_env
    from sipp_pomdp.run.envs import goal_cells

    def cells(env_id):
        env = make_gym_env(env_id, None, 1)
        g = goal_cells({"kind": "gym", "name": env_id, "frame_stack": 1})
        cell = lambda xy: (int(np.floor(xy[0] / g.scale + g.x_offset)), int(np.floor(g.y_offset - xy[1] / g.scale)))  # noqa: E731
        starts, episodes = set(), []
        for k in range(30):
            obs, _ = env.reset(seed=k)
            starts.add(cell(obs[0, :2]))  # achieved_goal at reset: where the point starts
            episodes.append(Episode(frames=obs.copy(), actions=np.zeros((0, 2), np.float32),
                                    rewards=np.zeros(0, np.float32), terminated=False))
        env.close()
        assert g.count(episodes) == len({cell(e.frames[0, 2:4]) for e in episodes})
        return len(starts), g.count(episodes), g

    starts, goals, g = cells("PointMaze_Medium_Diverse_G-v3")
    assert g.goal == slice(2, 4) and starts == 1 and goals > 1
    starts, goals, _ = cells("PointMaze_Medium_Diverse_GR-v3")
    assert starts > 1 and goals > 1


def test_a_mujoco_run_trains_resumes_evaluates_records_and_reports(tmp_path):
    """The commands a user runs on a state-based run, end to end through the CLI: train, --resume with
    a longer budget, evaluate (deterministic and sampled), record (MuJoCo's offscreen render), report."""
    import subprocess
    import sys

    def cli(*args):
        return subprocess.run([sys.executable, "-m", "sipp_pomdp", *args], capture_output=True, text=True,
                              timeout=600)

    run_dir = tmp_path / "pendulum"
    tiny = ["--set", "ppo.n_steps=256", "--set", "ppo.minibatches=4", "--set", "ppo.epochs=2", "--no-progress"]
    result = cli("train", "--gym", "InvertedPendulum-v4", "--agent", "sipp_match", "--steps", "512",
                 "--run-dir", str(run_dir), *tiny)
    assert result.returncode == 0, result.stderr
    result = cli("train", "--resume", str(run_dir), "--steps", "1024", "--no-progress")
    assert result.returncode == 0, result.stderr
    rows = (run_dir / "metrics.csv").read_text().splitlines()
    header = rows[0].split(",")
    assert len(rows) == 1 + 4 and "match_ot_cost" in header
    last = dict(zip(header, rows[-1].split(",")))
    assert last["live_steps"] == "1024" and last["success_rate"] == ""  # no success column: empty, not 0
    for extra in ([], ["--deterministic"]):
        result = cli("evaluate", str(run_dir), "--episodes", "2", "--num-envs", "1", *extra)
        assert result.returncode == 0, result.stderr
        assert "mean return" in result.stdout and "success rate" not in result.stdout
    video = tmp_path / "pendulum.mp4"
    result = cli("record", str(run_dir), "--episodes", "1", "--out", str(video))
    assert result.returncode == 0, result.stderr
    import imageio.v3 as iio

    frames = iio.imread(video)  # the env's own 480x480 render over a text bar, one frame per step
    assert frames.shape[0] >= 2 and frames.shape[2] == 480 and frames[0].std() > 0
    result = cli("report", str(run_dir), "--out", str(tmp_path / "report"))
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "report" / "final.md").exists()


def test_replay_action_env_stores_what_the_env_executed():
    """replay.action: env keeps the clipped action, so the replay steps as the live episode did and its
    log-probability is of the action done; the default keeps the unclipped sample (SB3's)."""
    for mode, clipped in (("env", True), ("sampled", False)):
        # one episode longer than the rollout (a goal out of reach), so the recorder holds all 64 steps
        ppo = _ppo("sipp_replay_mlp", [f"replay.action={mode}"], goal=1e9, max_steps=1000)
        ppo.start([3])
        ppo.collect()
        sampled = ppo.storage.actions[:, 0].numpy()
        received = np.stack(ppo.envs.envs[0].unwrapped.received)
        recorded = np.stack(ppo.replay.recorders[0].actions)
        assert (np.abs(sampled) > 1).any()  # some samples were out of bounds, so the two differ
        np.testing.assert_array_equal(recorded, received if clipped else sampled)
        ppo.close()
