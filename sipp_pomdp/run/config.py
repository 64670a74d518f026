"""Agent presets (``agents/*.yaml``) -> one fully resolved run config.

The run's own settings live here, once, with their comments: the arena env's
(``EnvConfig``), the training loop's (``TrainConfig``) and the budget
(``Preset``); the agent's sections (ppo, replay, rnd, sil) are
sipp_pomdp.agent.config's. A preset states only what differs, over its
``base:`` preset or else these defaults, in the manner of rl-baselines3-zoo.
Resolution, in order: the defaults, the preset's ``base:`` chain (the
furthest base first), the preset, the chain's ``overrides`` for this
task/game/arena, the command line's --seed/--steps/--num-envs, then each
``--set a.b=value``. The result is what ``RUN/config.yaml`` holds, every
field spelt out, so a run never depends on the defaults of a later version:

    env:   {kind: arena|atari, name: <task, game or arena path>, ...EnvConfig}
           {kind: gym, name: <Gymnasium id>, kwargs: {...}, frame_stack}
    agent: {name: <preset stem>, ppo: PPOConfig, replay: ReplayConfig, rnd: RNDConfig, sil: SILConfig,
            match: MatchConfig, per: PERConfig}
    seed, total_steps, num_envs, train: TrainConfig

The learner reads its section typed: ``AgentConfig.from_dict(config["agent"])``.
"""

from __future__ import annotations

import copy
import dataclasses
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import ClassVar

import yaml

from sipp_pomdp.agent.config import (AGENT_SECTIONS, ConfigError, MatchConfig, PERConfig, PPOConfig, ReplayConfig,
                                     RNDConfig, Section, SILConfig, checked, validate_agent, with_legacy_sections)
from sipp_pomdp.data import data_dir

PRESET_KEYS = ("base", "total_steps", "num_envs", "env", "ppo", "replay", "rnd", "sil", "match", "per", "train",
               "overrides")
ENV_KINDS = ("arena", "atari", "gym")  # gym: any Gymnasium pixel env (sipp_pomdp.gym_pixels)


# --------------------------------------------------------------------------- the defaults


@dataclass(frozen=True)
class EnvConfig(Section):
    """Arena env settings (an Atari game uses the fixed Machado et al. protocol instead)."""

    decision_period: int = 3
    """physics frames (0.02 s) per Animal-AI step (Animal-AI's default)"""
    frame_skip: int = 2
    """Animal-AI steps per agent step (paper): 6 frames = 0.12 s"""
    max_steps: int | None = 1000
    """agent steps before an episode is cut (paper); null = the arena's own limit"""
    reward: str = "binary"
    """binary: 1 for reaching the goal, else 0 (paper); animalai: Animal-AI's own rewards"""
    quality: str = "fast"
    """renderer settings: fast for training, high for figures"""
    frame_stack: int = 4
    """frames per observation (paper)"""


@dataclass(frozen=True)
class TrainConfig(Section):
    """How the training loop runs: logging, checkpoints, threads, precision."""

    LEGACY: ClassVar[dict] = {"precision": "fp32"}  # runs from before train.precision trained in fp32

    log_every: int = 1
    """iterations (rollout + update) per metrics.csv row"""
    checkpoint_every: int = 100000
    """live steps between checkpoints (a killed run resumes from the last one)"""
    torch_threads: int = 0
    """torch threads for the update; 0 = the cores this process may use (pin with taskset)"""
    precision: str = "auto"
    """fp32 | bf16 | auto: bf16 autocast of the CNN trunks where the CPU has AMX-BF16/AVX512-BF16, or on a CUDA device with native bf16"""


@dataclass(frozen=True)
class Preset:
    """What a preset resolves to: these defaults, where neither it nor its bases say otherwise."""

    total_steps: int = 2000000
    """live env steps to train for: the budget and every curve's x-axis (paper: 1-2M)"""
    num_envs: int = 8
    """env slots collected side by side (ours: one per ~50 steps/s of CPU rendering)"""
    env: EnvConfig | None = field(default_factory=EnvConfig)
    """arena env settings; null (the Atari presets) = none: an Atari game's protocol is fixed
    (sipp_pomdp.atari.AtariProtocol), and an arena then takes the env's own defaults"""
    ppo: PPOConfig = field(default_factory=PPOConfig)
    """PPO's hyperparameters"""
    replay: ReplayConfig = field(default_factory=ReplayConfig)
    """SIPP's REPLAY"""
    rnd: RNDConfig = field(default_factory=RNDConfig)
    """Random Network Distillation"""
    sil: SILConfig = field(default_factory=SILConfig)
    """Self-Imitation Learning's PPO variant"""
    match: MatchConfig = field(default_factory=MatchConfig)
    """SIPP's MATCH"""
    per: PERConfig = field(default_factory=PERConfig)
    """PER-PPO: epochs drawn by TD-error priority"""
    train: TrainConfig = field(default_factory=TrainConfig)
    """the training loop's settings"""


