"""REPLAY's draw (replay.py), as the paper and PPO+D define it: whole stored episodes, replayed
across rollout boundaries and checkpoints; exact playback; paused live episodes; the replayed
share following the episodes' lengths; old configs."""

from pathlib import Path

import numpy as np
import pytest
import torch

from sipp_pomdp.agent.config import LAST_SEGMENT_COMMIT, AgentConfig, ConfigError
from sipp_pomdp.agent.imitation import Episode
from sipp_pomdp.agent.ppo import PPO
from sipp_pomdp.run.config import resolve_config
from sipp_pomdp.vector.slots import make_slots
from toy_env import make_stacked

DATA = Path(__file__).parent / "data"


def _agent_config(**sets):
    return resolve_config("sipp_replay", "arena", "goal", 0, sets=[f"{k}={v}" for k, v in sets.items()])["agent"]


def _demo(tag: int, length: int) -> Episode:
    """A stored success rewarded only at its last step, whose frame k shows (tag, k) in three
    pixels, with distinct actions."""
    frames = np.zeros((length + 1, 84, 84, 3), np.uint8)
    frames[:, 0, 0, 0] = tag
    frames[:, 0, 1, 0] = np.arange(length + 1) % 256
    frames[:, 0, 2, 0] = np.arange(length + 1) // 256
    rewards = np.zeros(length, np.float32)
    rewards[-1] = 1.0
    actions = (np.arange(length) * 7 + tag) % 9
    return Episode(frames=frames, actions=actions.astype(np.int64), rewards=rewards, terminated=True)


def _tag_and_step(newest_frame: np.ndarray) -> tuple[int, int]:
    return int(newest_frame[0, 0, 0]), int(newest_frame[0, 1, 0]) + 256 * int(newest_frame[0, 2, 0])


def _ppo_with_demos(demos, num_envs, seed, live_length=40, **sets):
    """Live episodes of ``live_length`` failing steps (goal 11 is out of reach: never stored)
    and a buffer seeded with ``demos``."""
    torch.manual_seed(seed)
    ppo = PPO(make_slots([lambda: make_stacked(goal=11, max_steps=live_length)] * num_envs), _agent_config(**sets),
              seed=seed)
    ppo.start(list(range(num_envs)))
    for demo in demos:
        assert ppo.buffer.add(demo)
    return ppo


@pytest.mark.parametrize("n_steps", [16, 128])
def test_a_500_step_success_is_replayed_to_its_rewarding_last_step_across_rollouts(n_steps):
    """The segment draw (removed) restarted every replay at step 0 each rollout and cut it at
    n_steps, so the reward at step 499 was never replayed. Whole replays reach it, and every
    completed replay brings the stored return with it."""
    ppo = _ppo_with_demos([_demo(1, 500)], num_envs=2, seed=0, live_length=20,
                          **{"ppo.n_steps": n_steps, "replay.prob": 0.5})
    rewarded, completed, completed_reward = 0, 0, 0.0
    while ppo.replayed_steps < 2000:
        stats = ppo.collect()
        s = ppo.storage
        rewarded += int((s.replayed & (s.rewards == 1.0)).sum())
        completed += stats["replays_completed"]
        completed_reward += stats["replay_reward_sum"]
    assert rewarded >= 2 and completed >= 2
    assert completed_reward == completed * 1.0  # each completed replay: the stored return, exactly
    assert rewarded == completed  # the one rewarding step, once per completed replay


