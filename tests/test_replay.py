"""REPLAY's draw (replay.py): the replayed share, exact playback across segments, paused live
episodes, the episode-draw ablation as it was, and old configs."""

from pathlib import Path

import numpy as np
import pytest
import torch

from sipp_pomdp.agent.config import ConfigError
from sipp_pomdp.agent.imitation import Episode
from sipp_pomdp.agent.ppo import PPO
from sipp_pomdp.run.config import resolve_config
from toy_env import make_stacked

DATA = Path(__file__).parent / "data"


def _agent_config(**sets):
    return resolve_config("sipp_replay", "arena", "goal", 0, sets=[f"{k}={v}" for k, v in sets.items()])["agent"]


def _demo(tag: int, length: int) -> Episode:
    """A stored success whose frame k shows (tag, k) in two pixels, with distinct actions."""
    frames = np.zeros((length + 1, 84, 84, 3), np.uint8)
    frames[:, 0, 0, 0] = tag
    frames[:, 0, 1, 0] = np.arange(length + 1) % 256
    frames[:, 0, 2, 0] = np.arange(length + 1) // 256
    rewards = np.zeros(length, np.float32)
    rewards[-1] = 1.0
    actions = (np.arange(length) * 7 + tag) % 9
    return Episode(frames=frames, actions=actions.astype(np.int64), rewards=rewards, terminated=True)


def _ppo_with_demos(demos, num_envs, seed, live_length=40, **sets):
    """Live episodes of ``live_length`` failing steps (goal 11 is out of reach: never stored)
    and a buffer seeded with ``demos``."""
    torch.manual_seed(seed)
    ppo = PPO([lambda: make_stacked(goal=11, max_steps=live_length)] * num_envs, _agent_config(**sets), seed=seed)
    ppo.start(list(range(num_envs)))
    for demo in demos:
        assert ppo.buffer.add(demo)
    return ppo


@pytest.mark.parametrize("demo_length", [3, 300])
def test_segment_draw_replays_about_epsilon_of_the_steps_whatever_the_lengths(demo_length):
    # many slots and short segments: 200 slot segments for few network forwards
    ppo = _ppo_with_demos([_demo(1, demo_length), _demo(2, demo_length)], num_envs=20, seed=0,
                          **{"ppo.n_steps": 4, "replay.prob": 0.3, "replay.buffer_size": 2})
    rows = [ppo.collect()["replay_fraction"] for _ in range(10)]
    assert np.mean(rows) == pytest.approx(0.3, abs=0.08)  # binomial sd over 200 segments: 0.03
    assert all(r * 20 == pytest.approx(round(r * 20)) for r in rows)  # whole segments of each row's rollout
    assert ppo.replayed_steps == pytest.approx(0.3 * 10 * 4 * 20, abs=0.08 * 10 * 4 * 20)


def test_episode_draw_lets_the_share_collapse_for_short_demos():
    """The ablation's known flaw (DESIGN.md): at epsilon 0.3, 3-step demos against 20-step live
    episodes give about (0.3/0.7 x 3) / (0.3/0.7 x 3 + 20) = 6% of the steps, 300-step demos most."""
    shares = {}
    for length in (3, 300):
        ppo = _ppo_with_demos([_demo(1, length)], num_envs=20, seed=0, live_length=20,
                              **{"ppo.n_steps": 10, "replay.prob": 0.3, "replay.draw": "episode"})
        shares[length] = np.mean([ppo.collect()["replay_fraction"] for _ in range(12)])
    assert 0.0 < shares[3] < 0.15
    assert shares[300] > 0.3


def test_replayed_segments_equal_the_stored_episodes_across_boundaries_and_padding():
    """Every replayed step is step k of a stored episode: its rebuilt stack (reset-frame padding
    at k < 3), action, reward and end; a segment starts at k = 0 and plays demos back to back."""
    demos = {1: _demo(1, 5), 2: _demo(2, 9)}
    n_steps = 12
    ppo = _ppo_with_demos(list(demos.values()), num_envs=4, seed=1,
                          **{"ppo.n_steps": n_steps, "replay.prob": 0.5, "replay.buffer_size": 2})
    replayed_segments = 0
    for _ in range(6):
        ppo.collect()
        s = ppo.storage
        for i in range(4):
            flags = s.replayed[:, i]
            assert flags.all() or not flags.any()  # a whole segment or none
            if not flags.any():
                continue
            replayed_segments += 1
            expected_k = 0
            for t in range(n_steps):
                newest = s.obs[t, i, -1].numpy()
                tag, k = int(newest[0, 0, 0]), int(newest[0, 1, 0]) + 256 * int(newest[0, 2, 0])
                demo = demos[tag]
                assert k == expected_k
                assert np.array_equal(s.obs[t, i].numpy(), demo.stack(k, 4))
                if k == 0:
                    assert all(np.array_equal(f, demo.frames[0]) for f in s.obs[t, i].numpy())
                assert s.actions[t, i].item() == demo.actions[k]
                assert s.rewards[t, i].item() == demo.rewards[k]
                assert s.ends[t, i].item() == float(k == len(demo) - 1)
                expected_k = 0 if k == len(demo) - 1 else k + 1
    assert replayed_segments >= 5


