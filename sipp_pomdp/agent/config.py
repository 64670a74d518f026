"""The agent's hyperparameters, typed: what PPO reads.

Every default of the ``ppo``, ``replay``, ``rnd`` and ``sil`` sections lives here,
once, with its comment: the frozen dataclasses below, in the manner of
CleanRL's ``Args``. The learner reads a resolved config's ``agent`` section
with ``AgentConfig.from_dict``. Presets, the env and training-loop settings
and the resolution of a whole run config are the run layer's
(sipp_pomdp.run.config): the agent knows nothing of envs.
"""

from __future__ import annotations

import dataclasses
import typing
from dataclasses import dataclass
from typing import ClassVar

#: the imitation buffer's rules for equal returns (replay.ties; sipp_pomdp.agent.imitation)
TIES = ("newest", "shortest")
#: the last commit whose REPLAY had the segment draw (replay.draw: segment), which can resume such runs
LAST_SEGMENT_COMMIT = "f8bbfa1"


class ConfigError(ValueError):
    """A preset, override or --set that cannot be used; the message says why."""


class Section:
    """``from_dict`` for the config sections (these and the run layer's)."""

    #: fields a run directory written before the field existed lacks, and the value that run used
    LEGACY: ClassVar[dict] = {}

    @classmethod
    def from_dict(cls, values: dict, where: str | None = None):
        """The section from a resolved config's dict (a run's config.yaml), its types checked."""
        where = where or cls.__name__
        hints = typing.get_type_hints(cls)
        names = [f.name for f in dataclasses.fields(cls)]
        missing = [n for n in names if n not in values and n not in cls.LEGACY]
        unknown = [k for k in values if k not in names]
        if missing or unknown:
            raise ConfigError(f"{where}: missing keys {missing}, unknown keys {unknown}; expected {names}")
        values = {**cls.LEGACY, **values}
        examples = {f.name: f.default for f in dataclasses.fields(cls)}
        return cls(**{n: checked(examples[n], values[n], f"{where}.{n}", hints[n]) for n in names})


def _type_name(kind) -> str:
    names = [t.__name__ if t is not type(None) else "null" for t in (typing.get_args(kind) or (kind,))]
    return " or ".join(names)


def checked(example, new, where: str, kind):
    """``new`` if it is a value of the declared type ``kind`` (an int is fine for a float)."""
    allowed = typing.get_args(kind) or (kind,)
    if new is None and type(None) in allowed:
        return None
    if bool in allowed:
        ok = isinstance(new, bool)
    elif float in allowed:
        ok = isinstance(new, (int, float)) and not isinstance(new, bool)
        new = float(new) if ok else new
    elif int in allowed:
        ok = isinstance(new, int) and not isinstance(new, bool)
    else:
        ok = isinstance(new, str)
    if not ok:
        raise ConfigError(f"{where}: expected a value like {example!r} ({_type_name(kind)}), got {new!r}")
    return new


# --------------------------------------------------------------------------- the defaults


@dataclass(frozen=True)
class PPOConfig(Section):
    """PPO from pixels; "paper" marks the SIPP paper's values for the Animal-AI tasks
    ("Match or Replay", Chaudhary, Behera, Mondal; listed in ARENAS.md)."""

    # runs from before ppo.memory were feed-forward; from before ppo.dual_clip, single-clipped
    LEGACY: ClassVar[dict] = {"memory": "none", "dual_clip": None}

    n_steps: int = 128
    """steps per slot per rollout; batch = n_steps x num_envs (ours: CleanRL's Atari value)"""
    gamma: float = 0.99
    """discount of extrinsic rewards (paper)"""
    gae_lambda: float = 0.95
    """GAE's bias-variance trade-off (paper)"""
    lr: float = 1.0e-4
    """Adam learning rate (paper)"""
    anneal_lr: bool = False
    """decay the learning rate linearly to 0 over total_steps (ours: off, as in the paper)"""
    adam_eps: float = 1.0e-5
    """Adam's epsilon (CleanRL)"""
    epochs: int = 4
    """passes over each rollout (paper)"""
    minibatches: int = 7
    """minibatches per pass (paper)"""
    clip: float = 0.15
    """policy probability-ratio clip (paper)"""
    dual_clip: float | None = None
    """c of dual-clip PPO (Ye et al. 2020, arXiv:1912.09729, eq. 4; DI-engine's ``ppo_dual_clip``): a
    negative-advantage sample's ratio counts at most c, so a sample the policy has made very likely
    stops pushing (its log-ratio is capped at 20 before the exp, so that it cannot overflow); null =
    PPO's single clip. REPLAY's stale Gaussian actions need it (docs/state_based.md)"""
    value_clip: float | None = 0.15
    """how far the extrinsic value may move from its collection-time estimate; null = no clip (paper);
    the intrinsic value loss is never clipped (CleanRL)"""
    vf_coef: float = 0.1
    """weight of the value losses, extrinsic and (with RND) intrinsic (paper)"""
    ent_coef: float = 0.02
    """weight of the entropy bonus (paper)"""
    max_grad_norm: float = 0.5
    """clip the global gradient norm (ours: the baselines/CleanRL value)"""
    norm_adv: bool = True
    """normalise advantages per minibatch (CleanRL)"""
    reward_clip: float | None = None
    """clip extrinsic rewards to [-c, c] for learning only (logged scores stay raw); null = raw (binary tasks)"""
    memory: str = "none"
    """a recurrent core between the CNN and the heads: none, gru or lstm (CleanRL ppo_atari_lstm.py;
    sipp_pomdp.agent.memory); minibatches are then whole env sequences"""


