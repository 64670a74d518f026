"""The recurrent core (ppo.memory, sipp_pomdp/agent/memory.py): minibatches of whole env sequences,
hidden states zero at episode starts, carried through a replay while the paused live episode keeps
its own, an update that sees the states the collection saw, and checkpoints."""

import io

import numpy as np
import pytest
import torch

from sipp_pomdp.agent.imitation import Episode
from sipp_pomdp.agent.memory import RecurrentCore, sequence_minibatches
from sipp_pomdp.agent.networks import Policy
from sipp_pomdp.agent.ppo import PPO
from sipp_pomdp.run.config import resolve_config
from toy_env import make_stacked


def _config(agent="ppo_gru", **sets):
    return resolve_config(agent, "arena", "goal", 0, sets=[f"{k}={v}" for k, v in sets.items()])["agent"]


def _ppo(agent="ppo_gru", num_envs=3, seed=0, live_length=7, **sets):
    torch.manual_seed(seed)
    ppo = PPO([lambda: make_stacked(goal=11, max_steps=live_length)] * num_envs,
              _config(agent, **{"ppo.epochs": 1, **sets}), seed=seed)
    ppo.start(list(range(num_envs)))
    return ppo


def _demo(length: int) -> Episode:
    frames = np.zeros((length + 1, 84, 84, 3), np.uint8)
    frames[:, 0, 1, 0] = np.arange(length + 1)
    rewards = np.zeros(length, np.float32)
    rewards[-1] = 1.0
    return Episode(frames=frames, actions=np.arange(length, dtype=np.int64) % 9, rewards=rewards, terminated=True)


@pytest.mark.parametrize("n_steps,num_envs,minibatches,length", [(8, 4, 2, 8), (8, 2, 4, 4), (12, 3, 7, 4)])
def test_sequence_minibatches_cover_each_step_once_in_whole_equal_chunks(n_steps, num_envs, minibatches, length):
    batches = sequence_minibatches(n_steps, num_envs, minibatches, torch.Generator().manual_seed(0))
    assert len(batches) == minibatches
    flat = torch.cat([b.flatten() for b in batches])
    assert sorted(flat.tolist()) == list(range(n_steps * num_envs))
    for b in batches:
        assert b.shape[0] == length
        t, slot = b // num_envs, b % num_envs
        assert (slot == slot[0]).all() and (t[1:] - t[:-1] == 1).all()  # consecutive steps of one slot
        assert (t[0] % length == 0).all()


def test_a_sequence_takes_the_stored_state_where_flagged_and_carries_it_elsewhere():
    torch.manual_seed(0)
    core = RecurrentCore("lstm", features=5)
    x, stored = torch.randn(4, 2, 5), torch.randn(4, 2, 10)
    starts = torch.tensor([[True, True], [False, False], [True, False], [False, False]])
    out = core.sequence(x, stored, starts)
    for b in range(2):
        h = stored[0, b:b + 1]
        for t in range(4):
            if t and starts[t, b]:
                h = stored[t, b:b + 1]
            o, h = core.step(x[t, b:b + 1], h)
            torch.testing.assert_close(out[t, b:b + 1], o)


def test_hidden_states_are_zero_at_episode_starts_and_the_update_sees_the_collections_states():
    """Re-running each slot's rollout through the core from the stored states reproduces the
    collection's values and log-probabilities (before any gradient step): stored states and
    start flags are right. Episode starts (7-step toy episodes) begin from zero."""
    ppo = _ppo(**{"ppo.n_steps": 16})
    ppo.collect()
    s = ppo.storage
    for t in range(1, 16):
        ended = s.ends[t - 1].bool()
        assert torch.equal(s.starts[t], ended)
        assert (s.hidden[t][ended] == 0).all()
    assert (s.hidden[0] == 0).all()  # the run's first rollout
    n = 16 * 3
    idx = (torch.arange(16)[:, None] * 3 + torch.arange(3)[None, :])  # whole sequences, t-major
    obs = ppo.model.arrange(s.obs.reshape((n,) + ppo.obs_shape))
    with torch.no_grad():
        logits, values, _ = ppo.model.sequence(obs[idx.flatten()], s.hidden.reshape(n, -1)[idx],
                                               s.starts.reshape(n)[idx])
    torch.testing.assert_close(values, s.values.reshape(n), rtol=1e-4, atol=1e-5)
    logp = torch.distributions.Categorical(logits=logits).log_prob(s.actions.reshape(n))
    torch.testing.assert_close(logp, s.logprobs.reshape(n), rtol=1e-4, atol=1e-5)
    stats = ppo.update()
    assert np.isfinite(stats["loss"])