SECTIONS = {"env": EnvConfig, **AGENT_SECTIONS, "train": TrainConfig}


def defaults() -> dict:
    """Every field of a preset at its default, as the nested dict a preset file spells."""
    return dataclasses.asdict(Preset())


def _type_of(path: list[str]):
    """The declared type of the field at ``path``, in a preset ('ppo.lr') or a resolved config ('agent.ppo.lr')."""
    *sections, key = [p for p in path if p != "agent"]
    owner = SECTIONS[sections[-1]] if sections else Preset
    hints = {**typing.get_type_hints(owner), **({} if sections else {"seed": int})}
    return hints[key]


# --------------------------------------------------------------------------- presets


def presets_dir() -> Path:
    """The folder of shipped presets, from a wheel or an editable checkout."""
    return data_dir("agents")


def available_presets() -> list[str]:
    return sorted(p.stem for p in presets_dir().glob("*.yaml"))


def find_preset(name_or_path: str) -> Path:
    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml") or path.parent != Path("."):
        if not path.is_file():
            raise ConfigError(f"agent preset file {name_or_path} does not exist")
        return path
    path = presets_dir() / f"{name_or_path}.yaml"
    if not path.is_file():
        raise ConfigError(f"no agent preset named {name_or_path!r}; available: {', '.join(available_presets())}")
    return path


def _read_preset(path: Path) -> dict:
    with open(path) as f:
        preset = yaml.safe_load(f)
    if preset is None:
        preset = {}
    if not isinstance(preset, dict):
        raise ConfigError(f"{path}: an agent preset must be a mapping of {', '.join(PRESET_KEYS)}")
    unknown = [k for k in preset if k not in PRESET_KEYS]
    if unknown:
        raise ConfigError(f"{path}: unknown keys {unknown}; expected {list(PRESET_KEYS)}")
    return preset


def _chain(path: Path) -> list[tuple[Path, dict]]:
    """The preset at ``path`` and its ``base:`` presets, the furthest base first.

    A base is a shipped preset's name or a preset file (relative to the file naming it)."""
    chain: list[tuple[Path, dict]] = []
    while True:
        if any(path.resolve() == seen.resolve() for seen, _ in chain):
            names = " -> ".join(p.stem for p, _ in chain) + f" -> {path.stem}"
            raise ConfigError(f"{chain[-1][0]}: base: {path.stem} makes a cycle ({names})")
        preset = _read_preset(path)
        chain.append((path, preset))
        base = preset.get("base")
        if base is None:
            return chain[::-1]
        if not isinstance(base, str):
            raise ConfigError(f"{path}: base: expected the name or file of a preset, got {base!r}")
        relative = base.endswith((".yaml", ".yml")) and not Path(base).is_absolute()
        try:
            path = find_preset(str(path.parent / base) if relative else base)
        except ConfigError as exc:
            raise ConfigError(f"{path}: base: {exc}") from None


def load_preset(name_or_path: str) -> tuple[str, dict]:
    """-> (preset name = file stem, the preset over its bases and the defaults: every field, and
    ``overrides`` merged through the chain)."""
    path = find_preset(name_or_path)
    preset, overrides = defaults(), {}
    for file, data in _chain(path):
        data = copy.deepcopy(data)
        data.pop("base", None)
        changes = data.pop("overrides", None) or {}
        if not isinstance(changes, dict) or not all(isinstance(c, dict) for c in changes.values()):
            raise ConfigError(f"{file}: overrides: expected a mapping of task, game or arena-file stem "
                              f"to the changes for it, got {changes!r}")
        for key, change in changes.items():
            _deep_update(overrides.setdefault(key, {}), change)
        _merge(preset, data, str(file), [])
    preset["overrides"] = overrides
    return path.stem, preset


def _deep_update(base: dict, changes: dict) -> None:
    """Merge an override over the same key's override of a base preset (checked when applied)."""
    for key, value in changes.items():
        if isinstance(value, dict) and isinstance(base.get(key), dict):
            _deep_update(base[key], value)
        else:
            base[key] = value


