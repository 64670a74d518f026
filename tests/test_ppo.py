"""PPO: GAE and the loss against hand-computed values; the network's input
handling; REPLAY inside the collector (values/log-probs from the current
network, live-step counting, the replayed fraction)."""

import functools

import numpy as np
import pytest
import torch

from sipp_pomdp.agent.networks import ActorCritic
from sipp_pomdp.agent.ppo import PPO, compute_gae, ppo_loss
from sipp_pomdp.run.config import resolve_config
from sipp_pomdp.vector.slots import make_slots
from toy_env import Corridor, make_stacked

import gymnasium as gym

# The same samples through different kernels (another layout or batch size) agree up to the
# order of the sums; these bound the network's outputs at init, logits (about 0.01) and
# values (about 1), at about 10x the differences measured on a 2-core AVX2 AMD EPYC (the
# largest over 60 seeds and batches of 5 to 62: 1.2e-8 and 1.6e-6; channels_last against
# contiguous over 30 seeds: 1.8e-8 and 1.7e-6). On the AMX Xeon they were equal bit for bit.
LOGITS_ATOL = 1e-7
VALUES_ATOL = 1e-5


def test_gae_matches_hand_computation():
    # one env, three steps; the second transition ends an episode
    rewards = torch.tensor([[1.0], [0.0], [2.0]])
    values = torch.tensor([[0.5], [0.2], [0.1]])
    ends = torch.tensor([[0.0], [1.0], [0.0]])
    adv, ret = compute_gae(rewards, values, ends, torch.tensor([0.4]), gamma=0.9, lam=0.8)
    # t=2: 2 + 0.9*0.4 - 0.1 = 2.26
    # t=1: episode ends: 0 - 0.2 = -0.2 (no bootstrap, no carry)
    # t=0: delta = 1 + 0.9*0.2 - 0.5 = 0.68; A = 0.68 + 0.9*0.8*(-0.2) = 0.536
    assert adv[:, 0].tolist() == pytest.approx([0.536, -0.2, 2.26])
    assert ret[:, 0].tolist() == pytest.approx([1.036, 0.0, 2.36])


def test_gae_without_ends_is_non_episodic():
    rewards = torch.tensor([[0.0], [1.0]])
    values = torch.tensor([[0.0], [0.0]])
    adv, _ = compute_gae(rewards, values, torch.zeros(2, 1), torch.tensor([1.0]), gamma=0.5, lam=1.0)
    # t=1: 1 + 0.5*1 = 1.5; t=0: 0 + 0.5*0 - 0 + 0.5*1.5 = 0.75
    assert adv[:, 0].tolist() == pytest.approx([0.75, 1.5])


def test_ppo_loss_matches_hand_computation():
    new_logp = torch.log(torch.tensor([0.5, 0.2]))
    old_logp = torch.log(torch.tensor([0.4, 0.25]))       # ratios 1.25 and 0.8
    adv = torch.tensor([1.0, -1.0])
    loss, stats = ppo_loss(new_logp, old_logp, adv, torch.tensor([1.0, 2.0]),
                           new_values=torch.tensor([1.0, 0.0]), old_values=torch.tensor([0.5, 0.5]),
                           returns=torch.tensor([2.0, 0.0]),
                           clip=0.15, value_clip=0.15, vf_coef=0.1, ent_coef=0.02, norm_adv=False)
    # policy: max(-1*1.25, -1*1.15) = -1.15; max(0.8, 0.85) = 0.85 -> mean -0.15
    assert stats["policy_loss"].item() == pytest.approx(-0.15)
    # value: max((1-2)^2, (0.65-2)^2) = 1.8225; max(0, (0.35-0)^2) = 0.1225 -> 0.5 * mean = 0.48625
    assert stats["value_loss"].item() == pytest.approx(0.48625)
    assert stats["entropy"].item() == pytest.approx(1.5)
    assert loss.item() == pytest.approx(-0.15 - 0.02 * 1.5 + 0.1 * 0.48625)
    assert stats["clip_fraction"].item() == pytest.approx(1.0)  # both ratios beyond 1 +- 0.15


