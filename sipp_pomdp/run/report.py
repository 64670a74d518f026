"""`sipp-pomdp report`: learning curves and final-performance tables from run directories.

Runs are grouped by (task, agent), read from each run's ``config.yaml``
(``env.name``, ``agent.name``). The curve is ``success_rate`` on arenas and
``episode_return`` (the raw game score) on Atari, from ``metrics.csv``,
against live env steps (replayed steps are not env interactions).

How the numbers are made, so a reader can check them:

- **Common step grid.** Each panel (task) gets one grid of ``--grid-points``
  evenly spaced live-step values from the earliest first logged step to the
  latest last logged step of its runs. Each run is linearly interpolated
  onto the grid points inside its own logged range and is missing (NaN)
  outside it, so a short run never gets extrapolated; the mean and the
  shaded standard deviation at a grid point are over the runs that reached it.
- **Smoothing** (``--smooth N``): a trailing moving average over a run's last
  N logged values, applied before interpolation; the tables never use it.
- **Final performance** of one run: the mean of its metric over the logged
  rows in its last ``--final-fraction`` of live steps (default 10%),
  weighted by the number of episodes finished in each row (``new_episodes``,
  or the increments of the cumulative ``episodes``). Across seeds: the mean, the
  sample standard deviation (ddof=1), and with 3 or more seeds the
  interquartile mean (IQM) with a 95% stratified-bootstrap confidence
  interval over seeds, from rliable (Agarwal et al. 2021:
  ``metrics.aggregate_iqm``, ``library.get_interval_estimates``, 2,000
  resamples, fixed seed). The table lists how far (in live steps) each run went.
- **Probability of improvement** (rliable's ``probability_of_improvement``,
  with its 95% stratified-bootstrap CI): on each task, for every agent that
  has runs beside ``ppo``'s ("P(sipp_replay > ppo)", "P(sil_ppo > ppo)", ...)
  and for ``rnd_sipp`` beside ``rnd``, the chance that a random run of the
  first ends with a higher final value than a random run of the second (ties
  count half).
- **Performance profiles** (rliable's ``create_performance_profile``): for
  each arena task, every agent with 3 or more runs there: the fraction of its
  runs whose final value exceeds tau, with 95% bootstrap bands
  (``profiles.png/.svg``); a panel names the agents it leaves out for too few runs.
- ``--atari``: per game, the RND and RND+SIPP final scores beside the figures
  quoted from the paper, and one learning-curve plot per game, with frames
  (live steps x 4, the frame-skip) on the x-axis.

Every output file is written to a temporary name and renamed into place.
"""

from __future__ import annotations

import contextlib
import csv
import io
import math
import sys
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from sipp_pomdp.atari import game_name
from sipp_pomdp.files import atomic_path, atomic_write
from sipp_pomdp.agent.config import ConfigError, ReplayConfig
from sipp_pomdp.run import provenance
from sipp_pomdp.run.config import ENV_KINDS
from sipp_pomdp.run.diagnostics import diagnostics_tables

# Order of the paper's five tasks; other envs follow alphabetically.
TASK_ORDER = ["goal", "goal_behind_wall", "goal_tunnel", "goal_occluded_tunnel", "goal_on_wall"]

# Quoted from the paper (Chaudhary, Behera, Mondal, "Match or Replay", appendix:
# RND vs RND+SIPP on hard-exploration Atari, about 2 billion frames per run).
# Not measured here.
PAPER_ATARI_SCORES = {  # keyed by the names of sipp_pomdp.atari.SIPP_GAMES
    "Gravitar": {"RND": 3906, "RND+SIPP": 4363},
    "Venture": {"RND": 1859, "RND+SIPP": 1813},
    "Solaris": {"RND": 3282, "RND+SIPP": 3589},
}
PAPER_ATARI_FRAMES = 2_000_000_000
ATARI_FRAME_SKIP = 4
# Preset stem -> the paper's name for the agent.
ATARI_AGENT_LABELS = {"atari_rnd": "RND", "atari_rnd_sipp": "RND+SIPP"}

