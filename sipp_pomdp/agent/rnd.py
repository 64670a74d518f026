"""Random Network Distillation (Burda et al. 2018), as CleanRL's ppo_rnd_envpool.py does it.

A frozen, randomly initialised *target* CNN maps the last frame of an
observation to a feature vector; a *predictor* CNN is trained to reproduce
it. States the predictor has seen often are predicted well, so the
prediction error is an exploration bonus (the intrinsic reward).

What this module gives the PPO loop:

- ``last_frame(obs)``: the frame RND looks at, from an arena batch
  (B, 4, 84, 84, 3) -> (B, 3, 84, 84) or an Atari batch (B, 4, 84, 84) -> (B, 1, 84, 84).
- ``RND``: target + predictor, and per-pixel running observation statistics
  (buffers, so they are saved in ``state_dict``). Both networks see
  ``clip((x - mean) / std, -5, 5)``. PPO initialises the statistics from
  random-action steps before training (``PPO.start``).
- ``RewardNormalizer``: divides intrinsic rewards by the running standard
  deviation of their discounted return (a non-episodic forward filter).

One deliberate difference from CleanRL: CleanRL feeds the forward filter
``curiosity_rewards.T``, i.e. it iterates over environments instead of time
steps. Here the filter runs over time, one discounted return per env, as in
OpenAI's original RND code (``rff_int.update(rew) for rew in buf_rews_int.T``
with rewards stored env-major).
"""

from __future__ import annotations

import math

import numpy as np
import torch
from torch import nn

from sipp_pomdp.agent.networks import layer_init, nature_cnn
from sipp_pomdp.agent.precision import autocast

FRAME_SIZE = 84
OBS_CLIP = 5.0


def update_mean_var_count(mean, var, count, batch_mean, batch_var, batch_count):
    """Merge batch moments into running moments (Chan et al.'s parallel algorithm).

    Works on numpy arrays and torch tensors alike; returns (mean, var, count).
    """
    delta = batch_mean - mean
    total = count + batch_count
    new_mean = mean + delta * (batch_count / total)
    m2 = var * count + batch_var * batch_count + delta * delta * (count * batch_count / total)
    return new_mean, m2 / total, total


def last_frame(obs):
    """The newest frame of a stacked observation batch, channels first.

    Arena batches (B, 4, 84, 84, 3) give (B, 3, 84, 84); Atari batches
    (B, 4, 84, 84) give (B, 1, 84, 84). Accepts numpy arrays or torch tensors
    and returns the same kind, keeping the dtype.
    """
    if obs.ndim == 5 and obs.shape[-1] == 3:
        frame = obs[:, -1]  # (B, H, W, 3)
        if isinstance(obs, torch.Tensor):
            return frame.permute(0, 3, 1, 2).contiguous()
        return np.ascontiguousarray(frame.transpose(0, 3, 1, 2))
    if obs.ndim == 4:
        frame = obs[:, -1:]
        return frame.contiguous() if isinstance(obs, torch.Tensor) else np.ascontiguousarray(frame)
    raise ValueError(
        f"last_frame expects a stacked batch (B, stack, H, W) (Atari) or (B, stack, H, W, 3) (arena), "
        f"got shape {tuple(obs.shape)}"
    )


def _rnd_cnn(in_channels: int, feature_dim: int, predictor: bool) -> nn.Sequential:
    """The RND paper's CNN: the Nature CNN with LeakyReLU convs, then its one linear layer
    (target) or three (predictor, which needs the extra capacity)."""
    layers = nature_cnn(in_channels, feature_dim, nn.LeakyReLU)
    if predictor:
        layers += [
            nn.ReLU(), layer_init(nn.Linear(feature_dim, feature_dim)),
            nn.ReLU(), layer_init(nn.Linear(feature_dim, feature_dim)),
        ]
    return nn.Sequential(*layers)


