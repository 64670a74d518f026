"""`sipp-pomdp sweep GRID.yaml`: a grid of runs, on this machine or a Ray cluster.

A grid file names what to train on (``tasks``, ``arenas`` or ``atari`` games),
``agents`` (presets), ``seeds``, optional ``set`` overrides (a list of values
expands as a product), a ``budget`` of live steps (one number, or one per
task) and ``num_envs``, and the ``out`` folder. Each cell of the grid is an
ordinary run directory that `sipp-pomdp train` makes (``OUT/TASK-AGENT-seedN``,
with ``KEY=VALUE`` parts for the overrides that vary), so `train --resume`,
`evaluate`, `record` and `report` work on it unchanged; each run's output goes
to ``OUT/logs/RUN.log``.

The whole grid is checked before anything starts: every cell's config is
resolved as `train` resolves it, and a run directory already in OUT must
hold the same config (so re-running the command skips finished runs and
resumes the others from their last checkpoint, and a changed grid is refused).
"""

from __future__ import annotations

import csv
import ctypes
import itertools
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from sipp_pomdp.agent.config import ConfigError
from sipp_pomdp.atari import rom_id
from sipp_pomdp.data import data_dir  # the one lookup of shipped data folders
from sipp_pomdp.envs import packaged_arenas
from sipp_pomdp.files import atomic_write
from sipp_pomdp.run.config import load_preset, override_key, resolve_config
from sipp_pomdp.run.report import ReportError, make_atari_report, make_report
from sipp_pomdp.run.rundir import LOCK_FILE, RunDirError, lock_holder, new_budget, read_run_config, same_but_budget
from sipp_pomdp.vector.slots import default_env_workers

GRID_KEYS = ("tasks", "arenas", "atari", "gym", "agents", "seeds", "budget", "num_envs", "set", "out")
ENV_KEYS = ("tasks", "arenas", "atari", "gym")
TOKEN_FILE = ".sweep"  # in OUT: a random token that every Ray worker must read back (a shared path)
ELSEWHERE = "running elsewhere"  # the state of a run that another process trains (it holds RUN/.lock)
UNLOCK_WAIT = 30.0  # seconds a Ray task waits for a run's lock: a retried task's old train may still be unwinding


class GridError(ValueError):
    """A grid file, or a grid that cannot start as asked; the message says where and why."""


class RunningElsewhere(GridError):
    """A Ray task's run is trained by another process; its one argument names it ("PID N")."""

    def __str__(self) -> str:
        return f"{ELSEWHERE} ({self.args[0]})"


def to_do(state: str) -> bool:
    """Whether a run in this state is to be started: new or resumed, not done nor trained elsewhere."""
    return state in ("new", "resume")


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


def find_grid(name_or_path: str) -> Path:
    path = Path(name_or_path)
    if path.is_file():
        return path
    shipped = sweeps_dir() / f"{name_or_path}.yaml"
    if path.parent == Path(".") and path.suffix == "" and shipped.is_file():
        return shipped
    names = ", ".join(sorted(p.stem for p in sweeps_dir().glob("*.yaml")))
    raise GridError(f"no grid file {name_or_path} (shipped grids: {names})")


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
    if path.is_dir() and _only_empty_dirs(path):
        for p in path.iterdir():
            if p.is_dir():
                shutil.rmtree(p)


def _only_empty_dirs(path: Path) -> bool:
    """Nothing in ``path`` but empty folders (and a run's lock file, which holds no data)."""
    return all(p.name == LOCK_FILE or (p.is_dir() and _only_empty_dirs(p)) for p in path.iterdir())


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


# --------------------------------------------------------------------------- what is already in OUT


def last_live_steps(run_dir: Path) -> int:
    """The live_steps of the last complete metrics.csv row (0 without one)."""
    progress = read_progress(run_dir, "success_rate")
    return progress["live_steps"] or 0


