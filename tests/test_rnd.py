"""RND: novelty detection, intrinsic-return normalisation, checkpoint round-trip."""

import numpy as np
import pytest
import torch

from sipp_pomdp.agent.rnd import RND, RewardNormalizer, last_frame


def _blobs(rng: np.random.Generator, n: int, channels: int, bright_left: bool) -> np.ndarray:
    """Frames with a random bright square in the left (or right) half: two distinct 'places'."""
    frames = rng.integers(0, 40, size=(n, channels, 84, 84), dtype=np.uint8)
    for i in range(n):
        row = rng.integers(0, 64)
        col = rng.integers(0, 22) + (0 if bright_left else 42)
        frames[i, :, row:row + 20, col:col + 20] = 230
    return frames


@pytest.mark.parametrize("channels", [1, 3])
def test_trained_batch_gets_lower_intrinsic_reward_than_new_observations(channels):
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    rnd = RND(in_channels=channels)
    seen = torch.from_numpy(_blobs(rng, 32, channels, bright_left=True))
    new = torch.from_numpy(_blobs(rng, 32, channels, bright_left=False))
    rnd.update_obs_stats(torch.cat([seen, new]))
    before_seen = rnd.intrinsic_reward(seen).mean().item()
    before_new = rnd.intrinsic_reward(new).mean().item()

    optimizer = torch.optim.Adam(rnd.predictor.parameters(), lr=1e-3)
    for _ in range(30):
        loss = rnd.predictor_loss(seen, update_proportion=0.5)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()

    after_seen = rnd.intrinsic_reward(seen).mean().item()
    after_new = rnd.intrinsic_reward(new).mean().item()
    assert after_seen < 0.5 * before_seen  # the predictor learnt the seen frames
    assert after_seen < 0.5 * after_new  # ...and novel frames stay surprising
    assert before_new > 0


def test_target_network_is_frozen_and_only_the_predictor_learns():
    rnd = RND()
    frames = torch.randint(0, 255, (16, 1, 84, 84), dtype=torch.uint8)
    target_before = [p.clone() for p in rnd.target.parameters()]
    rnd.predictor_loss(frames, 1.0).backward()
    assert all(not p.requires_grad and p.grad is None for p in rnd.target.parameters())
    assert all(p.grad is not None for p in rnd.predictor.parameters())
    assert all(torch.equal(a, b) for a, b in zip(target_before, rnd.target.parameters()))


def test_update_proportion_masks_samples():
    torch.manual_seed(0)
    rnd = RND()
    frames = torch.randint(0, 255, (64, 1, 84, 84), dtype=torch.uint8)
    full = rnd.predictor_loss(frames, 1.0).item()
    errors = (rnd.predictor(rnd.normalize(frames)) - rnd.target(rnd.normalize(frames))).pow(2).mean(1)
    assert full == pytest.approx(errors.mean().item(), rel=1e-6)  # measured: equal on an AVX2 EPYC
    with pytest.raises(ValueError):
        rnd.predictor_loss(frames, 0.0)


def test_partial_update_is_the_mean_error_of_the_chosen_samples_and_their_gradient():
    """Only the chosen quarter goes through the networks: loss and gradient are
    those of the masked mean over the whole batch (CleanRL's formulation)."""
    rnd = RND()
    frames = torch.randint(0, 255, (64, 1, 84, 84), dtype=torch.uint8)
    torch.manual_seed(3)
    loss = rnd.predictor_loss(frames, 0.25)
    loss.backward()
    grads = [p.grad.clone() for p in rnd.predictor.parameters()]
    rnd.predictor.zero_grad()
    torch.manual_seed(3)
    mask = (torch.rand(64) < 0.25).float()
    assert 0 < mask.sum() < 64
    x = rnd.normalize(frames)
    errors = (rnd.predictor(x) - rnd.target(x).detach()).pow(2).mean(1)
    masked = (errors * mask).sum() / mask.sum()
    masked.backward()
    # a batch of the chosen samples against the whole batch: other kernels, so a tolerance; over
    # 10 seeds on an AVX2 EPYC the loss differed by 1.3e-7 relative, the gradients by at most
    # a fifth of the tolerance below (9.5e-6 on gradients of up to about 40)
    assert loss.item() == pytest.approx(masked.item(), rel=1e-6)
    for got, want in zip(grads, (p.grad for p in rnd.predictor.parameters())):
        torch.testing.assert_close(got, want, rtol=1e-4, atol=1e-6)