def test_ppo_loss_normalises_advantages_and_unclipped_value():
    logp = torch.log(torch.tensor([0.5, 0.5]))
    _, stats = ppo_loss(logp, logp, torch.tensor([3.0, 1.0]), torch.zeros(2),
                        new_values=torch.tensor([1.0, 0.0]), old_values=torch.tensor([0.0, 0.0]),
                        returns=torch.tensor([2.0, 0.0]), clip=0.2, value_clip=None, vf_coef=1.0,
                        ent_coef=0.0, norm_adv=True)
    # advantages normalise to +-1/sqrt(2) * sqrt(2) = +-0.7071 (std with Bessel's correction): mean 0
    assert stats["policy_loss"].item() == pytest.approx(0.0, abs=1e-6)
    assert stats["value_loss"].item() == pytest.approx(0.5 * (1.0 + 0.0) / 2)


def test_intrinsic_value_loss_is_unclipped_as_in_cleanrl():
    # both values moved far beyond the clip range (0.15) towards their returns: the clipped
    # (extrinsic) loss keeps the clipped error, the intrinsic one is CleanRL's plain
    # 0.5 * mean squared error (ppo_rnd_envpool.py's int_v_loss)
    logp = torch.log(torch.tensor([0.5, 0.5]))
    moved, old, returns = torch.tensor([1.9, -1.0]), torch.tensor([0.0, 0.0]), torch.tensor([2.0, -1.2])
    loss, stats = ppo_loss(logp, logp, torch.zeros(2), torch.zeros(2), new_values=moved, old_values=old,
                           returns=returns, clip=0.15, value_clip=0.15, vf_coef=0.5, ent_coef=0.0,
                           norm_adv=False, new_values_int=moved, returns_int=returns)
    # extrinsic: max(0.01, (0.15-2)^2 = 3.4225), max(0.04, (-0.15+1.2)^2 = 1.1025) -> 0.5 * mean = 1.13125
    assert stats["value_loss"].item() == pytest.approx(1.13125)
    # intrinsic: 0.5 * mean(0.01, 0.04) = 0.0125
    assert stats["value_loss_int"].item() == pytest.approx(0.0125)
    assert loss.item() == pytest.approx(0.5 * (1.13125 + 0.0125))


def test_network_takes_uint8_stacks_and_orders_channels_frame_major():
    torch.manual_seed(0)
    net = ActorCritic((4, 84, 84, 3), 9)
    obs = torch.randint(0, 256, (2, 4, 84, 84, 3), dtype=torch.uint8)
    x = net.preprocess(obs)
    assert x.shape == (2, 12, 84, 84) and x.dtype == torch.float32
    assert x.is_contiguous(memory_format=torch.channels_last)
    # channel 3*f + c is frame f, colour c, scaled to [0, 1]
    assert torch.allclose(x[1, 3 * 2 + 1], obs[1, 2, :, :, 1].float() / 255)
    plain = ActorCritic((4, 84, 84, 3), 9, channels_last=False)
    plain.load_state_dict(net.state_dict())
    with torch.no_grad():
        a, b = net(obs), plain(obs)
    # two layouts, two sets of convolution kernels: equal up to summation order (measured on
    # an AVX2 EPYC over 30 seeds: logits 1.8e-8 of about 0.01, values 1.7e-6 of about 1)
    torch.testing.assert_close(a[0], b[0], rtol=0, atol=LOGITS_ATOL)
    torch.testing.assert_close(a[1], b[1], rtol=0, atol=VALUES_ATOL)
    assert a[0].shape == (2, 9) and a[1].shape == (2,) and a[2] is None
    with pytest.raises(ValueError, match="shape"):
        net(torch.zeros(1, 4, 84, 84, dtype=torch.uint8))


