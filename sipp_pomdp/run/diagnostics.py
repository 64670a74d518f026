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
  steps since each was stored), at the stretch's last row;
- ``replay logp``: the mean log-probability of the replayed actions under the policy that collected
  them (is REPLAY imitated, or are its episodes stale?);
- ``goals held``: on a multi-goal env (PointMaze), the distinct goal cells of the stored episodes at
  the stretch's last row.

``priority_tables`` gives, for runs whose minibatches are drawn by priority (MATCH, PER-PPO),
whether the priorities could matter and, for MATCH, whether its stored episode kept up: the share
of epochs drawn by priority, the draw's effective sample size (near 1 = flat priorities), the stored
episode's return beside the live return, how often it was replaced and its age (a stale episode
is one that stops being replaced while the live return passes it), the rollout's transport cost
to it, and Sinkhorn's iterations and share of the wall time (``priority.md``, ``priority.csv``).

``approach_tables`` gives, for arena runs, what a task no run solves still shows per 100k live
steps: the successes and the first, how high the episodes climbed, how near they came, and with
RND the intrinsic reward (``approach.md``, ``approach.csv``).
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


OPTIONAL = ("replay_logp", "buffer_goals")


def _read(path: Path, needed, optional=()) -> list[dict] | None:
    """metrics.csv's rows as numbers (NaN where empty or absent); None without every ``needed`` column."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        if not set(needed) <= set(reader.fieldnames or []):
            return None
        return [{k: _num(r.get(k)) for k in (*needed, *optional)} for r in reader]


def _mean(values) -> float:
    values = [v for v in values if not math.isnan(v)]
    return sum(values) / len(values) if values else math.nan


def run_diagnostics(run_dir: Path) -> dict | None:
    """The diagnostics of one run, or None when its metrics.csv has no REPLAY columns or rows."""
    rows = _read(Path(run_dir) / "metrics.csv", NEEDED, OPTIONAL)
    if rows is None:
        return None
    rows = [r for r in rows if not math.isnan(r["live_steps"])]
    if not rows:
        return None
    first = next((r["live_steps"] for r in rows if r["buffer_size"] > 0), None)
    last_step = rows[-1]["live_steps"]
    stretches = []
    for high, part in _stretches(rows):
        completed = sum(r["replays_completed"] for r in part if not math.isnan(r["replays_completed"]))
        rewarded = sum(r["replay_reward_per_episode"] * r["replays_completed"] for r in part
                       if r["replays_completed"] > 0 and not math.isnan(r["replay_reward_per_episode"]))
        shares = [r["replay_fraction"] for r in part if not math.isnan(r["replay_fraction"])]
        stretches.append({
            "until": high, "replays": int(completed),
            "replay_share": sum(shares) / len(shares) if shares else math.nan,
            "reward_per_replay": rewarded / completed if completed else math.nan,
            "stored_length": part[-1]["buffer_mean_length"], "stored_age": part[-1]["buffer_mean_age"],
            "replay_logp": _mean(r["replay_logp"] for r in part), "goals_held": part[-1]["buffer_goals"],
        })
    return {"first_stored": first, "last_step": last_step, "stretches": stretches}


def _stretches(rows: list[dict]):
    """(end, rows) of each of STRETCHES equal parts of a run's logged live steps that holds a row."""
    last_step = rows[-1]["live_steps"]
    for k in range(STRETCHES):
        low, high = last_step * k / STRETCHES, last_step * (k + 1) / STRETCHES
        part = [r for r in rows if low < r["live_steps"] <= high or (k == 0 and r["live_steps"] <= high)]
        if part:
            yield high, part


def _f(x: float, digits: int = 2) -> str:
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}f}"


def _steps(x: float | None) -> str:
    if x is None or math.isnan(x):
        return "never"
    return f"{x / 1000:.0f}k" if x >= 10_000 else f"{x:.0f}"