class RND(nn.Module):
    """Frozen random target network, trained predictor, observation statistics.

    ``frames`` everywhere are last frames, (B, C, 84, 84), uint8 or float,
    with C == ``in_channels`` (1 for Atari, 3 for the RGB arenas).
    """

    def __init__(self, in_channels: int = 1, feature_dim: int = 512):
        super().__init__()
        self.in_channels = in_channels
        self.target = _rnd_cnn(in_channels, feature_dim, predictor=False)
        self.target.requires_grad_(False)
        self.predictor = _rnd_cnn(in_channels, feature_dim, predictor=True)
        shape = (in_channels, FRAME_SIZE, FRAME_SIZE)
        # float64: the count grows to billions of pixels' worth of samples
        self.register_buffer("obs_mean", torch.zeros(shape, dtype=torch.float64))
        self.register_buffer("obs_var", torch.ones(shape, dtype=torch.float64))
        self.register_buffer("obs_count", torch.tensor(1e-4, dtype=torch.float64))
        self.precision = "fp32"  # fp32 | bf16: both CNNs' autocast (sipp_pomdp.agent.precision)

    def _features(self, net: nn.Module, x: torch.Tensor) -> torch.Tensor:
        """A network's output features as float32, its convolutions under ``precision``."""
        with autocast(self.precision, x.device):
            return net(x).float()

    def _as_frames(self, frames) -> torch.Tensor:
        frames = torch.as_tensor(frames, device=self.obs_mean.device)
        expected = (self.in_channels, FRAME_SIZE, FRAME_SIZE)
        if frames.ndim != 4 or tuple(frames.shape[1:]) != expected:
            raise ValueError(
                f"RND expects last frames of shape (B, {expected[0]}, {expected[1]}, {expected[2]}), "
                f"got {tuple(frames.shape)}; use last_frame(obs) on a stacked batch"
            )
        return frames

    @torch.no_grad()
    def update_obs_stats(self, frames: torch.Tensor) -> None:
        """Fold a batch of frames into the running per-pixel mean and variance."""
        x = self._as_frames(frames).to(torch.float64)
        mean, var, count = update_mean_var_count(
            self.obs_mean, self.obs_var, self.obs_count,
            x.mean(dim=0), x.var(dim=0, unbiased=False), x.shape[0],
        )
        self.obs_mean.copy_(mean)
        self.obs_var.copy_(var)
        self.obs_count.fill_(float(count))

    def normalize(self, frames: torch.Tensor) -> torch.Tensor:
        """clip((x - mean) / std, -5, 5) as float32, the input of both networks."""
        x = self._as_frames(frames).float()
        mean = self.obs_mean.float()
        std = self.obs_var.sqrt().float()
        return ((x - mean) / std).clamp_(-OBS_CLIP, OBS_CLIP)

    @torch.no_grad()
    def intrinsic_reward(self, frames: torch.Tensor) -> torch.Tensor:
        """Raw prediction error per sample, (B,): half the squared feature distance."""
        x = self.normalize(frames)
        return (self._features(self.target, x) - self._features(self.predictor, x)).pow(2).sum(dim=1) / 2

    def predictor_loss(self, frames: torch.Tensor, update_proportion: float) -> torch.Tensor:
        """Mean squared feature error over a random ``update_proportion`` of the samples.

        Training the predictor on only part of each batch keeps it from
        catching up too fast when there are many parallel envs (RND paper, A.4).
        """
        if not 0.0 < update_proportion <= 1.0:
            raise ValueError(f"update_proportion must be in (0, 1], got {update_proportion}")
        frames = self._as_frames(frames)
        # The unchosen samples add nothing to the loss or its gradient, so only
        # the chosen ones go through the two networks: with CleanRL's 0.25 this
        # skips three quarters of the predictor's (and target's) work.
        chosen = torch.rand(frames.shape[0], device=frames.device) < update_proportion
        x = self.normalize(frames[chosen])
        with torch.no_grad():
            target = self._features(self.target, x)
        error = (self._features(self.predictor, x) - target).pow(2).mean(dim=1)
        return error.sum() / max(x.shape[0], 1)


class RewardNormalizer:
    """Scale intrinsic rewards by the running std of their discounted return.

    The discounted return is a forward filter ``R <- gamma * R + r`` per env,
    never reset at episode ends (intrinsic returns are non-episodic). Its
    values over a rollout update a running variance, and the rewards are
    divided by its square root.
    """

    def __init__(self, num_envs: int, gamma: float):
        if num_envs < 1:
            raise ValueError(f"num_envs must be >= 1, got {num_envs}")
        if not 0.0 <= gamma <= 1.0:
            raise ValueError(f"gamma must be in [0, 1], got {gamma}")
        self.num_envs = num_envs
        self.gamma = gamma
        self.discounted_return = np.zeros(num_envs, dtype=np.float64)
        self.mean = 0.0
        self.var = 1.0
        self.count = 1e-4

    @property
    def std(self) -> float:
        return math.sqrt(self.var)

    def normalize(self, rewards: np.ndarray) -> np.ndarray:
        """rewards (T, N) -> rewards / running std, same shape, float32."""
        rewards = np.asarray(rewards, dtype=np.float64)
        if rewards.ndim != 2 or rewards.shape[1] != self.num_envs:
            raise ValueError(f"rewards must have shape (T, {self.num_envs}), got {rewards.shape}")
        filtered = np.empty_like(rewards)
        for t in range(rewards.shape[0]):
            self.discounted_return = self.gamma * self.discounted_return + rewards[t]
            filtered[t] = self.discounted_return
        self.mean, self.var, self.count = update_mean_var_count(
            self.mean, self.var, self.count, filtered.mean(), filtered.var(), filtered.size
        )
        return (rewards / (self.std + 1e-8)).astype(np.float32)

    def state_dict(self) -> dict:
        return {
            "gamma": self.gamma,
            "discounted_return": self.discounted_return.copy(),
            "mean": float(self.mean),
            "var": float(self.var),
            "count": float(self.count),
        }

    def load_state_dict(self, state: dict) -> None:
        discounted_return = np.asarray(state["discounted_return"], dtype=np.float64)
        if discounted_return.shape != (self.num_envs,):
            raise ValueError(
                f"RewardNormalizer state is for {discounted_return.shape[0]} envs, this one has {self.num_envs}"
            )
        self.gamma = float(state["gamma"])
        self.discounted_return = discounted_return.copy()
        self.mean, self.var, self.count = float(state["mean"]), float(state["var"]), float(state["count"])