@pytest.mark.parametrize("obs_shape", [(4, 84, 84, 3), (4, 84, 84)])
@pytest.mark.parametrize("precision", ["fp32", "bf16"])
def test_an_arranged_batch_gives_the_same_outputs_and_bf16_input_equals_autocasts(obs_shape, precision):
    # PPO's update arranges its batch once and feeds minibatches of it with arranged=True:
    # the outputs must not change; under bf16 the trunk gets uint8 -> bf16 directly, which
    # must equal what autocast made of the float32 input before
    torch.manual_seed(0)
    net = ActorCritic(obs_shape, 9, precision=precision)
    obs = torch.randint(0, 256, (5,) + obs_shape, dtype=torch.uint8)
    arranged = net.arrange(obs)
    assert arranged.dtype == torch.uint8 and arranged.shape == (5,) + net.input_shape
    with torch.no_grad():
        subset = net(arranged[[4, 0]], arranged=True)
        # the same 2 samples arranged by the forward itself: the same shapes, strides and
        # kernels, so the same numbers, bit for bit
        for a, b in zip(net(obs[[4, 0]]), subset):
            assert (a is None and b is None) or torch.equal(a, b)
        # the whole batch of 5: another batch size takes other convolution kernels on some
        # CPUs (an AVX2 EPYC), equal up to summation order
        logits, values, _ = net(obs)
    torch.testing.assert_close(subset[0], logits[[4, 0]], rtol=0, atol=LOGITS_ATOL)
    torch.testing.assert_close(subset[1], values[[4, 0]], rtol=0, atol=VALUES_ATOL)
    # elementwise and correctly rounded, whatever the SIMD width: exact
    autocast_input = arranged.float().mul_(1.0 / 255.0).to(torch.bfloat16 if precision == "bf16" else torch.float32)
    assert torch.equal(net.preprocess(obs), autocast_input)
    if len(obs_shape) == 4:  # (grayscale stacks have the arranged shape: only their memory order differs)
        with pytest.raises(ValueError, match="arranged"):
            net(obs, arranged=True)


def test_grayscale_stacks_have_four_channels():
    net = ActorCritic((4, 84, 84), 6, intrinsic_value=True)
    logits, value, value_int = net(torch.zeros(3, 4, 84, 84, dtype=torch.uint8))
    assert logits.shape == (3, 6) and value.shape == (3,) and value_int.shape == (3,)


def test_orthogonal_init_scales():
    net = ActorCritic((4, 84, 84, 3), 9)
    w = net.policy.weight.detach()
    # orthogonal rows with gain 0.01: W W^T = 0.01^2 I
    assert torch.allclose(w @ w.T, 1e-4 * torch.eye(9), atol=1e-6)
    assert torch.count_nonzero(net.value.bias) == 0


# ----------------------------------------------------------------- collector + REPLAY


class CountingEnv(gym.Wrapper):
    """Counts the env steps really taken (to check the live-step counter)."""

    calls = 0

    def step(self, action):
        CountingEnv.calls += 1
        return self.env.step(action)


def _counting_fixed_length(length):
    return gym.wrappers.FrameStackObservation(CountingEnv(Corridor(fixed_length=length)), 4, padding_type="reset")


def _agent_config(**sets):
    items = [f"{k}={v}" for k, v in sets.items()]
    return resolve_config("sipp_replay", "arena", "goal", 0, sets=items)["agent"]


def test_replay_fraction_approaches_epsilon_and_live_steps_exclude_replays():
    torch.manual_seed(0)
    CountingEnv.calls = 0
    cfg = _agent_config(**{"ppo.n_steps": 20, "replay.buffer_size": 2, "replay.prob": 0.3})
    ppo = PPO(make_slots([lambda: _counting_fixed_length(2)] * 4), cfg, seed=0)
    ppo.start([0, 1, 2, 3])
    fractions = []
    for _ in range(12):
        stats = ppo.collect()
        assert stats["live_steps"] + stats["replayed_steps"] == 20 * 4
        assert len(ppo.buffer) == 2  # every 2-step episode succeeds, so it fills in the first rollout
        fractions.append(stats["replay_fraction"])
    assert CountingEnv.calls == ppo.live_steps  # replayed steps never step an env
    assert ppo.live_steps + ppo.replayed_steps == 12 * 20 * 4
    assert np.mean(fractions[1:]) == pytest.approx(0.3, abs=0.06)


