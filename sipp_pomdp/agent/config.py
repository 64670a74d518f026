"""Agent presets (``agents/*.yaml``) -> one fully resolved run config.

A preset is data: every hyperparameter once, with a comment. Resolution, in
order: the preset, its ``overrides`` for this task/game/arena, the command
line's --seed/--steps/--num-envs, then each ``--set a.b=value``. The result
is what ``RUN/config.yaml`` holds:

    env:   {kind: arena|atari, name: <task, game or arena path>, ...env settings}
    agent: {name: <preset stem>, ppo: {...}, replay: {...}, rnd: {...}}
    seed, total_steps, num_envs, train: {...}
"""

from __future__ import annotations

import copy
from pathlib import Path

import yaml

from sipp_pomdp.data import data_dir

AGENT_SECTIONS = ("ppo", "replay", "rnd")
PRESET_KEYS = ("total_steps", "num_envs", "env", "ppo", "replay", "rnd", "train", "overrides")
ENV_KINDS = ("arena", "atari")


class ConfigError(ValueError):
    """A preset, override or --set that cannot be used; the message says why."""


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


def load_preset(name_or_path: str) -> tuple[str, dict]:
    """-> (preset name = file stem, its contents), checked for its top-level keys."""
    path = find_preset(name_or_path)
    with open(path) as f:
        preset = yaml.safe_load(f)
    if not isinstance(preset, dict):
        raise ConfigError(f"{path}: an agent preset must be a mapping of {', '.join(PRESET_KEYS)}")
    missing = [k for k in PRESET_KEYS if k not in preset and k != "overrides"]
    unknown = [k for k in preset if k not in PRESET_KEYS]
    if missing or unknown:
        raise ConfigError(f"{path}: missing keys {missing}, unknown keys {unknown}; expected {list(PRESET_KEYS)}")
    return path.stem, preset


def _merge(base: dict, changes: dict, where: str) -> None:
    """Deep-merge ``changes`` into ``base``; every key must already exist in base."""
    for key, value in changes.items():
        if key not in base:
            raise ConfigError(f"{where}: unknown key {key!r}; known: {', '.join(map(str, base))}")
        if isinstance(base[key], dict):
            if not isinstance(value, dict):
                raise ConfigError(f"{where}.{key}: expected a mapping, got {value!r}")
            _merge(base[key], value, f"{where}.{key}")
        else:
            base[key] = _checked(base[key], value, f"{where}.{key}")


def _checked(old, new, where: str):
    """``new`` if it has the type of ``old`` (an int is fine for a float; anything replaces null)."""
    if old is None or new is None:
        return new
    if isinstance(old, bool) or isinstance(new, bool):
        if isinstance(old, bool) and isinstance(new, bool):
            return new
    elif isinstance(old, float) and isinstance(new, (int, float)):
        return float(new)
    elif isinstance(old, int) and isinstance(new, int):
        return new
    elif isinstance(old, str) and isinstance(new, str):
        return new
    raise ConfigError(f"{where}: expected a value like {old!r} ({type(old).__name__}), got {new!r}")


def parse_set(item: str) -> tuple[list[str], object]:
    """'ppo.lr=3e-4' -> (['agent', 'ppo', 'lr'], 0.0003); the value is read as YAML."""
    if "=" not in item:
        raise ConfigError(f"--set expects KEY=VALUE such as ppo.lr=3e-4, got {item!r}")
    key, raw = item.split("=", 1)
    path = [p for p in key.strip().split(".") if p]
    if not path:
        raise ConfigError(f"--set {item!r}: empty key")
    if path[0] in AGENT_SECTIONS:
        path = ["agent"] + path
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
    node[path[-1]] = _checked(node[path[-1]], value, "--set " + ".".join(path))


def override_key(env_kind: str, env_name: str) -> str:
    """The name a preset's ``overrides`` are keyed by: a task, a game or an arena file's stem."""
    return Path(env_name).stem if env_kind == "arena" and env_name.endswith((".yaml", ".yml")) else env_name


def resolve_config(agent: str, env_kind: str, env_name: str, seed: int, total_steps: int | None = None,
                   num_envs: int | None = None, sets: list[str] | tuple[str, ...] = ()) -> dict:
    if env_kind not in ENV_KINDS:
        raise ConfigError(f"env kind must be one of {ENV_KINDS}, got {env_kind!r}")
    name, preset = load_preset(agent)
    preset = copy.deepcopy(preset)
    overrides = preset.pop("overrides", None) or {}
    key = override_key(env_kind, env_name)
    if key in overrides:
        _merge(preset, overrides[key], f"{name}.overrides.{key}")
    env = {"kind": env_kind, "name": env_name}
    if env_kind == "arena":
        env.update(preset["env"])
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
    ppo = config["agent"]["ppo"]
    positive = {"total_steps": config["total_steps"], "num_envs": config["num_envs"],
                "ppo.n_steps": ppo["n_steps"], "ppo.epochs": ppo["epochs"], "ppo.minibatches": ppo["minibatches"],
                "ppo.lr": ppo["lr"], "train.log_every": config["train"]["log_every"],
                "train.checkpoint_every": config["train"]["checkpoint_every"]}
    for key, value in positive.items():
        if not value > 0:
            raise ConfigError(f"{key} must be positive, got {value}")
    if ppo["minibatches"] > ppo["n_steps"] * config["num_envs"]:
        raise ConfigError(f"ppo.minibatches={ppo['minibatches']} exceeds the batch of "
                          f"n_steps x num_envs = {ppo['n_steps'] * config['num_envs']} samples")
    replay = config["agent"]["replay"]
    if not 0.0 <= replay["prob"] < 1.0:
        raise ConfigError(f"replay.prob must be in [0, 1), got {replay['prob']}: it is the chance that a slot "
                          "replays (a rollout segment, or an episode with replay.draw=episode), and replayed steps "
                          "are not live steps, so at 1 no slot acts live once the buffer holds an episode and "
                          "total_steps is never reached")
    draw = replay.get("draw", "episode")  # a run from before replay.draw used the episode draw
    if draw not in ("segment", "episode"):
        raise ConfigError(f"replay.draw must be 'segment' or 'episode', got {draw!r}")
    if replay["logp"] not in ("current", "zero"):
        raise ConfigError(f"replay.logp must be 'current' or 'zero', got {replay['logp']!r}")
    if replay["buffer_size"] < 1:
        raise ConfigError(f"replay.buffer_size must be >= 1, got {replay['buffer_size']}")
    if not 0.0 < config["agent"]["rnd"]["update_proportion"] <= 1.0:
        raise ConfigError("rnd.update_proportion must be in (0, 1]")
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
    from sipp_pomdp.agent.precision import resolve

    precision, why = resolve(config["train"].get("precision", "fp32"), device)
    return {**config, "train": {**config["train"], "precision": precision}}, why