def test_a_paused_live_episode_continues_in_the_slots_next_live_segment():
    """The toy frames count the episode's steps: over all rollouts, each slot's live steps
    continue their episode exactly where its last live segment left it."""
    ppo = _ppo_with_demos([_demo(1, 4)], num_envs=3, seed=2, live_length=12,
                          **{"ppo.n_steps": 6, "replay.prob": 0.5})
    previous = [(-1, False)] * 3  # (step count of the last live obs, did that step end the episode)
    paused, finished = 0, []
    for _ in range(10):
        stats = ppo.collect()
        finished += stats["finished"]
        s = ppo.storage
        for i in range(3):
            if s.replayed[0, i]:
                paused += 1
                continue
            for t in range(6):
                count, ended = int(s.obs[t, i, -1, 0, 0, 0]), bool(s.ends[t, i])
                last_count, last_ended = previous[i]
                assert count == (0 if last_ended else last_count + 1)
                previous[i] = (count, ended)
    assert paused >= 5
    assert finished and all(e["length"] == 12 for e in finished)  # paused episodes are not cut short


def test_episode_draw_reproduces_the_rollouts_before_the_segment_draw():
    """Recorded with the code before replay.draw existed (same seeds, toy env, buffer never full):
    the episode draw gives the same actions, replayed flags, rewards, ends, log-probs and obs."""
    expected = np.load(DATA / "replay_episode_draw.npz")
    cfg = _agent_config(**{"ppo.n_steps": 25, "replay.buffer_size": 100, "replay.prob": 0.4,
                           "replay.draw": "episode"})
    torch.manual_seed(11)
    ppo = PPO([lambda: make_stacked(goal=3, max_steps=9)] * 3, cfg, seed=11)
    ppo.start([3, 4, 5])
    for r in range(6):
        ppo.collect()
        s = ppo.storage
        assert np.array_equal(s.actions.numpy(), expected["actions"][r])
        assert np.array_equal(s.replayed.numpy(), expected["replayed"][r])
        assert np.array_equal(s.rewards.numpy(), expected["rewards"][r])
        assert np.array_equal(s.ends.numpy(), expected["ends"][r])
        assert np.allclose(s.logprobs.numpy(), expected["logprobs"][r], atol=1e-5)
        assert np.array_equal(s.obs.reshape(25, 3, -1).sum(-1, dtype=torch.int64).numpy(), expected["obs_sum"][r])
    assert (ppo.live_steps, ppo.replayed_steps) == (int(expected["live_steps"]), int(expected["replayed_steps"]))


def test_the_default_draw_is_segment_and_a_config_from_before_it_resumes_with_episode():
    cfg = _agent_config()
    assert cfg["replay"]["draw"] == "segment"
    old = {**cfg, "replay": {k: v for k, v in cfg["replay"].items() if k != "draw"}}
    ppo = PPO([lambda: make_stacked(goal=3, max_steps=9)], old, seed=0)
    assert ppo.replay.draw == "episode"
    with pytest.raises(ConfigError, match="replay.draw"):
        _agent_config(**{"replay.draw": "rollout"})
    with pytest.raises(ConfigError, match="rollout segment"):
        _agent_config(**{"replay.prob": 1.0})


def test_collect_reports_how_well_the_policy_imitates_the_replayed_actions():
    """replay_logp_sum / replay_match_sum (metrics.csv's replay_logp and replay_match): the
    log-probabilities the collecting policy gave the replayed actions, and how many it would
    have chosen greedily; measured before replay.logp=zero overwrites the stored ones."""
    for logp_mode in ("current", "zero"):
        ppo = _ppo_with_demos([_demo(1, 30)], num_envs=6, seed=3,
                              **{"ppo.n_steps": 8, "replay.prob": 0.5, "replay.logp": logp_mode})
        stats = ppo.collect()
        replayed = ppo.storage.replayed
        assert stats["replayed_steps"] == int(replayed.sum()) > 0
        with torch.no_grad():
            logits = ppo.model(ppo.storage.obs[replayed])[0]
        expected = torch.distributions.Categorical(logits=logits).log_prob(ppo.storage.actions[replayed])
        assert stats["replay_logp_sum"] == pytest.approx(float(expected.sum()), rel=1e-4)
        assert stats["replay_logp_sum"] < 0  # an untrained policy is near uniform over 9 actions
        match = int((logits.argmax(dim=1) == ppo.storage.actions[replayed]).sum())
        assert stats["replay_match_sum"] == match