def plan(cells: list[Cell]) -> dict[str, str]:
    """Each cell's state: new, resume, done, or 'running elsewhere (PID N)' where another process
    trains it (holds its lock); refuses (GridError) run directories that conflict."""
    states, conflicts = {}, []
    for cell in cells:
        run_dir = cell.run_dir
        if not run_dir.exists() or (run_dir.is_dir() and _only_empty_dirs(run_dir)):
            holder = lock_holder(run_dir)  # a new run holds its lock before it writes config.yaml
            states[cell.name] = f"{ELSEWHERE} ({holder})" if holder else "new"
            continue
        if not (run_dir / "config.yaml").is_file():
            conflicts.append(f"{run_dir}: holds files but no config.yaml, so it is not a run directory")
            continue
        stored = read_run_config(run_dir)
        asked = cell.config
        if asked["train"].get("precision") == "auto":  # a run records what auto decided (on its machine)
            asked = {**asked, "train": {**asked["train"], "precision": stored["train"].get("precision", "fp32")}}
        diff = same_but_budget(stored, asked)
        if not diff and stored["total_steps"] != cell.config["total_steps"]:
            try:
                new_budget(stored, cell.config["total_steps"], run_dir)
            except RunDirError as exc:
                diff = [f"total_steps: {stored['total_steps']!r} -> {cell.config['total_steps']!r} ({exc})"]
        if diff:
            conflicts.append(f"{run_dir}:\n      " + "\n      ".join(diff))
            continue
        done = ((run_dir / "final.pt").is_file() and stored["total_steps"] == cell.config["total_steps"]
                and last_live_steps(run_dir) >= cell.config["total_steps"])
        holder = None if done else lock_holder(run_dir)
        states[cell.name] = "done" if done else f"{ELSEWHERE} ({holder})" if holder else "resume"
    if conflicts:
        raise GridError(
            f"{len(conflicts)} run director{'y' if len(conflicts) == 1 else 'ies'} in the output folder "
            "conflict with the grid (their config.yaml differs from what the grid asks now):\n  "
            + "\n  ".join(conflicts)
            + "\nNothing was started. Restore the grid file, give the changed grid a new output folder "
              "(its `out`, or --out), or delete these run directories to start them over.")
    return states


# --------------------------------------------------------------------------- progress


def read_progress(run_dir: Path, metric: str) -> dict:
    """The newest numbers of a run's metrics.csv: live_steps, sps, the metric (newest non-empty)."""
    out = {"live_steps": None, "sps": None, "metric": None}
    path = run_dir / "metrics.csv"
    try:
        with open(path, "rb") as f:
            header = f.readline().decode().strip().split(",")
            size = f.seek(0, os.SEEK_END)
            f.seek(max(len(",".join(header)) + 1, size - 32768))
            tail = f.read().decode(errors="replace").splitlines()
    except OSError:
        return out
    if size - 32768 > 0:
        tail = tail[1:]  # the first line may be cut
    rows = [r for r in csv.reader(tail) if len(r) == len(header)]
    if not rows or "live_steps" not in header:
        return out
    col = {name: i for i, name in enumerate(header)}
    number = lambda text: float(text) if text not in ("", None) else None  # noqa: E731
    try:
        out["live_steps"] = int(rows[-1][col["live_steps"]])
        out["sps"] = number(rows[-1][col["sps"]]) if "sps" in col else None
        if metric in col:
            out["metric"] = next((number(r[col[metric]]) for r in reversed(rows) if r[col[metric]] != ""), None)
    except ValueError:
        pass
    return out


def duration(seconds: float | None) -> str:
    if seconds is None or seconds != seconds or seconds == float("inf"):
        return "-"
    seconds = int(seconds)
    if seconds >= 3600:
        return f"{seconds // 3600}h{seconds % 3600 // 60:02d}m"
    return f"{seconds // 60}m{seconds % 60:02d}s"