def test_replayed_steps_get_value_and_logp_from_the_current_network():
    torch.manual_seed(1)
    cfg = _agent_config(**{"ppo.n_steps": 40, "replay.buffer_size": 3, "replay.prob": 0.5})
    ppo = PPO(make_slots([lambda: make_stacked(fixed_length=4)] * 3), cfg, seed=1)
    ppo.start([0, 1, 2])
    ppo.collect()
    ppo.collect()
    s = ppo.storage
    assert s.replayed.any()
    with torch.no_grad():
        logits, values, _ = ppo.model(s.obs.reshape((-1,) + ppo.obs_shape))
    logp = torch.log_softmax(logits, -1).gather(1, s.actions.reshape(-1, 1)).squeeze(1)
    # collected 3 at a time, recomputed 120 at once: other kernels (measured on an AVX2 EPYC,
    # seeds 1-4: values 7.3e-8 of about 0.1, log-probabilities 4.8e-7 of about 2.2)
    torch.testing.assert_close(s.values.flatten(), values, rtol=0, atol=1e-6)
    torch.testing.assert_close(s.logprobs.flatten(), logp, rtol=0, atol=5e-6)


def test_replay_logp_zero_gives_replayed_actions_probability_one():
    torch.manual_seed(2)
    cfg = _agent_config(**{"ppo.n_steps": 40, "replay.prob": 0.5, "replay.logp": "zero"})
    ppo = PPO(make_slots([lambda: make_stacked(fixed_length=4)] * 3), cfg, seed=2)
    ppo.start([0, 1, 2])
    ppo.collect()
    ppo.collect()
    s = ppo.storage
    assert s.replayed.any() and (~s.replayed).any()
    assert torch.all(s.logprobs[s.replayed] == 0.0)
    assert torch.all(s.logprobs[~s.replayed] < 0.0)


def test_stats_mask_limits_approx_kl_and_clip_fraction_to_its_samples():
    new_logp = torch.log(torch.tensor([0.5, 0.2, 0.3]))
    old_logp = torch.log(torch.tensor([0.4, 0.2, 1.0]))  # ratios 1.25, 1 and (logp zero) 0.3
    args = dict(advantages=torch.ones(3), entropy=torch.zeros(3), new_values=torch.zeros(3),
                old_values=torch.zeros(3), returns=torch.zeros(3), clip=0.15, value_clip=None,
                vf_coef=0.5, ent_coef=0.0, norm_adv=False)
    loss_all, all_ = ppo_loss(new_logp, old_logp, **args)
    loss_live, live = ppo_loss(new_logp, old_logp, **args, stats_mask=torch.tensor([True, True, False]))
    assert live["clip_fraction"].item() == pytest.approx(0.5)  # 1.25 of 1.25 and 1; all three: 2 of 3
    assert all_["clip_fraction"].item() == pytest.approx(2 / 3)
    kl = lambda r: (r - 1) - np.log(r)  # noqa: E731
    assert live["approx_kl"].item() == pytest.approx((kl(1.25) + kl(1.0)) / 2, rel=1e-5)  # float32
    assert all_["approx_kl"].item() == pytest.approx((kl(1.25) + kl(1.0) + kl(0.3)) / 3, rel=1e-5)
    assert loss_live.item() == loss_all.item()  # the mask is for the statistics only
    _, none_live = ppo_loss(new_logp, old_logp, **args, stats_mask=torch.zeros(3, dtype=torch.bool))
    assert "approx_kl" not in none_live and "clip_fraction" not in none_live  # not NaN: update averages the others


@pytest.mark.parametrize("logp", ["zero", "current"])
def test_ppo_d_logs_approx_kl_and_clip_fraction_over_live_steps_only(logp):
    """One minibatch, one epoch: the statistics come from the forward before the only gradient
    step, so over live steps the ratio is 1 (approx_kl about 0, no clipping). With logp: zero a
    replayed step's ratio is pi(a|s), about 1/9 here: counted, it would clip about the replayed
    share of the batch."""
    torch.manual_seed(2)
    cfg = resolve_config("ppo_d", "arena", "goal", 0, sets=[
        "ppo.n_steps=40", "ppo.minibatches=1", "ppo.epochs=1", "replay.prob=0.5", f"replay.logp={logp}"])["agent"]
    ppo = PPO(make_slots([lambda: make_stacked(fixed_length=4)] * 3), cfg, seed=2)
    ppo.start([0, 1, 2])
    ppo.collect()
    ppo.collect()
    assert ppo.storage.replayed.any() and (~ppo.storage.replayed).any()
    ppo.compute_advantages()
    stats = ppo.update()
    assert stats["clip_fraction"] == 0.0
    assert abs(stats["approx_kl"]) < 1e-6
    ppo.close()