def diagnostics_tables(runs) -> tuple[str, str] | None:
    """(replay.md, replay.csv) for the runs (report.Run objects) trained with REPLAY; None if none was."""
    found = [(run, d) for run in runs if run.replay != "off" and (d := run_diagnostics(run.path)) is not None]
    if not found:
        return None
    goals = any(not math.isnan(s["goals_held"]) for _, d in found for s in d["stretches"])
    md = ["| run | buffer first held an episode | until | replays | replay share | reward per replay "
          "| stored length | stored age | replay logp |" + (" goals held |" if goals else ""),
          "|---|---|---|---|---|---|---|---|---|" + ("---|" if goals else "")]
    csv_rows = [["run", "task", "agent", "seed", "first_stored", "until", "replays", "replay_share",
                 "reward_per_replay", "stored_length", "stored_age", "replay_logp", "goals_held"]]
    for run, d in found:
        for k, s in enumerate(d["stretches"]):
            head = f"{run.path.name} | {_steps(d['first_stored'])}" if k == 0 else " | "
            md.append(f"| {head} | {_steps(s['until'])} | {s['replays']} | {_f(s['replay_share'])} | "
                      f"{_f(s['reward_per_replay'])} | {_f(s['stored_length'], 0)} | {_f(s['stored_age'], 0)} | "
                      f"{_f(s['replay_logp'])} |" + (f" {_f(s['goals_held'], 0)} |" if goals else ""))
            csv_rows.append([run.path.name, run.task, run.agent, run.seed, d["first_stored"], s["until"],
                             s["replays"], s["replay_share"], s["reward_per_replay"], s["stored_length"],
                             s["stored_age"], s["replay_logp"], s["goals_held"]])
    md += ["", f"Each run's logged live steps in {STRETCHES} equal stretches (`until`: the stretch's end). "
           "replays: replays completed in the stretch; replay share: mean replayed share of a rollout's steps; "
           "reward per replay: raw stored rewards of the completed replays per replay (1.0 on the binary tasks "
           "when replays are whole); stored length / age: the buffer's mean episode length (steps) and age "
           "(live steps since stored) at the stretch's end; replay logp: the replayed actions' mean "
           "log-probability under the collecting policy"
           + ("; goals held: the distinct goal cells of the stored episodes at the stretch's end." if goals else ".")]
    return "\n".join(md) + "\n", _csv(csv_rows)


def _csv(rows: list[list]) -> str:
    return "\n".join(",".join("" if (isinstance(v, float) and math.isnan(v)) or v is None else str(v) for v in row)
                     for row in rows) + "\n"


APPROACH_STRETCH = 100_000  # live steps per row of approach.md (issue 50: "per 100k steps")
APPROACH_NEEDED = ("live_steps", "new_episodes", "success_rate", "episode_highest", "episode_closest")


def run_approach(run_dir: Path) -> dict | None:
    """One arena run's successes, first success, highest climb, nearest approach and intrinsic reward per
    APPROACH_STRETCH live steps; None without the approach columns (runs from before them)."""
    rows = _read(Path(run_dir) / "metrics.csv", APPROACH_NEEDED, ("intrinsic_reward",))
    if not rows:
        return None
    first = next((r["live_steps"] for r in rows if r["success_rate"] > 0), None)
    last = max(r["live_steps"] for r in rows)
    stretches = []
    count = max(1, round(last / APPROACH_STRETCH))  # the steps past the budget's last 100k join its stretch
    for k in range(count):
        low, high = k * APPROACH_STRETCH, (k + 1) * APPROACH_STRETCH if k < count - 1 else math.inf
        part = [r for r in rows if low < r["live_steps"] <= high]
        if not any(r["new_episodes"] > 0 for r in part):  # e.g. the few steps past the budget's last 100k
            continue
        episodes = sum(r["new_episodes"] for r in part if not math.isnan(r["new_episodes"]))
        successes = sum(r["success_rate"] * r["new_episodes"] for r in part if not math.isnan(r["success_rate"]))
        highest = [r["episode_highest"] for r in part if not math.isnan(r["episode_highest"])]
        closest = [r["episode_closest"] for r in part if not math.isnan(r["episode_closest"])]
        stretches.append({"until": int(min(high, last)), "episodes": int(episodes), "successes": int(round(successes)),
                          "highest": max(highest) if highest else math.nan,
                          "closest": min(closest) if closest else math.nan,
                          "intrinsic_reward": _mean(r["intrinsic_reward"] for r in part)})
    return {"first_success": first, "stretches": stretches}


def approach_tables(runs) -> tuple[str, str] | None:
    """(approach.md, approach.csv) for the arena runs that log episode_highest / episode_closest; else None."""
    found = [(run, d) for run in runs if run.env_kind == "arena" and (d := run_approach(run.path)) is not None]
    if not found:
        return None
    md = ["| run | first success | until | episodes | successes | highest | nearest to the goal | intrinsic reward |",
          "|---|---|---|---|---|---|---|---|"]
    csv_rows = [["run", "task", "agent", "seed", "first_success", "until", "episodes", "successes", "highest",
                 "closest", "intrinsic_reward"]]
    for run, d in found:
        for k, s in enumerate(d["stretches"]):
            head = (f"{run.path.name} | {_steps(d['first_success']) if d['first_success'] else 'no success'}"
                    if k == 0 else " | ")
            md.append(f"| {head} | {_steps(s['until'])} | {s['episodes']} | {s['successes']} | {_f(s['highest'])} | "
                      f"{_f(s['closest'])} | {_f(s['intrinsic_reward'], 4)} |")
            csv_rows.append([run.path.name, run.task, run.agent, run.seed, d["first_success"], s["until"],
                             s["episodes"], s["successes"], s["highest"], s["closest"], s["intrinsic_reward"]])
    md += ["", f"Per {APPROACH_STRETCH // 1000}k live steps of each run: the live episodes that finished and "
           "succeeded; highest: the greatest height (arena units) any of them climbed; nearest: the least "
           "distance any came to a goal; intrinsic reward: RND's mean raw reward per step (the predictor's error "
           "before normalisation), where the run has it."]
    return "\n".join(md) + "\n", _csv(csv_rows)