def progress_table(cells: list[Cell], states: dict[str, str]) -> list[str]:
    """One line per run: state, live steps, steps/s, newest success rate or score, ETA."""
    metric_name = "success" if cells and cells[0].env_kind == "arena" else "score"
    width = max([len(c.name) for c in cells] + [3])
    state_width = max([len(s) for s in states.values()] + [9])
    lines = [f"{'run':<{width}}  {'state':<{state_width}} {'live steps':>21} {'steps/s':>8} {metric_name:>8} {'ETA':>7}"]
    for cell in cells:
        p = read_progress(cell.run_dir, cell.metric)
        total = cell.config["total_steps"]
        steps = f"{p['live_steps'] or 0:,}/{total:,}"
        sps = "-" if p["sps"] is None else f"{p['sps']:.0f}"
        value = "-" if p["metric"] is None else (f"{p['metric']:.2f}" if cell.metric == "success_rate"
                                                 else f"{p['metric']:.0f}")
        eta = (duration((total - (p["live_steps"] or 0)) / p["sps"])
               if states[cell.name] == "running" and p["sps"] else "-")
        lines.append(f"{cell.name:<{width}}  {states[cell.name]:<{state_width}} {steps:>21} {sps:>8} {value:>8} {eta:>7}")
    kinds = [s.split(" (")[0] for s in states.values()]  # one count for the runs elsewhere, whatever their PIDs
    counts = {s: kinds.count(s) for s in dict.fromkeys(kinds)}
    lines.append("  ".join(f"{s}: {n}" for s, n in counts.items()))
    return lines


class Display:
    """The live table: redrawn in place on a terminal; on a pipe or file, a line per event and the
    running rows every ``plain_every`` seconds."""

    def __init__(self, cells: list[Cell], states: dict[str, str], refresh: float, stream=None):
        self.cells, self.states, self.refresh = cells, states, refresh
        self.stream = stream or sys.stdout
        self.tty = self.stream.isatty()
        self.plain_every = max(refresh, 30.0)
        self.drawn, self.last = 0, 0.0

    def event(self, text: str) -> None:
        if self.tty:
            self._clear()
        print(f"[{time.strftime('%H:%M:%S')}] {text}", file=self.stream, flush=True)
        if self.tty:
            self.draw(force=True)

    def final(self) -> None:
        """The whole table, once, at the end."""
        if self.tty:
            self._clear()
        print("\n".join(progress_table(self.cells, self.states)), file=self.stream, flush=True)

    def _clear(self) -> None:
        if self.drawn:
            self.stream.write(f"\x1b[{self.drawn}F\x1b[J")
            self.drawn = 0

    def draw(self, force: bool = False) -> None:
        now = time.monotonic()
        if not force and now - self.last < (self.refresh if self.tty else self.plain_every):
            return
        self.last = now
        lines = progress_table(self.cells, self.states)
        if self.tty:
            self._clear()
            self.stream.write("\n".join(lines) + "\n")
            self.drawn = len(lines)
        else:
            running = [ln for cell, ln in zip(self.cells, lines[1:-1]) if self.states[cell.name] == "running"]
            for ln in [lines[0]] + running + [lines[-1]] if running else [lines[-1]]:
                print(f"[{time.strftime('%H:%M:%S')}] {ln}", file=self.stream)
        self.stream.flush()


# --------------------------------------------------------------------------- starting a run