def _merge(base: dict, changes: dict, where: str, path: list[str]) -> None:
    """Deep-merge ``changes`` into ``base``; every key must already exist in base."""
    if not isinstance(changes, dict):
        raise ConfigError(f"{where}: expected a mapping, got {changes!r}")
    for key, value in changes.items():
        if key not in base:
            raise ConfigError(f"{where}: unknown key {key!r}; known: {', '.join(map(str, base))}")
        if not path and key in SECTIONS:
            if value is None and type(None) in typing.get_args(_type_of([key])):
                base[key] = None  # a section a preset does without (env of the Atari presets)
                continue
            if base[key] is None:
                base[key] = dataclasses.asdict(SECTIONS[key]())
            _merge(base[key], value, f"{where}.{key}", path + [key])
        else:
            base[key] = checked(base[key], value, f"{where}.{key}", _type_of(path + [key]))


def key_path(key: str) -> list[str]:
    """'ppo.lr' -> ['agent', 'ppo', 'lr']: a config key as --set spells it, an agent section's
    'agent.' left out, to its place in a resolved config ([] for an empty key)."""
    path = [p for p in key.strip().split(".") if p]
    return ["agent"] + path if path and path[0] in AGENT_SECTIONS else path


def parse_set(item: str) -> tuple[list[str], object]:
    """'ppo.lr=3e-4' -> (['agent', 'ppo', 'lr'], 0.0003); the value is read as YAML."""
    if "=" not in item:
        raise ConfigError(f"--set expects KEY=VALUE such as ppo.lr=3e-4, got {item!r}")
    key, raw = item.split("=", 1)
    path = key_path(key)
    if not path:
        raise ConfigError(f"--set {item!r}: empty key")
    try:
        value = yaml.safe_load(raw)
    except yaml.YAMLError as exc:
        raise ConfigError(f"--set {item!r}: value is not valid YAML: {exc}") from None
    if isinstance(value, str):  # YAML reads 3e-4 as a string; numbers are meant
        try:
            value = float(value)
        except ValueError:
            pass
    return path, value


def apply_set(config: dict, item: str) -> None:
    path, value = parse_set(item)
    if path[:2] == ["agent", "name"] or path[:2] == ["env", "kind"] or path[:2] == ["env", "name"]:
        raise ConfigError(f"--set {item!r}: choose the agent with --agent and the env with --task/--arena/--atari")
    node = config
    for depth, key in enumerate(path[:-1]):
        if not isinstance(node.get(key), dict):
            raise ConfigError(f"--set {item!r}: {'.'.join(path[:depth + 1])} is not a section of the config")
        node = node[key]
    if path[-1] not in node:
        raise ConfigError(f"--set {item!r}: unknown key; {'.'.join(path[:-1]) or 'the config'} has "
                          f"{', '.join(map(str, node))}")
    if isinstance(node[path[-1]], dict):
        raise ConfigError(f"--set {item!r}: {'.'.join(path)} is a section; set one of its fields")
    node[path[-1]] = checked(node[path[-1]], value, "--set " + ".".join(path), _type_of(path))


def override_key(env_kind: str, env_name: str) -> str:
    """The name a preset's ``overrides`` are keyed by: a task, a game or an arena file's stem."""
    return Path(env_name).stem if env_kind == "arena" and env_name.endswith((".yaml", ".yml")) else env_name


def resolve_config(agent: str, env_kind: str, env_name: str, seed: int, total_steps: int | None = None,
                   num_envs: int | None = None, sets: list[str] | tuple[str, ...] = (),
                   gym_kwargs: dict | None = None) -> dict:
    """A run's whole config: the preset over the defaults, its task override, the command line's
    values, then ``sets``. ``gym_kwargs`` (kind gym only) go to ``gymnasium.make``."""
    if env_kind not in ENV_KINDS:
        raise ConfigError(f"env kind must be one of {ENV_KINDS}, got {env_kind!r}")
    name, preset = load_preset(agent)
    overrides = preset.pop("overrides")
    key = override_key(env_kind, env_name)
    if key in overrides:
        _merge(preset, overrides[key], f"{name}.overrides.{key}", [])
    env = {"kind": env_kind, "name": env_name}
    if env_kind == "arena" and preset["env"] is not None:
        env.update(preset["env"])
    if env_kind == "gym":
        if gym_kwargs is not None and not isinstance(gym_kwargs, dict):
            raise ConfigError(f"--gym-kwargs: expected a mapping such as '{{\"size\": 9}}', got {gym_kwargs!r}")
        env.update(kwargs=dict(gym_kwargs or {}),
                   frame_stack=(preset["env"] or {}).get("frame_stack") or EnvConfig().frame_stack)
    elif gym_kwargs:
        raise ConfigError("--gym-kwargs is for --gym envs only")
    config = {
        "env": env,
        "agent": {"name": name, **{s: preset[s] for s in AGENT_SECTIONS}},
        "seed": int(seed),
        "total_steps": int(preset["total_steps"] if total_steps is None else total_steps),
        "num_envs": int(preset["num_envs"] if num_envs is None else num_envs),
        "train": preset["train"],
    }
    for item in sets:
        apply_set(config, item)
    validate(config)
    return config


