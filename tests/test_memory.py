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
from sipp_pomdp.vector.slots import make_slots
from toy_env import make_stacked


def _config(agent="ppo_gru", **sets):
    return resolve_config(agent, "arena", "goal", 0, sets=[f"{k}={v}" for k, v in sets.items()])["agent"]


def _ppo(agent="ppo_gru", num_envs=3, seed=0, live_length=7, **sets):
    torch.manual_seed(seed)
    ppo = PPO(make_slots([lambda: make_stacked(goal=11, max_steps=live_length)] * num_envs),
              _config(agent, **{"ppo.epochs": 1, **sets}), seed=seed)
    ppo.start(list(range(num_envs)))
    return ppo


def _demo(length: int) -> Episode:
    frames = np.zeros((length + 1, 84, 84, 3), np.uint8)
    frames[:, 10:30, :, 1] = 120  # not all black: a black frame gives the untrained net zero features
    frames[:, 0, 1, 0] = np.arange(length + 1)  # the stored step, to find a replay's first one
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
            # batches of 2 (sequence) vs 1 (step): measured 1.2e-7 apart (AVX2 EPYC, 20 seeds, gru and lstm);
            # the tolerance is ~100x that: not yet measured on AVX-512/AMX, whose fp32 kernels sum otherwise
            torch.testing.assert_close(out[t, b:b + 1], o, rtol=0, atol=1e-5)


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
    # the CNN on 48 stacks vs 3 a step: values measured up to 8.9e-8 apart (|v| <= 0.22), the
    # log-probabilities equal (AVX2 EPYC, 4 seeds); 2e-5 for them is ~100x one ulp at |logp| ~ 2.2 (the margin as above)
    torch.testing.assert_close(values, s.values.reshape(n), rtol=0, atol=1e-5)
    logp = torch.distributions.Categorical(logits=logits).log_prob(s.actions.reshape(n))
    torch.testing.assert_close(logp, s.logprobs.reshape(n), rtol=0, atol=2e-5)
    stats = ppo.update()
    assert np.isfinite(stats["loss"])


def _next_state(ppo, obs: torch.Tensor, hidden: torch.Tensor) -> torch.Tensor:
    """The core's state after one step from ``hidden`` on the stack ``obs``, recomputed."""
    with torch.no_grad():
        return ppo.model.step(obs[None], hidden[None])[3][0].cpu()


def test_a_replay_runs_its_own_state_from_zero_and_the_paused_live_episode_keeps_its_own():
    """A stored episode of 12 steps in rollouts of 10 (so replays cross rollout boundaries), live
    episodes of 5. A replay's first stored step starts from zero; every later step of it, across
    a rollout boundary too, starts from the core's output of its previous step; when the slot
    goes back live, the live episode resumes from the state it had when it paused (zero: a slot
    pauses only at its live episode's reset), not from the replay's."""
    ppo = _ppo("sipp_replay_gru", num_envs=2, seed=1, live_length=5, **{"ppo.n_steps": 10, "replay.prob": 0.9})
    assert ppo.buffer.add(_demo(12))
    seen = {"replay start": 0, "carried": 0, "carried across rollouts": 0, "live resumed": 0}
    previous = None  # the last step of the previous rollout: (obs, hidden, replayed, ended) per slot
    for _ in range(6):
        ppo.collect()
        s = ppo.storage
        for i in range(2):
            for t in range(10):
                if t:
                    before = s.obs[t - 1, i], s.hidden[t - 1, i], bool(s.replayed[t - 1, i]), bool(s.ends[t - 1, i])
                elif previous is not None:
                    before = previous[i]
                else:
                    continue
                obs, hidden, replayed, ended = before
                if s.replayed[t, i] and int(s.obs[t, i, -1, 0, 1, 0]) == 0:  # a replay's first stored step
                    assert ended and s.starts[t, i] and (s.hidden[t, i] == 0).all()
                    seen["replay start"] += 1
                elif s.replayed[t, i]:  # later steps of a replay carry its own state
                    assert replayed and not ended and not s.starts[t, i]
                    # 2 slots a step vs 1: measured 7.5e-8 apart (AVX2 EPYC, seeds 1 and 2; ~100x, as above)
                    torch.testing.assert_close(s.hidden[t, i], _next_state(ppo, obs, hidden), rtol=0, atol=1e-5)
                    seen["carried"] += 1
                    seen["carried across rollouts"] += t == 0
                elif replayed:  # back to the paused live episode: its own state, zero, not the replay's
                    assert ended and s.starts[t, i] and (s.hidden[t, i] == 0).all()
                    assert (_next_state(ppo, obs, hidden) != 0).any()  # what carrying the replay's would give
                    seen["live resumed"] += 1
        previous = [(s.obs[-1, i].clone(), s.hidden[-1, i].clone(), bool(s.replayed[-1, i]), bool(s.ends[-1, i]))
                    for i in range(2)]  # clones: the next rollout overwrites the storage
    assert all(n >= 1 for n in seen.values()), seen
    stats = ppo.update()
    assert np.isfinite(stats["loss"])


