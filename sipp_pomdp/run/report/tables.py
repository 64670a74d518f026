"""The report's tables as text: Markdown (final.md) and CSV (final.csv, runs.csv, improvement.csv),
and the writing of text files."""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

from sipp_pomdp.files import atomic_write
from sipp_pomdp.run.report.efficiency import THRESHOLDS, TRAILING_EPISODES, Efficiency
from sipp_pomdp.run.report.runs import Run
from sipp_pomdp.run.report.stats import BOOTSTRAP_RESAMPLES, CONFIDENCE, Improvement, Summary, final_value


def csv_text(header: list[str], rows: list[list]) -> str:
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


def fmt(x: float | None, digits: int) -> str:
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


def _iqm_cell(s: Summary, digits: int) -> str:
    """'iqm [low, high]', or '–' below 3 seeds."""
    if s.iqm is None:
        return "–"
    return f"{s.iqm:.{digits}f} [{s.iqm_low:.{digits}f}, {s.iqm_high:.{digits}f}]"


def final_table_markdown(summaries: list[Summary], final_fraction: float) -> str:
    rows = []
    for s in summaries:
        d = _digits(s.metric)
        rows.append([s.task, s.agent, s.metric, len(s.finals), ", ".join(format_steps(x) for x in s.last_steps),
                     fmt(s.mean, d), fmt(s.std, d), _iqm_cell(s, d)])
    return markdown_table(
        ["task", "agent", "metric", "seeds", "live steps per run", "final mean", "std", "IQM [95% CI]"], rows,
        [f"Final = episode-weighted mean of the metric over each run's last {final_fraction:.0%} of live steps. "
         "std = sample standard deviation across seeds (ddof=1). IQM (3+ seeds) = 25%-trimmed mean across seeds, "
         f"with a {CONFIDENCE:.0%} stratified-bootstrap CI over seeds (rliable, {BOOTSTRAP_RESAMPLES} resamples). "
         "Live steps count env interactions only (replayed steps excluded)."])


def improvements_markdown(found: list[Improvement], title: str = "Probability of improvement",
                          compared: str = "ends higher") -> str:
    """One line per task and pair: P(sipp_replay > ppo) = p [low, high]."""
    if not found:
        return ""
    lines = ["", f"{title}:", ""]
    for imp in found:
        lines.append(f"- {imp.task}: {imp.label} = {imp.probability:.2f} [{imp.low:.2f}, {imp.high:.2f}] "
                     f"({imp.agent}: {imp.runs[0]} runs, {imp.baseline}: {imp.runs[1]} runs)")
    lines += ["", f"The chance that a random run of the first agent {compared} than a random run of the second "
              f"(ties count half), with a {CONFIDENCE:.0%} stratified-bootstrap CI over runs (rliable, "
              f"{BOOTSTRAP_RESAMPLES} resamples)."]
    return "\n".join(lines) + "\n"


def improvements_csv(found: list[Improvement]) -> str:
    header = ["task", "agent", "baseline", "label", "agent_runs", "baseline_runs", "probability", "ci_low", "ci_high"]
    return csv_text(header, [[i.task, i.agent, i.baseline, i.label, i.runs[0], i.runs[1], repr(i.probability),
                               repr(i.low), repr(i.high)] for i in found])


def final_table_csv(summaries: list[Summary], final_fraction: float) -> str:
    header = [
        "task", "agent", "env_kind", "metric", "seeds", "mean", "std", "iqm", "iqm_ci_low", "iqm_ci_high",
        "live_steps_min", "live_steps_max", "live_steps_per_run", "seed_values", "final_fraction",
    ]
    rows = []
    for s in summaries:
        rows.append([
            s.task, s.agent, s.env_kind, s.metric, len(s.finals), repr(s.mean), csv_num(s.std),
            csv_num(s.iqm), csv_num(s.iqm_low), csv_num(s.iqm_high),
            min(s.last_steps), max(s.last_steps), ";".join(str(x) for x in s.last_steps),
            ";".join(str(x) for x in s.seeds), final_fraction,
        ])
    return csv_text(header, rows)