BOOTSTRAP_RESAMPLES = 2000  # as rliable's own examples for probability of improvement and profiles
CONFIDENCE = 0.95
MIN_RUNS_FOR_PROFILES = 3
#: every other agent on a task is compared with this one: P(agent > ppo)
BASELINE_AGENT = "ppo"
#: (agent, baseline) preset pairs compared besides those with BASELINE_AGENT
IMPROVEMENT_PAIRS = [("rnd_sipp", "rnd")]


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


@dataclass
class Summary:
    """Final performance of one (task, agent) group across seeds."""

    task: str
    agent: str
    env_kind: str
    metric: str
    finals: np.ndarray  # one final value per run
    last_steps: list[int]  # how far each run went, in live steps
    seeds: list
    mean: float
    std: float  # sample std (ddof=1); NaN with one seed
    iqm: float | None = None  # only with >= 3 seeds
    iqm_low: float | None = None
    iqm_high: float | None = None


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


def load_runs(run_dirs) -> list:
    """Every run under ``run_dirs``; runs with nothing to plot yet are skipped with a note."""
    runs = []
    for path in find_run_dirs(run_dirs):
        try:
            runs.append(load_run(path))
        except RunNotReady as exc:
            print(f"report: skipping {path}: {exc}", file=sys.stderr)
    if not runs:
        raise ReportError("no run has anything to report yet (no finished episode in any metrics.csv)")
    return runs


def load_run(path: str | Path) -> Run:
    """Read one run directory's config.yaml and metrics.csv."""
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
    if not keep.any():
        raise RunNotReady(f"{metrics_path}: column {metric!r} has no numbers yet (no episode finished)")
    steps = all_steps[keep]
    order = np.argsort(steps, kind="stable")
    return Run(
        path=path,
        env_kind=env_kind,
        task=_task_name(env_kind, env_name),
        agent=agent_name,
        seed=config.get("seed"),
        metric=metric,
        steps=steps[order],
        values=values[keep][order],
        weights=weights[keep][order],
        last_step=int(np.nanmax(all_steps)),
        commits=tuple(provenance.read_commits(path)),
        replay=replay_rules(agent),
    )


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


def trained_with_markdown(groups: dict[tuple[str, str], list[Run]]) -> str:
    """Per group: the commits and REPLAY rules it was trained with, so that a table cannot
    silently mix the cut-episode REPLAY (draw=segment) with the whole one."""
    lines = ["", "Trained with:", ""]
    for (task, agent), runs in groups.items():
        commits = list(dict.fromkeys(c for r in runs for c in r.commits)) or ["unknown (no provenance.yaml)"]
        rules = sorted({r.replay for r in runs})
        mixed = " **(mixed REPLAY rules)**" if len(rules) > 1 else ""
        lines.append(f"- {task} / {agent}: commit {', '.join(commits)}; replay {'; '.join(rules)}{mixed}")
    return "\n".join(lines) + "\n"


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
    return dict(sorted(groups.items(), key=lambda kv: (_task_rank(kv[0][0]), kv[0][1])))


def _task_rank(task: str) -> tuple[int, str]:
    return (TASK_ORDER.index(task), "") if task in TASK_ORDER else (len(TASK_ORDER), task)


# --------------------------------------------------------------------------- numbers


def smooth(values: np.ndarray, window: int) -> np.ndarray:
    """Trailing moving average over the last `window` values (window 1 = unchanged)."""
    if window <= 1 or len(values) == 0:
        return values.astype(float)
    csum = np.cumsum(np.insert(values.astype(float), 0, 0.0))
    idx = np.arange(1, len(values) + 1)
    start = np.maximum(idx - window, 0)
    return (csum[idx] - csum[start]) / (idx - start)


def step_grid(runs: list[Run], points: int) -> np.ndarray:
    """Evenly spaced live steps from the earliest first step to the latest last step."""
    first = min(float(r.steps[0]) for r in runs)
    last = max(float(r.steps[-1]) for r in runs)
    if last <= first:
        return np.array([first])
    return np.linspace(first, last, points)


def interpolate_on_grid(run: Run, grid: np.ndarray, smooth_window: int = 1) -> np.ndarray:
    """The run's curve on the grid, NaN outside its own logged range (no extrapolation)."""
    values = smooth(run.values, smooth_window)
    out = np.interp(grid, run.steps, values)
    out[(grid < run.steps[0]) | (grid > run.steps[-1])] = np.nan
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


