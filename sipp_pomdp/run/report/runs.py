"""Finding, loading and aligning runs: run directories -> ``Run`` objects grouped by (task, agent),
and their curves on a common live-step grid."""

from __future__ import annotations

import csv
import math
import sys
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from sipp_pomdp.agent.config import ConfigError, ReplayConfig
from sipp_pomdp.atari import game_name
from sipp_pomdp.run import provenance
from sipp_pomdp.run.config import ENV_KINDS, key_path

# Order of the paper's five tasks; other envs follow alphabetically.
TASK_ORDER = ["goal", "goal_behind_wall", "goal_tunnel", "goal_occluded_tunnel", "goal_on_wall"]
# The x-axes of the paper's Figure 9, in live steps (sweeps/paper_arenas.yaml): a panel whose runs
# stop short of its task's says so in its title.
PAPER_BUDGETS = {"goal": 300_000, "goal_behind_wall": 1_000_000, "goal_tunnel": 1_000_000,
                 "goal_occluded_tunnel": 2_000_000, "goal_on_wall": 1_000_000}


class ReportError(ValueError):
    """A run directory that cannot be reported on; the message names the file."""


@dataclass
class Run:
    path: Path
    env_kind: str  # "arena" or "atari"
    task: str  # task name, arena file stem, or game name
    agent: str
    seed: int | None
    metric: str  # "success_rate" or "episode_return"
    steps: np.ndarray  # live steps of the rows where the metric is a number
    values: np.ndarray  # the metric on those rows
    weights: np.ndarray  # episodes finished in those rows (1 where unknown)
    last_step: int  # last logged live step, whatever the metric
    commits: tuple[str, ...] = ()  # the code that trained it (provenance.yaml), oldest first
    replay: str = "off"  # REPLAY's rules as trained: "off", or "draw=..., ties=..."
    precision: str = "unknown"  # train.precision as trained: fp32 or bf16 (a run records auto resolved)


# --------------------------------------------------------------------------- reading runs


def find_run_dirs(paths: list[str | Path]) -> list[Path]:
    """Each path is a run directory, or a folder holding run directories at any depth."""
    runs: list[Path] = []
    for raw in paths:
        path = Path(raw)
        if not path.is_dir():
            raise ReportError(f"{path}: not a directory")
        if (path / "config.yaml").is_file():
            runs.append(path)
            continue
        found = sorted(p.parent for p in path.rglob("config.yaml") if (p.parent / "metrics.csv").is_file())
        if not found:
            raise ReportError(f"{path}: no run directory here (expected config.yaml and metrics.csv)")
        runs.extend(found)
    unique = list(dict.fromkeys(p.resolve() for p in runs))
    return unique


def _task_name(env_kind: str, name: str) -> str:
    if env_kind == "atari":
        return game_name(name)
    if name.endswith((".yaml", ".yml")):
        return Path(name).stem
    return name


def _number(text: str | None) -> float:
    if text is None or text.strip() == "":
        return math.nan
    try:
        return float(text)
    except ValueError:
        return math.nan


class RunNotReady(ReportError):
    """A run that has logged nothing to plot yet (no row, or no finished episode)."""


def load_runs(run_dirs, by: tuple[str, ...] = (), metric: str | None = None) -> list:
    """Every run under ``run_dirs``; runs with nothing to plot yet are skipped with a note.
    ``by``: config keys whose values split an agent's runs into groups; ``metric``: the column to
    report instead of the env kind's own (``load_run``)."""
    runs = []
    for path in find_run_dirs(run_dirs):
        try:
            runs.append(load_run(path, by, metric))
        except RunNotReady as exc:
            print(f"report: skipping {path}: {exc}", file=sys.stderr)
    if not runs:
        raise ReportError("no run has anything to report yet (no finished episode in any metrics.csv)")
    return runs