PRIORITY_NEEDED = ("live_steps", "iteration", "wall_time", "episode_return", "new_episodes", "priority_epochs",
                   "priority_ess")
MATCH_COLUMNS = ("match_return", "match_age", "match_ot_cost", "match_sinkhorn_iters", "match_sinkhorn_seconds")


def run_priority(run_dir: Path) -> dict | None:
    """One prioritised run's draw and, for MATCH, its stored episode per stretch; None without the
    priority columns or with no row that drew by priority."""
    rows = _read(Path(run_dir) / "metrics.csv", PRIORITY_NEEDED, MATCH_COLUMNS)
    if rows is None:
        return None
    rows = [r for r in rows if not math.isnan(r["live_steps"]) and not math.isnan(r["priority_ess"])]
    if not rows:
        return None
    stretches, before = [], None  # before: the previous stretch's last row
    for high, part in _stretches(rows):
        finished = [r for r in part if r["new_episodes"] > 0 and not math.isnan(r["episode_return"])]
        episodes = sum(r["new_episodes"] for r in finished)
        live = sum(r["episode_return"] * r["new_episodes"] for r in finished) / episodes if episodes else math.nan
        stored = [r["match_return"] for r in ([before] if before else []) + part if not math.isnan(r["match_return"])]
        replaced = sum(b > a for a, b in zip(stored, stored[1:]))  # the first episode stored replaces none
        start = before or {"iteration": 0.0, "wall_time": 0.0}
        iterations = part[-1]["iteration"] - start["iteration"]
        seconds = part[-1]["wall_time"] - start["wall_time"]
        sinkhorn = _mean(r["match_sinkhorn_seconds"] for r in part)
        stretches.append({
            "until": high, "priority_epochs": _mean(r["priority_epochs"] for r in part),
            "ess": _mean(r["priority_ess"] for r in part), "live_return": live,
            "stored_return": part[-1]["match_return"], "replaced": replaced if stored else math.nan,
            "stored_age": part[-1]["match_age"], "ot_cost": _mean(r["match_ot_cost"] for r in part),
            "sinkhorn_iters": _mean(r["match_sinkhorn_iters"] for r in part),
            "sinkhorn_share": sinkhorn * iterations / seconds if seconds > 0 and not math.isnan(sinkhorn) else math.nan,
        })
        before = part[-1]
    return {"stretches": stretches}


def priority_tables(runs) -> tuple[str, str] | None:
    """(priority.md, priority.csv) for the runs that drew minibatches by priority (MATCH, PER-PPO); else None."""
    found = [(run, d) for run in runs if (d := run_priority(run.path)) is not None]
    if not found:
        return None
    md = ["| run | until | epochs by priority | ESS / n | live return | stored return | replaced | stored age "
          "| OT cost | Sinkhorn iterations | Sinkhorn share of time |",
          "|---|---|---|---|---|---|---|---|---|---|---|"]
    keys = ["until", "priority_epochs", "ess", "live_return", "stored_return", "replaced", "stored_age", "ot_cost",
            "sinkhorn_iters", "sinkhorn_share"]
    csv_rows = [["run", "task", "agent", "seed"] + keys]
    for run, d in found:
        for k, s in enumerate(d["stretches"]):
            replaced = "–" if math.isnan(s["replaced"]) else str(int(s["replaced"]))
            md.append(f"| {run.path.name if k == 0 else ''} | {_steps(s['until'])} | {_f(s['priority_epochs'])} | "
                      f"{_f(s['ess'])} | {_f(s['live_return'], 1)} | {_f(s['stored_return'], 1)} | {replaced} | "
                      f"{_f(s['stored_age'], 0)} | {_f(s['ot_cost'], 3)} | {_f(s['sinkhorn_iters'], 0)} | "
                      f"{_f(s['sinkhorn_share'])} |")
            csv_rows.append([run.path.name, run.task, run.agent, run.seed] + [s[k] for k in keys])
    md += ["", f"Each run's logged live steps in {STRETCHES} equal stretches (`until`: the stretch's end). epochs by "
           "priority: the share of update epochs whose minibatches were drawn by priority (xi on average); ESS / n: "
           "the draw's effective sample size 1 / sum p^2 over the rollout's n states, averaged (1 = flat priorities, "
           "uniform; 1/n = one state). MATCH only: live return, the mean return of the live episodes that finished "
           "in the stretch; stored return, the stored episode's at the stretch's end; replaced, how many times a "
           "higher return replaced it in the stretch; stored age, live steps since it was stored; OT cost, the "
           "rollout's mean transport cost to it (in [0, 2]); Sinkhorn's mean iterations per rollout, and its time "
           "as a share of the stretch's wall time (DESIGN.md's budget: under 0.2)."]
    return "\n".join(md) + "\n", _csv(csv_rows)