@dataclass(frozen=True)
class ReplayConfig(Section):
    """SIPP's REPLAY strategy (DESIGN.md; sipp_pomdp.agent.replay)."""

    # Runs from before replay.draw used the episode draw, and the buffer that kept the newer of two
    # equal returns; runs that have draw but not ties (commits caf62e5..f8bbfa1) kept the shorter.
    # Runs from before replay.action stored the sampled (unclipped) action.
    # Runs from before replay.seed_episodes started with an empty buffer.
    LEGACY: ClassVar[dict] = {"draw": "episode", "ties": "newest", "action": "sampled", "seed_episodes": None}

    @classmethod
    def from_dict(cls, values: dict, where: str | None = None):
        if "draw" in values and "ties" not in values:
            values = {**values, "ties": "shortest"}
        return super().from_dict(values, where)

    enabled: bool = False
    """keep the best episodes and replay them; off = plain PPO, no imitation buffer"""
    buffer_size: int = 10
    """L: episodes kept, "the top L number of rewarding trajectories seen so far" (paper, Section 4.2)"""
    prob: float = 0.3
    """epsilon: at each of a slot's episode boundaries, the chance that it replays a stored episode
    instead of going on live (paper, Section 5.1)"""
    draw: str = "episode"
    """episode, the only draw: a replay is one whole stored episode, drawn at an episode boundary (paper,
    Section 4.2 and Algorithm 2; PPO+D). 'segment' (a per-rollout draw that cut replays at n_steps) is gone"""
    ties: str = "newest"
    """among equal returns: newest replaces the oldest, the paper's FIFO (Section 4.2); shortest keeps the
    shorter episode (ablation: the buffer then freezes on the shortest successes)"""
    threshold: float = 0.0
    """an episode must have a return above this to be stored (paper)"""
    logp: str = "current"
    """log-probabilities of replayed actions: current (network, SIPP) or zero (PPO+D's p=1)"""
    action: str = "sampled"
    """the action a stored episode keeps for a continuous policy: sampled (the unclipped Gaussian sample
    the rollout scores, SB3's) or env (the one the env executed, clipped to the bounds; the replay then
    steps the same and its log-probability is of what was done). The same for a discrete policy"""
    seed_episodes: str | None = None
    """a file of recorded episodes (``sipp-pomdp demos``: a scripted controller's successes) put in the
    buffer when training starts, ranked by return like any live episode, as PPO+D seeds its buffer with
    demonstrations (sipp_pomdp.run.demos); null = the buffer starts empty (the paper)"""


@dataclass(frozen=True)
class RNDConfig(Section):
    """Random Network Distillation (Burda et al. 2018; sipp_pomdp.agent.rnd)."""

    enabled: bool = False
    """an intrinsic reward from the predictor's error on the last frame; off = none"""
    gamma_int: float = 0.99
    """discount of the non-episodic intrinsic return (Burda et al.)"""
    ext_coef: float = 2.0
    """weight of extrinsic advantages (Burda et al.)"""
    int_coef: float = 1.0
    """weight of intrinsic advantages (Burda et al.)"""
    update_proportion: float = 0.25
    """fraction of each minibatch that trains the predictor: 32 / num_envs, at most 1 (Burda et al., 32 envs)"""
    init_steps: int = 6400
    """random-action steps per slot to initialise the obs statistics (CleanRL: 50 x 128)"""
    feature_dim: int = 512
    """size of the target's and predictor's output (Burda et al.)"""