def test_observation_statistics_are_running_mean_and_std_and_inputs_are_clipped():
    rng = np.random.default_rng(1)
    rnd = RND()
    a = rng.integers(0, 256, size=(10, 1, 84, 84)).astype(np.uint8)
    b = rng.integers(0, 100, size=(20, 1, 84, 84)).astype(np.uint8)
    rnd.update_obs_stats(torch.from_numpy(a))
    rnd.update_obs_stats(torch.from_numpy(b))
    both = np.concatenate([a, b]).astype(np.float64)
    # float32 running statistics against float64 (measured: 3.3e-6 and 1.4e-5 relative)
    np.testing.assert_allclose(rnd.obs_mean.numpy(), both.mean(0), rtol=3e-5)
    np.testing.assert_allclose(rnd.obs_var.numpy(), both.var(0), rtol=1.5e-4)
    x = rnd.normalize(torch.from_numpy(b))
    assert x.dtype == torch.float32 and x.abs().max() <= 5.0
    with pytest.raises(ValueError, match="last_frame"):
        rnd.intrinsic_reward(torch.zeros(2, 4, 84, 84))


def test_reward_normalizer_matches_hand_computed_running_std():
    gamma = 0.9
    rollouts = [
        np.array([[1.0, 0.0], [2.0, 1.0], [0.5, 3.0]]),
        np.array([[0.0, 2.0], [4.0, 0.0]]),
    ]
    normalizer = RewardNormalizer(num_envs=2, gamma=gamma)

    # By hand: forward filter over time per env, then the std of every filtered value so far
    # (the running std starts from variance 1 with a weight of 1e-4 samples, as in CleanRL).
    ret = np.zeros(2)
    filtered = []
    for rewards in rollouts:
        for r in rewards:
            ret = gamma * ret + r
            filtered.append(ret.copy())
        values = np.array(filtered).ravel()
        n = values.size
        mean = (1e-4 * 0.0 + n * values.mean()) / (1e-4 + n)
        var = (1e-4 * 1.0 + n * values.var() + (values.mean() ** 2) * 1e-4 * n / (1e-4 + n)) / (1e-4 + n)
        out = normalizer.normalize(rewards)
        np.testing.assert_allclose(normalizer.std, np.sqrt(var), rtol=1e-9)
        np.testing.assert_allclose(out, rewards / np.sqrt(var), rtol=1e-6)
        assert out.shape == rewards.shape
        assert mean == pytest.approx(normalizer.mean)
    # the filter carries across rollouts and was never reset
    np.testing.assert_allclose(normalizer.discounted_return, ret)
    with pytest.raises(ValueError):
        normalizer.normalize(np.zeros((3, 5)))


def test_state_dict_round_trip():
    rng = np.random.default_rng(2)
    rnd = RND(in_channels=3)
    rnd.update_obs_stats(torch.from_numpy(rng.integers(0, 256, (8, 3, 84, 84)).astype(np.uint8)))
    restored = RND(in_channels=3)
    restored.load_state_dict(rnd.state_dict())
    frames = torch.from_numpy(rng.integers(0, 256, (4, 3, 84, 84)).astype(np.uint8))
    # the same weights, batch and kernels in one process: the same numbers, bit for bit
    assert torch.equal(restored.intrinsic_reward(frames), rnd.intrinsic_reward(frames))
    assert torch.equal(restored.obs_count, rnd.obs_count)

    normalizer = RewardNormalizer(num_envs=3, gamma=0.99)
    normalizer.normalize(rng.random((5, 3)))
    copy = RewardNormalizer(num_envs=3, gamma=0.99)
    copy.load_state_dict(normalizer.state_dict())
    nxt = rng.random((4, 3))
    np.testing.assert_array_equal(copy.normalize(nxt), normalizer.normalize(nxt))
    with pytest.raises(ValueError):
        RewardNormalizer(num_envs=2, gamma=0.99).load_state_dict(normalizer.state_dict())


def test_last_frame_handles_arena_and_atari_batches():
    arena = np.arange(2 * 4 * 84 * 84 * 3, dtype=np.int64).reshape(2, 4, 84, 84, 3).astype(np.uint8)
    frame = last_frame(arena)
    assert frame.shape == (2, 3, 84, 84) and frame.dtype == np.uint8
    np.testing.assert_array_equal(frame[1, 2], arena[1, 3, :, :, 2])
    atari = np.random.default_rng(0).integers(0, 256, (5, 4, 84, 84)).astype(np.uint8)
    np.testing.assert_array_equal(last_frame(atari), atari[:, 3:4])
    t = last_frame(torch.from_numpy(arena))
    assert isinstance(t, torch.Tensor) and torch.equal(t, torch.from_numpy(frame))
    with pytest.raises(ValueError):
        last_frame(np.zeros((84, 84)))
