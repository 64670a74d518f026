"""``make_report``: the whole report of a set of runs (curves, profiles, tables, REPLAY's
diagnostics) in one folder, from the other modules."""

from __future__ import annotations

from pathlib import Path

from sipp_pomdp.run.diagnostics import approach_tables, diagnostics_tables, priority_tables
from sipp_pomdp.run.report.aggregate import aggregate, aggregate_csv, aggregate_markdown, read_random_scores
from sipp_pomdp.run.report.efficiency import efficiencies
from sipp_pomdp.run.report.plots import plot_curves, plot_performance_profiles
from sipp_pomdp.run.report.runs import group_runs, load_runs
from sipp_pomdp.run.report.stats import improvements, summarize
from sipp_pomdp.run.report.tables import (efficiency_table_csv, efficiency_table_markdown, final_table_csv,
                                          final_table_markdown, improvements_csv, improvements_markdown,
                                          format_steps, runs_table_csv, tasks_table, trained_with_markdown, write_texts)


def make_report(run_dirs: list[str | Path], out: str | Path, smooth_window: int = 1,
                grid_points: int = 200, final_fraction: float = 0.1, zoom: float | None = None,
                random: list[str | Path] | None = None, by: tuple[str, ...] = (),
                metric: str | None = None) -> list[Path]:
    """Curves (curves.png/.svg, and with ``zoom`` curves_to_<zoom>.png/.svg over the live steps up
    to it: only the plot is cut, not the tables), tables (final.md, final.csv, runs.csv), sample efficiency
    (efficiency.md, efficiency.csv), and where the runs allow, the probability of improvement (in
    final.md, improvement.csv, and on the AUC in efficiency.md, efficiency_improvement.csv) and
    performance profiles (profiles.png/.svg) in `out`. With ``random`` (``evaluate random --output``
    files or folders of them), across tasks too: aggregate.md and .csv (aggregate.py). With ``by``
    (config keys), each agent's runs are split by those keys' values: an ablation's table. ``metric``
    reports that metrics.csv column instead of the env kind's own (success_rate on PointMaze)."""
    out = Path(out)
    runs = load_runs(run_dirs, tuple(by), metric)
    groups = group_runs(runs)
    summaries = [summarize(task, agent, members, final_fraction) for (task, agent), members in groups.items()]
    found = improvements(summaries)
    efficiency = efficiencies(groups)
    faster = improvements([e.auc for e in efficiency])
    written = plot_curves(groups, out / "curves", smooth_window, grid_points)
    if zoom is not None:
        written += plot_curves(groups, out / f"curves_to_{format_steps(zoom)}", smooth_window, grid_points,
                               until=zoom)
    written += plot_performance_profiles(summaries, out / "profiles")
    outputs = [
        ("final.md", final_table_markdown(summaries, final_fraction) + improvements_markdown(found)
         + trained_with_markdown(groups)),
        ("final.csv", final_table_csv(summaries, final_fraction)),
        ("runs.csv", runs_table_csv(groups, final_fraction, out)),
        ("efficiency.md", efficiency_table_markdown(efficiency)
         + improvements_markdown(faster, "Probability of improvement on the AUC", "has a larger AUC")),
        ("efficiency.csv", efficiency_table_csv(efficiency)),
    ]
    scores = read_random_scores(random) if random else None
    per_task = tasks_table(summaries, found, efficiency, faster, scores)
    if per_task is not None:  # one row per task and pair: random, finals, AUCs and both P()
        outputs += [("tasks.md", per_task[0]), ("tasks.csv", per_task[1])]
    if random:
        found_all, pairs, bounds, notes = aggregate(summaries, scores)
        outputs += [("aggregate.md", aggregate_markdown(found_all, pairs, bounds, notes)),
                    ("aggregate.csv", aggregate_csv(found_all, pairs))]
    if found:
        outputs.append(("improvement.csv", improvements_csv(found)))
    if faster:
        outputs.append(("efficiency_improvement.csv", improvements_csv(faster)))
    replay = diagnostics_tables(runs)  # REPLAY's own numbers, for the runs that have it
    if replay is not None:
        outputs += [("replay.md", replay[0]), ("replay.csv", replay[1])]
    priority = priority_tables(runs)  # MATCH and PER-PPO: flat priorities, or a stale stored episode?
    if priority is not None:
        outputs += [("priority.md", priority[0]), ("priority.csv", priority[1])]
    approach = approach_tables(runs)  # arena runs: successes, climb and approach per 100k live steps
    if approach is not None:
        outputs += [("approach.md", approach[0]), ("approach.csv", approach[1])]
    return written + write_texts(out, outputs)