def load_run(path: str | Path, by: tuple[str, ...] = (), metric: str | None = None) -> Run:
    """Read one run directory's config.yaml and metrics.csv. Each key of ``by`` (a config key as
    ``--set`` spells it, e.g. ``replay.prob``) adds its value as trained to the run's agent label,
    "sipp_replay_mlp replay.prob=0.1", so that an ablation's settings become the table's rows.
    ``metric`` (a metrics.csv column, e.g. ``success_rate`` of a PointMaze run) replaces the env
    kind's own: ``success_rate`` on arenas, ``episode_return`` elsewhere."""
    path = Path(path)
    config_path, metrics_path = path / "config.yaml", path / "metrics.csv"
    for p in (config_path, metrics_path):
        if not p.is_file():
            raise ReportError(f"{p}: missing (a run directory holds config.yaml and metrics.csv)")
    with open(config_path) as f:
        config = yaml.safe_load(f)
    try:
        env, agent = config["env"], config["agent"]
        env_kind, env_name, agent_name = str(env["kind"]), str(env["name"]), str(agent["name"])
    except (TypeError, KeyError) as exc:
        raise ReportError(f"{config_path}: expected keys env.kind, env.name and agent.name ({exc!r} missing)") from None
    if env_kind not in ENV_KINDS:
        raise ReportError(f"{config_path}: env.kind is {env_kind!r}, expected " + " or ".join(map(repr, ENV_KINDS)))
    chosen = metric is not None  # --metric: a column the env may not report at all
    if metric is None:
        metric = "success_rate" if env_kind == "arena" else "episode_return"

    with open(metrics_path, newline="") as f:
        reader = csv.DictReader(f)
        columns = reader.fieldnames or []
        for needed in ("live_steps", metric):
            if needed not in columns:
                raise ReportError(f"{metrics_path}: no column {needed!r} (columns: {', '.join(columns)})")
        rows = list(reader)
    if not rows:
        raise RunNotReady(f"{metrics_path}: no rows yet")
    all_steps = np.array([_number(r["live_steps"]) for r in rows])
    values = np.array([_number(r[metric]) for r in rows])
    weights = _episode_weights(rows, columns)
    keep = np.isfinite(values) & np.isfinite(all_steps)
    if not keep.any() and chosen and metric != "episode_return" and "episode_return" in columns and any(
            math.isfinite(_number(r["episode_return"])) for r in rows):
        raise ReportError(f"{metrics_path}: column {metric!r} is empty though episodes finished: this env "
                          f"reports no {metric}")
    if not keep.any():
        raise RunNotReady(f"{metrics_path}: column {metric!r} has no numbers yet (no episode finished)")
    steps = all_steps[keep]
    order = np.argsort(steps, kind="stable")
    return Run(
        path=path,
        env_kind=env_kind,
        task=_task_name(env_kind, env_name),
        agent=" ".join([agent_name] + [f"{key}={_config_value(config, key, config_path)}" for key in by]),
        seed=config.get("seed"),
        metric=metric,
        steps=steps[order],
        values=values[keep][order],
        weights=weights[keep][order],
        last_step=int(np.nanmax(all_steps)),
        commits=tuple(provenance.read_commits(path)),
        replay=replay_rules(agent),
        precision=str((config.get("train") or {}).get("precision", "unknown")),
    )


def _config_value(config: dict, key: str, config_path: Path):
    """The value at ``key`` ('replay.prob', 'agent.replay.prob', 'train.precision') in a resolved config."""
    path = key_path(key)
    node = config
    for depth, part in enumerate(path):
        if not isinstance(node, dict) or part not in node:
            raise ReportError(f"{config_path}: --by {key}: no {'.'.join(path[:depth + 1])} in this run's config")
        node = node[part]
    if isinstance(node, dict):
        raise ReportError(f"{config_path}: --by {key}: a section, not a value; name one of its fields")
    return "null" if node is None else str(node).lower() if isinstance(node, bool) else node


def replay_rules(agent: dict) -> str:
    """REPLAY's draw and ties as the run trained with them (a config from before a field says
    which rule it used: sipp_pomdp.agent.config.ReplayConfig), or "off"."""
    replay = agent.get("replay") or {}
    if not replay.get("enabled"):
        return "off"
    try:
        typed = ReplayConfig.from_dict(replay)
    except ConfigError:
        return f"draw={replay.get('draw', '?')}, ties={replay.get('ties', '?')}"
    return f"draw={typed.draw}, ties={typed.ties}"