def test_replayed_steps_equal_the_stored_episodes_across_rollouts_and_padding():
    """Every replayed step is step k of a stored episode: its rebuilt stack (reset-frame padding
    at k < 3), action, reward and end; a replay starts at k = 0 and runs to its last step, across
    rollout boundaries, with no step skipped or repeated."""
    demos = {1: _demo(1, 5), 2: _demo(2, 23)}
    n_steps = 7  # shorter than the 23-step demo: its replays must continue in the next rollout
    ppo = _ppo_with_demos(list(demos.values()), num_envs=4, seed=1, live_length=6,
                          **{"ppo.n_steps": n_steps, "replay.prob": 0.5, "replay.buffer_size": 2})
    expected = [None] * 4  # per slot: (tag, next k) of the replay in progress, None when live
    across, completed = 0, {1: 0, 2: 0}
    for _ in range(20):
        ppo.collect()
        s = ppo.storage
        for i in range(4):
            if s.replayed[0, i] and expected[i] is not None:
                across += 1
            for t in range(n_steps):
                if not s.replayed[t, i]:
                    assert expected[i] is None  # a replay is never left before its last step
                    continue
                tag, k = _tag_and_step(s.obs[t, i, -1].numpy())
                demo = demos[tag]
                assert (tag, k) == ((tag, 0) if expected[i] is None else expected[i])
                assert np.array_equal(s.obs[t, i].numpy(), demo.stack(k, 4))
                if k == 0:
                    assert all(np.array_equal(f, demo.frames[0]) for f in s.obs[t, i].numpy())
                assert s.actions[t, i].item() == demo.actions[k]
                assert s.rewards[t, i].item() == demo.rewards[k]
                assert s.ends[t, i].item() == float(k == len(demo) - 1)
                if k == len(demo) - 1:
                    completed[tag] += 1
                    expected[i] = None
                else:
                    expected[i] = (tag, k + 1)
    assert across >= 3 and completed[1] >= 3 and completed[2] >= 3


def test_a_slot_mid_replay_at_the_rollouts_end_bootstraps_from_the_replayed_stack():
    """GAE's next value for a slot still replaying is V(the replay's current frame stack), not
    V(its paused live observation)."""
    ppo = _ppo_with_demos([_demo(1, 300)], num_envs=3, seed=4, live_length=5,
                          **{"ppo.n_steps": 8, "replay.prob": 0.9})
    for _ in range(10):
        ppo.collect()
        if ppo.replaying().any():
            break
    replaying = np.flatnonzero(ppo.replaying())
    assert len(replaying) > 0
    i = int(replaying[0])
    stack = torch.from_numpy(ppo.replay.observation(i)[None])
    with torch.no_grad():
        expected = ppo.model(stack)[1]
        live = ppo.model(torch.from_numpy(ppo.live_obs[i][None]))[1]
    assert _tag_and_step(ppo.replay.observation(i)[-1])[0] == 1
    # a batch of 3 vs of 1: measured up to 1.4e-12 apart (AVX2 EPYC, seeds 4-9; the nearly black replayed
    # stacks give values of ~1e-5, so the old atol 1e-5 was their size); the live values are >= 0.013
    # away; atol ~100x the measured, as it is not yet measured on AVX-512/AMX
    torch.testing.assert_close(ppo.next_value[i:i + 1], expected, rtol=0, atol=1.5e-10)
    assert not torch.allclose(expected, live)


def test_a_replay_in_progress_continues_after_a_checkpoint_even_once_evicted():
    """state_dict saves each slot's replay (episode, step, reward so far); a new PPO loaded from it
    plays the same stored steps on, also when the buffer has evicted that episode since."""
    sets = {"ppo.n_steps": 6, "replay.prob": 0.9, "replay.buffer_size": 1}
    ppo = _ppo_with_demos([_demo(1, 40)], num_envs=2, seed=5, live_length=5, **sets)
    for _ in range(10):
        ppo.collect()
        if ppo.replaying().all():
            break
    assert ppo.replaying().all()
    positions = [(_tag_and_step(ppo.replay.observation(i)[-1])) for i in range(2)]
    assert all(tag == 1 and k > 0 for tag, k in positions)
    assert ppo.buffer.add(_demo(2, 40))  # ties go to the newest: demo 1 is evicted
    state = ppo.state_dict()
    assert all(p is not None and p["episode"] is not None for p in state["replay"]["playbacks"])

    torch.manual_seed(5)
    resumed = PPO(make_slots([lambda: make_stacked(goal=11, max_steps=5)] * 2), _agent_config(**sets), seed=5)
    resumed.load_state_dict(state)
    resumed.start([7, 8])  # fresh live episodes; the replays go on
    assert resumed.replaying().all()
    resumed.collect()
    s = resumed.storage
    for i, (_, k) in enumerate(positions):
        assert _tag_and_step(s.obs[0, i, -1].numpy()) == (1, k)
        assert s.actions[0, i].item() == _demo(1, 40).actions[k]