@dataclass(frozen=True)
class SILConfig(Section):
    """Self-Imitation Learning's PPO variant (Oh et al. 2018; sipp_pomdp.agent.sil), with the values of
    the authors' code, junhyukoh/self-imitation-learning at e9676f9: ``self_imitation.py`` (baselines/common),
    ``ppo2_sil.py`` and ``run_mujoco_sil.py`` (baselines/ppo2); ``file:line`` below is there.

    Taken from the PPO it rides on, as ``ppo2_sil.py`` wires it: the discount of R (``gamma``, 0.99 in
    ppo2_sil.py:15), the entropy weight (``ent_coef``, passed as ``w_entropy`` at ppo2_sil.py:76; 0.0 in
    run_mujoco_sil.py:34, so their MuJoCo runs had SIL's entropy term off; here the PPO's 0.02 keeps it on),
    the optimiser and its learning rate (the PPO's Adam, ppo2_sil.py:81). The gradient-norm clip is the
    PPO's ``ppo.max_grad_norm`` (0.5); theirs is ``build_train_op``'s own default, 0.5
    (self_imitation.py:340), which ppo2_sil.py:81 leaves as it is and which equals their PPO's 0.5, so the
    two agree until ``ppo.max_grad_norm`` is changed. R is computed from the rewards PPO learns from
    (``ppo.reward_clip``), as the authors pass their PPO's reward scaling (``fn_reward=env.process_reward``)."""

    enabled: bool = False
    """keep the steps of rewarded episodes and imitate those that beat the value; off = no SIL buffer"""
    buffer_steps: int = 50000
    """steps kept, whole oldest episodes evicted first (ppo2_sil.py:77 max_steps=50000; the A2C default is
    1e5, self_imitation.py:187); stored as single uint8 frames: 50,000 x 84 x 84 x 3 = 1.06 GB full"""
    updates: int = 10
    """SIL minibatch updates after each PPO update (run_mujoco_sil.py:50 --sil-update 10; ppo2_sil.py:175)"""
    batch_size: int = 512
    """steps per SIL minibatch, at most the steps stored (self_imitation.py:185, 305)"""
    min_steps: int = 100
    """SIL updates start once more than this many steps are stored (self_imitation.py:304 ``> 100``)"""
    alpha: float = 0.6
    """priority exponent: a step is sampled in proportion to clip(R - V, 0, clip)^alpha (run_mujoco_sil.py:52)"""
    beta: float = 0.1
    """importance-weight exponent, weights (N P(i))^-beta over their maximum (run_mujoco_sil.py:53;
    self_imitation.py:142-151)"""
    clip: float = 1.0
    """R - V is clipped to [0, clip] in the policy weight, the value gradient and the priority
    (self_imitation.py:186, 324, 335)"""
    value_coef: float = 0.01
    """weight of the value loss (run_mujoco_sil.py:51 --sil-value 0.01); the code adds it as
    0.5 x value_coef x the loss (self_imitation.py:337), a factor 0.5 the paper's Eq. 3 does not have"""
    max_nlogp: float = 100.0
    """cap on -log pi(a|s) in the policy loss's value (ppo2_sil.py:77 max_nlogp=100; the A2C default is 5,
    self_imitation.py:188)"""
    min_batch: int = 64
    """the losses are sums over the minibatch divided by max(valid samples, min_batch), a valid sample
    being one with R > V (self_imitation.py:188, 314)"""
    loss_coef: float = 0.1
    """the SIL loss's weight, before the gradient clip (ppo2_sil.py:80 set_loss_weight(0.1);
    self_imitation.py:342)"""
    reward_threshold: float = 0.0
    """a finished episode is stored when one of its raw rewards exceeds this (self_imitation.py:269
    ``if r > 0``); on the binary tasks that is a success"""


