"""Learning benchmark: PPO vs SIPP-REPLAY on the goal task, 3 seeds each.

The paper's claim to test: REPLAY learns faster than PPO at equal live steps.
Runs start interleaved (ppo seed 0, sipp_replay seed 0, ppo seed 1, ...) so
that a benchmark stopped early still compares like with like; ``--parallel N``
runs N at once, each pinned to its share of the cores (on a 2-core CPU two
runs of one core each use the machine better than one run of two).
Each run is ``sipp-pomdp train`` with the same live-step budget; a run that
passes ``--time-limit`` is stopped (SIGTERM) and continued with --resume the
next time this script is started, so the benchmark can be spread over
several sittings; a larger ``--steps`` trains the existing runs longer
(the learning rate is constant, so nothing already trained depends on the
budget). At the end (or with --summary-only) it prints, per agent,
the success rate at a few live-step marks and the final success (mean of
the episodes in each run's last 10% of steps) as mean +- std over seeds, and
writes curves and tables with ``sipp-pomdp report``.

    nice -n 19 python benchmarks/learning_goal.py --out runs/learning_goal --steps 100000
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import subprocess
import sys
import time
from pathlib import Path

from sipp_pomdp.run.rundir import read_run_config

AGENTS = ("ppo", "sipp_replay")  # the order runs start in: like with like if stopped early


def run_dir(out: Path, agent: str, seed: int) -> Path:
    return out / f"goal-{agent}-seed{seed}"


def command(out: Path, agent: str, seed: int, steps: int, num_envs: int, device: str, env_workers: int | None,
            extra: list[str]) -> list[str] | None:
    """The train command that starts or continues one run, or None if it is done."""
    rd = run_dir(out, agent, seed)
    if (rd / "final.pt").exists() and read_run_config(rd)["total_steps"] == steps:
        return None
    cmd = [sys.executable, "-m", "sipp_pomdp", "train", "--no-progress", "--device", device]
    if env_workers is not None:
        cmd += ["--env-workers", str(env_workers)]
    if (rd / "config.yaml").exists():  # continue it, to a new budget if --steps changed
        return cmd + ["--resume", str(rd), "--steps", str(steps)]
    return cmd + ["--task", "goal", "--agent", agent, "--seed", str(seed), "--steps", str(steps),
                  "--num-envs", str(num_envs), "--run-dir", str(rd), *extra]


def run_all(jobs: list[tuple[str, int]], args, extra: list[str]) -> dict:
    """Run ``jobs`` (agent, seed), ``args.parallel`` at a time, each pinned to its own cores
    (torch and the env workers then use those alone); -> status per job."""
    import os

    cores = sorted(os.sched_getaffinity(0))
    per_run = max(1, len(cores) // args.parallel)
    free = [cores[k * per_run:(k + 1) * per_run] for k in range(args.parallel)]
    env_workers = 0 if per_run == 1 else per_run  # one core: envs step in the trainer's process
    pending, running, status = list(jobs), {}, {}
    while pending or running:
        while pending and free:
            agent, seed = pending.pop(0)
            cmd = command(Path(args.out), agent, seed, args.steps, args.num_envs, args.device, env_workers, extra)
            if cmd is None:
                status[(agent, seed)] = "done"
                continue
            mine = free.pop(0)
            print(f"[{time.strftime('%H:%M:%S')}] cores {mine}: {' '.join(cmd[3:])}", flush=True)
            proc = subprocess.Popen(cmd, preexec_fn=lambda mine=mine: os.sched_setaffinity(0, mine))
            running[(agent, seed)] = (proc, mine, time.monotonic())
        time.sleep(1.0)
        for job, (proc, mine, started) in list(running.items()):
            if proc.poll() is None and time.monotonic() - started > args.time_limit:
                proc.terminate()  # SIGTERM: the run stops cleanly and resumes next time
                proc.wait()
            if proc.poll() is not None:
                status[job] = "done" if proc.returncode == 0 else (
                    "stopped" if time.monotonic() - started > args.time_limit else "failed")
                print(f"[{time.strftime('%H:%M:%S')}] {job[0]} seed {job[1]}: {status[job]}", flush=True)
                free.append(mine)
                del running[job]
    return status


def read_curve(rd: Path) -> list[tuple[int, float, int]]:
    """(live_steps, success_rate, new_episodes) of every row; a row without finished
    episodes has rate 0 and weight 0, so it counts for the steps reached only."""
    path = rd / "metrics.csv"
    if not path.exists():
        return []
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            has_episodes = r.get("success_rate") not in ("", None) and int(r["new_episodes"] or 0) > 0
            rows.append((int(r["live_steps"]), float(r["success_rate"]) if has_episodes else 0.0,
                         int(r["new_episodes"]) if has_episodes else 0))
    return rows


def success_between(curve, lo: float, hi: float) -> float | None:
    """Episode-weighted success rate of the rows with lo <= live_steps < hi."""
    sel = [(s, n) for step, s, n in curve if lo <= step < hi]
    total = sum(n for _, n in sel)
    return sum(s * n for s, n in sel) / total if total else None


def mean_std(values: list[float]) -> str:
    if not values:
        return "-"
    m = sum(values) / len(values)
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1)) if len(values) > 1 else float("nan")
    return f"{m:.3f} +- {sd:.3f} (n={len(values)})"


def summarize(out: Path, seeds: list[int], steps: int, marks: int = 4, agents=AGENTS) -> dict:
    summary = {}
    for agent in agents:
        runs = {s: read_curve(run_dir(out, agent, s)) for s in seeds}
        reached = {s: max((step for step, _, _ in c), default=0) for s, c in runs.items()}
        finals, bins = [], {}
        for s, curve in runs.items():
            if reached[s] >= steps:  # the last 10% of the run, as `sipp-pomdp report` takes it
                finals.append(success_between(curve, 0.9 * reached[s], math.inf))
        for k in range(1, marks + 1):
            lo, edge = (k - 1) * steps / marks, k * steps / marks
            hi = edge if k < marks else math.inf  # the last iteration may overshoot the budget
            vals = [v for c in runs.values() if (v := success_between(c, lo, hi)) is not None]
            bins[f"{int(lo)}-{int(edge)}"] = vals
        summary[agent] = {"reached": reached, "final": [f for f in finals if f is not None], "bins": bins}
    return summary


def print_summary(summary: dict, steps: int) -> None:
    print(f"\nsuccess rate on goal (episode-weighted, mean +- std over seeds), budget {steps} live steps")
    for agent, s in summary.items():
        print(f"{agent}: live steps reached per seed {s['reached']}")
        for span, vals in s["bins"].items():
            print(f"  steps {span:>15s}: {mean_std(vals)}")
        print(f"  final (last 10%): {mean_std(s['final'])}")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="runs/learning_goal", help="where the runs go")
    parser.add_argument("--steps", type=int, default=100_000, help="live-step budget per run")
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--num-envs", type=int, default=8)
    parser.add_argument("--agents", nargs="+", default=list(AGENTS), help="presets to compare (default ppo sipp_replay)")
    parser.add_argument("--parallel", type=int, default=1,
                        help="runs at once, each pinned to its share of the cores (default 1)")
    parser.add_argument("--device", default="cpu", help="torch device of every run, e.g. cuda (default cpu)")
    parser.add_argument("--time-limit", type=float, default=600, help="seconds per run per sitting (default 600)")
    parser.add_argument("--summary-only", action="store_true", help="do not train; summarise what is there")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="passed to train")
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    # checkpoints often enough that a run stopped at --time-limit loses little when resumed
    extra = ["--set", "train.checkpoint_every=10000"] + [x for item in args.set for x in ("--set", item)]
    if args.parallel < 1:
        parser.error("--parallel must be >= 1")
    if not args.summary_only:
        run_all([(agent, seed) for seed in args.seeds for agent in args.agents], args, extra)
    summary = summarize(out, args.seeds, args.steps, agents=args.agents)
    print_summary(summary, args.steps)
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    runs = [str(run_dir(out, a, s)) for a in args.agents for s in args.seeds if (run_dir(out, a, s) / "metrics.csv").exists()]
    if runs:
        subprocess.run([sys.executable, "-m", "sipp_pomdp", "report", *runs, "--out", str(out / "report")])
    return 0


if __name__ == "__main__":
    sys.exit(main())