def final_value(run: Run, fraction: float) -> float:
    """Episode-weighted mean of the metric over the run's last `fraction` of live steps."""
    cutoff = run.last_step * (1.0 - fraction)
    window = run.steps >= cutoff
    if not window.any():  # sparse log: fall back to the last logged value
        return float(run.values[-1])
    w = run.weights[window]
    if w.sum() <= 0:
        return float(np.mean(run.values[window]))
    return float(np.average(run.values[window], weights=w))


def interquartile_mean(x: np.ndarray) -> float:
    from rliable import metrics  # here: ~0.7 s of scipy; --help imports this module

    return float(metrics.aggregate_iqm(np.asarray(x, dtype=float).reshape(-1, 1)))


@contextlib.contextmanager
def _seeded_numpy(seed: int):
    """NumPy's global RNG seeded for the block, then restored: rliable's StratifiedBootstrap draws
    its resamples with ``np.random.choice`` (its ``update_indices``) whatever ``random_state``
    says, so without this every ``report`` printed slightly different CIs."""
    state = np.random.get_state()
    np.random.seed(seed)
    try:
        yield
    finally:
        np.random.set_state(state)


def _interval(score_dict: dict, func, seed: int) -> tuple[float, float, float]:
    """rliable's point estimate and 95% stratified-bootstrap CI of ``func`` over ``score_dict``'s
    one entry -> (point, low, high)."""
    from rliable import library as rly  # here: ~1.4 s (arch, scipy); --help imports this module

    with warnings.catch_warnings(), _seeded_numpy(seed):  # arch warns about degenerate resamples of tiny samples
        warnings.simplefilter("ignore")
        points, intervals = rly.get_interval_estimates(
            score_dict, lambda *scores: np.array([func(*scores)]), reps=BOOTSTRAP_RESAMPLES,
            confidence_interval_size=CONFIDENCE, random_state=np.random.RandomState(seed))
    (key,) = score_dict
    return float(points[key][0]), float(intervals[key][0, 0]), float(intervals[key][1, 0])


def iqm_confidence_interval(x: np.ndarray, seed: int = 0) -> tuple[float, float]:
    """95% stratified-bootstrap CI of the IQM over seeds (rliable)."""
    from rliable import metrics  # here: ~0.7 s of scipy; --help imports this module

    x = np.asarray(x, dtype=float)
    if np.all(x == x[0]):  # bootstrap of a constant is that constant
        return float(x[0]), float(x[0])
    _, low, high = _interval({"x": x.reshape(-1, 1)}, metrics.aggregate_iqm, seed)
    return low, high


@dataclass
class Improvement:
    """P(agent > baseline) on one task, from each group's final values."""

    task: str
    agent: str
    baseline: str
    label: str  # e.g. "P(sipp_replay > ppo)"
    runs: tuple[int, int]
    probability: float
    low: float
    high: float


def probability_of_improvement(task: str, agent: "Summary", baseline: "Summary", label: str,
                               seed: int = 0) -> Improvement:
    """rliable's probability of improvement of ``agent`` over ``baseline`` with its 95% CI."""
    from rliable import metrics  # here: ~0.7 s of scipy; --help imports this module

    pair = (agent.finals.reshape(-1, 1).astype(float), baseline.finals.reshape(-1, 1).astype(float))
    point, low, high = _interval({"pair": pair}, metrics.probability_of_improvement, seed)
    return Improvement(task, agent.agent, baseline.agent, label, (len(agent.finals), len(baseline.finals)),
                       point, low, high)


def improvement_pairs(agents: list[str]) -> list[tuple[str, str]]:
    """(agent, baseline) pairs among one task's ``agents``: every agent against BASELINE_AGENT, then the
    IMPROVEMENT_PAIRS present."""
    pairs = [(a, BASELINE_AGENT) for a in agents if a != BASELINE_AGENT and BASELINE_AGENT in agents]
    return pairs + [(a, b) for a, b in IMPROVEMENT_PAIRS if a in agents and b in agents and (a, b) not in pairs]