@dataclass(frozen=True)
class MatchConfig(Section):
    """SIPP's MATCH ("Match or Replay", Section 4.1, Algorithm 1; DESIGN.md; sipp_pomdp.agent.match):
    the best live episode so far, the optimal transport of each rollout's states to its states, and
    epochs whose minibatches are drawn by closeness to it. "paper" marks the paper's words; "ours"
    a choice where the paper is silent (named here, so that it can be ablated)."""

    enabled: bool = False
    """keep the highest-return episode and draw some epochs' minibatches by closeness to it; off = PPO"""
    prob: float = 0.2
    """xi, the Imitation-Exploration Trade-off coefficient: each epoch's chance of the prioritised draw
    (paper, Sections 5.1 and 5.5: 0.1-0.3 best in Figure 5; the value behind Figure 7 is not stated)"""
    embedding: str = "raw"
    """what the transport compares: raw, the observation vectors themselves (paper: "state")"""
    cost: str = "cosine"
    """the ground cost: cosine, 1 - cos(s, s') (paper, Section 4.1)"""
    weighting: str = "softmax"
    """the map from scores to draw probabilities (ours: the paper gives none): softmax, p proportional to
    exp(T d(s) / temperature), T d(s) being minus the mean cost of s's transport (in [-2, 0]); or rank,
    p proportional to 1 / rank (rank 1 = closest), as Schaul et al.'s rank-based PER"""
    temperature: float = 0.1
    """the softmax's temperature over T d(s) (ours); smaller draws the closest states more"""
    sinkhorn_reg: float = 0.05
    """Sinkhorn's entropic regulariser on costs in [0, 2] (ours: the paper names Cuturi 2013 but no value)"""
    sinkhorn_stop: float = 1.0e-4
    """Sinkhorn stops when the marginal error falls below this (POT's stopThr; ours). On Hopper's
    2048 x 1000 plans 1e-6 took 270 iterations (0.25 s, a quarter of an iteration), 1e-4 110, with the
    scores' ranking the same (Spearman 0.9999, docs/match.md)"""
    sinkhorn_iters: int = 1000
    """Sinkhorn's iteration cap (POT's numItermax default)"""


@dataclass(frozen=True)
class PERConfig(Section):
    """PER-PPO, the paper's prioritised baseline (Section 5.2; sipp_pomdp.agent.match): the same epoch
    draw as MATCH, with priorities from each step's TD error at collection (Schaul et al. 2016)."""

    enabled: bool = False
    """draw some epochs' minibatches in proportion to |delta|^alpha; off = PPO"""
    prob: float = 0.2
    """xi: each epoch's chance of the prioritised draw, as MATCH's (paper: "mixed with uniform draws")"""
    alpha: float = 0.6
    """priority exponent (Schaul et al. 2016, proportional variant)"""
    epsilon: float = 1.0e-6
    """added to |delta| so that no step has priority 0 (Schaul et al.'s small constant)"""


AGENT_SECTIONS = {"ppo": PPOConfig, "replay": ReplayConfig, "rnd": RNDConfig, "sil": SILConfig,
                  "match": MatchConfig, "per": PERConfig}
#: sections a config written before they existed lacks: such a run trained without them (off, at the
#: defaults), and reads so (``with_legacy_sections``)
LEGACY_SECTIONS = ("sil", "match", "per")


def with_legacy_sections(agent: dict) -> dict:
    """A resolved ``agent`` dict with every section of LEGACY_SECTIONS it lacks added, at its defaults
    (off): a run directory from before SIL existed trained without it."""
    missing = {s: dataclasses.asdict(AGENT_SECTIONS[s]()) for s in LEGACY_SECTIONS if s not in agent}
    return {**agent, **missing} if missing else agent


@dataclass(frozen=True)
class AgentConfig:
    """A resolved config's ``agent`` section, typed: what PPO reads."""

    ppo: PPOConfig
    replay: ReplayConfig
    rnd: RNDConfig
    sil: SILConfig
    match: MatchConfig
    per: PERConfig
    name: str = ""

    @classmethod
    def from_dict(cls, agent: dict) -> AgentConfig:
        """The typed sections of a resolved config's ``agent`` dict (a run's config.yaml; one from
        before a LEGACY_SECTIONS section existed reads it as off)."""
        agent = with_legacy_sections(agent)
        sections = {s: section.from_dict(agent[s], s) for s, section in AGENT_SECTIONS.items()}
        return cls(**sections, name=agent.get("name", ""))


