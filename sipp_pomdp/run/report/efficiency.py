"""Sample efficiency: how soon each agent learns, beside where it ends (``stats``' final values).

Why: on a task that every agent learns within the budget (goal_occluded_tunnel at 1M live steps),
final success saturates at 1.0, and the probability of improvement on it is a tie whatever the
learning speed. The paper's claim for REPLAY is read off its learning curves (its Figure 9), so
the report measures the curves too, per run:

- **area under the curve (AUC)**: the mean of the metric over a window of live steps, the trapezoid
  rule on the run's logged rows (unsmoothed), linearly interpolated at the window's ends. The window
  is the same for every run of a task: from the latest first scored row to the earliest last one,
  so a run that went further, or an unfinished one, is not favoured. 1.0 is success from the
  window's first step; a run that jumps from 0 to 1 at live step s scores about 1 - s / window.
- **live steps to a success rate** (success-rate tasks only): the first logged row at which the
  success rate over the trailing rows holding at least ``TRAILING_EPISODES`` finished episodes
  reached each of ``THRESHOLDS``. Whole rows are taken, so the order of the episodes inside one
  logging interval (which metrics.csv does not keep) does not matter; "–" is never reached.

Across seeds the AUC is summarised as the final values are (mean, std, IQM with its CI), and the
probability of improvement is given on it for the same pairs of agents.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sipp_pomdp.run.report.runs import Run
from sipp_pomdp.run.report.stats import Summary, summarize_values

TRAILING_EPISODES = 50
THRESHOLDS = (0.5, 0.9)


@dataclass
class Efficiency:
    """One (task, agent) group: the AUC across seeds and each run's live steps to the thresholds."""

    auc: Summary  # its ``finals`` are the runs' AUCs
    window: tuple[float, float]  # the live steps the AUC is taken over
    reached: list[dict[float, int | None]]  # per run: threshold -> live steps (None: never)


def task_window(runs: list[Run]) -> tuple[float, float]:
    """The live steps that every run of a task has scored rows on: (latest first, earliest last)."""
    low = max(float(r.steps[0]) for r in runs)
    high = min(float(r.steps[-1]) for r in runs)
    return low, max(low, high)


def area_under_curve(run: Run, low: float, high: float) -> float:
    """Mean of the run's metric over live steps [low, high] (trapezoid rule on its logged rows)."""
    if high <= low:
        return float(np.interp(low, run.steps, run.values))
    inside = run.steps[(run.steps > low) & (run.steps < high)]
    x = np.concatenate([[low], inside, [high]])
    y = np.interp(x, run.steps, run.values)
    return float(np.sum((y[1:] + y[:-1]) * np.diff(x)) / 2 / (high - low))


def steps_to_success(run: Run, threshold: float, episodes: int = TRAILING_EPISODES) -> int | None:
    """Live steps of the first row whose trailing rows (the fewest holding ``episodes`` finished
    episodes) succeeded in at least ``threshold`` of them; None if no row did."""
    counts = np.cumsum(run.weights)
    wins = np.cumsum(run.values * run.weights)
    before = np.searchsorted(counts, counts - episodes, side="right")  # rows before the trailing ones
    counts0, wins0 = np.concatenate([[0.0], counts]), np.concatenate([[0.0], wins])
    n = counts - counts0[before]
    rate = (wins - wins0[before]) / np.maximum(n, 1e-12)
    hit = np.flatnonzero((counts >= episodes) & (rate >= threshold - 1e-9))
    return int(run.steps[hit[0]]) if hit.size else None


def efficiencies(groups: dict[tuple[str, str], list[Run]]) -> list[Efficiency]:
    """An ``Efficiency`` per group, each task's runs on that task's common window."""
    windows = {task: task_window([r for (t, _), members in groups.items() if t == task for r in members])
               for task, _ in groups}
    out = []
    for (task, agent), runs in groups.items():
        low, high = windows[task]
        aucs = np.array([area_under_curve(r, low, high) for r in runs])
        success = runs[0].metric == "success_rate"
        reached = [{t: steps_to_success(r, t) for t in THRESHOLDS} if success else {} for r in runs]
        out.append(Efficiency(summarize_values(task, agent, runs, aucs), (low, high), reached))
    return out