def improvements(summaries: list["Summary"]) -> list[Improvement]:
    """P(agent > baseline), labelled with the agents' names, for every pair of ``improvement_pairs`` on
    every task."""
    by_key = {(s.task, s.agent): s for s in summaries}
    out = []
    for task in dict.fromkeys(s.task for s in summaries):
        agents = [s.agent for s in summaries if s.task == task]
        for agent, baseline in improvement_pairs(agents):
            out.append(probability_of_improvement(task, by_key[task, agent], by_key[task, baseline],
                                                  f"P({agent} > {baseline})"))
    return out


def summarize(task: str, agent: str, runs: list[Run], final_fraction: float) -> Summary:
    finals = np.array([final_value(r, final_fraction) for r in runs])
    summary = Summary(
        task=task,
        agent=agent,
        env_kind=runs[0].env_kind,
        metric=runs[0].metric,
        finals=finals,
        last_steps=[r.last_step for r in runs],
        seeds=[r.seed for r in runs],
        mean=float(finals.mean()),
        std=float(finals.std(ddof=1)) if len(finals) >= 2 else math.nan,
    )
    if len(finals) >= 3:
        summary.iqm = interquartile_mean(finals)
        summary.iqm_low, summary.iqm_high = iqm_confidence_interval(finals)
    return summary


# --------------------------------------------------------------------------- writing


def _atomic_savefig(fig, path: Path) -> None:
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format=path.suffix.lstrip("."), dpi=200, bbox_inches="tight")


def _csv_text(header: list[str], rows: list[list]) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    return buf.getvalue()


def format_steps(steps: float) -> str:
    """1234567 -> '1.23M', 20000 -> '20k'."""
    steps = float(steps)
    for scale, unit in ((1e9, "B"), (1e6, "M"), (1e3, "k")):
        if abs(steps) >= scale:
            return f"{steps / scale:.3g}{unit}"
    return f"{steps:.0f}"


def _fmt(x: float | None, digits: int) -> str:
    if x is None or not math.isfinite(x):
        return "–"
    return f"{x:.{digits}f}"


def _digits(metric: str) -> int:
    return 3 if metric == "success_rate" else 1


