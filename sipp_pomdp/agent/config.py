"""The agent's hyperparameters, typed: what PPO reads.

Every default of the ``ppo``, ``replay`` and ``rnd`` sections lives here,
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

    LEGACY: ClassVar[dict] = {"memory": "none"}  # runs from before ppo.memory were feed-forward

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
    LEGACY: ClassVar[dict] = {"draw": "episode", "ties": "newest"}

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


AGENT_SECTIONS = {"ppo": PPOConfig, "replay": ReplayConfig, "rnd": RNDConfig}


@dataclass(frozen=True)
class AgentConfig:
    """A resolved config's ``agent`` section, typed: what PPO reads."""

    ppo: PPOConfig
    replay: ReplayConfig
    rnd: RNDConfig
    name: str = ""

    @classmethod
    def from_dict(cls, agent: dict) -> AgentConfig:
        """The typed sections of a resolved config's ``agent`` dict (a run's config.yaml)."""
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
    if replay["buffer_size"] < 1:
        raise ConfigError(f"replay.buffer_size must be >= 1, got {replay['buffer_size']}")
    if not 0.0 < agent["rnd"]["update_proportion"] <= 1.0:
        raise ConfigError("rnd.update_proportion must be in (0, 1]")