def test_replayed_stacks_are_the_stacks_the_live_episode_showed():
    """Every replayed observation in the rollout equals a stack the frame-stack
    wrapper produced live: the toy frames carry the step count and start cell."""
    torch.manual_seed(3)
    cfg = _agent_config(**{"ppo.n_steps": 60, "replay.prob": 0.6, "replay.buffer_size": 4})
    ppo = PPO(make_slots([lambda: make_stacked(goal=3, max_steps=12)] * 2), cfg, seed=3)
    ppo.start([5, 6])
    live_stacks = set()
    for _ in range(3):
        ppo.collect()
        s = ppo.storage
        for t in range(s.n_steps):
            for i in range(s.num_envs):
                key = s.obs[t, i].numpy().tobytes()
                if not s.replayed[t, i]:
                    live_stacks.add(key)
                else:
                    assert key in live_stacks
    assert ppo.replayed_steps > 0


def test_time_limit_bootstraps_from_the_final_observation():
    torch.manual_seed(4)
    cfg = resolve_config("ppo", "arena", "goal", 0, sets=["ppo.n_steps=8"])["agent"]
    # goal 10 cannot be reached in 3 steps: every episode is cut by the time limit
    ppo = PPO(make_slots([lambda: make_stacked(goal=10, max_steps=3)]), cfg, seed=4)
    ppo.start([0])
    ppo.collect()
    s = ppo.storage
    ends = s.ends[:, 0].nonzero().flatten().tolist()
    assert ends == [2, 5]
    # the first episode's final obs is not in the storage: replay the actions to get it
    env = make_stacked(goal=10, max_steps=3)
    env.reset(seed=0)
    for a in s.actions[:3, 0].tolist():
        final_obs, reward, terminated, truncated, _ = env.step(a)
    assert truncated and not terminated and reward == 0.0
    with torch.no_grad():
        final_value = ppo.model(torch.from_numpy(final_obs[None]))[1].numpy()
    # the collector's forward of this one final obs, the same kernels: the float32 product exactly
    assert s.rewards[2, 0].item() == (0.99 * final_value)[0]
    assert s.rewards[0, 0].item() == 0.0


def test_rnd_option_trains_with_intrinsic_rewards_and_round_trips():
    torch.manual_seed(5)
    cfg = _agent_config(**{"ppo.n_steps": 16, "ppo.epochs": 1, "rnd.enabled": "true", "rnd.init_steps": 8, "replay.prob": 0.5})
    ppo = PPO(make_slots([lambda: make_stacked(fixed_length=6)] * 2), cfg, seed=5)
    ppo.start([0, 1])
    assert ppo.live_steps == 16  # the random warm-up steps are interactions
    assert float(ppo.exploration.rnd.obs_count) > 16
    for _ in range(2):
        stats = ppo.collect()
        ppo.compute_advantages()
        losses = ppo.update()
    assert stats["intrinsic_reward"] > 0 and ppo.storage.rewards_int.abs().sum() > 0
    assert ppo.storage.replayed.any()  # replayed steps get intrinsic rewards from the current predictor too
    assert {"value_loss_int", "rnd_loss"} <= set(losses)
    # a weights_only checkpoint restores the RND statistics and reward normaliser
    import io

    blob = io.BytesIO()
    torch.save(ppo.state_dict(), blob)
    blob.seek(0)
    other = PPO(make_slots([lambda: make_stacked(fixed_length=6)] * 2), cfg, seed=9)
    other.load_state_dict(torch.load(blob, weights_only=True))
    assert torch.equal(other.exploration.rnd.obs_mean, ppo.exploration.rnd.obs_mean)
    assert other.exploration.reward_normalizer.var == ppo.exploration.reward_normalizer.var
    assert other.live_steps == ppo.live_steps and len(other.buffer) == len(ppo.buffer)


