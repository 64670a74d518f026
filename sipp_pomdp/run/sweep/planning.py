"""The plan and resume rules: what is already in OUT decides each cell's state (new, resume, done,
or running elsewhere), and a run directory whose config differs from the grid's is refused."""

from __future__ import annotations

import csv
import os
from pathlib import Path

from sipp_pomdp.run.rundir import RunDirError, lock_holder, new_budget, read_run_config, same_but_budget
from sipp_pomdp.run.sweep.grid import Cell, GridError, only_empty_dirs

ELSEWHERE = "running elsewhere"  # the state of a run that another process trains (it holds RUN/.lock)


class RunningElsewhere(GridError):
    """A Ray task's run is trained by another process; its one argument names it ("PID N")."""

    def __str__(self) -> str:
        return f"{ELSEWHERE} ({self.args[0]})"


def to_do(state: str) -> bool:
    """Whether a run in this state is to be started: new or resumed, not done nor trained elsewhere."""
    return state in ("new", "resume")


def last_live_steps(run_dir: Path) -> int:
    """The live_steps of the last complete metrics.csv row (0 without one)."""
    progress = read_progress(run_dir, "success_rate")
    return progress["live_steps"] or 0


def plan(cells: list[Cell]) -> dict[str, str]:
    """Each cell's state: new, resume, done, or 'running elsewhere (PID N)' where another process
    trains it (holds its lock); refuses (GridError) run directories that conflict."""
    states, conflicts = {}, []
    for cell in cells:
        run_dir = cell.run_dir
        if not run_dir.exists() or (run_dir.is_dir() and only_empty_dirs(run_dir)):
            holder = lock_holder(run_dir)  # a new run holds its lock before it writes config.yaml
            states[cell.name] = f"{ELSEWHERE} ({holder})" if holder else "new"
            continue
        if not (run_dir / "config.yaml").is_file():
            conflicts.append(f"{run_dir}: holds files but no config.yaml, so it is not a run directory")
            continue
        stored = read_run_config(run_dir)
        asked = cell.config
        if asked["train"].get("precision") == "auto":  # a run records what auto decided (on its machine)
            asked = {**asked, "train": {**asked["train"], "precision": stored["train"].get("precision", "fp32")}}
        diff = same_but_budget(stored, asked)
        if not diff and stored["total_steps"] != cell.config["total_steps"]:
            try:
                new_budget(stored, cell.config["total_steps"], run_dir)
            except RunDirError as exc:
                diff = [f"total_steps: {stored['total_steps']!r} -> {cell.config['total_steps']!r} ({exc})"]
        if diff:
            conflicts.append(f"{run_dir}:\n      " + "\n      ".join(diff))
            continue
        done = ((run_dir / "final.pt").is_file() and stored["total_steps"] == cell.config["total_steps"]
                and last_live_steps(run_dir) >= cell.config["total_steps"])
        holder = None if done else lock_holder(run_dir)
        states[cell.name] = "done" if done else f"{ELSEWHERE} ({holder})" if holder else "resume"
    if conflicts:
        raise GridError(
            f"{len(conflicts)} run director{'y' if len(conflicts) == 1 else 'ies'} in the output folder "
            "conflict with the grid (their config.yaml differs from what the grid asks now):\n  "
            + "\n  ".join(conflicts)
            + "\nNothing was started. Restore the grid file, give the changed grid a new output folder "
              "(its `out`, or --out), or delete these run directories to start them over.")
    return states


# --------------------------------------------------------------------------- progress


def read_progress(run_dir: Path, metric: str) -> dict:
    """The newest numbers of a run's metrics.csv: live_steps, sps, the metric (newest non-empty)."""
    out = {"live_steps": None, "sps": None, "metric": None}
    path = run_dir / "metrics.csv"
    try:
        with open(path, "rb") as f:
            header = f.readline().decode().strip().split(",")
            size = f.seek(0, os.SEEK_END)
            f.seek(max(len(",".join(header)) + 1, size - 32768))
            tail = f.read().decode(errors="replace").splitlines()
    except OSError:
        return out
    if size - 32768 > 0:
        tail = tail[1:]  # the first line may be cut
    rows = [r for r in csv.reader(tail) if len(r) == len(header)]
    if not rows or "live_steps" not in header:
        return out
    col = {name: i for i, name in enumerate(header)}
    number = lambda text: float(text) if text not in ("", None) else None  # noqa: E731
    try:
        out["live_steps"] = int(rows[-1][col["live_steps"]])
        out["sps"] = number(rows[-1][col["sps"]]) if "sps" in col else None
        if metric in col:
            out["metric"] = next((number(r[col[metric]]) for r in reversed(rows) if r[col[metric]] != ""), None)
    except ValueError:
        pass
    return out
