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
- **Sample efficiency** (``efficiency.md``, ``efficiency.csv``, ``efficiency_improvement.csv``;
  module ``efficiency``): per run the area under its learning curve over a window of live steps
  common to the task's runs, and the live steps at which its success rate over the trailing 50
  episodes first reached 0.5 and 0.9; across seeds the AUC's mean, std and IQM, and the
  probability of improvement on it. On a task every agent learns, the final values tie at the
  ceiling while these still differ.
- **Per task** (``tasks.md``, ``tasks.csv``): one row per task and compared pair, with the random
  policy's value (``--random``), both agents' final value and AUC, and P() on each.
- **Diagnostics** (``run.diagnostics``): REPLAY's (``replay.md``), the prioritised draws' of MATCH
  and PER-PPO (``priority.md``: flat priorities, or a stale stored episode?) and the arena runs'
  approach to the goal (``approach.md``), each with its CSV.
- ``--metric COLUMN``: report ``success_rate`` or ``episode_return`` instead of the env kind's own.
- ``--by KEY``: each agent's runs split by a config key's value as trained, one row per value:
  an ablation's table.
- ``--atari``: per game, the RND and RND+SIPP final scores beside the figures
  quoted from the paper, and one learning-curve plot per game, with frames
  (live steps x 4, the frame-skip) on the x-axis.

Every output file is written to a temporary name and renamed into place.

The modules: ``runs`` (find, load, group and align runs), ``stats`` (final values, rliable's
IQM, CIs and probability of improvement), ``efficiency`` (AUC and steps to a success rate),
``tables`` (Markdown and CSV), ``plots`` (curves and performance profiles), ``atari`` (the
``--atari`` table and curves) and ``make`` (the whole report); this package re-exports their
public names.
"""

from sipp_pomdp.run.report.atari import (ATARI_AGENT_LABELS, ATARI_FRAME_SKIP, PAPER_ATARI_FRAMES, PAPER_ATARI_SCORES,
                                         atari_label, atari_table_csv, atari_table_markdown, make_atari_report)
from sipp_pomdp.run.report.efficiency import (THRESHOLDS, TRAILING_EPISODES, Efficiency, area_under_curve,
                                              efficiencies, steps_to_success, task_window)
from sipp_pomdp.run.report.make import make_report
from sipp_pomdp.run.report.plots import MIN_RUNS_FOR_PROFILES, plot_curves, plot_performance_profiles
from sipp_pomdp.run.report.runs import (TASK_ORDER, ReportError, Run, RunNotReady, aligned_curves, find_run_dirs,
                                        group_runs, interpolate_on_grid, load_run, load_runs, replay_rules, smooth,
                                        step_grid)
from sipp_pomdp.run.report.stats import (BASELINE_AGENTS, BOOTSTRAP_RESAMPLES, CONFIDENCE, IMPROVEMENT_PAIRS,
                                         Improvement, Summary, final_value, improvement_pairs, improvements,
                                         interquartile_mean, iqm_confidence_interval, probability_of_improvement,
                                         summarize, summarize_values)
from sipp_pomdp.run.report.tables import (efficiency_table_csv, efficiency_table_markdown, final_table_csv,
                                          final_table_markdown, format_steps, improvements_csv,
                                          improvements_markdown, markdown_table, runs_table_csv,
                                          trained_with_markdown)

__all__ = [
    "ATARI_AGENT_LABELS", "ATARI_FRAME_SKIP", "BASELINE_AGENTS", "BOOTSTRAP_RESAMPLES", "CONFIDENCE",
    "IMPROVEMENT_PAIRS", "MIN_RUNS_FOR_PROFILES", "PAPER_ATARI_FRAMES", "PAPER_ATARI_SCORES", "TASK_ORDER",
    "THRESHOLDS", "TRAILING_EPISODES", "Efficiency", "Improvement", "ReportError", "Run", "RunNotReady", "Summary",
    "aligned_curves", "area_under_curve", "atari_label", "atari_table_csv", "atari_table_markdown",
    "efficiencies", "efficiency_table_csv", "efficiency_table_markdown", "final_table_csv", "final_table_markdown",
    "final_value", "find_run_dirs", "format_steps", "group_runs", "improvement_pairs",
    "improvements", "improvements_csv", "improvements_markdown", "interpolate_on_grid", "interquartile_mean",
    "iqm_confidence_interval", "load_run", "load_runs", "make_atari_report", "make_report", "markdown_table",
    "plot_curves", "plot_performance_profiles", "probability_of_improvement", "replay_rules", "runs_table_csv",
    "smooth", "step_grid", "steps_to_success", "summarize", "summarize_values", "task_window",
    "trained_with_markdown",
]