def test_env_worker_processes_step_like_in_process_slots():
    from sipp_pomdp.vector.slots import EnvSlots, ProcessEnvSlots

    fns = [functools.partial(make_stacked, goal=3, max_steps=7)] * 3
    local, workers = EnvSlots(fns), ProcessEnvSlots(fns, workers=2)
    try:
        assert np.array_equal(local.reset([1, 2, 3]), workers.reset([1, 2, 3]))
        rng = np.random.default_rng(0)
        for _ in range(30):
            actions = {i: int(rng.integers(9)) for i in range(3) if rng.random() < 0.7}  # some slots paused
            a, b = local.step_many(actions), workers.step_many(actions)
            assert a.keys() == b.keys() == actions.keys()
            for i in a:
                assert np.array_equal(a[i].obs, b[i].obs) and (a[i].reward, a[i].terminated, a[i].truncated) == (
                    b[i].reward, b[i].terminated, b[i].truncated)
                assert (a[i].final_obs is None) == (b[i].final_obs is None)
    finally:
        workers.close()


def test_the_training_process_steps_a_share_and_the_default_leaves_it_a_core():
    from sipp_pomdp.vector.slots import ProcessEnvSlots, default_env_workers

    # one worker per core besides the training process, which steps a block of envs itself
    assert [default_env_workers(8, cores) for cores in (1, 2, 4, 16)] == [0, 1, 3, 7]
    assert default_env_workers(1, 16) == 0 and default_env_workers(3, 16) == 2
    fns = [functools.partial(make_stacked, goal=3, max_steps=7)] * 5
    slots = ProcessEnvSlots(fns, workers=9)  # at most one env per worker, one left here
    try:
        assert slots.workers == 4 and list(slots.local_block) == [0]
        assert [list(b) for b in slots.blocks] == [[1], [2], [3], [4]]
    finally:
        slots.close()


def test_after_the_rnd_warm_up_every_slot_starts_its_first_episode_from_a_reset():
    """The warm-up's random steps leave the envs mid-episode; the first live episodes (and the
    first ones REPLAY stores) must still start from the reset frame of the run's seeds."""
    torch.manual_seed(6)
    cfg = _agent_config(**{"ppo.n_steps": 8, "ppo.epochs": 1, "rnd.enabled": "true", "rnd.init_steps": 8,
                           "replay.buffer_size": 4, "replay.prob": 0.0})
    seeds = [10, 11]
    ppo = PPO(make_slots([lambda: make_stacked(fixed_length=6)] * 2), cfg, seed=6)
    ppo.start(seeds)
    assert ppo.live_steps == 16  # the warm-up's steps are still interactions
    reset_obs = [make_stacked(fixed_length=6).reset(seed=s)[0] for s in seeds]
    for i in range(2):
        assert np.array_equal(ppo.live_obs[i], reset_obs[i])
    stats = ppo.collect()
    assert [e["length"] for e in stats["finished"]] == [6, 6]  # whole episodes, not the warm-up's remainder
    stored = sorted(ppo.buffer.episodes, key=lambda e: e.arrival)
    assert len(stored) == 2
    for i, episode in enumerate(stored):
        assert np.array_equal(episode.frames[0], reset_obs[i][-1])
        assert len(episode) == 6


def _unrewarded_corridor():
    """The corridor with every reward zeroed: episodes end at the goal or the time limit, never rewarded."""
    return gym.wrappers.FrameStackObservation(
        gym.wrappers.TransformReward(Corridor(goal=3, max_steps=6), lambda r: 0.0), 4, padding_type="reset")


