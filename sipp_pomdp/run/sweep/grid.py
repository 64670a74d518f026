"""The grid file: reading it (each error names its line and field) into ``Cell``s, one per run,
each with the config that `train` resolves for it and the arguments that start it."""

from __future__ import annotations

import itertools
import shutil
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from sipp_pomdp.agent.config import ConfigError
from sipp_pomdp.atari import rom_id
from sipp_pomdp.data import data_dir  # the one lookup of shipped data folders
from sipp_pomdp.envs import packaged_arenas
from sipp_pomdp.run.config import load_preset, override_key, resolve_config
from sipp_pomdp.run.rundir import LOCK_FILE

GRID_KEYS = ("tasks", "arenas", "atari", "gym", "agents", "seeds", "budget", "num_envs", "set", "out")
ENV_KEYS = ("tasks", "arenas", "atari", "gym")


class GridError(ValueError):
    """A grid file, or a grid that cannot start as asked; the message says where and why."""


# --------------------------------------------------------------------------- reading the grid file


class _Map(dict):
    line: int = 0
    key_lines: dict


class _Seq(list):
    line: int = 0
    lines: list


class _GridLoader(yaml.SafeLoader):
    """SafeLoader whose mappings and sequences remember the line of each entry."""


def _construct_map(loader: _GridLoader, node: yaml.MappingNode) -> _Map:
    out = _Map()
    out.line, out.key_lines = node.start_mark.line + 1, {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        if key in out:
            raise GridError(f"line {key_node.start_mark.line + 1}: {key}: given twice")
        out[key] = loader.construct_object(value_node, deep=True)
        out.key_lines[key] = key_node.start_mark.line + 1
    return out


def _construct_seq(loader: _GridLoader, node: yaml.SequenceNode) -> _Seq:
    out = _Seq(loader.construct_object(child, deep=True) for child in node.value)
    out.line, out.lines = node.start_mark.line + 1, [child.start_mark.line + 1 for child in node.value]
    return out


_GridLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_map)
_GridLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_seq)


def sweeps_dir() -> Path:
    """The folder of shipped grids, from a wheel or an editable checkout."""
    return data_dir("sweeps")


def shipped_grids() -> list[str]:
    """The names `sweep` takes for the shipped grids (sweeps/<name>.yaml), sorted."""
    return sorted(p.stem for p in sweeps_dir().glob("*.yaml"))


def find_grid(name_or_path: str) -> Path:
    path = Path(name_or_path)
    if path.is_file():
        return path
    shipped = sweeps_dir() / f"{name_or_path}.yaml"
    if path.parent == Path(".") and path.suffix == "" and shipped.is_file():
        return shipped
    raise GridError(f"no grid file {name_or_path} (shipped grids: {', '.join(shipped_grids())})")


# --------------------------------------------------------------------------- the cells


@dataclass
class Cell:
    """One run of the grid: what `train` is asked for, and the config that gives."""

    name: str
    run_dir: Path
    env_kind: str
    env_name: str
    agent: str
    seed: int
    steps: int | None  # the budget asked for (None: the preset's)
    num_envs: int | None
    sets: tuple[str, ...]  # --set KEY=VALUE items
    variant: str  # the KEY=VALUE parts that tell this cell's overrides from its siblings'
    config: dict = field(repr=False)

    @property
    def metric(self) -> str:
        return "success_rate" if self.env_kind == "arena" else "episode_return"

    def train_argv(self, env_workers: int, device: str) -> list[str]:
        """`sipp-pomdp train` arguments: a new run, or --resume where the run directory has begun
        (decided when the run starts, so that a retried Ray task resumes)."""
        common = ["--no-progress", "--env-workers", str(env_workers), "--device", device]
        if (self.run_dir / "config.yaml").is_file():
            return ["--resume", str(self.run_dir), "--steps", str(self.config["total_steps"]), *common]
        _remove_empty_dirs(self.run_dir)  # a kill between mkdir and config.yaml leaves only empty folders (and the lock)
        env_flag = {"arena": "--arena" if self.env_name.endswith((".yaml", ".yml")) else "--task",
                    "atari": "--atari", "gym": "--gym"}[self.env_kind]
        argv = [env_flag, self.env_name, "--agent", self.agent, "--seed", str(self.seed)]
        if self.steps is not None:
            argv += ["--steps", str(self.steps)]
        if self.num_envs is not None:
            argv += ["--num-envs", str(self.num_envs)]
        for item in self.sets:
            argv += ["--set", item]
        return argv + ["--run-dir", str(self.run_dir), *common]


def _remove_empty_dirs(path: Path) -> None:
    """The empty folders in ``path``; the folder and its lock file stay (another process may hold it)."""
    if path.is_dir() and only_empty_dirs(path):
        for p in path.iterdir():
            if p.is_dir():
                shutil.rmtree(p)


def only_empty_dirs(path: Path) -> bool:
    """Nothing in ``path`` but empty folders (and a run's lock file, which holds no data)."""
    return all(p.name == LOCK_FILE or (p.is_dir() and only_empty_dirs(p)) for p in path.iterdir())


