"""RND's intrinsic reward and its second value stream (``rnd.enabled``) behind one seam.

``Exploration`` owns the RND networks and the reward normaliser (rnd.py) and
is called from named places only: ``PPO.start`` (``warm_up``: random-action
steps that initialise the observation statistics), ``PPO.collect`` (each
step's intrinsic value and next frame, then ``rewards`` for the rollout),
``PPO.compute_advantages`` (``advantages``: the non-episodic intrinsic GAE
mixed into the extrinsic one) and ``PPO.update`` (``predictor_loss``). The
intrinsic value head itself is the network's (``ActorCritic(intrinsic_value=True)``)
and its unclipped loss is part of ``ppo_loss``, as in CleanRL's ppo_rnd_envpool.py.
"""

from __future__ import annotations

import numpy as np
import torch

from sipp_pomdp.agent.advantages import compute_gae
from sipp_pomdp.agent.config import RNDConfig
from sipp_pomdp.agent.rnd import RND, RewardNormalizer, last_frame
from sipp_pomdp.agent.slots import Slots
from sipp_pomdp.agent.storage import RolloutStorage

#: frames per RND forward pass over a rollout, and warm-up steps per statistics update
CHUNK, WARM_UP_BATCH = 1024, 128


def frame_shape(obs_shape: tuple[int, ...]) -> tuple[int, ...]:
    """The shape of the frame RND looks at, for stacked observations of ``obs_shape``."""
    return tuple(last_frame(np.zeros((1,) + tuple(obs_shape), np.uint8)).shape[1:])


class Exploration:
    """RND (its target, predictor and observation statistics), the intrinsic rewards' normaliser,
    and the intrinsic value's bootstrap of the rollout just collected."""

    def __init__(self, cfg: RNDConfig, obs_shape: tuple[int, ...], num_envs: int, device: torch.device,
                 precision: str):
        self.cfg = cfg
        self.device = device
        self.frame_shape = frame_shape(obs_shape)
        self.rnd = RND(in_channels=self.frame_shape[0], feature_dim=cfg.feature_dim).to(device)
        self.rnd.precision = precision
        self.reward_normalizer = RewardNormalizer(num_envs, cfg.gamma_int)
        self.next_value: torch.Tensor | None = None  # the intrinsic value after the rollout's last step

    def parameters(self) -> list[torch.Tensor]:
        """What the PPO's optimizer trains besides the actor-critic: the predictor (the target is frozen)."""
        return list(self.rnd.predictor.parameters())

    # ------------------------------------------------------------------ PPO.start

    def warm_up(self, envs: Slots, live_obs: np.ndarray, rng: np.random.Generator) -> int:
        """``init_steps`` random-action steps in every slot (interactions: the caller counts them, the
        returned number, as live steps) whose last frames initialise the observation mean and std
        (Burda et al.); ``live_obs`` follows the envs."""
        frames = []
        steps_per_slot = self.cfg.init_steps
        for step in range(steps_per_slot):
            n = envs.single_action_space.n
            results = envs.step_many({i: int(rng.integers(n)) for i in range(envs.num_envs)})
            for i, result in results.items():
                live_obs[i] = result.obs
            frames.append(last_frame(live_obs))
            if len(frames) == WARM_UP_BATCH or step == steps_per_slot - 1:
                self.rnd.update_obs_stats(torch.from_numpy(np.concatenate(frames)))
                frames = []
        return steps_per_slot * envs.num_envs

    # ------------------------------------------------------------------ PPO.collect

    def store_next_frames(self, storage: RolloutStorage, t: int, next_obs: list[np.ndarray]) -> None:
        """Step t's next observations (final ones where an episode ended), as the frames RND rewards."""
        storage.next_frames[t] = torch.from_numpy(last_frame(np.stack(next_obs)))

    def rewards(self, storage: RolloutStorage, next_value: torch.Tensor) -> float:
        """The rollout's intrinsic rewards (live and replayed steps alike, from the current predictor),
        normalised into ``storage.rewards_int``; then the obs statistics take the rollout in. Keeps
        ``next_value`` for ``advantages`` -> the mean raw reward."""
        self.next_value = next_value.cpu()
        s = storage
        frames = s.next_frames.reshape((-1,) + tuple(s.next_frames.shape[2:]))
        raw = torch.cat([self.rnd.intrinsic_reward(chunk.to(self.device)).cpu() for chunk in frames.split(CHUNK)])
        raw = raw.reshape(s.n_steps, s.num_envs)
        s.rewards_int.copy_(torch.from_numpy(self.reward_normalizer.normalize(raw.numpy())))
        for chunk in frames.split(CHUNK):
            self.rnd.update_obs_stats(chunk.to(self.device))
        return float(raw.mean())

    # ------------------------------------------------------------------ PPO.compute_advantages

    def advantages(self, storage: RolloutStorage, advantages: torch.Tensor, gae_lambda: float) -> torch.Tensor:
        """The extrinsic ``advantages`` mixed with the intrinsic ones, whose returns ignore episode
        ends (Burda et al.); the intrinsic returns go to ``storage.returns_int``."""
        s = storage
        adv_int, s.returns_int = compute_gae(s.rewards_int, s.values_int, torch.zeros_like(s.ends), self.next_value,
                                             self.cfg.gamma_int, gae_lambda)
        return self.cfg.ext_coef * advantages + self.cfg.int_coef * adv_int

    # ------------------------------------------------------------------ PPO.update

    def predictor_loss(self, next_frames: torch.Tensor) -> torch.Tensor:
        """The predictor's loss on a minibatch's next frames (a random ``update_proportion`` of them)."""
        return self.rnd.predictor_loss(next_frames, self.cfg.update_proportion)

    # ------------------------------------------------------------------ checkpoints

    def state_dict(self) -> dict:
        """The training state's ``rnd`` and ``reward_normalizer`` entries (tensors and plain Python)."""
        normalizer = self.reward_normalizer.state_dict()
        normalizer["discounted_return"] = torch.from_numpy(normalizer["discounted_return"])
        return {"rnd": self.rnd.state_dict(), "reward_normalizer": normalizer}

    def load_state_dict(self, state: dict) -> None:
        """From the training state (its ``rnd`` and ``reward_normalizer`` entries)."""
        self.rnd.load_state_dict(state["rnd"])
        normalizer = dict(state["reward_normalizer"])
        normalizer["discounted_return"] = normalizer["discounted_return"].numpy()
        self.reward_normalizer.load_state_dict(normalizer)
