"""The numbers of a report, with rliable: each run's final value, and across seeds the mean, std,
IQM with its bootstrap CI (``Summary``) and the probability of improvement (``Improvement``)."""

from __future__ import annotations

import contextlib
import math
import warnings
from dataclasses import dataclass

import numpy as np

from sipp_pomdp.run.report.runs import Run

BOOTSTRAP_RESAMPLES = 2000  # as rliable's own examples for probability of improvement and profiles
CONFIDENCE = 0.95
#: every other agent on a task is compared with the first of these present: P(agent > ppo), or on the
#: state-based tasks P(agent > ppo_mlp)
BASELINE_AGENTS = ("ppo", "ppo_mlp")
#: (agent, baseline) preset pairs compared besides those with the baseline: the paper's other baselines
IMPROVEMENT_PAIRS = [("rnd_sipp", "rnd"), ("sipp_replay", "sil_ppo"),
                     ("sipp_match", "sil_ppo_mlp"), ("sipp_match", "per_ppo_mlp"),
                     ("sipp_replay_mlp", "sil_ppo_mlp"), ("sipp_replay_mlp", "per_ppo_mlp"),
                     ("sipp_replay_mlp", "sipp_match")]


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
def seeded_numpy(seed: int):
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

    with warnings.catch_warnings(), seeded_numpy(seed):  # arch warns about degenerate resamples of tiny samples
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
    """(agent, baseline) pairs among one task's ``agents``: every agent against the first of BASELINE_AGENTS
    present, then the IMPROVEMENT_PAIRS present."""
    baseline = next((b for b in BASELINE_AGENTS if b in agents), None)
    pairs = [(a, baseline) for a in agents if baseline is not None and a != baseline]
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
    """The group's final values across seeds."""
    return summarize_values(task, agent, runs, np.array([final_value(r, final_fraction) for r in runs]))


def summarize_values(task: str, agent: str, runs: list[Run], values: np.ndarray) -> Summary:
    """One value per run (a final value, an area under the curve) -> mean, std and, with 3+ seeds,
    the IQM with its CI."""
    finals = np.asarray(values, dtype=float)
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