def _yaml_value(value) -> str:
    """A --set value as text that parse_set reads back to the same value."""
    if isinstance(value, str):
        return value
    return yaml.safe_dump(value, default_flow_style=True).strip().removesuffix("...").strip()


def _name_part(text: str) -> str:
    return "".join(c if c.isalnum() or c in "._=+-" else "_" for c in text)


def load_grid(path: Path, out: str | None = None, steps: int | None = None) -> list[Cell]:
    """Every cell of the grid file, each config resolved; a GridError names the line and field."""
    where = str(path)

    def fail(line: int, fieldname: str, message: str):
        raise GridError(f"{where}:{line}: {fieldname}: {message}")

    try:
        with open(path) as f:
            grid = yaml.load(f, Loader=_GridLoader)
    except GridError as exc:
        raise GridError(f"{where}:{str(exc).removeprefix('line ')}") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise GridError(f"{where}:{mark.line + 1 if mark else 1}: not valid YAML: "
                        f"{getattr(exc, 'problem', None) or exc}") from None
    if not isinstance(grid, _Map):
        raise GridError(f"{where}:1: a grid file is a mapping of {', '.join(GRID_KEYS)}")
    line = lambda key: grid.key_lines.get(key, grid.line)  # noqa: E731
    for key in grid:
        if key not in GRID_KEYS:
            fail(line(key), str(key), f"unknown key; a grid file has {', '.join(GRID_KEYS)}")

    def names(key: str) -> list[tuple[str, int]]:
        value = grid.get(key)
        if value is None:
            return []
        if isinstance(value, str):
            return [(value, line(key))]
        if not isinstance(value, _Seq) or not value or not all(isinstance(v, str) for v in value):
            fail(line(key), key, f"expected a name or a non-empty list of names, got {value!r}")
        return list(zip(value, value.lines))

    # what to train on: tasks, arena files (paths relative to the grid file) or Atari games
    envs: list[tuple[str, str, int, str]] = []  # (kind, name, line, field)
    for name, ln in names("tasks"):
        if name not in packaged_arenas():
            fail(ln, "tasks", f"unknown task {name!r}; tasks: {', '.join(sorted(packaged_arenas()))}")
        envs.append(("arena", name, ln, "tasks"))
    for name, ln in names("arenas"):
        arena = (path.parent / name).resolve()
        if not arena.is_file():
            fail(ln, "arenas", f"arena file {arena} does not exist (paths are relative to the grid file)")
        envs.append(("arena", str(arena), ln, "arenas"))
    for name, ln in names("atari"):
        try:
            rom_id(name)
        except ValueError as exc:
            fail(ln, "atari", str(exc))
        envs.append(("atari", name, ln, "atari"))
    for name, ln in names("gym"):  # Gymnasium ids; checked when a cell starts (making one may be slow)
        envs.append(("gym", name, ln, "gym"))
    if not envs:
        fail(grid.line, "tasks", "say what to train on: tasks (task names), arenas (arena files), atari (games) "
             "or gym (Gymnasium ids)")
    if len({kind for kind, *_ in envs}) > 1:
        fail(line("atari") if "atari" in grid else line("gym"), "atari" if "atari" in grid else "gym",
             "a grid is either arenas (tasks, arenas), Atari games or Gymnasium envs, not a mix "
             "(their reports differ); make one grid file each")

    agents = names("agents")
    if not agents:
        fail(line("agents"), "agents", "name at least one agent preset, e.g. [ppo, sipp_replay]")
    for agent, ln in agents:
        try:
            load_preset(agent if not agent.endswith((".yaml", ".yml")) else str(path.parent / agent))
        except ConfigError as exc:
            fail(ln, "agents", str(exc))
    agents = [(a if not a.endswith((".yaml", ".yml")) else str((path.parent / a).resolve()), ln) for a, ln in agents]

    seeds = grid.get("seeds")
    if isinstance(seeds, int) and not isinstance(seeds, bool):
        if seeds < 1:
            fail(line("seeds"), "seeds", f"zero seeds ({seeds}): give a count such as 5 or a list such as [0, 1, 2]")
        seeds = list(range(seeds))
    elif isinstance(seeds, _Seq):
        if not seeds:
            fail(line("seeds"), "seeds", "zero seeds: give a list such as [0, 1, 2] or a count such as 5")
        for seed, ln in zip(seeds, seeds.lines):
            if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
                fail(ln, "seeds", f"a seed is an integer >= 0, got {seed!r}")
        if len(set(seeds)) != len(seeds):
            fail(line("seeds"), "seeds", f"a seed is listed twice: {list(seeds)}")
    else:
        fail(line("seeds"), "seeds", f"zero seeds: expected a count such as 5 or a list such as [0, 1, 2], "
             f"got {seeds!r}")

    def positive_int(value, ln: int, fieldname: str) -> int:
        if not isinstance(value, int) or isinstance(value, bool) or value < 1:
            fail(ln, fieldname, f"expected a positive whole number such as 1000000, got {value!r}")
        return value

    # budget: one number for every run, one per task (keyed by task, game or arena-file stem), or none
    budget = grid.get("budget")
    env_keys = [override_key(kind, name) for kind, name, *_ in envs]
    budgets: dict[str, int | None] = {}
    if isinstance(budget, _Map):
        for key in budget:
            if key not in env_keys:
                fail(budget.key_lines[key], f"budget.{key}", f"not a task of this grid ({', '.join(env_keys)})")
        for key in env_keys:
            if key not in budget:
                fail(line("budget"), "budget", f"no budget for {key} (give every task one, or one number for all)")
            budgets[key] = positive_int(budget[key], budget.key_lines[key], f"budget.{key}")
    else:
        number = None if budget is None else positive_int(budget, line("budget"), "budget")
        budgets = {key: number for key in env_keys}
    if steps is not None:  # --steps: one budget for every run (a short try of a grid)
        budgets = {key: steps for key in env_keys}
    num_envs = grid.get("num_envs")
    if num_envs is not None:
        num_envs = positive_int(num_envs, line("num_envs"), "num_envs")

    # set: KEY: value, or KEY: [values] (a product over the listed values)
    sets = grid.get("set") or _Map()
    if not isinstance(sets, _Map):
        fail(line("set"), "set", f"expected a mapping of KEY: value or KEY: [values], got {sets!r}")
    set_choices: list[list[tuple[str, int]]] = []  # per key: (item, line)
    varying: list[str] = []
    for key, value in sets.items():
        ln = sets.key_lines[key]
        values = list(zip(value, value.lines)) if isinstance(value, _Seq) else [(value, ln)]
        if not values:
            fail(ln, f"set.{key}", "an empty list of values")
        for v, vln in values:
            if isinstance(v, (dict, list)):
                fail(vln, f"set.{key}", f"a value is a number, a string, true/false or null, got {v!r}")
        set_choices.append([(f"{key}={_yaml_value(v)}", vln) for v, vln in values])
        if len(values) > 1:
            varying.append(str(key))

    out_dir = out if out is not None else grid.get("out")
    if not isinstance(out_dir, str) or not out_dir.strip():
        fail(line("out"), "out", f"the folder for the run directories, e.g. runs/my_sweep; got {out_dir!r}")
    out_dir = Path(out_dir).expanduser().resolve()  # absolute: a Ray worker's working directory is not ours

    # each (env, agent) once with each --set item alone, so that an error names its line
    for (kind, name, env_ln, env_field), (agent, agent_ln) in itertools.product(envs, agents):
        key = override_key(kind, name)
        try:
            resolve_config(agent, kind, name, 0)
        except ConfigError as exc:
            fail(agent_ln, "agents", f"{agent} on {key}: {exc}")
        for choices in set_choices:
            for item, ln in choices:
                try:
                    resolve_config(agent, kind, name, 0, sets=[item])
                except ConfigError as exc:
                    fail(ln, f"set.{item.split('=', 1)[0]}", f"{exc} (agent {agent}, {key})")
        try:
            resolve_config(agent, kind, name, 0, budgets[key])
        except ConfigError as exc:
            fail(line("budget"), "budget", f"{exc} ({key})")
        try:
            resolve_config(agent, kind, name, 0, num_envs=num_envs)
        except ConfigError as exc:
            fail(line("num_envs"), "num_envs", f"{exc} ({agent}, {key})")

    cells: list[Cell] = []
    for (kind, name, env_ln, _), (agent, agent_ln), combo in itertools.product(
            envs, agents, itertools.product(*set_choices)):
        items = tuple(item for item, _ in combo)
        variant = "-".join(_name_part(item) for item in items if item.split("=", 1)[0] in varying)
        key = override_key(kind, name)
        for seed in seeds:
            try:
                config = resolve_config(agent, kind, name, seed, budgets[key], num_envs, items)
            except ConfigError as exc:
                fail(line("set"), "set", f"{exc} (cell {key}, {agent}, {' '.join(items)}, seed {seed})")
            folder_key = key.replace(":", "_").replace("/", "_")  # a gym 'module:Id' or 'namespace/Id'
            run_name = "-".join([folder_key, config["agent"]["name"]] + ([variant] if variant else [])
                                + [f"seed{seed}"])
            cells.append(Cell(run_name, out_dir / run_name, kind, name, agent, seed, budgets[key], num_envs,
                              items, variant, config))
    # tasks in the grid's order, then seeds: each task's agent x set cells of seed 0 start before any
    # of its seed 1, so a grid stopped part-way has finished whole tasks first and compares its agents
    # on the same seeds
    task_order = [(kind, name) for kind, name, _, _ in envs]
    cells.sort(key=lambda c: (task_order.index((c.env_kind, c.env_name)), list(seeds).index(c.seed)))
    names_seen: dict[str, int] = {}
    for cell in cells:
        names_seen[cell.name] = names_seen.get(cell.name, 0) + 1
    twice = [n for n, count in names_seen.items() if count > 1]
    if twice:
        fail(grid.line, "tasks", f"two cells would share a run directory ({', '.join(twice)}): "
             "a task, agent or set value is listed twice")
    return cells
