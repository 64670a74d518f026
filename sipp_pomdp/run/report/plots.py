"""The report's figures, with matplotlib: learning curves (mean +- std across seeds) and rliable's
performance profiles, each written as PNG and SVG."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np

from sipp_pomdp.files import atomic_path
from sipp_pomdp.run.report.runs import CURVE_RULE, PAPER_BUDGETS, Run, aligned_curves, step_grid, task_rank
from sipp_pomdp.run.report.stats import Summary, seeded_numpy
from sipp_pomdp.run.report.tables import format_steps

MIN_RUNS_FOR_PROFILES = 3


def _save(plt, fig, stem: Path) -> list[Path]:
    """The figure laid out and written atomically as ``stem``.png and .svg, then closed -> the files."""
    fig.tight_layout()
    written = []
    for suffix in (".png", ".svg"):
        path = stem.with_suffix(suffix)
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=path.suffix.lstrip("."), dpi=200, bbox_inches="tight")
        written.append(path)
    plt.close(fig)
    return written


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


def plot_curves(groups: dict[tuple[str, str], list[Run]], out_stem: Path, smooth_window: int = 1,
                grid_points: int = 200, **options) -> list[Path]:
    """The learning curves of ``curves_figure`` written as ``out_stem``.png and .svg -> the files."""
    plt, fig = curves_figure(groups, smooth_window, grid_points, **options)
    return _save(plt, fig, out_stem)


def curves_figure(
    groups: dict[tuple[str, str], list[Run]],
    smooth_window: int = 1,
    grid_points: int = 200,
    x_scale: float = 1.0,
    x_label: str = "live env steps",
    labels: dict[str, str] | None = None,
    until: float | None = None,
):
    """One panel per task, agents overlaid, mean +- std across seeds, each panel's legend under
    it -> (pyplot, figure). ``until``: draw only the live steps up to it (all the grid's points
    inside them), to show where agents that end alike part on the way there."""
    plt = _paper_style()
    tasks = list(dict.fromkeys(task for task, _ in groups))
    agents = list(dict.fromkeys(agent for _, agent in groups))
    colors = _agent_colors(agents)
    labels = labels or {}
    ncols = min(len(tasks), 5)
    nrows = math.ceil(len(tasks) / ncols)
    legend_height = 0.5 + 0.17 * len(agents)  # inches under each row for its panels' legends
    fig, axes = plt.subplots(nrows, ncols, figsize=(2.8 * ncols, (2.4 + legend_height) * nrows), squeeze=False)
    for ax in axes.flat[len(tasks):]:
        ax.set_visible(False)
    for ax, task in zip(axes.flat, tasks):
        task_runs = [r for (t, _), runs in groups.items() if t == task for r in runs]
        grid = step_grid(task_runs, grid_points, until)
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
        ax.set_title(panel_title(task, max(r.last_step for r in task_runs), until))
        ax.set_xlabel(x_label)
        ax.xaxis.set_major_formatter(_step_formatter())
        if metric == "success_rate":
            ax.set_ylim(-0.02, 1.02)
            ax.set_ylabel("success rate")
        else:
            ax.set_ylabel("score")
        # under the axis, not on it: "best" still put it across the curves where they cross
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.22), frameon=False)
    fig.text(0.5, 0.0, curve_caption(smooth_window), ha="center", va="top", fontsize=7, wrap=True)
    return plt, fig


def panel_title(task: str, last_step: int, until: float | None = None) -> str:
    """The task's name; for one of the paper's arena tasks whose runs stop short of Figure 9's
    x-axis, with how far they got, e.g. 'goal occluded tunnel (1M of the paper's 2M)'."""
    title = task.replace("_", " ")
    paper = PAPER_BUDGETS.get(task)
    if until is None and paper is not None and last_step < 0.98 * paper:
        title += f"\n({format_steps(round(last_step, -4))} of the paper's {format_steps(paper)})"
    return title


def curve_caption(smooth_window: int) -> str:
    """The smoothing rule the curves were drawn with, stated under the figure."""
    if smooth_window <= 1:
        return "Each point is one logged interval: the mean over the episodes that finished in it."
    return CURVE_RULE.format(window=smooth_window)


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
    order = sorted(tasks, key=task_rank)
    colors = _agent_colors(sorted({s.agent for group in tasks.values() for s in group}))
    fig, axes = plt.subplots(1, len(order), figsize=(3.6 * len(order), 3.0), squeeze=False)
    for ax, task in zip(axes[0], order):
        scores = {s.agent: s.finals.reshape(-1, 1).astype(float) for s in tasks[task]}
        with warnings.catch_warnings(), seeded_numpy(0):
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
    return _save(plt, fig, stem)