def markdown_table(header: list[str], rows: list[list], notes: list[str]) -> str:
    """A Markdown table with a line per row, then the notes, one paragraph each."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(cell) for cell in row) + " |" for row in rows]
    for note in notes:
        lines += ["", note]
    return "\n".join(lines) + "\n"


def final_table_markdown(summaries: list[Summary], final_fraction: float) -> str:
    rows = []
    for s in summaries:
        d = _digits(s.metric)
        iqm = "–" if s.iqm is None else f"{s.iqm:.{d}f} [{s.iqm_low:.{d}f}, {s.iqm_high:.{d}f}]"
        rows.append([s.task, s.agent, s.metric, len(s.finals), ", ".join(format_steps(x) for x in s.last_steps),
                     _fmt(s.mean, d), _fmt(s.std, d), iqm])
    return markdown_table(
        ["task", "agent", "metric", "seeds", "live steps per run", "final mean", "std", "IQM [95% CI]"], rows,
        [f"Final = episode-weighted mean of the metric over each run's last {final_fraction:.0%} of live steps. "
         "std = sample standard deviation across seeds (ddof=1). IQM (3+ seeds) = 25%-trimmed mean across seeds, "
         f"with a {CONFIDENCE:.0%} stratified-bootstrap CI over seeds (rliable, {BOOTSTRAP_RESAMPLES} resamples). "
         "Live steps count env interactions only (replayed steps excluded)."])


def improvements_markdown(found: list[Improvement]) -> str:
    """One line per task and pair: P(sipp_replay > ppo) = p [low, high]."""
    if not found:
        return ""
    lines = ["", "Probability of improvement:", ""]
    for imp in found:
        lines.append(f"- {imp.task}: {imp.label} = {imp.probability:.2f} [{imp.low:.2f}, {imp.high:.2f}] "
                     f"({imp.agent}: {imp.runs[0]} runs, {imp.baseline}: {imp.runs[1]} runs)")
    lines += ["", "The chance that a random run of the first agent ends higher than a random run of the second "
              f"(ties count half), with a {CONFIDENCE:.0%} stratified-bootstrap CI over runs (rliable, "
              f"{BOOTSTRAP_RESAMPLES} resamples)."]
    return "\n".join(lines) + "\n"


def improvements_csv(found: list[Improvement]) -> str:
    header = ["task", "agent", "baseline", "label", "agent_runs", "baseline_runs", "probability", "ci_low", "ci_high"]
    return _csv_text(header, [[i.task, i.agent, i.baseline, i.label, i.runs[0], i.runs[1], repr(i.probability),
                               repr(i.low), repr(i.high)] for i in found])


def final_table_csv(summaries: list[Summary], final_fraction: float) -> str:
    header = [
        "task", "agent", "env_kind", "metric", "seeds", "mean", "std", "iqm", "iqm_ci_low", "iqm_ci_high",
        "live_steps_min", "live_steps_max", "live_steps_per_run", "seed_values", "final_fraction",
    ]
    rows = []
    for s in summaries:
        rows.append([
            s.task, s.agent, s.env_kind, s.metric, len(s.finals), repr(s.mean), _csv_num(s.std),
            _csv_num(s.iqm), _csv_num(s.iqm_low), _csv_num(s.iqm_high),
            min(s.last_steps), max(s.last_steps), ";".join(str(x) for x in s.last_steps),
            ";".join(str(x) for x in s.seeds), final_fraction,
        ])
    return _csv_text(header, rows)


def runs_table_csv(groups: dict[tuple[str, str], list[Run]], final_fraction: float) -> str:
    header = ["task", "agent", "seed", "metric", "final", "last_live_step", "run_dir", "commits", "replay"]
    rows = [
        [r.task, r.agent, r.seed, r.metric, repr(final_value(r, final_fraction)), r.last_step, str(r.path),
         ";".join(r.commits), r.replay]
        for runs in groups.values()
        for r in runs
    ]
    return _csv_text(header, rows)


def _csv_num(x: float | None) -> str:
    return "" if x is None or not math.isfinite(x) else repr(float(x))


# --------------------------------------------------------------------------- figures


def _paper_style():
    import matplotlib  # here: ~0.4 s with pyplot; --help imports this module

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # after use("Agg")

    plt.rcParams.update({
        "font.family": "serif",
        "font.size": 9,
        "axes.titlesize": 10,
        "axes.labelsize": 9,
        "legend.fontsize": 9,
        "axes.spines.top": False,
        "axes.spines.right": False,
        "axes.grid": True,
        "grid.alpha": 0.3,
        "grid.linewidth": 0.5,
        "lines.linewidth": 1.5,
        "svg.fonttype": "none",
    })
    return plt


def _agent_colors(agents: list[str]) -> dict[str, str]:
    palette = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"]
    return {a: palette[i % len(palette)] for i, a in enumerate(sorted(agents))}


def _step_formatter():
    from matplotlib.ticker import FuncFormatter  # here: as _paper_style

    return FuncFormatter(lambda x, _pos: format_steps(x) if x else "0")


def plot_curves(
    groups: dict[tuple[str, str], list[Run]],
    out_stem: Path,
    smooth_window: int = 1,
    grid_points: int = 200,
    x_scale: float = 1.0,
    x_label: str = "live env steps",
    labels: dict[str, str] | None = None,
) -> list[Path]:
    """One panel per task, agents overlaid, mean +- std across seeds; writes PNG and SVG."""
    plt = _paper_style()
    tasks = list(dict.fromkeys(task for task, _ in groups))
    agents = list(dict.fromkeys(agent for _, agent in groups))
    colors = _agent_colors(agents)
    labels = labels or {}
    ncols = min(len(tasks), 5)
    nrows = math.ceil(len(tasks) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(2.8 * ncols, 2.4 * nrows), squeeze=False)
    for ax in axes.flat[len(tasks):]:
        ax.set_visible(False)
    for ax, task in zip(axes.flat, tasks):
        task_runs = [r for (t, _), runs in groups.items() if t == task for r in runs]
        grid = step_grid(task_runs, grid_points)
        metric = task_runs[0].metric
        for (t, agent), runs in groups.items():
            if t != task:
                continue
            mean, std, _count = aligned_curves(runs, grid, smooth_window)
            low, high = mean - std, mean + std
            if metric == "success_rate":
                low, high = np.clip(low, 0, 1), np.clip(high, 0, 1)
            x = grid * x_scale
            label = f"{labels.get(agent, agent)} (n={len(runs)})"
            ax.plot(x, mean, color=colors[agent], label=label)
            ax.fill_between(x, low, high, color=colors[agent], alpha=0.2, linewidth=0)
        ax.set_title(task.replace("_", " "))
        ax.set_xlabel(x_label)
        ax.xaxis.set_major_formatter(_step_formatter())
        if metric == "success_rate":
            ax.set_ylim(-0.02, 1.02)
            ax.set_ylabel("success rate")
        else:
            ax.set_ylabel("score")
        ax.legend(loc="best", frameon=False)
    fig.tight_layout()
    written = []
    for suffix in (".png", ".svg"):
        path = out_stem.with_suffix(suffix)
        _atomic_savefig(fig, path)
        written.append(path)
    plt.close(fig)
    return written


def plot_performance_profiles(summaries: list[Summary], stem: Path) -> list[Path]:
    """One panel per arena task, with every agent that has >= MIN_RUNS_FOR_PROFILES runs there: the
    fraction of its runs whose final success rate exceeds tau, with rliable's 95% bootstrap bands;
    the agents with fewer runs are named under the panel. -> files."""
    tasks: dict[str, list[Summary]] = {}
    too_few: dict[str, list[str]] = {}
    for s in summaries:
        if s.env_kind == "arena":
            enough = len(s.finals) >= MIN_RUNS_FOR_PROFILES
            (tasks if enough else too_few).setdefault(s.task, []).append(s if enough else s.agent)
    if not tasks:
        return []
    from rliable import library as rly  # here: ~1.4 s (arch, scipy); --help imports this module

    plt = _paper_style()
    taus = np.linspace(0.0, 1.0, 101)
    order = sorted(tasks, key=_task_rank)
    colors = _agent_colors(sorted({s.agent for group in tasks.values() for s in group}))
    fig, axes = plt.subplots(1, len(order), figsize=(3.6 * len(order), 3.0), squeeze=False)
    for ax, task in zip(axes[0], order):
        scores = {s.agent: s.finals.reshape(-1, 1).astype(float) for s in tasks[task]}
        with warnings.catch_warnings(), _seeded_numpy(0):
            warnings.simplefilter("ignore")
            profiles, bands = rly.create_performance_profile(scores, taus, reps=2000)
        for agent in scores:
            ax.plot(taus, profiles[agent], color=colors[agent], label=f"{agent} ({len(scores[agent])} runs)")
            ax.fill_between(taus, bands[agent][0], bands[agent][1], color=colors[agent], alpha=0.2, lw=0)
        ax.set_title(task)
        left_out = too_few.get(task)
        ax.set_xlabel(r"final success rate $\tau$" + (f"\n(fewer than {MIN_RUNS_FOR_PROFILES} runs, not shown: "
                                                       f"{', '.join(left_out)})" if left_out else ""))
        ax.set_ylim(0, 1.02)
        ax.legend(loc="upper right", fontsize="small")  # each panel: its agents may differ
    axes[0][0].set_ylabel(r"fraction of runs with final $> \tau$")
    fig.tight_layout()
    written = []
    for ext in ("png", "svg"):
        path = stem.with_suffix(f".{ext}")
        _atomic_savefig(fig, path)
        written.append(path)
    plt.close(fig)
    return written


# --------------------------------------------------------------------------- the two reports


def make_report(run_dirs: list[str | Path], out: str | Path, smooth_window: int = 1,
                grid_points: int = 200, final_fraction: float = 0.1) -> list[Path]:
    """Curves (curves.png/.svg), tables (final.md, final.csv, runs.csv), and where the runs allow,
    the probability of improvement (in final.md, improvement.csv) and performance profiles
    (profiles.png/.svg) in `out`."""
    out = Path(out)
    runs = load_runs(run_dirs)
    groups = group_runs(runs)
    summaries = [summarize(task, agent, members, final_fraction) for (task, agent), members in groups.items()]
    found = improvements(summaries)
    written = plot_curves(groups, out / "curves", smooth_window, grid_points)
    written += plot_performance_profiles(summaries, out / "profiles")
    outputs = [
        ("final.md", final_table_markdown(summaries, final_fraction) + improvements_markdown(found)
         + trained_with_markdown(groups)),
        ("final.csv", final_table_csv(summaries, final_fraction)),
        ("runs.csv", runs_table_csv(groups, final_fraction)),
    ]
    if found:
        outputs.append(("improvement.csv", improvements_csv(found)))
    replay = diagnostics_tables(runs)  # REPLAY's own numbers, for the runs that have it
    if replay is not None:
        outputs += [("replay.md", replay[0]), ("replay.csv", replay[1])]
    for name, text in outputs:
        atomic_write(out / name, text)
        written.append(out / name)
    return written


def atari_label(agent: str) -> str:
    return ATARI_AGENT_LABELS.get(agent, agent)


def atari_table_markdown(summaries: list[Summary], final_fraction: float) -> str:
    rows = []
    for s in summaries:
        label = atari_label(s.agent)
        paper = PAPER_ATARI_SCORES.get(s.task, {}).get(label)
        rows.append([s.task, label, len(s.finals), _fmt(s.mean, 1), _fmt(s.std, 1),
                     ", ".join(format_steps(x * ATARI_FRAME_SKIP) for x in s.last_steps),
                     "–" if paper is None else paper,
                     "–" if paper is None else "~" + format_steps(PAPER_ATARI_FRAMES)])
    return markdown_table(
        ["game", "agent", "seeds", "score mean", "std", "frames used per run", "paper score (quoted)",
         "paper frames (quoted)"], rows,
        ["Scores: raw game score of full episodes; final = episode-weighted mean over each run's last "
         f"{final_fraction:.0%} of live steps; std = sample standard deviation across seeds (ddof=1). "
         f"Frames = live steps x {ATARI_FRAME_SKIP} (frame-skip).",
         "The paper columns are **quoted from the paper** (Chaudhary, Behera, Mondal, \"Match or Replay\", "
         "appendix: RND vs RND+SIPP, about 2 billion frames per run); they were not measured here."])


def atari_table_csv(summaries: list[Summary], final_fraction: float) -> str:
    header = [
        "game", "agent", "preset", "seeds", "score_mean", "score_std", "frames_min", "frames_max",
        "frames_per_run", "paper_score_quoted", "paper_frames_quoted", "final_fraction",
    ]
    rows = []
    for s in summaries:
        label = atari_label(s.agent)
        paper = PAPER_ATARI_SCORES.get(s.task, {}).get(label)
        frames = [x * ATARI_FRAME_SKIP for x in s.last_steps]
        rows.append([
            s.task, label, s.agent, len(s.finals), repr(s.mean), _csv_num(s.std), min(frames), max(frames),
            ";".join(str(f) for f in frames), "" if paper is None else paper,
            "" if paper is None else PAPER_ATARI_FRAMES, final_fraction,
        ])
    return _csv_text(header, rows)


def make_atari_report(run_dirs: list[str | Path], out: str | Path, smooth_window: int = 1,
                      grid_points: int = 200, final_fraction: float = 0.1) -> list[Path]:
    """atari.md / atari.csv beside the paper's figures, and atari_<Game>.png/.svg per game."""
    out = Path(out)
    runs = load_runs(run_dirs)
    not_atari = [r.path for r in runs if r.env_kind != "atari"]
    if not_atari:
        raise ReportError(f"--atari takes Atari runs only; these are arena runs: {', '.join(map(str, not_atari))}")
    # RND before RND+SIPP, as in the paper's table.
    groups = group_runs(runs)
    order = {a: i for i, a in enumerate(ATARI_AGENT_LABELS)}
    groups = dict(sorted(groups.items(), key=lambda kv: (kv[0][0], order.get(kv[0][1], len(order)), kv[0][1])))
    summaries = [summarize(task, agent, members, final_fraction) for (task, agent), members in groups.items()]
    written = []
    for game in dict.fromkeys(task for task, _ in groups):
        game_groups = {k: v for k, v in groups.items() if k[0] == game}
        written += plot_curves(game_groups, out / f"atari_{game}", smooth_window, grid_points,
                               x_scale=ATARI_FRAME_SKIP, x_label="frames", labels=ATARI_AGENT_LABELS)
    for name, text in (
        ("atari.md", atari_table_markdown(summaries, final_fraction)),
        ("atari.csv", atari_table_csv(summaries, final_fraction)),
        ("runs.csv", runs_table_csv(groups, final_fraction)),
    ):
        atomic_write(out / name, text)
        written.append(out / name)
    return written