def run_dir_as_seen_from(path: Path, out: Path) -> str:
    """A run's folder for runs.csv: relative to the report's folder when it lies inside it (a report
    kept with its runs, as in docs/results/, then reads the same on every machine), else absolute."""
    path, out = Path(path).resolve(), Path(out).resolve()
    return path.relative_to(out).as_posix() if path.is_relative_to(out) else str(path)


def runs_table_csv(groups: dict[tuple[str, str], list[Run]], final_fraction: float, out: Path) -> str:
    header = ["task", "agent", "seed", "metric", "final", "last_live_step", "run_dir", "commits", "replay",
              "precision"]
    rows = [
        [r.task, r.agent, r.seed, r.metric, repr(final_value(r, final_fraction)), r.last_step,
         run_dir_as_seen_from(r.path, out),
         ";".join(r.commits), r.replay, r.precision]
        for runs in groups.values()
        for r in runs
    ]
    return csv_text(header, rows)


def _reached(steps: int | None) -> str:
    return "–" if steps is None else format_steps(steps)


def efficiency_table_markdown(found: list[Efficiency]) -> str:
    """Per group: the AUC across seeds, and each run's live steps to the success thresholds."""
    rows = []
    for e in found:
        s, d = e.auc, _digits(e.auc.metric)
        to = [", ".join(_reached(r.get(t)) for r in e.reached) if e.reached[0] else "–" for t in THRESHOLDS]
        rows.append([s.task, s.agent, s.metric, len(s.finals), ", ".join(format_steps(x) for x in s.last_steps),
                     f"{format_steps(e.window[0])}-{format_steps(e.window[1])}", fmt(s.mean, d), fmt(s.std, d),
                     _iqm_cell(s, d), *to])
    return markdown_table(
        ["task", "agent", "metric", "seeds", "live steps per run", "AUC window", "AUC mean", "std", "IQM [95% CI]",
         *(f"live steps to {t:g}" for t in THRESHOLDS)], rows,
        ["AUC = area under the learning curve: the mean of the metric over the AUC window of live steps "
         "(trapezoid rule on the logged rows, unsmoothed); the window is the same for every run of a task, from "
         "its latest first scored row to its earliest last one. std, IQM and CI across seeds as in final.md. "
         "Live steps to a success rate, per run in the order of the live-steps column: the first logged row at "
         f"which the success rate over the trailing rows holding at least {TRAILING_EPISODES} finished episodes "
         "reached it (– never)."])


def efficiency_table_csv(found: list[Efficiency]) -> str:
    """One row per run: its AUC, the window, and the live steps to each threshold (empty: never)."""
    header = ["task", "agent", "seed", "metric", "auc", "auc_window_low", "auc_window_high", "last_live_step",
              *(f"live_steps_to_{t:g}" for t in THRESHOLDS)]
    rows = []
    for e in found:
        for i, (auc, seed, last) in enumerate(zip(e.auc.finals, e.auc.seeds, e.auc.last_steps)):
            to = ["" if e.reached[i].get(t) is None else e.reached[i][t] for t in THRESHOLDS]
            rows.append([e.auc.task, e.auc.agent, seed, e.auc.metric, repr(float(auc)), repr(e.window[0]),
                         repr(e.window[1]), last, *to])
    return csv_text(header, rows)


def csv_num(x: float | None) -> str:
    return "" if x is None or not math.isfinite(x) else repr(float(x))


def trained_with_markdown(groups: dict[tuple[str, str], list[Run]]) -> str:
    """Per group: the commits, REPLAY rules and precision it was trained with, so that a table cannot
    silently mix the cut-episode REPLAY (draw=segment) with the whole one, or bf16 runs with fp32 ones
    (train.precision: auto gives bf16 on a CPU with AVX-512-BF16, fp32 elsewhere)."""
    lines = ["", "Trained with:", ""]
    for (task, agent), runs in groups.items():
        commits = list(dict.fromkeys(c for r in runs for c in r.commits)) or ["unknown (no provenance.yaml)"]
        rules = sorted({r.replay for r in runs})
        mixed = " **(mixed REPLAY rules)**" if len(rules) > 1 else ""
        precisions = sorted({r.precision for r in runs})
        mixed_precision = (" **(mixed precision: " + "; ".join(
            f"{p} seed{'s' if sum(r.precision == p for r in runs) > 1 else ''} "
            + ", ".join(str(r.seed) for r in runs if r.precision == p) for p in precisions) + ")**"
            if len(precisions) > 1 else "")
        lines.append(f"- {task} / {agent}: commit {', '.join(commits)}; replay {'; '.join(rules)}{mixed}; "
                     f"precision {', '.join(precisions)}{mixed_precision}")
    return "\n".join(lines) + "\n"


