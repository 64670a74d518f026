"""PPO from pixels or vectors, with REPLAY, MATCH, RND, SIL and PER as options of the one algorithm.

The network and the action distribution are chosen once from the env's spaces
(networks.make_actor_critic: the Nature CNN or SB3's MlpPolicy; heads.py: a
categorical or a diagonal Gaussian that owns sampling, log-probabilities and
entropy), so the loop below carries no ``if continuous:``.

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
(sipp_pomdp.vector.slots); ``collect`` only asks it which slots replay and what they
observe and do, and tells it what the live envs did. Replayed steps are not
interactions: they are counted apart from ``live_steps``, the budget and
every x-axis.

REPLAY, SIL-PPO (sil.py), MATCH and PER-PPO (match.py) are parts of one kind
(parts.py): ``self.parts`` lists those that are on, and the loop calls every
part's hooks in a fixed order (a slot's start, a live step, an episode's end,
the rollout's end, an epoch's minibatch draw, after the epochs, state for
checkpoints) without naming any of them.

RND lives in exploration.py (``Exploration``: its warm-up in ``start``, the
intrinsic value and next frames in ``collect``, the intrinsic GAE in
``compute_advantages``, the predictor loss in ``update``), and the recurrent
core's per-slot state in memory.py (``SlotMemory``: stored and carried in
``collect``, whole-sequence minibatches in ``update``); they keep their named
places, each under ``if ... is not None``.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import torch

from sipp_pomdp.agent.advantages import compute_gae
from sipp_pomdp.agent.config import AgentConfig
from sipp_pomdp.agent.exploration import Exploration
from sipp_pomdp.agent.memory import SlotMemory
from sipp_pomdp.agent.networks import make_actor_critic
from sipp_pomdp.agent.match import PER, Match
from sipp_pomdp.agent.parts import Part
from sipp_pomdp.agent.replay import NO_REPLAY, Replay
from sipp_pomdp.agent.sil import SIL
from sipp_pomdp.agent.slots import Slots
from sipp_pomdp.agent.storage import RolloutStorage, torch_dtype
from sipp_pomdp.cores import auto_threads


# --------------------------------------------------------------------------- math


def clipped_value_loss(new_values: torch.Tensor, old_values: torch.Tensor, returns: torch.Tensor,
                       clip: float | None) -> torch.Tensor:
    """0.5 * mean of the larger of the unclipped and clipped squared errors
    (the value may move at most ``clip`` from its collection-time estimate)."""
    unclipped = (new_values - returns) ** 2
    if clip is None:
        return 0.5 * unclipped.mean()
    clipped = (old_values + (new_values - old_values).clamp(-clip, clip) - returns) ** 2
    return 0.5 * torch.max(unclipped, clipped).mean()


#: the log-ratio cap under dual clip (exp(20) = 4.9e8, far past any c, far below float32's 3.4e38)
DUAL_CLIP_MAX_LOG_RATIO = 20.0


def ppo_loss(new_logp: torch.Tensor, old_logp: torch.Tensor, advantages: torch.Tensor, entropy: torch.Tensor,
             new_values: torch.Tensor, old_values: torch.Tensor, returns: torch.Tensor, *,
             clip: float, value_clip: float | None, vf_coef: float, ent_coef: float,
             norm_adv: bool, dual_clip: float | None = None, new_values_int: torch.Tensor | None = None,
             returns_int: torch.Tensor | None = None,
             stats_mask: torch.Tensor | None = None) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
    """The clipped surrogate objective as one loss to minimise:
    policy loss - ent_coef * entropy + vf_coef * (value loss [+ intrinsic value loss]).

    The extrinsic value loss is clipped by ``value_clip``; RND's intrinsic one
    (given ``new_values_int`` and ``returns_int``) is the plain squared error,
    as in CleanRL's ppo_rnd_envpool.py (``int_v_loss``). ``stats_mask`` limits approx_kl and
    clip_fraction to those samples (PPO+D's replayed steps have an old log-probability of 0, so
    their ratio says nothing of how far the policy moved).

    ``dual_clip`` c (Ye et al. 2020, eq. 4): for a negative advantage the objective is at least c x A, so
    a sample whose ratio has grown past c gives no gradient. Its log-ratio is capped at
    ``DUAL_CLIP_MAX_LOG_RATIO`` first: an exp past float32's range makes inf x 0 = NaN in the backward
    pass even where the branch is not taken (beyond the cap the gradient is 0 in every branch anyway)."""
    if norm_adv:
        advantages = (advantages - advantages.mean()) / (advantages.std() + 1e-8)
    log_ratio = new_logp - old_logp
    if dual_clip is not None:
        log_ratio = log_ratio.clamp(max=DUAL_CLIP_MAX_LOG_RATIO)
    ratio = log_ratio.exp()
    surrogate = torch.max(-advantages * ratio, -advantages * ratio.clamp(1 - clip, 1 + clip))
    if dual_clip is not None:  # -max(min(rA, clip(r)A), cA) = min(surrogate, -cA) where A < 0
        surrogate = torch.where(advantages < 0, torch.min(surrogate, -dual_clip * advantages), surrogate)
    policy_loss = surrogate.mean()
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


def clip_grad_norm(params: list[torch.Tensor], max_norm: float) -> torch.Tensor:
    """``torch.nn.utils.clip_grad_norm_(params, max_norm)`` for parameters on one device and dtype
    (ours), the same foreach kernels in the same order, so the same bits (torch 2.13's
    ``_get_total_norm`` and ``_clip_grads_with_norm_``), without its per-call grouping of the
    tensors by device and dtype: that bookkeeping took 0.2 ms of a 1.3 ms minibatch step of the
    64-64 MLP (bench train --gym). Returns the total norm before clipping."""
    grads = [p.grad for p in params if p.grad is not None]
    if not grads:
        return torch.tensor(0.0)
    total = torch.linalg.vector_norm(torch.stack(torch._foreach_norm(grads, 2.0)), 2.0)
    torch._foreach_mul_(grads, torch.clamp(max_norm / (total + 1e-6), max=1.0))
    return total


def explained_variance(values: torch.Tensor, returns: torch.Tensor) -> float:
    var = returns.var().item()
    return float("nan") if var == 0 else 1.0 - (returns - values).var().item() / var


# --------------------------------------------------------------------------- the agent


class PPO:
    """The learner, handed its env slots (sipp_pomdp.agent.slots.Slots; the run layer builds
    them with sipp_pomdp.vector.slots.make_slots), which it then owns and closes. ``agent_config``
    is a resolved preset's ``agent`` section (keys ``ppo``, ``replay``, ``rnd``, ``sil``), read
    into the typed sections of sipp_pomdp.agent.config.

    Each variant is one part, None when it is off: ``replay`` (replay.py), ``exploration``
    (RND, exploration.py), ``sil`` (sil.py) and ``memory`` (the recurrent core, memory.py)."""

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
        self.stack_size = self.obs_shape[0]  # frames per observation; vector observations are a stack of one

        if precision not in ("fp32", "bf16"):
            raise ValueError(f"precision must be 'fp32' or 'bf16' (resolve 'auto' first), got {precision!r}")
        self.precision = precision  # the trunks' autocast in collection and update alike
        # the CNN or the MLP, and the action distribution (self.model.head), chosen once from the spaces
        self.model = make_actor_critic(self.envs.single_observation_space, self.envs.single_action_space,
                                       intrinsic_value=self.rnd_cfg.enabled, channels_last=self.device.type == "cpu",
                                       precision=precision, memory=self.cfg.memory).to(self.device)
        self.head = self.model.head  # sampling, log-probabilities, entropy (sipp_pomdp.agent.heads)
        self.core = self.model.core  # the recurrent core, or None (sipp_pomdp.agent.memory)
        self.memory = (SlotMemory(self.core, self.num_envs, self.cfg.n_steps, self.cfg.minibatches)
                       if self.core is not None else None)
        self.exploration = (Exploration(self.rnd_cfg, self.obs_shape, self.num_envs, self.device, precision)
                            if self.rnd_cfg.enabled else None)
        self.params = list(self.model.parameters()) + (self.exploration.parameters() if self.exploration else [])
        # fused Adam: one kernel over all parameters (measured here: 6 ms a step vs 32 ms unfused on CPU)
        self.optimizer = torch.optim.Adam(self.params, lr=self.cfg.lr, eps=self.cfg.adam_eps, fused=True)
        self.storage = RolloutStorage(self.cfg.n_steps, self.num_envs, self.obs_shape,
                                      self.exploration.frame_shape if self.exploration else None,
                                      hidden_size=self.core.hidden_size if self.core is not None else 0,
                                      obs_dtype=torch_dtype(self.envs.single_observation_space.dtype),
                                      action_shape=self.head.action_shape, action_dtype=self.head.action_dtype)

        self.rng = np.random.default_rng(seed)  # replay decisions, RND's random warm-up actions, SIL's draws
        self.replay = (Replay(dataclasses.asdict(self.replay_cfg), self.num_envs, self.stack_size, self.rng,
                              env_action=self.head.env_action)
                       if self.replay_cfg.enabled else None)
        self.sil = (SIL(self.sil_cfg, self.num_envs, self.stack_size, gamma=self.cfg.gamma,
                        reward_clip=self.cfg.reward_clip, ent_coef=self.cfg.ent_coef,
                        max_grad_norm=self.cfg.max_grad_norm, rng=self.rng)
                    if self.sil_cfg.enabled else None)
        # MATCH or PER-PPO: the epochs drawn by priority (match.py, priority.py); their own generator
        self.priority = (Match(typed.match, self.num_envs, seed) if typed.match.enabled else
                         PER(typed.per, self.cfg.gamma, seed) if typed.per.enabled else None)
        # the parts (parts.py), called in this order at each of the loop's fixed places
        self.parts: list[Part] = [part for part in (self.replay, self.sil, self.priority) if part is not None]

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
        self.next_value = None

    @property
    def buffer(self):
        """REPLAY's imitation buffer, or None without REPLAY."""
        return self.replay.buffer if self.replay is not None else None

    @property
    def hidden(self) -> torch.Tensor | None:
        """The recurrent core's state per slot, or None without a core (memory.py)."""
        return self.memory.hidden if self.memory is not None else None

    # ------------------------------------------------------------------ slots

    def start(self, seeds: list[int], rnd_warm_up: bool = True) -> None:
        """Reset the envs; with RND, first initialise its observation statistics.

        The warm-up's random steps leave every env mid-episode, so the envs are
        reset again with the same ``seeds`` afterwards: the first episode of
        every slot (the first REPLAY may store, the first one counted) starts
        from a reset, exactly as without RND.
        """
        self.live_obs = self.envs.reset(seeds)
        if self.exploration is not None and rnd_warm_up and self.rnd_cfg.init_steps > 0:
            self.live_steps += self.exploration.warm_up(self.envs, self.live_obs, self.rng)  # interactions
            self.live_obs = self.envs.reset(seeds)
        self.episode_return[:] = 0
        self.episode_length[:] = 0
        if self.memory is not None:  # fresh live episodes, a restored replay too
            self.memory.start()
        for part in self.parts:
            for i in range(self.num_envs):
                part.start(i, self.live_obs[i])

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
        s = self.storage
        finished = []  # live episodes that ended in this rollout
        live_before, replayed_before = self.live_steps, self.replayed_steps
        for t in range(s.n_steps):
            replaying = self.replaying()
            s.obs[t] = torch.from_numpy(self.current_obs())
            if self.memory is not None:  # the state this step starts from, for the update (memory.py)
                self.memory.store(s, t)
            logits, value, value_int, new_hidden = self.model.step(s.obs[t], self.hidden)
            actions, logp = self._act(logits, replaying)
            s.actions[t], s.logprobs[t], s.values[t] = actions.cpu(), logp.cpu(), value.cpu()
            s.replayed[t] = torch.from_numpy(replaying)
            if self.exploration is not None:  # RND's second value stream (exploration.py)
                s.values_int[t] = value_int.cpu()

            rewards, ends, truncated, next_obs = self._step_slots(s.actions[t].numpy(), replaying, finished)
            if truncated:  # cut by the time limit, not terminal: bootstrap from the final obs
                rewards[[i for i, _ in truncated]] += self.cfg.gamma * self._final_values(truncated, new_hidden)
            if self.memory is not None:  # carried, from zero after an episode's end (memory.py)
                self.memory.carry(new_hidden, ends)
            s.rewards[t] = torch.from_numpy(rewards)
            s.ends[t] = torch.from_numpy(ends)
            if self.exploration is not None:  # the frames RND rewards (exploration.py)
                self.exploration.store_next_frames(s, t, next_obs)

        _, next_value, next_value_int, _ = self.model.step(torch.from_numpy(self.current_obs()), self.hidden)
        self.next_value = next_value.cpu()
        stats = {}
        if self.exploration is not None:  # RND: the rollout's intrinsic rewards (exploration.py)
            stats["intrinsic_reward"] = self.exploration.rewards(s, next_value_int)
        replayed = self.replayed_steps - replayed_before
        stats.update(live_steps=self.live_steps - live_before, replayed_steps=replayed,
                     replay_fraction=replayed / (s.n_steps * self.num_envs), finished=finished)
        stats.update(NO_REPLAY)  # REPLAY's statistics, 0 without it (replay.py)
        for part in self.parts:  # each part's look at the whole rollout (parts.py)
            stats.update(part.rollout_ended(s, self.next_value, self.live_steps))
        return stats

    def _act(self, params: torch.Tensor, replaying: np.ndarray) -> tuple[torch.Tensor, torch.Tensor]:
        """Each slot's action, sampled (unclipped), or a replaying slot's stored one (replay.py), and its
        log-probability; ``params`` are the head's (logits, or a Gaussian's mean)."""
        actions = self.head.sample(params)
        if replaying.any():
            self.replay.take_stored_actions(actions, replaying)
        logp = self.head.log_prob(params, actions)
        if replaying.any():
            self.replay.score(self.head.matches(params, actions), logp, replaying)
        return actions, logp

    def _step_slots(self, actions: np.ndarray, replaying: np.ndarray, finished: list):
        """One step of every slot: a replaying one plays its stored step (replay.py), the others step
        their live envs -> (rewards, clipped; ends; [(slot, final obs)] of the time-limit cuts; the
        next observations, final ones where an episode ended)."""
        reward_clip = self.cfg.reward_clip
        rewards, ends = np.zeros(self.num_envs, np.float32), np.zeros(self.num_envs, np.float32)
        truncated_finals: list[tuple[int, np.ndarray]] = []
        next_obs = [None] * self.num_envs
        env_action = self.head.env_action  # the index, or the Gaussian sample clipped to the bounds
        stepped = self.envs.step_many({i: env_action(actions[i]) for i in range(self.num_envs) if not replaying[i]})
        for i in range(self.num_envs):
            if replaying[i]:
                reward, ended, truncated, final_obs = self.replay.step(i)
                self.replayed_steps += 1
                next_obs[i] = final_obs if ended else self.replay.observation(i)
            else:
                step = stepped[i]
                reward, ended, truncated, final_obs = step.reward, step.ended, step.truncated, step.final_obs
                self._live_step(i, actions[i], step, finished)  # the unclipped sample is what is recorded
                next_obs[i] = final_obs if ended else step.obs
            rewards[i] = reward if reward_clip is None else np.clip(reward, -reward_clip, reward_clip)
            ends[i] = float(ended)
            if truncated:
                truncated_finals.append((i, final_obs))
        return rewards, ends, truncated_finals, next_obs

    def _live_step(self, i: int, action, step, finished: list) -> None:
        """Book-keeping of slot i's live step; the episode watchers (REPLAY's, SIL's recorders) see it."""
        self.live_steps += 1
        self.live_obs[i] = step.obs
        self.episode_return[i] += step.reward
        self.episode_length[i] += 1
        for part in self.parts:
            part.record(i, action, step.reward, step.final_obs if step.ended else step.obs)
        if step.ended:
            finished.append(self._finish_live_episode(i, step))

    def _final_values(self, truncated: list[tuple[int, np.ndarray]], new_hidden: torch.Tensor | None) -> np.ndarray:
        """The values of the final observations of episodes cut by the time limit (from the state after the step)."""
        final_hidden = new_hidden[[i for i, _ in truncated]] if new_hidden is not None else None
        _, final_values, _, _ = self.model.step(torch.from_numpy(np.stack([o for _, o in truncated])), final_hidden)
        return final_values.cpu().numpy()

    def _finish_live_episode(self, i: int, step) -> dict:
        """Book-keeping when slot i's live episode ends; offers it to the buffers (REPLAY's, SIL's)."""
        info = step.info
        episode = {"return": float(self.episode_return[i]), "length": int(self.episode_length[i]),
                   "success": bool(info["success"]) if "success" in info else None,
                   "success_at_end": info.get("success_at_end"),  # a state env's last-step flag (gym_state.py)
                   "passed": info.get("passed"), "arena_index": info.get("arena_index"),
                   "highest": info.get("highest"), "closest_to_goal": info.get("closest_to_goal")}  # run/envs.py
        self.episodes += 1
        self.episode_return[i] = 0.0
        self.episode_length[i] = 0
        for part in self.parts:
            part.episode_ended(i, step.terminated, step.obs, self.live_steps)
        return episode

    # ------------------------------------------------------------------ 2. advantages

    def compute_advantages(self) -> None:
        s = self.storage
        adv, s.returns = compute_gae(s.rewards, s.values, s.ends, self.next_value,
                                     self.cfg.gamma, self.cfg.gae_lambda)
        if self.exploration is not None:  # RND: its non-episodic intrinsic advantages mixed in (exploration.py)
            adv = self.exploration.advantages(s, adv, self.cfg.gae_lambda)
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
        # the per-sample scalars as the rows of one tensor, so a minibatch gathers them in one call (each row
        # stays contiguous: the same values and reductions as four gathers; bench train --gym)
        batch["per_sample"] = torch.stack([batch["logprobs"], batch["advantages"], batch["values"], batch["returns"]])
        self.model.train()
        totals: dict[str, float] = {}
        counts: dict[str, int] = {}  # per statistic: a minibatch of replayed steps only has no approx_kl
        # PPO+D (replay.py): a replayed step's old log-probability is 0, so its ratio says nothing
        live_only = batch["replayed"].logical_not() if self.replay is not None and self.replay.zero_logp else None
        for _ in range(cfg.epochs):
            for idx in self._minibatches(n):
                loss, stats = self._minibatch_loss(obs, batch, idx, live_only)
                self.optimizer.zero_grad(set_to_none=True)
                loss.backward()
                stats["grad_norm"] = clip_grad_norm(self.params, cfg.max_grad_norm)
                self.optimizer.step()
                stats["loss"] = loss.detach()
                for key, value in stats.items():
                    totals[key] = totals.get(key, 0.0) + float(value)
                    counts[key] = counts.get(key, 0) + 1
        out = {key: value / counts[key] for key, value in totals.items()}
        for part in self.parts:  # what follows the epochs: SIL's updates (sil.py), the priority draw's share
            out.update(part.after_epochs(self.model, self.optimizer, self.params))
        self.model.eval()
        self.iteration += 1
        out["explained_variance"] = explained_variance(self.storage.values.flatten(), self.storage.returns.flatten())
        return out

    def _minibatches(self, n: int) -> list[torch.Tensor]:
        """One epoch's minibatches: a part's draw (MATCH's or PER's priorities, priority.py), else random
        samples, or with a core whole env sequences (memory.py)."""
        for part in self.parts:
            drawn = part.epoch_minibatches(n, self.cfg.minibatches, self.device)
            if drawn is not None:
                return drawn
        if self.memory is not None:
            return self.memory.minibatches(self.device)
        return list(torch.randperm(n, device=self.device).tensor_split(self.cfg.minibatches))

    def _minibatch_loss(self, obs: torch.Tensor, batch: dict, idx: torch.Tensor,
                        live_only: torch.Tensor | None) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
        """One minibatch's PPO loss (with RND, its intrinsic value loss and predictor loss) and statistics."""
        cfg = self.cfg
        if self.memory is not None:  # the core replays each sequence from its stored states (memory.py)
            logits, new_values, new_values_int = self.memory.forward(self.model, obs, batch, idx)
        else:
            logits, new_values, new_values_int = self.model(self.model.take(obs, idx), arranged=True)
        idx = idx.flatten()  # a recurrent minibatch's (L, m) sequences, t-major
        new_logp, entropy = self.head.log_prob_and_entropy(logits, batch["actions"].index_select(0, idx))
        old_logp, advantages, old_values, returns = batch["per_sample"].index_select(1, idx)  # one gather, 4 rows
        loss, stats = ppo_loss(
            new_logp, old_logp, advantages,
            entropy, new_values, old_values, returns,
            clip=cfg.clip, value_clip=cfg.value_clip, vf_coef=cfg.vf_coef,
            ent_coef=cfg.ent_coef, norm_adv=cfg.norm_adv, dual_clip=cfg.dual_clip,
            new_values_int=new_values_int,
            returns_int=batch["returns_int"][idx] if self.exploration is not None else None,
            stats_mask=live_only[idx] if live_only is not None else None)
        if self.exploration is not None:  # RND's predictor learns beside the policy (exploration.py)
            rnd_loss = self.exploration.predictor_loss(batch["next_frames"][idx])
            loss = loss + rnd_loss
            stats["rnd_loss"] = rnd_loss.detach()
        return loss, stats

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
        for part in self.parts:  # REPLAY's buffer and replays in progress, SIL's buffer (up to 1.06 GB), MATCH's episode
            state[part.name] = part.state_dict()
        if self.memory is not None:  # for a round trip in one process; PPO.start zeroes it (--resume)
            state["hidden"] = self.memory.state_dict()
        if self.exploration is not None:
            state.update(self.exploration.state_dict())  # "rnd" and "reward_normalizer"
        return state

    def load_state_dict(self, state: dict) -> None:
        self.model.load_state_dict(state["model"])
        self.optimizer.load_state_dict(state["optimizer"])
        for key, value in state["counters"].items():
            setattr(self, key, int(value))
        self.rng.bit_generator.state = state["numpy_rng"]
        torch.set_rng_state(state["torch_rng"])
        if self.replay is not None and "replay" not in state:  # from before replays were saved: the buffer alone
            self.replay.load_state_dict(state["buffer"])
        for part in self.parts:  # a checkpoint without SIL's buffer starts it empty
            if part.name in state:
                part.load_state_dict(state[part.name])
        if self.memory is not None and "hidden" in state:
            self.memory.load_state_dict(state["hidden"])
        if self.exploration is not None:
            self.exploration.load_state_dict(state)

    def close(self) -> None:
        self.envs.close()