def test_a_replay_whose_episode_is_still_stored_is_saved_by_reference():
    ppo = _ppo_with_demos([_demo(1, 40)], num_envs=2, seed=5, live_length=5,
                          **{"ppo.n_steps": 6, "replay.prob": 0.9})
    while not ppo.replaying().any():
        ppo.collect()
    saved = [p for p in ppo.state_dict()["replay"]["playbacks"] if p is not None]
    assert saved and all(p["episode"] is None and p["arrival"] == 0 for p in saved)


def test_a_paused_live_episode_continues_where_it_stopped():
    """The toy frames count the episode's steps: over all rollouts, each slot's live steps
    continue their episode exactly where the slot's last live step left it, whatever replays
    came between."""
    ppo = _ppo_with_demos([_demo(1, 4)], num_envs=3, seed=2, live_length=12,
                          **{"ppo.n_steps": 6, "replay.prob": 0.5})
    previous = [(-1, False)] * 3  # (step count of the last live obs, did that step end the episode)
    paused, finished = 0, []
    for _ in range(10):
        stats = ppo.collect()
        finished += stats["finished"]
        s = ppo.storage
        for i in range(3):
            for t in range(6):
                if s.replayed[t, i]:
                    paused += 1
                    continue
                count, ended = int(s.obs[t, i, -1, 0, 0, 0]), bool(s.ends[t, i])
                last_count, last_ended = previous[i]
                assert count == (0 if last_ended else last_count + 1)
                previous[i] = (count, ended)
    assert paused >= 10
    assert finished and all(e["length"] == 12 for e in finished)  # paused episodes are not cut short


def test_the_replayed_share_follows_the_episodes_lengths():
    """Whole replays drawn at episode boundaries: at epsilon 0.3, 3-step demos against 20-step
    live episodes give about (0.3/0.7 x 3) / (0.3/0.7 x 3 + 20) = 6% of the steps, 300-step
    demos most of them. The share is reported, not forced to epsilon."""
    shares = {}
    for length in (3, 300):
        ppo = _ppo_with_demos([_demo(1, length)], num_envs=20, seed=0, live_length=20,
                              **{"ppo.n_steps": 10, "replay.prob": 0.3})
        shares[length] = np.mean([ppo.collect()["replay_fraction"] for _ in range(12)])
    assert 0.0 < shares[3] < 0.15
    assert shares[300] > 0.3