def _episode_weights(rows: list[dict], columns: list[str]) -> np.ndarray:
    """Episodes finished in each row: ``new_episodes`` as train writes it, else the increments
    of the cumulative ``episodes`` column; 1 per row where neither is known."""
    if "new_episodes" in columns:
        weights = np.array([_number(r["new_episodes"]) for r in rows])
    elif "episodes" in columns:
        cumulative = np.array([_number(r["episodes"]) for r in rows])
        weights = np.diff(cumulative, prepend=0.0)
        if not np.all(np.isfinite(weights)) or np.any(weights < 0):
            weights = np.ones(len(rows))
    else:
        weights = np.ones(len(rows))
    return np.where(np.isfinite(weights), weights, 1.0)


def group_runs(runs: list[Run]) -> dict[tuple[str, str], list[Run]]:
    """(task, agent) -> runs, tasks in the paper's order, then alphabetical."""
    groups: dict[tuple[str, str], list[Run]] = {}
    for run in runs:
        groups.setdefault((run.task, run.agent), []).append(run)
    for key, members in groups.items():
        kinds = {r.env_kind for r in members}
        if len(kinds) > 1:
            raise ReportError(f"task {key[0]!r} is both an arena and an Atari game in these runs")
    return dict(sorted(groups.items(), key=lambda kv: (task_rank(kv[0][0]), kv[0][1])))


def task_rank(task: str) -> tuple[int, str]:
    return (TASK_ORDER.index(task), "") if task in TASK_ORDER else (len(TASK_ORDER), task)


# --------------------------------------------------------------------------- aligning curves


def smooth(values: np.ndarray, window: int, weights: np.ndarray | None = None,
           min_weight: float = 0.0) -> np.ndarray:
    """Trailing moving average over the last `window` values (window 1 = unchanged). With
    ``weights`` (the episodes each row's value is the mean of), each window's mean weighs its rows
    by their episodes, and is NaN where the window holds fewer than ``min_weight`` of them."""
    if window <= 1 or len(values) == 0:
        return values.astype(float)
    w = np.ones(len(values)) if weights is None else weights.astype(float)
    weighted = np.cumsum(np.insert(values.astype(float) * w, 0, 0.0))
    total = np.cumsum(np.insert(w, 0, 0.0))
    idx = np.arange(1, len(values) + 1)
    start = np.maximum(idx - window, 0)
    in_window = total[idx] - total[start]
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = (weighted[idx] - weighted[start]) / in_window
    return np.where((in_window >= min_weight) & (in_window > 0), mean, np.nan)


#: the rule under every curve figure (curves_figure's caption; issue 49)
CURVE_RULE = ("Each point is the mean over the last {window} logged intervals, each weighted by the episodes "
              "that finished in it; no point is drawn where those intervals hold fewer than {window} finished "
              "episodes (the first episodes to finish are the short ones, which are not typical of a run).")


def step_grid(runs: list[Run], points: int, until: float | None = None) -> np.ndarray:
    """Evenly spaced live steps from the earliest first step to the latest last step (or to
    ``until``, where the runs went further)."""
    first = min(float(r.steps[0]) for r in runs)
    last = max(float(r.steps[-1]) for r in runs)
    if until is not None:
        last = min(last, float(until))
    if last <= first:
        return np.array([first])
    return np.linspace(first, last, points)


def interpolate_on_grid(run: Run, grid: np.ndarray, smooth_window: int = 1) -> np.ndarray:
    """The run's curve on the grid, smoothed by episode-weighted windows (``smooth``, CURVE_RULE),
    NaN outside the range of its drawn points (no extrapolation)."""
    values = smooth(run.values, smooth_window, run.weights, min_weight=smooth_window if smooth_window > 1 else 0)
    drawn = np.isfinite(values)
    if not drawn.any():
        return np.full(len(grid), np.nan)
    steps, values = run.steps[drawn], values[drawn]
    out = np.interp(grid, steps, values)
    out[(grid < steps[0]) | (grid > steps[-1])] = np.nan
    return out


def aligned_curves(runs: list[Run], grid: np.ndarray, smooth_window: int = 1):
    """(mean, std, count) across runs at each grid point; std is 0 where fewer than 2 runs."""
    stack = np.vstack([interpolate_on_grid(r, grid, smooth_window) for r in runs])
    count = np.isfinite(stack).sum(axis=0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # an all-NaN column is NaN on purpose: no run got there
        mean = np.nanmean(stack, axis=0)
        std = np.where(count >= 2, np.nanstd(stack, axis=0, ddof=1), 0.0)
    return mean, std, count