def _iterate(ppo) -> dict:
    ppo.collect()
    ppo.compute_advantages()
    return ppo.update()


def _replay_gru(seed: int) -> PPO:
    """A REPLAY run with a GRU whose first rollout (6 steps) ends with replays in progress (live
    episodes of 5 steps, replay.prob 0.5, one 12-step episode stored) and live episodes mid-way."""
    ppo = _ppo("sipp_replay_gru", seed=seed, live_length=5, **{"ppo.n_steps": 6, "replay.prob": 0.5})
    assert ppo.buffer.add(_demo(12))
    return ppo


def test_a_state_dict_round_trip_at_a_rollout_boundary_gives_the_same_next_rollout_and_update():
    """Saved at a rollout boundary with replays and live episodes mid-way, and loaded into a
    new PPO beside the same envs, the next rollout (actions, values, the stored hidden states)
    and update (parameters) are bitwise those of the run that went on. Then, as --resume does
    (load, then start: fresh live episodes), every stored hidden state starts at zero."""
    a, b = _replay_gru(seed=3), None
    _iterate(a)
    b = _replay_gru(seed=3)  # a's twin, built and run after it from the same seeds: its envs are where a's are
    _iterate(b)
    assert a.replaying().any() and not a.replaying().all()
    assert (a.hidden[torch.from_numpy(a.replaying())] != 0).any()  # a replay's own state, mid-way
    assert (a.hidden[torch.from_numpy(~a.replaying())] != 0).any()  # a live episode's, mid-way
    assert torch.equal(a.hidden, b.hidden)
    saved = io.BytesIO()
    torch.save(a.state_dict(), saved)  # as a checkpoint is: the state_dict's tensors are a's own, updated in place
    a_stats = _iterate(a)

    def loaded() -> PPO:
        torch.manual_seed(99)  # another global generator and other initial weights: load_state_dict restores both
        ppo = PPO(make_slots([lambda: make_stacked(goal=11, max_steps=5)] * 3),
                  _config("sipp_replay_gru", **{"ppo.epochs": 1, "ppo.n_steps": 6, "replay.prob": 0.5}), seed=0)
        saved.seek(0)
        ppo.load_state_dict(torch.load(saved, weights_only=True))
        return ppo

    c = loaded()
    c.envs.close()
    c.envs, c.live_obs = b.envs, b.live_obs  # b's envs are where a's were at the checkpoint
    c.episode_return, c.episode_length = b.episode_return, b.episode_length
    c.replay.recorders = b.replay.recorders  # the live episodes' recordings (not checkpointed: they restart)
    c_stats = _iterate(c)
    assert c.storage.replayed.any() and not c.storage.replayed.all()
    for name in ("actions", "values", "logprobs", "hidden", "starts", "replayed"):
        assert torch.equal(getattr(a.storage, name), getattr(c.storage, name)), name
    for pa, pc in zip(a.model.parameters(), c.model.parameters()):
        assert torch.equal(pa, pc)
    assert a_stats == c_stats
    a.close()
    c.close()

    resumed = loaded()  # --resume: load, then start fresh live episodes (the replays in progress go on)
    resumed.start([7, 8, 9])
    assert (resumed.hidden == 0).all() and resumed.replaying().any()
    resumed.collect()
    assert (resumed.storage.hidden[0] == 0).all() and resumed.storage.starts[0].all()
    assert (resumed.storage.hidden[1] != 0).any()  # and carried from there
    resumed.close()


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
    # a batch of 1 vs 2: measured 3.5e-10 apart on logits of ~7e-4 (AVX2 EPYC, 4 seeds; ~100x, as above)
    np.testing.assert_allclose(third[0], first[1], rtol=0, atol=4e-8)
    with pytest.raises(TypeError, match="step"):
        ppo.model(obs)