def _child_setup(cores: list[int] | None) -> None:
    """In the train process, before exec: pin it (its threads and env workers inherit the pinning,
    and train.torch_threads=0 then means these cores), and have it stopped if the sweep dies."""
    if cores is not None:
        os.sched_setaffinity(0, cores)
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def start_train(cell: Cell, cpus: int, cores: list[int] | None, gpus: str | None, device: str) -> subprocess.Popen:
    """`python -m sipp_pomdp train ...` for one cell, its output appended to OUT/logs/RUN.log."""
    log_dir = cell.run_dir.parent / "logs"
    log_dir.mkdir(parents=True, exist_ok=True)
    env = {**os.environ, "OMP_NUM_THREADS": str(cpus)}
    if gpus is not None:
        env["CUDA_VISIBLE_DEVICES"] = gpus
    argv = cell.train_argv(default_env_workers(cell.config["num_envs"], cpus), device)
    with open(log_dir / f"{cell.name}.log", "ab") as log:
        log.write(f"\n$ sipp-pomdp train {' '.join(argv)}  # {time.strftime('%Y-%m-%d %H:%M:%S')} "
                  f"on {socket.gethostname()}\n".encode())
        log.flush()
        return subprocess.Popen([sys.executable, "-m", "sipp_pomdp", "train", *argv], stdout=log,
                                stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env,
                                preexec_fn=lambda: _child_setup(cores))


def log_tail(cell: Cell, lines: int = 3) -> str:
    try:
        text = (cell.run_dir.parent / "logs" / f"{cell.name}.log").read_text(errors="replace")
    except OSError:
        return ""
    return " | ".join(ln.strip() for ln in text.strip().splitlines()[-lines:])


# --------------------------------------------------------------------------- local backend


