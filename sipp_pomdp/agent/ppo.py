"""PPO from pixels, with REPLAY, RND and SIL as options of the one algorithm.

Read top to bottom, an iteration is CleanRL's ppo_atari.py in three stages:

1. ``collect``: T steps in each of N env slots. A slot acts in its live env,
   or, with REPLAY, plays back an episode from the imitation buffer; either
   way the current network gives the value and log-probability.
2. ``compute_advantages``: GAE over extrinsic rewards (episodic) and, with
   RND, over intrinsic rewards (non-episodic), mixed by their coefficients.
3. ``update``: epochs x minibatches of the clipped policy loss, the
   (clipped) extrinsic value loss, entropy bonus (and, with RND, the
   unclipped intrinsic value loss and the predictor loss), with advantage
   normalisation and gradient-norm clipping; with SIL, its self-imitation
   updates follow.

REPLAY (SIPP, "Match or Replay"; DESIGN.md) lives in replay.py behind one
object: at each of a slot's episode boundaries, with probability
``replay.prob`` the slot plays one whole stored episode from the imitation
buffer (across rollouts if it is longer) while its live env stays paused
(see slots.py); ``collect`` only asks it which slots replay and what they
observe and do, and tells it what the live envs did. Replayed steps are not
interactions: they are counted apart from ``live_steps``, the budget and
every x-axis.

SIL-PPO (Oh et al. 2018, the authors' PPO variant) lives in sil.py behind
one object: it watches the live episodes through the same three calls as
REPLAY (``start``, ``record``, ``episode_ended``), keeps the rewarded ones,
and ``update`` runs its minibatch updates after PPO's epochs.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import torch
from torch.distributions import Categorical

from sipp_pomdp.agent.config import AgentConfig
from sipp_pomdp.agent.memory import sequence_minibatches
from sipp_pomdp.agent.networks import ActorCritic
from sipp_pomdp.agent.replay import Replay
from sipp_pomdp.agent.rnd import RND, RewardNormalizer, last_frame
from sipp_pomdp.agent.sil import SIL
from sipp_pomdp.agent.slots import Slots
from sipp_pomdp.agent.storage import RolloutStorage
from sipp_pomdp.cores import auto_threads


# --------------------------------------------------------------------------- math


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


def clipped_value_loss(new_values: torch.Tensor, old_values: torch.Tensor, returns: torch.Tensor,
                       clip: float | None) -> torch.Tensor:
    """0.5 * mean of the larger of the unclipped and clipped squared errors
    (the value may move at most ``clip`` from its collection-time estimate)."""
    unclipped = (new_values - returns) ** 2
    if clip is None:
        return 0.5 * unclipped.mean()
    clipped = (old_values + (new_values - old_values).clamp(-clip, clip) - returns) ** 2
    return 0.5 * torch.max(unclipped, clipped).mean()


def ppo_loss(new_logp: torch.Tensor, old_logp: torch.Tensor, advantages: torch.Tensor, entropy: torch.Tensor,
             new_values: torch.Tensor, old_values: torch.Tensor, returns: torch.Tensor, *,
             clip: float, value_clip: float | None, vf_coef: float, ent_coef: float,
             norm_adv: bool, new_values_int: torch.Tensor | None = None,
             returns_int: torch.Tensor | None = None,
             stats_mask: torch.Tensor | None = None) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
    """The clipped surrogate objective as one loss to minimise:
    policy loss - ent_coef * entropy + vf_coef * (value loss [+ intrinsic value loss]).

    The extrinsic value loss is clipped by ``value_clip``; RND's intrinsic one
    (given ``new_values_int`` and ``returns_int``) is the plain squared error,
    as in CleanRL's ppo_rnd_envpool.py (``int_v_loss``). ``stats_mask`` limits approx_kl and
    clip_fraction to those samples (PPO+D's replayed steps have an old log-probability of 0, so
    their ratio says nothing of how far the policy moved)."""
    if norm_adv:
        advantages = (advantages - advantages.mean()) / (advantages.std() + 1e-8)
    log_ratio = new_logp - old_logp
    ratio = log_ratio.exp()
    policy_loss = torch.max(-advantages * ratio, -advantages * ratio.clamp(1 - clip, 1 + clip)).mean()
    value_loss = clipped_value_loss(new_values, old_values, returns, value_clip)
    entropy_mean = entropy.mean()
    loss = policy_loss - ent_coef * entropy_mean + vf_coef * value_loss
    value_loss_int = None
    if new_values_int is not None:
        value_loss_int = 0.5 * ((new_values_int - returns_int) ** 2).mean()  # unclipped, as CleanRL
        loss = loss + vf_coef * value_loss_int
    with torch.no_grad():
        stats = {
            "policy_loss": policy_loss.detach(),
            "value_loss": value_loss.detach(),
            "entropy": entropy_mean.detach(),
        }
        if stats_mask is None or stats_mask.any():  # absent where every sample is masked out
            keep = slice(None) if stats_mask is None else stats_mask
            stats["approx_kl"] = ((ratio - 1) - log_ratio)[keep].mean()  # Schulman's unbiased estimator
            stats["clip_fraction"] = ((ratio - 1).abs() > clip)[keep].float().mean()
        if value_loss_int is not None:
            stats["value_loss_int"] = value_loss_int.detach()
    return loss, stats


def explained_variance(values: torch.Tensor, returns: torch.Tensor) -> float:
    var = returns.var().item()
    return float("nan") if var == 0 else 1.0 - (returns - values).var().item() / var


# --------------------------------------------------------------------------- the agent


class PPO:
    """The learner, handed its env slots (sipp_pomdp.agent.slots.Slots; the run layer builds
    them with sipp_pomdp.vector.slots.make_slots), which it then owns and closes. ``agent_config``
    is a resolved preset's ``agent`` section (keys ``ppo``, ``replay``, ``rnd``, ``sil``), read
    into the typed sections of sipp_pomdp.agent.config."""

    def __init__(self, envs: Slots, agent_config: dict, seed: int,
                 device: str | torch.device = "cpu", update_threads: int | None = None,
                 precision: str = "fp32"):
        typed = AgentConfig.from_dict(agent_config)
        self.cfg, self.replay_cfg, self.rnd_cfg, self.sil_cfg = typed.ppo, typed.replay, typed.rnd, typed.sil
        self.device = torch.device(device)
        # Collection and update both use ``update_threads`` (default: the cores
        # this process may use). Torch's thread count is per process, so each
        # stage sets it again: PPOs with different settings can share a process.
        self.update_threads = update_threads or auto_threads()
        torch.set_num_threads(self.update_threads)
        self.envs = envs  # with env workers, some envs step in worker processes
        # The collection's forward gets the cores the env workers do not use: an OpenMP team's
        # idle threads spin for a while after each op, on the cores the workers then need. With
        # one worker on 2 cores, a step of 8 envs took 9.3-10.7 ms after a 2-thread forward and
        # 5.1-7.6 ms after a 1-thread one, whose forward is 0.5 ms slower (benchmarks/env_slots.py).
        self.collect_threads = max(1, self.update_threads - self.envs.workers)
        self.num_envs = self.envs.num_envs
        self.obs_shape = tuple(self.envs.single_observation_space.shape)
        self.stack_size = self.obs_shape[0]
        num_actions = int(self.envs.single_action_space.n)

        if precision not in ("fp32", "bf16"):
            raise ValueError(f"precision must be 'fp32' or 'bf16' (resolve 'auto' first), got {precision!r}")
        self.precision = precision  # the trunks' autocast in collection and update alike
        self.model = ActorCritic(self.obs_shape, num_actions, intrinsic_value=self.rnd_cfg.enabled,
                                 channels_last=self.device.type == "cpu", precision=precision,
                                 memory=self.cfg.memory).to(self.device)
        self.core = self.model.core  # the recurrent core, or None (sipp_pomdp.agent.memory)
        params = list(self.model.parameters())
        self.rnd = self.reward_normalizer = None
        rnd_frame_shape = None
        if self.rnd_cfg.enabled:
            self._last_frame = last_frame
            rnd_frame_shape = tuple(last_frame(np.zeros((1,) + self.obs_shape, np.uint8)).shape[1:])
            self.rnd = RND(in_channels=rnd_frame_shape[0], feature_dim=self.rnd_cfg.feature_dim).to(self.device)
            self.rnd.precision = precision
            self.reward_normalizer = RewardNormalizer(self.num_envs, self.rnd_cfg.gamma_int)
            params += list(self.rnd.predictor.parameters())
        self.params = params
        # fused Adam: one kernel over all parameters (measured here: 6 ms a step vs 32 ms unfused on CPU)
        self.optimizer = torch.optim.Adam(params, lr=self.cfg.lr, eps=self.cfg.adam_eps, fused=True)
        self.storage = RolloutStorage(self.cfg.n_steps, self.num_envs, self.obs_shape, rnd_frame_shape,
                                      hidden_size=self.core.hidden_size if self.core is not None else 0)

        self.rng = np.random.default_rng(seed)  # replay decisions, RND's random warm-up actions, SIL's draws
        self.replay = (Replay(dataclasses.asdict(self.replay_cfg), self.num_envs, self.stack_size, self.rng)
                       if self.replay_cfg.enabled else None)
        self.sil = (SIL(self.sil_cfg, self.num_envs, self.stack_size, gamma=self.cfg.gamma,
                        reward_clip=self.cfg.reward_clip, ent_coef=self.cfg.ent_coef,
                        max_grad_norm=self.cfg.max_grad_norm, rng=self.rng)
                    if self.sil_cfg.enabled else None)
        # the parts that record the live episodes, told when a slot's live env starts, steps and ends
        self.episode_watchers = [part for part in (self.replay, self.sil) if part is not None]

        # counters (checkpointed)
        self.live_steps = 0       # env interactions: the budget and every x-axis
        self.replayed_steps = 0   # steps played back from the buffer (not interactions)
        self.episodes = 0         # finished live episodes
        self.iteration = 0

        # per-slot state (not checkpointed: a resumed run starts fresh live episodes; a replay in
        # progress is REPLAY's and is checkpointed with it)
        self.live_obs: np.ndarray | None = None
        self.episode_return = np.zeros(self.num_envs)
        self.episode_length = np.zeros(self.num_envs, dtype=np.int64)
        self.next_value = self.next_value_int = None
        # the recurrent core's state per slot, or None (sipp_pomdp.agent.memory); checkpointed, and
        # zeroed by start, since a resumed run's episodes restart
        self.hidden = self.core.zeros(self.num_envs) if self.core is not None else None
        self.episode_start = np.ones(self.num_envs, bool)  # the slot's next step begins an episode

    @property
    def buffer(self):
        """REPLAY's imitation buffer, or None without REPLAY."""
        return self.replay.buffer if self.replay is not None else None

    # ------------------------------------------------------------------ slots

    def start(self, seeds: list[int], rnd_warm_up: bool = True) -> None:
        """Reset the envs; with RND, first initialise its observation statistics.

        The warm-up's random steps leave every env mid-episode, so the envs are
        reset again with the same ``seeds`` afterwards: the first episode of
        every slot (the first REPLAY may store, the first one counted) starts
        from a reset, exactly as without RND.
        """
        self.live_obs = self.envs.reset(seeds)
        if self.rnd is not None and rnd_warm_up and self.rnd_cfg.init_steps > 0:
            self._rnd_warm_up(self.rnd_cfg.init_steps)
            self.live_obs = self.envs.reset(seeds)
        self.episode_return[:] = 0
        self.episode_length[:] = 0
        if self.core is not None:  # fresh live episodes, a restored replay too: every state from zero
            # a new tensor, not zero_(): after a collect the state is an inference tensor
            # (collect runs under torch.inference_mode), which refuses in-place updates outside it
            self.hidden = self.core.zeros(self.num_envs)
        self.episode_start[:] = True
        for part in self.episode_watchers:
            for i in range(self.num_envs):
                part.start(i, self.live_obs[i])

    def _rnd_warm_up(self, steps_per_slot: int) -> None:
        """Random-action steps (counted as live steps: they are interactions) whose
        last frames initialise RND's observation mean and std (Burda et al.)."""
        frames = []
        for step in range(steps_per_slot):
            n = self.envs.single_action_space.n
            results = self.envs.step_many({i: int(self.rng.integers(n)) for i in range(self.num_envs)})
            for i, result in results.items():
                self.live_obs[i] = result.obs
            self.live_steps += self.num_envs
            frames.append(self._last_frame(self.live_obs))
            if len(frames) == 128 or step == steps_per_slot - 1:
                self.rnd.update_obs_stats(torch.from_numpy(np.concatenate(frames)))
                frames = []

    def replaying(self) -> np.ndarray:
        """(N,) bool: which slots play back a stored episode now."""
        if self.replay is None:
            return np.zeros(self.num_envs, bool)
        return np.array([self.replay.replaying(i) for i in range(self.num_envs)])

    def current_obs(self) -> np.ndarray:
        """What each slot observes now: its live obs, or its replay's rebuilt stack."""
        obs = self.live_obs.copy()
        for i in np.flatnonzero(self.replaying()):
            obs[i] = self.replay.observation(i)
        return obs

    # ------------------------------------------------------------------ 1. collect

    @torch.inference_mode()
    def collect(self) -> dict:
        """Fill the storage with one rollout -> stats of this rollout."""
        # The envs and the network take turns (step_many waits for every slot before the
        # next forward); the forward uses the cores no env worker needs (__init__).
        torch.set_num_threads(self.collect_threads)
        s, gamma = self.storage, self.cfg.gamma
        reward_clip = self.cfg.reward_clip
        zero_logp = self.replay is not None and self.replay.zero_logp
        finished = []  # live episodes that ended in this rollout
        live_before, replayed_before = self.live_steps, self.replayed_steps
        replay_logp, replay_match = 0.0, 0  # how well the policy already imitates the replayed actions
        for t in range(s.n_steps):
            replaying = self.replaying()
            s.obs[t] = torch.from_numpy(self.current_obs())
            if self.hidden is not None:  # the state this step starts from, for the update (memory.py)
                s.hidden[t], s.starts[t] = self.hidden, torch.from_numpy(self.episode_start)
            logits, value, value_int, new_hidden = self.model.step(s.obs[t], self.hidden)
            dist = Categorical(logits=logits)
            actions = dist.sample()
            if replaying.any():
                idx = np.flatnonzero(replaying)
                actions[torch.from_numpy(idx).to(actions.device)] = torch.tensor(
                    [self.replay.action(i) for i in idx], device=actions.device)
            logp = dist.log_prob(actions)
            if replaying.any():
                mask = torch.from_numpy(replaying).to(logp.device)
                replay_logp += float(logp[mask].sum())
                replay_match += int((logits.argmax(dim=1) == actions)[mask].sum())
            if zero_logp and replaying.any():  # PPO+D: the demonstrator's action had probability 1
                logp[torch.from_numpy(replaying).to(logp.device)] = 0.0
            s.actions[t], s.logprobs[t], s.values[t] = actions.cpu(), logp.cpu(), value.cpu()
            s.replayed[t] = torch.from_numpy(replaying)
            if value_int is not None:
                s.values_int[t] = value_int.cpu()

            actions_np = s.actions[t].numpy()
            rewards, ends = np.zeros(self.num_envs, np.float32), np.zeros(self.num_envs, np.float32)
            truncated_finals: list[tuple[int, np.ndarray]] = []
            next_obs_for_rnd = [None] * self.num_envs
            stepped = self.envs.step_many({i: int(actions_np[i]) for i in range(self.num_envs) if not replaying[i]})
            for i in range(self.num_envs):
                if replaying[i]:
                    reward, ended, truncated, final_obs = self.replay.step(i)
                    self.replayed_steps += 1
                    next_obs_for_rnd[i] = final_obs if ended else self.replay.observation(i)
                else:
                    step = stepped[i]
                    reward, ended, truncated, final_obs = step.reward, step.ended, step.truncated, step.final_obs
                    self.live_steps += 1
                    self.live_obs[i] = step.obs
                    next_obs_for_rnd[i] = final_obs if ended else step.obs
                    self.episode_return[i] += reward
                    self.episode_length[i] += 1
                    for part in self.episode_watchers:
                        part.record(i, int(actions_np[i]), reward, final_obs if ended else step.obs)
                    if ended:
                        finished.append(self._finish_live_episode(i, step))
                rewards[i] = reward if reward_clip is None else np.clip(reward, -reward_clip, reward_clip)
                ends[i] = float(ended)
                if truncated:
                    truncated_finals.append((i, final_obs))
            if truncated_finals:  # cut by the time limit, not terminal: bootstrap from the final obs
                idx = [i for i, _ in truncated_finals]
                final_hidden = new_hidden[idx] if new_hidden is not None else None  # the state after step t
                _, final_values, _, _ = self.model.step(torch.from_numpy(np.stack([o for _, o in truncated_finals])),
                                                        final_hidden)
                rewards[idx] += gamma * final_values.cpu().numpy()
            if new_hidden is not None:  # memory.py: carried, from zero after an episode's end, live or replayed
                self.hidden = new_hidden.cpu() * torch.from_numpy(1.0 - ends)[:, None]
                self.episode_start = ends > 0
            s.rewards[t] = torch.from_numpy(rewards)
            s.ends[t] = torch.from_numpy(ends)
            if self.rnd is not None:
                s.next_frames[t] = torch.from_numpy(self._last_frame(np.stack(next_obs_for_rnd)))

        _, self.next_value, next_value_int, _ = self.model.step(torch.from_numpy(self.current_obs()), self.hidden)
        self.next_value = self.next_value.cpu()
        self.next_value_int = next_value_int.cpu() if next_value_int is not None else None
        stats = {}
        if self.rnd is not None:
            stats["intrinsic_reward"] = self._intrinsic_rewards()
        replayed = self.replayed_steps - replayed_before
        completed, completed_reward = self.replay.take_completed() if self.replay is not None else (0, 0.0)
        stats.update(live_steps=self.live_steps - live_before, replayed_steps=replayed,
                     replay_fraction=replayed / (s.n_steps * self.num_envs), finished=finished,
                     replay_logp_sum=replay_logp, replay_match_sum=replay_match,
                     replays_completed=completed, replay_reward_sum=completed_reward)
        return stats

    def _finish_live_episode(self, i: int, step) -> dict:
        """Book-keeping when slot i's live episode ends; offers it to the buffers (REPLAY's, SIL's)."""
        info = step.info
        episode = {"return": float(self.episode_return[i]), "length": int(self.episode_length[i]),
                   "success": bool(info["success"]) if "success" in info else None,
                   "passed": info.get("passed"), "arena_index": info.get("arena_index")}
        self.episodes += 1
        self.episode_return[i] = 0.0
        self.episode_length[i] = 0
        for part in self.episode_watchers:
            part.episode_ended(i, step.terminated, step.obs, self.live_steps)
        return episode

    def _intrinsic_rewards(self) -> float:
        """RND's rewards for the rollout's next observations (live and replayed alike,
        from the current predictor), normalised; then update its obs statistics."""
        s = self.storage
        frames = s.next_frames.reshape((-1,) + tuple(s.next_frames.shape[2:]))
        raw = torch.cat([self.rnd.intrinsic_reward(chunk.to(self.device)).cpu() for chunk in frames.split(1024)])
        raw = raw.reshape(s.n_steps, self.num_envs)
        s.rewards_int.copy_(torch.from_numpy(self.reward_normalizer.normalize(raw.numpy())))
        for chunk in frames.split(1024):
            self.rnd.update_obs_stats(chunk.to(self.device))
        return float(raw.mean())

    # ------------------------------------------------------------------ 2. advantages

    def compute_advantages(self) -> None:
        s = self.storage
        adv, s.returns = compute_gae(s.rewards, s.values, s.ends, self.next_value,
                                     self.cfg.gamma, self.cfg.gae_lambda)
        if self.rnd is not None:  # intrinsic returns ignore episode ends (Burda et al.)
            adv_int, s.returns_int = compute_gae(s.rewards_int, s.values_int, torch.zeros_like(s.ends),
                                                 self.next_value_int, self.rnd_cfg.gamma_int,
                                                 self.cfg.gae_lambda)
            adv = self.rnd_cfg.ext_coef * adv + self.rnd_cfg.int_coef * adv_int
        s.advantages = adv

    # ------------------------------------------------------------------ 3. update

    def set_learning_rate(self, lr: float) -> None:
        for group in self.optimizer.param_groups:
            group["lr"] = lr

    def update(self) -> dict[str, float]:
        """Epochs x minibatches of PPO on the stored rollout, then SIL's updates -> mean loss statistics."""
        cfg = self.cfg
        batch = self.storage.flat(self.device)
        n = batch["actions"].shape[0]
        if cfg.minibatches > n:
            raise ValueError(f"ppo.minibatches={cfg.minibatches} exceeds the batch of {n} samples")
        torch.set_num_threads(self.update_threads)
        obs = self.model.arrange(batch["obs"])  # once, not once per minibatch and epoch (networks.py)
        self.model.train()
        totals: dict[str, float] = {}
        counts: dict[str, int] = {}  # per statistic: a minibatch of replayed steps only has no approx_kl
        live_only = batch["replayed"].logical_not() if self.replay is not None and self.replay.zero_logp else None
        for _ in range(cfg.epochs):
            for idx in self._minibatches(n):
                logits, new_values, new_values_int = self._minibatch_forward(obs, batch, idx)
                idx = idx.flatten()  # a recurrent minibatch's (L, m) sequences, t-major
                dist = Categorical(logits=logits)
                loss, stats = ppo_loss(
                    dist.log_prob(batch["actions"][idx]), batch["logprobs"][idx], batch["advantages"][idx],
                    dist.entropy(), new_values, batch["values"][idx], batch["returns"][idx],
                    clip=cfg.clip, value_clip=cfg.value_clip, vf_coef=cfg.vf_coef,
                    ent_coef=cfg.ent_coef, norm_adv=cfg.norm_adv,
                    new_values_int=new_values_int,
                    returns_int=batch["returns_int"][idx] if self.rnd is not None else None,
                    stats_mask=live_only[idx] if live_only is not None else None)
                if self.rnd is not None:
                    rnd_loss = self.rnd.predictor_loss(batch["next_frames"][idx], self.rnd_cfg.update_proportion)
                    loss = loss + rnd_loss
                    stats["rnd_loss"] = rnd_loss.detach()
                self.optimizer.zero_grad(set_to_none=True)
                loss.backward()
                stats["grad_norm"] = torch.nn.utils.clip_grad_norm_(self.params, cfg.max_grad_norm)
                self.optimizer.step()
                stats["loss"] = loss.detach()
                for key, value in stats.items():
                    totals[key] = totals.get(key, 0.0) + float(value)
                    counts[key] = counts.get(key, 0) + 1
        out = {key: value / counts[key] for key, value in totals.items()}
        if self.sil is not None:  # SIL-PPO: the self-imitation updates follow the epochs (ppo2_sil.py)
            out.update(self.sil.update(self.model, self.optimizer, self.params))
        self.model.eval()
        self.iteration += 1
        out["explained_variance"] = explained_variance(self.storage.values.flatten(), self.storage.returns.flatten())
        return out

    def _minibatches(self, n: int) -> list[torch.Tensor]:
        """One epoch's minibatches: random samples, or with a core whole env sequences (memory.py)."""
        if self.core is None:
            return list(torch.randperm(n, device=self.device).tensor_split(self.cfg.minibatches))
        return [i.to(self.device) for i in sequence_minibatches(self.cfg.n_steps, self.num_envs, self.cfg.minibatches)]

    def _minibatch_forward(self, obs: torch.Tensor, batch: dict, idx: torch.Tensor):
        """The network's outputs for a minibatch's samples (flattened t-major for sequences)."""
        if self.core is None:
            return self.model(self.model.take(obs, idx), arranged=True)
        return self.model.sequence(self.model.take(obs, idx.flatten()), batch["hidden"][idx], batch["starts"][idx])

    # ------------------------------------------------------------------ checkpoints

    def state_dict(self) -> dict:
        """Everything needed to continue training, as tensors and plain Python
        (loadable with ``torch.load(weights_only=True)``)."""
        state = {
            "model": self.model.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "counters": {"live_steps": self.live_steps, "replayed_steps": self.replayed_steps,
                         "episodes": self.episodes, "iteration": self.iteration},
            "numpy_rng": self.rng.bit_generator.state,
            "torch_rng": torch.get_rng_state(),
        }
        if self.replay is not None:
            state["replay"] = self.replay.state_dict()  # the buffer and the replays in progress
        if self.sil is not None:
            state["sil"] = self.sil.state_dict()  # its buffer: up to 1.06 GB at the defaults
        if self.core is not None:  # for a round trip in one process; PPO.start zeroes it (--resume)
            state["hidden"] = {"state": self.hidden.clone(),
                               "episode_start": torch.from_numpy(self.episode_start.copy())}
        if self.rnd is not None:
            state["rnd"] = self.rnd.state_dict()
            normalizer = self.reward_normalizer.state_dict()
            normalizer["discounted_return"] = torch.from_numpy(normalizer["discounted_return"])
            state["reward_normalizer"] = normalizer
        return state

    def load_state_dict(self, state: dict) -> None:
        self.model.load_state_dict(state["model"])
        self.optimizer.load_state_dict(state["optimizer"])
        for key, value in state["counters"].items():
            setattr(self, key, int(value))
        self.rng.bit_generator.state = state["numpy_rng"]
        torch.set_rng_state(state["torch_rng"])
        if self.replay is not None:  # a checkpoint from before replays were saved has the buffer alone
            self.replay.load_state_dict(state["replay"] if "replay" in state else state["buffer"])
        if self.sil is not None and "sil" in state:  # a checkpoint without SIL's buffer starts it empty
            self.sil.load_state_dict(state["sil"])
        if self.core is not None and "hidden" in state:
            self.hidden = state["hidden"]["state"].clone()
            self.episode_start = state["hidden"]["episode_start"].numpy().copy()
        if self.rnd is not None:
            self.rnd.load_state_dict(state["rnd"])
            normalizer = dict(state["reward_normalizer"])
            normalizer["discounted_return"] = normalizer["discounted_return"].numpy()
            self.reward_normalizer.load_state_dict(normalizer)

    def close(self) -> None:
        self.envs.close()