def test_a_replay_runs_its_own_state_from_zero_and_the_paused_live_episode_keeps_its_own():
    ppo = _ppo("sipp_replay_gru", num_envs=2, seed=1, live_length=5, **{"ppo.n_steps": 10, "replay.prob": 0.9})
    assert ppo.buffer.add(_demo(12))
    seen_replay_start = seen_resume = 0
    last_live = [None, None]  # a slot's live state when its live episode paused
    for _ in range(6):
        ppo.collect()
        s = ppo.storage
        for i in range(2):
            for t in range(10):
                if s.replayed[t, i] and (t == 0 or not s.replayed[t - 1, i]) and int(s.obs[t, i, -1, 0, 1, 0]) == 0:
                    assert (s.hidden[t, i] == 0).all() and (t == 0 or s.starts[t, i])  # a replay's first step
                    seen_replay_start += 1
                if t and s.replayed[t - 1, i] and not s.replayed[t, i] and s.ends[t - 1, i]:
                    assert s.starts[t, i]  # back to the paused live episode: its stored state, not the replay's
                    if last_live[i] is not None:
                        torch.testing.assert_close(s.hidden[t, i], last_live[i])
                        seen_resume += 1
                if t < 9 and not s.replayed[t, i] and s.replayed[t + 1, i]:
                    last_live[i] = None if s.ends[t, i] else "unknown"
    assert seen_replay_start >= 2
    stats = ppo.update()
    assert np.isfinite(stats["loss"])


def test_a_state_dict_round_trip_at_a_rollout_boundary_gives_the_same_next_rollout_and_update():
    a, b = None, None
    for name in "ab":  # built and run one after the other: each from the same global torch seed
        ppo = _ppo(seed=3, **{"ppo.n_steps": 6})
        a, b = (ppo, None) if name == "a" else (a, ppo)
        ppo.collect()
        ppo.compute_advantages()
        ppo.update()
    assert (a.live_hidden != 0).any() and torch.equal(a.live_hidden, b.live_hidden)
    saved = io.BytesIO()
    torch.save(a.state_dict(), saved)  # as a checkpoint is: the state_dict's tensors are a's own, updated in place
    a.collect()
    a.compute_advantages()
    a.update()
    torch.manual_seed(99)
    c = PPO([lambda: make_stacked(goal=11, max_steps=7)] * 3, _config(**{"ppo.epochs": 1, "ppo.n_steps": 6}), seed=0)
    saved.seek(0)
    c.load_state_dict(torch.load(saved, weights_only=True))  # torch's generator too: c samples what a sampled
    c.envs, c.live_obs = b.envs, b.live_obs  # b's envs are where a's were at the checkpoint
    c.episode_return, c.episode_length = b.episode_return, b.episode_length
    c.collect()
    c.compute_advantages()
    c.update()
    assert torch.equal(a.storage.actions, c.storage.actions)
    torch.testing.assert_close(a.storage.values, c.storage.values)
    for pa, pc in zip(a.model.parameters(), c.model.parameters()):
        torch.testing.assert_close(pa, pc)
    c.start([7, 8, 9])  # as --resume does: fresh live episodes
    assert (c.live_hidden == 0).all() and (c.replay_hidden == 0).all()


def test_a_recurrent_policy_keeps_a_state_per_slot_and_resets_it():
    ppo = _ppo()
    policy = Policy(ppo.model)
    assert policy.recurrent
    obs = np.stack([ppo.live_obs[0]] * 2)
    first = policy.logits(obs, slots=[0, 1])
    again = policy.logits(obs, slots=[0, 1])  # the second step from a carried state
    assert not np.allclose(first, again)
    policy.reset(1)
    third = policy.logits(obs[1:], slots=[1])
    np.testing.assert_allclose(third[0], first[1], rtol=1e-5, atol=1e-6)
    with pytest.raises(TypeError, match="step"):
        ppo.model(obs)