def local_slots(cores: list[int], cores_per_run: int, gpu_ids: list[str], gpus_per_run: float
                ) -> list[tuple[list[int], str | None]]:
    """The runs that fit at once: each its own ``cores_per_run`` cores and, with ``gpus_per_run``,
    its share of the cards (0.5: two runs per card; 2: two cards per run) as CUDA_VISIBLE_DEVICES."""
    if cores_per_run < 1:
        raise GridError(f"--cores-per-run must be >= 1, got {cores_per_run}")
    slots = len(cores) // cores_per_run
    if slots == 0:
        raise GridError(f"--cores-per-run {cores_per_run} is more than the {len(cores)} cores this process may use")
    cpu_sets = [cores[i * cores_per_run:(i + 1) * cores_per_run] for i in range(slots)]
    if not gpus_per_run:
        return [(c, None) for c in cpu_sets]
    if not gpu_ids:
        raise GridError("--gpus-per-run: no CUDA device is visible here")
    if gpus_per_run <= 1:
        per_card = int(1 / gpus_per_run + 1e-9)
        shares = [gpu for _ in range(per_card) for gpu in gpu_ids]  # round robin: spread over the cards first
    else:
        if gpus_per_run != int(gpus_per_run):
            raise GridError(f"--gpus-per-run above 1 must be a whole number of cards, got {gpus_per_run}")
        n = int(gpus_per_run)
        if n > len(gpu_ids):
            raise GridError(f"--gpus-per-run {n}: only {len(gpu_ids)} CUDA devices are visible")
        shares = [",".join(gpu_ids[i * n:(i + 1) * n]) for i in range(len(gpu_ids) // n)]
    return list(zip(cpu_sets, shares))


def visible_gpus() -> list[str]:
    listed = os.environ.get("CUDA_VISIBLE_DEVICES")
    if listed is not None:
        return [g.strip() for g in listed.split(",") if g.strip() and g.strip() != "-1"]
    import torch  # here: --help and the sweep process itself never load torch otherwise

    return [str(i) for i in range(torch.cuda.device_count())]


class Stop(Exception):
    """SIGTERM or Ctrl-C: stop the runs (each resumes from its last checkpoint next time)."""


def raise_stop(*_):
    raise Stop()


def run_local(cells: list[Cell], states: dict[str, str], display: Display, cores_per_run: int,
              gpus_per_run: float) -> None:
    cores = sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else list(range(os.cpu_count() or 1))
    slots = local_slots(cores, cores_per_run, visible_gpus() if gpus_per_run else [], gpus_per_run)
    device = "cuda" if gpus_per_run else "cpu"
    queue = [c for c in cells if to_do(states[c.name])]
    display.event(f"local: {len(queue)} run(s) to do, {min(len(slots), len(queue))} at once "
                  f"({cores_per_run} core(s){f', {gpus_per_run} GPU(s)' if gpus_per_run else ''} each)")
    running: dict[int, tuple[Cell, subprocess.Popen]] = {}
    try:
        while queue or running:
            for slot, (slot_cores, gpus) in enumerate(slots):
                while slot not in running and queue:
                    cell = queue.pop(0)
                    holder = lock_holder(cell.run_dir)  # taken since the plan, by a train in another terminal
                    if holder:
                        states[cell.name] = f"{ELSEWHERE} ({holder})"
                        display.event(f"skip {cell.name}: {states[cell.name]}")
                        continue
                    running[slot] = (cell, start_train(cell, cores_per_run, slot_cores, gpus, device))
                    states[cell.name] = "running"
                    display.event(f"start {cell.name} on cores {','.join(map(str, slot_cores))}"
                                  + (f", GPU {gpus}" if gpus else ""))
            for slot, (cell, proc) in list(running.items()):
                rc = proc.poll()
                if rc is None:
                    continue
                del running[slot]
                states[cell.name] = "done" if rc == 0 else "failed"
                display.event(f"{states[cell.name]} {cell.name}" + ("" if rc == 0 else f" (exit {rc}): {log_tail(cell)}"))
            display.draw()
            time.sleep(0.5)
    except (Stop, KeyboardInterrupt):
        for cell, proc in running.values():
            proc.terminate()  # train unwinds on SIGTERM; the run resumes from its last checkpoint
            states[cell.name] = "stopped"
        for _, proc in running.values():
            try:
                proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                proc.kill()
        raise


# --------------------------------------------------------------------------- Ray backend


def check_shared_folder(out: Path, token: str) -> None:
    """On a Ray worker: the sweep folder must be the driver's (a path every node reaches) and writable."""
    host = socket.gethostname()
    hint = ("run directories must be on a path every node can reach, such as a shared filesystem "
            "mounted at the same path on every node")
    try:
        seen = (out / TOKEN_FILE).read_text().strip()
    except OSError:
        raise GridError(f"node {host}: cannot read {out / TOKEN_FILE}, which the sweep wrote: {hint}") from None
    if seen != token:
        raise GridError(f"node {host}: {out} is not the sweep's folder (a different {TOKEN_FILE} there): {hint}")
    probe = out / f".write-check-{host}-{os.getpid()}"
    try:
        probe.write_text("ok")
        probe.unlink()
    except OSError as exc:
        raise GridError(f"node {host}: cannot write to {out} ({exc.strerror}): {hint}") from None


def ray_train(cell: Cell, cpus: int, device: str, token: str) -> str:
    """A Ray task: one run, resumed if its run directory has begun (so a retry after a worker died
    continues from the run's last checkpoint). Ray sets CUDA_VISIBLE_DEVICES for the GPUs it gave."""
    check_shared_folder(cell.run_dir.parent, token)
    deadline = time.monotonic() + UNLOCK_WAIT
    while (holder := lock_holder(cell.run_dir)) and time.monotonic() < deadline:
        time.sleep(0.5)  # a retry: the dead worker's train unwinds (SIGTERM) and lets go of the lock
    if holder:
        raise RunningElsewhere(holder)
    proc = start_train(cell, cpus, None, None, device)
    try:
        rc = proc.wait()
    finally:
        if proc.poll() is None:
            proc.terminate()
            proc.wait()
    if rc != 0:
        raise GridError(f"{cell.name} on {socket.gethostname()}: train exited {rc}: {log_tail(cell)}")
    return socket.gethostname()


# Ray (2.61) binds its servers to every interface unless its node address is 127.0.0.1, and ray.init
# turns a node address of 127.0.0.1 into this machine's network address, except in the single-machine
# mode it runs on macOS and Windows, which this variable (read when ray is imported) selects on Linux.
RAY_LOOPBACK_ENV = "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"


def run_ray(cells: list[Cell], states: dict[str, str], display: Display, out: Path, address: str | None,
            cores_per_run: int, gpus_per_run: float, retries: int) -> None:
    own = address is None and not os.environ.get("RAY_ADDRESS")  # no cluster named: a Ray of the sweep's own
    if own and "ray" not in sys.modules:
        os.environ.setdefault(RAY_LOOPBACK_ENV, "0")  # before ray is imported, which reads it
    try:
        import ray  # here: Ray is optional (the ray extra)
    except ImportError:
        raise GridError("--backend ray needs Ray: pip install 'sipp-pomdp[ray]'") from None
    if not ray.is_initialized():
        try:
            # "local": a new Ray on this machine, never one found running here
            ray.init(address="local" if own else address, include_dashboard=False, log_to_driver=False)
        except (ConnectionError, ValueError, RuntimeError) as exc:
            raise GridError(f"cannot start or reach Ray{f' at {address}' if address else ''}: {exc}") from None
        if own and ray.util.get_node_ip_address() != "127.0.0.1":
            display.event(f"warning: this sweep's Ray listens on every interface ({RAY_LOOPBACK_ENV} is "
                          f"{os.environ.get(RAY_LOOPBACK_ENV)!r}, or ray was imported before the sweep set it)")
    token = uuid.uuid4().hex
    atomic_write(out / TOKEN_FILE, token + "\n")
    remote = ray.remote(num_cpus=cores_per_run, num_gpus=gpus_per_run, max_retries=retries)(ray_train)
    device = "cuda" if gpus_per_run else "cpu"
    todo = [c for c in cells if to_do(states[c.name])]
    pending = {}
    for cell in todo:
        pending[remote.remote(cell, cores_per_run, device, token)] = cell
        states[cell.name] = "submitted"
    display.event(f"ray: {len(todo)} run(s) submitted ({cores_per_run} CPU(s)"
                  f"{f', {gpus_per_run} GPU(s)' if gpus_per_run else ''} each, {retries} retries)")
    try:
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1, timeout=min(display.refresh, 5.0))
            for ref in done:
                cell = pending.pop(ref)
                try:
                    host = ray.get(ref)
                    states[cell.name] = "done"
                    display.event(f"done {cell.name} on {host}")
                except Exception as exc:  # the task's own error, or Ray's after the retries ran out
                    cause = getattr(exc, "cause", None)
                    states[cell.name] = str(cause) if isinstance(cause, RunningElsewhere) else "failed"
                    display.event(f"{'skip' if isinstance(cause, RunningElsewhere) else 'failed'} {cell.name}: "
                                  f"{cause if isinstance(cause, GridError) else exc}")
            for cell in pending.values():
                if read_progress(cell.run_dir, cell.metric)["live_steps"] is not None:
                    states[cell.name] = "running"
            display.draw()
    except (Stop, KeyboardInterrupt):
        for ref, cell in pending.items():
            ray.cancel(ref, force=True)
            states[cell.name] = "stopped"
        raise


# --------------------------------------------------------------------------- the report


def write_reports(cells: list[Cell], out: Path) -> list[Path]:
    """`report` on the sweep folder: one per set variant (OUT/report, or OUT/report/VARIANT)."""
    make = make_atari_report if cells[0].env_kind == "atari" else make_report
    variants = list(dict.fromkeys(c.variant for c in cells))
    written = []
    for variant in variants:
        run_dirs = [c.run_dir for c in cells if c.variant == variant and (c.run_dir / "metrics.csv").is_file()]
        target = out / "report" / variant if variant else out / "report"
        if not run_dirs:
            continue
        try:
            written += make(run_dirs, target)
        except ReportError as exc:
            print(f"sipp-pomdp sweep: no report in {target}: {exc}", file=sys.stderr)
    return written