def validate(config: dict) -> None:
    """Refuse values that cannot train, before any env is built."""
    positive = {"total_steps": config["total_steps"], "num_envs": config["num_envs"],
                "train.log_every": config["train"]["log_every"],
                "train.checkpoint_every": config["train"]["checkpoint_every"]}
    for key, value in positive.items():
        if not value > 0:
            raise ConfigError(f"{key} must be positive, got {value}")
    validate_agent(config["agent"], config["num_envs"])
    precision = config["train"].get("precision", "fp32")
    if precision not in ("auto", "fp32", "bf16"):
        raise ConfigError(f"train.precision must be auto, fp32 or bf16, got {precision!r}")
    if config["seed"] < 0:
        raise ConfigError(f"seed must be >= 0, got {config['seed']}")
    _validate_env(config["env"])


def _whole(value, low: int) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= low


def _validate_env(env: dict) -> None:
    """Every env.* field, so a bad one fails here and not inside an env worker."""
    if env["kind"] != "arena":
        return
    # the values sipp_pomdp.arena.env.ArenaEnv takes (not imported here: it loads MuJoCo)
    checks = {
        "frame_skip": (lambda v: _whole(v, 1), "a whole number >= 1 (physics frames per agent step)"),
        "max_steps": (lambda v: v is None or _whole(v, 1), "a whole number >= 1, or null for the arena's own limit"),
        "frame_stack": (lambda v: _whole(v, 1), "a whole number >= 1 (frames per observation)"),
        "reward": (lambda v: v in ("binary", "animalai"), "'binary' or 'animalai'"),
        "quality": (lambda v: v in ("fast", "high"), "'fast' or 'high'"),
    }
    for key, (ok, expected) in checks.items():
        if key in env and not ok(env[key]):
            raise ConfigError(f"env.{key} must be {expected}, got {env[key]!r}")


def upgraded(config: dict) -> dict:
    """A run's stored config with the agent sections it predates added as that run trained: off
    (sipp_pomdp.agent.config.LEGACY_SECTIONS), so that it resumes and compares like a new one."""
    if not isinstance(config, dict) or not isinstance(config.get("agent"), dict):
        return config  # not a run config: the reader's own checks say why
    agent = with_legacy_sections(config["agent"])
    return config if agent is config["agent"] else {**config, "agent": agent}


def config_diff(a: dict, b: dict, prefix: str = "") -> list[str]:
    """Human-readable differences between two configs ('key: a -> b')."""
    out = []
    for key in sorted(set(a) | set(b), key=str):
        where = f"{prefix}{key}"
        if isinstance(a.get(key), dict) and isinstance(b.get(key), dict):
            out += config_diff(a[key], b[key], where + ".")
        elif a.get(key, "<missing>") != b.get(key, "<missing>"):
            out.append(f"{where}: {a.get(key, '<missing>')!r} -> {b.get(key, '<missing>')!r}")
    return out


def dump(config: dict) -> str:
    return yaml.safe_dump(config, sort_keys=False, default_flow_style=False)


def with_precision(config: dict, device: str) -> tuple[dict, str]:
    """The config with ``train.precision`` decided for ``device`` (``auto`` -> fp32 or bf16), and why.

    A run records the precision it trains in, never ``auto``: the same run
    directory then trains the same way on any machine. A config from before
    ``train.precision`` existed trained in fp32 and keeps doing so."""
    from sipp_pomdp.agent.precision import resolve  # here: precision imports torch; --help imports this module

    precision, why = resolve(config["train"].get("precision", "fp32"), device)
    return {**config, "train": {**config["train"], "precision": precision}}, why