def validate_agent(agent: dict, num_envs: int) -> None:
    """Refuse agent values that cannot train (``agent``: a resolved config's section; ``num_envs``
    sets the batch, n_steps x num_envs, that the minibatches split)."""
    ppo = agent["ppo"]
    positive = {"ppo.n_steps": ppo["n_steps"], "ppo.epochs": ppo["epochs"], "ppo.minibatches": ppo["minibatches"],
                "ppo.lr": ppo["lr"]}
    for key, value in positive.items():
        if not value > 0:
            raise ConfigError(f"{key} must be positive, got {value}")
    if ppo["minibatches"] > ppo["n_steps"] * num_envs:
        raise ConfigError(f"ppo.minibatches={ppo['minibatches']} exceeds the batch of "
                          f"n_steps x num_envs = {ppo['n_steps'] * num_envs} samples")
    replay = agent["replay"]
    if not 0.0 <= replay["prob"] < 1.0:
        raise ConfigError(f"replay.prob must be in [0, 1), got {replay['prob']}: it is the chance that a slot "
                          "replays a stored episode at its episode boundaries, and replayed steps are not live "
                          "steps, so at 1 no slot acts live once the buffer holds an episode and total_steps is "
                          "never reached")
    draw = replay.get("draw", "episode")  # a run from before replay.draw used the episode draw
    if draw == "segment":
        raise ConfigError(f"replay.draw 'segment' was removed: it cut every replay at n_steps, so a success longer "
                          f"than a rollout was never replayed with its reward; commit {LAST_SEGMENT_COMMIT} is the "
                          "last that can resume such a run")
    if draw != "episode":
        raise ConfigError(f"replay.draw must be 'episode', got {draw!r}")
    if replay.get("ties", "newest") not in TIES:
        raise ConfigError(f"replay.ties must be one of {', '.join(TIES)}, got {replay['ties']!r}")
    if ppo.get("memory", "none") not in ("none", "gru", "lstm"):
        raise ConfigError(f"ppo.memory must be none, gru or lstm, got {ppo['memory']!r}")
    if replay["logp"] not in ("current", "zero"):
        raise ConfigError(f"replay.logp must be 'current' or 'zero', got {replay['logp']!r}")
    if replay.get("action", "sampled") not in ("sampled", "env"):
        raise ConfigError(f"replay.action must be 'sampled' or 'env', got {replay['action']!r}")
    if replay.get("seed_episodes") and not replay["enabled"]:
        raise ConfigError("replay.seed_episodes needs replay.enabled: true (the episodes seed REPLAY's buffer)")
    if ppo.get("dual_clip") is not None and not ppo["dual_clip"] > 1.0:
        raise ConfigError(f"ppo.dual_clip must be above 1 (Ye et al. use 3) or null, got {ppo['dual_clip']}")
    if replay["buffer_size"] < 1:
        raise ConfigError(f"replay.buffer_size must be >= 1, got {replay['buffer_size']}")
    if not 0.0 < agent["rnd"]["update_proportion"] <= 1.0:
        raise ConfigError("rnd.update_proportion must be in (0, 1]")
    agent = with_legacy_sections(agent)  # a config from before sil, match or per reads them as off
    match, per = agent["match"], agent["per"]
    for name, section in (("match", match), ("per", per)):
        if not 0.0 <= section["prob"] <= 1.0:
            raise ConfigError(f"{name}.prob must be in [0, 1] (each epoch's chance of the prioritised draw), "
                              f"got {section['prob']}")
    if match["enabled"] and per["enabled"]:
        raise ConfigError("match.enabled and per.enabled: one priority source draws the epochs, not two")
    choices = {"embedding": ("raw",), "cost": ("cosine",), "weighting": ("softmax", "rank")}
    for key, allowed in choices.items():
        if match[key] not in allowed:
            raise ConfigError(f"match.{key} must be one of {', '.join(allowed)}, got {match[key]!r}")
    for key in ("temperature", "sinkhorn_reg", "sinkhorn_stop", "sinkhorn_iters"):
        if not match[key] > 0:
            raise ConfigError(f"match.{key} must be positive, got {match[key]}")
    if not per["alpha"] >= 0 or not per["epsilon"] > 0:
        raise ConfigError(f"per.alpha must be >= 0 and per.epsilon > 0, got {per['alpha']} and {per['epsilon']}")
    if (match["enabled"] or per["enabled"]) and ppo.get("memory", "none") != "none":
        raise ConfigError("match/per draw single steps by priority; a recurrent core trains on whole sequences "
                          "(ppo.memory=none)")
    sil = agent["sil"]
    for key in ("buffer_steps", "batch_size", "min_batch"):
        if sil[key] < 1:
            raise ConfigError(f"sil.{key} must be >= 1, got {sil[key]}")
    for key in ("updates", "min_steps"):
        if sil[key] < 0:
            raise ConfigError(f"sil.{key} must be >= 0, got {sil[key]}")
    for key in ("alpha", "clip", "max_nlogp"):  # alpha > 0: the authors assert it (self_imitation.py:85)
        if not sil[key] > 0:
            raise ConfigError(f"sil.{key} must be positive, got {sil[key]}")
    if sil["beta"] < 0:
        raise ConfigError(f"sil.beta must be >= 0, got {sil['beta']}")
    if sil["enabled"] and ppo.get("memory", "none") != "none":
        # SIL's minibatches are single steps drawn by priority from many episodes: a recurrent core
        # would need each step's hidden state, which the SIL buffer does not keep
        raise ConfigError(f"sil.enabled with ppo.memory={ppo['memory']} is not supported: SIL-PPO samples single "
                          "steps, and a recurrent core needs their hidden states; use ppo.memory=none")
