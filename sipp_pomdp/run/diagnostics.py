"""REPLAY's diagnostics per run, from metrics.csv: did the buffer fill, were replays whole, what
share of the data did they take, what did the buffer hold, and how did that change over the run.

``report`` writes them as ``replay.md`` and ``replay.csv`` beside the tables, for every run
trained with REPLAY. Each quantity is averaged over the rows of a stretch of the run (the
stretches split its logged live steps into ``STRETCHES`` equal parts):

- ``buffer first held an episode``: the first row's live step with ``buffer_size`` > 0;
- ``replay share``: the mean of ``replay_fraction`` (replayed steps / all steps of a rollout);
- ``reward per replay``: the summed raw stored rewards of the replays completed in the stretch
  over their number (``replay_reward_per_episode`` weighted by ``replays_completed``): 1.0 on
  the binary tasks when every replay is played to its rewarding last step;
- ``stored length`` and ``stored age``: the stored episodes' mean length (steps) and age (live
  steps since each was stored), at the stretch's last row.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

STRETCHES = 4
NEEDED = ("live_steps", "replay_fraction", "buffer_size", "replays_completed", "replay_reward_per_episode",
          "buffer_mean_length", "buffer_mean_age")


def _num(text) -> float:
    try:
        return float(text) if text not in (None, "") else math.nan
    except ValueError:
        return math.nan


def run_diagnostics(run_dir: Path) -> dict | None:
    """The diagnostics of one run, or None when its metrics.csv has no REPLAY columns or rows."""
    path = Path(run_dir) / "metrics.csv"
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        if not set(NEEDED) <= set(reader.fieldnames or []):
            return None
        rows = [{k: _num(r[k]) for k in NEEDED} for r in reader]
    rows = [r for r in rows if not math.isnan(r["live_steps"])]
    if not rows:
        return None
    first = next((r["live_steps"] for r in rows if r["buffer_size"] > 0), None)
    last_step = rows[-1]["live_steps"]
    stretches = []
    for k in range(STRETCHES):
        low, high = last_step * k / STRETCHES, last_step * (k + 1) / STRETCHES
        part = [r for r in rows if low < r["live_steps"] <= high or (k == 0 and r["live_steps"] <= high)]
        if not part:
            continue
        completed = sum(r["replays_completed"] for r in part if not math.isnan(r["replays_completed"]))
        rewarded = sum(r["replay_reward_per_episode"] * r["replays_completed"] for r in part
                       if r["replays_completed"] > 0 and not math.isnan(r["replay_reward_per_episode"]))
        shares = [r["replay_fraction"] for r in part if not math.isnan(r["replay_fraction"])]
        stretches.append({
            "until": high, "replays": int(completed),
            "replay_share": sum(shares) / len(shares) if shares else math.nan,
            "reward_per_replay": rewarded / completed if completed else math.nan,
            "stored_length": part[-1]["buffer_mean_length"], "stored_age": part[-1]["buffer_mean_age"],
        })
    return {"first_stored": first, "last_step": last_step, "stretches": stretches}


def _f(x: float, digits: int = 2) -> str:
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}f}"


def _steps(x: float | None) -> str:
    if x is None or math.isnan(x):
        return "never"
    return f"{x / 1000:.0f}k" if x >= 10_000 else f"{x:.0f}"


def diagnostics_tables(runs) -> tuple[str, str] | None:
    """(replay.md, replay.csv) for the runs (report.Run objects) trained with REPLAY; None if none was."""
    md = ["| run | buffer first held an episode | until | replays | replay share | reward per replay "
          "| stored length | stored age |", "|---|---|---|---|---|---|---|---|"]
    csv_rows = [["run", "task", "agent", "seed", "first_stored", "until", "replays", "replay_share",
                 "reward_per_replay", "stored_length", "stored_age"]]
    any_run = False
    for run in runs:
        if run.replay == "off":
            continue
        d = run_diagnostics(run.path)
        if d is None:
            continue
        any_run = True
        for k, s in enumerate(d["stretches"]):
            head = f"{run.path.name} | {_steps(d['first_stored'])}" if k == 0 else " | "
            md.append(f"| {head} | {_steps(s['until'])} | {s['replays']} | {_f(s['replay_share'])} | "
                      f"{_f(s['reward_per_replay'])} | {_f(s['stored_length'], 0)} | {_f(s['stored_age'], 0)} |")
            csv_rows.append([run.path.name, run.task, run.agent, run.seed, d["first_stored"], s["until"],
                             s["replays"], s["replay_share"], s["reward_per_replay"], s["stored_length"],
                             s["stored_age"]])
    if not any_run:
        return None
    md += ["", f"Each run's logged live steps in {STRETCHES} equal stretches (`until`: the stretch's end). "
           "replays: replays completed in the stretch; replay share: mean replayed share of a rollout's steps; "
           "reward per replay: raw stored rewards of the completed replays per replay (1.0 on the binary tasks "
           "when replays are whole); stored length / age: the buffer's mean episode length (steps) and age "
           "(live steps since stored) at the stretch's end."]
    text = "\n".join(",".join("" if (isinstance(v, float) and math.isnan(v)) or v is None else str(v) for v in row)
                     for row in csv_rows) + "\n"
    return "\n".join(md) + "\n", text
