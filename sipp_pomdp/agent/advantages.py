"""Generalised advantage estimation, the one place PPO's and RND's returns are computed."""

from __future__ import annotations

import torch


def compute_gae(rewards: torch.Tensor, values: torch.Tensor, ends: torch.Tensor, next_value: torch.Tensor,
                gamma: float, lam: float) -> tuple[torch.Tensor, torch.Tensor]:
    """Generalised advantage estimation over (T, N) tensors.

    ``ends[t]`` = 1 where transition t ended an episode: no bootstrap across
    it. ``next_value`` (N,) is the value of the observation after step T-1.
    Pass ``ends`` of zeros for non-episodic (intrinsic) returns.
    Returns (advantages, returns = advantages + values).
    """
    advantages = torch.zeros_like(rewards)
    last = torch.zeros_like(next_value)
    for t in reversed(range(rewards.shape[0])):
        following_value = next_value if t == rewards.shape[0] - 1 else values[t + 1]
        nonterminal = 1.0 - ends[t]
        delta = rewards[t] + gamma * following_value * nonterminal - values[t]
        last = delta + gamma * lam * nonterminal * last
        advantages[t] = last
    return advantages, advantages + values