def _train_unrewarded(agent: str, iterations: int = 3):
    torch.manual_seed(3)
    # SIL's updates may start at once and REPLAY replays half its slots' episodes: only the empty
    # buffers can keep them out
    sets = ["ppo.n_steps=16", "ppo.epochs=2", "ppo.minibatches=2", "sil.min_steps=0", "replay.prob=0.5"]
    cfg = resolve_config(agent, "arena", "goal", 0, sets=sets)["agent"]
    ppo = PPO(make_slots([_unrewarded_corridor] * 2), cfg, seed=3)
    ppo.start([0, 1])
    stats = []
    for _ in range(iterations):
        collected = ppo.collect()
        ppo.compute_advantages()
        stats.append({**collected, **ppo.update()})
    return ppo, stats


@pytest.mark.parametrize("agent", ["sipp_replay", "sil_ppo"])
def test_until_a_rewarded_episode_replay_and_sil_train_exactly_as_ppo(agent):
    """docs/results.md's hard tasks rest on this: while no episode has been rewarded, REPLAY's and
    SIL's buffers stay empty, and neither draws a random number nor takes a gradient step, so a
    run is PPO's run bit for bit (on one machine and code path)."""
    base, base_stats = _train_unrewarded("ppo")
    other, other_stats = _train_unrewarded(agent)
    assert base.episodes == other.episodes > 2  # episodes ended, none rewarded
    assert other.replayed_steps == 0
    if agent == "sipp_replay":
        assert len(other.buffer) == 0
    else:
        assert other.sil.buffer.steps == 0 and all(s["sil_updates"] == 0 for s in other_stats)
    for a, b in zip(base_stats, other_stats):
        for key in ("live_steps", "loss", "policy_loss", "value_loss", "entropy", "approx_kl", "grad_norm"):
            assert a[key] == b[key], key
    assert all(torch.equal(p, q) for p, q in zip(base.model.parameters(), other.model.parameters()))


def _policy_loss_and_grad(log_ratio: list[float], adv: list[float], dual_clip):
    new_logp = torch.tensor(log_ratio, requires_grad=True)
    loss, stats = ppo_loss(new_logp, torch.zeros(len(log_ratio)), torch.tensor(adv), torch.zeros(len(adv)),
                           new_values=torch.zeros(len(adv)), old_values=torch.zeros(len(adv)),
                           returns=torch.zeros(len(adv)), clip=0.2, value_clip=None, vf_coef=0.0, ent_coef=0.0,
                           norm_adv=False, dual_clip=dual_clip)
    loss.backward()
    return stats["policy_loss"].item(), new_logp.grad


def test_dual_clip_bounds_a_negative_advantage_sample_whose_ratio_grew_past_c():
    """Ye et al. 2020, eq. 4: max(min(rA, clip(r)A), cA) for A < 0; A > 0 and ratios below c are PPO's."""
    log_ratio = [float(np.log(5.0)), float(np.log(2.0)), float(np.log(5.0)), 0.0]
    adv = [-1.0, -1.0, 1.0, -1.0]
    single, g_single = _policy_loss_and_grad(log_ratio, adv, None)
    dual, g_dual = _policy_loss_and_grad(log_ratio, adv, 3.0)
    # per sample (loss = -objective): 5 -> 3 (dual), 2 -> 2, A > 0 at 5 -> -1.2 clipped, 1 -> 1
    assert single == pytest.approx((5 + 2 - 1.2 + 1) / 4)
    assert dual == pytest.approx((3 + 2 - 1.2 + 1) / 4)
    assert g_dual[0] == 0 and g_single[0] != 0  # past c: no push
    torch.testing.assert_close(g_dual[1:], g_single[1:])


def test_dual_clip_keeps_an_overflowing_ratio_finite():
    """REPLAY's stale Gaussian actions gave log-ratios past 88 (float32's exp overflows): the single clip
    then gives inf x A and a NaN gradient; under dual clip the loss and gradient stay finite."""
    _, g_single = _policy_loss_and_grad([100.0, 0.1], [-1.0, 1.0], None)
    assert not torch.isfinite(g_single).all()
    loss, g_dual = _policy_loss_and_grad([100.0, 0.1], [-1.0, 1.0], 3.0)
    assert np.isfinite(loss) and torch.isfinite(g_dual).all() and g_dual[0] == 0