def write_texts(out: Path, outputs: list[tuple[str, str]]) -> list[Path]:
    """Each (name, text) written atomically to ``out / name`` -> the paths, in order."""
    written = []
    for name, text in outputs:
        atomic_write(out / name, text)
        written.append(out / name)
    return written


def _value_cell(s: Summary | None, digits: int) -> str:
    """The IQM with its CI from 3 seeds, else the mean with its seed count."""
    if s is None:
        return "–"
    if s.iqm is not None:
        return _iqm_cell(s, digits)
    return f"{fmt(s.mean, digits)} (mean of {len(s.finals)})"


def _central(s: Summary | None):
    """The value _value_cell shows: the IQM from 3 seeds, else the mean ('' without a summary)."""
    return "" if s is None else s.iqm if s.iqm is not None else s.mean


def _p_cell(imp: Improvement | None) -> str:
    return "–" if imp is None else f"{imp.probability:.2f} [{imp.low:.2f}, {imp.high:.2f}]"


def tasks_table(summaries: list[Summary], found: list[Improvement], efficiency: list[Efficiency],
                faster: list[Improvement], random: dict[str, dict[str, float]] | None) -> tuple[str, str] | None:
    """(tasks.md, tasks.csv): one row per task and compared pair, everything a reader of one task
    wants side by side (issue 49's five-task table): the random policy's value, both agents' final
    value and AUC, and P(agent > baseline) on each. None where no pair was compared."""
    if not found:
        return None
    final = {(s.task, s.agent): s for s in summaries}
    auc = {(e.auc.task, e.auc.agent): e.auc for e in efficiency}
    p_auc = {(i.task, i.agent, i.baseline): i for i in faster}
    md_rows, csv_rows = [], []
    for imp in found:
        a, b = final[(imp.task, imp.agent)], final[(imp.task, imp.baseline)]
        d = _digits(a.metric)
        rand = (random or {}).get(imp.task, {}).get(a.metric)
        on_auc = p_auc.get((imp.task, imp.agent, imp.baseline))
        auc_a, auc_b = auc.get((imp.task, imp.agent)), auc.get((imp.task, imp.baseline))
        md_rows.append([imp.task, fmt(rand, d), f"{imp.agent} vs {imp.baseline}", _value_cell(a, d), _value_cell(b, d),
                        _value_cell(auc_a, d), _value_cell(auc_b, d), _p_cell(imp), _p_cell(on_auc)])
        csv_rows.append([imp.task, a.metric, "" if rand is None else rand, imp.agent, imp.baseline,
                         _central(a), _central(b), _central(auc_a), _central(auc_b),
                         imp.probability, imp.low, imp.high,
                         *(("", "", "") if on_auc is None else (on_auc.probability, on_auc.low, on_auc.high))])
    md = markdown_table(
        ["task", "random", "agent vs baseline", "agent final", "baseline final", "agent AUC", "baseline AUC",
         "P(agent > baseline), final", "P(agent > baseline), AUC"], md_rows,
        ["final and AUC as in final.md and efficiency.md: the IQM with its 95% stratified-bootstrap CI over "
         "seeds (3+ seeds), else the mean; random: a uniform random policy's value (`--random`; – where not "
         "given); P(): rliable's probability of improvement with its 95% CI, descriptive on one task."])
    header = ["task", "metric", "random", "agent", "baseline", "agent_final", "baseline_final", "agent_auc",
              "baseline_auc", "p_final", "p_final_low", "p_final_high", "p_auc", "p_auc_low", "p_auc_high"]
    return md, csv_text(header, csv_rows)