def test_the_draw_reproduces_the_rollouts_recorded_before_the_segment_draw():
    """Recorded with the code before replay.draw existed (same seeds, toy env, buffer never full):
    the draw gives the same actions, replayed flags, ends and obs (exact: integers and pixels),
    and rewards and log-probs within float tolerance (a time-limit cut adds gamma x V(final obs),
    a network output whose last bits depend on the CPU's kernels)."""
    expected = np.load(DATA / "replay_episode_draw.npz")
    cfg = _agent_config(**{"ppo.n_steps": 25, "replay.buffer_size": 100, "replay.prob": 0.4})
    torch.manual_seed(11)
    ppo = PPO(make_slots([lambda: make_stacked(goal=3, max_steps=9)] * 3), cfg, seed=11)
    ppo.start([3, 4, 5])
    for r in range(6):
        ppo.collect()
        s = ppo.storage
        assert np.array_equal(s.actions.numpy(), expected["actions"][r])
        assert np.array_equal(s.replayed.numpy(), expected["replayed"][r])
        # recorded on the AMX Xeon; on an AVX2 EPYC rewards measured 1.9e-7 and log-probs 2.4e-7 off
        np.testing.assert_allclose(s.rewards.numpy(), expected["rewards"][r], rtol=0, atol=2e-6)
        assert np.array_equal(s.ends.numpy(), expected["ends"][r])
        np.testing.assert_allclose(s.logprobs.numpy(), expected["logprobs"][r], rtol=0, atol=2.5e-6)
        assert np.array_equal(s.obs.reshape(25, 3, -1).sum(-1, dtype=torch.int64).numpy(), expected["obs_sum"][r])
    assert (ppo.live_steps, ppo.replayed_steps) == (int(expected["live_steps"]), int(expected["replayed_steps"]))


def test_the_draw_is_episode_the_segment_draw_is_refused_and_old_configs_keep_their_ties():
    cfg = _agent_config()
    assert (cfg["replay"]["draw"], cfg["replay"]["ties"]) == ("episode", "newest")
    with pytest.raises(ConfigError, match=f"'segment' was removed.*commit {LAST_SEGMENT_COMMIT}"):
        _agent_config(**{"replay.draw": "segment"})
    with pytest.raises(ConfigError, match="replay.draw"):
        _agent_config(**{"replay.draw": "rollout"})
    with pytest.raises(ConfigError, match="replay.ties"):
        _agent_config(**{"replay.ties": "longest"})
    # a run from before replay.draw kept the newer of equal returns; one with draw but no ties
    # (commits caf62e5..f8bbfa1) the shorter
    before_draw = {k: v for k, v in cfg["replay"].items() if k not in ("draw", "ties")}
    with_draw = {**before_draw, "draw": "episode"}
    assert AgentConfig.from_dict({**cfg, "replay": before_draw}).replay.ties == "newest"
    assert AgentConfig.from_dict({**cfg, "replay": with_draw}).replay.ties == "shortest"
    ppo = PPO(make_slots([lambda: make_stacked(goal=3, max_steps=9)]), {**cfg, "replay": with_draw}, seed=0)
    assert ppo.buffer.ties == "shortest"


def test_collect_reports_how_well_the_policy_imitates_the_replayed_actions():
    """replay_logp_sum / replay_match_sum (metrics.csv's replay_logp and replay_match): the
    log-probabilities the collecting policy gave the replayed actions, and how many it would
    have chosen greedily; measured before replay.logp=zero overwrites the stored ones."""
    for logp_mode in ("current", "zero"):
        ppo = _ppo_with_demos([_demo(1, 30)], num_envs=6, seed=3,
                              **{"ppo.n_steps": 8, "replay.prob": 0.5, "replay.logp": logp_mode})
        stats = ppo.collect()
        while stats["replayed_steps"] == 0:
            stats = ppo.collect()
        replayed = ppo.storage.replayed
        assert stats["replayed_steps"] == int(replayed.sum()) > 0
        with torch.no_grad():
            logits = ppo.model(ppo.storage.obs[replayed])[0]
        expected = torch.distributions.Categorical(logits=logits).log_prob(ppo.storage.actions[replayed])
        # the collection's batches vs the replayed steps alone: measured 1.5e-7 relative (seeds 3-6);
        # ~100x that, as it is not yet measured on AVX-512/AMX
        assert stats["replay_logp_sum"] == pytest.approx(float(expected.sum()), rel=1.5e-5)
        assert stats["replay_logp_sum"] < 0  # an untrained policy is near uniform over 9 actions
        match = int((logits.argmax(dim=1) == ppo.storage.actions[replayed]).sum())
        assert stats["replay_match_sum"] == match
