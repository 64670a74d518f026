"""Across tasks, with rliable: each agent's IQM of normalised final scores with its stratified-bootstrap
CI, and P(agent > baseline) over all tasks (Agarwal et al. 2021, the paper's Figure 7 and 8 claims).

A run's final score on task t is normalised as (x - random_t) / (best_t - random_t): random_t is a
uniform random policy's score on t (``evaluate random --output FILE.json``), best_t the best final
score of any run on t in the report, so random = 0 and the best run = 1. rliable needs the same
number of runs of an agent on every task: an agent is aggregated over the tasks where it has runs
only if it has them on all of the report's tasks, with as many runs on each as its fewest (the
first seeds by seed number); the table says how many. Per-task P() stay in final.md, descriptive.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sipp_pomdp.run.report.runs import ReportError
from sipp_pomdp.run.report.stats import BOOTSTRAP_RESAMPLES, Summary, _interval, improvement_pairs
from sipp_pomdp.run.report.tables import csv_text, fmt, markdown_table


@dataclass
class Aggregate:
    agent: str
    tasks: int
    runs_per_task: int
    iqm: float
    low: float
    high: float
    scores: np.ndarray  # (runs, tasks), normalised


@dataclass
class AcrossTasks:
    label: str
    probability: float
    low: float
    high: float
    runs_per_task: tuple[int, int]


def read_random_scores(paths: list[str | Path]) -> dict[str, dict[str, float]]:
    """Task name -> the random policy's score per metric (``success_rate`` where the env reports success,
    ``episode_return``), from ``evaluate random --output`` JSON files."""
    scores = {}
    for path in paths:
        path = Path(path)
        files = sorted(path.glob("*.json")) if path.is_dir() else [path]
        if not files:
            raise ReportError(f"--random {path}: no .json files of `evaluate random --output`")
        for f in files:
            try:
                summary = json.loads(f.read_text())["summary"]
                scores[str(summary["env"])] = {"episode_return": float(summary["mean_return"]),
                                               **({"success_rate": float(summary["success_rate"])}
                                                  if summary.get("success_rate") is not None else {})}
            except (OSError, ValueError, KeyError, TypeError) as exc:
                raise ReportError(f"--random {f}: not an `evaluate --output` file ({exc!r})") from None
    return scores


def _matrix(summary: Summary, runs: int) -> np.ndarray:
    order = np.argsort([s if s is not None else 0 for s in summary.seeds], kind="stable")[:runs]
    return summary.finals[order]


def aggregate(summaries: list[Summary], random: dict[str, dict[str, float]], seed: int = 0
              ) -> tuple[list[Aggregate], list[AcrossTasks], dict[str, float], list[str]]:
    """-> (each agent's IQM of normalised scores, P(agent > baseline) over all tasks, (random_t, best_t) per
    task, notes: the agents and tasks left out, and why)."""
    from rliable import metrics  # here: ~0.7 s of scipy; --help imports this module

    metric = {s.task: s.metric for s in summaries}
    tasks = list(metric)
    notes = []
    missing = [t for t in tasks if metric[t] not in random.get(t, {})]
    if missing:
        notes.append("no random score for " + ", ".join(missing) + ": left out of the aggregate")
        tasks = [t for t in tasks if t not in missing]
    random = {t: random[t][metric[t]] for t in tasks}
    by_key = {(s.task, s.agent): s for s in summaries}
    best = {t: max(float(np.max(s.finals)) for s in summaries if s.task == t) for t in tasks}
    agents = list(dict.fromkeys(s.agent for s in summaries))
    matrices = {}
    for agent in agents:
        absent = [t for t in tasks if (t, agent) not in by_key]
        if absent or not tasks:
            notes.append(f"{agent}: no runs on {', '.join(absent)}; not aggregated")
            continue
        runs = min(len(by_key[t, agent].finals) for t in tasks)
        matrices[agent] = np.stack([_matrix(by_key[t, agent], runs) for t in tasks], axis=1)  # (runs, tasks)

    flat = [t for t in tasks if best[t] <= random[t]]
    if flat:
        notes.append("no run beats the random policy on " + ", ".join(flat)
                     + ": there the normalised score is final - random (a span of 1)")

    def normalised(m: np.ndarray) -> np.ndarray:
        low = np.array([random[t] for t in tasks])
        span = np.array([best[t] for t in tasks]) - low
        return (m - low) / np.where(span > 0, span, 1.0)

    out = []
    for agent, m in matrices.items():  # rliable's IQM and CI, as final.md's per task (stats._interval)
        scores = normalised(m)
        point, low, high = _interval({agent: scores}, metrics.aggregate_iqm, seed)
        out.append(Aggregate(agent, len(tasks), m.shape[0], point, low, high, scores))
    pairs = []
    for agent, baseline in improvement_pairs(list(matrices)):
        point, low, high = _interval({"pair": (matrices[agent], matrices[baseline])},
                                     metrics.probability_of_improvement, seed)
        pairs.append(AcrossTasks(f"P({agent} > {baseline})", point, low, high,
                                 (matrices[agent].shape[0], matrices[baseline].shape[0])))
    return out, pairs, {t: (random[t], best[t]) for t in tasks}, notes


def aggregate_markdown(found: list[Aggregate], pairs: list[AcrossTasks], bounds: dict[str, tuple[float, float]],
                       notes: list[str]) -> str:
    rows = [[a.agent, a.tasks, a.runs_per_task, f"{fmt(a.iqm, 3)} [{fmt(a.low, 3)}, {fmt(a.high, 3)}]"]
            for a in found]
    text = markdown_table(
        ["agent", "tasks", "runs per task", "IQM of normalised final scores [95% CI]"], rows,
        ["Normalised per task: (final - random) / (best - random), random = a uniform random policy's "
         "score (evaluate random), best = the best final score of any run on that task in this report.",
         "IQM over every run of every task; 95% stratified-bootstrap CI over runs within tasks (rliable, "
         f"{BOOTSTRAP_RESAMPLES} resamples)."])
    if pairs:
        text += "\n" + markdown_table(
            ["comparison over all tasks", "runs per task", "probability [95% CI]"],
            [[p.label, f"{p.runs_per_task[0]} vs {p.runs_per_task[1]}",
              f"{fmt(p.probability, 2)} [{fmt(p.low, 2)}, {fmt(p.high, 2)}]"] for p in pairs],
            ["P(X > Y): the chance that a run of X beats a run of Y on a task, averaged over the tasks "
             "(rliable's probability_of_improvement); per-task values are in final.md, descriptive only."])
    text += "\n" + markdown_table(["task", "random", "best"], [[t, fmt(r, 3), fmt(b, 3)]
                                                              for t, (r, b) in bounds.items()], [])
    if notes:
        text += "\n" + "\n".join(f"- {n}" for n in notes) + "\n"
    return text


def aggregate_csv(found: list[Aggregate], pairs: list[AcrossTasks]) -> str:
    rows = [["iqm", a.agent, a.tasks, a.runs_per_task, a.iqm, a.low, a.high] for a in found]
    rows += [["probability", p.label, "", f"{p.runs_per_task[0]};{p.runs_per_task[1]}", p.probability, p.low,
              p.high] for p in pairs]
    return csv_text(["statistic", "agent", "tasks", "runs_per_task", "value", "low", "high"], rows)
